"""A client of Baxter's SDK ROS API that calls it the way Rethink's baxter_interface 1.2.0 does
(its Limb, Gripper, Head and RobotEnable), with the same topics, waits and timings, for the
conformance tests (test/baxter_api.test). baxter_interface itself is not packaged for Debian or
Noetic; this stand-in is our own code, written from what baxter_interface is documented and seen
to do:

- RobotEnable: waits 2 s for /robot/state; enable() publishes true on set_super_enable at 100 Hz
  until state.enabled, for up to 2 s (disable(): false, up to 5 s); reset() and stop() likewise.
- Limb: waits 1 s for joint_states and 1 s for endpoint_state; set_speed_ratio and
  joint_command_timeout are latched; move_to_joint_positions streams position commands through a
  first-order filter (0.2 Hz cut-off at 100 Hz) until every joint is within 0.008726646 rad, or
  15 s.
- Gripper: its sender is <node name>_<command>, its sequence counts up; waits 5 s for state and
  for properties, then configures the defaults; a blocking command republishes until the state
  echoes its sender and sequence, then waits for the command's own test.
- Head: waits 5 s for head_state; set_pan republishes at 100 Hz until the pan is within 0.1396 rad,
  for up to 10 s; command_nod publishes true until nodding, then false until done.

Every wait is in ROS time (sim time under use_sim_time), as baxter_dataflow.wait_for's.
"""

import json
from typing import Callable, Dict, Optional

import rospy
from baxter_core_msgs.msg import (AssemblyState, EndEffectorCommand, EndEffectorProperties, EndEffectorState,
                                  EndpointState, HeadPanCommand, HeadState, JointCommand)
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Empty, Float64

JOINT_ANGLE_TOLERANCE = 0.008726646
HEAD_PAN_ANGLE_TOLERANCE = 0.1396263401
ARM_JOINTS = {side: ["%s_%s" % (side, j) for j in ("s0", "s1", "e0", "e1", "w0", "w1", "w2")]
              for side in ("left", "right")}


def wait_for(test: Callable[[], bool], timeout: float, rate: float = 100.0,
             body: Optional[Callable[[], None]] = None) -> bool:
    """Run `body` at `rate` (ROS time) until `test()` holds (True) or `timeout` s pass (False)."""
    deadline = rospy.get_time() + timeout
    sleeper = rospy.Rate(rate)
    while not test():
        if rospy.is_shutdown() or rospy.get_time() >= deadline:
            return False
        if body is not None:
            body()
        sleeper.sleep()
    return True


def must(ok: bool, what: str) -> None:
    """baxter_interface raises on these timeouts: so do we."""
    if not ok:
        raise OSError("timed out: " + what)


class RobotEnable:
    """/robot/state and set_super_{enable,reset,stop}."""

    def __init__(self) -> None:
        self.state: Optional[AssemblyState] = None
        rospy.Subscriber("/robot/state", AssemblyState, self._state)
        self.enable_pub = rospy.Publisher("/robot/set_super_enable", Bool, queue_size=10)
        self.reset_pub = rospy.Publisher("/robot/set_super_reset", Empty, queue_size=10)
        self.stop_pub = rospy.Publisher("/robot/set_super_stop", Empty, queue_size=10)
        must(wait_for(lambda: self.state is not None, 2.0), "/robot/state")

    def _state(self, msg: AssemblyState) -> None:
        self.state = msg

    def _toggle(self, on: bool) -> bool:
        return wait_for(lambda: self.state.enabled == on, 2.0 if on else 5.0,
                        body=lambda: self.enable_pub.publish(Bool(on)))

    def enable(self) -> bool:
        """Enable (resetting first when stopped, as RobotEnable.enable() does)."""
        if self.state.stopped:
            self.reset()
        return self._toggle(True)

    def disable(self) -> bool:
        """Disable."""
        return self._toggle(False)

    def reset(self) -> bool:
        """Reset: not enabled, not stopped, no error, e-stop unpressed, no e-stop source (3 s)."""
        return wait_for(lambda: (not self.state.enabled and not self.state.stopped and not self.state.error
                                 and self.state.estop_button == 0 and self.state.estop_source == 0), 3.0,
                        body=lambda: self.reset_pub.publish(Empty()))

    def stop(self) -> bool:
        """A software e-stop (3 s)."""
        return wait_for(lambda: self.state.stopped, 3.0, body=lambda: self.stop_pub.publish(Empty()))


