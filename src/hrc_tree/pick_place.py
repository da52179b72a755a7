"""Pick-and-place with one of Baxter's arms, as plans of timed phases (no ROS).

A plan is solved up front with an inverse-kinematics function given by the caller (the pick_place
node: Baxter's IK service; tests: the simulator's model): approach above the grasp point,
descend, grip, lift, carry above the place, lower, release, retreat, go home. An unreachable goal
therefore fails at once, with a reason. Every move is a joint-space trajectory through IK
waypoints (straight vertical lines every `line_step`), timed by the joints' velocity limits ×
`speed_scale` on a minimum-jerk profile. Poses are in the robot's `base` frame; quaternions are
(x, y, z, w).

    planner = Planner(config, ik)                 # ik(arm, position, orientation, seed) -> q | None
    job = Job(config, "cup", ("right", "left"), pick, place, arms)   # arms: ArmReading per arm
    while job.outcome is None:
        request = job.take_request()              # a plan to solve (IK): planner.solve(request)
        if request: job.planned(request.id, planner.solve(request))
        step = job.tick(now, arms)                # the joint target and gripper command of job.arm

`Job` and `Run` are driven by time and by what the arm reports (joint positions, the gripper
frame, the gripper's state), and never block; `Planner` calls `ik` and may take a while: the
pick_place node solves its requests off its control loop.
"""

import itertools
import math
from dataclasses import dataclass, field, replace
from typing import Any, Callable, Dict, List, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from hrc_tree import settings
from hrc_tree.files import config_file, read_yaml
from hrc_tree.geometry import min_jerk, rotation_matrix
from hrc_tree.tree import TreeError

ARMS = ("left", "right")
JOINTS = ("s0", "s1", "e0", "e1", "w0", "w1", "w2")
GRIP = "grip"
RELEASE = "release"
CARRYING = ("lift", "carry", "place")      # phases during which the gripper must keep its hold
AT_PLACE = ("place", "release", "retreat", "home")   # the object is (being put) at its place: finish
PICK, PLACE_HELD, PUT_DOWN, RETREAT = "pick", "place_held", "put_down", "retreat"   # plans a Job asks for
CANCELLED = "cancelled"
_REQUEST_IDS = itertools.count(1)          # every Request's id is unique in the process

Vector = Tuple[float, float, float]
Quaternion = Tuple[float, float, float, float]
IK = Callable[[str, Sequence[float], Sequence[float], Optional[Sequence[float]]], Optional[List[float]]]


def joint_names(arm: str) -> List[str]:
    """Baxter's names of the arm's 7 joints, s0 .. w2."""
    return ["%s_%s" % (arm, joint) for joint in JOINTS]


def down(yaw: float = 0.0) -> Quaternion:
    """The gripper pointing down (roll pi), its fingers closing along base y turned by `yaw` rad."""
    return (math.cos(yaw / 2.0), math.sin(yaw / 2.0), 0.0, 0.0)


# ----------------------------------------------------------------------------------- settings

@dataclass
class Motion:
    """How the arm moves (config/pick_place.yaml: motion)."""

    approach_height: float = 0.12
    lift_height: float = 0.15
    speed_scale: float = 0.6
    velocity_limits: Tuple[float, ...] = (1.5, 1.5, 1.5, 1.5, 4.0, 4.0, 4.0)
    line_step: float = 0.03
    grasp_below: float = 0.015
    place_above: float = 0.005
    settle_error: float = 0.02
    settle_time: float = 1.0
    rate: float = 100.0
    plan_timeout: float = 10.0
    home: Vector = (0.25, 0.40, 0.15)

    def home_position(self, arm: str) -> Vector:
        """The arm's rest position (the left one's mirrored in y for the right arm)."""
        x, y, z = self.home
        return (x, y, z) if arm == "left" else (x, -y, z)


@dataclass
class Gripper:
    """The electric gripper (config/pick_place.yaml: gripper)."""

    timeout: float = 3.0
    holding_force: float = 40.0
    moving_force: float = 40.0
    dead_zone: float = 5.0


