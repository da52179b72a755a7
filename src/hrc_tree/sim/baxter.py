"""Baxter in PyBullet (no ROS): the simulated robot (:class:`Baxter`) and its kinematics
(:class:`Kinematics`, a private DIRECT client).

    path, origin = find_urdf(rospy.get_param("~urdf", ""))
    robot = Baxter(client, path, base_position=(-0.55, 0.0, 0.1))
    robot.set_arm_targets("left", q)          # position motors, Baxter's effort/velocity limits
    robot.set_gripper("left", 0.0)            # 0 closed .. 1 open
    kinematics = Kinematics(path, base_position=(-0.55, 0.0, 0.1))
    q = kinematics.ik("left", position, orientation)   # None when out of reach

The URDF is the package's urdf/baxter.urdf (simple shapes, Baxter's kinematics) or Rethink's
baxter_description one (meshes). Poses are in the world frame; quaternions are (x, y, z, w).
"""

import itertools
import math
import os
from typing import Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import pybullet as p

from hrc_tree.files import share_file

ARMS = ("left", "right")
ARM_JOINTS: Dict[str, Tuple[str, ...]] = {
    arm: tuple("%s_%s" % (arm, joint) for joint in ("s0", "s1", "e0", "e1", "w0", "w1", "w2"))
    for arm in ARMS}
GRIPPER_JOINTS: Dict[str, Tuple[str, str]] = {
    arm: ("%s_gripper_l_finger_joint" % arm[0], "%s_gripper_r_finger_joint" % arm[0]) for arm in ARMS}
GRIPPER_FRAME = {"left": "left_gripper", "right": "right_gripper"}
HEAD_JOINT = "head_pan"
JOINT_STATE_NAMES: Tuple[str, ...] = ((HEAD_JOINT,) + ARM_JOINTS["left"] + ARM_JOINTS["right"]
                                      + GRIPPER_JOINTS["left"] + GRIPPER_JOINTS["right"])

# Baxter's untuck pose: the grippers pointing down 0.59 m in front of the base, 0.27 m to the
# side and 0.11 m above it.
REST_POSE: Dict[str, Tuple[float, ...]] = {
    "left": (0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.50),
    "right": (-0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.50),
}
POSITION_GAIN = 0.3       # pybullet POSITION_CONTROL: fraction of the position error corrected per step
VELOCITY_GAIN = 1.0
JOINT_FRICTION = 0.5      # Nm of friction on an arm's joints in the torque mode
TOUCHING = 0.005          # m: links this close in the zero or rest pose never collide with each other

Pose = Tuple[Tuple[float, float, float], Tuple[float, float, float, float]]
Limits = Tuple[float, float, float, float]


def package_urdf() -> str:
    """The package's Baxter model (urdf/baxter.urdf); '' when it is not installed."""
    return share_file("urdf", "baxter.urdf")


def find_urdf(param: str = "") -> Tuple[str, str]:
    """(path, origin) of the Baxter URDF to load: `param` when given ("param"; it must exist),
    else the official baxter_description's urdf/baxter.urdf when ROS finds that package
    ("baxter_description"), else :func:`package_urdf` ("hrc_tree")."""
    if param:
        if not os.path.isfile(param):
            raise ValueError("Baxter URDF %s: no such file" % param)
        return param, "param"
    try:
        import rospkg
    except ImportError:
        rospkg = None
    if rospkg is not None:
        try:
            official = os.path.join(rospkg.RosPack().get_path("baxter_description"), "urdf", "baxter.urdf")
        except rospkg.ResourceNotFound:
            official = ""
        if official and os.path.isfile(official):
            return official, "baxter_description"
    if not package_urdf():
        raise ValueError("no Baxter URDF: hrc_tree's urdf/baxter.urdf is not installed")
    return package_urdf(), "hrc_tree"


def _load(client: int, urdf: str, position: Sequence[float], orientation: Sequence[float],
          flags: int = 0) -> Tuple[int, Dict[str, int], Dict[str, int], Dict[str, Limits]]:
    """Load the robot with a fixed base: (body, joint_index, link_index, limits of the movable
    joints as (lower, upper, velocity, effort))."""
    body = p.loadURDF(urdf, list(position), list(orientation), useFixedBase=True, flags=flags,
                      physicsClientId=client)
    joint_index: Dict[str, int] = {}
    link_index = {p.getBodyInfo(body, physicsClientId=client)[0].decode(): -1}
    limits: Dict[str, Limits] = {}
    for i in range(p.getNumJoints(body, physicsClientId=client)):
        info = p.getJointInfo(body, i, physicsClientId=client)
        name = info[1].decode()
        joint_index[name] = i
        link_index[info[12].decode()] = i
        if info[2] != p.JOINT_FIXED:
            limits[name] = (info[8], info[9], info[11], info[10])
    return body, joint_index, link_index, limits


