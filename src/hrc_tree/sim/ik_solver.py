"""Baxter's IK service as /ExternalTools/<side>/PositionKinematicsNode/IKService (SolvePositionIK)
serves it, solved on the simulator's model (no ROS).

One pose at a time, in the robot's `base` frame (the node transforms the request's frames with
tf). The seed modes: USER (the request's seed for that pose), CURRENT (the joints as they are),
NS_MAP (the solver's own seeds: the rest pose, then fixed random configurations), and AUTO (each of
those in that order, skipping a missing user seed). An answer is valid when the gripper frame is
within POSITION_TOLERANCE and ORIENTATION_TOLERANCE of the pose with the joints within their
limits; its result type is the seed mode that produced it (RESULT_INVALID, 0, when none did).

The solver has a private PyBullet client (hrc_tree.sim.baxter.Kinematics) and a lock: it may be
called from the service's threads while the simulator steps its own client. :class:`IkProcess`
runs one in a child process, so that solving does not hold the simulator's interpreter lock (in a
thread of the simulator's process, the IK slowed its physics loop to a third of real time).
"""

import enum
import math
import threading
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Tuple

from hrc_tree.child_process import ChildProcess, child_pipe
from hrc_tree.sim.baxter import ARM_JOINTS, ARMS, Kinematics
from hrc_tree.sim.ignored import Ignored

RESULT_INVALID = 0
POSITION_TOLERANCE = 1e-3       # m
ORIENTATION_TOLERANCE = 0.01    # rad
CHILD_NICENESS = 5              # IkProcess's child runs below the simulator's priority


class SeedMode(enum.IntEnum):
    """SolvePositionIK's seed_mode (and, for a valid answer, its result_type)."""

    AUTO = 0
    USER = 1
    CURRENT = 2
    NS_MAP = 3


@dataclass
class IkAnswer:
    """The solution for one pose."""

    valid: bool
    joints: List[float] = field(default_factory=list)    # the arm's 7 joints (s0 .. w2); [] when not valid
    result_type: int = RESULT_INVALID


class IkSolver:
    """Solves IK requests of both arms, one at a time, on its own copy of the model."""

    def __init__(self, urdf: str) -> None:
        self.kinematics = Kinematics(urdf, (0.0, 0.0, 0.0))      # its world is the robot's base frame
        self._lock = threading.Lock()

    def solve(self, arm: str, position: Sequence[float], orientation: Sequence[float], mode: int,
              user_seed: Optional[Dict[str, float]] = None,
              current: Optional[Dict[str, float]] = None) -> Tuple[IkAnswer, List[Ignored]]:
        """The answer for one pose in `base` (orientation x, y, z, w), and what was ignored of the
        request (a bad pose or seed makes the answer invalid)."""
        if arm not in ARMS:
            raise ValueError("unknown arm %r (left or right)" % (arm,))
        if mode not in {m.value for m in SeedMode}:
            return IkAnswer(False), [Ignored("ik-mode", "%s IK: seed_mode %r is not SEED_AUTO 0, SEED_USER 1, "
                                                        "SEED_CURRENT 2 or SEED_NS_MAP 3" % (arm, mode))]
        values = list(position) + list(orientation)
        norm = math.sqrt(sum(v * v for v in orientation)) if all(math.isfinite(v) for v in values) else 0.0
        if norm < 1e-6:
            return IkAnswer(False), [Ignored("ik-pose", "%s IK: a pose with a non-finite number or a zero "
                                                        "quaternion is not solved" % arm)]
        ignored: List[Ignored] = []
        user = _arm_seed(arm, user_seed)
        if mode == SeedMode.USER and user is None:
            return IkAnswer(False), [Ignored("ik-seed", "%s IK: SEED_USER needs a seed_angles entry naming the "
                                                        "arm's 7 joints (%s)" % (arm, ", ".join(ARM_JOINTS[arm])))]
        if mode == SeedMode.AUTO and user_seed and user is None:
            ignored.append(Ignored("ik-seed", "%s IK: a seed_angles entry without the arm's 7 joints was skipped"
                                   % arm))
        now = _arm_seed(arm, current)
        seeds: List[Tuple[SeedMode, List[float]]] = []
        if mode in (SeedMode.AUTO, SeedMode.USER) and user is not None:
            seeds.append((SeedMode.USER, user))
        if mode in (SeedMode.AUTO, SeedMode.CURRENT) and now is not None:
            seeds.append((SeedMode.CURRENT, now))
        with self._lock:
            if mode in (SeedMode.AUTO, SeedMode.NS_MAP):
                seeds.extend((SeedMode.NS_MAP, q) for q in self.kinematics.default_seeds(arm))
            unit = [v / norm for v in orientation]
            found = self.kinematics.solve(arm, position, unit, [q for _, q in seeds], POSITION_TOLERANCE,
                                          ORIENTATION_TOLERANCE)
        if found is None:
            return IkAnswer(False), ignored
        q, k = found
        return IkAnswer(True, q, int(seeds[k][0])), ignored

    def close(self) -> None:
        """Disconnect the private client."""
        with self._lock:
            self.kinematics.close()


