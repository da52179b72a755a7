#!/usr/bin/env python3
"""rostest checks of whole scenarios, from the topics only (hrc_tree/TreeStatus, Issue, Resolution).

~case picks the check: `paper` (the paper's run: allocation, answers, order, all DONE),
`peer_lost` (the person and their model vanish with a question open: the robot holds, takes
nothing, says so once), `two_robots` (an AND of four leaves, two robot trees, no human: each leaf
done once, ties to the lower index), `bad_input` (junk on the trees' topics first, then the
paper's run as usual), `forged` (bad_input while forgers publish at 50 Hz: test/ros/forger.py;
each drop logged once); in simulation
(tea_table_sim.launch): `sim_paper` (the paper's run, the cup and the teapot ACTIVE first, every
object at its goal, the robot's nodes read no ground truth), `sim_random` (a random person: done,
each leaf by one agent, every object at its goal), `sim_alone` (no person: the robot does all).
~agents lists the trees to watch; ~timeout bounds the wait for every root to be DONE.
"""

import sys
import time
import unittest
from typing import Dict, List, Tuple

import rosnode
import rospy
import rostest
from std_srvs.srv import Trigger

import rosgraph
from hrc_tree import dialogue
from hrc_tree.msg import Issue, NodeStatus, ObjectPoses, ObjectStatus, Resolution, TreeStatus
from hrc_tree.ros import checks
from rosgraph_msgs.msg import Log
from hrc_tree.files import config_file
from hrc_tree.task_file import load_tree

Transition = Tuple[float, str, str, str]   # time, node, old state, new state


def wait_connected(subscriber: rospy.Subscriber, timeout: float = 10.0) -> None:
    """Wait until `subscriber` is connected to every other node the master lists as publishing its
    topic: a line published before the connection is lost to it (under load, more than half a second
    after subscribing)."""
    master = rosgraph.Master(rospy.get_name())
    deadline = rospy.get_time() + timeout
    while not rospy.is_shutdown() and rospy.get_time() < deadline:
        publishers, _, _ = master.getSystemState()
        others = [n for topic, nodes in publishers if topic == subscriber.resolved_name
                  for n in nodes if n != rospy.get_name()]
        if subscriber.get_num_connections() >= len(others):
            return
        rospy.sleep(0.05)
    raise AssertionError("%s: not connected to every publisher within %.0f s" % (subscriber.resolved_name, timeout))


