"""Human intention from the hand's motion (paper §3.3): SimScore, Chance, Started, Done.

One :class:`IntentionTracker` follows one person. It is driven by plain calls with explicit time
stamps and imports no ROS module::

    tracker = IntentionTracker({name: (start, goal)}, config)
    tracker.update_objects({name: (x, y, z)}, t)      # object poses (objects move)
    views = tracker.update_hand((x, y, z) or None, t)  # one camera frame -> one view per object

An *episode* is one reach. It starts when the hand leaves the home zone; H0 is the hand position at
that moment. Every later frame whose hand lies at least ``min_displacement`` from H0 is *scored*:

- SimScore_i = cos∠(O_i − H0, O_i − H_t) for each candidate object (``rule: paper``);
- Chance +1 for the object(s) with the highest SimScore; on a tie, every tied object gets +1, except
  the one(s) that were highest in the previous scored frame, which get +2;
- Started: once the leading Chance beats the runner-up by the margin, that object is Started (one per
  episode), and scoring stops until the next episode;
- Done: the Started object rests at its goal (within ``goal_tolerance``): this person placed it.

Candidates are the objects that are neither Done nor resting at their goal (nobody reaches for a
placed object), minus the one that :meth:`IntentionTracker.new_episode` took from the person.
After Done, the next episode starts when the hand has been back in the home zone and leaves it.
A hand back home before Started abandons the episode (the chances go back to 0); after Started,
the Started object stays Started until it is Done, another object is Started, or a new episode.
Without a home zone (``home_radius: 0``) an episode starts at the first hand frame (and after Done).

Three rules give the SimScore and the rank that Chance goes by. ``rule: paper`` (:class:`PaperRule`) is
the paper's; on reaches shaped like a person's it names a wrong object in about half of them, because
the angle seen from an object barely changes for objects far away or in line behind the target.
``rule: reach`` (:class:`ReachRule`) also uses how far the hand is going, and is right but late.
``rule: bayes`` (:class:`BayesRule`, the default) is each object's posterior under a minimum-jerk
reach model with the person's reach duration, and is right about as often and earlier.
bench/intention.py measures the three side by side. Chance, Started and Done are the same for all.
"""

import math
from collections import deque
from dataclasses import dataclass
from typing import Any, Deque, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from hrc_tree import settings
from hrc_tree.files import config_file
from hrc_tree.geometry import min_jerk
from hrc_tree.settings import FieldParser, choice, in_range, optional, vector

Vec3 = Tuple[float, float, float]
Track = Sequence[Tuple[float, np.ndarray]]   # (t, hand position) samples, oldest first
RULES = ("paper", "reach", "bayes")
_EPS = 1e-9  # m: shorter vectors have no direction


@dataclass(frozen=True)
class IntentionConfig:
    """Thresholds of the tracker (table frame, metres, seconds)."""

    home_centre: Optional[Vec3] = (0.55, 0.0, 0.15)
    home_radius: float = 0.04          # m; 0 or no centre: no home zone
    min_displacement: float = 0.02     # m from H0 before a frame is scored
    margin: float = 4.0                # Chance units (about frames) the leader must be ahead by
    margin_s: Optional[float] = 0.06   # if set, the margin in seconds instead (× frame_rate)
    frame_rate: float = 30.0           # Hz of the hand positions (used with margin_s)
    goal_tolerance: float = 0.03       # m: an object this close to its goal rests there
    tie_tolerance: float = 1e-9        # rule paper: SimScores this close to the highest tie
    rule: str = "bayes"                # paper | reach | bayes (measured in bench/intention.py)
    path_tolerance: float = 0.05       # m: rule reach, paths this much farther from the hand tie
    reach_noise: float = 0.01          # m: rule reach, noise of the hand's distance from rest
    reach_confidence: float = 9.0      # rule reach: fits within this many noise² of the best count
    reach_duration: Tuple[float, float] = (0.5, 3.0)   # s: rule reach, shortest and longest reach
    reach_slack: float = 0.08          # m: rule reach, slack on the reach length
    bayes_duration: Tuple[float, float] = (1.0, 1.5)   # s: rule bayes, a reach's shortest and longest
    bayes_noise: float = 0.01          # m: rule bayes, the hand's noise per axis (with the model's misfit)
    bayes_noise_time: float = 0.0667   # s: rule bayes, the noise's correlation time (sample weights)
    bayes_grasp_offset: float = 0.035  # m: rule bayes, the grasp point lies this far short of the object
    bayes_grasp_spread: Tuple[float, float] = (0.015, 0.03)   # m: rule bayes, its spread along, across
    bayes_curve: float = 0.025         # m: rule bayes, spread of the lateral curve
    bayes_odds: float = 20.0           # rule bayes: objects within this factor of the most likely tie

    def __post_init__(self) -> None:
        if self.rule not in RULES:
            raise ValueError("rule must be one of %s, got %r" % (", ".join(RULES), self.rule))
        if self.margin_frames() <= 0:
            raise ValueError("the Started margin must be > 0")
        for name in ("reach_duration", "bayes_duration"):
            short, long = getattr(self, name)
            if not 0 < short <= long:
                raise ValueError("%s must be [shortest, longest] with 0 < shortest <= longest" % name)

    def margin_frames(self) -> float:
        """The Started margin in Chance units: margin_s × frame_rate if margin_s is set, else margin."""
        if self.margin_s is not None:
            return float(self.margin_s) * self.frame_rate
        return float(self.margin)


