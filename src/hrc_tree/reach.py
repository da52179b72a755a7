"""A person's hand movements: a minimum-jerk profile along a lift arc with a slight lateral curve,
ending beside the object rather than at its centre (Flash & Hogan 1985). Used by the simulated
person (hrc_tree.sim, sim_human) and by the intention benchmark."""

import math
from dataclasses import dataclass
from typing import Sequence, Tuple

import numpy as np

from hrc_tree.geometry import min_jerk

UP = np.array([0.0, 0.0, 1.0])


@dataclass
class HandPath:
    """A movement from `start` to `end` taking `duration` s: minimum-jerk along the chord, plus a
    bump of `lift` m upwards and `curve` m sideways (sin(π·s), s the share done)."""

    start: np.ndarray
    end: np.ndarray
    duration: float
    lift: float = 0.0
    curve: float = 0.0

    def at(self, t: np.ndarray) -> np.ndarray:
        """Hand positions (…×3) at times t (s since the movement's onset; clipped to the ends)."""
        t = np.asarray(t, dtype=float)
        s = min_jerk(t / self.duration if self.duration > 0 else np.ones_like(t))[..., None]
        chord = self.end[:2] - self.start[:2]
        length = float(np.linalg.norm(chord))
        normal = np.array([-chord[1], chord[0], 0.0]) / length if length > 1e-9 else np.zeros(3)
        bump = np.sin(math.pi * s)
        return self.start + s * (self.end - self.start) + bump * (self.lift * UP + self.curve * normal)


@dataclass
class ReachStyle:
    """Ranges of a person's reach, sampled per reach."""

    duration: Tuple[float, float] = (1.0, 1.5)     # s
    lift: Tuple[float, float] = (0.03, 0.12)       # m of the arc over the table
    curve: Tuple[float, float] = (-0.04, 0.04)     # m of the lateral curve
    beside: Tuple[float, float] = (0.03, 0.06)     # m between the object's axis and the grasp point
    above: Tuple[float, float] = (0.02, 0.06)      # m between the object's position and the grasp point
    spread: float = math.radians(70)               # the grasp point's bearing: ± this from the hand's side


def grasp_point(rng: np.random.Generator, start: Sequence[float], obj: Sequence[float],
                style: ReachStyle = ReachStyle()) -> np.ndarray:
    """Where the hand stops to grasp `obj`: beside it, on the side the hand comes from."""
    start_v, obj_v = np.asarray(start, dtype=float), np.asarray(obj, dtype=float)
    towards = start_v[:2] - obj_v[:2]
    angle = math.atan2(towards[1], towards[0]) + rng.uniform(-style.spread, style.spread)
    side = rng.uniform(*style.beside)
    return np.array([obj_v[0] + side * math.cos(angle), obj_v[1] + side * math.sin(angle),
                     obj_v[2] + rng.uniform(*style.above)])


def random_reach(rng: np.random.Generator, start: Sequence[float], obj: Sequence[float],
                 style: ReachStyle = ReachStyle()) -> HandPath:
    """A reach from `start` to beside `obj`, its shape drawn from `style`."""
    end = grasp_point(rng, start, obj, style)
    return HandPath(np.asarray(start, dtype=float), end, rng.uniform(*style.duration),
                    rng.uniform(*style.lift), rng.uniform(*style.curve))


class PersonMotion:
    """A simulated person's hand paths (hrc_tree.simulated.Motion): reaches drawn by random_reach,
    carries and returns on a minimum-jerk lift arc, grasps and releases in place. A carried
    object keeps its offset from the hand (`carry_offset`, object minus hand, set at the grasp),
    so the carry aims the hand where the object lands on its goal."""

    def __init__(self, rng: np.random.Generator, style: ReachStyle = ReachStyle()) -> None:
        self.rng = rng
        self.style = style
        self.carry_offset = np.zeros(3)

    def plan(self, phase: str, start: Sequence[float], target: Sequence[float], duration: float) -> HandPath:
        """The path of one phase (`duration` is the script's; reaches draw their own)."""
        begin = np.asarray(start, dtype=float)
        end = np.asarray(target, dtype=float)
        if phase == "reach":
            return random_reach(self.rng, begin, end, self.style)
        if phase == "carry":
            end = end - self.carry_offset
            return HandPath(begin, end, duration, self.rng.uniform(*self.style.lift))
        if phase == "return":
            return HandPath(begin, end, duration, self.rng.uniform(*self.style.lift) / 2)
        return HandPath(begin, begin, duration)               # grasp, place: the hand stays
