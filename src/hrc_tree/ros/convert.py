"""Conversions between the core's plain types and the package's ROS messages, with validation."""

import math
import queue
import threading
import time
from typing import Any, Callable, List, Optional, Sequence

import rospy
from geometry_msgs.msg import Pose, TransformStamped

from hrc_tree import dialogue, engine
from hrc_tree.msg import DialogueEvent, Issue, NodeStatus, ObjectStatus, Resolution, TreeStatus
from hrc_tree.tree import TreeError


def tree_status_msg(status: engine.TreeStatus, stamp: rospy.Time) -> TreeStatus:
    """The engine's status of one tick as a hrc_tree/TreeStatus."""
    msg = TreeStatus(agent=status.agent, kind=status.kind, index=status.index, tick=status.tick)
    msg.header.stamp = stamp
    msg.nodes = [NodeStatus(name=n.name, kind=n.kind, state=n.state, activation_level=n.activation_level,
                            activation_potential=n.activation_potential, object=n.object, best_leaf=n.best_leaf)
                 for n in status.nodes()]
    return msg


def tree_status_from_msg(msg: TreeStatus) -> engine.TreeStatus:
    """A peer's hrc_tree/TreeStatus for the engine (the engine checks names, states and values)."""
    nodes = msg.nodes
    return engine.TreeStatus(msg.agent, msg.kind, msg.index, msg.tick, msg.header.stamp.to_sec(),
                             [n.name for n in nodes], [n.state for n in nodes],
                             [n.activation_level for n in nodes], [n.activation_potential for n in nodes],
                             [n.best_leaf for n in nodes], [n.kind for n in nodes], [n.object for n in nodes])


def observation_from_msg(msg: ObjectStatus) -> Optional[engine.ObjectObservation]:
    """An ObjectStatus for the human model, or None when its numbers are not finite."""
    if not (math.isfinite(msg.chance) and math.isfinite(msg.sim_score)):
        return None
    return engine.ObjectObservation(msg.object, msg.chance, msg.started, msg.done, msg.sim_score)


def issue_msg(issue: engine.Issue, stamp: rospy.Time) -> Issue:
    """An engine Issue as a hrc_tree/Issue."""
    msg = Issue(id=issue.id, node=issue.node, object=issue.object, other_node=issue.other_node,
                other_object=issue.other_object, agents=list(issue.agents), kind=issue.kind)
    msg.header.stamp = stamp
    return msg


def issue_from_msg(msg: Issue) -> engine.Issue:
    """A hrc_tree/Issue as the engine's Issue."""
    return engine.Issue(msg.id, msg.node, msg.object, msg.other_node, msg.other_object, tuple(msg.agents), msg.kind)


def resolution_msg(resolution: engine.Resolution, obj: str, stamp: rospy.Time) -> Resolution:
    """An engine Resolution as a hrc_tree/Resolution."""
    msg = Resolution(issue_id=resolution.issue_id, node=resolution.node, object=obj,
                     winner=resolution.winner, heard=resolution.heard)
    msg.header.stamp = stamp
    return msg


def resolution_from_msg(msg: Resolution) -> engine.Resolution:
    """A hrc_tree/Resolution for the engine."""
    return engine.Resolution(msg.issue_id, msg.node, msg.winner, msg.heard)


def dialogue_event_msg(line: dialogue.Line) -> DialogueEvent:
    """A line of the dialogue as a hrc_tree/DialogueEvent (stamped with the line's time)."""
    msg = DialogueEvent(issue_id=line.issue_id, speaker=line.speaker, kind=str(line.kind), text=line.text)
    msg.header.stamp = rospy.Time.from_sec(line.t)
    return msg


def timer_callback(callback: Callable[[Any], None]) -> Callable[[Any], None]:
    """Wrap a rospy.Timer callback: a publish racing the node's shutdown ends quietly."""
    def run(event: Any) -> None:
        if rospy.is_shutdown():
            return
        try:
            callback(event)
        except rospy.ROSException:
            if not (rospy.is_shutdown() or rospy.core.is_shutdown_requested()):
                raise
    return run


def serve(items: "queue.SimpleQueue[Any]", handle: Callable[[Any], None], name: str) -> None:
    """Start a daemon thread that hands every item put on `items` to `handle`, until ROS shuts down:
    for blocking work kept off the timers (service calls, speech synthesis)."""
    def loop() -> None:
        while not rospy.is_shutdown():
            try:
                item = items.get(timeout=0.5)
            except queue.Empty:
                continue
            handle(item)
    threading.Thread(target=loop, name=name, daemon=True).start()


def start_time(timeout: float = 10.0) -> float:
    """Now, in ROS time, once there is a time: under use_sim_time, waits (start-up only, at most
    `timeout` s of wall time) for the first /clock; 0.0 if none came."""
    deadline = time.monotonic() + timeout
    while rospy.get_time() == 0.0 and time.monotonic() < deadline and not rospy.is_shutdown():
        time.sleep(0.01)
    return rospy.get_time()