class Recorder:
    """Every state change of every node of the watched trees, and every issue and answer."""

    def __init__(self, agents: List[str]) -> None:
        self.agents = agents
        self.states: Dict[str, Dict[str, str]] = {a: {} for a in agents}
        self.kinds: Dict[str, Dict[str, str]] = {a: {} for a in agents}
        self.changes: Dict[str, List[Transition]] = {a: [] for a in agents}
        self.root: Dict[str, str] = {}
        self.issues: List[Issue] = []
        self.resolutions: List[Resolution] = []
        self.trees = checks.tree_status_senders(agents)      # the trees' own statuses, not junk or forgeries
        self.status_subs = {agent: self._subscribe_status(agent) for agent in agents}
        rospy.Subscriber("/hrc/issue", Issue, self._issue, queue_size=200)
        self.answerers = rospy.get_param("~answerers", rospy.get_param("/hrc/senders/resolution", "/dialogue"))
        self.answerers = [self.answerers] if isinstance(self.answerers, str) else self.answerers
        self.issuers = rospy.get_param("~issuers", rospy.get_param("/hrc/senders/issue", "/robot_tree"))
        self.issuers = [self.issuers] if isinstance(self.issuers, str) else self.issuers
        self.forged: List[Resolution] = []              # answers from anyone else
        rospy.Subscriber("/hrc/resolution", Resolution, self._resolution, queue_size=200)
        self.poses: Dict[str, Tuple[float, float, float]] = {}
        rospy.Subscriber("/hrc/object_poses", ObjectPoses, self._poses, queue_size=5)

    def _subscribe_status(self, agent: str) -> rospy.Subscriber:
        return rospy.Subscriber("/hrc/%s/tree_status" % agent, TreeStatus, self._status, queue_size=50)

    def reconnect(self) -> None:
        """Subscribe again to a tree's status topic that this node is not connected to while the
        master lists its tree as publishing it: rospy does not retry a connection whose first request
        to the publisher failed, which happens under load (a tree's status is published again each
        tick, so its states come back)."""
        master = rosgraph.Master(rospy.get_name())
        publishers = {topic: [n for n in nodes if n != rospy.get_name()]
                      for topic, nodes in master.getSystemState()[0]}
        for agent, sub in list(self.status_subs.items()):
            if sub.get_num_connections() < len(publishers.get(sub.resolved_name, [])):
                rospy.logwarn("scenario check: not connected to %s: subscribing again", sub.resolved_name)
                sub.unregister()
                self.status_subs[agent] = self._subscribe_status(agent)

    def _issue(self, msg: Issue) -> None:
        if msg._connection_header["callerid"] not in self.issuers:
            return
        if all(i.id != msg.id for i in self.issues):      # an open issue is published again each second
            self.issues.append(msg)

    def _resolution(self, msg: Resolution) -> None:
        if msg._connection_header["callerid"] in self.answerers:
            self.resolutions.append(msg)
        else:
            self.forged.append(msg)

    def _poses(self, msg: ObjectPoses) -> None:
        for name, pose in zip(msg.names, msg.poses):
            self.poses[name] = (pose.position.x, pose.position.y, pose.position.z)

    def _status(self, msg: TreeStatus) -> None:
        t = msg.header.stamp.to_sec()
        sender = msg._connection_header.get("callerid")
        if sender == rospy.get_name() or sender not in self.trees.get(msg.agent, ()):
            return                      # the bad_input case's own junk, a forger's
        seen = self.states[msg.agent]
        if msg.nodes:
            self.root[msg.agent] = msg.nodes[0].name
        for node in msg.nodes:
            self.kinds[msg.agent][node.name] = node.kind
            old = seen.get(node.name, "INACTIVE")
            if old != node.state:
                self.changes[msg.agent].append((t, node.name, old, node.state))
            seen[node.name] = node.state

    def finished(self, agents: List[str]) -> bool:
        """Is the root DONE in every tree of `agents`?"""
        return all(self.root.get(a) and self.states[a].get(self.root[a]) == "DONE" for a in agents)

    def did(self, agent: str) -> List[str]:
        """Leaves that went WORKING -> DONE in this agent's tree: the ones it executed."""
        return [n for t, n, old, new in self.changes[agent]
                if old == "WORKING" and new == "DONE" and self.kinds[agent][n] == "LEAF"]

    def first(self, agent: str, node: str, state: str) -> float:
        """When `node` first reached `state` in this agent's tree (inf if never)."""
        return min([t for t, n, old, new in self.changes[agent] if n == node and new == state] or [float("inf")])