@dataclass
class Checks:
    """What makes a goal refused or failed (config/pick_place.yaml: checks)."""

    table_size: Tuple[float, float] = (0.60, 1.20)
    on_table: float = 0.02
    goal_tolerance: float = 0.02
    pose_timeout: float = 1.0

    def on_the_table(self, point: Sequence[float]) -> bool:
        """Whether a table-frame point lies over the table top."""
        return abs(point[0]) <= self.table_size[0] / 2 and abs(point[1]) <= self.table_size[1] / 2


@dataclass
class Grasp:
    """Where one object is grasped (config/pick_place.yaml: objects/<name>)."""

    grasp_height: float = 0.05
    yaws: Tuple[float, ...] = (0.0, 90.0, -90.0)
    upright: bool = True


@dataclass
class Config:
    """The whole of config/pick_place.yaml."""

    motion: Motion = field(default_factory=Motion)
    gripper: Gripper = field(default_factory=Gripper)
    checks: Checks = field(default_factory=Checks)
    objects: Dict[str, Grasp] = field(default_factory=dict)


def load_config(path: str = "") -> Config:
    """Read a pick_place settings file (default: the package's config/pick_place.yaml); every
    mistake is a TreeError naming the file and the key."""
    path = path or config_file("pick_place.yaml")
    data = read_yaml(path) if path else {}
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise TreeError(path, "", "expected a mapping, got %s" % type(data).__name__)
    unknown = sorted(set(data) - set(Config.__dataclass_fields__))
    if unknown:
        raise TreeError(path, unknown[0], "unknown key (expected one of %s)" % ", ".join(Config.__dataclass_fields__))
    config = Config()
    for section in ("motion", "gripper", "checks"):
        if data.get(section) is not None:
            setattr(config, section, settings.fill(getattr(config, section), data[section], path, section,
                                                   positive=True))
    objects = data.get("objects") or {}
    if not isinstance(objects, dict):
        raise TreeError(path, "objects", "expected a mapping of object names to grasps")
    config.objects = {str(name): _grasp(spec, path, "objects/%s" % name) for name, spec in objects.items()}
    return config


def _grasp(data: Any, source: str, where: str) -> Grasp:
    if not isinstance(data, dict):
        raise TreeError(source, where, "expected a mapping, got %s" % type(data).__name__)
    yaws = data.get("yaws", list(Grasp.yaws))
    if not isinstance(yaws, (list, tuple)) or not yaws:
        raise TreeError(source, where + "/yaws", "expected a list of angles in degrees, got %r" % (yaws,))
    rest = settings.fill(Grasp(), {k: v for k, v in data.items() if k != "yaws"}, source, where)
    return replace(rest, yaws=tuple(settings.number(v, source, where + "/yaws", signed=True) for v in yaws))


# ----------------------------------------------------------------------------------- plans

@dataclass
class Phase:
    """One step of a plan: a move through joint waypoints, or the gripper gripping / releasing."""

    name: str
    waypoints: List[List[float]] = field(default_factory=list)
    gripper: str = ""                      # GRIP or RELEASE; "" for a move


