"""The Bayes-limit oracle of the intention bench: the posterior of each candidate target of a reach
under the reach model that produced it (bench/persons.py), with everything that model knows.

Two oracles. *Model* (the reference of the bench's targets): it knows the model's distribution, that
is the model and the distribution of its persons' hyperparameters (each quadrature point is a person
drawn from the model), but not which person this is. *Person*: it also knows this person's
hyperparameters (what no observer of a new person can know; an upper bound). Both know the noise
(an observer measures it at rest), the reach's onset and where the hand was at the onset; they
integrate the rest: the linear parameters beta (where the hand stops, the curve, a via point)
exactly (Gaussian, or model (a)'s uniform curve), and theta (durations, timings, the first target of
a re-aim) over a quadrature of the model's own distributions. Knowing the onset and the start they
are at least as good as an observer of the frames who knows as much: upper bounds of their Bayes
limits, so a rule's ratio to them is conservative. They use the table plane (x, y), as the rules do.
"""

import math
from typing import List, Optional, Sequence, Tuple

import numpy as np

from persons import Draws, Model, Person, Terms


def _erfc(x: np.ndarray) -> np.ndarray:
    return np.frompyfunc(math.erfc, 1, 1)(x).astype(float)


def _log_interval(low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """log(Φ(high) − Φ(low)) for the standard normal, accurate in both tails."""
    r2 = math.sqrt(2.0)
    upper = 0.5 * (_erfc(low / r2) - _erfc(high / r2))            # both above 0
    lower = 0.5 * (_erfc(-high / r2) - _erfc(-low / r2))          # both below 0
    middle = 1.0 - 0.5 * _erfc(high / r2) - 0.5 * _erfc(-low / r2)
    diff = np.where(low > 0, upper, np.where(high < 0, lower, middle))
    return np.log(np.maximum(diff, 1e-300))


def _quad_logdet(a: np.ndarray, b: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """bᵀA⁻¹b and log det A for symmetric positive-definite A (J×L×L) and b (J×L), by a Cholesky
    factorisation written out over the small L (vectorised over J)."""
    size = a.shape[-1]
    low = np.zeros_like(a)
    logdet = np.zeros(a.shape[0])
    for i in range(size):
        for j in range(i + 1):
            total = a[:, i, j] - np.einsum("jk,jk->j", low[:, i, :j], low[:, j, :j])
            if i == j:
                root = np.sqrt(np.maximum(total, 1e-300))
                low[:, i, i] = root
                logdet += 2.0 * np.log(root)
            else:
                low[:, i, j] = total / low[:, j, j]
    y = np.zeros_like(b)                         # L·y = b
    for i in range(size):
        y[:, i] = (b[:, i] - np.einsum("jk,jk->j", low[:, i, :i], y[:, :i])) / low[:, i, i]
    return np.einsum("jl,jl->j", y, y), logdet


def log_evidence(terms: Terms, y: np.ndarray, sigma: float, counts: Sequence[int]) -> np.ndarray:
    """log p(the first `count` frames of y | this target) for each count (y: F×2, the frames since
    the onset that saw the hand; counts ascending)."""
    phi = terms.phi
    points, frames, _, size = phi.shape
    inv = 1.0 / (sigma * sigma)
    r = (y[None, :, :] - terms.mu - np.einsum("jfal,jl->jfa", phi, terms.mean)).reshape(points, 2 * frames)
    rows = phi.reshape(points, 2 * frames, size)
    columns = rows.transpose(0, 2, 1)
    gram = np.zeros((points, size, size))
    proj = np.zeros((points, size))
    sq = np.zeros(points)
    prior = np.zeros((points, size, size))
    prior[:, np.arange(size), np.arange(size)] = terms.sd ** -2.0
    log_prior_det = -np.log(terms.sd).sum(axis=1)                                 # ½ log det of the precision
    out = np.zeros(len(counts))
    done = 0
    for k, count in enumerate(counts):
        if count > done:                                               # the frames since the last count
            seg = slice(2 * done, 2 * count)
            gram += columns[:, :, seg] @ rows[:, seg, :]
            proj += (columns[:, :, seg] @ r[:, seg, None])[..., 0]
            sq += np.einsum("jr,jr->j", r[:, seg], r[:, seg])
            done = count
        if count <= 0:
            continue
        normaliser = -count * math.log(2.0 * math.pi * sigma * sigma)
        if terms.uniform is not None:                                  # one parameter, uniform
            low, high = terms.uniform
            a = gram[:, 0, 0] * inv + 1e-12
            b = proj[:, 0] * inv
            centre = b / a
            root = np.sqrt(a)
            log_ev = (-0.5 * (sq * inv - b * b / a) + 0.5 * np.log(2.0 * math.pi / a)
                      + _log_interval(root * (low - centre), root * (high - centre)) - np.log(high - low))
        else:
            quad, logdet = _quad_logdet(gram * inv + prior, proj * inv)
            log_ev = -0.5 * sq * inv + 0.5 * quad - 0.5 * logdet + log_prior_det
        values = terms.log_weight + log_ev
        top = float(values.max())
        out[k] = top + math.log(float(np.exp(values - top).sum())) + normaliser
    return out


Part = Tuple[Model, Person, Draws, float]    # a model, its quadrature (person, draws), log of its prior share


def posterior(parts: Sequence[Part], start: np.ndarray, objects: np.ndarray, candidates: Sequence[int],
              times: np.ndarray, y: np.ndarray, counts: Sequence[int], noise: float,
              null: Optional[Tuple[Terms, float]] = None) -> np.ndarray:
    """P(target = candidates[j] | the first counts[k] frames), as a (len(counts) × len(candidates))
    array; the candidates are equally likely beforehand. `times`: the frames' times since the onset.
    Each part is a model with its quadrature, one person (the person oracle) or one person per point
    (the model oracle, persons drawn from the model), and the log of its share: several parts are an
    observer who knows that a person follows one of those models, not which (each part's evidence is
    a mean over its points, so the shares weigh models, not points). `noise`: the frames' noise (m
    per axis). `null`: the terms of a movement for no object and its prior share; the candidates
    then share the rest, and each row sums to 1 less the null's posterior."""
    return posteriors(parts, start, objects, candidates, times, y, counts, noise, [null])[0]


def posteriors(parts: Sequence[Part], start: np.ndarray, objects: np.ndarray, candidates: Sequence[int],
               times: np.ndarray, y: np.ndarray, counts: Sequence[int], noise: float,
               nulls: Sequence[Optional[Tuple[Terms, float]]]) -> List[np.ndarray]:
    """posterior with each of `nulls` (None: none), the candidates' evidence computed once."""
    per_part = np.array([[share + log_evidence(model.terms(person, draws, start, objects, candidates, target, times),
                                               y, noise, counts) for target in candidates]
                         for model, person, draws, share in parts])            # part × candidate × count
    top = per_part.max(axis=0, keepdims=True)
    logs = (top[0] + np.log(np.exp(per_part - top).sum(axis=0))).T
    out = []
    for null in nulls:
        each = logs
        if null is not None:
            terms, share = null
            each = np.concatenate([logs + math.log((1.0 - share) / len(candidates)),
                                   (log_evidence(terms, y, noise, counts) + math.log(share))[:, None]], axis=1)
        each = each - each.max(axis=1, keepdims=True)
        p = np.exp(each)
        p /= p.sum(axis=1, keepdims=True)
        out.append(p[:, :len(candidates)])
    return out
