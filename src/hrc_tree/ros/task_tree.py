"""`task_tree` node: one agent's activation-spreading controller over ROS (DESIGN §3, §4).

Callbacks only enqueue; one timer (ROS time, so `use_sim_time` works) drains the queue into the
engine, ticks it and publishes. Parameters (all private):

~agent (robot), ~kind (robot | human; default human when ~agent is human), ~index (agent index,
robot-robot ties go to the lower; default 0), ~tree (task file, either format; default the
package's config/tea_table.yaml), ~objects (object poses for a UNR tree), ~peers (other agents'
names; list or comma-separated), ~rate (20 Hz), ~peer_timeout (1 s), ~autostart (false), engine
tuning ~threshold ~falloff ~max_attempts ~yield_hold ~issue_timeout; robot only: ~action
(pick_place), ~frame (table), ~base_frame (base), ~ee_frames ([left_gripper, right_gripper]),
~reach (1.1 m), ~object_poses (/hrc/object_poses), ~server_timeout (10 s).
"""

import math
import os
import queue
import sys
from typing import Any, Callable, Dict, List, Optional, Tuple

import rospkg
import rospy
import tf2_ros
from std_srvs.srv import Trigger, TriggerResponse

from hrc_tree import unr
from hrc_tree.engine import HUMAN, ROBOT, Controller, EngineParams
from hrc_tree.msg import Issue, ObjectPoses, ObjectStatus, Resolution, TreeStatus
from hrc_tree.ros import convert
from hrc_tree.ros.executor import ActionExecutor
from hrc_tree.tree import Node, Tree, TreeError, load_tree, read_yaml

Point = Tuple[float, float, float]


def package_file(*parts: str) -> str:
    """A file of the installed hrc_tree package (config/…, launch/…)."""
    try:
        return os.path.join(rospkg.RosPack().get_path("hrc_tree"), *parts)
    except rospkg.ResourceNotFound:
        raise ValueError("the hrc_tree package is not on ROS_PACKAGE_PATH: give the file as a parameter") from None


def load_agent_tree(path: str, agent: str, objects: str) -> Tree:
    """This agent's tree from a task file in either format."""
    data = read_yaml(path)
    if isinstance(data, dict) and "NodeList" in data:
        trees = unr.load_unr(path, objects_path=objects or None)
        if agent not in trees:
            raise TreeError(path, "", "no tree for agent %r in this UNR file (agents: %s)"
                            % (agent, ", ".join(trees)))
        return trees[agent]
    return load_tree(path)


def list_param(name: str, default: List[str]) -> List[str]:
    """A list parameter given as a YAML list or a comma-separated string."""
    value = rospy.get_param(name, default)
    if isinstance(value, str):
        value = [v.strip() for v in value.split(",") if v.strip()]
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise ValueError("parameter %s must be a list of names, got %r" % (rospy.resolve_name(name), value))
    return value


def engine_params() -> EngineParams:
    """EngineParams from the private parameters of the same names (numbers >= 0)."""
    defaults = EngineParams()
    values = {}
    for name in EngineParams.__dataclass_fields__:
        value = rospy.get_param("~" + name, getattr(defaults, name))
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not value >= 0:
            raise ValueError("parameter %s must be a number >= 0, got %r" % (rospy.resolve_name("~" + name), value))
        values[name] = type(getattr(defaults, name))(value)
    return EngineParams(**values)