@dataclass(frozen=True)
class ObjectStatusView:
    """The tracker's view of one object (the fields of hrc_tree/ObjectStatus.msg)."""

    object: str
    sim_score: float
    chance: float
    started: bool
    done: bool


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


_REST_LEAD = 0.25   # s before H0 that the hand is taken to be still at rest


def rest_position(track: Track) -> np.ndarray:
    """Where the hand rested before the reach, on the table plane: the mean of the track's samples
    older than 0.25 s before H0 (its last sample), else its oldest sample."""
    t_h0 = track[-1][0]
    resting = [p for t, p in track if t <= t_h0 - _REST_LEAD] or [track[0][1]]
    return np.mean(resting, axis=0)[:2]


class PaperRule:
    """The paper's SimScore; scores within ``tie_tolerance`` of the highest tie."""

    def __init__(self, config: IntentionConfig, track: Track) -> None:
        self.h0 = track[-1][1]
        self.tolerance = config.tie_tolerance

    def update(self, hand: np.ndarray, t: float) -> None:
        """The paper's score has no memory."""

    def score(self, hand: np.ndarray, objects: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """(SimScore, rank) of each object; Chance goes to the highest rank."""
        sim = paper_scores(self.h0, hand, objects)
        return sim, sim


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

    The rest position is :func:`rest_position` of the track.
    """

    _T0_STEP = 0.04     # s: grid of onsets
    _T_STEP = 0.1       # s: grid of durations

    def __init__(self, config: IntentionConfig, track: Track) -> None:
        t_h0 = track[-1][0]
        self.origin = rest_position(track)
        self.tolerance = config.path_tolerance
        self.slack = config.reach_slack
        self._spread = config.reach_confidence * config.reach_noise ** 2
        short, long = config.reach_duration
        durations = np.arange(short, long + 1e-9, self._T_STEP)
        onsets = np.arange(track[0][0] - short, t_h0 + 1e-9, self._T0_STEP)   # up to H0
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

    def score(self, hand: np.ndarray, objects: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """(SimScore, rank) of each object; Chance goes to the highest rank (-inf: to none)."""
        path = objects[:, :2] - self.origin
        length = np.sqrt(np.einsum("ij,ij->i", path, path))
        h = hand[:2] - self.origin
        along = np.clip((path @ h) / np.maximum(length * length, _EPS), 0.0, 1.0)
        off = path * along[:, None] - h
        distance = np.sqrt(np.einsum("ij,ij->i", off, off))
        low, high = self.reach_bounds()
        fits = (length >= low - self.slack) & (length <= high + self.slack)
        return (np.where(fits, np.exp(-distance / self.tolerance), 0.0),
                np.where(fits, -distance, -np.inf))


class BayesRule:
    """``rule: bayes``: the posterior of each object being the reach's goal, from a minimum-jerk reach
    model (Flash & Hogan 1985) fitted to the hand's path on the table plane.

    Hypothesis (object i, onset t0, duration T): from its rest position r the hand follows
    y(t) = s·(G_i + a·u_i + q·n_i) + c·sin(π·s)·n_i, s = min_jerk((t − t0)/T). G_i is where a person
    grasps object i: ``bayes_grasp_offset`` short of its centre, on the side the hand comes from; u_i
    is the unit vector from r towards it, n_i its normal. The grasp point's scatter a (along) and q
    (across) and the lateral curve c are Gaussian (``bayes_grasp_spread``, ``bayes_curve``); the hand
    is seen with Gaussian noise ``bayes_noise`` per axis. a, q and c enter linearly, so the evidence of
    a hypothesis is a closed-form Gaussian integral of a few running sums over the samples. t0 runs
    over a grid of the second before H0, T over ``bayes_duration``, both uniform.
    SimScore_i = P(i | path); rank = log P(i | path); objects within a factor ``bayes_odds`` of the
    most likely one tie.
    """

    _T0_STEP = 0.02     # s: grid of onsets
    _T0_SPAN = 1.0      # s: onsets considered before H0
    _T_STEP = 0.05      # s: grid of durations

    def __init__(self, config: IntentionConfig, track: Track) -> None:
        t_h0 = track[-1][0]
        self.origin = rest_position(track)
        self.tolerance = math.log(config.bayes_odds)
        self._inv_noise2 = config.bayes_noise ** -2
        self._offset = config.bayes_grasp_offset
        along, across = config.bayes_grasp_spread
        self._prior = (along ** -2, across ** -2, config.bayes_curve ** -2)
        short, long = config.bayes_duration
        durations = np.arange(short, long + 1e-9, self._T_STEP)
        onsets = np.arange(t_h0 - self._T0_SPAN, t_h0 + 1e-9, self._T0_STEP)
        grid_t0, grid_t = np.meshgrid(onsets, durations)
        self._t0 = grid_t0.ravel()
        self._inv_t = 1.0 / grid_t.ravel()
        self._noise_time = config.bayes_noise_time
        self._last_t: Optional[float] = None
        n = self._t0.size
        self._ss = np.zeros(n)          # Σ s²
        self._sb = np.zeros(n)          # Σ s·b   (b = sin(π s))
        self._bb = np.zeros(n)          # Σ b²
        self._sy = np.zeros((n, 2))     # Σ s·y   (y = hand − rest, on the table plane)
        self._by = np.zeros((n, 2))     # Σ b·y
        for t, position in track:
            self.update(position, t)

    def update(self, hand: np.ndarray, t: float) -> None:
        """One more sample of the hand on the table plane, weighted by the share of a noise
        correlation time it covers (faster cameras see the same errors more often)."""
        weight = 1.0 if self._last_t is None else min(1.0, max(t - self._last_t, 0.0) / self._noise_time)
        self._last_t = t
        y = hand[:2] - self.origin
        s = min_jerk((t - self._t0) * self._inv_t)
        b = np.sin(math.pi * s)
        ws = weight * s
        wb = weight * b
        self._ss += ws * s
        self._sb += ws * b
        self._bb += wb * b
        self._sy += ws[:, None] * y
        self._by += wb[:, None] * y

    def score(self, hand: np.ndarray, objects: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """(SimScore, rank) of each object: its posterior, and the log of it."""
        path = objects[:, :2] - self.origin
        distance = np.maximum(np.linalg.norm(path, axis=1), _EPS)
        u = path / distance[:, None]
        normal = np.stack([-u[:, 1], u[:, 0]], axis=1)
        reach = np.maximum(distance - self._offset, 0.0)                  # |G_i|
        w = self._inv_noise2
        ss, sb, bb = self._ss[:, None], self._sb[:, None], self._bb[:, None]
        sy_u, sy_n, by_n = self._sy @ u.T, self._sy @ normal.T, self._by @ normal.T   # (grid, objects)
        # e = y − s·G_i: the part of eᵀe that differs between hypotheses
        ee = -2.0 * reach * sy_u + reach * reach * ss
        # along u: one parameter (a)
        p_a = self._prior[0] + w * ss
        r_a = w * (sy_u - reach * ss)
        log_ev = -0.5 * w * ee + 0.5 * r_a * r_a / p_a - 0.5 * np.log(p_a)
        # along n: two (q, c), precision [[p_q, k], [k, p_c]]
        p_q, p_c, k = self._prior[1] + w * ss, self._prior[2] + w * bb, w * sb
        r_q, r_c = w * sy_n, w * by_n
        det = p_q * p_c - k * k
        log_ev += 0.5 * (p_c * r_q * r_q - 2.0 * k * r_q * r_c + p_q * r_c * r_c) / det - 0.5 * np.log(det)
        top = log_ev.max(axis=0)
        per_object = top + np.log(np.exp(log_ev - top).sum(axis=0))
        best = per_object.max()
        log_post = per_object - (best + math.log(float(np.exp(per_object - best).sum())))
        return np.exp(log_post), log_post


_RULES = {"paper": PaperRule, "reach": ReachRule, "bayes": BayesRule}

# episode phases
_WAIT = "wait"          # for the hand to be in the home zone
_HOME = "home"          # the hand is in the home zone; the episode starts when it leaves
_SCORING = "scoring"    # H0 set (or set by the next hand frame), frames are scored
_STARTED = "started"    # this episode's object is Started; waiting for Done
_HOME_TRACK_S = 1.0     # s of hand positions kept while the hand is at home (for the reach rule)


class IntentionTracker:
    """The intention tracker of one person over a set of objects (see the module's doc)."""

    def __init__(self, objects: Mapping[str, Any], config: Optional[IntentionConfig] = None) -> None:
        """`objects`: name -> (start, goal), or name -> an object with .start and .goal."""
        if not objects:
            raise ValueError("the intention tracker needs at least one object")
        self.config = config or IntentionConfig()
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
        self._home = (None if self.config.home_centre is None or self.config.home_radius <= 0
                      else np.array(_point(self.config.home_centre, "home_centre")))
        self.reset()

    # ------------------------------------------------------------------ inputs

    def reset(self) -> None:
        """Forget everything: objects back at their starts, nothing Started or Done."""
        self._pos = self._start.copy()
        self._done: np.ndarray = np.zeros(len(self.names), dtype=bool)
        self._claim = -1
        self._lost = -1
        self._hand: Optional[np.ndarray] = None
        self._home_track: List[Tuple[float, np.ndarray]] = []
        self._h0: Optional[np.ndarray] = None
        self._rule: Any = None
        self._clear_scores()
        self._phase = _SCORING if self._home is None else _WAIT

    def update_objects(self, positions: Mapping[str, Sequence[float]], t: float) -> None:
        """New object positions (table frame) from the pose topic, stamped t (the rules do not use the
        stamp). Names not in the task are ignored: the topic may carry other things."""
        for name, position in positions.items():
            i = self._index.get(name)
            if i is not None:
                self._pos[i] = _point(position, "position of %s" % name)
        self._check_done()

    def update_hand(self, position: Optional[Sequence[float]], t: float) -> List[ObjectStatusView]:
        """One camera frame: the hand position (table frame), or None when no hand was seen."""
        if position is None:
            return self.status()
        hand = np.array(_point(position, "hand position"))
        self._hand = hand
        at_home = self._home is not None and float(np.linalg.norm(hand - self._home)) <= self.config.home_radius
        phase = self._phase
        if phase == _WAIT:
            if at_home:
                self._enter_home(hand, t)
        elif phase == _HOME:
            if at_home:
                track = self._home_track
                track.append((t, hand))
                while t - track[0][0] > _HOME_TRACK_S:
                    track.pop(0)
            else:
                self._begin(hand, t, self._home_track)
        elif at_home:                          # back home: this reach is over
            if phase == _SCORING:
                self._clear_scores()
            self._enter_home(hand, t)
        elif phase == _SCORING:
            if self._h0 is None:
                self._begin(hand, t, [])
            else:
                self._score_frame(hand, t)
        self._check_done()
        return self.status()

    def new_episode(self, t: float) -> None:
        """The person was sent elsewhere (a resolution they lost): drop the Started object and start
        a new episode from the current hand position (or the next one seen). The dropped object is
        not a candidate in that episode."""
        self._lost, self._claim = self._claim, -1
        self._phase = _SCORING
        if self._hand is None:
            self._h0 = None
            self._clear_scores()
        else:
            self._begin(self._hand, t, [])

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
        """Where the current episode started (None between episodes)."""
        if self._h0 is None or self._phase not in (_SCORING, _STARTED):
            return None
        return (float(self._h0[0]), float(self._h0[1]), float(self._h0[2]))

    # ------------------------------------------------------------------ the rules

    def _clear_scores(self) -> None:
        n = len(self.names)
        self._chance = np.zeros(n)
        self._sim = np.zeros(n)
        self._prev_top: np.ndarray = np.zeros(n, dtype=bool)
        self._excluded: np.ndarray = np.zeros(n, dtype=bool)

    def _enter_home(self, hand: np.ndarray, t: float) -> None:
        self._phase = _HOME
        self._home_track = [(t, hand)]

    def _begin(self, hand: np.ndarray, t: float, before: Track) -> None:
        """A new episode from `hand`; `before`: the hand's samples just before, oldest first."""
        self._clear_scores()
        if self._lost >= 0:                    # the object a resolution took away
            self._excluded[self._lost] = True
            self._lost = -1
        self._h0 = hand.copy()
        self._phase = _SCORING
        self._rule = self._rule_class(self.config, list(before) + [(t, self._h0)])
        self._home_track = []

    def _at_goal(self) -> np.ndarray:
        gap = self._pos - self._goal
        return np.einsum("ij,ij->i", gap, gap) <= self.config.goal_tolerance ** 2

    def _score_frame(self, hand: np.ndarray, t: float) -> None:
        self._rule.update(hand, t)
        if float(np.linalg.norm(hand - self._h0)) < self.config.min_displacement:
            return
        candidates = ~(self._done | self._excluded | self._at_goal())
        if not candidates.any():
            return
        sim, rank = self._rule.score(hand, self._pos)
        self._sim = np.where(candidates, sim, 0.0)
        best = rank[candidates].max()
        if best == -np.inf:                    # no candidate fits this frame
            return
        top = candidates & (rank >= best - self._rule.tolerance)
        if np.count_nonzero(top) > 1:
            self._chance += np.where(top, np.where(self._prev_top, 2.0, 1.0), 0.0)
        else:
            self._chance += top
        self._prev_top = top
        ranked = np.where(candidates, self._chance, -np.inf)
        lead = int(np.argmax(ranked))
        ranked[lead] = -np.inf
        runner_up = max(float(ranked.max()), 0.0)
        if self._chance[lead] - runner_up >= self._margin:
            self._claim = lead
            self._phase = _STARTED

    def _check_done(self) -> None:
        i = self._claim
        if i < 0:
            return
        gap = self._pos[i] - self._goal[i]
        if float(gap @ gap) <= self.config.goal_tolerance ** 2:
            self._done[i] = True
            self._claim = -1
            if self._home is None:
                self._phase, self._h0 = _SCORING, None
            else:
                self._phase = _WAIT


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
    "min_displacement": in_range(0.0),
    "margin": in_range(0.0, low_open=True),
    "margin_s": optional(in_range(0.0, low_open=True)),
    "frame_rate": in_range(0.0, low_open=True),
    "goal_tolerance": in_range(0.0),
    "tie_tolerance": in_range(0.0),
    "rule": choice(RULES),
    "path_tolerance": in_range(0.0, low_open=True),
    "reach_noise": in_range(0.0, low_open=True),
    "reach_confidence": in_range(0.0, low_open=True),
    "reach_duration": vector(2, in_range(0.0, low_open=True)),
    "reach_slack": in_range(0.0),
    "bayes_duration": vector(2, in_range(0.0, low_open=True)),
    "bayes_noise": in_range(0.0, low_open=True),
    "bayes_noise_time": in_range(0.0, low_open=True),
    "bayes_grasp_offset": in_range(0.0),
    "bayes_grasp_spread": vector(2, in_range(0.0, low_open=True)),
    "bayes_curve": in_range(0.0, low_open=True),
    "bayes_odds": in_range(1.0),
}


def load_intention_config(path: str) -> IntentionConfig:
    """The `intention:` section of a config file such as config/intention.yaml."""
    return settings.load_section(path, "intention", IntentionConfig(), INTENTION_FIELDS, CONFIG_SECTIONS)
