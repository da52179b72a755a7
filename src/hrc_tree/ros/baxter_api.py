"""Baxter's SDK ROS API over the simulated robot: the topics, the parameter and the IK service that
a real Baxter serves, wired to hrc_tree.sim's models of them (assembly, limb, gripper, head,
endpoint, frames, ik_solver). baxter_sim holds one and calls it from its single-threaded loop:
`control()` before each physics step (the queued commands, then the motors), `publish()` after.
Callbacks only enqueue; the IK service answers in rospy's threads from a child process holding a
copy of the model (hrc_tree.sim.ik_solver.IkProcess), seeding "current" from a snapshot of the
joints that the loop replaces whole.

Served (names as on the robot): /robot/state (AssemblyState), /robot/set_super_enable (Bool),
/robot/set_super_reset, /robot/set_super_stop (Empty), param /rethink/software_version;
/robot/limb/<side>/{joint_command (JointCommand), set_speed_ratio, joint_command_timeout (Float64),
endpoint_state (EndpointState)}; /robot/end_effector/<side>_gripper/{command (EndEffectorCommand),
state (EndEffectorState), properties (EndEffectorProperties, latched)}; /robot/head/
{command_head_pan (HeadPanCommand), command_head_nod (Bool), head_state (HeadState)};
/ExternalTools/<side>/PositionKinematicsNode/IKService (SolvePositionIK); tf: every link of the
model from its parent (fixed joints on /tf_static). A disabled robot holds still and drops the
commands that would move it; every dropped command is logged once per cause.
"""

import math
from typing import Any, Dict, List, Optional, Tuple

import pybullet as p
import rospy
import tf2_ros
from baxter_core_msgs.msg import (AssemblyState, EndEffectorCommand, EndEffectorProperties, EndEffectorState,
                                  EndpointState, HeadPanCommand, HeadState, JointCommand)
from baxter_core_msgs.srv import SolvePositionIK, SolvePositionIKResponse
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Empty, Float64

from hrc_tree.ros import convert, plumbing
from hrc_tree.sim.assembly import Assembly
from hrc_tree.sim.baxter import ARM_JOINTS, ARMS, HEAD_JOINT
from hrc_tree.sim.endpoint import endpoint_state, hand_links
from hrc_tree.sim.frames import FrameTree
from hrc_tree.sim.gripper import ElectricGripper
from hrc_tree.sim.head import Head
from hrc_tree.sim.ignored import Ignored
from hrc_tree.sim.ik_solver import IkAnswer, IkProcess
from hrc_tree.sim.limb import Limb, Mode
from hrc_tree.sim.world import World

SOFTWARE_VERSION = "1.2.0"
MOVES = {"joint_command": "joint commands", "command_head_pan": "head pan commands",
         "command_head_nod": "head nods"}