def _arm_q(arm: str, q: Sequence[float]) -> List[float]:
    """`q` as 7 floats; ValueError otherwise."""
    if arm not in ARMS:
        raise ValueError("unknown arm %r (left or right)" % (arm,))
    values = [float(v) for v in q]
    if len(values) != len(ARM_JOINTS[arm]):
        raise ValueError("%s arm: %d joint values, expected 7" % (arm, len(values)))
    return values


class Baxter:
    """The robot in a simulated world: position motors on every joint, self-collision on except
    between links that touch in the zero and rest poses (:attr:`disabled_pairs`)."""

    def __init__(self, client: int, urdf: str, base_position: Sequence[float],
                 base_orientation: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> None:
        self.client = client
        self.body, self.joint_index, self.link_index, self.limits = _load(
            client, urdf, base_position, base_orientation,
            p.URDF_USE_SELF_COLLISION | p.URDF_USE_INERTIA_FROM_FILE)
        self._movable = sorted(self.joint_index[j] for j in self.limits)   # inverse dynamics' order
        self.rest_pose: Dict[str, List[float]] = {arm: list(q) for arm, q in REST_POSE.items()}
        self.disabled_pairs = self._filter_self_collisions()
        for arm in ARMS:
            self.reset_arm(arm, self.rest_pose[arm])
            for joint in GRIPPER_JOINTS[arm]:
                p.resetJointState(self.body, self.joint_index[joint], self._finger_target(joint, 1.0),
                                  physicsClientId=client)
            self.set_gripper(arm, 1.0)
        self.hold_position({})

    def _filter_self_collisions(self) -> List[Tuple[str, str]]:
        """Disable collisions between links closer than TOUCHING with all joints at 0 or in the rest
        pose (parent/child pairs are already excluded by pybullet); the disabled pairs by name."""
        names = {i: name for name, i in self.link_index.items()}
        parent = {i: p.getJointInfo(self.body, i, physicsClientId=self.client)[16]
                  for i in names if i >= 0}
        solid = [i for i in sorted(names)
                 if p.getCollisionShapeData(self.body, i, physicsClientId=self.client)]
        pairs = set()
        for pose in ({}, self.rest_pose):
            for joint in self.limits:
                p.resetJointState(self.body, self.joint_index[joint], 0.0, physicsClientId=self.client)
            for arm, q in pose.items():
                for joint, value in zip(ARM_JOINTS[arm], q):
                    p.resetJointState(self.body, self.joint_index[joint], value, physicsClientId=self.client)
            for a, b in itertools.combinations(solid, 2):
                if parent.get(b) != a and p.getClosestPoints(self.body, self.body, TOUCHING, a, b,
                                                             physicsClientId=self.client):
                    pairs.add((a, b))
        for a, b in sorted(pairs):
            p.setCollisionFilterPair(self.body, self.body, a, b, 0, physicsClientId=self.client)
        return [(names[a], names[b]) for a, b in sorted(pairs)]

    # ------------------------------------------------------------------ motors

    def _motor(self, joint: str, target: float, max_velocity: Optional[float] = None,
               force: Optional[float] = None) -> None:
        """A position motor to `target` (clipped to the limits), at most `max_velocity` and `force`
        (never above the joint's limits); a `max_velocity` of 0 holds the joint where it is."""
        lower, upper, velocity, effort = self.limits[joint]
        index = self.joint_index[joint]
        if max_velocity is not None and max_velocity <= 0.0:   # pybullet reads 0 as no limit
            target = p.getJointState(self.body, index, physicsClientId=self.client)[0]
        elif max_velocity is not None:
            velocity = min(velocity, max_velocity)
        if force is not None:
            effort = min(effort, max(force, 0.0))
        p.setJointMotorControl2(self.body, index, p.POSITION_CONTROL,
                                targetPosition=min(max(target, lower), upper), targetVelocity=0.0,
                                force=effort, positionGain=POSITION_GAIN, velocityGain=VELOCITY_GAIN,
                                maxVelocity=velocity, physicsClientId=self.client)

    def hold_position(self, targets: Dict[str, float]) -> None:
        """Position motors on the head and every arm joint: to `targets` (joint name -> rad), the
        others where they are. Forces up to the joints' effort limits."""
        holdable = (HEAD_JOINT,) + ARM_JOINTS["left"] + ARM_JOINTS["right"]
        unknown = sorted(set(targets) - set(holdable))
        if unknown:
            raise ValueError("not a head or arm joint: %s" % ", ".join(unknown))
        for joint in holdable:
            current = p.getJointState(self.body, self.joint_index[joint], physicsClientId=self.client)[0]
            self._motor(joint, float(targets.get(joint, current)))

    def set_head(self, pan: float, max_velocity: float) -> None:
        """Drive the head's pan to `pan` (clipped to its limits) at most `max_velocity` rad/s (0 holds it)."""
        self._motor(HEAD_JOINT, pan, max_velocity)

    def head_pan(self) -> float:
        """The head's pan angle, rad."""
        return p.getJointState(self.body, self.joint_index[HEAD_JOINT], physicsClientId=self.client)[0]

    def set_arm_targets(self, arm: str, q: Sequence[float],
                        max_velocity: Union[None, float, Sequence[float]] = None) -> None:
        """Drive the arm's 7 joints to `q` (clipped to the limits), at most `max_velocity` rad/s
        (one for all joints or one per joint; never above the joints' own velocity limits)."""
        speeds = (list(max_velocity) if isinstance(max_velocity, (list, tuple, np.ndarray))
                  else [max_velocity] * len(ARM_JOINTS[arm]))
        for joint, value, speed in zip(ARM_JOINTS[arm], _arm_q(arm, q), speeds):
            self._motor(joint, value, speed)

    def set_arm_velocities(self, arm: str, velocities: Sequence[float]) -> None:
        """Velocity motors on the arm's 7 joints (clipped to the velocity limits), with up to the
        joints' effort limits."""
        for joint, value in zip(ARM_JOINTS[arm], _arm_q(arm, velocities)):
            velocity, effort = self.limits[joint][2:]
            p.setJointMotorControl2(self.body, self.joint_index[joint], p.VELOCITY_CONTROL,
                                    targetVelocity=min(max(value, -velocity), velocity), force=effort,
                                    physicsClientId=self.client)

    def set_arm_torques(self, arm: str, torques: Sequence[float]) -> None:
        """Joint torques on the arm's 7 joints for the next step (clipped to the effort limits), on
        top of gravity compensation, as Baxter's torque mode; the joints' friction (JOINT_FRICTION,
        a weak velocity motor) keeps a compensated arm from drifting. Call it before every step."""
        values = _arm_q(arm, torques)
        positions = [s[0] for s in p.getJointStates(self.body, self._movable, physicsClientId=self.client)]
        still = [0.0] * len(positions)
        gravity = p.calculateInverseDynamics(self.body, positions, still, still, physicsClientId=self.client)
        for joint, value in zip(ARM_JOINTS[arm], values):
            index, effort = self.joint_index[joint], self.limits[joint][3]
            p.setJointMotorControl2(self.body, index, p.VELOCITY_CONTROL, targetVelocity=0.0,
                                    force=JOINT_FRICTION, physicsClientId=self.client)
            total = gravity[self._movable.index(index)] + min(max(value, -effort), effort)
            p.setJointMotorControl2(self.body, index, p.TORQUE_CONTROL, force=total, physicsClientId=self.client)

    def reset_arm(self, arm: str, q: Sequence[float]) -> None:
        """Put the arm at `q` at once (no dynamics) and hold it there."""
        values = _arm_q(arm, q)
        for joint, value in zip(ARM_JOINTS[arm], values):
            p.resetJointState(self.body, self.joint_index[joint], value, physicsClientId=self.client)
        self.set_arm_targets(arm, values)

    def _finger_target(self, joint: str, opening: float) -> float:
        """The finger position for `opening` (0 closed .. 1 open): closed is the limit nearer 0."""
        lower, upper = self.limits[joint][:2]
        closed, opened = (lower, upper) if abs(lower) < abs(upper) else (upper, lower)
        return closed + opening * (opened - closed)

    def set_gripper(self, arm: str, opening: float, force: Optional[float] = None,
                    speed: Optional[float] = None) -> None:
        """Drive both fingers (the mimic joint commanded too) to `opening`, 0 closed .. 1 open, with
        at most `force` N each and `speed` (share of the full opening per second); None: the
        fingers' own effort and velocity limits."""
        opening = min(max(float(opening), 0.0), 1.0)
        for joint in GRIPPER_JOINTS[arm]:
            travel = abs(self._finger_target(joint, 1.0) - self._finger_target(joint, 0.0))
            self._motor(joint, self._finger_target(joint, opening),
                        None if speed is None else max(speed, 1e-6) * travel, force)

    # ------------------------------------------------------------------ state

    def gripper_opening(self, arm: str) -> float:
        """How far the gripper is open, 0 closed .. 1 open (the mean of both fingers)."""
        values = []
        for joint in GRIPPER_JOINTS[arm]:
            closed, opened = self._finger_target(joint, 0.0), self._finger_target(joint, 1.0)
            position = p.getJointState(self.body, self.joint_index[joint], physicsClientId=self.client)[0]
            values.append((position - closed) / (opened - closed))
        return min(max(sum(values) / len(values), 0.0), 1.0)

    def gripper_force(self, arm: str) -> float:
        """N: the mean magnitude of both fingers' motor forces in the last step."""
        states = p.getJointStates(self.body, [self.joint_index[j] for j in GRIPPER_JOINTS[arm]],
                                  physicsClientId=self.client)
        return sum(abs(s[3]) for s in states) / len(states)

    def joint_states(self) -> Tuple[List[str], List[float], List[float], List[float]]:
        """(names, positions, velocities, efforts) of JOINT_STATE_NAMES; efforts are the motor
        torques/forces applied in the last step."""
        states = p.getJointStates(self.body, [self.joint_index[n] for n in JOINT_STATE_NAMES],
                                  physicsClientId=self.client)
        return (list(JOINT_STATE_NAMES), [s[0] for s in states], [s[1] for s in states],
                [s[3] for s in states])

    def arm_positions(self, arm: str) -> List[float]:
        """The arm's 7 joint positions (s0 .. w2)."""
        states = p.getJointStates(self.body, [self.joint_index[n] for n in ARM_JOINTS[arm]],
                                  physicsClientId=self.client)
        return [s[0] for s in states]

    def link_pose(self, name: str) -> Pose:
        """The world pose of a link's frame (e.g. GRIPPER_FRAME[arm])."""
        return _link_pose(self.client, self.body, self.link_index[name])


def _link_pose(client: int, body: int, link: int) -> Pose:
    if link < 0:        # pybullet gives the base's inertial frame: back to the URDF's link frame
        inertial = p.getBasePositionAndOrientation(body, physicsClientId=client)
        local = p.getDynamicsInfo(body, -1, physicsClientId=client)[3:5]
        position, orientation = p.multiplyTransforms(*inertial, *p.invertTransform(*local))
    else:
        state = p.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=client)
        position, orientation = state[4], state[5]
    return tuple(position), tuple(orientation)