class Planner:
    """Plans of one arm's goals, solved with `ik` (which may block: call it off the control loop)."""

    def __init__(self, config: Config, ik: IK) -> None:
        self.config = config
        self.motion = config.motion
        self.ik = ik

    def pick_and_place(self, arm: str, name: str, pick: Sequence[float], place: Sequence[float],
                       q: Sequence[float]) -> Union[List[Phase], str]:
        """The phases that move object `name` standing at `pick` (its bottom centre, base frame) to
        stand at `place`, with the arm now at `q`; or why it cannot."""
        grasp = self.config.objects.get(name, Grasp())
        m = self.motion
        at_pick = np.asarray(pick, dtype=float) + (0.0, 0.0, grasp.grasp_height - m.grasp_below)
        at_place = np.asarray(place, dtype=float) + (0.0, 0.0, grasp.grasp_height - m.grasp_below + m.place_above)
        above, lift = np.array([0.0, 0.0, m.approach_height]), np.array([0.0, 0.0, m.lift_height])
        why = "%s (%.2f, %.2f) is out of the %s arm's reach" % (name, pick[0], pick[1], arm)
        for yaw in grasp.yaws:
            orientation = down(math.radians(yaw))
            q_pre = self.ik(arm, at_pick + above, orientation, q)
            if q_pre is None:
                continue
            descend = self._line(arm, at_pick + above, at_pick, orientation, q_pre)
            lifting = self._line(arm, at_pick, at_pick + lift, orientation, descend[-1]) if descend else None
            q_carry = self.ik(arm, at_place + lift, orientation, lifting[-1]) if lifting else None
            if descend is None or lifting is None or q_carry is None:
                why = "%s cannot be grasped and lifted by the %s arm" % (name, arm)
                continue
            lowering = self._line(arm, at_place + lift, at_place, orientation, q_carry)
            retreat = self._line(arm, at_place, at_place + above, orientation, lowering[-1]) if lowering else None
            home = self._home(arm, retreat[-1]) if retreat else None
            if lowering is None or retreat is None or home is None:
                why = "the goal (%.2f, %.2f) of %s is out of the %s arm's reach" % (place[0], place[1], name, arm)
                continue
            return [Phase("approach", [q_pre]), Phase("descend", descend), Phase("grasp", gripper=GRIP),
                    Phase("lift", lifting), Phase("carry", [q_carry]), Phase("place", lowering),
                    Phase("release", gripper=RELEASE), Phase("retreat", retreat), Phase("home", [home])]
        return why

    def put_down(self, arm: str, name: str, where: Sequence[float], gripper_at: Sequence[float],
                 orientation: Sequence[float], q: Sequence[float], as_place: bool = False) -> Union[List[Phase], str]:
        """The phases that put the held object down standing at `where` (base frame), then release,
        retreat and go home; the gripper is now at `gripper_at` with `orientation`, the arm at `q`.
        With `as_place` it is the goal's own place (phases carry and place, not put_down)."""
        grasp = self.config.objects.get(name, Grasp())
        m = self.motion
        spot = np.asarray(where, dtype=float) + (0.0, 0.0, grasp.grasp_height - m.grasp_below + m.place_above)
        over = np.array([spot[0], spot[1], max(float(gripper_at[2]), float(spot[2]) + m.approach_height)])
        q_over = self.ik(arm, over, orientation, q)
        lowering = self._line(arm, over, spot, orientation, q_over) if q_over is not None else None
        retreat = (self._line(arm, spot, spot + (0.0, 0.0, m.approach_height), orientation, lowering[-1])
                   if lowering else None)
        home = self._home(arm, retreat[-1]) if retreat else None
        if q_over is None or lowering is None or retreat is None or home is None:
            return "cannot put %s down at (%.2f, %.2f)" % (name, where[0], where[1])
        moves = ([Phase("carry", [q_over]), Phase("place", lowering)] if as_place
                 else [Phase("put_down", [q_over] + lowering)])
        return moves + [Phase("release", gripper=RELEASE), Phase("retreat", retreat), Phase("home", [home])]

    def retreat(self, arm: str, gripper_at: Sequence[float], orientation: Sequence[float], q: Sequence[float],
                release: bool) -> List[Phase]:
        """Open first (with `release`), go up by the approach height, then home: the way out of a
        goal that ends early. Parts that cannot be solved are left out (the arm stays)."""
        phases = [Phase("release", gripper=RELEASE)] if release else []
        up = np.asarray(gripper_at, dtype=float) + (0.0, 0.0, self.motion.approach_height)
        line = self._line(arm, gripper_at, up, orientation, q)
        if line:
            phases.append(Phase("retreat", line))
        home = self._home(arm, line[-1] if line else q)
        if home is not None:
            phases.append(Phase("home", [home]))
        return phases

    def solve(self, request: "Request") -> Union[Tuple[str, List[Phase]], str]:
        """The plan a Job asks for: (the arm, its phases), or why there is none. A pick tries
        each of the request's arms in turn; a put-down that cannot go back puts the object down
        right below the gripper, or else releases it where it is."""
        if request.kind == PICK:
            why = "no arm to try"
            for arm in request.arms:
                plan = self.pick_and_place(arm, request.name, request.pick, request.place, request.q[arm])
                if not isinstance(plan, str):
                    return arm, plan
                why = plan
            return why
        arm = request.arms[0]
        q, at, orientation = request.q[arm], request.at, request.orientation
        if request.kind == PLACE_HELD:
            plan = self.put_down(arm, request.name, request.place, at, orientation, q, as_place=True)
            return plan if isinstance(plan, str) else (arm, plan)
        if request.kind == PUT_DOWN:
            for where in (request.pick, (at[0], at[1], request.pick[2])):
                plan = self.put_down(arm, request.name, where, at, orientation, q)
                if not isinstance(plan, str):
                    return arm, plan
        return arm, self.retreat(arm, at, orientation, q, release=request.release)

    def _home(self, arm: str, seed: Sequence[float]) -> Optional[List[float]]:
        return self.ik(arm, self.motion.home_position(arm), down(0.0), seed)

    def _line(self, arm: str, start: Sequence[float], end: Sequence[float], orientation: Sequence[float],
              seed: Sequence[float]) -> Optional[List[List[float]]]:
        """IK waypoints along the straight line from `start` to `end` (every `line_step`), each
        seeded by the previous one; None when a point cannot be reached."""
        a, b = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
        steps = max(1, int(math.ceil(float(np.linalg.norm(b - a)) / self.motion.line_step)))
        out: List[List[float]] = []
        q = list(seed)
        for k in range(1, steps + 1):
            solution = self.ik(arm, a + (b - a) * (k / steps), orientation, q)
            if solution is None:
                return None
            out.append(list(solution))
            q = out[-1]
        return out