class IkProcess:
    """An :class:`IkSolver` in a child process (a fresh interpreter running this module), with the
    same `solve()`: a caller waits on a socket, one request at a time, and the solving runs beside
    the caller's process, not in it. A child that has died (a crash, a kill) is replaced by a new one,
    which takes the request; `restarts` counts them and `last_death` says how the last one ended."""

    def __init__(self, urdf: str) -> None:
        self.urdf = urdf
        self.restarts = 0
        self.last_death = ""
        self._closed = False
        self._lock = threading.Lock()
        self._start()

    def _start(self) -> None:
        self._child = ChildProcess("hrc_tree.sim.ik_solver", "serve", (self.urdf,))

    @property
    def pid(self) -> int:
        """The child's process id."""
        return self._child.pid

    def solve(self, arm: str, position: Sequence[float], orientation: Sequence[float], mode: int,
              user_seed: Optional[Dict[str, float]] = None,
              current: Optional[Dict[str, float]] = None) -> Tuple[IkAnswer, List[Ignored]]:
        """:meth:`IkSolver.solve` in the child; RuntimeError once closed, or if a new child dies on the
        same request too."""
        request = (arm, list(position), list(orientation), int(mode), user_seed, current)
        with self._lock:
            for attempt in range(2):
                if self._closed:
                    raise RuntimeError("the IK process has ended (closed)")
                try:
                    self._child.pipe.send(request)
                    reply = self._child.pipe.recv()
                    break
                except (EOFError, OSError):
                    self.last_death = self._child.end()
                    if attempt:
                        raise RuntimeError("the IK process has ended (%s) twice on this request"
                                           % self.last_death) from None
                    self.restarts += 1
                    self._start()
        if isinstance(reply, Exception):
            raise reply
        return reply

    def close(self) -> None:
        """End the child."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
            self._child.close()


def serve(fd: int, urdf: str) -> None:
    """The child's loop (IkProcess runs it): one IkSolver answering the requests that come on the
    socket `fd` until None or the socket closes. It yields the CPU to the simulator's loop (nice).
    Ctrl-C and roslaunch's SIGINT reach the whole process group: the child leaves its ending to the
    parent (which closes the socket; so does the parent's death)."""
    pipe = child_pipe(fd, CHILD_NICENESS)
    solver = IkSolver(urdf)
    while True:
        try:
            request = pipe.recv()
        except (EOFError, OSError):
            break
        if request is None:
            break
        try:
            pipe.send(solver.solve(*request))
        except ValueError as err:          # an unknown arm: the caller's mistake, raised there
            pipe.send(err)
    solver.close()


def _arm_seed(arm: str, seed: Optional[Dict[str, float]]) -> Optional[List[float]]:
    """The arm's 7 joints from a name -> value mapping; None unless all are there and finite."""
    if not seed:
        return None
    values = [seed.get(joint) for joint in ARM_JOINTS[arm]]
    if any(v is None or not math.isfinite(v) for v in values):
        return None
    return [float(v) for v in values]   # type: ignore[arg-type]
