"""Pick-and-place on the simulated Baxter, stepped with the physics (never blocking).

A goal names an object (and optionally the arm and where to place it). The plan is solved up
front with IK — approach above the grasp point, descend, close the gripper, lift, carry above the
goal, lower, open, retreat, go home — so an unreachable goal fails at once with a reason. Each
move is a joint-space trajectory through IK waypoints (straight lines for the vertical moves),
timed by Baxter's joint velocity limits × the scene's speed_scale on a minimum-jerk profile.

The grasp: the fingers close with the gripper's force; once both have touched the object, the
grasp is rigid until the gripper opens (hrc_tree.sim.grasp, shared with the electric gripper of
Baxter's API); a close that ends without holding the object is a miss. Cancel before the grasp:
retreat up and go home; after it: put the object back down where it was picked, open, retreat, go
home. Hold freezes the arm (and the
plan's clock) until resumed; a cancel ends a hold.
"""

import math
from dataclasses import dataclass, field
from typing import List, Optional, Sequence, Tuple

import numpy as np
import pybullet as p

from hrc_tree.intention import min_jerk
from hrc_tree.sim.baxter import ARM_JOINTS, ARMS, GRIPPER_FRAME
from hrc_tree.sim.world import World

GRASP_BELOW = 0.015         # m the gripper frame (the fingertips) goes below the grasp point
LINE_STEP = 0.03            # m between IK waypoints of a straight move
SETTLE_TIME = 1.0           # s a move may take beyond its trajectory to reach its end
SETTLE_ERROR = 0.02         # rad: a move has arrived
GRIPPER_TIME = 0.8          # s to close or open the gripper
SLIP_DISTANCE = 0.05        # m: a held object this far from where it was grasped has slipped


@dataclass
class Phase:
    """One step of a plan: a move through joint waypoints, or the gripper closing / opening."""

    name: str
    waypoints: List[List[float]] = field(default_factory=list)
    gripper: Optional[float] = None       # 0 close, 1 open
    duration: float = 0.0
    elapsed: float = 0.0


@dataclass
class Outcome:
    """How a goal ended."""

    success: bool
    reason: str
    arm: str


def down(yaw: float = 0.0) -> Tuple[float, float, float, float]:
    """The gripper pointing down, its fingers closing along the world's y axis turned by `yaw`."""
    return p.getQuaternionFromEuler((math.pi, 0.0, yaw))


