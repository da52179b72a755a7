"""`dialogue` node: the collision negotiation over ROS (paper §3.4, docs/DESIGN.md §7).

Subscribes /hrc/issue and the object statuses; publishes /hrc/resolution and every line said and
heard on /hrc/dialogue; holds and releases the robot's executor through `<action>/hold`. Speech
out: ~tts `espeak` (espeak-ng) or `none` (printed and published only). Speech in: ~asr `speech`
(pocketsphinx yes/no on 16 kHz hrc_tree/Audio from ~audio), `topic` (std_msgs/String on ~answer)
or `keyboard` (typed in this node's terminal). Audio and typed answers are taken only from their
senders (/hrc/senders/audio, /hrc/senders/answer: hrc_tree.ros.checks), the rest dropped and
logged. Callbacks only enqueue; a timer drives the hrc_tree.dialogue.Negotiator and polls the TTS.
The recogniser decodes in a child process (hrc_tree.recognizer_process): the audio callback hands
each chunk of a sender's over to it while the node listens, and the tick takes the utterances it has
finished, without waiting for it.

Parameters: ~tts (espeak), ~asr (speech), ~audio (/hrc/audio), ~answer (/hrc/answer),
~config (default config/dialogue.yaml), ~tree (objects; default config/tea_table.yaml),
~action (pick_place), ~rate (20 Hz), ~late_issue (5 s: an issue raised up to this long before the
node started is still asked; /hrc/issue is latched).
"""

import sys
import threading
from dataclasses import replace
from typing import Any, List, Optional

import numpy as np
import rospy
from std_msgs.msg import String

from hrc_tree import dialogue, speech
from hrc_tree.files import config_file
from hrc_tree.msg import Audio, DialogueEvent, Issue, ObjectStatus, Resolution
from hrc_tree.recognizer_process import RecognizerProcess
from hrc_tree.ros import checks, convert, names, plumbing
from hrc_tree.ros.executor import HoldCaller

TTS_KINDS = ("espeak", "none")
ASR_KINDS = ("speech", "topic", "keyboard")
MAX_TYPED_ANSWER = 200     # characters of a typed answer (/hrc/answer): a longer one is dropped, not logged