# ----------------------------------------------------------------------------------- running

class GripperReading(NamedTuple):
    """What the gripper's state says, for the running phase."""

    acknowledged: bool      # the state echoes the last command sent (its sender and sequence)
    gripping: bool
    missed: bool
    moving: bool
    position: float         # percent open


class Step(NamedTuple):
    """What one tick of a Run asks of the arm, and how the plan stands."""

    target: Optional[List[float]]     # the joint positions to command now (None: command nothing)
    gripper: str                      # GRIP or RELEASE while a gripper phase runs, else ""
    phase: str
    progress: float                   # share of the plan's phases done
    finished: bool
    failure: str                      # why the plan stopped early ("" when it did not)


def trajectory_duration(waypoints: Sequence[Sequence[float]], limits: Sequence[float], speed_scale: float) -> float:
    """Seconds for a minimum-jerk move through `waypoints` whose peak joint speed is `speed_scale`
    of `limits` (at least 0.2 s)."""
    path = np.asarray(waypoints, dtype=float)
    if len(path) < 2:
        return 0.2
    steps = np.abs(np.diff(path, axis=0)) / (np.asarray(limits, dtype=float) * speed_scale)
    return max(0.2, 1.875 * float(np.sum(np.max(steps, axis=1))))   # min-jerk peaks at 1.875× its mean speed


def along(waypoints: Sequence[Sequence[float]], s: float, limits: Sequence[float]) -> List[float]:
    """The point at share `s` of a piecewise-linear joint path, shares measured in time at the
    joints' velocity `limits` (each segment takes as long as its slowest joint needs), so that a
    minimum-jerk `s` keeps every joint within its share of the limits on every segment."""
    path = np.asarray(waypoints, dtype=float)
    costs = np.max(np.abs(np.diff(path, axis=0)) / np.asarray(limits, dtype=float), axis=1)
    total = float(np.sum(costs))
    if total <= 1e-12:
        return path[-1].tolist()
    remaining = min(max(s, 0.0), 1.0) * total
    for k, cost in enumerate(costs):
        if remaining <= cost or k == len(costs) - 1:
            share = min(1.0, remaining / cost) if cost > 0 else 1.0
            return (path[k] + share * (path[k + 1] - path[k])).tolist()
        remaining -= cost
    return path[-1].tolist()