LAUNCH_CHECK = "/hrc/launch_check"   # a launch's verdict on its arguments: pending | ok | failed
FATAL = "/hrc/fatal"                 # the first node's FATAL: launch_check ends the launch


def launch_verdict(timeout: float = 30.0) -> bool:
    """Start-up only: wait (at most `timeout` s of wall time) for launch_check's verdict on the
    launch's arguments, when the launch has one; False when they failed (launch_check said why)."""
    deadline = time.monotonic() + timeout
    while not rospy.is_shutdown():
        verdict = rospy.get_param(LAUNCH_CHECK, "ok")
        if verdict != "pending" or time.monotonic() > deadline:
            return verdict != "failed"
        time.sleep(0.05)
    return False


def run_node(name: str, make: Callable[[], Any], argv: Optional[List[str]] = None,
             spin: Optional[Callable[[Any], None]] = None) -> int:
    """init_node, build the node with `make`, spin (rospy.spin, or `spin(node)` for a node with a
    loop of its own); the exit status is the node's `exit_status` (0 without one). A user's
    mistake (bad file, parameter) is one fatal log line and exit status 2, never a traceback;
    it also ends a launch that runs launch_check (/hrc/fatal). A node whose launch's arguments
    failed their check exits 2 quietly, and a shutdown while it starts is no error."""
    rospy.init_node(name, argv=argv)
    if not launch_verdict():
        return 2
    try:
        node = make()
    except (TreeError, ValueError) as err:
        if not rospy.is_shutdown():
            rospy.logfatal("%s: %s", name, err)
            if not rospy.get_param(FATAL, ""):
                rospy.set_param(FATAL, "%s: %s" % (rospy.get_name(), err))
        return 2
    except rospy.ROSInterruptException:
        return 0
    if rospy.is_shutdown():
        return 0
    try:
        if spin is None:
            rospy.spin()
        else:
            spin(node)
    except rospy.ROSInterruptException:
        pass
    return int(getattr(node, "exit_status", 0))      # a node may tell how it ended


def pose_msg(position: Sequence[float], orientation: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> Pose:
    """geometry_msgs/Pose of a position and an (x, y, z, w) quaternion."""
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = (float(v) for v in position)
    q = pose.orientation
    q.x, q.y, q.z, q.w = (float(v) for v in orientation)
    return pose


def transform_msg(stamp: rospy.Time, parent: str, child: str, position: Sequence[float],
                  orientation: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> TransformStamped:
    """geometry_msgs/TransformStamped of child in parent."""
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = stamp, parent, child
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = (float(v) for v in position)
    r = t.transform.rotation
    r.x, r.y, r.z, r.w = (float(v) for v in orientation)
    return t


def number_param(name: str, default: float, zero_ok: bool = False) -> float:
    """A finite number parameter > 0 (>= 0 with `zero_ok`): a rate, a duration, a distance.
    ValueError naming the parameter otherwise."""
    value = rospy.get_param(name, default)
    ok = (not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)
          and (value >= 0 if zero_ok else value > 0))
    if not ok:
        raise ValueError("parameter %s must be a number %s 0, got %r"
                         % (rospy.resolve_name(name), ">=" if zero_ok else ">", value))
    return float(value)


def int_param(name: str, default: int) -> int:
    """An integer parameter (a seed, an index); ValueError naming the parameter otherwise."""
    value = rospy.get_param(name, default)
    if isinstance(value, bool) or not isinstance(value, int):
        raise ValueError("parameter %s must be an integer, got %r" % (rospy.resolve_name(name), value))
    return value


class Schedule:
    """Fires every 1 / `rate` s of sim time (a node's loop publishing at several rates)."""

    def __init__(self, rate: float) -> None:
        self.period = 1.0 / rate
        self.next = 0.0

    def due(self, now: float) -> bool:
        """Whether it fires at `now` (and schedules the next)."""
        if now + 1e-9 < self.next:
            return False
        self.next = max(self.next + self.period, now)
        return True


class LogOnce:
    """Logs a warning the first time a cause is seen, then counts it quietly."""

    def __init__(self) -> None:
        self.counts = {}  # type: dict

    def warn(self, cause: str, text: str) -> None:
        """Warn about `text`, once per `cause`."""
        count = self.counts.get(cause, 0)
        self.counts[cause] = count + 1
        if count == 0:
            rospy.logwarn("%s (logged once; later ones are dropped quietly)", text)

    def info(self, cause: str, text: str) -> None:
        """Log `text` the first time `cause` is seen (a state worth one line, not a warning)."""
        count = self.counts.get(cause, 0)
        self.counts[cause] = count + 1
        if count == 0:
            rospy.loginfo(text)


def names(items: List[str]) -> str:
    """A readable list for logs."""
    return ", ".join(items) if items else "none"