class DialogueNode:
    """One Negotiator behind the issue, answer and audio topics."""

    def __init__(self) -> None:
        tts, asr = plumbing.str_param("~tts", "espeak"), plumbing.str_param("~asr", "speech")
        if tts not in TTS_KINDS:
            raise ValueError("parameter ~tts must be one of %s, got %r" % (", ".join(TTS_KINDS), tts))
        if asr not in ASR_KINDS:
            raise ValueError("parameter ~asr must be one of %s, got %r" % (", ".join(ASR_KINDS), asr))
        path = plumbing.str_param("~config", "") or config_file("dialogue.yaml")
        self.config = dialogue.load_config(path) if path else dialogue.DialogueConfig()
        if rospy.has_param("~retries"):             # how often it asks again, over the config file's
            self.config = replace(self.config, retries=plumbing.int_param("~retries", self.config.retries, minimum=0))
        self.negotiator = dialogue.Negotiator(self.config)
        voice = self.config.tts
        try:
            self.tts: Any = (speech.EspeakTTS(voice.voice, voice.speed, voice.pitch, warn=rospy.logwarn)
                             if tts == "espeak" else speech.PrintTTS(prefix="dialogue: robot says: "))
        except speech.SpeechError as err:
            raise ValueError(str(err)) from None
        try:
            self.recognizer = RecognizerProcess(self.config.asr, self.config.answers) if asr == "speech" else None
        except speech.SpeechError as err:
            raise ValueError("%s: %s" % (path or "the default dialogue settings", err)) from None
        self.listening = False
        self.restarts = 0           # of the recogniser's process, logged
        self.failed_starts = 0
        self.dropped_chunks = 0
        # The robot's own voice can reach the microphone only when it speaks aloud (~tts espeak): only
        # then are its words a path of the recogniser's grammars (they cost a yes some of its margin).
        self.echoes = self.recognizer is not None and tts == "espeak"
        self.echo_until = 0.0       # when the recogniser stops expecting the robot's voice (0: not now)
        # Issues are latched: one raised while this node was starting still reaches it. One raised
        # longer than ~late_issue before it started (a restart mid-run) has been settled: not asked.
        late = plumbing.number_param("~late_issue", 5.0, zero_ok=True)
        self.oldest_issue = plumbing.start_time() - late
        self.inbox = plumbing.Inbox()
        self.hold = HoldCaller(plumbing.str_param("~action", names.PICK_PLACE).rstrip("/") + "/hold")
        self.resolution_pub = rospy.Publisher(names.RESOLUTION, Resolution, queue_size=10)
        self.dialogue_pub = rospy.Publisher(names.DIALOGUE, DialogueEvent, queue_size=20)
        rospy.Subscriber(names.ISSUE, Issue, lambda msg: self.inbox.put(("issue", msg)), queue_size=10)
        tree = plumbing.tree_param()
        self.tree = tree
        self.objects = {leaf.name: leaf.leaf_object for leaf in tree.leaves}
        self.inbound = checks.Inbound("dialogue")            # [J] messages checked against their claims
        self.senders = {kind: checks.senders(kind) for kind in ("issue", "object_status", "audio", "answer")}
        self.agents = checks.run_agents()
        for obj in sorted(tree.objects):
            rospy.Subscriber(names.object_status(obj), ObjectStatus,
                             lambda msg, obj=obj: self.inbox.put(("object", (msg, obj))), queue_size=10)
        self.audio_topic = rospy.resolve_name(rospy.get_param("~audio", names.AUDIO))
        self.answer_topic = rospy.resolve_name(plumbing.str_param("~answer", names.ANSWER))
        if asr == "speech":
            rospy.Subscriber(self.audio_topic, Audio, self._audio, queue_size=100)
        elif asr == "topic":
            rospy.Subscriber(self.answer_topic, String, lambda msg: self.inbox.put(("answer", msg)), queue_size=10)
        else:
            threading.Thread(target=self._keyboard, name="keyboard", daemon=True).start()
        self.log = plumbing.LogOnce()
        rate = plumbing.number_param("~rate", 20.0)
        self.timer = rospy.Timer(rospy.Duration(1.0 / rate), plumbing.timer_callback(self._tick))
        rospy.on_shutdown(self.tts.close)
        if self.recognizer is not None:
            rospy.on_shutdown(self.recognizer.close)
        rospy.loginfo("dialogue: tts %s, asr %s, hold via %s", tts, asr, rospy.resolve_name(self.hold.name))

    # ---------------------------------------------------------------- threads that only enqueue

    def _audio(self, msg: Audio) -> None:
        """A chunk of ~audio from a sender of /hrc/senders/audio at 16 kHz: handed to the recogniser's
        process while listening (its decoding starts as the chunk comes, not at the next tick); any
        other goes to the tick, which drops and logs it."""
        if checks.caller_of(msg) not in self.senders["audio"] or msg.sample_rate != speech.RATE:
            self.inbox.put(("audio", msg))
        elif self.listening and self.recognizer is not None:
            self.recognizer.feed(np.asarray(msg.samples, dtype=np.int16))

    def _keyboard(self) -> None:
        while not rospy.is_shutdown():
            line = sys.stdin.readline()
            if not line:
                rospy.logerr("dialogue: ~asr keyboard, but this node's input is closed (under roslaunch: "
                             "launch-prefix=\"xterm -e\", or ~asr speech | topic): no answer will be heard")
                return
            self.inbox.put(("words", line.strip()))

    # ---------------------------------------------------------------- the tick

    def _tick(self, _event: Any) -> None:
        now = rospy.get_time()
        n = self.negotiator
        for what, item in self.inbox.take():
            if what == "issue":
                if not self._trusted_issue(item):
                    continue
                if 0.0 < item.header.stamp.to_sec() < self.oldest_issue:     # (0: unstamped, taken as new)
                    rospy.loginfo("dialogue: issue %s was raised well before this node started: not asked", item.id)
                    continue
                try:
                    n.on_issue(convert.issue_from_msg(item), now)
                except ValueError as err:
                    self.log.warn("issue", "dialogue: issue dropped: %s" % err)
            elif what == "object":
                if self._trusted_status(*item):
                    n.on_object_status(item[0].object, item[0].started, item[0].done, now)
            elif what == "answer":
                if not self.inbound.allowed(self.answer_topic, item, self.senders["answer"]):
                    continue
                if len(item.data) > MAX_TYPED_ANSWER:
                    self.inbound.drop(self.answer_topic, item, "length", "%d characters: no answer is that long "
                                      "(at most %d)" % (len(item.data), MAX_TYPED_ANSWER))
                elif self.listening:
                    n.on_heard(item.data, now)
            elif what == "words":
                if self.listening:
                    n.on_heard(item, now)
            elif what == "audio":               # (the audio callback sends only chunks it does not take)
                if self.inbound.allowed(self.audio_topic, item, self.senders["audio"]):
                    self.log.warn("rate-%d" % item.sample_rate, "dialogue: audio at %d Hz dropped (the recogniser "
                                  "takes %d)" % (item.sample_rate, speech.RATE))
        if self.recognizer is not None:
            self._hear(self.recognizer, now)
        said = self.tts.poll()
        for _ in range(said):
            n.on_speech_done(now)
        if said and self.echoes and not getattr(self.tts, "busy", False):
            self.echo_until = now + self.config.echo_tail     # then the robot's voice has died away
        if self.echo_until and now >= self.echo_until:
            if self.recognizer is not None:                   # always: only echoes set echo_until
                self.recognizer.robot_says("")
            self.echo_until = 0.0
        for action in n.tick(now):
            self._act(action, now)

    def _trusted_issue(self, msg: Issue) -> bool:
        if not self.inbound.allowed(names.ISSUE, msg, self.senders["issue"]):
            return False
        cause, reason = checks.issue_problem(msg, self.tree, self.agents)
        if cause:
            self.inbound.drop(names.ISSUE, msg, cause, reason)
        return not cause

    def _trusted_status(self, msg: ObjectStatus, obj: str) -> bool:
        topic = names.object_status(obj)
        if not self.inbound.allowed(topic, msg, self.senders["object_status"]):
            return False
        cause, reason = checks.object_status_problem(msg, obj)
        if cause:
            self.inbound.drop(topic, msg, cause, reason)
        return not cause

    def _hear(self, recognizer: RecognizerProcess, now: float) -> None:
        """The utterances the recogniser's process has finished; a process that ended is logged (it
        has been replaced; an answer lost with it comes as unclear words, and the question is asked
        again)."""
        for heard in recognizer.results():
            if heard.lost:
                rospy.logwarn_throttle(60.0, "dialogue: the speech recogniser's process ended (%s) while it heard "
                                       "an utterance: taken as unclear" % heard.lost)
            if self.listening:
                self.negotiator.on_heard(heard.recognition.words, now)
        if recognizer.restarts != self.restarts:
            self.restarts = recognizer.restarts
            rospy.logwarn_throttle(60.0, "dialogue: the speech recogniser's process ended (%s): replaced by a new one "
                                   "(%d so far)" % (recognizer.last_death, self.restarts))
        if recognizer.failed_starts != self.failed_starts:
            self.failed_starts = recognizer.failed_starts
            rospy.logerr_throttle(60.0, "dialogue: a new speech recogniser's process did not start (%s): tried again; "
                                  "until one starts, nothing is heard" % recognizer.last_death)
        if recognizer.dropped_chunks != self.dropped_chunks:
            self.dropped_chunks = recognizer.dropped_chunks
            rospy.logwarn_throttle(60.0, "dialogue: no speech recogniser's process read the audio: its oldest "
                                   "chunks were dropped (%d so far), what was said then is taken as unclear"
                                   % self.dropped_chunks)

    def _act(self, action: Any, now: float) -> None:
        if isinstance(action, dialogue.Say):
            self.tts.say(action.text)
            if self.echoes and self.recognizer is not None:      # echoes: a recognizer that hears the robot
                self.recognizer.robot_says(action.text)     # its voice in the microphone is not an answer
                self.echo_until = 0.0
        elif isinstance(action, dialogue.Listen):
            self.listening = action.on
            if action.on and self.recognizer is not None:
                self.recognizer.reset()
        elif isinstance(action, dialogue.Hold):
            self.hold.request(action.on, action.node)
        elif isinstance(action, dialogue.Resolve):
            r = action.resolution
            self.resolution_pub.publish(convert.resolution_msg(r, self.objects.get(r.node, ""),
                                                               rospy.Time.from_sec(now)))
            rospy.loginfo("dialogue: %s keeps %s (heard %r)", r.winner, r.node, r.heard)
        elif isinstance(action, dialogue.Line):
            self.dialogue_pub.publish(convert.dialogue_event_msg(action))
            rospy.loginfo("dialogue: %s", action.readable)


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree dialogue"""
    return plumbing.run_node("dialogue", DialogueNode, argv)


if __name__ == "__main__":
    sys.exit(main())
