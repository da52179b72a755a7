"""`run_report` node: a readable progress log of a run, its summary, and its end.

Prints, with the sim time: every state change of a leaf or a root in the watched trees, every
collision (Issue) and its answer (Resolution), every line of the dialogue, and a progress line
every ~progress_every seconds. When every watched root is DONE (or after ~max_time of sim time) it
prints the summary — who did which object, the collisions and answers, the makespan in sim and
wall time — writes it to <~out>/summary.json and the log to <~out>/events.log, and exits (0 when
the task is done, 1 when not), which ends a launch that marks it required. A run ended before
that (Ctrl-C, another required node) still writes both, marked "interrupted". Issues and answers
count only from their allowed senders (hrc_tree.ros.checks); a tree status counts only when it is
the agent's of its topic, from that agent's tree (/hrc/senders/tree_status/<agent>), stamped within
/hrc/stamp_window (10 s) of now, with states the trees have.

Parameters: ~tree (config/tea_table.yaml), ~agents ([robot, human]; [robot] with ~human none),
~human (paper | random | none: for the summary), ~out (~/.ros/hrc_tree_demo), ~max_time (300 s),
~progress_every (5 s).
"""

import json
import os
import sys
import time
from typing import Any, Dict, List, Optional, Tuple

import rospy

from hrc_tree import dialogue
from hrc_tree.common import Kind, State
from hrc_tree.msg import DialogueEvent, Issue, ObjectPoses, Resolution, TreeStatus
from hrc_tree.ros import checks, names, plumbing