class Run:
    """A plan being executed, tick by tick. Moves start from where the arm is when they begin.
    A gripper phase asks for its command (the caller sends it, and again until the gripper's state
    acknowledges it) and ends as baxter_interface's blocking close and open do: gripping, or
    closed to within the dead zone (missed); open to within the dead zone. While held, the arm is
    commanded to stay where it was and the plan's clock stands still."""

    def __init__(self, phases: List[Phase], motion: Motion, gripper: Gripper) -> None:
        self.phases = phases
        self.motion = motion
        self.gripper = gripper
        self.index = 0
        self.elapsed = 0.0
        self.last: Optional[float] = None
        self.path: List[List[float]] = []
        self.duration = 0.0
        self.begun = False
        self.held_at: Optional[List[float]] = None
        self.failure = ""

    @property
    def phase(self) -> str:
        """The running phase's name ('done' once finished)."""
        return self.phases[self.index].name if self.index < len(self.phases) else "done"

    @property
    def finished(self) -> bool:
        """Whether every phase is done, or the plan stopped early (see `failure`)."""
        return self.index >= len(self.phases) or bool(self.failure)

    @property
    def progress(self) -> float:
        """Share of the plan's phases done."""
        return min(1.0, self.index / len(self.phases)) if self.phases else 1.0

    def hold(self, on: bool, q: Sequence[float]) -> None:
        """Freeze the arm at `q` (True) or resume (False)."""
        self.held_at = list(q) if on else None

    def tick(self, now: float, q: Sequence[float], gripper: GripperReading) -> Step:
        """Advance to `now` with the arm at `q`; what to command."""
        dt = 0.0 if self.last is None else max(0.0, now - self.last)
        self.last = now
        if self.finished:
            return self._step(None, "")
        if self.held_at is not None:
            return self._step(self.held_at, "")
        phase = self.phases[self.index]
        if not self.begun:
            self.begun, self.elapsed = True, 0.0
            if phase.gripper:
                return self._step(None, phase.gripper)
            self.path = [list(q)] + phase.waypoints
            self.duration = trajectory_duration(self.path, self.motion.velocity_limits, self.motion.speed_scale)
            return self._step(self.path[0], "")
        self.elapsed += dt
        if phase.gripper:
            return self._next(None) if self._gripper_done(phase, gripper) else self._step(None, phase.gripper)
        if phase.name in CARRYING and gripper.acknowledged and not gripper.gripping:
            self.failure = "the object slipped out of the gripper"
            return self._step(list(q), "")
        s = float(min_jerk(np.array(min(1.0, self.elapsed / self.duration))))
        target = along(self.path, s, self.motion.velocity_limits)
        if self.elapsed >= self.duration:
            error = float(np.max(np.abs(np.asarray(q, dtype=float) - self.path[-1])))
            if error <= self.motion.settle_error or self.elapsed >= self.duration + self.motion.settle_time:
                return self._next(self.path[-1])
        return self._step(target, "")

    def _gripper_done(self, phase: Phase, gripper: GripperReading) -> bool:
        if self.elapsed > self.gripper.timeout:
            self.failure = "the gripper did not %s within %.1f s" % (phase.gripper, self.gripper.timeout)
            return False
        if not gripper.acknowledged:
            return False
        if phase.gripper == GRIP:
            if gripper.gripping:
                return True
            if gripper.missed or (not gripper.moving and gripper.position < self.gripper.dead_zone):
                self.failure = "missed: the fingers closed on nothing"
            return False
        return not gripper.gripping and gripper.position > 100.0 - self.gripper.dead_zone

    def _next(self, target: Optional[List[float]]) -> Step:
        self.index += 1
        self.begun = False
        return self._step(target, "")

    def _step(self, target: Optional[List[float]], command: str) -> Step:
        return Step(target, command, self.phase, self.progress, self.finished, self.failure)


# ----------------------------------------------------------------------------------- goals

class ArmReading(NamedTuple):
    """One arm as its topics last told: its joints, its gripper frame in base, its gripper."""

    q: List[float]
    at: Vector
    orientation: Quaternion
    gripper: GripperReading