class RobotSenses:
    """The robot's efficiency: 1 / (1 + distance from its nearest end effector to the object),
    0 when the object is beyond `reach` of the base. Positions from tf and the object-pose topic."""

    def __init__(self, tree: Tree, frame: str, base_frame: str, ee_frames: List[str], reach: float,
                 poses_topic: str, log: convert.LogOnce) -> None:
        self.tree = tree
        self.frame, self.base_frame, self.ee_frames, self.reach = frame, base_frame, ee_frames, reach
        self.log = log
        self.objects: Dict[str, Point] = {name: spec.start for name, spec in tree.objects.items()}
        self.inbox: "queue.SimpleQueue[ObjectPoses]" = queue.SimpleQueue()
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.ees: List[Point] = []
        self.base: Optional[Point] = None
        rospy.Subscriber(poses_topic, ObjectPoses, self.inbox.put, queue_size=10)

    def refresh(self) -> None:
        """Once per tick: take the latest object poses and end-effector positions (never waits)."""
        while True:
            try:
                msg = self.inbox.get_nowait()
            except queue.Empty:
                break
            if len(msg.names) != len(msg.poses):
                self.log.warn("poses-length", "object poses with %d names and %d poses dropped"
                              % (len(msg.names), len(msg.poses)))
                continue
            for name, pose in zip(msg.names, msg.poses):
                p = (pose.position.x, pose.position.y, pose.position.z)
                if name in self.objects and all(math.isfinite(c) for c in p):
                    self.objects[name] = p
        self.ees = [p for p in (self._lookup(f) for f in self.ee_frames) if p is not None]
        self.base = self._lookup(self.base_frame)

    def _lookup(self, child: str) -> Optional[Point]:
        try:
            t = self.buffer.lookup_transform(self.frame, child, rospy.Time(0)).transform.translation
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
            self.log.warn("tf-" + child, "no transform %s -> %s yet: efficiency uses what is known"
                          % (self.frame, child))
            return None
        return (t.x, t.y, t.z)

    def efficiency(self, leaf: Node) -> float:
        """Engine callback (runs inside the tick)."""
        target = self.objects[leaf.object]
        if self.base is not None and _dist(self.base, target) > self.reach:
            return 0.0
        origins = self.ees or ([self.base] if self.base is not None else [])
        if not origins:
            return 0.5
        return 1.0 / (1.0 + min(_dist(o, target) for o in origins))


def _dist(a: Point, b: Point) -> float:
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


