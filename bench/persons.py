"""Simulated persons for the intention bench: five reach models, none of which a rule is built from.

Each model draws a person (hyperparameters at random) and that person's reaches. A reach's path on
the table plane is written as linear in some of its parameters given the others:

    hand (t) = mu(theta, t) + Phi(theta, t) · beta

theta (durations, timings) comes from the person's distributions through standard draws (normal or
uniform numbers), beta (where the hand stops, the curve, a via point) is Gaussian per reach with the
person's mean and spread — for model (a), hrc_tree.reach, the curve is uniform. The generator draws
theta and beta; the oracle (bench/oracle.py) integrates beta exactly and theta over quadrature points:
the person's own distribution (the person oracle), or one person of the model's population per point
(the model oracle). Every function here takes a person as a mapping of numbers or of arrays (one
person per quadrature point).

- (a) ``reach``:      hrc_tree.reach.random_reach with a ReachStyle drawn per person;
- (b) ``lognormal``:  a lognormal velocity profile (Plamondon): an early peak, a long deceleration;
- (c) ``via``:        two overlapping minimum-jerk submovements through a via point that passes
                      beside another object near the way (Flash & Hogan's via points);
- (d) ``hesitant``:   a pause or a slow-down midway (two submovements, the second after a gap);
- (e) ``reaim``:      heading for one object, then switching to another (Flash & Henis 1991: a second
                      submovement to the new target superimposed on the first).

The person's hand rests at varying places on their side of the table and fidgets there (1-3 cm),
or starts a reach where the last one ended. Times are seconds since the reach's onset; positions in
the table frame (metres).
"""

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from hrc_tree.geometry import min_jerk
from hrc_tree.reach import ReachStyle, random_reach

DURATION_RANGE = (0.6, 2.0)       # s: every person's reaches stay in it (the wide prior)
REST_BOX = ((0.40, 0.70), (-0.35, 0.35), (0.03, 0.20))   # where persons rest their hand
RETURN_SECONDS = (0.6, 1.0)       # s: a return from a goal to a rest place
RETURN_SHARE = 0.5                # of the movements that begin where a carry ended, the returns
NULL_SIGMAS = (0.25, 0.35, 0.45)  # the lognormal profiles of a movement for no object (null_terms)
OBSTACLE_NEAR = 0.15              # m: an object this close beside the way is gone round (model c)
Person = Dict[str, Any]           # name -> a number, or an array (one person per quadrature point)
Draws = Dict[str, np.ndarray]     # standard draws of theta, one per quadrature point
Traits = Optional[Callable[[np.random.Generator], Person]]    # draw_traits or wide_traits


def _erf(x: np.ndarray) -> np.ndarray:
    return np.frompyfunc(math.erf, 1, 1)(np.asarray(x, dtype=float)).astype(float)


def normal_cdf(x: np.ndarray) -> np.ndarray:
    """Φ(x) of the standard normal distribution, element-wise."""
    return 0.5 * (1.0 + _erf(np.asarray(x, dtype=float) / math.sqrt(2.0)))


def normal_quantiles(count: int) -> np.ndarray:
    """The standard normal's quantiles at (k + 0.5) / count (Newton steps on erf)."""
    y = 2.0 * (np.arange(count) + 0.5) / count - 1.0
    x = np.zeros(count)
    for _ in range(40):
        x -= (_erf(x) - y) / (2.0 / math.sqrt(math.pi) * np.exp(-x * x))
    return x


def _col(value: Any) -> Any:
    """A per-point array as a column (J×1) so that it broadcasts over frames; a number as is."""
    return np.asarray(value, dtype=float)[:, None] if np.ndim(value) else float(value)


def _frame(start: np.ndarray, point: np.ndarray) -> Tuple[np.ndarray, np.ndarray, float]:
    """Unit vector from start to point on the table plane, its left normal, and the distance."""
    gap = point[:2] - start[:2]
    length = float(np.linalg.norm(gap))
    u = gap / length if length > 1e-9 else np.array([1.0, 0.0])
    return u, np.array([-u[1], u[0]]), length


@dataclass
class Reach:
    """One simulated reach: its positions (t since the onset, …×3), its duration (the hand is at rest
    after it), the target, and for a re-aim the object first headed for."""

    target: int
    duration: float
    start: np.ndarray
    plane: Callable[[np.ndarray], np.ndarray]
    height: Callable[[np.ndarray], np.ndarray]
    first: int = -1

    def positions(self, t: np.ndarray) -> np.ndarray:
        t = np.clip(np.asarray(t, dtype=float), 0.0, self.duration)
        return np.concatenate([self.plane(t), self.height(t)[..., None]], axis=-1)

    @property
    def end(self) -> np.ndarray:
        return self.positions(np.array([self.duration]))[0]


