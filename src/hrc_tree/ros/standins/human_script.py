"""`human_script` node: a simulated person for the fake graph (no camera, no simulator).

Plays a human script of the dry run (config/scenarios/*.yaml) or a random policy, watching the
robots as a person would (what they placed, what they are going for: their tree statuses), and
publishes what an ideal intention tracker would see on /hrc/objects/<object>/status every tick.
It answers each Issue addressed to it: with ~answers `resolution` (no dialogue node) it runs the
robot's dialogue itself (simulated.SimDialogue: the real Negotiator, speech simulated) and publishes
its Resolutions and its lines on /hrc/dialogue; with `voice`
it hears the dialogue node's questions (hrc_tree/DialogueEvent of kind question or follow_up, for an
issue it was asked) on /hrc/dialogue and says its answer (published as kind answer) with espeak-ng as
16 kHz hrc_tree/Audio on /hrc/audio (so the real recogniser decides); with `topic` it types it on
/hrc/answer.

Parameters: ~agent (human), ~robots ([robot]), ~tree (default config/tea_table.yaml), ~scenario
(default config/scenarios/paper.yaml; empty with ~random), ~random (false), ~seed (0), ~config
(default config/dry_run.yaml: `person:` and `talk:`), ~rate (20 Hz), ~answers (resolution | voice |
topic), ~voice (en-us), ~speed (150), ~pitch (50), ~wait_for_robots (true: the person starts once
every robot's tree runs), ~frame (table: of the object poses). It takes Issues, Resolutions and
object poses only from their allowed senders (hrc_tree.ros.checks), as a person hears only the
robot's voice, and only finite poses in ~frame. Ground truth for tests, never read
by the robot's nodes: /sim/human/action (std_msgs/String, "<phase> <object>" on every change).
"""

import math
import queue
import random
import sys
from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import rospy
from std_msgs.msg import String

from hrc_tree import dryrun, simulated, speech
from hrc_tree import dialogue
from hrc_tree.common import LineKind, State
from hrc_tree.msg import Audio, DialogueEvent, Issue, ObjectPoses, ObjectStatus, Resolution as ResolutionMsg, TreeStatus
from hrc_tree.ros import checks, convert, names, plumbing
from hrc_tree.tree import Node


class RobotView:
    """What the person sees of one robot: the leaf it is going for (a simulated.Robot)."""

    def __init__(self) -> None:
        self.leaf: Optional[Node] = None


