"""What the intention tracker has learned of one person's reaches, and the priors it gives.

A :class:`PersonModel` keeps, for the last ``KEPT`` reaches whose target became known, the reach's
estimated duration, where the hand stopped relative to the object (short of it along the approach,
beside it across), its lateral curve and how much of it fitted each velocity profile; and, for the
last ``KEPT`` movements that named no object (a return to rest, a fidget), where the hand came to
rest: the person's rest places. From them it gives the priors of ``rule: bayes``
(:class:`hrc_tree.intention.BayesRule`): each is the wide prior of the config (a person never
measured) shrunk towards the person's own values as reaches come in; the rest places give where a
movement for no object ends (:attr:`ReachPriors.rests`)::

    person = PersonModel.load(path)          # or PersonModel() for a new person
    prior = person.priors(config)            # -> ReachPriors
    person.learn(ReachEstimate(...))         # after a reach whose target became known
    person.save(path)

The file is YAML, written by :meth:`PersonModel.save` and readable by a person.
"""

import math
import os
import tempfile
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Tuple

import yaml

from hrc_tree.files import read_yaml
from hrc_tree.tree import TreeError

KEPT = 30               # reaches kept: a person's habits drift, the oldest go first
WIDE_SHARE = 0.05       # share of the duration prior kept flat over the whole range once learned
# the narrowest a person's reach-to-reach spread may be (nobody repeats a reach exactly)
FLOOR = {"log_duration": 0.06, "stop_along": 0.006, "stop_across": 0.006, "curve": 0.006, "skew": 0.02}
OWN_SPREAD = 2.0        # a first guess of a person's own spread, × FLOOR
OWN_WEIGHT = 2.0        # reaches' worth of that guess
REST_GUESS = 0.10      # m: a first guess of the spread of a person's rest places (per axis)
REST_FLOOR = 0.03      # m: the narrowest that spread may be
# at most this share of the movements for no object end at the rest places: the others (a gesture, an
# adjustment, a reach for something not in the task) may end anywhere
REST_SHARE = 0.5
LOG_CENTRE = math.log(1.1)   # the middle of the durations (log s) and their spread over persons
FLAT_LOG_SD = 0.35           # (a flat prior over 0.6-2.0 s has this sd in log T)
FIELDS = ("log_duration", "stop_along", "stop_across", "curve", "skew")


@dataclass(frozen=True)
class ReachEstimate:
    """One reach, as the rule estimated it once its target was known (metres, seconds)."""

    duration: float          # s
    stop_along: float        # m along the approach from the object's centre (negative: short of it)
    stop_across: float       # m across the approach (left of it positive)
    curve: float             # m of lateral bow at mid-reach (left positive)
    skew: float = 0.0        # how far ahead of its velocity profile the hand is mid-way (share of the reach)
    profiles: Tuple[float, ...] = ()   # posterior share of each velocity profile


@dataclass(frozen=True)
class ReachPriors:
    """The priors of one reach for ``rule: bayes``: Gaussian (mean, sd) of the stop point, the curve
    and the profile's skew, a log-normal duration (mean and sd of log T; sd None: flat over the config's range) and
    a weight per velocity profile."""

    stop_along: Tuple[float, float]
    stop_across: Tuple[float, float]
    curve: Tuple[float, float]
    skew: Tuple[float, float]
    log_duration: Tuple[float, Optional[float]]
    profiles: Tuple[float, ...]
    reaches: int = 0
    # where a movement for no object ends, once rest places were learned: ((x, y) mean, (x, y) sd in
    # the table frame, and the share of such movements that end there; the rest: anywhere)
    rests: Optional[Tuple[Tuple[float, float], Tuple[float, float], float]] = None

    def duration_weights(self, durations: Sequence[float]) -> List[float]:
        """Prior weight of each duration of a grid (log-spaced): flat before any reach is learned,
        then mostly the person's log-normal with a flat share WIDE_SHARE (a person may change)."""
        mean, sd = self.log_duration
        count = len(durations)
        if sd is None or count == 0:
            return [1.0 / max(count, 1)] * count
        dens = [math.exp(-0.5 * ((math.log(d) - mean) / sd) ** 2) for d in durations]
        total = sum(dens) or 1.0
        return [(1.0 - WIDE_SHARE) * w / total + WIDE_SHARE / count for w in dens]


