#!/usr/bin/env python3
"""rostest checks of the fault families (README "Faults"): nodes killed (SIGKILL) at the worst
moments and respawned by roslaunch, the camera's frames stopped, a link cut. Whatever happened,
every run must:
- finish: every watched root DONE within ~timeout;
- place every object exactly once at its goal: the arm's placements (/hrc/object_poses arrivals
  at the goal; the fake world shows only those) plus the person's ("place X" on /sim/human/action,
  in the fake graph) or, in simulation (~world sim), each object arriving at its goal once and
  staying there;
- let nobody but the person answer: every answer on /hrc/resolution comes from an allowed sender
  with words the person said (on /hrc/dialogue, or in the log file of ~person_node, default
  /human_script: a link cut can lose the line; or none, after silence, yielding to the person), and the robot's
  leaf stays WORKING, its arm held, from an issue until its answer;
- take no object from the person's reach: when the arm closes on an object, the person is not
  reaching for or grasping it.

~placed ({arm: [...], person: [...]}): who placed what, in the fake world; ~expect_logs: lines
"<node> <text>" some log line of that node must contain: a /rosout message, or a line of the node's
own log file in this run's log directory. (A respawned node logs its first lines on /rosout before
this test has connected to its new publisher, and rospy's publisher latches only the last one;
roslaunch appends a respawned node's lines to the same file.)

~faults lists the faults, each `<trigger> <action>`: triggers `question:<object>` (the dialogue has
asked about it; `any`: about anything), `carry:<object>` (the arm carries it: pick_place feedback while
the robot's leaf is WORKING), `reach:<object>` (the person starts reaching for it); actions `kill:<node>` (SIGKILL; the
launch respawns it), `camera_off:<seconds>` (sets /fault/camera_off for the camera gate) or
`link_off:<interface>:<seconds>` (this host's link down, then up again: test_multi_machine).
Each fault fires once, when its moment comes.
"""

import glob
import os
import re
import signal
import subprocess
import sys
import threading
import unittest
import xmlrpc.client
from typing import Dict, List, Tuple

import rosgraph
import rospkg
import rospy
import rostest
from std_msgs.msg import String

from hrc_tree.msg import DialogueEvent, PickPlaceActionFeedback
from rosgraph_msgs.msg import Log
from hrc_tree import dialogue, dryrun
from hrc_tree.files import config_file
from hrc_tree.task_file import load_tree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scenario_check import Recorder  # noqa: E402  (a sibling test script)

GOAL_DISTANCE = 0.03
SAID = re.compile(r"said to \S+: (.*)$")     # the person's own record of an answer (human_script)


def log_file_lines(node: str) -> List[str]:
    """The lines of `node`'s log files (roslaunch's `<name>-<n>.log`) in this run's log directory."""
    run = os.path.join(rospkg.get_log_dir(), str(rospy.get_param("/run_id", "")))
    lines: List[str] = []
    for path in glob.glob(os.path.join(run, node.strip("/").replace("/", "-") + "-[0-9]*.log")):
        if not path.endswith(("-stdout.log", "-stderr.log")):
            with open(path, errors="replace") as f:
                lines.extend(f)
    return lines