@dataclass
class Terms:
    """The oracle's terms for one target hypothesis: J quadrature points, each with its log weight,
    the mean path mu (J×F×2), the basis Phi (J×F×2×L) at the frames' times, and the prior of beta:
    Gaussian (mean, sd; J×L), or for model (a) one uniform parameter on [low, high] (J each)."""

    log_weight: np.ndarray
    mu: np.ndarray
    phi: np.ndarray
    mean: np.ndarray
    sd: np.ndarray
    uniform: Optional[Tuple[np.ndarray, np.ndarray]] = None


# --------------------------------------------------------------------------- common person traits


def draw_traits(rng: np.random.Generator) -> Person:
    """What every model's person has: noise, fidget, dropouts, durations, stop, curve, lift."""
    return _traits(rng, (0.75, 1.6), 0.05, 0.06)


def wide_traits(rng: np.random.Generator) -> Person:
    """A person's generic traits drawn from the issue's wide ranges for a person never measured, in
    place of draw_traits' narrower ones: a median duration of 0.6-2.0 s (durations() clips to
    DURATION_RANGE), a stop within 8 cm of the object's centre at any bearing on the hand's side
    (0-8 cm short of it, up to 8 cm beside it), a curve of up to ±8 cm; the spreads, noise, lift and
    the stop above as draw_traits. A crowd of these, with a model's own shape parameters, is the
    wide-prior oracle's (bench/intention.py --wide-oracle)."""
    return _traits(rng, DURATION_RANGE, 0.08, 0.08)


def either_side(crowd: Person, rng: np.random.Generator) -> Person:
    """The crowd (stacked persons of model (c)) with each person's side of the way drawn at random,
    +1 (the generator's: round an object on the side of the straight way, a bow to the left) or −1
    (the other): an oracle of it does not know which side a person takes, as no rule does."""
    count = len(np.atleast_1d(crowd["clearance"]))
    return dict(crowd, side=rng.choice([-1.0, 1.0], count))


def _traits(rng: np.random.Generator, duration: Tuple[float, float], beside: float, curve: float) -> Person:
    """The traits with a median duration uniform on `duration`, a stop up to `beside` to either side
    (within 8 cm of the centre) and a curve uniform on ±`curve`; the same draws in the same order
    whatever the ranges."""
    along, across = rng.uniform(-0.08, 0.0), rng.uniform(-beside, beside)
    offset = math.hypot(along, across)
    if offset > 0.08:                                   # the stop stays within 8 cm of the centre
        along, across = along * 0.08 / offset, across * 0.08 / offset
    return {
        "noise": rng.uniform(0.005, 0.015), "fidget": rng.uniform(0.01, 0.03), "dropout": rng.uniform(0.01, 0.05),
        "duration": rng.uniform(*duration), "duration_sd": rng.uniform(0.05, 0.15), "fitts": rng.uniform(0.0, 0.5),
        "along": along, "along_sd": rng.uniform(0.005, 0.015), "across": across,
        "across_sd": rng.uniform(0.005, 0.015), "curve": rng.uniform(-curve, curve),
        "curve_sd": rng.uniform(0.005, 0.02), "lift": rng.uniform(0.0, 0.15), "above": rng.uniform(0.0, 0.08),
    }


def durations(person: Person, distance: Any, z: np.ndarray) -> np.ndarray:
    """Reach durations for standard normal draws z: the person's log-normal duration, growing with
    the distance (Fitts-like), clipped to DURATION_RANGE."""
    median = np.asarray(person["duration"]) * (np.maximum(distance, 0.05) / 0.5) ** np.asarray(person["fitts"])
    return np.clip(median * np.exp(np.asarray(person["duration_sd"]) * z), *DURATION_RANGE)


def height_path(person: Person, rng: np.random.Generator, start: np.ndarray, obj: np.ndarray,
                share: Callable[[np.ndarray], np.ndarray]) -> Callable[[np.ndarray], np.ndarray]:
    """z(t): from the start's height to `above` over the object, with a lift arc (sin(π s))."""
    above = max(0.0, person["above"] + rng.normal(0.0, 0.01))
    lift = max(0.0, person["lift"] + rng.normal(0.0, 0.015))
    z0, z1 = float(start[2]), float(obj[2]) + above

    def height(t: np.ndarray) -> np.ndarray:
        s = share(t)
        return z0 + s * (z1 - z0) + lift * np.sin(math.pi * s)
    return height


def stack(persons: Sequence[Person]) -> Person:
    """Persons as one mapping of arrays (one person per point)."""
    return {key: np.array([p[key] for p in persons], dtype=float) for key in persons[0]}


# --------------------------------------------------------------------------- the models