class Request(NamedTuple):
    """A plan a Job asks its owner to solve (Planner.solve), in the base frame."""

    id: int
    kind: str                          # PICK, PUT_DOWN or RETREAT
    name: str                          # the object
    arms: Tuple[str, ...]              # the arms to try, in order (one for a way out)
    pick: Vector                       # where the object stood (put back there when cancelled)
    place: Vector                      # where it is to stand
    q: Dict[str, List[float]]          # each arm's joints now
    at: Vector                         # the gripper frame now (a way out starts there)
    orientation: Quaternion
    release: bool                      # a retreat opens the gripper first


def refusal(checks: Checks, name: str, known: Sequence[str], arm: str, here: Sequence[float],
            place: Sequence[float]) -> str:
    """Why a goal for `name`, standing at `here` and to stand at `place` (table frame), is
    refused; '' when it is not."""
    if name not in known:
        return "unknown object %r (known: %s)" % (name, ", ".join(sorted(known)))
    if arm and arm not in ARMS:
        return "unknown arm %r (left or right)" % arm
    if abs(here[2]) > checks.on_table:
        return "%s is not on the table (someone holds it)" % name
    if not checks.on_the_table(here):
        return "%s is not on the table (at %.2f, %.2f)" % (name, here[0], here[1])
    if math.hypot(here[0] - place[0], here[1] - place[1]) <= checks.goal_tolerance:
        return "%s is already at its goal" % name
    if not checks.on_the_table(place):
        return "the place pose (%.2f, %.2f) is not on the table" % (place[0], place[1])
    return ""


def arms_for(arm: str, pick: Sequence[float]) -> Tuple[str, ...]:
    """The arms to try for an object at `pick` (base frame): the one asked, else the nearer first."""
    if arm:
        return (arm,)
    return ("left", "right") if pick[1] >= 0 else ("right", "left")


def placement(config: Config, name: str, bottom: Sequence[float], orientation: Sequence[float],
              place: Sequence[float]) -> str:
    """'' when the object, its bottom at `bottom` with `orientation`, stands at `place`; else why not."""
    off = math.hypot(bottom[0] - place[0], bottom[1] - place[1])
    upright = not config.objects.get(name, Grasp()).upright or is_upright(orientation)
    if off <= config.checks.goal_tolerance and upright:
        return ""
    return "%s placed %.3f m from its goal%s" % (name, off, "" if upright else ", tipped over")


def is_upright(orientation: Sequence[float], tolerance: float = 0.2) -> bool:
    """Whether the z axis of an (x, y, z, w) orientation is within `tolerance` rad of vertical."""
    return math.acos(max(-1.0, min(1.0, float(rotation_matrix(orientation)[2, 2])))) <= tolerance