class RunReport:
    """Collects the run's events from the topics; a timer prints them and decides the end."""

    def __init__(self) -> None:
        self.tree = plumbing.tree_param()
        self.human = plumbing.str_param("~human", "paper")
        self.agents = plumbing.agents_param("~agents", ["robot"] if self.human == "none" else ["robot", "human"])
        self.out = os.path.expanduser(plumbing.str_param("~out", "~/.ros/hrc_tree_demo"))
        self.max_time = plumbing.number_param("~max_time", 300.0)
        self.progress_every = plumbing.number_param("~progress_every", 5.0)
        try:
            os.makedirs(self.out, exist_ok=True)
        except OSError as err:
            raise ValueError("parameter ~out: cannot make the folder %s (%s)"
                             % (self.out, err.strerror or err)) from None
        self.inbox = plumbing.Inbox()
        self.states: Dict[str, Dict[str, str]] = {a: {} for a in self.agents}
        self.did: Dict[str, str] = {}                    # leaf -> agent that took it WORKING -> DONE
        self.issues: Dict[str, Issue] = {}
        self.answers: List[Dict[str, str]] = []
        self.poses: Dict[str, Tuple[float, float, float]] = {}
        self.lines: List[str] = []
        self.start_sim: Optional[float] = None
        self.start_wall = time.monotonic()
        self.watching_since = rospy.get_time()
        self.next_progress = 0.0
        self.finished = False
        self.exit_status = 1                             # 0 once the task is done
        self.inbound = checks.Inbound("run_report")
        self.senders = {kind: checks.senders(kind) for kind in ("issue", "resolution", "dialogue", "object_poses")}
        self.tree_senders = checks.tree_status_senders(self.agents)
        self.stamp_window = checks.stamp_window()
        for agent in self.agents:
            rospy.Subscriber(names.tree_status(agent), TreeStatus,
                             lambda m, a=agent: self.inbox.put(("status", (m, a))), queue_size=50)
        rospy.Subscriber(names.ISSUE, Issue, lambda m: self.inbox.put(("issue", m)), queue_size=20)
        rospy.Subscriber(names.RESOLUTION, Resolution, lambda m: self.inbox.put(("resolution", m)), queue_size=20)
        rospy.Subscriber(names.DIALOGUE, DialogueEvent, lambda m: self.inbox.put(("line", m)), queue_size=50)
        rospy.Subscriber(names.OBJECT_POSES, ObjectPoses, lambda m: self.inbox.put(("poses", m)), queue_size=5)
        self.timer = rospy.Timer(rospy.Duration(0.1), plumbing.timer_callback(self._update))
        rospy.on_shutdown(self._interrupted)
        self.say("run_report: watching %s; the log and the summary go to %s" % (", ".join(self.agents), self.out))

    def say(self, text: str, t: Optional[float] = None) -> None:
        """One line of the log, on the terminal and in events.log."""
        line = ("[%7.2f s] %s" % (t, text)) if t is not None else text
        self.lines.append(line)
        print(line, flush=True)

    def _update(self, _event: Any) -> None:
        now = rospy.get_time()
        for what, msg in self.inbox.take():
            getattr(self, "_on_" + what)(msg)
        if self.finished:
            return
        if self.start_sim is None:
            if now - self.watching_since > self.max_time:
                self.say("no tree status within max_time (%.0f s): is a task_tree running?" % self.max_time, now)
                self._finish(now, False)
            return
        elapsed = now - self.start_sim
        if now >= self.next_progress:
            self.next_progress = now + self.progress_every
            placed = sorted(self.did)
            self.say("progress: %d/%d placed%s; wall %.1f s" % (
                len(placed), len(self.tree.leaves), (" (%s)" % ", ".join(placed)) if placed else "",
                time.monotonic() - self.start_wall), now)
        if self._done() or elapsed > self.max_time:
            self._finish(now, self._done())

    def _on_status(self, item: Tuple[TreeStatus, str]) -> None:
        msg, agent = item
        topic = names.tree_status(agent)
        t = msg.header.stamp.to_sec()
        if not self.inbound.tree_status(agent, msg, self.tree_senders[agent], rospy.get_time(), self.stamp_window):
            return                                   # (the run's time starts at the first status)
        unknown = sorted({node.state for node in msg.nodes} - set(State))
        if unknown:
            self.inbound.drop(topic, msg, "state", "state %r is none of %s" % (unknown[0], ", ".join(State)))
            return
        if self.start_sim is None:
            self.start_sim, self.next_progress = t, t + self.progress_every
        seen = self.states.setdefault(msg.agent, {})
        for node in msg.nodes:
            old = seen.get(node.name, State.INACTIVE)
            if old == node.state:
                continue
            seen[node.name] = node.state
            if node.kind == Kind.LEAF or node.name == self.tree.root.name:
                self.say("%-6s %-10s %s -> %s" % (msg.agent, node.name, old, node.state), t)
            if node.kind == Kind.LEAF and old == State.WORKING and node.state == State.DONE:
                self.did[node.name] = msg.agent

    def _interrupted(self) -> None:
        """The run ends before the task (Ctrl-C, another required node): the summary all the same."""
        if not self.finished:
            self._update(None)
            self._finish(rospy.get_time(), False, interrupted=True)

    def _on_issue(self, msg: Issue) -> None:
        if not self.inbound.allowed(names.ISSUE, msg, self.senders["issue"]):
            return
        if msg.id not in self.issues:
            self.issues[msg.id] = msg
            self.say("collision %s on %s: %s" % (msg.id, msg.node, " and ".join(msg.agents)), msg.header.stamp.to_sec())

    def _on_resolution(self, msg: Resolution) -> None:
        if not self.inbound.allowed(names.RESOLUTION, msg, self.senders["resolution"]):
            return
        if msg.issue_id in self.issues and all(a["issue"] != msg.issue_id for a in self.answers):
            self.answers.append({"issue": msg.issue_id, "node": msg.node, "heard": msg.heard, "winner": msg.winner})
            self.say("answer to %s: heard %r, %s keeps %s" % (msg.issue_id, msg.heard, msg.winner, msg.node),
                     msg.header.stamp.to_sec())

    def _on_line(self, msg: DialogueEvent) -> None:
        """A dialogue line, at the time it carries."""
        if not self.inbound.allowed(names.DIALOGUE, msg, self.senders["dialogue"]):
            return
        self.say("dialogue: %s" % dialogue.describe(msg.speaker, msg.kind, msg.text),
                 msg.header.stamp.to_sec() or rospy.get_time())

    def _on_poses(self, msg: ObjectPoses) -> None:
        if not self.inbound.allowed(names.OBJECT_POSES, msg, self.senders["object_poses"]):
            return
        for name, pose in zip(msg.names, msg.poses):
            self.poses[name] = (pose.position.x, pose.position.y, pose.position.z)

    def _done(self) -> bool:
        root = self.tree.root.name
        return all(self.states.get(a, {}).get(root) == State.DONE for a in self.agents)

    def _finish(self, now: float, done: bool, interrupted: bool = False) -> None:
        if self.finished:
            return
        self.finished = True
        makespan = now - (self.start_sim or now)
        wall = time.monotonic() - self.start_wall
        at_goal = {}
        for name, spec in self.tree.objects.items():
            if name in self.poses:
                x, y, _ = self.poses[name]
                at_goal[name] = round(((x - spec.goal[0]) ** 2 + (y - spec.goal[1]) ** 2) ** 0.5, 3)
        summary: Dict[str, Any]
        summary = {"completed": done, "interrupted": interrupted, "human": self.human,
                   "makespan_sim_s": round(makespan, 2),
                   "wall_s": round(wall, 1), "real_time_factor": round(makespan / wall, 2) if wall > 0 else None,
                   "did": {leaf.name: self.did.get(leaf.name, "") for leaf in self.tree.leaves},
                   "collisions": [{"id": i.id, "node": i.node, "agents": list(i.agents)} for i in self.issues.values()],
                   "answers": self.answers, "off_goal_m": at_goal}
        self.say("")
        self.say("summary: %s after %.1f s of sim time (%.1f s wall, real-time factor %.2f)" % (
            "task DONE" if done else "run interrupted, task NOT done" if interrupted else "task NOT done",
            makespan, wall, summary["real_time_factor"] or 0.0))
        for agent in self.agents:
            mine = [leaf for leaf, who in summary["did"].items() if who == agent]
            self.say("  %-6s did %s" % (agent, ", ".join(mine) if mine else "nothing"))
        for issue in summary["collisions"]:
            answer = next((a for a in self.answers if a["issue"] == issue["id"]), None)
            outcome = "heard %r, %s kept it" % (answer["heard"], answer["winner"]) if answer else "no answer"
            self.say("  collision on %s: %s" % (issue["node"], outcome))
        self.say("  objects off their goals (m): %s" % ", ".join("%s %.3f" % kv for kv in sorted(at_goal.items())))
        with open(os.path.join(self.out, "summary.json"), "w", encoding="utf-8") as stream:
            json.dump(summary, stream, indent=1)
        with open(os.path.join(self.out, "events.log"), "w", encoding="utf-8") as stream:
            stream.write("\n".join(self.lines) + "\n")
        self.exit_status = 0 if done else 1
        if not interrupted:
            rospy.signal_shutdown("run finished" if done else "run not finished")


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree run_report"""
    return plumbing.run_node("run_report", RunReport, argv)


if __name__ == "__main__":
    sys.exit(main())
