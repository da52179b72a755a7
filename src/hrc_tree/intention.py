"""Human intention from the hand's motion (paper §3.3): SimScore, Chance, Started, Done.

One :class:`IntentionTracker` follows one person. It is driven by plain calls with explicit time
stamps and imports no ROS module::

    tracker = IntentionTracker({name: (start, goal)}, config, person)
    tracker.update_objects({name: (x, y, z)}, t)      # object poses (objects move)
    views = tracker.update_hand((x, y, z) or None, t)  # one camera frame -> one view per object

An *episode* is one movement of the hand. No home zone is needed: :class:`hrc_tree.motion.HandMotion`
finds where the hand rests (anywhere, fidgeting or not) and when it starts to move (its distance
from the rest beyond the noise measured at rest). H0 is the rest position the movement left. Every
later frame at least ``min_displacement`` from H0 is *scored* by the rule:

- SimScore_i per candidate object (the rule's; ``rule: paper``: cos∠(O_i − H0, O_i − H_t));
- Chance +1 for the object(s) with the highest rank; on a tie, every tied object gets +1, except
  the one(s) that were highest in the previous scored frame, which get +2. ``rule: bayes`` ranks
  one more hypothesis, *no object* (a movement that is not a reach for an object: a return, a
  fidget); it takes part in the ties and the margin but has no status;
- Started (one object at most at a time): ``rule: paper`` and ``reach``, whose scores have no
  memory, go by the Chance votes: the leading Chance beats the runner-up by the margin.
  ``rule: bayes`` is a posterior that already sums the evidence of the whole movement: an object is
  Started once it is ``bayes_odds`` times as likely as everything else together (no object
  included) for the margin (``margin_s``), or, when the hand comes to rest, if where it rests alone
  names an object with those odds (:meth:`BayesRule.stop_posterior`: a path no hypothesis follows,
  such as a re-aim, still ends at its object). With ``bayes_stop_pause`` such a stop may also be
  a pause in the middle of the way to the object the path headed for: it names a nearer object
  there at once only against that, and without it once the hand has been still longer than a pause
  (0.75 s). An object the hand takes (it leaves where it lay
  while the hand is at it) is Started whatever the rule said: the person carries it. While the hand
  has not been seen for ``hand_lost_after`` (a dark camera), nothing is taken: an object that moves
  then is taken only if the hand is seen with it again;
- Done: the Started object rests at its goal (within ``goal_tolerance``): this person placed it.

What happens to a Started object (the human model's WORKING follows it, hrc_tree.engine):

- it stays Started while the hand moves on towards it, once the hand has *reached* it (the hand
  came to rest within ``reach_radius`` of it), and while the hand is with it (carrying it);
- it is *withdrawn* (Started back to false, not Done) when the Started proves wrong: another
  object is the rule's sole most likely object for ``reaim_s`` while the hand is still on its way,
  or where the hand comes to rest names another object (a re-aim: that object is Started in the
  same frame), the hand rests elsewhere for
  ``withdraw_after`` seconds, the hand leaves it (``release_distance``) without it, or
  :meth:`IntentionTracker.new_episode` (the person lost it in a dialogue);
- while the robot asks the person about it (:meth:`IntentionTracker.issue_open`, until
  :meth:`IntentionTracker.issue_closed`), a person who stops to listen keeps it: the hand resting
  elsewhere withdraws it only ``withdraw_after`` seconds after the question is over (answered, not
  heard again for ``issue_lapse``, or ``issue_hold`` after it was raised). The next movement is a
  new episode that keeps the Started: it moves to another object as a re-aim does, and is not
  learned;
- it stops being Started when it is Done. Then, if the rule learns, the reach that reached it is
  learned (its target is known for sure): :class:`hrc_tree.person.PersonModel`.

Candidates are the objects that are neither Done nor resting at their goal, minus the one that
:meth:`IntentionTracker.new_episode` took from the person (in that movement and the next one).
A movement that resumes within 1.5 s of the last one (a hesitation) starts from half of where the
last one was heading. With ``home_centre`` set, movements inside that zone are not episodes.

Three rules give the SimScore and the rank. ``rule: paper`` (:class:`PaperRule`) is the paper's.
``rule: reach`` (:class:`ReachRule`) also uses how far the hand is going. ``rule: bayes``
(:class:`BayesRule`, the default) is each object's posterior under a family of reach models wide
enough for a person never measured; after every reach whose target became known it learns the
person (:class:`hrc_tree.person.PersonModel`), so later reaches are named earlier, and where the
hand rested before each movement (away from the objects) is learned as one of the person's rest
places, where *no object* mostly ends.
bench/intention.py measures the three against a Bayes-limit oracle on reach models none of them is
built from.
"""

import math
from collections import deque
from dataclasses import dataclass
from typing import Any, Callable, Deque, Dict, List, Mapping, Optional, Sequence, Set, Tuple

import numpy as np

from hrc_tree import settings
from hrc_tree.files import config_file
from hrc_tree.geometry import min_jerk
from hrc_tree.motion import ONSET, HandMotion
from hrc_tree.person import PersonModel, ReachEstimate, ReachPriors
from hrc_tree.settings import FieldParser, boolean, choice, in_range, numbers, optional, vector

Vec3 = Tuple[float, float, float]
Track = Sequence[Tuple[float, np.ndarray]]   # (t, hand position) samples, oldest first
RULES = ("paper", "reach", "bayes")
_EPS = 1e-9  # m: shorter vectors have no direction


@dataclass(frozen=True)
class IntentionConfig:
    """Thresholds of the tracker (table frame, metres, seconds)."""

    home_centre: Optional[Vec3] = None  # if set (with home_radius > 0): no episode starts inside it
    home_radius: float = 0.0           # m
    onset_distance: float = 0.03       # m from the rest (at least 3 × the measured noise): a movement
    still_radius: float = 0.015        # m RMS (at least 2.2 × the noise) over still_time: at rest
    still_time: float = 0.25           # s
    reach_radius: float = 0.12         # m on the table plane: a rest this close has reached the object
    release_distance: float = 0.20     # m on the table plane: the hand this far has left the object
    withdraw_after: float = 1.5        # s at rest away from the Started object: withdrawn
    hand_lost_after: float = 0.2       # s without the hand seen: where it is is unknown (no object taken)
    issue_lapse: float = 3.0           # s: an open question not heard again for this long is over
    issue_hold: float = 60.0           # s: the longest a question holds a Started (the engine's issue_timeout)
    reaim_s: float = 0.1               # s another object must be the sole top to take the Started
    min_displacement: float = 0.02     # m from H0 before a frame is scored
    margin: float = 4.0                # Chance units (about frames) the leader must be ahead by
    margin_s: Optional[float] = 0.06   # if set, the margin in seconds instead (× frame_rate)
    frame_rate: float = 30.0           # Hz of the hand positions (used with margin_s and reaim_s)
    goal_tolerance: float = 0.03       # m: an object this close to its goal rests there
    tie_tolerance: float = 1e-9        # rule paper: SimScores this close to the highest tie
    rule: str = "bayes"                # paper | reach | bayes (measured in bench/intention.py)
    learn: bool = True                 # rule bayes: learn the person's reaches
    path_tolerance: float = 0.05       # m: rule reach, paths this much farther from the hand tie
    reach_noise: float = 0.01          # m: rule reach, noise of the hand's distance from rest
    reach_confidence: float = 9.0      # rule reach: fits within this many noise² of the best count
    reach_duration: Tuple[float, float] = (0.5, 3.0)   # s: rule reach, shortest and longest reach
    reach_slack: float = 0.08          # m: rule reach, slack on the reach length
    bayes_duration: Tuple[float, float] = (0.6, 2.0)   # s: rule bayes, a reach's shortest and longest
    bayes_profiles: Tuple[float, ...] = (0.5, 0.4, 0.3)   # rule bayes: velocity peaks (share of the reach)
    bayes_noise: float = 0.01          # m: the hand's noise per axis until it is measured at rest
    bayes_misfit: float = 0.004        # m: rule bayes, how far a person's path strays from the models
    bayes_noise_time: float = 0.0333   # s: rule bayes, the noise's correlation time (sample weights)
    bayes_grasp_offset: float = 0.04   # m: rule bayes, the hand stops this far short of the object
    bayes_grasp_spread: Tuple[float, float] = (0.03, 0.04)   # m: rule bayes, its spread along, across
    bayes_curve: float = 0.045         # m: rule bayes, spread of the lateral curve
    bayes_skew: float = 0.1            # rule bayes: spread of the profile's skew (a bump along the way, × its length)
    bayes_rest: float = 0.015          # m: rule bayes, spread of where the movement starts
    bayes_null: float = 0.3            # rule bayes: prior probability of a movement for no object
    bayes_null_spread: float = 0.4     # m: rule bayes, spread of where such a movement ends
    bayes_odds: float = 20.0           # rule bayes: hypotheses within this factor of the most likely tie
    bayes_two: float = 0.0             # rule bayes: prior share of reaches made of two submovements
    bayes_via_spread: float = 0.08     # m: rule bayes, spread of their intermediate point across the way
    bayes_pause: float = 0.0           # rule bayes: prior share of reaches whose progress pauses on the way
    bayes_stop_pause: float = 0.0      # rule bayes: prior share of the hand's stops that pause on the way

    def __post_init__(self) -> None:
        if self.rule not in RULES:
            raise ValueError("rule must be one of %s, got %r" % (", ".join(RULES), self.rule))
        if self.margin_frames() <= 0:
            raise ValueError("the Started margin must be > 0")
        for name in ("reach_duration", "bayes_duration"):
            short, long = getattr(self, name)
            if not 0 < short <= long:
                raise ValueError("%s must be [shortest, longest] with 0 < shortest <= longest" % name)
        if not self.bayes_profiles or not all(0.05 <= p <= 0.95 for p in self.bayes_profiles):
            raise ValueError("bayes_profiles must be one or more velocity peaks in [0.05, 0.95]")
        if not 0.0 <= self.bayes_stop_pause < 1.0:
            raise ValueError("bayes_stop_pause must be in [0, 1), got %g" % self.bayes_stop_pause)
        if self.bayes_two + self.bayes_pause >= 0.99:
            raise ValueError("bayes_two and bayes_pause together must be below 0.99 (the rest is the share of "
                             "single reaches), got %g + %g" % (self.bayes_two, self.bayes_pause))

    def margin_frames(self) -> float:
        """The Started margin in Chance units: margin_s × frame_rate if margin_s is set, else margin."""
        if self.margin_s is not None:
            return float(self.margin_s) * self.frame_rate
        return float(self.margin)

    def reaim_frames(self) -> int:
        """Frames another object must be the sole top to take the Started (at least 2)."""
        return max(2, int(math.ceil(self.reaim_s * self.frame_rate - 1e-9)))


