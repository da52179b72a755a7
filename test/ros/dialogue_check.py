#!/usr/bin/env python3
"""rostest of the dialogue node alone: an Issue on /hrc/issue, the answer spoken as 16 kHz audio on
/hrc/audio (espeak-ng), then the right Resolution on /hrc/resolution; the executor's hold was called
(on) when the question came and released (off) when the robot kept the object. An issue raised a
minute before the node started (a restart mid-run) is not asked; the unstamped one is. Then the
recogniser's process is killed while it hears the answer to a second question: the node logs it,
asks again, and the answer to the question asked again is heard by the new process."""

import os
import signal
import sys
import unittest
from typing import List, Optional
from xmlrpc.client import ServerProxy

import numpy as np
import rosgraph
import rospy
import rostest
from rosgraph_msgs.msg import Log
from std_srvs.srv import SetBool, SetBoolResponse

from hrc_tree import speech
from hrc_tree.msg import Audio, DialogueEvent, Issue, Resolution


def recogniser_processes() -> List[int]:
    """The process ids of the dialogue node's children that run hrc_tree.recognizer_process."""
    api = rosgraph.Master("/dialogue_check").lookupNode("/dialogue")
    _, _, node = ServerProxy(api).getPid("/dialogue_check")
    found = []
    for entry in os.listdir("/proc"):
        try:
            with open("/proc/%s/stat" % entry) as f:
                parent = int(f.read().rsplit(")", 1)[1].split()[1])
            with open("/proc/%s/cmdline" % entry, "rb") as f:
                command = f.read()
        except (OSError, ValueError, IndexError):
            continue
        if parent == node and b"hrc_tree.recognizer_process" in command:
            found.append(int(entry))
    return found


class DialogueCheck(unittest.TestCase):
    def test_a_spoken_yes_keeps_the_object_and_releases_the_hold(self) -> None:
        holds: List[bool] = []
        lines: List[DialogueEvent] = []
        resolutions: List[Resolution] = []

        def hold(request):                       # the executor's hold service, as fake_arm serves it
            holds.append(request.data)
            return SetBoolResponse(success=True, message="")
        rospy.Service("/pick_place/hold", SetBool, hold)
        rospy.Subscriber("/hrc/resolution", Resolution, resolutions.append)
        rospy.Subscriber("/hrc/dialogue", DialogueEvent, lines.append)
        issue_pub = rospy.Publisher("/hrc/issue", Issue, queue_size=5, latch=True)
        old_pub = rospy.Publisher("/hrc/issue", Issue, queue_size=5, latch=True)
        old = Issue(id="robot-0", node="teapot", object="teapot", other_node="teapot", other_object="teapot",
                    agents=["robot", "human"], kind="collision")
        old.header.stamp = rospy.Time.now() - rospy.Duration(60.0)    # settled before the node started
        old_pub.publish(old)
        audio_pub = rospy.Publisher("/hrc/audio", Audio, queue_size=100)
        warnings: List[str] = []
        rospy.Subscriber("/rosout", Log, lambda m: warnings.append(m.msg) if m.level >= Log.WARN else None)
        rng = np.random.default_rng(1)
        rospy.sleep(1.0)                                      # connections (a test's wait)
        yes = np.concatenate([speech.synthesize("yes", "en-us", 150, 50), np.zeros(speech.RATE // 2, np.int16)])

        def converse(issue_id: str, obj: str, kill_after: Optional[int] = None) -> int:
            """Raise the issue and say "yes" 1 s after each question on it, in 50 ms chunks in real time
            (a microphone), until it is resolved; with `kill_after`, kill the recogniser's process after
            that many chunks of the first answer. The questions asked."""
            issue_pub.publish(Issue(id=issue_id, node=obj, object=obj, other_node=obj, other_object=obj,
                                    agents=["robot", "human"], kind="collision"))
            deadline = rospy.get_time() + 25.0
            rate = rospy.Rate(20)
            asked, asked_at, answer, spoken = 0, 0.0, [], 0
            while not rospy.is_shutdown() and not [r for r in resolutions if r.issue_id == issue_id] \
                    and rospy.get_time() < deadline:
                questions = sum(e.kind == DialogueEvent.QUESTION and e.issue_id == issue_id
                                and "Should I grab the %s?" % obj in e.text for e in lines)
                if questions > asked:
                    asked, asked_at, answer = questions, rospy.get_time(), speech.chunks(yes, 0.05)
                speaking = asked and rospy.get_time() > asked_at + 1.0         # a person's pause
                chunk = answer.pop(0) if speaking and answer else rng.normal(0, 5, speech.RATE // 20).astype(np.int16)
                audio_pub.publish(Audio(sample_rate=speech.RATE, samples=chunk.tolist()))
                spoken += speaking
                if kill_after is not None and asked == 1 and spoken == kill_after:
                    children = recogniser_processes()
                    self.assertEqual(len(children), 1, "the dialogue node's recogniser processes: %r" % children)
                    os.kill(children[0], signal.SIGKILL)
                rate.sleep()
            return asked

        self.assertEqual(converse("robot-1", "cup"), 1)
        # the whole "yes" said, not yet the end_silence (0.2 s) that ends it: killed while hearing it
        questions = converse("robot-2", "apple", kill_after=len(speech.chunks(yes[:-speech.RATE // 2], 0.05)) + 1)
        self.assertEqual(questions, 2, "lines: %r" % lines)
        self.assertTrue([w for w in warnings if "recogniser's process ended (killed by SIGKILL)" in w
                         and "taken as unclear" in w], warnings)
        self.assertTrue([w for w in warnings if "replaced by a new one (1 so far)" in w], warnings)
        self.assertIn((DialogueEvent.HEARD, "robot-2", speech.UNCLEAR),
                      [(e.kind, e.issue_id, e.text) for e in lines])
        self.assertEqual(len(recogniser_processes()), 1)
        rospy.sleep(1.0)
        self.assertEqual([(r.issue_id, r.node, r.winner) for r in resolutions],
                         [("robot-1", "cup", "robot"), ("robot-2", "apple", "robot")], "lines: %r" % lines)
        self.assertEqual([r.heard for r in resolutions], ["yes", "yes"])
        self.assertEqual(holds[:1], [True], "the arm was not held: %r" % holds)
        self.assertEqual(holds[-1], False, "the hold was not released: %r" % holds)
        self.assertIn((DialogueEvent.SAID, "robot-1", "Alright I will place the cup."),
                      [(e.kind, e.issue_id, e.text) for e in lines])
        self.assertIn((DialogueEvent.HEARD, "human", "yes"), [(e.kind, e.speaker, e.text) for e in lines])
        self.assertFalse(any("teapot" in e.text or e.issue_id == "robot-0" for e in lines),
                         "an old issue was asked: %r" % lines)


if __name__ == "__main__":
    rospy.init_node("dialogue_check")
    rostest.rosrun("hrc_tree", "dialogue_check", DialogueCheck, sys.argv)