class Model:
    """A reach model: draws persons and reaches, and gives the oracle its terms.

    Subclasses give `draws` (theta's standard draws), `path` (mu, Phi and the share done, for given
    persons and draws) and `prior` (beta's Gaussian, per point)."""

    name = ""
    label = ""
    quadrature = 64        # the person oracle's points
    population = 4096      # the model oracle's points (a person each): enough to agree with 4× as many
    normals: Tuple[str, ...] = ("T",)    # draws that are standard normal (the rest: uniform on [0, 1))

    def draw_person(self, rng: np.random.Generator, traits: Traits = None) -> Person:
        """A person of the model: generic traits (draw_traits, or wide_traits for the wide-prior
        oracle's crowd) and the model's own shape parameters."""
        return (traits or draw_traits)(rng)

    def draws(self, count: int, rng: Optional[np.random.Generator]) -> Draws:
        """Standard draws: random (rng), or a quadrature: quantiles of the first, the rest random
        from a fixed seed."""
        out: Draws = {}
        fixed = rng if rng is not None else np.random.default_rng(count)
        for k, name in enumerate(self.normals):
            out[name] = normal_quantiles(count) if rng is None and k == 0 else fixed.normal(size=count)
        for name in self.uniforms:
            out[name] = fixed.uniform(size=count)
        return out

    uniforms: Tuple[str, ...] = ()

    def path(self, person: Person, d: Draws, start: np.ndarray, objects: np.ndarray, target: int, first: int,
             times: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """(mu J×F×2, Phi J×F×2×L, share done J×F, and the duration of point 0)."""
        raise NotImplementedError

    def prior(self, person: Person) -> Tuple[np.ndarray, np.ndarray]:
        """beta's mean and sd (J×L or L)."""
        return (np.stack(np.broadcast_arrays(person["along"], person["across"], person["curve"]), axis=-1),
                np.stack(np.broadcast_arrays(person["along_sd"], person["across_sd"], person["curve_sd"]), axis=-1))

    def first_of(self, rng: np.random.Generator, candidates: Sequence[int], target: int) -> int:
        """The object first headed for (re-aims only)."""
        return -1

    def firsts(self, candidates: Sequence[int], target: int) -> List[int]:
        """The first targets the oracle sums over (re-aims only)."""
        return [-1]

    def draw(self, rng: np.random.Generator, person: Person, start: np.ndarray, objects: np.ndarray,
             target: int, first: int = -1) -> Reach:
        d = self.draws(1, rng)
        mean, sd = self.prior(person)
        beta = np.asarray(mean, dtype=float) + np.asarray(sd, dtype=float) * rng.normal(size=np.shape(mean))
        _, _, _, duration = self.path(person, d, start, objects, target, first, np.zeros(1))

        def plane(t: np.ndarray) -> np.ndarray:
            t = np.atleast_1d(t)
            mu, phi, _, _ = self.path(person, d, start, objects, target, first, t.ravel())
            return (mu[0] + phi[0] @ beta).reshape(np.shape(t) + (2,))

        def share(t: np.ndarray) -> np.ndarray:
            t = np.atleast_1d(t)
            return self.path(person, d, start, objects, target, first, t.ravel())[2][0].reshape(np.shape(t))
        return Reach(target, duration, np.asarray(start, dtype=float), plane,
                     height_path(person, rng, start, objects[target], share), first=first)

    def terms(self, person: Person, d: Draws, start: np.ndarray, objects: np.ndarray, candidates: Sequence[int],
              target: int, times: np.ndarray) -> Terms:
        """The oracle's terms for the hypothesis that `target` is the final target."""
        mus, phis, weights = [], [], []
        firsts = self.firsts(candidates, target)
        for first in firsts:
            mu, phi, _, _ = self.path(person, d, start, objects, target, first, times)
            mus.append(mu)
            phis.append(phi)
            weights.append(np.full(mu.shape[0], -math.log(mu.shape[0] * len(firsts))))
        count = mus[0].shape[0]
        mean, sd = self.prior(person)
        mean = np.broadcast_to(mean, (count, np.shape(mean)[-1]))
        sd = np.broadcast_to(sd, (count, np.shape(sd)[-1]))
        return Terms(np.concatenate(weights), np.concatenate(mus), np.concatenate(phis),
                     np.concatenate([mean] * len(firsts)), np.concatenate([sd] * len(firsts)))


def _single(start: np.ndarray, obj: np.ndarray, s: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """mu and Phi of one movement with share s (J×F): start + s·(O + a·u + q·n − start) + c·sin(π s)·n."""
    u, n, _ = _frame(start, obj)
    mu = start[None, None, :2] + s[:, :, None] * (obj[:2] - start[:2])[None, None, :]
    bump = np.sin(math.pi * s)
    phi = np.stack([s[:, :, None] * u, s[:, :, None] * n, bump[:, :, None] * n], axis=-1)   # (J, F, 2, 3)
    return mu, phi


class ReachModel(Model):
    """(a) hrc_tree.reach.random_reach, a ReachStyle drawn per person."""

    name, label = "reach", "(a) hrc_tree.reach"
    normals = ()
    uniforms = ("T", "side", "angle")

    def draw_person(self, rng, traits=None):
        person = (traits or draw_traits)(rng)
        low = rng.uniform(0.6, 1.4)
        beside = rng.uniform(0.0, 0.05)
        above = rng.uniform(0.0, 0.04)
        person.update(d_low=low, d_high=min(DURATION_RANGE[1], low + rng.uniform(0.2, 0.6)),
                      beside_low=beside, beside_high=beside + rng.uniform(0.01, 0.03),
                      curve_max=rng.uniform(0.01, 0.08), lift_high=rng.uniform(0.03, 0.15), above_low=above,
                      above_high=above + rng.uniform(0.01, 0.04), spread=math.radians(rng.uniform(30.0, 90.0)))
        return person

    def draws(self, count, rng):
        if rng is not None:
            return {name: rng.uniform(size=count) for name in self.uniforms}
        # the person oracle: a stratified grid, finest in the duration
        n_t = max(2, int(round((count / 2.0) ** (1 / 3) * 2)))
        n_side = max(1, n_t // 4)
        n_angle = max(2, count // (n_t * n_side))
        grids = [(np.arange(k) + 0.5) / k for k in (n_t, n_side, n_angle)]
        return dict(zip(self.uniforms, (g.ravel() for g in np.meshgrid(*grids, indexing="ij"))))

    @staticmethod
    def style(person: Person) -> ReachStyle:
        return ReachStyle(duration=(person["d_low"], person["d_high"]), lift=(0.0, person["lift_high"]),
                          curve=(-person["curve_max"], person["curve_max"]),
                          beside=(person["beside_low"], person["beside_high"]),
                          above=(person["above_low"], person["above_high"]), spread=person["spread"])

    def draw(self, rng, person, start, objects, target, first=-1):
        path = random_reach(rng, start, objects[target], self.style(person))
        return Reach(target, path.duration, np.asarray(start, dtype=float),
                     lambda t: path.at(t)[..., :2], lambda t: path.at(t)[..., 2])

    def path(self, person, d, start, objects, target, first, times):
        T = np.asarray(person["d_low"]) + d["T"] * (np.asarray(person["d_high"]) - np.asarray(person["d_low"]))
        side = np.asarray(person["beside_low"]) + d["side"] * (np.asarray(person["beside_high"])
                                                               - np.asarray(person["beside_low"]))
        obj = objects[target]
        towards = start[:2] - obj[:2]
        angle = math.atan2(towards[1], towards[0]) + np.asarray(person["spread"]) * (2.0 * d["angle"] - 1.0)
        ends = obj[None, :2] + side[:, None] * np.stack([np.cos(angle), np.sin(angle)], axis=1)   # (J, 2)
        chord = ends - start[None, :2]
        normal = np.stack([-chord[:, 1], chord[:, 0]], axis=1) / np.linalg.norm(chord, axis=1)[:, None]
        s = min_jerk(times[None, :] / T[:, None])
        mu = start[None, None, :2] + s[:, :, None] * chord[:, None, :]
        phi = (np.sin(math.pi * s)[:, :, None] * normal[:, None, :])[..., None]
        return mu, phi, s, float(T[0])

    def terms(self, person, d, start, objects, candidates, target, times):
        mu, phi, _, _ = self.path(person, d, start, objects, target, -1, times)
        count = mu.shape[0]
        high = np.broadcast_to(np.asarray(person["curve_max"], dtype=float), (count,))
        return Terms(np.full(count, -math.log(count)), mu, phi, np.zeros((count, 1)), np.ones((count, 1)),
                     uniform=(-high, high))


def wide_reach_person() -> Person:
    """Model (a)'s person for an observer who knows the model's shape but, of a person never
    measured, only the issue's wide ranges: durations 0.6-2.0 s, a stop 0-8 cm from the object's
    centre at any bearing on the hand's side (short of it or beside it), a lateral curve of up to
    ±8 cm (the lift and the stop above it are off the table plane). The oracle of this one person
    bounds what any rule with those priors can do on model (a)."""
    return {"d_low": DURATION_RANGE[0], "d_high": DURATION_RANGE[1], "beside_low": 0.0, "beside_high": 0.08,
            "curve_max": 0.08, "spread": math.pi / 2}


def lognormal_progress(T: np.ndarray, sigma: Any, times: np.ndarray) -> np.ndarray:
    """The share of a lognormal movement (Plamondon) done at `times` (J×F), for durations T (J) and
    log spreads sigma (a number or J): 99.5 % of it is done at T, all of it after."""
    sigma = _col(sigma)
    mu_log = np.log(T)[:, None] - 2.576 * sigma
    t = np.maximum(times[None, :], 1e-6)
    s = np.minimum(normal_cdf((np.log(t) - mu_log) / sigma) / 0.995, 1.0)
    return np.where(times[None, :] >= T[:, None], 1.0, s)


class LognormalModel(Model):
    """(b) a lognormal velocity profile: an early peak, a long deceleration."""

    name, label = "lognormal", "(b) lognormal profile"
    population = 8192

    def draw_person(self, rng, traits=None):
        person = (traits or draw_traits)(rng)
        person["sigma"] = rng.uniform(0.25, 0.45)
        return person

    def path(self, person, d, start, objects, target, first, times):
        obj = objects[target]
        T = durations(person, float(np.linalg.norm(obj[:2] - start[:2])), d["T"])
        s = lognormal_progress(T, person["sigma"], times)
        mu, phi = _single(start, obj, s)
        return mu, phi, s, float(T[0])


class ViaModel(Model):
    """(c) a via-point reach: the hand goes round another object near the way, through a via point
    V beside it, in two overlapping minimum-jerk submovements (start -> V, then V -> the stop)."""

    name, label = "via", "(c) via point"
    quadrature = 256
    normals = ("T", "share", "overlap")

    def draw_person(self, rng, traits=None):
        person = (traits or draw_traits)(rng)
        person.update(clearance=rng.uniform(0.07, 0.12), first_share=rng.uniform(0.45, 0.6),
                      overlap=rng.uniform(0.4, 0.8), via_sd=rng.uniform(0.005, 0.02))
        return person

    def prior(self, person):
        return (np.stack(np.broadcast_arrays(person["along"], person["across"], 0.0 * np.asarray(person["along"])),
                         axis=-1),
                np.stack(np.broadcast_arrays(person["along_sd"], person["across_sd"], person["via_sd"]), axis=-1))

    @staticmethod
    def via_point(person: Person, start: np.ndarray, objects: np.ndarray,
                  target: int) -> Tuple[np.ndarray, np.ndarray]:
        """The via points (J×2, beside the nearest object in the way, on the side of the straight way;
        a bow of half the clearance to the left if none is) and the direction their linear parameter
        moves them along. A person with ``side`` −1 (only in a crowd of the side-agnostic oracle,
        :func:`either_side`; the persons drawn have none, +1) passes on the object's other side and
        bows to the right."""
        obj = objects[target]
        u, n, length = _frame(start, obj)
        best = None
        for k, other in enumerate(objects):
            if k == target:
                continue
            rel = other[:2] - start[:2]
            along, lateral = float(rel @ u), float(rel @ n)
            if 0.15 * length < along < 0.85 * length and abs(lateral) < OBSTACLE_NEAR:
                if best is None or abs(lateral) < abs(best[1]):
                    best = (along, lateral)
        clearance = np.atleast_1d(np.asarray(person["clearance"], dtype=float))
        side = np.asarray(person.get("side", 1.0), dtype=float)
        if best is None:
            offset = side * 0.5 * clearance
            along = 0.5 * length
        else:
            along, lateral = best
            offset = lateral + side * (-1.0 if lateral >= 0 else 1.0) * clearance
        return start[None, :2] + along * u[None, :] + offset[:, None] * n[None, :], n

    def path(self, person, d, start, objects, target, first, times):
        obj = objects[target]
        T = durations(person, float(np.linalg.norm(obj[:2] - start[:2])), d["T"])
        share = np.clip(np.asarray(person["first_share"]) + 0.03 * d["share"], 0.3, 0.8)
        overlap = np.clip(np.asarray(person["overlap"]) + 0.05 * d["overlap"], 0.2, 0.95)
        via, direction = self.via_point(person, start, objects, target)
        T1, T2 = (T * share)[:, None], (T * (1.0 - share))[:, None]
        t2 = T1 * overlap[:, None]
        s1 = min_jerk(times[None, :] / T1)
        s2 = min_jerk((times[None, :] - t2) / T2)
        u, n, _ = _frame(start, obj)
        mu = (start[None, None, :2] + s1[:, :, None] * (via - start[None, :2])[:, None, :]
              + s2[:, :, None] * (obj[None, :2] - via)[:, None, :])
        phi = np.stack([s2[:, :, None] * u, s2[:, :, None] * n, (s1 - s2)[:, :, None] * direction], axis=-1)
        gap = float(np.linalg.norm(obj[:2] - start[:2])) or 1.0
        done = np.clip((mu - start[None, None, :2]) @ ((obj[:2] - start[:2]) / gap) / gap, 0.0, 1.0)
        total = T * (share * overlap + 1.0 - share)
        return mu, phi, done, float(total[0])


class HesitantModel(Model):
    """(d) a reach that hesitates: it covers a share of the way, pauses (or slows down) and goes on,
    as two minimum-jerk submovements with a gap (or an overlap) between them."""

    name, label = "hesitant", "(d) hesitation"
    quadrature = 256
    population = 16384
    normals = ("T", "at", "pause", "first")

    def draw_person(self, rng, traits=None):
        person = (traits or draw_traits)(rng)
        person.update(pause_at=rng.uniform(0.3, 0.65), pause=rng.uniform(-0.25, 0.35),
                      first_part=rng.uniform(0.4, 0.6))
        return person

    def path(self, person, d, start, objects, target, first, times):
        obj = objects[target]
        T = durations(person, float(np.linalg.norm(obj[:2] - start[:2])), d["T"])
        at = np.clip(np.asarray(person["pause_at"]) + 0.04 * d["at"], 0.15, 0.85)[:, None]
        pause = np.asarray(person["pause"]) + 0.06 * d["pause"]
        part = np.clip(np.asarray(person["first_part"]) + 0.04 * d["first"], 0.25, 0.75)
        T1, T2 = T * part, T * (1.0 - part)
        t2 = np.maximum(T1 + pause * T, 0.3 * T1)          # a gap: a pause; an overlap: a slow-down
        s = (at * min_jerk(times[None, :] / T1[:, None])
             + (1.0 - at) * min_jerk((times[None, :] - t2[:, None]) / T2[:, None]))
        mu, phi = _single(start, obj, s)
        return mu, phi, s, float(np.maximum(T1, t2 + T2)[0])


class ReaimModel(Model):
    """(e) a re-aim: a minimum-jerk reach for object A; at a share of it a second submovement from A's
    stop to B's starts and is added to the first (the hand ends at B)."""

    name, label = "reaim", "(e) re-aim"
    quadrature = 48
    normals = ("T1", "T2", "switch")

    def draw_person(self, rng, traits=None):
        person = (traits or draw_traits)(rng)
        person["switch"] = rng.uniform(0.3, 0.6)
        return person

    def first_of(self, rng, candidates, target):
        others = [c for c in candidates if c != target]
        return int(rng.choice(others)) if others else -1

    def firsts(self, candidates, target):
        return [c for c in candidates if c != target]

    def draws(self, count, rng):
        if rng is not None:
            return super().draws(count, rng)
        side = max(2, int(round(math.sqrt(count))))
        q = normal_quantiles(side)
        t1, t2 = (g.ravel() for g in np.meshgrid(q, q, indexing="ij"))
        return {"T1": t1, "T2": t2, "switch": np.random.default_rng(count).normal(size=t1.size)}

    def prior(self, person):
        keys = ("along", "across", "along", "across", "curve")
        return (np.stack(np.broadcast_arrays(*(person[k] for k in keys)), axis=-1),
                np.stack(np.broadcast_arrays(*(person[k + "_sd"] for k in keys)), axis=-1))

    def path(self, person, d, start, objects, target, first, times):
        a, b = objects[first], objects[target]
        T1 = durations(person, float(np.linalg.norm(a[:2] - start[:2])), d["T1"])
        T2 = durations(person, float(np.linalg.norm(b[:2] - a[:2])), d["T2"])
        switch = np.clip(np.asarray(person["switch"]) + 0.05 * d["switch"], 0.15, 0.85)
        ts = T1 * switch
        s1 = min_jerk(times[None, :] / T1[:, None])
        s2 = min_jerk((times[None, :] - ts[:, None]) / T2[:, None])
        u1, n1, _ = _frame(start, a)
        u2, n2, _ = _frame(start, b)
        mu = (start[None, None, :2] + s1[:, :, None] * (a[:2] - start[:2])[None, None, :]
              + s2[:, :, None] * (b[:2] - a[:2])[None, None, :])
        phi = np.stack([(s1 - s2)[:, :, None] * u1, (s1 - s2)[:, :, None] * n1, s2[:, :, None] * u2,
                        s2[:, :, None] * n2, np.sin(math.pi * s1)[:, :, None] * n1], axis=-1)
        total = np.maximum(T1, ts + T2)
        return mu, phi, np.minimum(times[None, :] / total[:, None], 1.0), float(total[0])


MODELS: Dict[str, Model] = {m.name: m for m in
                            (ReachModel(), LognormalModel(), ViaModel(), HesitantModel(), ReaimModel())}


# --------------------------------------------------------------------------- rests and sessions


def fidget_path(rng: np.random.Generator, place: np.ndarray, seconds: float,
                amplitude: float) -> Callable[[np.ndarray], np.ndarray]:
    """The hand at rest: a slow wander (a third of `amplitude`) and, in most rests, one quick fidget
    of 1 cm to `amplitude` out and back. A callable t (since the rest began) -> (…×3)."""
    freqs = rng.uniform(0.2, 0.8, 2)
    phases = rng.uniform(0.0, 2 * math.pi, (2, 3))
    wander = amplitude / 3.0 * rng.uniform(0.5, 1.0)
    shift = None
    if rng.random() < 0.7 and seconds > 0.6:
        direction = rng.normal(size=3) * np.array([1.0, 1.0, 0.4])
        direction /= np.linalg.norm(direction)
        size = rng.uniform(0.01, amplitude)
        begin = rng.uniform(0.0, max(0.0, seconds - 0.6))
        shift = (begin, rng.uniform(0.3, 0.6), size * direction)

    def at(t: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        out = place + wander * np.sum([np.sin(2 * math.pi * f * t[..., None] + phases[k])
                                       for k, f in enumerate(freqs)], axis=0) / 2.0
        if shift is not None:
            begin, length, vector = shift
            tau = (t - begin) / length
            out = out + np.sin(math.pi * np.clip(tau, 0.0, 1.0))[..., None] ** 2 * vector
        return out
    return at


def rest_place(rng: np.random.Generator) -> np.ndarray:
    return np.array([rng.uniform(*REST_BOX[0]), rng.uniform(*REST_BOX[1]), rng.uniform(*REST_BOX[2])])


@dataclass
class Segment:
    """A piece of the hand's track: from `begin` (s, session time) for `seconds`, at(t − begin)."""

    begin: float
    seconds: float
    at: Callable[[np.ndarray], np.ndarray]
    reach: Optional[Reach] = None
    after_carry: bool = False     # a reach that begins where a carry ended (it could have been a return)


@dataclass
class Carry:
    """The hand carries object `target` from `begin` (session time) for `seconds`; at(t − begin) is
    where the object is (it keeps its offset from the hand)."""

    begin: float
    seconds: float
    target: int
    at: Callable[[np.ndarray], np.ndarray]


@dataclass
class Session:
    """A person's session: the hand's segments, the reaches (in the segments), the carries of the
    targets to their goals (the tracker's object poses), and the session's length."""

    segments: List[Segment] = field(default_factory=list)
    carries: List[Carry] = field(default_factory=list)
    end: float = 0.0

    def positions(self, times: np.ndarray) -> np.ndarray:
        out = np.zeros((times.size, 3))
        for seg in self.segments:
            mask = (times >= seg.begin) & (times < seg.begin + seg.seconds)
            if mask.any():
                out[mask] = seg.at(times[mask] - seg.begin)
        return out


def build_session(rng: np.random.Generator, model: Model, person: Person, objects: np.ndarray,
                  goals: np.ndarray, reaches: int) -> Session:
    """`reaches` reaches for distinct targets, the first from a rest; the hand holds each target
    0.3-0.8 s, carries it to its goal (0.6-1 s, the object moving with the hand) and lets go; the next
    reach starts where that ended (half of them) or after a return to another rest."""
    session = Session()
    t = 0.0
    here = rest_place(rng)
    available = list(range(len(objects)))

    def rest(seconds: float) -> None:
        nonlocal t, here
        path = fidget_path(rng, here, seconds, person["fidget"])
        session.segments.append(Segment(t, seconds, path))
        t += seconds
        here = path(np.array([seconds]))[0]

    def move(to: np.ndarray, seconds: float) -> Callable[[np.ndarray], np.ndarray]:
        nonlocal t, here
        origin = here.copy()

        def at(x: np.ndarray) -> np.ndarray:
            return origin + min_jerk(np.asarray(x) / seconds)[..., None] * (to - origin)
        session.segments.append(Segment(t, seconds, at))
        t += seconds
        here = to.copy()
        return at

    def hold(seconds: float) -> None:
        nonlocal t
        session.segments.append(Segment(t, seconds, lambda x, p=here.copy(): np.broadcast_to(p, np.shape(x) + (3,))))
        t += seconds

    rest(rng.uniform(0.8, 1.6))
    for k in range(reaches):
        returned = k > 0 and rng.random() < RETURN_SHARE
        if returned:
            move(rest_place(rng), rng.uniform(*RETURN_SECONDS))
            rest(rng.uniform(0.5, 1.2))
        target = int(rng.choice(available))
        first = model.first_of(rng, available, target)
        reach = model.draw(rng, person, here, objects, target, first)
        session.segments.append(Segment(t, reach.duration, reach.positions, reach, after_carry=k > 0 and not returned))
        t += reach.duration
        here = reach.end
        hold(rng.uniform(0.3, 0.8))
        offset = objects[target] - here                   # the object keeps its offset from the hand
        seconds = rng.uniform(0.6, 1.0)
        begin = t
        hand = move(goals[target] - offset + np.array([0.0, 0.0, 0.0]), seconds)
        session.carries.append(Carry(begin, seconds, target, lambda x, h=hand, o=offset: h(x) + o))
        hold(rng.uniform(0.2, 0.4))
        available.remove(target)
    rest(0.5)
    session.end = t
    return session


def return_terms(start: np.ndarray, times: np.ndarray, cells: int = 10, durations: int = 8) -> Terms:
    """The oracle's terms for the hypothesis that a movement from `start` is a return of
    build_session (minimum-jerk, RETURN_SECONDS long, to a rest place uniform in REST_BOX): the
    rest place (x, y) is beta, its uniform box a mixture of `cells` Gaussians a side, each as wide
    as its cell (sd = width / sqrt(12)); the duration a quadrature of `durations` midpoints."""
    low, high = np.array([REST_BOX[0][0], REST_BOX[1][0]]), np.array([REST_BOX[0][1], REST_BOX[1][1]])
    width = (high - low) / cells
    centres = [low[k] + width[k] * (np.arange(cells) + 0.5) for k in (0, 1)]
    cx, cy = (g.ravel() for g in np.meshgrid(*centres, indexing="ij"))
    T = _midpoints(RETURN_SECONDS, durations)
    s = np.repeat(min_jerk(times[None, :] / T[:, None]), cx.size, axis=0)          # J × F, J = durations × cells²
    mean = np.tile(np.stack([cx, cy], axis=-1), (durations, 1))
    return _movement_terms(start, s, mean, np.broadcast_to(width / math.sqrt(12.0), mean.shape))


def null_terms(start: np.ndarray, times: np.ndarray, spread: float, durations: int = 8,
               sigmas: Sequence[float] = NULL_SIGMAS) -> Terms:
    """The oracle's terms for a movement for no object, as rule bayes's *no object* has it: from
    `start` to a place anywhere around it (Gaussian, `spread` m per axis: beta), minimum-jerk or
    lognormal (each of `sigmas`, model (b)'s range), its duration a quadrature of `durations`
    midpoints of DURATION_RANGE, the issue's wide prior."""
    T = _midpoints(DURATION_RANGE, durations)
    s = np.concatenate([min_jerk(times[None, :] / T[:, None])]
                       + [lognormal_progress(T, sigma, times) for sigma in sigmas])     # J × F
    mean = np.tile(start[:2], (s.shape[0], 1))
    return _movement_terms(start, s, mean, np.full(mean.shape, float(spread)))


def _midpoints(span: Tuple[float, float], count: int) -> np.ndarray:
    """`count` midpoints of equal parts of `span`: a quadrature of a uniform duration."""
    return span[0] + (span[1] - span[0]) * (np.arange(count) + 0.5) / count


def _movement_terms(start: np.ndarray, s: np.ndarray, mean: np.ndarray, sd: np.ndarray) -> Terms:
    """Terms of a straight movement from `start` to beta, with progress s (J×F), beta ~ N(mean, sd)
    (J×2 each), the J points equally likely."""
    count = s.shape[0]
    phi = np.zeros(s.shape + (2, 2))
    phi[:, :, 0, 0] = s
    phi[:, :, 1, 1] = s
    return Terms(np.full(count, -math.log(count)), start[None, None, :2] * (1.0 - s)[:, :, None], phi, mean, sd)


def observe(rng: np.random.Generator, session: Session, person: Person,
            rate: float) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The camera's frames of a session: times (a random phase), noisy positions, and which frames
    saw no hand (dropouts of 1-5 frames)."""
    times = np.arange(rng.uniform(0.0, 1.0 / rate), session.end, 1.0 / rate)
    positions = session.positions(times) + rng.normal(0.0, person["noise"], (times.size, 3))
    missing = np.zeros(times.size, dtype=bool)
    k = 0
    while k < times.size:
        if rng.random() < person["dropout"]:
            length = int(rng.integers(1, 6))
            missing[k:k + length] = True
            k += length
        k += 1
    return times, positions, missing


LAYOUT_ROW = [(0.05, y, 0.0) for y in (-0.32, -0.16, 0.0, 0.16, 0.32)]
LAYOUT_CLUSTER = [(0.05 + dx, dy, 0.0) for dx in (-0.05, 0.05) for dy in (-0.05, 0.05)]


def layouts(tea_table: Dict[str, Tuple[Any, Any]]) -> Dict[str, Dict[str, Tuple[Any, Any]]]:
    """The three layouts: the tea table (as configured), a row across the table (16 cm apart), and a
    tight cluster (a 10 cm square). The row's and the cluster's goals are at the table's sides."""
    def named(points: Sequence[Tuple[float, float, float]]) -> Dict[str, Tuple[Any, Any]]:
        return {"o%d" % k: (p, (0.35 - 0.15 * (k // 2), 0.5 if k % 2 else -0.5, 0.0)) for k, p in enumerate(points)}
    return {"tea_table": dict(tea_table), "row": named(LAYOUT_ROW), "cluster": named(LAYOUT_CLUSTER)}