@dataclass(frozen=True)
class ObjectStatusView:
    """The tracker's view of one object (the fields of hrc_tree/ObjectStatus.msg)."""

    object: str
    sim_score: float
    chance: float
    started: bool
    done: bool


@dataclass(frozen=True)
class Episode:
    """What a rule is given when a movement starts: the hand's samples from a little before the
    movement was detected (`track`, oldest first), where the hand rested (`rest`), when the
    movement was detected (`detected`), the measured noise (m per axis), the person's priors, and
    how likely each object is beforehand (a movement that resumes after a pause)."""

    track: Track
    rest: np.ndarray
    detected: float
    noise: float
    priors: ReachPriors
    objects: Optional[np.ndarray] = None   # prior probability of each object (None: all alike)


def paper_scores(h0: np.ndarray, hand: np.ndarray, objects: np.ndarray) -> np.ndarray:
    """SimScore_i = cos∠(O_i − H0, O_i − H_t) for every row O_i of `objects` (n×3).

    A vector shorter than 1 nm has no direction: its score is 1 (the hand is at the object).
    """
    a = objects - h0
    b = objects - hand
    na = np.sqrt(np.einsum("ij,ij->i", a, a))
    nb = np.sqrt(np.einsum("ij,ij->i", b, b))
    dot = np.einsum("ij,ij->i", a, b)
    degenerate = (na < _EPS) | (nb < _EPS)
    return np.where(degenerate, 1.0, dot / np.maximum(na * nb, _EPS * _EPS))


_PROFILE_POINTS = 257


def velocity_profiles(peaks: Sequence[float]) -> np.ndarray:
    """Tables (len(peaks) × 257) of the share done at τ = 0, 1/256, …, 1 for bell-shaped velocity
    profiles v(τ) ∝ τ^(α−1)·(1−τ)^(β−1) with α + β = 6 and the peak at `peak` = (α−1)/4. The peak
    0.5 is the minimum-jerk profile (α = β = 3); earlier peaks decelerate longer."""
    tau = np.linspace(0.0, 1.0, _PROFILE_POINTS)
    fine = np.linspace(0.0, 1.0, 16 * (_PROFILE_POINTS - 1) + 1)
    tables = []
    for peak in peaks:
        alpha = 1.0 + 4.0 * float(peak)
        beta = 6.0 - alpha
        density = fine ** (alpha - 1.0) * (1.0 - fine) ** (beta - 1.0)
        share = np.concatenate([[0.0], np.cumsum((density[1:] + density[:-1]) * 0.5)])
        tables.append(np.interp(tau, fine, share / share[-1]))
    return np.array(tables)


def _table_lookup(tables: np.ndarray, which: np.ndarray, tau: np.ndarray) -> np.ndarray:
    """tables[which, τ] with linear interpolation (τ clipped to [0, 1])."""
    position = np.clip(tau, 0.0, 1.0) * (tables.shape[1] - 1)
    low = np.minimum(position.astype(np.int64), tables.shape[1] - 2)
    frac = position - low
    return tables[which, low] * (1.0 - frac) + tables[which, low + 1] * frac


class PaperRule:
    """The paper's SimScore from H0, the rest position; scores within ``tie_tolerance`` of the
    highest tie."""

    cumulative = True   # Started goes by the Chance votes

    def __init__(self, config: IntentionConfig, episode: Episode) -> None:
        self.h0: np.ndarray = np.asarray(episode.rest, dtype=float)
        self.tolerance = config.tie_tolerance

    def update(self, hand: np.ndarray, t: float) -> None:
        """The paper's score has no memory."""

    def score(self, hand: np.ndarray, objects: np.ndarray) -> Tuple[np.ndarray, np.ndarray, float]:
        """(SimScore, rank) of each object and the rank of *no object* (-inf: none)."""
        sim = paper_scores(self.h0, hand, objects)
        return sim, sim, -math.inf


class ReachRule:
    """``rule: reach``: which straight reach from where the hand rested it is following, and how far.

    Rank_i = − the distance, on the table plane, from the hand to the straight path from the rest
    position to object i; ranks within ``path_tolerance`` of the best tie. Early on every path
    passes near the hand and all tie; an object off the hand's way falls behind as the hand moves.

    Objects in line are told apart by the length of the reach. The hand's distance from its rest
    position, d(t), is fitted with a minimum-jerk reach D·s((t − t0)/T) over a grid of onsets t0
    and durations T within ``reach_duration``; every fit whose squared residual is within
    ``reach_confidence`` × ``reach_noise``² of the best one bounds the length D. While the hand
    speeds up, D and T trade off and only the shortest length is known; the longest closes in once
    the hand slows down. An object farther than ``reach_slack`` outside these bounds does not fit:
    it gets no Chance in that frame. SimScore_i = exp(−distance / path_tolerance), 0 if it does not fit.
    """

    _T0_STEP = 0.04     # s: grid of onsets
    _T_STEP = 0.1       # s: grid of durations
    cumulative = True   # Started goes by the Chance votes

    def __init__(self, config: IntentionConfig, episode: Episode) -> None:
        track = episode.track
        self.origin: np.ndarray = np.asarray(episode.rest, dtype=float)[:2]
        self.tolerance = config.path_tolerance
        self.slack = config.reach_slack
        self._spread = config.reach_confidence * config.reach_noise ** 2
        short, long = config.reach_duration
        durations = np.arange(short, long + 1e-9, self._T_STEP)
        first = track[0][0] if track else episode.detected
        onsets = np.arange(first - short, episode.detected + 1e-9, self._T0_STEP)
        grid_t0, grid_t = np.meshgrid(onsets, durations)
        self._t0 = grid_t0.ravel()
        self._inv_t = 1.0 / grid_t.ravel()
        # least squares of every grid fit, kept as running sums over the samples
        self._sd = np.zeros(self._t0.size)      # Σ s·d
        self._ss = np.zeros(self._t0.size)      # Σ s²
        self._dd = 0.0                          # Σ d²
        self._keep = long + 1.0                 # s of samples fitted: a hovering hand does not pile up
        self._samples: Deque[Tuple[float, float, np.ndarray]] = deque()   # (t, d, s over the grid)
        for t, position in track:
            self.update(position, t)

    def update(self, hand: np.ndarray, t: float) -> None:
        """One more sample of the hand's distance d from its rest position."""
        gap = hand[:2] - self.origin
        d = math.sqrt(float(gap @ gap))
        s = min_jerk((t - self._t0) * self._inv_t)
        self._samples.append((t, d, s))
        self._sd += s * d
        self._ss += s * s
        self._dd += d * d
        while t - self._samples[0][0] > self._keep:
            _, d, s = self._samples.popleft()
            self._sd -= s * d
            self._ss -= s * s
            self._dd -= d * d

    def reach_bounds(self) -> Tuple[float, float]:
        """The shortest and the longest reach length D that fit the distances so far."""
        length = self._sd / np.maximum(self._ss, 1e-12)
        rss = self._dd - length * self._sd
        fits = length[rss <= rss.min() + self._spread]
        return float(fits.min()), float(fits.max())

    def score(self, hand: np.ndarray, objects: np.ndarray) -> Tuple[np.ndarray, np.ndarray, float]:
        """(SimScore, rank) of each object (-inf: it gets no Chance) and the rank of *no object*."""
        path = objects[:, :2] - self.origin
        length = np.sqrt(np.einsum("ij,ij->i", path, path))
        h = hand[:2] - self.origin
        along = np.clip((path @ h) / np.maximum(length * length, _EPS), 0.0, 1.0)
        off = path * along[:, None] - h
        distance = np.sqrt(np.einsum("ij,ij->i", off, off))
        low, high = self.reach_bounds()
        fits = (length >= low - self.slack) & (length <= high + self.slack)
        return (np.where(fits, np.exp(-distance / self.tolerance), 0.0),
                np.where(fits, -distance, -np.inf), -math.inf)