def _errors(pose: Pose, position: Sequence[float], orientation: Sequence[float]) -> Tuple[float, float]:
    """(position error in m, orientation error in rad) of `pose` from the target."""
    distance = float(np.linalg.norm(np.subtract(pose[0], position)))
    target = list(np.divide(orientation, np.linalg.norm(orientation)))
    x, y, z, w = p.getDifferenceQuaternion(pose[1], target)
    return distance, 2.0 * math.atan2(math.sqrt(x * x + y * y + z * z), abs(w))


class Kinematics:
    """Forward and inverse kinematics of the grippers' endpoint frames (GRIPPER_FRAME), in a
    private DIRECT client holding the same robot at the same base pose."""

    ROUNDS = 20                # pybullet IK calls per seed, each from the previous solution
    RANDOM_SEEDS = 6
    POSITION_GOAL = 1e-4       # m: stop refining below this ...
    ORIENTATION_GOAL = 1e-3    # rad: ... and this
    ORIENTATION_TOLERANCE = 0.1

    def __init__(self, urdf: str, base_position: Sequence[float],
                 base_orientation: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> None:
        self.client = p.connect(p.DIRECT)
        self.body, self.joint_index, self.link_index, self.limits = _load(
            self.client, urdf, base_position, base_orientation)
        movable = sorted(self.limits, key=lambda j: self.joint_index[j])   # IK's order
        self._dof = {joint: k for k, joint in enumerate(movable)}
        self._lower = [self.limits[j][0] for j in movable]
        self._upper = [self.limits[j][1] for j in movable]

    def _set(self, arm: str, q: Sequence[float]) -> None:
        for joint, value in zip(ARM_JOINTS[arm], q):
            p.resetJointState(self.body, self.joint_index[joint], value, physicsClientId=self.client)

    def fk(self, arm: str, q: Sequence[float]) -> Pose:
        """World pose of GRIPPER_FRAME[arm] with the arm at `q`."""
        self._set(arm, _arm_q(arm, q))
        return _link_pose(self.client, self.body, self.link_index[GRIPPER_FRAME[arm]])

    def ik(self, arm: str, position: Sequence[float], orientation: Sequence[float],
           seed: Optional[Sequence[float]] = None, tolerance: float = 0.01) -> Optional[List[float]]:
        """The arm's 7 joint values (within the limits) putting GRIPPER_FRAME[arm] at the pose, or
        None when none is found within `tolerance` m and 0.1 rad. Tries `seed`, then
        :meth:`default_seeds`; the first good solution wins."""
        seeds = ([_arm_q(arm, seed)] if seed is not None else []) + self.default_seeds(arm)
        found = self.solve(arm, position, orientation, seeds, tolerance, self.ORIENTATION_TOLERANCE)
        return found[0] if found is not None else None

    def default_seeds(self, arm: str) -> List[List[float]]:
        """The rest pose, then RANDOM_SEEDS configurations within the limits (the same every call:
        the same target gets the same answer)."""
        lower = np.array([self.limits[j][0] for j in ARM_JOINTS[arm]])
        upper = np.array([self.limits[j][1] for j in ARM_JOINTS[arm]])
        rng = np.random.default_rng(0)
        return [list(REST_POSE[arm])] + [list(rng.uniform(lower, upper)) for _ in range(self.RANDOM_SEEDS)]

    def solve(self, arm: str, position: Sequence[float], orientation: Sequence[float],
              seeds: Sequence[Sequence[float]], tolerance: float,
              orientation_tolerance: float) -> Optional[Tuple[List[float], int]]:
        """(q, the index of the seed it came from) of the first seed refined to within `tolerance`
        m and `orientation_tolerance` rad of the pose, q within the limits; None when no seed
        gets there."""
        lower = np.array([self.limits[j][0] for j in ARM_JOINTS[arm]])
        upper = np.array([self.limits[j][1] for j in ARM_JOINTS[arm]])
        for k, start in enumerate(seeds):
            q, distance, angle = self._solve(arm, position, orientation, np.clip(_arm_q(arm, start), lower, upper),
                                             lower, upper)
            if distance <= tolerance and angle <= orientation_tolerance:
                return q, k
        return None

    def _solve(self, arm: str, position: Sequence[float], orientation: Sequence[float],
               start: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> Tuple[List[float], float, float]:
        """Refine from `start`: pybullet's null-space IK pulled towards the current solution (a
        fixed pull would fight the target), clipped to the limits, until the pose is reached or
        ROUNDS calls are spent. (q, position error, orientation error)."""
        end = self.link_index[GRIPPER_FRAME[arm]]
        indices = [self._dof[j] for j in ARM_JOINTS[arm]]
        rest = [p.getJointState(self.body, self.joint_index[j], physicsClientId=self.client)[0]
                for j in self._dof]
        ranges = [hi - lo for lo, hi in zip(self._lower, self._upper)]
        q = [float(v) for v in start]
        distance, angle = _errors(self.fk(arm, q), position, orientation)
        for _ in range(self.ROUNDS):
            if distance < self.POSITION_GOAL and angle < self.ORIENTATION_GOAL:
                break
            for k, value in zip(indices, q):
                rest[k] = value
            solution = p.calculateInverseKinematics(
                self.body, end, list(position), list(orientation), lowerLimits=self._lower,
                upperLimits=self._upper, jointRanges=ranges, restPoses=rest, maxNumIterations=50,
                residualThreshold=1e-5, physicsClientId=self.client)
            q = [float(v) for v in np.clip([solution[k] for k in indices], lower, upper)]
            # fk leaves the arm at q: the next call starts from there
            distance, angle = _errors(self.fk(arm, q), position, orientation)
        return q, distance, angle

    def reachable(self, arm: str, position: Sequence[float], orientation: Sequence[float]) -> bool:
        """Whether :meth:`ik` finds a solution (default tolerance)."""
        return self.ik(arm, position, orientation) is not None

    def close(self) -> None:
        """Disconnect the private client."""
        if self.client >= 0:
            p.disconnect(self.client)
            self.client = -1