class Job:
    """One goal, from its plan to its outcome. It asks for plans (`take_request`; the owner
    solves them with Planner.solve and gives them back with `planned`: a pick, or, when the
    object is in the arm's gripper already, its place), runs them, and when the
    plan fails or the goal is cancelled, asks for the way out: put the held object back where it
    was picked (cancel), or release it and retreat (failure). While a plan is being solved the arm
    is commanded nothing (Baxter holds its last position command). `outcome` is None while the
    job runs, then '' (the plan ran to its end), CANCELLED, or why it failed."""

    def __init__(self, config: Config, name: str, arms: Sequence[str], pick: Sequence[float],
                 place: Sequence[float], readings: Dict[str, ArmReading], holding: bool = False) -> None:
        self.config = config
        self.name = name
        self.arm = arms[0]
        self.pick = tuple(float(v) for v in pick)
        self.place = tuple(float(v) for v in place)
        self.run: Optional[Run] = None
        self.cancelled = False
        self.failure = ""
        self.grasped = False                 # the plan has lifted the object at least once
        self.held = False
        self.outcome: Optional[str] = None
        self._request: Optional[Request] = None
        self._awaited = 0
        self._asked_at: Optional[float] = None      # when the awaited plan was first waited for
        if holding:                                  # the object is in arms[0]'s gripper already
            self.grasped = True
            reading = readings[arms[0]]
            self._ask(PLACE_HELD, (arms[0],), readings, at=reading.at, orientation=reading.orientation)
        else:
            self._ask(PICK, tuple(arms), readings)

    @property
    def phase(self) -> str:
        """The running phase ('planning' until the plan's first move begins: also while held)."""
        if self.run is None or (self.run.index == 0 and not self.run.begun):
            return "planning"
        return self.run.phase

    @property
    def winding_down(self) -> bool:
        """Whether only the way home is left of a cancelled or failed goal (a next goal may start)."""
        return (self.cancelled or bool(self.failure)) and self.run is not None and self.run.phase == "home"

    def take_request(self) -> Optional[Request]:
        """The plan to solve now, once (None when none is wanted)."""
        request, self._request = self._request, None
        return request

    def planned(self, request_id: int, result: Union[Tuple[str, List[Phase]], str]) -> None:
        """The solved plan of request `request_id` (a stale one is ignored), or why there is none."""
        if request_id != self._awaited or self.outcome is not None:
            return
        self._awaited, self._asked_at = 0, None
        if isinstance(result, str):
            self.outcome = self.failure or (CANCELLED if self.cancelled else result)
            return
        self.arm, phases = result
        self.run = Run(phases, self.config.motion, self.config.gripper)
        if self.held and not self.cancelled:
            self.run.hold(True, self._q)

    def cancel(self, readings: Dict[str, ArmReading]) -> bool:
        """Preempt: put the object back where it was picked if the gripper holds it, else retreat.
        Once the object is at its place pose (AT_PLACE) the place is finished instead, and the job
        still succeeds: an object is never carried away from its goal again. Whether it cancelled."""
        if self.cancelled or self.outcome is not None:
            return False
        if self.run is not None and not self.failure and self.phase in AT_PLACE:
            return False
        self.cancelled, self.held = True, False
        self._way_out(readings, put_back=True)
        return True

    def hold(self, on: bool, readings: Dict[str, ArmReading]) -> None:
        """Freeze the arm where it is (True) or go on (False); a cancelled goal is not held."""
        self.held = on and not self.cancelled
        if self.run is not None and not self.cancelled:
            self.run.hold(self.held, readings[self.arm].q)

    def tick(self, now: float, readings: Dict[str, ArmReading]) -> Step:
        """Advance to `now`; what to command on `self.arm`."""
        reading = readings[self.arm]
        self._q = reading.q
        if self._awaited and self.outcome is None:
            self._asked_at = now if self._asked_at is None else self._asked_at
            if now - self._asked_at > self.config.motion.plan_timeout:
                self.outcome = self.failure or "%s: no plan within %.0f s (the IK service did not answer)" % (
                    self.name, self.config.motion.plan_timeout)
        if self.run is None or self.outcome is not None:
            return Step(None, "", self.phase, 0.0, self.outcome is not None, self.failure)
        step = self.run.tick(now, reading.q, reading.gripper)._replace(phase=self.phase)
        if step.phase == "lift":
            self.grasped = True
        if step.failure and not (self.cancelled or self.failure):
            self.failure = step.failure if self.name in step.failure else "%s: %s" % (self.name, step.failure)
            self._way_out(readings, put_back=False)
        elif step.finished:
            self.outcome = self.failure or (CANCELLED if self.cancelled else "")
        return step

    def _way_out(self, readings: Dict[str, ArmReading], put_back: bool) -> None:
        reading = readings[self.arm]
        holding = reading.gripper.gripping
        self.run = None
        kind = PUT_DOWN if holding and put_back else RETREAT
        self._ask(kind, (self.arm,), readings, release=holding or self.grasped, at=reading.at,
                  orientation=reading.orientation)

    def _ask(self, kind: str, arms: Tuple[str, ...], readings: Dict[str, ArmReading], release: bool = False,
             at: Vector = (0.0, 0.0, 0.0), orientation: Quaternion = (0.0, 0.0, 0.0, 1.0)) -> None:
        self._awaited, self._asked_at = next(_REQUEST_IDS), None
        self._q = readings[arms[0]].q
        self._request = Request(self._awaited, kind, self.name, arms, self.pick, self.place,
                                {arm: list(readings[arm].q) for arm in arms}, tuple(at), tuple(orientation),
                                release)
