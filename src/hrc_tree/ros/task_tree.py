"""`task_tree` node: one agent's activation-spreading controller over ROS (docs/DESIGN.md §4, §5).

Callbacks only enqueue; one timer (ROS time, so `use_sim_time` works) drains the queue into the
engine, ticks it and publishes. Incoming messages are checked against what they claim
(hrc_tree.ros.checks) and dropped with one log line per cause.

Progress is never only in this node's memory: a leaf is DONE once its object rests at its goal
(~object_poses) or a peer says so, and a restarted robot tree rebuilds its state from the world,
its peers and the arm (`<action>/state`: it takes up the leaf the arm is working on) before it
starts anything. A silent peer is logged when it goes silent and when it comes back; a robot whose
perception of the person is silent (no object status for ~perception_timeout, or the person's
model silent) is careful: it starts no leaf, and holds an arm that has not grasped its object.

Parameters (all private): ~agent (robot), ~kind (robot | human; default human when ~agent is
human), ~index (agent index, robot-robot ties go to the lower; default 0), ~tree (task file,
either format; default the package's config/tea_table.yaml), ~objects (object poses for a UNR
tree), ~peers (other agents' names; list or comma-separated), ~rate (20 Hz), ~peer_timeout (1 s),
~autostart (false), engine tuning ~threshold ~falloff ~max_attempts ~yield_hold ~issue_timeout,
~object_poses (/hrc/object_poses), ~frame (table), ~goal_tolerance (0.03 m), ~settle (1 s: still
that long at its goal, an object rests there); robot only: ~action (pick_place), ~base_frame
(base), ~ee_frames ([left_gripper, right_gripper]), ~reach (1.1 m), ~server_timeout (10 s),
~person (the person whose perception it watches: human when a peer, else none),
~perception_timeout (1 s), ~perception_grace (2 s: still careful after perception is back),
~taken_distance (0.05 m: an object moved this far before the grasp was taken by someone else),
~issue_repeat (1 s: an open issue is published again, for a dialogue that restarted).
Global: /hrc/senders/{resolution,issue,object_status,object_poses}, /hrc/senders/tree_status/<peer>
(default [/<peer>_tree]), /hrc/stamp_window (10 s), /hrc/agents (checks).
"""

import math
import sys
import time
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import rosgraph
import rospy
import tf2_ros
from std_srvs.srv import Trigger, TriggerResponse

from hrc_tree.common import AgentKind
from hrc_tree.engine import Controller, EngineParams
from hrc_tree.liveness import Silence
from hrc_tree.msg import Issue, ObjectPoses, ObjectStatus, Resolution, TreeStatus
from hrc_tree.progress import GoalTolerance, GoalWatch
from hrc_tree.ros import checks, convert, names, plumbing
from hrc_tree.ros.executor import ActionExecutor
from hrc_tree.tree import Node, Tree

WORLD_TIMEOUT = 5.0      # s a starting robot waits for the object poses before it starts without them
ARM_TIMEOUT = 2.0        # s it waits for the arm's state and the server's goal statuses

Point = Tuple[float, float, float]


ENGINE_LIMITS = {"threshold": 1.0, "falloff": 1.0}      # an activation level, a share of it per tick


def engine_params() -> EngineParams:
    """EngineParams from the private parameters of the same names: finite numbers >= 0 (whole for
    max_attempts; at most 1 for the level threshold and the falloff)."""
    defaults = EngineParams()
    values = {}
    for name in EngineParams.__dataclass_fields__:
        value = rospy.get_param("~" + name, getattr(defaults, name))
        whole = isinstance(getattr(defaults, name), int)
        limit = ENGINE_LIMITS.get(name, math.inf)
        if (isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value <= limit
                or not math.isfinite(value) or (whole and value != int(value))):
            raise ValueError("parameter %s must be a %s >= 0%s, got %r" % (
                rospy.resolve_name("~" + name), "whole number" if whole else "finite number",
                " and <= %g" % limit if math.isfinite(limit) else "", value))
        values[name] = type(getattr(defaults, name))(value)
    return EngineParams(**values)