class Limb:
    """/robot/limb/<side>/* and /robot/joint_states for one arm."""

    def __init__(self, side: str) -> None:
        self.side, self.names = side, ARM_JOINTS[side]
        ns = "/robot/limb/%s/" % side
        self.angles: Dict[str, float] = {}
        self.velocities: Dict[str, float] = {}
        self.endpoint: Optional[EndpointState] = None
        self.command_pub = rospy.Publisher(ns + "joint_command", JointCommand, tcp_nodelay=True, queue_size=1)
        self.speed_pub = rospy.Publisher(ns + "set_speed_ratio", Float64, latch=True, queue_size=10)
        self.timeout_pub = rospy.Publisher(ns + "joint_command_timeout", Float64, latch=True, queue_size=10)
        rospy.Subscriber(ns + "endpoint_state", EndpointState, self._endpoint, queue_size=1, tcp_nodelay=True)
        rospy.Subscriber("/robot/joint_states", JointState, self._joints, queue_size=1, tcp_nodelay=True)
        must(wait_for(lambda: bool(self.angles), 1.0), "%s limb: /robot/joint_states" % side)
        must(wait_for(lambda: self.endpoint is not None, 1.0), "%s limb: %sendpoint_state" % (side, ns))

    def _joints(self, msg: JointState) -> None:
        for k, name in enumerate(msg.name):
            if name in self.names:
                self.angles[name] = msg.position[k]
                self.velocities[name] = msg.velocity[k]

    def _endpoint(self, msg: EndpointState) -> None:
        self.endpoint = msg

    def joint_angles(self) -> Dict[str, float]:
        """The arm's joint angles now."""
        return dict(self.angles)

    def send(self, mode: int, values: Dict[str, float]) -> None:
        """One JointCommand (names in the dict's order)."""
        self.command_pub.publish(JointCommand(mode=mode, names=list(values), command=list(values.values())))

    def set_joint_positions(self, positions: Dict[str, float], raw: bool = False) -> None:
        """A position (or raw position) command."""
        self.send(JointCommand.RAW_POSITION_MODE if raw else JointCommand.POSITION_MODE, positions)

    def set_joint_position_speed(self, ratio: float) -> None:
        """set_speed_ratio (latched)."""
        self.speed_pub.publish(Float64(ratio))

    def set_command_timeout(self, timeout: float) -> None:
        """joint_command_timeout (latched)."""
        self.timeout_pub.publish(Float64(timeout))

    def move_to_joint_positions(self, positions: Dict[str, float], timeout: float = 15.0,
                                threshold: float = JOINT_ANGLE_TOLERANCE) -> bool:
        """Stream filtered position commands at 100 Hz until every joint is within `threshold`."""
        command = self.joint_angles()

        def filtered() -> Dict[str, float]:
            for joint, target in positions.items():
                command[joint] = 0.012488 * target + 0.98751 * command[joint]
            return command

        self.set_joint_positions(filtered())
        return wait_for(lambda: all(abs(target - self.angles[j]) < threshold for j, target in positions.items()),
                        timeout, body=lambda: self.set_joint_positions(filtered()))