class ScenarioCheck(unittest.TestCase):
    """One rostest case; see the module docstring."""

    def setUp(self) -> None:
        self.agents = rospy.get_param("~agents", ["robot", "human"])
        self.rec = Recorder(self.agents)
        self.timeout = float(rospy.get_param("~timeout", 90.0))

    def wait_done(self, agents: List[str]) -> None:
        deadline = rospy.get_time() + self.timeout
        checked = time.monotonic()
        while not rospy.is_shutdown() and not self.rec.finished(agents) and rospy.get_time() < deadline:
            rospy.sleep(0.1)                                   # a test's wait, not a control path
            if time.monotonic() - checked > 5.0:
                self.rec.reconnect()
                checked = time.monotonic()
        self.assertTrue(self.rec.finished(agents), "roots not DONE within %.0f s: %r" % (
            self.timeout, {a: self.rec.states[a] for a in agents}))
        rospy.sleep(0.3)

    def test_case(self) -> None:
        getattr(self, "check_" + rospy.get_param("~case", "paper"))()

    def check_paper(self) -> None:
        rec = self.rec
        self.wait_done(["robot", "human"])
        self.assertEqual(sorted(rec.did("robot")), ["burger", "cup"])
        self.assertEqual(sorted(rec.did("human")), ["apple", "teapot"])
        self.assertEqual([(i.node, i.agents) for i in rec.issues], [("cup", ["robot", "human"]),
                                                                    ("apple", ["robot", "human"])])
        asked = {i.id for i in rec.issues}
        answers = dialogue.load_config(dialogue.default_config_path()).answers   # heard "yes", "uh no", ...
        self.assertEqual([(r.node, dialogue.classify(r.heard, answers), r.winner) for r in rec.resolutions
                          if r.issue_id in asked], [("cup", "yes", "robot"), ("apple", "no", "human")],
                         [r.heard for r in rec.resolutions])
        for agent in ("robot", "human"):
            drinks_done = max(rec.first(agent, "cup", "DONE"), rec.first(agent, "teapot", "DONE"))
            for food in ("apple", "burger"):
                self.assertGreaterEqual(rec.first(agent, food, "ACTIVE"), drinks_done,
                                        "%s's %s ACTIVE before cup and teapot were DONE" % (agent, food))
            # (the checker may connect after the first ticks: the cup may be seen first as WORKING)
            cup_on = min(rec.first(agent, "cup", "ACTIVE"), rec.first(agent, "cup", "WORKING"))
            self.assertLess(cup_on, rec.first(agent, "apple", "ACTIVE"))
            self.assertTrue(all(state == "DONE" for state in rec.states[agent].values()), rec.states[agent])
        # after the "no": the robot's apple goes back to ACTIVE and it works on the burger
        back = [t for t, n, old, new in rec.changes["robot"] if n == "apple" and old == "WORKING" and new == "ACTIVE"]
        self.assertTrue(back and rec.first("robot", "burger", "WORKING") >= back[0])

    def check_sim_paper(self) -> None:
        """The paper's run (check_paper: the cup and the teapot ACTIVE first, the food only after both
        are DONE, ...), and in the simulated world: every object at its goal, no ground truth read,
        and no node logged an error (a correct run has none to show the user)."""
        errors: List[Tuple[str, str]] = []
        rospy.Subscriber("/rosout", Log, lambda m: errors.append((m.name, m.msg)) if m.level >= Log.ERROR else None,
                         queue_size=1000)
        self.check_paper()
        self.check_objects_at_goals()
        self.check_no_ground_truth()
        self.check_baxter_api_only()
        self.assertEqual(errors, [], "errors logged in a correct run")

    def check_sim_random(self) -> None:
        rec = self.rec
        self.wait_done(["robot", "human"])
        robot, human = rec.did("robot"), rec.did("human")
        self.assertEqual(set(robot) & set(human), set(), "handled by both: robot %r, human %r" % (robot, human))
        self.assertEqual(sorted(robot + human), sorted(n for n, k in rec.kinds["robot"].items() if k == "LEAF"))
        self.check_objects_at_goals()
        self.check_no_ground_truth()

    def check_sim_alone(self) -> None:
        self.wait_done(["robot"])
        self.assertEqual(sorted(self.rec.did("robot")), ["apple", "burger", "cup", "teapot"])
        self.check_objects_at_goals()

    def check_objects_at_goals(self) -> None:
        """Every object of the task rests within 3 cm of its goal (/hrc/object_poses, from the simulator)."""
        rospy.sleep(0.5)
        tree = load_tree(config_file("tea_table.yaml"))
        for name, spec in tree.objects.items():
            self.assertIn(name, self.rec.poses)
            x, y, z = self.rec.poses[name]
            off = ((x - spec.goal[0]) ** 2 + (y - spec.goal[1]) ** 2) ** 0.5
            self.assertLess(off, 0.03, "%s rests %.3f m from its goal at (%.2f, %.2f)" % (name, off, x, y))
            self.assertLess(abs(z - spec.goal[2]), 0.02, "%s is not on the table (z %.3f)" % (name, z))

    def check_no_ground_truth(self) -> None:
        """The robot's nodes subscribe no /sim/human/* topic: they see the person through the camera."""
        _, subscribers, _ = rosgraph.Master("/scenario_check").getSystemState()
        robot_side = {"/robot_tree", "/human_tree", "/intention", "/dialogue", "/pick_place"}
        for topic, nodes in subscribers:
            if topic.startswith("/sim/human/"):
                self.assertFalse(robot_side & set(nodes), "%s reads %s" % (robot_side & set(nodes), topic))
        intention = {topic for topic, nodes in subscribers if "/intention" in nodes}
        self.assertIn("/camera/rgb/image_color", intention)

    def check_baxter_api_only(self) -> None:
        """The arm (pick_place) and the robot's tree connect to nothing of the simulator's but
        Baxter's own API, /hrc/*, tf and /clock: the same nodes run on a real Baxter."""
        publishers, subscribers, services = rosgraph.Master("/scenario_check").getSystemState()
        allowed = ("/robot/", "/ExternalTools/", "/hrc/", "/pick_place/", "/robot_tree/", "/tf", "/tf_static",
                   "/clock", "/rosout")
        for node in ("/pick_place", "/robot_tree"):
            used = {topic for topic, nodes in publishers + subscribers if node in nodes}
            self.assertTrue(used, "%s has no topics" % node)
            other = sorted(t for t in used if not t.startswith(allowed))
            self.assertEqual(other, [], "%s uses %s" % (node, other))
            served = sorted(s for s, nodes in services if node in nodes and not s.startswith(node + "/")
                            and not s.startswith(("/pick_place/", "/robot_tree/")))
            self.assertEqual(served, [], "%s serves %s" % (node, served))
        arm = {topic for topic, nodes in publishers if "/pick_place" in nodes}
        self.assertIn("/robot/limb/left/joint_command", arm)
        self.assertIn("/robot/end_effector/right_gripper/command", arm)

    def start_together(self, services: List[str]) -> None:
        """Start several trees in the same tick: call their ~start services just after a tick
        (the trees tick on multiples of 50 ms of the shared clock)."""
        while not all(self.rec.root.get(a) for a in self.agents):
            rospy.sleep(0.05)
        proxies = [rospy.ServiceProxy(name, Trigger) for name in services]
        for proxy in proxies:
            proxy.wait_for_service(timeout=10.0)
        while not 0.005 < rospy.get_time() % 0.05 < 0.015:
            pass
        for proxy in proxies:
            proxy()

    def check_bad_input(self) -> None:
        """Malformed and foreign messages on the trees' topics, then the paper's run as usual."""
        peer = rospy.Publisher("/hrc/human/tree_status", TreeStatus, queue_size=10)
        robot_peer = rospy.Publisher("/hrc/robot/tree_status", TreeStatus, queue_size=10)
        cup = rospy.Publisher("/hrc/objects/cup/status", ObjectStatus, queue_size=10)
        answer = rospy.Publisher("/hrc/resolution", Resolution, queue_size=10)
        nan = float("nan")
        tea = ("tea_table", "drinks", "cup", "teapot", "food", "apple", "burger")
        good = [NodeStatus(name=n, state="ACTIVE") for n in tea]
        junk = [
            (peer, TreeStatus(agent="human", kind="human", nodes=[NodeStatus(name="kettle", state="WORKING")])),
            (peer, TreeStatus(agent="human", kind="human", nodes=[NodeStatus(name=n, state="BOGUS") for n in
                                                                  ("tea_table", "drinks", "cup", "teapot", "food",
                                                                   "apple", "burger")])),
            (robot_peer, TreeStatus(agent="robot", kind="robot", nodes=[
                NodeStatus(name=n, state="ACTIVE", activation_potential=nan) for n in
                ("tea_table", "drinks", "cup", "teapot", "food", "apple", "burger")])),
            (peer, TreeStatus(agent="robot", kind="robot", nodes=good)),
            (peer, TreeStatus(agent="human", kind="human", nodes=good)),      # stamped an hour ahead below
            (cup, ObjectStatus(object="cup", chance=nan, sim_score=nan)),
            (answer, Resolution(issue_id="nobody-7", node="kettle", winner="robot")),
        ]
        end = rospy.get_time() + 2.0
        while rospy.get_time() < end:
            for k, (pub, msg) in enumerate(junk):
                if isinstance(msg, TreeStatus):          # stamped as the trees stamp, so the content is checked
                    msg.header.stamp = rospy.Time.now() + rospy.Duration(3600.0 if k == 4 else 0.0)
                pub.publish(msg)
            rospy.sleep(0.05)
        self.check_paper()

    def check_forged(self) -> None:
        """Junk, then the paper's run under forgeries at 50 Hz: the run is the paper's, and each
        node logs each cause of a drop once (with the topic, the sender and the reason)."""
        logs: List[Tuple[str, str]] = []
        me = rospy.get_name()
        wait_connected(rospy.Subscriber("/rosout", Log, lambda m: logs.append((m.name, m.msg)), queue_size=1000))
        rospy.set_param("/fault/forge", True)
        self.check_bad_input()
        self.assertGreater(len(self.rec.forged), 100, "the forgers did not run")
        drops = [(name, text) for name, text in logs if ": dropped /hrc/" in text]
        repeated = sorted({d for d in drops if drops.count(d) > 1})
        self.assertEqual(repeated, [], "logged more than once")
        for node, what in (("/robot_tree", "/hrc/resolution from /forger:"),
                           # an answer to an issue never raised: robot-ffff-<k> or nobody-7, whichever came
                           # first (one cause, logged once; a subscriber's queue may drop the first in a burst)
                           ("/robot_tree", "/hrc/resolution from /forger_allowed: issue '"),
                           ("/robot_tree", "winner 'nobody'"),
                           ("/robot_tree", "object 'spoon' is not the object of"),
                           ("/human_tree", "/hrc/objects/cup/status from /forger_allowed: it names 'teapot'"),
                           ("/human_tree", "/hrc/issue from /forger_allowed: node 'spoon'"),
                           ("/dialogue", "/hrc/issue from /forger:"),
                           ("/dialogue", "/hrc/audio from /forger:"),
                           ("/dialogue", "agent 'bob' is not in this run"),
                           ("/robot_tree", "/hrc/object_poses from /forger:"),
                           ("/robot_tree", "/hrc/object_poses from /forger_allowed: poses in frame"),
                           ("/robot_tree", "/hrc/human/tree_status from %s: it says it is agent 'robot'" % me),
                           ("/robot_tree", "/hrc/human/tree_status from %s: stamped" % me),
                           ("/run_report", "/hrc/human/tree_status from %s: it says it is agent 'robot'" % me),
                           ("/run_report", "/hrc/human/tree_status from %s: stamped" % me),
                           ("/run_report", "/hrc/human/tree_status from %s: state 'BOGUS'" % me),
                           ("/robot_tree", "/hrc/human/tree_status from /forger: only /human_tree"),
                           ("/run_report", "/hrc/human/tree_status from /forger: only /human_tree"),
                           ("/run_report", "/hrc/resolution from /forger:"),
                           ("/tree_view", "/hrc/human/tree_status from /forger: only /human_tree"),
                           ("/tree_view", "/hrc/resolution from /forger: only /dialogue"),
                           ("/tree_view", "/hrc/issue from /forger: only /robot_tree")):
            self.assertTrue(any(name == node and what in text for name, text in drops),
                            "%s logged no drop of %r: %r (of %d lines from %s)" % (
                                node, what, [t for n, t in drops if n == node], len(logs),
                                sorted({n for n, _ in logs})))
        self.assertLess(len(drops), 100, drops)         # the forgers' ~75 distinct causes, each once

    def check_peer_lost(self) -> None:
        """The person and the human model vanish while the robot's question is open: the robot
        keeps its arm held, starts nothing, and logs the silent peer and perception once each."""
        logs: List[str] = []
        rospy.Subscriber("/rosout", Log, lambda m: logs.append(m.msg) if m.name == "/robot_tree" else None,
                         queue_size=200)
        deadline = rospy.get_time() + 30.0
        while not self.rec.issues and rospy.get_time() < deadline:
            rospy.sleep(0.05)
        self.assertTrue(self.rec.issues, "no collision on the cup")
        rosnode.kill_nodes(rospy.get_param("~kill"))
        killed = rospy.get_time()
        rospy.sleep(float(rospy.get_param("~watch", 8.0)))
        robot = [(t, n, old, new) for t, n, old, new in self.rec.changes["robot"] if t > killed]
        self.assertEqual(robot, [], "the robot acted on a silent peer: %r" % robot)
        self.assertEqual(self.rec.states["robot"]["cup"], "WORKING")
        silent = [m for m in logs if "peer human silent" in m]
        careful = [m for m in logs if "perception silent" in m]
        self.assertEqual((len(silent), len(careful)), (1, 1), logs)

    def check_two_robots(self) -> None:
        rec = self.rec
        self.start_together(rospy.get_param("~start"))
        self.wait_done(self.agents)
        done = [leaf for agent in self.agents for leaf in rec.did(agent)]
        leaves = sorted(n for n, k in rec.kinds[self.agents[0]].items() if k == "LEAF")
        self.assertEqual(sorted(done), leaves, "each leaf done exactly once")
        first, second = self.agents
        claim = {a: min((t, n) for t, n, old, new in rec.changes[a] if new == "WORKING" and rec.kinds[a][n] == "LEAF")
                 for a in self.agents}
        # started in the same tick with arms at the same place, both claim the same leaf at once
        same_tick = abs(claim[first][0] - claim[second][0]) < 0.025 and claim[first][1] == claim[second][1]
        self.assertTrue(same_tick, "no simultaneous claim: %r" % claim)
        leaf = claim[first][1]
        self.assertIn(leaf, rec.did(first), "the tie must go to the lower index (%s)" % first)
        self.assertTrue([t for t, n, old, new in rec.changes[second] if n == leaf and old == "WORKING"
                         and new == "ACTIVE"], "%s never gave %s up" % (second, leaf))


if __name__ == "__main__":
    rospy.init_node("scenario_check")
    rostest.rosrun("hrc_tree", "scenario_check", ScenarioCheck, sys.argv)