class RobotSenses:
    """The robot's efficiency: 1 / (1 + distance from its nearest end effector to the object),
    0 when the object is beyond `reach` of the base. Positions from tf and the object poses."""

    def __init__(self, tree: Tree, frame: str, base_frame: str, ee_frames: List[str], reach: float,
                 log: plumbing.LogOnce) -> None:
        self.tree = tree
        self.frame, self.base_frame, self.ee_frames, self.reach = frame, base_frame, ee_frames, reach
        self.log = log
        self.objects: Dict[str, Point] = {name: spec.start for name, spec in tree.objects.items()}
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.ees: List[Point] = []
        self.base: Optional[Point] = None

    def refresh(self) -> None:
        """Once per tick: the latest end-effector positions (never waits)."""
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
        target = self.objects[leaf.leaf_object]
        if self.base is not None and math.dist(self.base, target) > self.reach:
            return 0.0
        origins = self.ees or ([self.base] if self.base is not None else [])
        if not origins:
            return 0.5
        return 1.0 / (1.0 + min(math.dist(o, target) for o in origins))


class TaskTreeNode:
    """Wires one Controller to its topics, services and executor."""

    def __init__(self) -> None:
        self.agent = plumbing.agent_param("~agent", "robot")
        self.kind = plumbing.str_param("~kind", AgentKind.HUMAN if self.agent == AgentKind.HUMAN else AgentKind.ROBOT)
        if self.kind not in (AgentKind.ROBOT, AgentKind.HUMAN):
            raise ValueError("parameter ~kind must be robot or human, got %r" % (self.kind,))
        tree_path = plumbing.config_param("~tree", "tea_table.yaml")
        self.tree = plumbing.tree_param(self.agent)
        self.leaf_objects = {leaf.name: leaf.leaf_object for leaf in self.tree.leaves}
        self.peers = plumbing.agents_param("~peers", [AgentKind.HUMAN] if self.kind == AgentKind.ROBOT
                                           else [AgentKind.ROBOT])
        if self.agent in self.peers:
            raise ValueError("parameter %s names this agent itself (%s): its peers are the other agents"
                             % (rospy.resolve_name("~peers"), self.agent))
        # Every number before anything waits (the action server): a mistake is said at once.
        server_timeout = plumbing.number_param("~server_timeout", 10.0)
        perception_timeout = plumbing.number_param("~perception_timeout", 1.0)
        self.issue_repeat = plumbing.number_param("~issue_repeat", 1.0)
        self.perception_grace = plumbing.number_param("~perception_grace", 2.0, zero_ok=True)
        self.taken_distance = plumbing.number_param("~taken_distance", 0.05)
        self.start_wanted = plumbing.bool_param("~autostart", False)
        rate = plumbing.number_param("~rate", 20.0)
        index = plumbing.int_param("~index", 0, minimum=0)
        params = engine_params()
        self.log = plumbing.LogOnce()
        self.inbound = checks.Inbound(self.agent)
        self.senders = {kind: checks.senders(kind) for kind in checks.DEFAULT_SENDERS}
        self.peer_senders = checks.tree_status_senders(self.peers)
        self.stamp_window = checks.stamp_window()
        self.run_agents = checks.run_agents()
        self.book = checks.IssueBook(self.leaf_objects)
        self.inbox = plumbing.Inbox()
        self.frame = plumbing.str_param("~frame", "table")
        self.goals = GoalWatch({name: spec.goal for name, spec in self.tree.objects.items()},
                               GoalTolerance(distance=plumbing.number_param("~goal_tolerance", 0.03),
                                             settle=plumbing.number_param("~settle", 1.0, zero_ok=True)))
        self.person = ""
        self.senses: Optional[RobotSenses] = None
        self.executor: Optional[ActionExecutor] = None
        if self.kind == AgentKind.ROBOT:
            self.person = plumbing.agent_param("~person", AgentKind.HUMAN if AgentKind.HUMAN in self.peers else "",
                                               none_ok=True)
            self.senses = RobotSenses(self.tree, self.frame, plumbing.str_param("~base_frame", "base"),
                                      plumbing.list_param("~ee_frames", ["left_gripper", "right_gripper"]),
                                      plumbing.number_param("~reach", 1.1), self.log)
            self.executor = ActionExecutor(plumbing.str_param("~action", names.PICK_PLACE),
                                           lambda result: self.controller.on_exec_result(result), self.log)
        # issue ids "<agent>-<incarnation>-<n>": a restarted tree never reuses an id a dialogue has seen
        prefix = "%s-%04x" % (self.agent, int(time.time() * 10) % 0x10000)
        self.controller = Controller(self.tree, self.agent, self.kind, index,
                                     self.senses.efficiency if self.senses else None, self.executor, params,
                                     issue_prefix=prefix)
        self.status_pub = rospy.Publisher(names.tree_status(self.agent), TreeStatus, queue_size=10)
        # Latched: a dialogue node that comes up (or connects) after a collision still gets its issue.
        self.issue_pub = rospy.Publisher(names.ISSUE, Issue, queue_size=10, latch=True)
        for peer in self.peers:
            rospy.Subscriber(names.tree_status(peer), TreeStatus, self._enqueue("peer", peer), queue_size=20)
        rospy.Subscriber(names.RESOLUTION, Resolution, self._enqueue("resolution"), queue_size=20)
        self.poses_topic = rospy.resolve_name(plumbing.str_param("~object_poses", names.OBJECT_POSES))
        rospy.Subscriber(self.poses_topic, ObjectPoses, self._enqueue("poses"), queue_size=10)
        if self.kind == AgentKind.HUMAN or self.person:
            for obj in sorted(self.tree.objects):
                rospy.Subscriber(names.object_status(obj), ObjectStatus, self._enqueue("object", obj),
                                 queue_size=20)
        if self.kind == AgentKind.HUMAN:
            rospy.Subscriber(names.ISSUE, Issue, self._enqueue("issue"), queue_size=20)
        rospy.Service("~start", Trigger, self._service("start"))
        rospy.Service("~reset", Trigger, self._service("reset"))
        self.arm_states = False                   # the arm publishes <action>/state (the restart contract)
        if self.executor is not None:
            if not self.executor.wait_for_server(server_timeout):
                if rospy.is_shutdown():
                    return
                rospy.logwarn("%s: no %s action server after %.0f s; goals will wait for it",
                              self.agent, self.executor.action, server_timeout)
            self.arm_states = self._published(self.executor.action + "/state")
        self.silence = Silence(params.peer_timeout, self.peers, start=rospy.get_time())
        self.perception = Silence(perception_timeout,
                                  ["perception"] if self.person else [], start=rospy.get_time())
        self.careful_until = 0.0
        self.picking: Optional[Tuple[str, Sequence[float]]] = None   # the goal's leaf, its object where it was
        self.issue_sent = 0.0
        self.paused: Optional[bool] = None
        self.started_at = rospy.get_time()
        self.running = False
        rospy.loginfo("%s (%s): %d nodes from %s, peers %s, %.0f Hz", self.agent, self.kind,
                      len(self.tree), tree_path, plumbing.listing(self.peers), rate)
        # Start-up only: wait for the next multiple of the period, so that every agent's ticks fall
        # on the same instants of the shared (ROS or simulated) clock.
        self.period = 1.0 / rate
        self.deferred: List[Tuple[str, Any]] = []
        rospy.sleep(self.period - rospy.get_time() % self.period)
        self.timer = rospy.Timer(rospy.Duration(self.period), plumbing.timer_callback(self._tick))

    def _published(self, topic: str) -> bool:
        """Start-up only: whether the master lists a publisher of `topic`."""
        try:
            return any(name == topic for name, _ in rosgraph.Master(rospy.get_name()).getPublishedTopics(""))
        except (rosgraph.MasterError, OSError):
            return False

    # ---------------------------------------------------------------- callbacks: enqueue only

    def _enqueue(self, what: str, about: str = "") -> Callable[[Any], None]:
        def callback(msg: Any) -> None:
            self.inbox.put((what, (msg, rospy.get_time(), about)))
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
        c = self.controller
        if self.executor is not None:
            self.executor.poll(now)
        self._drain(now)
        if self.senses is not None:
            self.senses.refresh()
        c.on_world(self.goals.at_goal | self.goals.lifted, self.goals.resting)
        self._watch(now)
        self._check_taken()
        if self.start_wanted and not self.running and self._ready(now):
            self._start(now)
        out = c.tick(now)
        stamp = rospy.Time.from_sec(now)
        self.status_pub.publish(convert.tree_status_msg(out.status, stamp))
        for issue in out.issues:
            rospy.loginfo("%s: collision %s on %s with %s", self.agent, issue.id, issue.node, issue.agents[1])
            self.book.add(issue.id, issue.node, issue.agents)
            self.issue_pub.publish(convert.issue_msg(issue, stamp))
            self.issue_sent = now
        open_issue = c.open_issue
        if open_issue is not None and open_issue.id and not out.issues and now - self.issue_sent >= self.issue_repeat:
            self.issue_pub.publish(convert.issue_msg(open_issue, stamp))   # still open (for a restarted dialogue)
            self.issue_sent = now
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

    def _watch(self, now: float) -> None:
        """Silent peers and perception: one line each way; a robot is careful while its view of the
        person is silent, and starts nothing while its arm's server is gone or busy elsewhere."""
        for name, back, seconds, first in self.silence.check(now):
            if first:
                rospy.loginfo("%s: %s from peer %s%s", self.agent, "first status" if back else "no status",
                              name, " after %.1f s" % seconds if back else " yet")
            elif back:
                rospy.loginfo("%s: peer %s is back after %.1f s of silence", self.agent, name, seconds)
                if name == self.person:
                    self.careful_until = now + self.perception_grace
            else:
                rospy.logwarn("%s: peer %s silent for %.1f s: its claims lapse, its DONE flags stay, an open "
                              "issue stays open", self.agent, name, seconds)
        for _, back, seconds, first in self.perception.check(now):
            if back:
                grace = 0.0 if first else self.perception_grace   # a gap may have hidden a reach
                rospy.loginfo("%s: perception %s after %.1f s%s", self.agent, "up" if first else "back", seconds,
                              " (careful for %.1f s more)" % grace if grace else "")
                self.careful_until = now + grace
            else:
                (rospy.loginfo if first else rospy.logwarn)(
                    "%s: perception silent for %.1f s (no object status%s): careful: starting no leaf the "
                    "person could be reaching for, holding an arm that has not grasped its object",
                    self.agent, seconds, " yet" if first else "")
        if self.executor is None:
            return
        careful = bool(self.person) and (now < self.careful_until or any(
            name not in watch.ever or watch.is_silent(name, now)
            for watch, name in ((self.silence, self.person), (self.perception, "perception"))))
        self.executor.set_careful(careful)
        paused = careful or self.executor.busy_elsewhere or not self.executor.server_live(now)
        if paused != self.paused:
            self.paused = paused
            self.controller.set_paused(paused)

    def _check_taken(self) -> None:
        """An object that moves before the arm has grasped it is in someone else's hands: the goal
        is given up (a leaf is never started on an object in a hand: GoalWatch.lifted)."""
        executor = self.executor
        if executor is None or not executor.leaf:
            self.picking = None
            return
        where = self.goals.positions.get(executor.object)
        if where is None:
            return
        if self.picking is None or self.picking[0] != executor.leaf:
            self.picking = (executor.leaf, where)
        elif not executor.grasped() and math.dist(where, self.picking[1]) > self.taken_distance:
            rospy.logwarn("%s: the %s moved %.2f m before the arm grasped it: someone else has it; giving up %s",
                          self.agent, executor.object, math.dist(where, self.picking[1]), executor.leaf)
            self.picking = None
            executor.give_up("the %s was taken" % executor.object)

    def _ready(self, now: float) -> bool:
        """A robot starts once it knows the world (the object poses), the arm (its state, the server's
        goals) and, when the world shows a run under way (a restart), its peers."""
        if self.executor is None:
            return True
        waited = now - self.started_at
        if not self.goals.seen and waited < WORLD_TIMEOUT:
            return False
        executor = self.executor
        if waited < ARM_TIMEOUT and (executor.status_at is None or (self.arm_states and executor.arm is None)):
            return False
        under_way = bool(self.goals.at_goal) or executor.busy_elsewhere or bool(executor.arm and executor.arm.object)
        unheard = [p for p in self.peers if p not in self.silence.ever]
        return not (under_way and unheard and waited < self.silence.timeout)

    def _start(self, now: float) -> None:
        """Start the task, taking up what the arm is doing (a restarted tree)."""
        self.running = True
        c = self.controller
        if not self.goals.seen:
            rospy.logwarn("%s: no object poses on %s: starting without the world's view", self.agent, self.poses_topic)
        arm = self.executor.arm if self.executor is not None else None
        what = "idle"
        if arm is not None and arm.object:
            leaf = next((n.name for n in self.tree.leaves if n.object == arm.object), None)
            if leaf is not None and arm.object not in self.goals.resting:
                c.adopt(leaf, held=arm.held, peer=self.person)
                if arm.held:
                    self.book.inherit(self.agent + "-", leaf)
                what = "on %s (%s%s): continuing it%s" % (arm.object, arm.phase, ", grasped" if arm.grasped else "",
                                                          ", held for an earlier question" if arm.held else "")
            else:
                what = "finishing with %s" % arm.object
        elif self.executor is not None and self.executor.busy_elsewhere:
            what = "busy with another client's goal: waiting for it"
        at_goal = sorted(self.goals.at_goal)
        rospy.loginfo("%s: task started; the world shows %s%s", self.agent,
                      "%s at the goal" % ", ".join(at_goal) if at_goal else "nothing at its goal yet",
                      "; the arm is " + what if self.executor is not None else "")
        c.start()

    def _drain(self, now: float) -> None:
        c = self.controller
        items, self.deferred = self.deferred + self.inbox.take(), []
        for what, item in items:
            if what == "peer":
                msg, received, peer = item
                if not self.inbound.tree_status(peer, msg, self.peer_senders[peer], now, self.stamp_window):
                    continue
                if abs(msg.header.stamp.to_sec() - now) < self.period / 2:
                    self.deferred.append((what, item))      # sent in this very tick: next tick
                    continue
                status = convert.tree_status_from_msg(msg)
                cause, problem = c.peer_status_problem(status)
                if cause:                   # (not a sign of the peer's life either)
                    self.inbound.drop(names.tree_status(peer), msg, cause, problem)
                    continue
                self.silence.heard(peer, received)
                c.on_peer_status(status, received)
            elif what == "object":
                self._object_status(*item)
            elif what == "resolution":
                self._resolution(item[0])
            elif what == "issue":
                self._issue(item[0])
            elif what == "poses":
                self._poses(item[0], item[1])
            elif what == "start":
                rospy.loginfo("%s: start requested", self.agent)
                self.start_wanted = True
            elif what == "reset":
                rospy.loginfo("%s: task reset", self.agent)
                c.reset()
                self.running = self.start_wanted = False
                self.paused = None

    def _object_status(self, msg: ObjectStatus, received: float, obj: str) -> None:
        topic = names.object_status(obj)
        if not self.inbound.allowed(topic, msg, self.senders["object_status"]):
            return
        cause, reason = checks.object_status_problem(msg, obj)
        if cause:
            self.inbound.drop(topic, msg, cause, reason)
            return
        if self.person:
            self.perception.heard("perception", received)
        if self.kind == AgentKind.HUMAN:
            observation = convert.observation_from_msg(msg)     # not None: object_status_problem checked the numbers
            if observation is not None:
                self.controller.on_object_status(observation)

    def _resolution(self, msg: Resolution) -> None:
        if not self.inbound.allowed(names.RESOLUTION, msg, self.senders["resolution"]):
            return
        cause, reason = self.book.problem(msg, own_prefix=self.controller.issue_prefix + "-")
        if cause:
            self.inbound.drop(names.RESOLUTION, msg, cause, reason)
            return
        self.controller.on_resolution(convert.resolution_from_msg(msg))

    def _issue(self, msg: Issue) -> None:
        """Human model: the issues naming this agent, to check the answers to them."""
        if not self.inbound.allowed(names.ISSUE, msg, self.senders["issue"]):
            return
        cause, reason = checks.issue_problem(msg, self.tree, self.run_agents)
        if cause:
            self.inbound.drop(names.ISSUE, msg, cause, reason)
        elif self.agent in msg.agents:
            self.book.add(msg.id, msg.node, msg.agents)

    def _poses(self, msg: ObjectPoses, received: float) -> None:
        if not self.inbound.poses(self.poses_topic, msg, self.senders["object_poses"], self.frame):
            return
        positions = {name: (pose.position.x, pose.position.y, pose.position.z)
                     for name, pose in zip(msg.names, msg.poses) if name in self.tree.objects}
        positions = {name: p for name, p in positions.items() if all(math.isfinite(v) for v in p)}
        self.goals.update(positions, received)
        if self.senses is not None:
            self.senses.objects.update(positions)


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree task_tree [__name:=…] [_agent:=…] …"""
    return plumbing.run_node("task_tree", TaskTreeNode, argv)


if __name__ == "__main__":
    sys.exit(main())