@dataclass
class PersonModel:
    """The recent reaches of one person (see the module's doc)."""

    reaches: int = 0                                           # learned in all, ever
    recent: Dict[str, List[float]] = field(default_factory=lambda: {k: [] for k in FIELDS})
    profile_mass: List[float] = field(default_factory=list)    # summed profile shares
    rests: List[List[float]] = field(default_factory=list)     # [x, y] where movements for no object ended

    def learn_rest(self, x: float, y: float) -> None:
        """Add where the hand came to rest after a movement that named no object (table frame, m)."""
        if not (math.isfinite(x) and math.isfinite(y)):
            return
        self.rests.append([float(x), float(y)])
        del self.rests[:-KEPT]

    def rest_places(self) -> Optional[Tuple[Tuple[float, float], Tuple[float, float], float]]:
        """Where this person's movements for no object end: the mean and the spread (per axis) of
        the rest places learned, widened by OWN_WEIGHT places' worth of REST_GUESS and by the
        uncertainty of the mean, and the share of such movements that end there (n / (n +
        OWN_WEIGHT), at most REST_SHARE: the others may end anywhere). None before any."""
        n = len(self.rests)
        if n == 0:
            return None
        mean = [sum(r[k] for r in self.rests) / n for k in (0, 1)]
        sd = []
        for k in (0, 1):
            scatter = sum((r[k] - mean[k]) ** 2 for r in self.rests)
            var = max((scatter + OWN_WEIGHT * REST_GUESS ** 2) / (n + OWN_WEIGHT), REST_FLOOR ** 2)
            sd.append(math.sqrt(var * (1.0 + 1.0 / n)))
        return ((mean[0], mean[1]), (sd[0], sd[1]), min(n / (n + OWN_WEIGHT), REST_SHARE))

    def learn(self, estimate: ReachEstimate) -> None:
        """Add one reach whose target became known."""
        values = {"log_duration": math.log(max(estimate.duration, 1e-3)), "stop_along": estimate.stop_along,
                  "stop_across": estimate.stop_across, "curve": estimate.curve, "skew": estimate.skew}
        if not all(math.isfinite(v) for v in values.values()):
            return
        for key, value in values.items():
            kept = self.recent.setdefault(key, [])
            kept.append(float(value))
            del kept[:-KEPT]
        if estimate.profiles:
            if len(self.profile_mass) != len(estimate.profiles):
                self.profile_mass = [0.0] * len(estimate.profiles)
            self.profile_mass = [m + float(p) for m, p in zip(self.profile_mass, estimate.profiles)]
        self.reaches += 1

    def priors(self, along: Tuple[float, float], across: Tuple[float, float], curve: Tuple[float, float],
               skew: Tuple[float, float], profiles: int) -> ReachPriors:
        """The priors for the next reach, from the config's wide ones (mean, sd over all persons)
        and this person's reaches.

        Each value is a person's own mean m plus their reach-to-reach spread s (x ~ N(m, s²)); over
        all persons, m ~ N(wide mean, wide sd² − s²). After n reaches the person's mean is known to
        within v (normal-normal update) and the next reach is N(m_n, v + s²). s is the spread of the
        person's reaches, with OWN_WEIGHT reaches' worth of a guess of OWN_SPREAD × FLOOR. Durations:
        the wide prior is flat over the config's range (log), the same update on log T."""
        def update(key: str, wide: Tuple[float, float]) -> Tuple[float, float]:
            kept = self.recent.get(key) or []
            n = len(kept)
            if n == 0:
                return wide
            mean = sum(kept) / n
            var = sum((v - mean) ** 2 for v in kept) / n
            guess = (OWN_SPREAD * FLOOR[key]) ** 2
            own = max((n * var + OWN_WEIGHT * guess) / (n + OWN_WEIGHT), FLOOR[key] ** 2)
            between = max(wide[1] ** 2 - own, own)
            v = 1.0 / (1.0 / between + n / own)
            return (v * (wide[0] / between + n * mean / own), math.sqrt(v + own))
        if self.recent.get("log_duration"):
            log_duration: Tuple[float, Optional[float]] = update("log_duration", (LOG_CENTRE, FLAT_LOG_SD))
        else:
            log_duration = (0.0, None)
        mass = self.profile_mass if len(self.profile_mass) == profiles else [0.0] * profiles
        total = sum(mass) + profiles
        weights = tuple((1.0 + m) / total for m in mass)
        return ReachPriors(update("stop_along", along), update("stop_across", across), update("curve", curve),
                           update("skew", skew), log_duration, weights, self.reaches, self.rest_places())

    # ---------------------------------------------------------------- the file

    def to_data(self) -> Dict[str, Any]:
        """A plain mapping for YAML."""
        return {"reaches": self.reaches,
                "recent": {k: [round(v, 5) for v in self.recent.get(k, [])] for k in FIELDS},
                "profile_mass": [round(m, 4) for m in self.profile_mass],
                "rests": [[round(v, 4) for v in r] for r in self.rests]}

    @classmethod
    def from_data(cls, data: Any, source: str) -> "PersonModel":
        """The model of a mapping written by to_data; TreeError naming `source` and the key."""
        if data is None:
            return cls()
        if not isinstance(data, dict):
            raise TreeError(source, "", "expected a mapping (reaches, recent, profile_mass, rests)")
        unknown = sorted(str(k) for k in data if k not in ("reaches", "recent", "profile_mass", "rests"))
        if unknown:
            raise TreeError(source, unknown[0], "unknown key (expected reaches, recent, profile_mass, rests)")
        reaches = data.get("reaches", 0)
        if isinstance(reaches, bool) or not isinstance(reaches, int) or reaches < 0:
            raise TreeError(source, "reaches", "expected a whole number >= 0, got %r" % (reaches,))
        recent = data.get("recent") or {}
        if not isinstance(recent, dict):
            raise TreeError(source, "recent", "expected a mapping of %s" % ", ".join(FIELDS))
        model = cls(reaches=reaches)
        for key, values in recent.items():
            if key not in FIELDS:
                raise TreeError(source, "recent/%s" % key, "unknown key (expected one of %s)" % ", ".join(FIELDS))
            model.recent[key] = _numbers(values, source, "recent/%s" % key)[-KEPT:]
        model.profile_mass = _numbers(data.get("profile_mass") or [], source, "profile_mass")
        rests = data.get("rests") or []
        if not isinstance(rests, list):
            raise TreeError(source, "rests", "expected a list of [x, y] in metres")
        for k, place in enumerate(rests):
            xy = _numbers(place, source, "rests/%d" % k)
            if len(xy) != 2:
                raise TreeError(source, "rests/%d" % k, "expected [x, y] in metres, got %r" % (place,))
            model.rests.append(xy)
        del model.rests[:-KEPT]
        return model

    @classmethod
    def load(cls, path: str) -> "PersonModel":
        """The model kept in `path`; a new person when the file does not exist yet."""
        if not os.path.exists(path):
            return cls()
        return cls.from_data(read_yaml(path), path)

    def save(self, path: str) -> None:
        """Write the model to `path` (atomically: a crash leaves the old file or the new one)."""
        folder = os.path.dirname(os.path.abspath(path))
        os.makedirs(folder, exist_ok=True)
        handle, temporary = tempfile.mkstemp(dir=folder, prefix=".person-", suffix=".yaml")
        try:
            with os.fdopen(handle, "w", encoding="utf-8") as stream:
                stream.write("# hrc_tree intention: the reaches learned of one person (hrc_tree.person)\n")
                yaml.safe_dump(self.to_data(), stream, default_flow_style=None, sort_keys=False)
            os.replace(temporary, path)
        except BaseException:
            if os.path.exists(temporary):
                os.unlink(temporary)
            raise


def _numbers(values: Any, source: str, where: str) -> List[float]:
    if not isinstance(values, list) or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in values):
        raise TreeError(source, where, "expected a list of finite numbers")
    return [float(v) for v in values]
