"""What the world says is done: objects resting at their goals (docs/DESIGN.md §4, step 3).

A leaf is DONE once its object rests at its goal, whoever placed it and whether or not anybody saw
them do it. `GoalWatch` reads a stream of object positions (the simulator's or the real world's
/hrc/object_poses) and tells which objects are at their goals now (a robot never starts those) and
which rest there: at the goal, on the table, and still for `settle` seconds (an object still in a
gripper or a hand is carried or being set down, and moves), and which are off the table (lifted:
in a hand or a gripper).
"""

import math
from dataclasses import dataclass
from typing import Dict, Mapping, Optional, Sequence, Set

Point = Sequence[float]


@dataclass(frozen=True)
class GoalTolerance:
    """How close is at the goal, and how still is resting."""

    distance: float = 0.03      # m, in the table plane (the intention tracker's Done)
    height: float = 0.02        # m between the object's bottom and its goal's height
    still: float = 0.005        # m an object may move while resting (tremor, settling)
    settle: float = 1.0         # s at the goal and still before it counts as resting


class GoalWatch:
    """Objects at their goals, and those resting there, from their positions over time."""

    def __init__(self, goals: Mapping[str, Point], tolerance: Optional[GoalTolerance] = None) -> None:
        self.goals = {name: tuple(float(v) for v in goal) for name, goal in goals.items()}
        self.tolerance = tolerance or GoalTolerance()
        self.at_goal: Set[str] = set()
        self.resting: Set[str] = set()
        self.lifted: Set[str] = set()
        self.positions: Dict[str, Point] = {}
        self._anchor: Dict[str, Point] = {}      # where a still object at its goal was first seen
        self._since: Dict[str, float] = {}       # ... and when
        self.seen = False                        # any positions yet

    def update(self, positions: Mapping[str, Point], t: float) -> None:
        """Take the latest positions (objects not named keep their state) at time `t` (s)."""
        tol = self.tolerance
        self.seen = True
        for name, position in positions.items():
            goal = self.goals.get(name)
            if goal is None or not all(math.isfinite(v) for v in position):
                continue
            self.positions[name] = tuple(position)
            if abs(position[2] - goal[2]) > tol.height:
                self.lifted.add(name)
            else:
                self.lifted.discard(name)
            there = (math.hypot(position[0] - goal[0], position[1] - goal[1]) <= tol.distance
                     and abs(position[2] - goal[2]) <= tol.height)
            if not there:
                self.at_goal.discard(name)
                self.resting.discard(name)
                self._anchor.pop(name, None)
                continue
            self.at_goal.add(name)
            anchor = self._anchor.get(name)
            if anchor is None or math.dist(anchor, position) > tol.still:
                self._anchor[name], self._since[name] = tuple(position), t
                self.resting.discard(name)
            elif t - self._since[name] >= tol.settle:
                self.resting.add(name)