class BaxterApi:
    """The robot's API in a hrc_tree.sim.world.World; `log` logs each dropped command's cause once."""

    def __init__(self, world: World, log: plumbing.LogOnce, rate: float, tf_rate: float) -> None:
        self.world = world
        self.robot = robot = world.robot
        self.log = log
        self.assembly = Assembly()
        self.limbs = {arm: Limb(ARM_JOINTS[arm], [robot.limits[j] for j in ARM_JOINTS[arm]],
                                robot.arm_positions(arm)) for arm in ARMS}
        self.grippers = {arm: ElectricGripper(arm, world.grasps[arm], world.scene.robot.grasp_force) for arm in ARMS}
        self.head = Head(*robot.limits[HEAD_JOINT][:2], robot.head_pan())
        self.hands = {arm: hand_links(robot, arm) for arm in ARMS}
        self.frames = FrameTree(robot)
        self.ik = IkProcess(world.urdf)                  # solving beside the physics loop, not in it
        self.snapshot: Dict[str, float] = {}          # joint -> rad, for the IK's SEED_CURRENT (replaced whole)
        self.inbox = plumbing.Inbox()
        self.schedules = {"state": plumbing.Schedule(rate), "tf": plumbing.Schedule(tf_rate)}
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.tf = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        rospy.set_param("/rethink/software_version", SOFTWARE_VERSION)

        put = self.inbox.put
        self.state_pub = rospy.Publisher("/robot/state", AssemblyState, queue_size=10)
        rospy.Subscriber("/robot/set_super_enable", Bool, lambda m: put(("enable", m.data)), queue_size=10)
        rospy.Subscriber("/robot/set_super_reset", Empty, lambda m: put(("reset",)), queue_size=10)
        rospy.Subscriber("/robot/set_super_stop", Empty, lambda m: put(("stop",)), queue_size=10)
        self.endpoint_pubs, self.gripper_pubs = {}, {}
        for arm in ARMS:
            limb = "/robot/limb/%s/" % arm
            rospy.Subscriber(limb + "joint_command", JointCommand, lambda m, a=arm: put(("joint", a, m)),
                             queue_size=10, tcp_nodelay=True)
            rospy.Subscriber(limb + "set_speed_ratio", Float64, lambda m, a=arm: put(("speed", a, m.data)),
                             queue_size=10)
            rospy.Subscriber(limb + "joint_command_timeout", Float64, lambda m, a=arm: put(("timeout", a, m.data)),
                             queue_size=10)
            self.endpoint_pubs[arm] = rospy.Publisher(limb + "endpoint_state", EndpointState, queue_size=10,
                                                      tcp_nodelay=True)
            gripper = "/robot/end_effector/%s_gripper/" % arm
            rospy.Subscriber(gripper + "command", EndEffectorCommand, lambda m, a=arm: put(("gripper", a, m)),
                             queue_size=10)
            self.gripper_pubs[arm] = rospy.Publisher(gripper + "state", EndEffectorState, queue_size=10)
            properties = rospy.Publisher(gripper + "properties", EndEffectorProperties, queue_size=1, latch=True)
            properties.publish(EndEffectorProperties(**vars(self.grippers[arm].properties)))
            rospy.Service("/ExternalTools/%s/PositionKinematicsNode/IKService" % arm, SolvePositionIK,
                          lambda request, a=arm: self._solve_ik(a, request))
        rospy.Subscriber("/robot/head/command_head_pan", HeadPanCommand, lambda m: put(("pan", m)), queue_size=10)
        rospy.Subscriber("/robot/head/command_head_nod", Bool, lambda m: put(("nod", m.data)), queue_size=10)
        self.head_pub = rospy.Publisher("/robot/head/head_state", HeadState, queue_size=10)

    # ------------------------------------------------------------- before each step

    def control(self, now: float, dt: float) -> None:
        """Apply the queued commands, then drive the arms, the grippers and the head for the next step."""
        for item in self.inbox.take():
            self._handle(item, now)
        robot = self.robot
        for arm in ARMS:
            limb = self.limbs[arm]
            if limb.expire(now, robot.arm_positions(arm)):
                rospy.logdebug("baxter_sim: %s arm: no velocity or torque command for %.2f s: holding its position",
                               arm, limb.timeout)
            out = limb.output()
            if out.mode == Mode.POSITION:
                robot.set_arm_targets(arm, out.values, out.max_velocity)
            elif out.mode == Mode.VELOCITY:
                robot.set_arm_velocities(arm, out.values)
            else:
                robot.set_arm_torques(arm, out.values)
        for gripper in self.grippers.values():
            gripper.update(dt)
        robot.set_head(*self.head.motor())

    def _handle(self, item: Tuple[Any, ...], now: float) -> None:
        what = item[0]
        if what in ("enable", "reset", "stop"):
            self._assembly(what, item[1] if what == "enable" else None)
        elif what == "joint":
            arm, msg = item[1], item[2]
            if self._enabled("joint_command"):
                self._logged(self.limbs[arm].command(msg.mode, list(msg.names), list(msg.command), now,
                                                     self.robot.arm_positions(arm)), "joint_command")
        elif what == "speed":
            self._logged(self.limbs[item[1]].set_speed_ratio(item[2]), "speed_ratio")
        elif what == "timeout":
            self._logged(self.limbs[item[1]].set_timeout(item[2]), "timeout")
        elif what == "gripper":
            arm, msg = item[1], item[2]
            self._logged(self.grippers[arm].command(msg.id, msg.command, msg.args, msg.sender, msg.sequence,
                                                    self.assembly.ready), "gripper-" + arm)
        elif what == "pan":
            msg = item[1]
            if self._enabled("command_head_pan"):
                self._logged(self.head.command_pan(msg.target, msg.speed_ratio, msg.enable_pan_request,
                                                   self.robot.head_pan()), "head")
        elif what == "nod" and self._enabled("command_head_nod"):
            self.head.nod(bool(item[1]), now)

    def _assembly(self, what: str, on: Optional[bool]) -> None:
        before = self.assembly.enabled
        if what == "enable":
            self._logged(self.assembly.enable(bool(on)), "assembly")
        elif what == "reset":
            self.assembly.reset()
        else:
            self.assembly.stop()
            rospy.logwarn("baxter_sim: robot stopped (set_super_stop): reset, then enable it")
        if self.assembly.enabled != before:
            rospy.loginfo("baxter_sim: robot %s", "enabled" if self.assembly.enabled else "disabled")
        if what != "enable" or self.assembly.enabled != before:      # the joints hold where they are
            for arm in ARMS:
                self.limbs[arm].hold(self.robot.arm_positions(arm))
            self.head.hold(self.robot.head_pan())

    def _enabled(self, topic: str) -> bool:
        """Whether a motion command may act now: the robot is enabled (else logged once)."""
        if not self.assembly.ready:
            self.log.warn("disabled-" + topic, "baxter_sim: %s ignored: the robot is disabled (publish true on "
                          "/robot/set_super_enable, as baxter_interface's RobotEnable.enable() does)"
                          % MOVES.get(topic, topic))
            return False
        return True

    def _logged(self, ignored: List[Ignored], where: str) -> None:
        for item in ignored:
            self.log.warn("%s-%s" % (where, item.cause), "baxter_sim: " + item.text)

    # ------------------------------------------------------------- after each step

    def publish_static(self, stamp: rospy.Time) -> None:
        """The fixed joints' transforms, once (latched)."""
        self.static_tf.sendTransform([convert.transform_msg(stamp, f.parent, f.child, *self.frames.transform(f))
                                      for f in self.frames.fixed])

    def publish(self, now: float) -> None:
        """The robot's state topics (at the API's rate) and its moving frames (at the tf rate)."""
        stamp = rospy.Time.from_sec(now)
        if self.schedules["tf"].due(now):
            self.tf.sendTransform([convert.transform_msg(stamp, f.parent, f.child, *self.frames.transform(f))
                                   for f in self.frames.moving])
        if not self.schedules["state"].due(now):
            return
        robot = self.robot
        self.snapshot = {joint: q for arm in ARMS for joint, q in zip(ARM_JOINTS[arm], robot.arm_positions(arm))}
        a = self.assembly
        self.state_pub.publish(AssemblyState(ready=a.ready, enabled=a.enabled, stopped=a.stopped, error=a.error,
                                             estop_button=int(a.estop_button), estop_source=int(a.estop_source)))
        for arm in ARMS:
            if self.endpoint_pubs[arm].get_num_connections():
                self.endpoint_pubs[arm].publish(self._endpoint_msg(arm, stamp))
            if self.gripper_pubs[arm].get_num_connections():
                state = vars(self.grippers[arm].state())
                self.gripper_pubs[arm].publish(EndEffectorState(timestamp=stamp, **state))
        if self.head_pub.get_num_connections():
            status = self.head.status(robot.head_pan(), now)
            self.head_pub.publish(HeadState(pan=status.pan, isTurning=status.is_turning,
                                            isNodding=status.is_nodding, isPanEnabled=status.is_pan_enabled))

    def _endpoint_msg(self, arm: str, stamp: rospy.Time) -> EndpointState:
        e = endpoint_state(self.world, arm, self.hands[arm])
        msg = EndpointState(pose=convert.pose_msg(e.position, e.orientation))
        msg.header.stamp, msg.header.frame_id = stamp, self.frames.root
        t, w = msg.twist, msg.wrench
        (t.linear.x, t.linear.y, t.linear.z), (t.angular.x, t.angular.y, t.angular.z) = e.linear, e.angular
        (w.force.x, w.force.y, w.force.z), (w.torque.x, w.torque.y, w.torque.z) = e.force, e.torque
        return msg

    # ------------------------------------------------------------- the IK service (rospy's threads)

    def _solve_ik(self, arm: str, request: Any) -> SolvePositionIKResponse:
        """One answer per pose; never raises (a bad pose or seed is an invalid answer, logged once)."""
        response = SolvePositionIKResponse()
        result_types: List[int] = []
        current = self.snapshot or None
        for k, stamped in enumerate(request.pose_stamp):
            seed = request.seed_angles[k] if k < len(request.seed_angles) else None
            user = dict(zip(seed.name, seed.position)) if seed is not None else None
            pose = self._in_base(arm, stamped)
            if pose is None:
                answer = IkAnswer(False)
            else:
                restarts = self.ik.restarts
                try:
                    answer, ignored = self.ik.solve(arm, pose[0], pose[1], request.seed_mode, user, current)
                except RuntimeError as err:
                    answer, ignored = IkAnswer(False), [Ignored("process", "%s IK: not solved: %s" % (arm, err))]
                if self.ik.restarts != restarts:
                    rospy.logwarn_throttle(10.0, "baxter_sim: the IK process had ended (%s): a new one took the "
                                           "request (%d restarts)" % (self.ik.last_death, self.ik.restarts))
                self._logged(ignored, "ik-" + arm)
            joints = JointState(name=list(ARM_JOINTS[arm]), position=answer.joints) if answer.valid else JointState()
            joints.header.stamp = rospy.Time.now()
            response.joints.append(joints)
            response.isValid.append(answer.valid)
            result_types.append(answer.result_type)
        response.result_type = bytes(result_types)              # uint8[]
        return response

    def _in_base(self, arm: str, stamped: Any) -> Optional[Tuple[List[float], List[float]]]:
        """A PoseStamped's position and orientation in the robot's base frame (tf), or None."""
        frame = stamped.header.frame_id.lstrip("/") or self.frames.root
        position = [stamped.pose.position.x, stamped.pose.position.y, stamped.pose.position.z]
        o = stamped.pose.orientation
        orientation = [o.x, o.y, o.z, o.w]
        if frame == self.frames.root or not all(math.isfinite(v) for v in position + orientation):
            return position, orientation          # (the solver tells what is wrong with a bad pose)
        try:
            t = self.tf_buffer.lookup_transform(self.frames.root, frame, rospy.Time(0), rospy.Duration(0.5))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException) as err:
            self.log.warn("ik-frame-" + frame, "baxter_sim: %s IK: a pose in frame %r is not solved: no transform "
                          "to %s (%s)" % (arm, frame, self.frames.root, err))
            return None
        tr, r = t.transform.translation, t.transform.rotation
        moved = p.multiplyTransforms((tr.x, tr.y, tr.z), (r.x, r.y, r.z, r.w), position, orientation)
        return list(moved[0]), list(moved[1])

    def close(self) -> None:
        """End the IK's process."""
        self.ik.close()