def _gauss3(a11: np.ndarray, a12: np.ndarray, a13: np.ndarray, a22: np.ndarray, a23: np.ndarray,
            a33: np.ndarray, b1: np.ndarray, b2: np.ndarray,
            b3: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """For the symmetric 3×3 precision A (its six entries) and the vector b, element-wise:
    (bᵀA⁻¹b, log det A, and components 2 and 3 of A⁻¹b)."""
    c11 = a22 * a33 - a23 * a23
    c12 = a13 * a23 - a12 * a33
    c13 = a12 * a23 - a13 * a22
    c22 = a11 * a33 - a13 * a13
    c23 = a12 * a13 - a11 * a23
    c33 = a11 * a22 - a12 * a12
    det = a11 * c11 + a12 * c12 + a13 * c13
    m1 = (c11 * b1 + c12 * b2 + c13 * b3) / det
    m2 = (c12 * b1 + c22 * b2 + c23 * b3) / det
    m3 = (c13 * b1 + c23 * b2 + c33 * b3) / det
    return b1 * m1 + b2 * m2 + b3 * m3, np.log(det), m2, m3


def _log_normal(x: Any, mean: Any, var: Any) -> Any:
    """log N(x; mean, var), elementwise."""
    return -0.5 * (x - mean) ** 2 / var - 0.5 * np.log(2 * math.pi * var)


def _logsumexp(values: np.ndarray, axis: int = 0) -> np.ndarray:
    top = values.max(axis=axis)
    return top + np.log(np.exp(values - np.expand_dims(top, axis)).sum(axis=axis))


class _Family:
    """One family of :class:`BayesRule`'s reach hypotheses: a grid of timings (each with an onset)
    and, per sample, three basis functions of the path on each axis, z = m·δ + g·G + b·X (δ where
    the movement starts off the rest, G where it stops, X the family's third term), with the
    weighted sums of their products that the Gaussian integrals need."""

    def __init__(self, onsets: np.ndarray, per_onset: int, t0: np.ndarray, log_prior: np.ndarray,
                 bases: Callable[[float], Tuple[np.ndarray, np.ndarray, np.ndarray]], along_path: bool) -> None:
        self.along_path = along_path    # X is the reach's skew and curve (else an intermediate point)
        self.onsets = onsets
        self.per_onset = per_onset
        self.t0 = t0                    # each hypothesis's onset (rows: onset-major)
        self.log_prior = log_prior
        self.bases = bases
        self.alive: np.ndarray = np.ones(onsets.size, dtype=bool)
        n = t0.size
        self.mm, self.mg, self.mb = np.zeros(n), np.zeros(n), np.zeros(n)     # Σ w·m², Σ w·m·g, …
        self.gg, self.gb, self.bb = np.zeros(n), np.zeros(n), np.zeros(n)
        self.mz, self.gz, self.bz = np.zeros((n, 2)), np.zeros((n, 2)), np.zeros((n, 2))   # Σ w·m·z, …

    def update(self, weight: float, t: float, z: np.ndarray) -> None:
        """Add one sample z (off the rest) at time t with weight `weight`."""
        m, g, b = self.bases(t)
        wm, wg, wb = weight * m, weight * g, weight * b
        self.mm += wm * m
        self.mg += wm * g
        self.mb += wm * b
        self.gg += wg * g
        self.gb += wg * b
        self.bb += wb * b
        self.mz += wm[:, None] * z[None, :]
        self.gz += wg[:, None] * z[None, :]
        self.bz += wb[:, None] * z[None, :]

    def products(self, rows: np.ndarray) -> Tuple[np.ndarray, ...]:
        """Σ w·m², Σ w·m·g, Σ w·m·b, Σ w·g², Σ w·g·b, Σ w·b² of the hypotheses `rows`."""
        return tuple(x[rows] for x in (self.mm, self.mg, self.mb, self.gg, self.gb, self.bb))

    def active(self, last_t: float) -> np.ndarray:
        """The hypotheses scored: their onset at or before the last sample, and not pruned."""
        onsets = max(1, int(np.searchsorted(self.onsets, last_t, side="right")))
        alive = np.nonzero(self.alive[:onsets])[0]
        return (alive[:, None] * self.per_onset + np.arange(self.per_onset)[None, :]).ravel()

    def prune(self, rows: np.ndarray, best: np.ndarray, floor: float) -> None:
        """Onsets whose every hypothesis (best: per row) is below `floor` are dropped for good: their
        misfit only grows with more samples."""
        onset = rows // self.per_onset
        top = np.full(self.alive.size, -np.inf)
        np.maximum.at(top, onset, best)
        scored = np.unique(onset)
        self.alive[scored] &= top[scored] >= floor


class BayesRule:
    """``rule: bayes``: the posterior of each object being the reach's goal, and of *no object*,
    from reach models fitted to the hand's path on the table plane.

    Hypothesis (object i, onset t0, duration T, velocity profile p): with z = hand − r̂ (r̂ where the
    hand rested) and s = p((t − t0)/T) the share of the reach done, the hand follows

        z(t) = (1 − s)·δ + s·(L_i + a)·u_i + s·q·n_i + sin(π·s)·(k·u_i + c·n_i)

    u_i the unit vector from r̂ towards object i, n_i its normal, L_i the distance; δ: where the
    movement starts, off r̂; a, q: where the hand stops, along and across the approach; c: the lateral
    curve; k: a skew of the velocity profile (the hand ahead of or behind its bell mid-way). The
    profiles are bells with their velocity peak at each of ``bayes_profiles`` (0.5: minimum-jerk).
    δ, a, q, c and k are Gaussian (``bayes_rest``; the person's priors, a person never measured:
    a mean of −``bayes_grasp_offset`` with ``bayes_grasp_spread``, ``bayes_curve``, ``bayes_skew`` ×
    L_i). The hand is seen with Gaussian noise (the noise measured at rest and ``bayes_misfit`` in
    quadrature), each sample weighted by the share of ``bayes_noise_time`` it covers. The parameters
    enter linearly, so the evidence of a hypothesis is a closed-form Gaussian integral over a few
    running sums. t0 runs over a grid from 0.6 s before the movement was detected to 1 s after, T over
    ``bayes_duration`` (log-spaced, weighted by the person's durations), p by the person's profiles.

    Opt-in (``bayes_two`` > 0, measured in bench/README: fewer wrong Started, later Started): a share
    ``bayes_two`` of the reaches is made of two submovements (a first one towards an
    intermediate point P, then a second one from P to the stop, superposed on the first or after a
    pause: a via point round an obstacle, a correction, a hesitation)::

        z(t) = (1 − s₁)·δ + (s₁ − s₂)·P + s₂·((L_i + a)·u_i + q·n_i)

    s₁ = minimum-jerk((t − t0)/T₁), s₂ = minimum-jerk((t − t0 − r·T₁)/T₂): T₁ and T₂ over
    _SUB_DURATIONS, the second starting at r ∈ _SUB_STARTS of the first (r < 1: superposed, r > 1: a
    pause). P is Gaussian around the middle of the way (_VIA_ALONG × L_i along it, ``bayes_via_spread``
    across), so a path that first heads elsewhere still tells its target once it turns towards it.

    Opt-in (``bayes_pause`` > 0, measured in bench/README): a share ``bayes_pause`` of the reaches
    pauses or slows down on the way: the single reach's own path (its stop, skew and curve), with
    s = α·minimum-jerk((t − t0)/T₁) + (1 − α)·minimum-jerk((t − t0 − r·T₁)/T₂): α ∈ _PAUSE_SHARES of
    the way, then the rest, T₁ and T₂ over _PAUSE_DURATIONS, r ∈ _PAUSE_STARTS. A hand that stops a
    share of the way to a far object then reads as a pause on the way to it, not only as a stop
    short of an object nearer.

    *No object* (a return, a fidget): the movement ends anywhere (``bayes_null_spread`` around the
    rest) and bows either way (or passes any intermediate point, in the same share of two
    submovements; or pauses on the way, in the same share of pauses); once the person's rest
    places are learned (where their movements for no object came to rest,
    :meth:`hrc_tree.person.PersonModel.rest_places`), mostly there; its prior is ``bayes_null``.
    When even the best hypothesis fits the path worse than the noise (χ² per degree of freedom
    κ > 1), the likelihood is tempered by 1/κ: a path none of the models follows is weaker evidence
    than its frames' count.
    SimScore_i = P(i | path); rank = log P(i | path), the rank of *no object* log P(none | path);
    hypotheses within a factor ``bayes_odds`` of the most likely one tie. The person's reach is
    learned from the single-submovement hypotheses (:meth:`estimate`).
    """

    _T0_STEP = 0.04     # s: grid of onsets
    _T0_LEAD = 0.6      # s: onsets considered before the movement was detected
    _T0_AFTER = 1.0     # s: and after
    _T_RATIO = 1.08     # successive durations of the grid
    _PRUNE = 25.0       # nats below the best: an onset that far behind is dropped
    _SUB_T0_STEP = 0.08                       # s: onsets of the two-submovement hypotheses
    _SUB_DURATIONS = (0.3, 0.48, 0.75, 1.2)   # s: each submovement's duration
    _SUB_STARTS = (0.4, 0.6, 0.8, 1.0, 1.3, 1.7)   # the second's start, × the first's duration
    _VIA_ALONG = (0.5, 0.3)                   # the intermediate point along the way: mean, sd (× L_i)
    _PAUSE_SHARES = (0.25, 0.5, 0.75)         # the share of the way before a pause
    _PAUSE_DURATIONS = (0.3, 0.48, 0.75)      # s: each submovement's duration
    _PAUSE_STARTS = (0.8, 1.1, 1.5, 2.0)      # the second's start, × the first's duration
    _PAUSE_WAY = (0.2, 0.8)                   # where a stop on the way may be a pause (share of it)
    cumulative = False  # the posterior already sums the evidence: Started goes by it alone

    def __init__(self, config: IntentionConfig, episode: Episode) -> None:
        self.origin: np.ndarray = np.asarray(episode.rest, dtype=float)[:2]
        self.tolerance = math.log(config.bayes_odds)
        noise2 = episode.noise ** 2 + config.bayes_misfit ** 2
        self._inv_noise2 = 1.0 / noise2
        priors = episode.priors
        self.priors = priors
        self._prior_rest = config.bayes_rest ** -2
        self._prior_null_end = config.bayes_null_spread ** -2
        self._prior_via = config.bayes_via_spread ** -2
        # where a movement for no object ends (off the rest, per axis): anywhere around the rest, or,
        # once the person's rest places are learned, mostly there
        wide = (np.zeros(2), np.full(2, self._prior_null_end))
        if priors.rests is None:
            self._null_ends = [(0.0,) + wide]
        else:
            (mean, sd, share) = priors.rests
            self._null_ends = [(math.log(1.0 - share),) + wide,
                               (math.log(share), np.asarray(mean, dtype=float) - self.origin,
                                np.asarray(sd, dtype=float) ** -2)]
        self._log_null = math.log(config.bayes_null) if config.bayes_null > 0 else -math.inf
        self._stop_pause = config.bayes_stop_pause
        self._log_object = math.log(max(1.0 - config.bayes_null, 1e-12))
        self._tables = velocity_profiles(config.bayes_profiles)
        self._noise_time = config.bayes_noise_time
        self._last_t: Optional[float] = None
        self._sw = 0.0                  # Σ w
        self._wz = np.zeros(2)          # Σ w·z
        self._wzz = np.zeros((2, 2))    # Σ w·z·zᵀ
        self._objects: Optional[np.ndarray] = None
        self._object_prior = episode.objects
        self.kappa = 1.0                # the last score's misfit (see misfit)
        two, pause = config.bayes_two, config.bayes_pause
        self.single = self._single_family(config, episode, math.log(1.0 - two - pause))
        self.families = [self.single]
        if two > 0:
            self.families.append(self._two_family(episode, math.log(two)))
        if pause > 0:
            self.families.append(self._pause_family(episode, math.log(pause)))
        for t, position in episode.track:
            self.update(np.asarray(position, dtype=float), t)

    def _single_family(self, config: IntentionConfig, episode: Episode, log_share: float) -> _Family:
        """Single-submovement reaches: onset × duration × velocity profile."""
        short, long = config.bayes_duration
        count = max(1, int(round(math.log(long / short) / math.log(self._T_RATIO))) + 1)
        durations = np.geomspace(short, long, count) if count > 1 else np.array([short])
        self.durations = durations
        n_profiles = len(config.bayes_profiles)
        onsets = np.arange(episode.detected - self._T0_LEAD, episode.detected + self._T0_AFTER + 1e-9,
                           self._T0_STEP)
        self.onsets = onsets
        grid_t0, grid_t, grid_k = np.meshgrid(onsets, durations, np.arange(n_profiles), indexing="ij")
        t0 = grid_t0.ravel()
        inv_t = 1.0 / grid_t.ravel()
        self._log_t = np.log(grid_t.ravel())
        self._k = k = grid_k.ravel()
        per_onset = count * n_profiles
        priors = episode.priors
        log_weight_t = np.log(np.maximum(priors.duration_weights(list(durations)), 1e-300))
        log_weight_k = np.log(np.maximum(np.asarray(priors.profiles if len(priors.profiles) == n_profiles
                                                    else [1.0] * n_profiles), 1e-300))
        log_prior = (log_weight_t[:, None] + log_weight_k[None, :]).ravel()[
            np.tile(np.arange(per_onset), onsets.size)] - math.log(onsets.size) + log_share
        tables = self._tables

        def bases(t: float) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
            s = _table_lookup(tables, k, (t - t0) * inv_t)
            return 1.0 - s, s, np.sin(math.pi * s)

        return _Family(onsets, per_onset, t0, log_prior, bases, along_path=True)

    def _two_step_grid(self, episode: Episode, log_share: float, durations: Sequence[float],
                       starts: Sequence[float], shares: Sequence[float] = (1.0,)) -> Tuple[Any, ...]:
        """Timings of two submovements, onset × share × the first's duration × the second's start ×
        its duration (rows onset-major): (onsets, t0, share, 1/T₁, the second's start, 1/T₂, the
        log prior of each, rows per onset)."""
        onsets = np.arange(episode.detected - self._T0_LEAD, episode.detected + self._T0_AFTER + 1e-9,
                           self._SUB_T0_STEP)
        grid_t0, grid_a, grid_t1, grid_r, grid_t2 = np.meshgrid(onsets, shares, durations, starts, durations,
                                                                indexing="ij")
        t0, t1 = grid_t0.ravel(), grid_t1.ravel()
        return (onsets, t0, grid_a.ravel(), 1.0 / t1, t0 + grid_r.ravel() * t1, 1.0 / grid_t2.ravel(),
                np.full(t0.size, log_share - math.log(t0.size)), t0.size // onsets.size)

    def _two_family(self, episode: Episode, log_share: float) -> _Family:
        """Two-submovement reaches: onset × the first's duration × the second's start × its duration."""
        onsets, t0, _, inv_t1, start2, inv_t2, log_prior, per_onset = self._two_step_grid(
            episode, log_share, self._SUB_DURATIONS, self._SUB_STARTS)

        def bases(t: float) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
            s1 = min_jerk((t - t0) * inv_t1)
            s2 = min_jerk((t - start2) * inv_t2)
            return 1.0 - s1, s2, s1 - s2

        return _Family(onsets, per_onset, t0, log_prior, bases, along_path=False)

    def _pause_family(self, episode: Episode, log_share: float) -> _Family:
        """Reaches whose progress pauses: along the single reach's own path (its stop, skew and curve),
        a first submovement covers a share α of the way, a second one the rest; onset × α × the
        first's duration × the second's start × its duration."""
        onsets, t0, share, inv_t1, start2, inv_t2, log_prior, per_onset = self._two_step_grid(
            episode, log_share, self._PAUSE_DURATIONS, self._PAUSE_STARTS, self._PAUSE_SHARES)

        def bases(t: float) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
            s = share * min_jerk((t - t0) * inv_t1) + (1.0 - share) * min_jerk((t - start2) * inv_t2)
            return 1.0 - s, s, np.sin(math.pi * s)

        return _Family(onsets, per_onset, t0, log_prior, bases, along_path=True)

    def update(self, hand: np.ndarray, t: float) -> None:
        """One more sample of the hand on the table plane, weighted by the share of a noise
        correlation time it covers (faster cameras see the same errors more often)."""
        weight = 1.0 if self._last_t is None else min(1.0, max(t - self._last_t, 0.0) / self._noise_time)
        self._last_t = t
        z = hand[:2] - self.origin
        self._sw += weight
        self._wz += weight * z
        self._wzz += weight * np.outer(z, z)
        for family in self.families:
            family.update(weight, t, z)

    def _third_prior(self, family: _Family, length: np.ndarray) -> Tuple[np.ndarray, np.ndarray, float, float]:
        """The prior of a family's third term per object: (mean, precision) along the way, across it."""
        if family.along_path:           # the skew (× L_i) and the curve
            (mean_k, sd_k), (mean_c, sd_c) = self.priors.skew, self.priors.curve
            return mean_k * length, (sd_k * length) ** -2, mean_c, sd_c ** -2
        along, spread = self._VIA_ALONG  # the intermediate point
        return along * length, (spread * length) ** -2, 0.0, self._prior_via

    def _object_evidence(self, family: _Family, objects: np.ndarray, rows: np.ndarray) -> Dict[str, np.ndarray]:
        """For each active hypothesis of `family` × object: χ² of the best fit (with its prior's
        penalty) and the log normaliser (log evidence = −χ²/2 + normaliser), and the posterior means
        of the stop (along, across) and the third term (along: `third_u`, across: `third_n`)."""
        w = self._inv_noise2
        priors = self.priors
        (mean_a, sd_a), (mean_q, sd_q) = priors.stop_along, priors.stop_across
        pa, pq, pr = sd_a ** -2, sd_q ** -2, self._prior_rest
        path = objects[:, :2] - self.origin
        length = np.linalg.norm(path, axis=1)
        u = np.where(length[:, None] > _EPS, path / np.maximum(length, _EPS)[:, None], np.array([1.0, 0.0]))
        normal = np.stack([-u[:, 1], u[:, 0]], axis=1)
        mm, mg, mb, gg, gb, bb = (x[:, None] for x in family.products(rows))
        mzu, mzn = family.mz[rows] @ u.T, family.mz[rows] @ normal.T        # (hyp, objects)
        gzu, gzn = family.gz[rows] @ u.T, family.gz[rows] @ normal.T
        bzu, bzn = family.bz[rows] @ u.T, family.bz[rows] @ normal.T
        zuzu = np.einsum("ij,jk,ik->i", u, self._wzz, u)
        znzn = np.einsum("ij,jk,ik->i", normal, self._wzz, normal)
        L = length[None, :]
        mean_u, p_u, mean_n, p_n = self._third_prior(family, L)
        # along u: e = z_u − L·g = m·δ_u + g·a + b·X_u
        q_u = zuzu - 2.0 * L * gzu + L * L * gg                               # Σ w·e²
        quad_u, det_u, post_a, post_u = _gauss3(w * mm + pr, w * mg, w * mb, w * gg + pa, w * gb, w * bb + p_u,
                                                w * (mzu - L * mg), w * (gzu - L * gg) + pa * mean_a,
                                                w * (bzu - L * gb) + p_u * mean_u)
        chi2 = w * q_u + pa * mean_a ** 2 + p_u * mean_u * mean_u - quad_u
        log_norm = -0.5 * det_u + 0.5 * np.log(pr * pa * p_u)
        # across u: z_n = m·δ_n + g·q + b·X_n
        quad_n, det_n, post_q, post_n = _gauss3(w * mm + pr, w * mg, w * mb, w * gg + pq, w * gb, w * bb + p_n,
                                                w * mzn, w * gzn + pq * mean_q, w * bzn + p_n * mean_n)
        chi2 += w * znzn + pq * mean_q ** 2 + p_n * mean_n ** 2 - quad_n
        log_norm += -0.5 * det_n + 0.5 * math.log(pr * pq * p_n)
        return {"chi2": chi2, "log_norm": log_norm, "along": post_a, "across": post_q, "third_u": post_u,
                "third_n": post_n, "length": L}

    def _null_evidence(self, family: _Family, rows: np.ndarray, end: np.ndarray,
                       end_precision: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """χ² and log normaliser of *no object* per active hypothesis of `family`, its movement
        ending around `end` (off the rest, per axis) with `end_precision`: per axis z = m·δ + g·E
        + b·C (C: the curve, or an intermediate point anywhere around the rest)."""
        w = self._inv_noise2
        pr = self._prior_rest
        pc = self.priors.curve[1] ** -2 if family.along_path else self._prior_null_end
        mm, mg, mb, gg, gb, bb = family.products(rows)
        chi2 = np.zeros(rows.size)
        log_norm = np.zeros(rows.size)
        for axis in (0, 1):
            pe, me = float(end_precision[axis]), float(end[axis])
            quad, det, _, _ = _gauss3(w * mm + pr, w * mg, w * mb, w * gg + pe, w * gb, w * bb + pc,
                                      w * family.mz[rows, axis], w * family.gz[rows, axis] + pe * me,
                                      w * family.bz[rows, axis])
            chi2 += w * self._wzz[axis, axis] + pe * me * me - quad
            log_norm += -0.5 * det + 0.5 * math.log(pr * pe * pc)
        return chi2, log_norm

    def _tempered(self, family: _Family, chi2: np.ndarray, log_norm: np.ndarray, kappa: float,
                  rows: np.ndarray) -> np.ndarray:
        """log evidence + log prior of each hypothesis, the likelihood tempered by 1/kappa."""
        log_prior = family.log_prior[rows]
        return (-0.5 * chi2 + log_norm) / kappa + (log_prior[:, None] if chi2.ndim == 2 else log_prior)

    def misfit(self, chi2_min: float) -> float:
        """How much worse than the noise the best hypothesis fits: χ²/dof of it, at least 1. The
        likelihood is tempered by it (a person's path that none of the models follows closely is
        evidence of less than its frames' count)."""
        dof = max(1.0, 2.0 * self._sw - 6.0)
        return max(1.0, chi2_min / dof)

    def score(self, hand: np.ndarray, objects: np.ndarray) -> Tuple[np.ndarray, np.ndarray, float]:
        """(SimScore, rank) of each object and the rank of *no object*."""
        if self._last_t is None:
            flat = np.full(len(objects), 1.0 / len(objects))
            return flat, np.log(flat), -math.inf
        self._objects = objects.copy()
        fits = []
        for family in self.families:
            rows = family.active(self._last_t)
            if rows.size == 0:          # every onset of this family pruned
                continue
            nulls = [(log_share, self._null_evidence(family, rows, end, precision))
                     for log_share, end, precision in self._null_ends]
            fits.append((family, rows, self._object_evidence(family, objects, rows), nulls))
        kappa = self.misfit(min(min([float(fit["chi2"].min())] + [float(chi2.min()) for _, (chi2, _) in nulls])
                                for _, _, fit, nulls in fits))
        self.kappa = kappa
        per_object, null_parts, bests = [], [], []
        for family, rows, fit, nulls in fits:
            each = self._tempered(family, fit["chi2"], fit["log_norm"], kappa, rows)
            null_each = _logsumexp(np.array([log_share + self._tempered(family, chi2, norm, kappa, rows)
                                             for log_share, (chi2, norm) in nulls]), axis=0)
            bests.append(np.maximum(each.max(axis=1), null_each))
            per_object.append(_logsumexp(each, axis=0))
            null_parts.append(float(_logsumexp(null_each)))
        floor = max(float(best.max()) for best in bests) - self._PRUNE
        for (family, rows, _, _), best in zip(fits, bests):
            family.prune(rows, best, floor)
        objects_log = _logsumexp(np.array(per_object), axis=0)
        if self._object_prior is not None and len(self._object_prior) == len(objects):
            objects_log += self._log_object + np.log(np.maximum(self._object_prior, 1e-12))
        else:
            objects_log += self._log_object - math.log(len(objects))
        null = float(_logsumexp(np.array(null_parts))) + self._log_null
        everything = np.append(objects_log, null)
        log_post = everything - float(_logsumexp(everything))
        return np.exp(log_post[:-1]), log_post[:-1], float(log_post[-1])

    def stop_posterior(self, stop: np.ndarray, objects: np.ndarray, candidates: np.ndarray,
                       heading: Optional[np.ndarray] = None) -> np.ndarray:
        """P(object | where the hand came to rest) for each object (0 for non-candidates), whatever
        the path was: the stop against each object's stop prior (along and across the way from the
        rest), *no object* ending anywhere (``bayes_null_spread``). For a path no hypothesis follows
        (a re-aim: first for one object, then another), where the hand stopped still tells.

        With ``bayes_stop_pause`` > 0 and `heading` (the path's posterior of each object), the stop
        may also be a pause on the way (that share of the stops, less *no object*'s): the hand rests
        somewhere in the middle of the way (_PAUSE_WAY of it) to an object the path headed for, off
        the straight way by the person's curve. A stop there names a nearer object less surely."""
        priors = self.priors
        (mean_a, sd_a), (mean_q, sd_q) = priors.stop_along, priors.stop_across
        noise2 = 1.0 / self._inv_noise2
        path = objects[:, :2] - self.origin
        length = np.maximum(np.linalg.norm(path, axis=1), _EPS)
        u = path / length[:, None]
        n = np.stack([-u[:, 1], u[:, 0]], axis=1)
        off = stop[:2] - objects[:, :2]
        var_a, var_q = sd_a ** 2 + noise2, sd_q ** 2 + noise2
        along, across = np.einsum("ij,ij->i", off, u), np.einsum("ij,ij->i", off, n)
        log_p = _log_normal(along, mean_a, var_a) + _log_normal(across, mean_q, var_q)
        count = int(np.count_nonzero(candidates))
        log_p = np.where(candidates, log_p + self._log_object - math.log(max(count, 1)), -np.inf)
        gap = stop[:2] - self.origin
        ends = []
        for log_share, end, precision in self._null_ends:
            var_e = 1.0 / precision + noise2
            ends.append(log_share - float(np.sum((gap - end) ** 2 / (2 * var_e)))
                        - 0.5 * float(np.sum(np.log(2 * math.pi * var_e))))
        log_null = self._log_null + float(_logsumexp(np.array(ends)))
        if self._stop_pause > 0 and heading is not None and float(np.sum(heading)) > 0:
            log_p += math.log(1.0 - self._stop_pause)
            log_null = float(np.logaddexp(log_null, self._log_object + math.log(self._stop_pause)
                                          + self._log_pause_at(gap, u, n, length, heading, noise2)))
        top = max(float(log_p.max()), log_null)
        p = np.exp(log_p - top)
        return p / (p.sum() + math.exp(log_null - top))

    def _log_pause_at(self, gap: np.ndarray, u: np.ndarray, n: np.ndarray, length: np.ndarray,
                      heading: np.ndarray, noise2: float) -> float:
        """log density of a pause at `gap` (off the rest) on the way to an object drawn from
        `heading`: uniform along the middle of its way (_PAUSE_WAY), across it the curve's prior."""
        low, high = self._PAUSE_WAY
        share = (u @ gap) / length
        inside = (share >= low) & (share <= high) & (heading > 0)
        if not inside.any():
            return -math.inf
        mean_c, sd_c = self.priors.curve
        log_each = (np.log(heading[inside] / np.sum(heading)) - np.log((high - low) * length[inside])
                    + _log_normal((n @ gap)[inside], mean_c * np.sin(math.pi * share[inside]), sd_c ** 2 + noise2))
        return float(_logsumexp(log_each))

    def estimate(self, target: int) -> Optional[ReachEstimate]:
        """The reach's duration, stop, curve and profiles, given that object `target` (an index into
        the objects of the last score) was its goal, as the single-submovement hypotheses see it;
        None before any score."""
        if self._objects is None or self._last_t is None:
            return None
        family = self.single
        rows = family.active(self._last_t)
        if rows.size == 0:              # all pruned (two submovements fitted better): every onset so far
            rows = np.arange(family.per_onset * max(1, int(np.searchsorted(family.onsets, self._last_t,
                                                                           side="right"))))
        fit = self._object_evidence(family, self._objects, rows)
        log_ev = self._tempered(family, fit["chi2"][:, target], fit["log_norm"][:, target], self.kappa, rows)
        p = np.exp(log_ev - float(_logsumexp(log_ev)))
        profiles = np.bincount(self._k[rows], weights=p, minlength=self._tables.shape[0])
        return ReachEstimate(duration=float(math.exp(p @ self._log_t[rows])),
                             stop_along=float(p @ fit["along"][:, target]),
                             stop_across=float(p @ fit["across"][:, target]),
                             curve=float(p @ fit["third_n"][:, target]),
                             skew=float(p @ (fit["third_u"] / np.maximum(fit["length"], _EPS))[:, target]),
                             profiles=tuple(float(v) for v in profiles))


_RULES = {"paper": PaperRule, "reach": ReachRule, "bayes": BayesRule}

# tracker phases
_REST = "rest"          # no movement under way (or one that named nothing): nothing is scored
_MOVING = "moving"      # an episode: its frames are scored
_WITH = "with"          # the hand reached the Started object, or carries it
_TRACK_LEAD = 0.8       # s of samples before a detected movement given to the rule
_SETTLE_S = 1.0         # s at rest that end an episode that named no object
_RESTED_S = 0.5         # s still before a movement: where the hand was is a rest place (not a pause)
_RESUME_S = 1.5         # s: a movement this soon after the last one moved resumes it (a hesitation)
_RESUME_WEIGHT = 0.5    # the share of its prior a resumed movement takes from where the last was heading
_PAUSE_S = 0.75         # s still (still_time included): longer than a pause on the way (bayes_stop_pause)


class IntentionTracker:
    """The intention tracker of one person over a set of objects (see the module's doc)."""

    def __init__(self, objects: Mapping[str, Any], config: Optional[IntentionConfig] = None,
                 person: Optional[PersonModel] = None) -> None:
        """`objects`: name -> (start, goal), or name -> an object with .start and .goal; `person`:
        what is known of this person's reaches (learned as the tracker runs; a new one if None)."""
        if not objects:
            raise ValueError("the intention tracker needs at least one object")
        self.config = config or IntentionConfig()
        self.person = person if person is not None else PersonModel()
        self.learned = 0                # reaches learned by this tracker
        self.names: List[str] = list(objects)
        self._index = {name: i for i, name in enumerate(self.names)}
        starts, goals = [], []
        for name, spec in objects.items():
            start, goal = (spec.start, spec.goal) if hasattr(spec, "start") else spec
            starts.append(_point(start, "start of %s" % name))
            goals.append(_point(goal, "goal of %s" % name))
        self._start = np.array(starts)
        self._goal = np.array(goals)
        self._rule_class = _RULES[self.config.rule]
        self._margin = self.config.margin_frames()
        c = self.config
        home = None if c.home_centre is None else _point(c.home_centre, "home_centre")
        self._motion = HandMotion(c.still_radius, c.still_time, c.onset_distance, c.bayes_noise,
                                  home, c.home_radius)
        self.reset()

    # ------------------------------------------------------------------ inputs

    def reset(self) -> None:
        """Forget the task: objects back at their starts, nothing Started or Done, the hand unseen.
        What was learned of the person stays."""
        self._pos = self._start.copy()
        self._anchor = self._start.copy()          # where each object lies (see _check_taken)
        self._done: np.ndarray = np.zeros(len(self.names), dtype=bool)
        self._claim = -1
        self._lost = -1
        self._hand: Optional[np.ndarray] = None
        self._seen_at = -math.inf                  # when the hand was last seen
        self._hand_lost = False                    # objects moved while it was not seen (_check_taken)
        self._h0: Optional[np.ndarray] = None
        self._rule: Any = None
        self._reaimed = False
        self._lesson: Optional[ReachEstimate] = None
        self._stop_seen: Optional[float] = None     # the stop (its start) already looked at
        self._stop_final = False                    # and looked at again, past any pause (_PAUSE_S)
        self._heading: Optional[Tuple[float, np.ndarray]] = None   # (t, objects' posterior) while moving
        self._motion.reset()
        self._excluded: np.ndarray = np.zeros(len(self.names), dtype=bool)
        self._issues: Dict[str, Tuple[int, float, float]] = {}   # open questions: id -> (object, raised, heard)
        self._answered: Set[str] = set()                          # questions closed (a late repeat opens none)
        self._hold_end = np.full(len(self.names), -math.inf)      # when closed questions stopped holding each
        self._clear_scores()
        self._phase = _REST

    def update_objects(self, positions: Mapping[str, Sequence[float]], t: float) -> None:
        """New object positions (table frame) from the pose topic, stamped t (on the frames' clock: it
        tells whether the hand is still seen, see _check_taken). Names not in the task are ignored:
        the topic may carry other things."""
        for name, position in positions.items():
            i = self._index.get(name)
            if i is not None:
                self._pos[i] = _point(position, "position of %s" % name)
        self._check_taken(t)
        self._check_done()

    def update_hand(self, position: Optional[Sequence[float]], t: float) -> List[ObjectStatusView]:
        """One camera frame: the hand position (table frame), or None when no hand was seen."""
        if position is None:
            return self.status()
        hand = np.array(_point(position, "hand position"))
        self._hand = hand
        self._seen_at = t
        if self._hand_lost:                    # seen again: what is not at the hand now lies where it is,
            self._hand_lost = False            # and what moved meanwhile and is at it was taken (now: a
            far = np.linalg.norm(self._pos[:, :2] - hand[None, :2], axis=1) > self.config.reach_radius
            self._anchor[far] = self._pos[far]
            self._check_taken(t)               # carry may be fast, and the next poses see this hand late)
        event = self._motion.update(t, hand)
        if self._phase == _WITH:
            self._check_with(hand, t)
        elif event == ONSET and (self._phase == _REST or self._claim < 0):
            self._begin(t)                     # a new movement (an episode that named nothing ends)
        elif self._phase == _REST and self._claim >= 0 and not self._held(self._claim, t):
            self._claim = -1                   # held over a question, which is over: still elsewhere
        if self._phase == _MOVING:
            self._score_frame(hand, t)
            if not self._motion.moving:
                self._at_rest(hand, t)
        self._check_done()
        return self.status()

    def issue_open(self, issue_id: str, obj: str, t: float) -> None:
        """The robot's question `issue_id` to this person about `obj` is open at t (raised, or heard
        again: the robot repeats an open question every second). While it is, the hand resting
        elsewhere does not withdraw a Started on `obj`: the person stopped to listen. A question not
        heard again for ``issue_lapse`` is over, and none holds longer than ``issue_hold`` after it
        was raised. Names not in the task, and questions already answered, are ignored."""
        i = self._index.get(obj)
        if i is None or issue_id in self._answered:
            return
        known = self._issues.get(issue_id)
        self._issues[issue_id] = (i, t, t) if known is None else (i, known[1], max(known[2], t))

    def issue_closed(self, issue_id: str, t: float) -> None:
        """The question `issue_id` was answered at t: a Started on its object is withdrawn if the
        hand still rests elsewhere ``withdraw_after`` from then (the person may go on after the
        answer). An unknown id is ignored."""
        self._answered.add(issue_id)
        known = self._issues.pop(issue_id, None)
        if known is not None:
            i, raised, heard = known
            self._hold_end[i] = max(self._hold_end[i], min(t, self._hold_until(raised, heard)))

    def new_episode(self, t: float) -> None:
        """The person was sent elsewhere (a resolution they lost): the Started object is withdrawn
        and is not a candidate in the current movement and the next one."""
        lost, self._claim = self._claim, -1
        if lost < 0:
            return
        self._excluded[lost] = True
        self._lost = lost
        self._chance[lost] = 0.0
        self._lesson = None
        if self._phase == _WITH:
            self._phase = _REST

    # ------------------------------------------------------------------ outputs

    def status(self) -> List[ObjectStatusView]:
        """The current view of every object, in the order the objects were given."""
        return [ObjectStatusView(name, float(self._sim[i]), float(self._chance[i]), i == self._claim,
                                 bool(self._done[i])) for i, name in enumerate(self.names)]

    @property
    def started(self) -> Optional[str]:
        """The object this person is working on (Started and not Done), if any."""
        return self.names[self._claim] if self._claim >= 0 else None

    @property
    def h0(self) -> Optional[Vec3]:
        """Where the current episode's movement started (None between episodes)."""
        if self._h0 is None or self._phase != _MOVING:
            return None
        return (float(self._h0[0]), float(self._h0[1]), float(self._h0[2]))

    @property
    def noise(self) -> float:
        """The hand positions' noise per axis (m), as measured at rest."""
        return self._motion.noise

    # ------------------------------------------------------------------ episodes

    def _clear_scores(self) -> None:
        n = len(self.names)
        self._chance = np.zeros(n)
        self._sim = np.zeros(n)
        self._prev_top: np.ndarray = np.zeros(n, dtype=bool)
        self._null_chance = 0.0
        self._prev_null_top = False
        self._run_object, self._run = -1, 0

    def _begin(self, t: float) -> None:
        """A new episode: the hand started moving from where it rested."""
        c = self.config
        self._clear_scores()
        self._excluded[:] = False
        if self._lost >= 0:                    # the object a resolution took away: one more movement
            self._excluded[self._lost] = True
            self._lost = -1
        motion = self._motion
        assert motion.rest is not None             # an onset comes only after a rest was seen
        self._h0 = motion.rest.copy()
        priors = self.person.priors((-c.bayes_grasp_offset, c.bayes_grasp_spread[0]),
                                    (0.0, c.bayes_grasp_spread[1]), (0.0, c.bayes_curve), (0.0, c.bayes_skew),
                                    len(c.bayes_profiles))
        onset = motion.moved_at if motion.moved_at is not None else t
        carried = None
        if self._heading is not None and onset - self._heading[0] <= _RESUME_S:
            n = len(self.names)                # a pause, not a new reach: the heading carries over
            carried = _RESUME_WEIGHT * self._heading[1] + (1.0 - _RESUME_WEIGHT) / n
        self._heading = None
        track = [(ts, p) for ts, p in motion.recent(onset - _TRACK_LEAD) if ts < t]   # this frame: scored next
        episode = Episode(track, self._h0, onset, motion.noise, priors, carried)
        self._rule = self._rule_class(c, episode)
        self._learn_rest()
        self._reaimed = self._claim >= 0           # a reach resumed after a question's pause: not learned
        self._lesson = None
        self._stop_seen = motion.still_since
        self._stop_final = False
        self._phase = _MOVING

    def _learn_rest(self) -> None:
        """Where the movement just begun started is one of this person's rest places if the hand
        had rested there (_RESTED_S: not a pause) away from every object (reach_radius: a hand at
        an object may be about to take it)."""
        rest = self._motion.rest
        if not self.config.learn or not isinstance(self._rule, BayesRule) or rest is None:
            return
        if self._motion.rested_for < _RESTED_S:
            return
        if min(self._plane_distance(rest, i) for i in range(len(self.names))) <= self.config.reach_radius:
            return
        self.person.learn_rest(float(rest[0]), float(rest[1]))

    def _at_rest(self, hand: np.ndarray, t: float) -> None:
        """The hand is still during an episode: the reach is over, paused, or was not one."""
        still = self._motion.still_for(t)
        claim = self._claim
        stopped = self._motion.still_since
        first = stopped != self._stop_seen     # where the hand rests may tell: at once, unless it may be a
        final = (not first and not self._stop_final and self.config.bayes_stop_pause > 0
                 and still >= _PAUSE_S)        # pause on the way; then again once it is still too long for one
        if first or final:
            self._stop_seen, self._stop_final = stopped, final
            at = self._stop_object(pause=first)
            if at >= 0 and at != claim:
                self._reaimed = self._reaimed or claim >= 0
                self._claim = at               # (a Started elsewhere is withdrawn: it moves here)
                self._phase = _WITH
                agreed = self._sim[at] >= self._sim.max()   # the path's posterior led to it too
                self._lesson = self._estimate(at) if agreed else None
                return
        if claim >= 0 and self._plane_distance(hand, claim) <= self.config.reach_radius:
            self._phase = _WITH                # reached: what it teaches counts once it is Done
            self._lesson = self._estimate(claim)
        elif claim < 0:
            if still >= _SETTLE_S:
                self._end_episode()
        elif still >= self.config.withdraw_after:
            if not self._held(claim, t):
                self._claim = -1               # stopped elsewhere: the Started proved wrong
            self._end_episode()                # (held: the person listens; the next movement resumes it)

    def _hold_until(self, raised: float, heard: float) -> float:
        """Until when a question raised and last heard at these times holds a Started."""
        return min(heard + self.config.issue_lapse, raised + self.config.issue_hold)

    def _held(self, i: int, t: float) -> bool:
        """Whether a question about object i keeps its Started at t though the hand rests elsewhere:
        one is open, or one ended less than withdraw_after ago."""
        until = max([self._hold_end[i]] + [self._hold_until(raised, heard)
                                           for j, raised, heard in self._issues.values() if j == i])
        return t < until + self.config.withdraw_after

    def _stop_object(self, pause: bool) -> int:
        """The object the hand came to rest at, if the rule tells it from the stop alone with the
        odds a Started needs (with `pause`, the stop may also be a pause on the way to where the path
        headed: BayesRule.stop_posterior); else -1."""
        if not isinstance(self._rule, BayesRule) or self._motion.rest is None:
            return -1
        candidates = ~(self._done | self._excluded | self._at_goal())
        if not candidates.any():
            return -1
        p = self._rule.stop_posterior(self._motion.rest, self._pos, candidates, self._sim if pause else None)
        best = int(np.argmax(p))
        odds = self.config.bayes_odds
        return best if p[best] >= odds / (1.0 + odds) else -1

    def _check_with(self, hand: np.ndarray, t: float) -> None:
        """The hand was with the Started object: has it left it (without it)?"""
        if self._plane_distance(hand, self._claim) <= self.config.release_distance:
            return
        self._claim = -1                       # withdrawn: the person let it be
        if self._motion.moving:
            self._begin(t)
        else:
            self._end_episode()

    def _end_episode(self) -> None:
        self._clear_scores()
        self._rule = None
        self._lesson = None
        self._phase = _REST

    def _estimate(self, target: int) -> Optional[ReachEstimate]:
        """The reach just ended, as the rule saw it, if its target was `target` (None: nothing to
        learn: learning is off, the rule does not learn, or the reach was re-aimed or resumed)."""
        if not self.config.learn or self._reaimed or not isinstance(self._rule, BayesRule):
            return None
        return self._rule.estimate(target)

    def _plane_distance(self, hand: np.ndarray, i: int) -> float:
        gap = hand[:2] - self._pos[i, :2]
        return math.sqrt(float(gap @ gap))

    def _at_goal(self) -> np.ndarray:
        gap = self._pos - self._goal
        return np.einsum("ij,ij->i", gap, gap) <= self.config.goal_tolerance ** 2

    # ------------------------------------------------------------------ the rules

    def _score_frame(self, hand: np.ndarray, t: float) -> None:
        self._rule.update(hand, t)
        if float(np.linalg.norm(hand - self._h0)) < self.config.min_displacement:
            return
        candidates = ~(self._done | self._excluded | self._at_goal())
        if not candidates.any():
            return
        sim, rank, null = self._rule.score(hand, self._pos)
        self._sim = np.where(candidates, sim, 0.0)
        if self._motion.moving and not self._rule.cumulative and self._claim < 0:
            self._heading = (t, _posterior_among(rank, candidates))   # where the hand was heading
        best = max(float(rank[candidates].max()), null)
        if best == -np.inf:                    # no candidate fits this frame
            return
        tolerance = self._rule.tolerance
        top = candidates & (rank >= best - tolerance)
        null_top = null >= best - tolerance
        if np.count_nonzero(top) + null_top > 1:
            self._chance += np.where(top, np.where(self._prev_top, 2.0, 1.0), 0.0)
            self._null_chance += (2.0 if self._prev_null_top else 1.0) if null_top else 0.0
        else:
            self._chance += top
            self._null_chance += float(null_top)
        self._prev_top, self._prev_null_top = top, null_top
        sole = int(np.argmax(top)) if np.count_nonzero(top) == 1 and not null_top else -1
        if sole >= 0 and not self._rule.cumulative:  # a posterior: it must beat all the rest together
            rest = 1.0 - float(np.exp(rank[sole]))
            if rest > 0 and float(np.exp(rank[sole])) < math.exp(tolerance) * rest:
                sole = -1
        if sole >= 0 and sole != self._claim:      # frames in a row this object alone is on top
            self._run = self._run + 1 if sole == self._run_object else 1
            self._run_object = sole
        else:
            self._run_object, self._run = -1, 0
        if self._claim < 0:
            if self._rule.cumulative:              # the score has no memory: Chance votes count
                ranked = np.where(candidates, self._chance, -np.inf)
                lead = int(np.argmax(ranked))
                ranked[lead] = -np.inf
                runner_up = max(float(ranked.max()), self._null_chance, 0.0)
                if self._chance[lead] - runner_up >= self._margin:
                    self._claim = lead
            elif self._run >= self._margin:        # the posterior remembers: it decides
                self._claim = sole
                self._run_object, self._run = -1, 0
        elif self._run >= self.config.reaim_frames():    # on the way: a re-aim moves the Started
            self._claim, self._reaimed = sole, True
            self._run_object, self._run = -1, 0

    def _check_taken(self, t: float) -> None:
        """An object that left where it lay while the hand is at it (reach_radius) has been taken by
        this person: it is Started (the person carries it), whatever was Started before. Where an
        object lies is where it was last seen with the hand away from it (release_distance).

        While the hand has not been seen for ``hand_lost_after`` (the camera is dark, or the hand
        out of its view), where it is is unknown: nothing is taken and no object is re-anchored.
        When it is seen again, the objects that are not at it are re-anchored where they are; one
        that moved meanwhile and is at the hand has been taken."""
        hand = self._hand
        if hand is None:
            self._anchor = self._pos.copy()
            return
        if t - self._seen_at > self.config.hand_lost_after:
            self._hand_lost = True
            return
        distance = np.linalg.norm(self._pos[:, :2] - hand[None, :2], axis=1)
        away = distance > self.config.release_distance
        self._anchor[away] = self._pos[away]
        moved = np.linalg.norm(self._pos - self._anchor, axis=1) > self.config.goal_tolerance
        taken = moved & (distance <= self.config.reach_radius) & ~self._done & ~self._at_goal()
        if self._phase == _WITH:
            taken[self._claim] = False         # the object the hand is with: carried, as expected
        if not taken.any():
            return
        i = int(np.argmax(taken))
        lesson = self._estimate(i) if self._phase == _MOVING else None
        self._claim = i
        self._phase = _WITH
        self._lesson = lesson

    def _check_done(self) -> None:
        i = self._claim
        if i < 0:
            return
        gap = self._pos[i] - self._goal[i]
        if float(gap @ gap) <= self.config.goal_tolerance ** 2:
            self._done[i] = True
            self._claim = -1
            if self._lesson is not None:       # the target is known for sure: learn the reach
                self.person.learn(self._lesson)
                self.learned += 1
            self._end_episode()


def _point(value: Any, what: str) -> Vec3:
    try:
        x, y, z = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError("%s: expected (x, y, z) in metres, got %r" % (what, value)) from None
    if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(z)):
        raise ValueError("%s: coordinates must be finite, got %r" % (what, value))
    return (x, y, z)


# --------------------------------------------------------------------------- config file


def default_config_path() -> str:
    """config/intention.yaml of the checkout or of the installed package ('' if neither)."""
    return config_file("intention.yaml")


CONFIG_SECTIONS = ("hand", "intention")     # the sections of config/intention.yaml


INTENTION_FIELDS: Dict[str, FieldParser] = {
    "home_centre": optional(vector(3, in_range())),
    "home_radius": in_range(0.0),
    "onset_distance": in_range(0.0, low_open=True),
    "still_radius": in_range(0.0, low_open=True),
    "still_time": in_range(0.0, low_open=True),
    "reach_radius": in_range(0.0, low_open=True),
    "release_distance": in_range(0.0, low_open=True),
    "withdraw_after": in_range(0.0, low_open=True),
    "hand_lost_after": in_range(0.0, low_open=True),
    "issue_lapse": in_range(0.0, low_open=True),
    "issue_hold": in_range(0.0),
    "reaim_s": in_range(0.0, low_open=True),
    "min_displacement": in_range(0.0),
    "margin": in_range(0.0, low_open=True),
    "margin_s": optional(in_range(0.0, low_open=True)),
    "frame_rate": in_range(0.0, low_open=True),
    "goal_tolerance": in_range(0.0),
    "tie_tolerance": in_range(0.0),
    "rule": choice(RULES),
    "learn": boolean(),
    "path_tolerance": in_range(0.0, low_open=True),
    "reach_noise": in_range(0.0, low_open=True),
    "reach_confidence": in_range(0.0, low_open=True),
    "reach_duration": vector(2, in_range(0.0, low_open=True)),
    "reach_slack": in_range(0.0),
    "bayes_duration": vector(2, in_range(0.0, low_open=True)),
    "bayes_profiles": numbers(in_range(0.05, 0.95)),
    "bayes_noise": in_range(0.0, low_open=True),
    "bayes_misfit": in_range(0.0),
    "bayes_noise_time": in_range(0.0, low_open=True),
    "bayes_grasp_offset": in_range(),
    "bayes_grasp_spread": vector(2, in_range(0.0, low_open=True)),
    "bayes_curve": in_range(0.0, low_open=True),
    "bayes_skew": in_range(0.0, low_open=True),
    "bayes_rest": in_range(0.0, low_open=True),
    "bayes_null": in_range(0.0, 0.99),
    "bayes_null_spread": in_range(0.0, low_open=True),
    "bayes_odds": in_range(1.0),
    "bayes_two": in_range(0.0, 0.99),
    "bayes_via_spread": in_range(0.0, low_open=True),
    "bayes_pause": in_range(0.0, 0.99),
    "bayes_stop_pause": in_range(0.0, 0.99),
}


def load_intention_config(path: str) -> IntentionConfig:
    """The `intention:` section of a config file such as config/intention.yaml."""
    return settings.load_section(path, "intention", IntentionConfig(), INTENTION_FIELDS, CONFIG_SECTIONS)


def _posterior_among(rank: np.ndarray, candidates: np.ndarray) -> np.ndarray:
    """The objects' posterior from their log-scores, over the candidates only (0 elsewhere); a
    non-candidate's score, however high, is never exponentiated (it overflowed), and candidates that
    all score -inf share it evenly."""
    among = np.zeros(len(rank))
    ranks = rank[candidates]
    top = ranks.max()
    among[candidates] = np.exp(ranks - top) if np.isfinite(top) else 1.0
    return among / among.sum()
