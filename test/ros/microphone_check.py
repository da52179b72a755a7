#!/usr/bin/env python3
"""rostest of the microphone node without hardware: a WAV file stands in for the sound card
(~device file:...); /hrc/audio carries 16 kHz chunks at the chunk rate, and the dialogue node,
listening to it, hears "yes" (said while it asks: barge-in) and gives the cup to the robot."""

import sys
import unittest
from typing import List

import rospy
import rostest
from std_srvs.srv import SetBool, SetBoolResponse

from hrc_tree.msg import Audio, DialogueEvent, Issue, Resolution


class MicrophoneCheck(unittest.TestCase):
    def test_a_file_stands_in_for_the_microphone_and_its_yes_is_heard(self) -> None:
        chunks: List[Audio] = []
        stamps: List[float] = []
        resolutions: List[Resolution] = []
        lines: List[DialogueEvent] = []
        rospy.Service("/pick_place/hold", SetBool, lambda request: SetBoolResponse(success=True, message=""))
        rospy.Subscriber("/hrc/audio", Audio, lambda msg: (chunks.append(msg), stamps.append(rospy.get_time())))
        rospy.Subscriber("/hrc/resolution", Resolution, resolutions.append)
        rospy.Subscriber("/hrc/dialogue", DialogueEvent, lines.append)
        issue_pub = rospy.Publisher("/hrc/issue", Issue, queue_size=5, latch=True)
        deadline = rospy.get_time() + 20.0
        while len(chunks) < 30 and rospy.get_time() < deadline:
            rospy.sleep(0.1)
        self.assertGreaterEqual(len(chunks), 30, "no audio on /hrc/audio")
        self.assertTrue(all(c.sample_rate == 16000 and len(c.samples) == 1600 for c in chunks))
        rate = (len(stamps) - 1) / (stamps[-1] - stamps[0])
        self.assertTrue(7.0 < rate < 13.0, "audio at %.1f chunks/s, expected 10" % rate)
        issue_pub.publish(Issue(id="robot-1", node="cup", object="cup", other_node="cup", other_object="cup",
                                agents=["robot", "human"], kind="collision"))
        deadline = rospy.get_time() + 30.0
        while not resolutions and rospy.get_time() < deadline:
            rospy.sleep(0.1)
        self.assertEqual([(r.node, r.winner, r.heard) for r in resolutions], [("cup", "robot", "yes")],
                         "lines: %r" % lines)


if __name__ == "__main__":
    rospy.init_node("microphone_check")
    rostest.rosrun("hrc_tree", "microphone_check", MicrophoneCheck, sys.argv)