class HumanScript:
    """A simulated.SimPerson (and with ~answers resolution a simulated.SimDialogue) driven by ROS topics."""

    def __init__(self) -> None:
        self.agent = plumbing.str_param("~agent", "human")
        self.tree = plumbing.tree_param()
        config = dryrun.load_config(plumbing.config_param("~config", "dry_run.yaml"))
        steps = None
        rng = None
        if plumbing.bool_param("~random", False):
            rng = random.Random(plumbing.int_param("~seed", 0))
        else:
            script = plumbing.config_param("~scenario", "scenarios", "paper.yaml")
            steps, person = simulated.load_script(script, self.tree)
            if person:
                config = dryrun.with_person(config, person, script)
        self.world = simulated.World(self.tree)
        self.robots = {name: RobotView() for name in plumbing.list_param("~robots", ["robot"])}
        self.waiting = set(self.robots) if plumbing.bool_param("~wait_for_robots", True) else set()
        self.inbound = checks.Inbound(rospy.get_name().lstrip("/"))
        self.frame = plumbing.str_param("~frame", "table")
        self.senders = {kind: checks.senders(kind) for kind in ("issue", "resolution", "object_poses")}
        self.run_agents = checks.run_agents()
        self.book = checks.IssueBook({leaf.name: leaf.leaf_object for leaf in self.tree.leaves})
        self.action = ""
        self.person = simulated.SimPerson(self.agent, config.person, self.world, steps, rng, list(self.robots.values()),
                                          self._motion())
        self.answers = plumbing.str_param("~answers", "resolution")
        if self.answers not in ("resolution", "voice", "topic"):
            raise ValueError("parameter ~answers must be resolution, voice or topic, got %r" % (self.answers,))
        self.talk = simulated.SimDialogue(config.talk, config.dialogue, self.person)
        self.reply_time = config.talk.reply_time
        self.due: List[Tuple[float, str, str]] = []       # (when, words, issue id) to say
        self.audio: List[Any] = []                        # 50 ms chunks still to publish
        self.rng = np.random.default_rng(0)
        self.voice = (plumbing.str_param("~voice", "en-us"), plumbing.int_param("~speed", 150),
                      plumbing.int_param("~pitch", 50))
        self.inbox = plumbing.Inbox()
        self.voiced: Dict[str, np.ndarray] = {}              # words -> their audio, once synthesised
        self.to_voice: "queue.SimpleQueue[str]" = queue.SimpleQueue()
        if self.answers == "voice":                           # espeak-ng off the timer, in a thread
            plumbing.serve(self.to_voice, self._synthesize, "voice")
        self._publishers()
        self.resolution_pub = rospy.Publisher(names.RESOLUTION, ResolutionMsg, queue_size=10)
        self.dialogue_pub = rospy.Publisher(names.DIALOGUE, DialogueEvent, queue_size=20)
        self.audio_pub = rospy.Publisher(names.AUDIO, Audio, queue_size=50)
        self.answer_pub = rospy.Publisher(names.ANSWER, String, queue_size=10)
        if self.answers != "resolution":
            rospy.Subscriber(names.DIALOGUE, DialogueEvent, lambda msg: self.inbox.put(("line", msg)),
                             queue_size=20)
        for name in self.robots:
            rospy.Subscriber(names.tree_status(name), TreeStatus,
                             lambda msg: self.inbox.put(("robot", msg)), queue_size=10)
        rospy.Subscriber(names.ISSUE, Issue, lambda msg: self.inbox.put(("issue", msg)), queue_size=10)
        rospy.Subscriber(names.RESOLUTION, ResolutionMsg, lambda msg: self.inbox.put(("resolution", msg)),
                         queue_size=10)
        rospy.Subscriber(names.OBJECT_POSES, ObjectPoses, lambda msg: self.inbox.put(("poses", msg)),
                         queue_size=10)
        self.log = plumbing.LogOnce()
        self.last = rospy.get_time()
        self.period = 1.0 / plumbing.number_param("~rate", 20.0)     # s per tick: also per audio chunk
        self.timer = rospy.Timer(rospy.Duration(self.period),
                                 plumbing.timer_callback(self._update))
        rospy.loginfo("human_script: %s as %s, watching %s", "a random person" if rng else "the script",
                      self.agent, plumbing.listing(list(self.robots)))

    def _synthesize(self, words: str) -> None:
        try:
            self.inbox.put(("voiced", (words, speech.synthesize(words, *self.voice))))
        except speech.SpeechError as err:
            self.inbox.put(("voiced", (words, None)))
            rospy.logwarn("human_script: cannot say %r: %s", words, err)

    def _update(self, _event: Any) -> None:
        now = rospy.get_time()
        self._drain(now)
        if not self.waiting:                              # (until the robots' trees run)
            self.person.update(max(0.0, now - self.last), now)
        self.last = now
        stamp = rospy.Time.from_sec(now)
        self._publish_person(now, stamp)
        self._speak(now, stamp)
        if self.answers == "resolution":
            self._talk(now, stamp)

    # ------------------------------------------------------------- what the person shows (hooks)

    def _motion(self) -> Optional[simulated.Motion]:
        """How the hand moves (None: the dry run's straight lines)."""
        return None

    def _publishers(self) -> None:
        """The ideal tracker's per-object status topics, and the person's actions (ground truth)."""
        self.status_pubs = {obj: rospy.Publisher(names.object_status(obj), ObjectStatus, queue_size=10)
                            for obj in sorted(self.tree.objects)}
        self.action_pub = rospy.Publisher(names.HUMAN_ACTION, String, queue_size=10, latch=True)

    def _publish_action(self, now: float) -> None:
        """The person's phase and target on /sim/human/action, on every change (ground truth)."""
        person = self.person
        action = ("%s %s" % (person.phase, person.target.object if person.target is not None else "")).strip()
        if action != self.action:
            self.action = action
            self.action_pub.publish(String(action))
            rospy.logdebug("%s: %s at %.2f", rospy.get_name(), action, now)

    def _publish_person(self, now: float, stamp: rospy.Time) -> None:
        """What an ideal intention tracker sees, for every object on every tick."""
        self._publish_action(now)
        self.talk.see(self.person.observations(now), now)
        for obj, obs in self.person.reported.items():
            self.status_pubs[obj].publish(convert.object_status_msg(obs, stamp))

    def _drain(self, now: float) -> None:
        for what, msg in self.inbox.take():
            if what in ("issue", "resolution") and not self._believed(what, msg):
                continue
            if what == "robot":
                self._see_robot(msg, now)
            elif what == "poses":
                if not self.inbound.poses(names.OBJECT_POSES, msg, self.senders["object_poses"], self.frame):
                    continue
                for name, pose in zip(msg.names, msg.poses):
                    p = (pose.position.x, pose.position.y, pose.position.z)
                    if (name in self.world.position and self.world.holder.get(name) != self.agent
                            and all(math.isfinite(v) for v in p)):
                        self.world.position[name] = p
            elif what == "issue" and self.agent in msg.agents:
                if self.answers == "resolution":
                    self.talk.ask(convert.issue_from_msg(msg), now)      # the person hears it there
                else:
                    self.person.hear_issue(convert.issue_from_msg(msg))
            elif what == "line" and msg.kind in (LineKind.QUESTION, LineKind.FOLLOW_UP):
                words = self.person.answer(msg.issue_id)             # '' is silence
                if words:
                    self.due.append((now + self.reply_time, words, msg.issue_id))
                    if self.answers == "voice" and words not in self.voiced:
                        self.to_voice.put(words)
            elif what == "voiced":
                words, samples = msg
                self.voiced[words] = samples if samples is not None else np.zeros(0, np.int16)
            elif what == "resolution":
                self.person.on_resolution(convert.resolution_from_msg(msg), now)

    def _believed(self, what: str, msg: Any) -> bool:
        """An Issue or Resolution from its allowed sender, consistent with the run (checks)."""
        topic = names.ISSUE if what == "issue" else names.RESOLUTION
        if not self.inbound.allowed(topic, msg, self.senders[what]):
            return False
        if what == "issue":
            cause, reason = checks.issue_problem(msg, self.tree, self.run_agents)
            if not cause:
                self.book.add(msg.id, msg.node, msg.agents)
        else:
            cause, reason = self.book.problem(msg)
        if cause:
            self.inbound.drop(topic, msg, cause, reason)
        return not cause

    def _speak(self, now: float, stamp: rospy.Time) -> None:
        """Say what is due: as audio, one tick's worth a tick (real time), or typed on /hrc/answer."""
        for when, words, issue_id in [d for d in self.due if d[0] <= now]:
            if self.answers == "voice" and words not in self.voiced:
                continue                                  # still being synthesised: said when ready
            self.due.remove((when, words, issue_id))
            line = dialogue.Line(now, self.agent, LineKind.ANSWER, words, issue_id)
            self.dialogue_pub.publish(convert.dialogue_event_msg(line))
            rospy.loginfo("human_script: said to %s: %s", issue_id, words)   # (a record a cut link cannot lose)
            if self.answers == "topic":
                self.answer_pub.publish(String(words))
            else:
                samples = np.concatenate([self.voiced[words], np.zeros(speech.RATE // 2, np.int16)])   # then silence
                self.audio.extend(speech.chunks(samples, self.period))
        if self.answers == "voice":        # a microphone streams all the time: room noise between words
            noise: np.ndarray = self.rng.normal(0.0, 5.0, int(round(speech.RATE * self.period))).astype(np.int16)
            chunk = self.audio.pop(0) if self.audio else noise
            msg = Audio(sample_rate=speech.RATE, samples=chunk.tolist())
            msg.header.stamp = stamp
            self.audio_pub.publish(msg)

    def _talk(self, now: float, stamp: rospy.Time) -> None:
        """The simulated dialogue: its lines on /hrc/dialogue, its answers on /hrc/resolution (the
        person and the robots take them from there, as from a dialogue node)."""
        for output in self.talk.update(now):
            if isinstance(output, dialogue.Line):
                self.dialogue_pub.publish(convert.dialogue_event_msg(output))
            else:
                issue = self.talk.issues[output.resolution.issue_id]
                self.resolution_pub.publish(convert.resolution_msg(output.resolution, issue.object, stamp))

    def _see_robot(self, msg: TreeStatus, now: float) -> None:
        view = self.robots.get(msg.agent)
        if view is None:
            return
        if msg.nodes and msg.nodes[0].state != State.INACTIVE:
            self.waiting.discard(msg.agent)
        view.leaf = None
        for node in msg.nodes:
            leaf = self.tree.by_name.get(node.name)
            if leaf is None or not leaf.is_leaf:
                continue
            if node.state == State.DONE and leaf.name not in self.world.placed_by:
                self.world.place(leaf, msg.agent, now)      # a robot placed it (the person saw it)
            elif node.state == State.WORKING:
                view.leaf = leaf
        for obj, holder in list(self.world.holder.items()):   # a robot "holds" what it goes for
            if holder == msg.agent:
                del self.world.holder[obj]
        if view.leaf is not None and view.leaf.leaf_object not in self.world.holder:
            self.world.holder[view.leaf.leaf_object] = msg.agent


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree human_script"""
    return plumbing.run_node("human_script", HumanScript, argv)


if __name__ == "__main__":
    sys.exit(main())