class Gripper:
    """/robot/end_effector/<side>_gripper/*."""

    DEFAULTS = {"velocity": 50.0, "moving_force": 40.0, "holding_force": 30.0, "dead_zone": 5.0}

    def __init__(self, side: str) -> None:
        ns = "/robot/end_effector/%s_gripper/" % side
        self.sender = rospy.get_name() + "_%s"
        self.sequence = 0
        self.state: Optional[EndEffectorState] = None
        self.properties: Optional[EndEffectorProperties] = None
        self.parameters = dict(self.DEFAULTS)
        self.command_pub = rospy.Publisher(ns + "command", EndEffectorCommand, queue_size=10)
        rospy.Subscriber(ns + "state", EndEffectorState, self._state)
        rospy.Subscriber(ns + "properties", EndEffectorProperties, self._properties)
        must(wait_for(lambda: self.state is not None, 5.0), ns + "state")
        must(wait_for(lambda: self.properties is not None and self.properties.ui_type == 2, 5.0),
             ns + "properties of an electric gripper")
        self.command("configure", args=self.parameters)

    def _state(self, msg: EndEffectorState) -> None:
        self.state = msg

    def _properties(self, msg: EndEffectorProperties) -> None:
        self.properties = msg

    def acknowledged(self, msg: EndEffectorCommand) -> bool:
        """The state echoes the command's sender and sequence."""
        return self.state.command_sender == msg.sender and self.state.command_sequence == msg.sequence

    def command(self, name: str, block: bool = False, test: Callable[[], bool] = lambda: True,
                timeout: float = 0.0, args: Optional[dict] = None, raw_args: Optional[str] = None) -> bool:
        """Publish a command; blocking: republish until acknowledged, then until `test()` (what
        baxter_interface's Gripper.command does). Returns whether both held in time."""
        self.sequence = self.sequence % 0x7FFFFFFF + 1
        msg = EndEffectorCommand(id=self.state.id, command=name, sender=self.sender % name, sequence=self.sequence,
                                 args=raw_args if raw_args is not None else (json.dumps(args) if args else ""))
        self.last = msg
        self.command_pub.publish(msg)
        if not block:
            return True
        deadline = rospy.get_time() + timeout
        acked = wait_for(lambda: self.acknowledged(msg), timeout, body=lambda: self.command_pub.publish(msg))
        remaining = max(0.5, deadline - rospy.get_time())
        return acked and wait_for(test, remaining, body=lambda: self.command_pub.publish(msg))

    def calibrate(self, timeout: float = 5.0) -> bool:
        """Calibrate (blocking), then configure the defaults again."""
        ok = self.command("calibrate", True, lambda: self.state.calibrated == 1 and self.state.ready == 1, timeout)
        self.command("configure", args=self.parameters)
        return ok

    def command_position(self, position: float, timeout: float = 5.0) -> bool:
        """go (blocking): within dead_zone of `position`, or gripping."""
        return self.command("go", True, lambda: (abs(self.state.position - position) < self.parameters["dead_zone"]
                                                 or self.state.gripping == 1), timeout, {"position": position})

    def close(self, timeout: float = 5.0) -> bool:
        """Close (blocking)."""
        return self.command_position(0.0, timeout)

    def open(self, timeout: float = 5.0) -> bool:
        """Open (blocking)."""
        return self.command_position(100.0, timeout)


class Head:
    """/robot/head/*."""

    def __init__(self) -> None:
        self.state: Optional[HeadState] = None
        self.pan_pub = rospy.Publisher("/robot/head/command_head_pan", HeadPanCommand, queue_size=10)
        self.nod_pub = rospy.Publisher("/robot/head/command_head_nod", Bool, queue_size=10)
        rospy.Subscriber("/robot/head/head_state", HeadState, self._state)
        must(wait_for(lambda: self.state is not None, 5.0), "/robot/head/head_state")

    def _state(self, msg: HeadState) -> None:
        self.state = msg

    def set_pan(self, angle: float, speed: float = 1.0, timeout: float = 10.0) -> bool:
        """Pan to `angle` (blocking)."""
        msg = HeadPanCommand(target=angle, speed_ratio=speed, enable_pan_request=HeadPanCommand.REQUEST_PAN_ENABLE)
        self.pan_pub.publish(msg)
        return wait_for(lambda: abs(self.state.pan - angle) <= HEAD_PAN_ANGLE_TOLERANCE, timeout,
                        body=lambda: self.pan_pub.publish(msg))

    def command_nod(self, timeout: float = 5.0) -> bool:
        """Nod once (blocking)."""
        self.nod_pub.publish(Bool(True))
        started = wait_for(lambda: self.state.isNodding, timeout, body=lambda: self.nod_pub.publish(Bool(True)))
        return started and wait_for(lambda: not self.state.isNodding, timeout,
                                    body=lambda: self.nod_pub.publish(Bool(False)))