class TaskTreeNode:
    """Wires one Controller to its topics, services and executor."""

    def __init__(self) -> None:
        self.agent = rospy.get_param("~agent", "robot")
        self.kind = rospy.get_param("~kind", HUMAN if self.agent == HUMAN else ROBOT)
        if self.kind not in (ROBOT, HUMAN):
            raise ValueError("parameter ~kind must be robot or human, got %r" % (self.kind,))
        tree_path = rospy.get_param("~tree", "") or package_file("config", "tea_table.yaml")
        self.tree = load_agent_tree(tree_path, self.agent, rospy.get_param("~objects", ""))
        self.peers = list_param("~peers", [HUMAN] if self.kind == ROBOT else [ROBOT])
        params = engine_params()
        self.log = convert.LogOnce()
        self.inbox: "queue.SimpleQueue[Tuple[str, Any]]" = queue.SimpleQueue()
        self.senses: Optional[RobotSenses] = None
        executor = None
        if self.kind == ROBOT:
            self.senses = RobotSenses(self.tree, rospy.get_param("~frame", "table"),
                                      rospy.get_param("~base_frame", "base"),
                                      list_param("~ee_frames", ["left_gripper", "right_gripper"]),
                                      convert.number_param("~reach", 1.1),
                                      rospy.get_param("~object_poses", "/hrc/object_poses"), self.log)
            executor = ActionExecutor(rospy.get_param("~action", "pick_place"),
                                      lambda result: self.inbox.put(("result", result)))
        self.controller = Controller(self.tree, self.agent, self.kind, int(rospy.get_param("~index", 0)),
                                     self.senses.efficiency if self.senses else None, executor, params)
        self.status_pub = rospy.Publisher("/hrc/%s/tree_status" % self.agent, TreeStatus, queue_size=10)
        # Latched: a dialogue node that comes up (or connects) after a collision still gets its issue.
        self.issue_pub = rospy.Publisher("/hrc/issue", Issue, queue_size=10, latch=True)
        for peer in self.peers:
            rospy.Subscriber("/hrc/%s/tree_status" % peer, TreeStatus, self._enqueue("peer"), queue_size=20)
        rospy.Subscriber("/hrc/resolution", Resolution, self._enqueue("resolution"), queue_size=20)
        if self.kind == HUMAN:
            for obj in sorted(self.tree.objects):
                rospy.Subscriber("/hrc/objects/%s/status" % obj, ObjectStatus, self._enqueue("object"),
                                 queue_size=20)
        rospy.Service("~start", Trigger, self._service("start"))
        rospy.Service("~reset", Trigger, self._service("reset"))
        if executor is not None:
            timeout = convert.number_param("~server_timeout", 10.0, zero_ok=True)
            if not executor.wait_for_server(timeout):
                rospy.logwarn("%s: no %s action server after %.0f s; goals will wait for it",
                              self.agent, rospy.resolve_name(rospy.get_param("~action", "pick_place")), timeout)
        if rospy.get_param("~autostart", False):
            self.inbox.put(("start", None))
        rate = convert.number_param("~rate", 20.0)
        rospy.loginfo("%s (%s): %d nodes from %s, peers %s, %.0f Hz", self.agent, self.kind,
                      len(self.tree), tree_path, convert.names(self.peers), rate)
        # Start-up only: wait for the next multiple of the period, so that every agent's ticks fall
        # on the same instants of the shared (ROS or simulated) clock.
        self.period = 1.0 / rate
        self.deferred: List[Tuple[str, Any]] = []
        rospy.sleep(self.period - rospy.get_time() % self.period)
        self.timer = rospy.Timer(rospy.Duration(self.period), convert.timer_callback(self._tick))

    # ---------------------------------------------------------------- callbacks: enqueue only

    def _enqueue(self, what: str) -> Callable[[Any], None]:
        def callback(msg: Any) -> None:
            self.inbox.put((what, (msg, rospy.get_time())))
        return callback

    def _service(self, what: str) -> Callable[[Any], TriggerResponse]:
        def handle(_request: Any) -> TriggerResponse:
            self.inbox.put((what, None))
            return TriggerResponse(success=True, message="%s: %s on the next tick" % (self.agent, what))
        return handle

    # ---------------------------------------------------------------- the tick

    def _tick(self, _event: Any) -> None:
        # Every agent ticks on the same instants; a status is stamped with its tick's instant, and
        # a peer's status of this very instant waits for the next tick, so that agents ticking
        # together decide on the same information whichever of them runs first (as in the dry run).
        now = round(rospy.get_time() / self.period) * self.period
        self._drain(now)
        if self.senses is not None:
            self.senses.refresh()
        out = self.controller.tick(now)
        stamp = rospy.Time.from_sec(now)
        self.status_pub.publish(convert.tree_status_msg(out.status, stamp))
        for issue in out.issues:
            rospy.loginfo("%s: collision %s on %s with %s", self.agent, issue.id, issue.node, issue.agents[1])
            self.issue_pub.publish(convert.issue_msg(issue, stamp))
        for change in out.changes:
            if self.tree.node(change.node).is_leaf or change.node == self.tree.root.name:
                rospy.loginfo("%s: %s %s -> %s", self.agent, change.node, change.old, change.new)
        for command in out.commands:
            rospy.loginfo("%s: %s %s", self.agent, command.action, command.leaf)
        for conflict in out.conflicts:
            rospy.loginfo("%s: conflict on %s with %s, %s keeps it", self.agent, conflict.node,
                          conflict.agents[1], conflict.winner)
        for warning in out.warnings:
            self.log.warn(warning, "%s: %s" % (self.agent, warning))

    def _drain(self, now: float) -> None:
        c = self.controller
        items, self.deferred = self.deferred, []
        while True:
            try:
                items.append(self.inbox.get_nowait())
            except queue.Empty:
                break
        for what, item in items:
            if what == "peer":
                msg, received = item
                if abs(msg.header.stamp.to_sec() - now) < self.period / 2:
                    self.deferred.append((what, item))      # sent in this very tick: next tick
                    continue
                c.on_peer_status(convert.tree_status_from_msg(msg), received)
            elif what == "object":
                observation = convert.observation_from_msg(item[0])
                if observation is None:
                    self.log.warn("nan-" + item[0].object, "%s: ObjectStatus for %r with a non-finite "
                                  "chance or sim_score dropped" % (self.agent, item[0].object))
                else:
                    c.on_object_status(observation)
            elif what == "resolution":
                c.on_resolution(convert.resolution_from_msg(item[0]))
            elif what == "result":
                c.on_exec_result(item)
            elif what == "start":
                rospy.loginfo("%s: task started", self.agent)
                c.start()
            elif what == "reset":
                rospy.loginfo("%s: task reset", self.agent)
                c.reset()


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree task_tree [__name:=…] [_agent:=…] …"""
    return convert.run_node("task_tree", TaskTreeNode, argv)


if __name__ == "__main__":
    sys.exit(main())
