#!/usr/bin/env python3
"""rostest of the dialogue node alone: an Issue on /hrc/issue, the answer spoken as 16 kHz audio on
/hrc/audio (espeak-ng), then the right Resolution on /hrc/resolution; the executor's hold was called
(on) when the question came and released (off) when the robot kept the object. An issue raised a
minute before the node started (a restart mid-run) is not asked; the unstamped one is."""

import sys
import unittest
from typing import List

import numpy as np
import rospy
import rostest
from std_srvs.srv import SetBool, SetBoolResponse

from hrc_tree import speech
from hrc_tree.msg import Audio, DialogueEvent, Issue, Resolution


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
        rng = np.random.default_rng(1)
        rospy.sleep(1.0)                                      # connections (a test's wait)
        issue_pub.publish(Issue(id="robot-1", node="cup", object="cup", other_node="cup", other_object="cup",
                                agents=["robot", "human"], kind="collision"))
        answer = speech.chunks(np.concatenate([speech.synthesize("yes", "en-us", 150, 50),
                                               np.zeros(speech.RATE // 2, np.int16)]), 0.05)
        deadline = rospy.get_time() + 20.0
        rate = rospy.Rate(20)                                 # a microphone: 50 ms chunks, real time
        asked_at = None
        while not rospy.is_shutdown() and not resolutions and rospy.get_time() < deadline:
            if asked_at is None and any(e.kind == DialogueEvent.QUESTION and e.issue_id == "robot-1"
                                        and "Should I grab the cup?" in e.text for e in lines):
                asked_at = rospy.get_time()
            speaking = asked_at is not None and rospy.get_time() > asked_at + 1.0   # a person's pause
            chunk = answer.pop(0) if speaking and answer else rng.normal(0, 5, speech.RATE // 20).astype(np.int16)
            audio_pub.publish(Audio(sample_rate=speech.RATE, samples=chunk.tolist()))
            rate.sleep()
        rospy.sleep(1.0)
        self.assertEqual([(r.issue_id, r.node, r.winner) for r in resolutions], [("robot-1", "cup", "robot")],
                         "lines: %r" % lines)
        self.assertEqual(resolutions[0].heard, "yes")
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