class PickPlace:
    """One goal at a time for the whole robot; `update(dt)` before every physics step."""

    def __init__(self, world: World) -> None:
        self.world = world
        self.spec = world.scene.robot
        self.robot = world.robot
        self.kin = world.kinematics
        self.object = ""
        self.arm = ""
        self.phases: List[Phase] = []
        self.index = 0
        self.held = False
        self.outcome: Optional[Outcome] = None       # set when a goal ends; the caller clears it
        self.cancelled = False
        self.reason = ""
        self.pick_point = np.zeros(3)
        self.target_goal = np.zeros(3)
        self.limits = {arm: np.array([self.robot.limits[j][2] for j in ARM_JOINTS[arm]]) * self.spec.speed_scale
                       for arm in ARMS}

    # ------------------------------------------------------------- requests

    @property
    def busy(self) -> bool:
        """Whether a goal runs."""
        return bool(self.phases) and self.index < len(self.phases)

    @property
    def grasped(self) -> bool:
        """Whether the arm of the goal holds an object (its gripper's rigid hold)."""
        return self.arm in self.world.grasps and bool(self.world.grasps[self.arm].held)

    @property
    def phase(self) -> str:
        """The running phase's name ('idle' when none)."""
        return self.phases[self.index].name if self.busy else "idle"

    @property
    def progress(self) -> float:
        """Share of the plan's phases done."""
        return self.index / len(self.phases) if self.phases else 0.0

    def start(self, name: str, arm: str = "", place: Optional[Sequence[float]] = None) -> str:
        """Begin a goal; '' when accepted, else why it is refused (nothing changes then)."""
        if self.busy:
            return "busy with %s: cancel it first" % self.object
        scene = self.world.scene
        if name not in scene.objects:
            return "unknown object %r (known: %s)" % (name, ", ".join(sorted(scene.objects)))
        if arm and arm not in ARMS:
            return "unknown arm %r (left or right)" % arm
        spec = scene.objects[name]
        goal = np.asarray(place if place is not None else spec.goal, dtype=float)
        here = self.world.object_resting_position(name)
        if self.world.held_by_person is not None and self.world.held_by_person[0] == name:
            return "%s is not on the table (someone holds it)" % name
        if abs(here[2]) > 0.02 or not self._on_table(here):
            return "%s is not on the table (at %.2f, %.2f, %.2f)" % (name, here[0], here[1], here[2])
        if np.linalg.norm(here[:2] - goal[:2]) <= self.spec.goal_tolerance:
            return "%s is already at its goal" % name
        if not self._on_table(goal):
            return "the place pose (%.2f, %.2f) is not on the table" % (goal[0], goal[1])
        arms = [arm] if arm else sorted(ARMS, key=lambda a: abs(here[1] - (0.3 if a == "left" else -0.3)))
        why = ""
        for candidate in arms:
            plan = self._plan(candidate, name, here, goal)
            if isinstance(plan, str):
                why = why or plan
                continue
            self.object, self.arm, self.phases, self.index = name, candidate, plan, 0
            self.outcome, self.cancelled, self.reason = None, False, ""
            self.pick_point, self.target_goal = here, goal
            self._begin()
            return ""
        return why

    def cancel(self) -> None:
        """Preempt the goal: retreat, or put the object back down first if it is held."""
        if not self.busy or self.cancelled:
            return
        self.cancelled = True
        self.held = False                   # a cancelled goal winds down even if it was held
        q = self.robot.arm_positions(self.arm)
        up = self._at(self.arm, q)[0] + (0.0, 0.0, self.spec.approach_height)
        if not self.grasped:
            self._replace([Phase("retreat", self._line(self.arm, q, up) or [q]), self._home_phase(self.arm)])
            return
        spec = self.world.scene.objects[self.object]
        plan = self._put_down(self.arm, self.pick_point, spec.grasp_height, q)
        if isinstance(plan, str):                       # cannot go back: put it down right below
            here = self.world.object_resting_position(self.object)
            plan = self._put_down(self.arm, (here[0], here[1], 0.0), spec.grasp_height, q)
        self._replace(plan if not isinstance(plan, str) else [Phase("release", gripper=1.0), self._home_phase(self.arm)])

    def stop_homing(self) -> None:
        """End the goal now if all that is left is going home (a next goal waits)."""
        if self.busy and self.phase == "home":
            self._finish()

    def set_hold(self, on: bool) -> None:
        """Freeze (True) or resume (False) the arm."""
        if on and not self.held:
            for arm in ARMS:
                self.robot.set_arm_targets(arm, self.robot.arm_positions(arm))
        self.held = on

    # ------------------------------------------------------------- stepping

    def update(self, dt: float) -> None:
        """Advance the running goal by dt (call before each physics step)."""
        if not self.busy or self.held:
            return
        phase = self.phases[self.index]
        phase.elapsed += dt
        if phase.gripper is not None:
            if phase.elapsed >= GRIPPER_TIME:
                self._gripper_done(phase)
            return
        s = float(min_jerk(np.array(min(1.0, phase.elapsed / phase.duration) if phase.duration > 0 else 1.0)))
        self.robot.set_arm_targets(self.arm, self._along(phase.waypoints, s))
        if self.grasped and not self.cancelled and self._slipped():
            self._fail("%s slipped out of the gripper" % self.object)
            return
        if phase.elapsed >= phase.duration:
            error = np.max(np.abs(np.asarray(self.robot.arm_positions(self.arm)) - phase.waypoints[-1]))
            if error <= SETTLE_ERROR or phase.elapsed >= phase.duration + SETTLE_TIME:
                self._next()

    def _gripper_done(self, phase: Phase) -> None:
        if phase.gripper == 0.0 and self.world.grasps[self.arm].held != self.object:
            self._fail("missed %s: the fingers closed on nothing" % self.object)
            return
        self._next()

    def _next(self) -> None:
        self.index += 1
        if self.index < len(self.phases):
            self._begin()
        else:
            self._finish()

    def _begin(self) -> None:
        phase = self.phases[self.index]
        phase.elapsed = 0.0
        if phase.gripper is not None:
            self.world.grasps[self.arm].drive(phase.gripper)      # opening lets go at once
            return
        current = self.robot.arm_positions(self.arm)
        phase.waypoints = [list(current)] + phase.waypoints
        phase.duration = self._duration(self.arm, phase.waypoints)

    def _finish(self) -> None:
        name = self.object
        if self.reason:
            self.outcome = Outcome(False, self.reason, self.arm)
        elif self.cancelled:
            self.outcome = Outcome(False, "cancelled", self.arm)
        else:
            rest = self.world.object_resting_position(name)
            goal = np.asarray(self.target_goal)
            off = float(np.linalg.norm(rest[:2] - goal[:2]))
            if off > self.spec.goal_tolerance or not self.world.upright(name):
                self.outcome = Outcome(False, "%s placed %.3f m from its goal%s" % (
                    name, off, "" if self.world.upright(name) else ", tipped over"), self.arm)
            else:
                self.outcome = Outcome(True, "", self.arm)
        self.phases = []
        self.index = 0

    def _fail(self, reason: str) -> None:
        """Give up the goal: open, retreat, home; the outcome says why."""
        self.reason = reason
        q = self.robot.arm_positions(self.arm)
        up = self._at(self.arm, q)[0] + (0.0, 0.0, self.spec.approach_height)
        self._replace([Phase("release", gripper=1.0), Phase("retreat", self._line(self.arm, q, up) or [q]),
                       self._home_phase(self.arm)])

    def _replace(self, phases: List[Phase]) -> None:
        self.phases, self.index = phases, 0
        self._begin()

    # ------------------------------------------------------------- planning

    def _plan(self, arm: str, name: str, here: np.ndarray, goal: np.ndarray):   # -> List[Phase] | str
        spec = self.world.scene.objects[name]
        grasp = here + (0.0, 0.0, spec.grasp_height - GRASP_BELOW)
        place = goal + (0.0, 0.0, spec.grasp_height - GRASP_BELOW + 0.005)
        above = (0.0, 0.0, self.spec.approach_height)
        lift = (0.0, 0.0, self.spec.lift_height)
        seed = self.robot.arm_positions(arm)
        q_pre = self._ik(arm, grasp + above, seed)
        if q_pre is None:
            return "%s (%.2f, %.2f) is out of the %s arm's reach" % (name, here[0], here[1], arm)
        descend = self._line(arm, q_pre, grasp)
        lifting = self._line(arm, descend[-1], grasp + lift) if descend else None
        q_carry = self._ik(arm, place + lift, lifting[-1]) if lifting else None
        if descend is None or lifting is None or q_carry is None:
            return "%s cannot be grasped and lifted by the %s arm" % (name, arm)
        lowering = self._line(arm, q_carry, place)
        retreat = self._line(arm, lowering[-1], place + above) if lowering else None
        if lowering is None or retreat is None:
            return "the goal (%.2f, %.2f) of %s is out of the %s arm's reach" % (goal[0], goal[1], name, arm)
        return [Phase("approach", [q_pre]), Phase("descend", descend), Phase("grasp", gripper=0.0),
                Phase("lift", lifting), Phase("carry", [q_carry]), Phase("place", lowering),
                Phase("release", gripper=1.0), Phase("retreat", retreat), self._home_phase(arm)]

    def _put_down(self, arm: str, where: Sequence[float], grasp_height: float, q: List[float]):
        """Phases that put the held object down standing at `where` (or a reason)."""
        spot = np.asarray(where, dtype=float) + (0.0, 0.0, grasp_height - GRASP_BELOW + 0.005)
        up = self._at(arm, q)[0]
        over = np.array([spot[0], spot[1], max(float(up[2]), float(spot[2]) + self.spec.approach_height)])
        q_over = self._ik(arm, over, q)
        lowering = self._line(arm, q_over, spot) if q_over is not None else None
        retreat = self._line(arm, lowering[-1], spot + (0.0, 0.0, self.spec.approach_height)) if lowering else None
        if lowering is None or retreat is None:
            return "cannot put %s down at (%.2f, %.2f)" % (self.object, spot[0], spot[1])
        return [Phase("put_down", [q_over] + lowering), Phase("release", gripper=1.0), Phase("retreat", retreat),
                self._home_phase(arm)]

    def _home_phase(self, arm: str) -> Phase:
        return Phase("home", [list(self.robot.rest_pose[arm])])

    def _ik(self, arm: str, position: Sequence[float], seed: Sequence[float]) -> Optional[List[float]]:
        for yaw in (0.0, math.pi / 2, -math.pi / 2):
            q = self.kin.ik(arm, position, down(yaw), seed=list(seed), tolerance=self.spec.ik_tolerance)
            if q is not None:
                return q
        return None

    def _line(self, arm: str, q: Sequence[float], target: Sequence[float]) -> Optional[List[List[float]]]:
        """IK waypoints along the straight line from the gripper at q to target, keeping its orientation."""
        start, orientation = self._at(arm, q)
        target_v = np.asarray(target, dtype=float)
        steps = max(1, int(math.ceil(np.linalg.norm(target_v - start) / LINE_STEP)))
        out: List[List[float]] = []
        seed = list(q)
        for k in range(1, steps + 1):
            point = start + (target_v - start) * (k / steps)
            solution = self.kin.ik(arm, point, orientation, seed=seed, tolerance=self.spec.ik_tolerance)
            if solution is None:
                return None
            out.append(solution)
            seed = solution
        return out

    def _at(self, arm: str, q: Sequence[float]) -> Tuple[np.ndarray, Tuple[float, ...]]:
        position, orientation = self.kin.fk(arm, q)
        return np.asarray(position, dtype=float), tuple(orientation)

    def _duration(self, arm: str, waypoints: List[List[float]]) -> float:
        path = np.asarray(waypoints)
        steps = np.abs(np.diff(path, axis=0)) / self.limits[arm]
        # a minimum-jerk profile peaks at 1.875× its mean speed
        return max(0.2, 1.875 * float(np.sum(np.max(steps, axis=1)))) if len(steps) else 0.2

    @staticmethod
    def _along(waypoints: List[List[float]], s: float) -> List[float]:
        """The point at share s of a piecewise-linear joint path (by joint-space length)."""
        path = np.asarray(waypoints)
        lengths = np.linalg.norm(np.diff(path, axis=0), axis=1)
        total = float(np.sum(lengths))
        if total <= 1e-12:
            return path[-1].tolist()
        distance = s * total
        for k, length in enumerate(lengths):
            if distance <= length or k == len(lengths) - 1:
                share = min(1.0, distance / length) if length > 0 else 1.0
                return (path[k] + share * (path[k + 1] - path[k])).tolist()
            distance -= length
        return path[-1].tolist()

    # ------------------------------------------------------------- sensing

    def _slipped(self) -> bool:
        position, _ = self.robot.link_pose(GRIPPER_FRAME[self.arm])
        held, _ = self.world.object_pose(self.object)
        return bool(np.linalg.norm(np.asarray(position) - held) > SLIP_DISTANCE + self.world.scene.objects[self.object].height)

    def _on_table(self, point: Sequence[float]) -> bool:
        size = self.world.scene.table.size
        return abs(point[0]) <= size[0] / 2 and abs(point[1]) <= size[1] / 2