class World:
    """The person's actions, the arm's phases, the dialogue's lines and the objects' arrivals."""

    def __init__(self, rec: Recorder) -> None:
        self.rec = rec
        self.tree = load_tree(rospy.get_param("~tree", "") or config_file("tea_table.yaml"))
        self.actions: List[Tuple[float, str]] = []
        self.lines: List[Tuple[float, DialogueEvent]] = []
        self.phases: List[Tuple[float, str, str]] = []        # time, phase, the robot's WORKING leaf
        self.arrivals: Dict[str, List[float]] = {name: [] for name in self.tree.objects}
        self.departures: Dict[str, List[float]] = {name: [] for name in self.tree.objects}
        self.at_goal: Dict[str, bool] = {}
        rospy.Subscriber("/sim/human/action", String, lambda m: self.actions.append((rospy.get_time(), m.data)),
                         queue_size=50)
        rospy.Subscriber("/hrc/dialogue", DialogueEvent, lambda m: self.lines.append((rospy.get_time(), m)),
                         queue_size=50)
        rospy.Subscriber("/pick_place/feedback", PickPlaceActionFeedback, self._feedback, queue_size=50)
        self.timer = rospy.Timer(rospy.Duration(0.05), self._poses)

    def _feedback(self, msg: PickPlaceActionFeedback) -> None:
        leaf = next((n for n, state in self.rec.states.get("robot", {}).items()
                     if state == "WORKING" and self.rec.kinds["robot"].get(n) == "LEAF"), "")
        if not self.phases or self.phases[-1][1:] != (msg.feedback.phase, leaf):
            self.phases.append((rospy.get_time(), msg.feedback.phase, leaf))

    def _poses(self, _event: object) -> None:
        for name, spec in self.tree.objects.items():
            p = self.rec.poses.get(name)
            if p is None:
                continue
            distance = ((p[0] - spec.goal[0]) ** 2 + (p[1] - spec.goal[1]) ** 2) ** 0.5
            there = distance < GOAL_DISTANCE and abs(p[2]) < 0.02
            if there != self.at_goal.get(name, False):
                (self.arrivals if there else self.departures)[name].append(rospy.get_time())
            self.at_goal[name] = there

    def phase_at(self, t: float) -> str:
        """The arm's phase at time t."""
        before = [phase for when, phase, _ in self.phases if when <= t]
        return before[-1] if before else ""

    def person(self, t: float) -> str:
        """The person's action at time t."""
        return self.person_since(t)[1]

    def person_since(self, t: float) -> Tuple[float, str]:
        """(since when, the person's action) at time t; (0, '') before the first."""
        before = [(when, a) for when, a in self.actions if when <= t]
        return before[-1] if before else (0.0, "")


class FaultCheck(unittest.TestCase):
    """One rostest of a fault family; see the module docstring."""

    def setUp(self) -> None:
        self.agents = rospy.get_param("~agents", ["robot", "human"])
        self.rec = Recorder(self.agents)
        self.world = World(self.rec)
        self.timeout = float(rospy.get_param("~timeout", 120.0))
        self.person_node = rospy.get_param("~person_node", "/human_script")
        self.master = rosgraph.Master(rospy.get_name())
        self.fired: List[Tuple[float, str]] = []
        self.logs: List[Tuple[str, str]] = []
        rospy.Subscriber("/rosout", Log, lambda m: self.logs.append((m.name, m.msg)), queue_size=1000)

    # ---------------------------------------------------------------- faults

    def triggered(self, trigger: str, since: float) -> bool:
        kind, _, obj = trigger.partition(":")
        if kind == "question":
            obj = "" if obj == "any" else obj
            return any(t > since and e.kind in (DialogueEvent.QUESTION, DialogueEvent.FOLLOW_UP) and obj in e.text
                       for t, e in self.world.lines)
        if kind == "carry":
            return any(t > since and phase in ("carry", "lift") and leaf == obj for t, phase, leaf in self.world.phases)
        if kind == "reach":
            return any(t > since and action == "reach " + obj for t, action in self.world.actions)
        raise ValueError("unknown trigger %r" % trigger)

    def act(self, action: str) -> None:
        kind, _, arg = action.partition(":")
        if kind == "kill":
            uri = self.master.lookupNode(arg)
            _, _, pid = xmlrpc.client.ServerProxy(uri).getPid(rospy.get_name())
            os.kill(pid, signal.SIGKILL)
        elif kind == "camera_off":
            rospy.set_param("/fault/camera_off", float(arg))
        elif kind == "link_off":                       # this host's network link, down for a while
            link, seconds = arg.rsplit(":", 1)
            subprocess.run(["ip", "link", "set", "dev", link, "down"], check=True)
            threading.Timer(float(seconds), subprocess.run,
                            (["ip", "link", "set", "dev", link, "up"],), {"check": True}).start()
        else:
            raise ValueError("unknown fault action %r" % action)
        self.fired.append((rospy.get_time(), action))
        rospy.loginfo("fault_check: %s", action)

    def test_faults_leave_the_run_correct(self) -> None:
        pending = [f.split() for f in rospy.get_param("~faults", [])]
        deadline = rospy.get_time() + self.timeout
        while (not rospy.is_shutdown() and rospy.get_time() < deadline
               and (pending or not self.rec.finished(self.agents))):
            for fault in [f for f in pending if self.triggered(f[0], 0.0)]:
                pending.remove(fault)
                self.act(fault[1])
            rospy.sleep(0.02)
        self.assertEqual(pending, [], "faults whose moment never came (fired: %r)" % self.fired)
        self.assertTrue(self.rec.finished(self.agents), "roots not DONE within %.0f s (faults %r): %r" % (
            self.timeout, self.fired, {a: self.rec.states[a] for a in self.agents}))
        rospy.sleep(1.5)                               # the last placement settles; poses come
        self.check_once_at_goal()
        self.check_answers()
        self.check_reach()
        placed = rospy.get_param("~placed", {})
        if placed:                    # the fake world: the arm's arrivals, the person's places
            by_arm = sorted(n for n, times in self.world.arrivals.items() if times)
            by_person = sorted({a.split()[1] for _, a in self.world.actions if a.startswith("place ")})
            self.assertEqual((by_arm, by_person), (sorted(placed["arm"]), sorted(placed["person"])))
        for line in rospy.get_param("~expect_logs", []):
            node, text = line.split(" ", 1)
            self.assertTrue(any(name == node and text in msg for name, msg in self.logs)
                            or any(text in logged for logged in log_file_lines(node)),
                            "%s never logged %r (on /rosout nor in its log file)" % (node, text))

    # ---------------------------------------------------------------- the invariants

    def check_once_at_goal(self) -> None:
        sim = rospy.get_param("~world", "fake") == "sim"
        for name in self.world.tree.objects:
            arrivals, departures = self.world.arrivals[name], self.world.departures[name]
            by_person = [t for t, a in self.world.actions if a == "place " + name]
            if sim:
                self.assertEqual((len(arrivals), len(departures)), (1, 0),
                                 "%s arrived at its goal %d times, left it %d times"
                                 % (name, len(arrivals), len(departures)))
            else:
                self.assertEqual(len(arrivals) + len(by_person), 1, "%s placed %d times by the arm, %d by the person"
                                 % (name, len(arrivals), len(by_person)))

    def check_answers(self) -> None:
        said = {e.text for _, e in self.world.lines if e.kind == DialogueEvent.ANSWER}
        said |= {m.group(1) for m in (SAID.search(line) for line in log_file_lines(self.person_node)) if m}
        answers = dialogue.load_config(config_file("dialogue.yaml")).answers
        polarities = {dialogue.classify(words, answers) for words in said}       # the recogniser may add fillers
        for r in self.rec.resolutions:
            heard = dialogue.classify(r.heard, answers)
            self.assertTrue((heard in polarities and r.winner == ("robot" if heard == dialogue.YES else "human"))
                            or (heard is None and r.winner != "robot"),
                            "an answer nobody said: %s %r -> %s (said: %r)" % (r.issue_id, r.heard, r.winner, said))
        self.assertEqual(self.rec.forged, [], "answers from senders not allowed reached the checker")
        for issue in self.rec.issues:
            raised = issue.header.stamp.to_sec()
            answer = next((r for r in self.rec.resolutions if r.issue_id == issue.id), None)
            until = answer.header.stamp.to_sec() if answer is not None else float("inf")
            moved = [(t, n, old, new) for t, n, old, new in self.rec.changes["robot"]
                     if n == issue.node and raised < t < until - 0.06 and old == "WORKING"]
            self.assertEqual(moved, [], "the robot left %s before the answer to %s" % (issue.node, issue.id))
            held = self.world.phase_at(raised + 0.3)       # (the hold takes a service call)
            steps = [(t, phase) for t, phase, leaf in self.world.phases if raised + 0.3 < t < until - 0.3
                     and leaf == issue.node and phase != held]
            self.assertEqual(steps, [], "the arm moved on %s while %s was open: %r" % (issue.node, issue.id, steps))

    def check_reach(self) -> None:
        """The arm never closes on an object the person is grasping, or reaching for since longer
        than a tracker needs to say so (the dry run's ideal one: started_after of reach_time, and
        0.25 s for the topics): a reach begun just as the grasp began is a collision nobody could see."""
        person = dryrun.load_config(config_file("dry_run.yaml")).person
        unseen = person.started_after * person.reach_time + 0.25
        for t, phase, leaf in self.world.phases:
            if phase == "grasp" and leaf:
                obj = self.world.tree.node(leaf).object
                since, action = self.world.person_since(t)
                seen = action == "grasp " + obj or (action == "reach " + obj and t - since > unseen)
                self.assertFalse(seen, "the arm closed on the %s at %.2f while the person was at %r (since %.2f)"
                                 % (obj, t, action, since))


if __name__ == "__main__":
    rospy.init_node("fault_check")
    rostest.rosrun("hrc_tree", "fault_check", FaultCheck, sys.argv)
