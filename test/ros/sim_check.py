#!/usr/bin/env python3
"""rostest of the simulated deployment (test/sim_world.test): baxter_sim, sim_human and the
intention node on the rendered frames.

a) the world's topics: /clock advances, /robot/joint_states carries Baxter's names with position,
   velocity and effort, the camera's frames are non-empty with metric depth, tf and object poses;
b) the person reaches for the cup: the hand gets there within the reach time, Started names the
   cup before the hand reaches it; then, while Baxter places the burger (its red arm moving in the
   camera's view) and the person goes on, the detected hand follows the true one and always lies
   on the person's hand or forearm; a second goal is rejected, hold freezes the joints, the
   burger ends at its goal;
c) bad goals (an unknown object, an object already placed) end with success false and a reason.
"""

import math
import sys
import unittest
from typing import Dict, List, Optional, Tuple

import actionlib
import numpy as np
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PointStamped
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, JointState
from std_msgs.msg import String
from std_srvs.srv import SetBool

from hrc_tree.msg import ObjectPoses, ObjectStatus, PickPlaceAction, PickPlaceGoal
from hrc_tree.sim.baxter import JOINT_STATE_NAMES
from hrc_tree.sim.scene import load_scene

Track = List[Tuple[float, np.ndarray]]


def wait_for(condition, timeout: float, what: str) -> None:
    """Wait (sim time) until condition() or fail naming `what`."""
    deadline = rospy.get_time() + timeout
    while not condition():
        if rospy.is_shutdown() or rospy.get_time() > deadline:
            raise AssertionError("timed out waiting for " + what)
        rospy.sleep(0.02)


def point(msg: PointStamped) -> Tuple[float, np.ndarray]:
    return msg.header.stamp.to_sec(), np.array([msg.point.x, msg.point.y, msg.point.z])


def at(track: Track, t: float) -> Optional[np.ndarray]:
    """The track's position nearest in time to t (within 0.05 s)."""
    if not track:
        return None
    k = int(np.argmin([abs(s - t) for s, _ in track]))
    return track[k][1] if abs(track[k][0] - t) <= 0.05 else None


class SimCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("sim_check")
        cls.scene = load_scene()
        cls.latest: Dict[str, object] = {}
        cls.clock: List[float] = []
        cls.truth: Track = []
        cls.detected: Track = []
        cls.actions: List[Tuple[float, str]] = []
        cls.started: Dict[str, float] = {}
        cls.joints: List[Tuple[float, np.ndarray]] = []
        rospy.Subscriber("/clock", Clock, lambda m: cls.clock.append(m.clock.to_sec()))
        for topic, kind in (("/camera/rgb/image_color", Image), ("/camera/depth_registered/image_raw", Image),
                            ("/camera/rgb/camera_info", CameraInfo), ("/hrc/object_poses", ObjectPoses)):
            rospy.Subscriber(topic, kind, lambda m, t=topic: cls.latest.__setitem__(t, m), queue_size=1)
        rospy.Subscriber("/robot/joint_states", JointState, cls._joints, queue_size=50)
        rospy.Subscriber("/sim/human/hand", PointStamped, lambda m: cls.truth.append(point(m)), queue_size=100)
        rospy.Subscriber("/hrc/hand", PointStamped, lambda m: cls.detected.append(point(m)), queue_size=100)
        rospy.Subscriber("/sim/human/action", String,
                         lambda m: cls.actions.append((rospy.get_time(), m.data)), queue_size=20)
        for name in cls.scene.objects:
            rospy.Subscriber("/hrc/objects/%s/status" % name, ObjectStatus, cls._status, queue_size=20)
        cls.tf = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.tf)
        cls.client = actionlib.SimpleActionClient("pick_place", PickPlaceAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), "no pick_place server"

    @classmethod
    def _joints(cls, msg: JointState) -> None:
        cls.latest["/robot/joint_states"] = msg
        cls.joints.append((msg.header.stamp.to_sec(), np.array(msg.position)))

    @classmethod
    def _status(cls, msg: ObjectStatus) -> None:
        if msg.started and msg.object not in cls.started:
            cls.started[msg.object] = msg.header.stamp.to_sec()

    def test_a_world_topics(self) -> None:
        wait_for(lambda: len(self.clock) > 20 and len(self.latest) == 5, 30.0, "the world's topics")
        self.assertGreater(self.clock[-1], self.clock[0])
        joints = self.latest["/robot/joint_states"]
        self.assertEqual(list(joints.name), list(JOINT_STATE_NAMES))
        for values in (joints.position, joints.velocity, joints.effort):
            self.assertEqual(len(values), len(joints.name))
            self.assertTrue(all(math.isfinite(v) for v in values))
        self.assertGreater(abs(joints.effort[list(joints.name).index("left_s1")]), 0.1)   # holding against gravity
        cam = self.scene.camera
        rgb, depth, info = (self.latest[t] for t in ("/camera/rgb/image_color", "/camera/depth_registered/image_raw",
                                                     "/camera/rgb/camera_info"))
        self.assertEqual((rgb.encoding, rgb.width, rgb.height), ("bgr8", cam.width, cam.height))
        self.assertGreater(np.frombuffer(rgb.data, np.uint8).std(), 10.0)
        self.assertEqual(depth.encoding, "16UC1")
        mm = np.frombuffer(depth.data, np.uint16)
        self.assertGreater((mm > 0).mean(), 0.3)
        self.assertTrue(500 <= np.median(mm[mm > 0]) <= 4000)          # metric: millimetres of a Kinect's range
        self.assertGreater(info.K[0], 0.0)
        self.assertEqual(info.header.frame_id, rgb.header.frame_id)
        for parent, child in (("table", "base"), ("table", cam.frame), ("table", "left_gripper"),
                              ("table", "right_gripper")):
            self.tf.lookup_transform(parent, child, rospy.Time(0), rospy.Duration(5.0))
        base = self.tf.lookup_transform("table", "base", rospy.Time(0)).transform.translation
        self.assertAlmostEqual(base.x, self.scene.robot.base[0], places=3)
        poses = self.latest["/hrc/object_poses"]
        self.assertEqual(sorted(poses.names), sorted(self.scene.objects))

    def test_b_reach_intention_and_pick_place(self) -> None:
        wait_for(lambda: any(a.startswith("reach cup") for _, a in self.actions), 30.0, "the person's reach")
        reach_at = next(t for t, a in self.actions if a.startswith("reach cup"))
        cup = np.array(self.scene.objects["cup"].start)

        def near() -> Optional[float]:
            return next((t for t, p in self.truth if t >= reach_at and np.linalg.norm(p[:2] - cup[:2]) < 0.08), None)
        wait_for(lambda: near() is not None, 5.0, "the hand at the cup")
        self.assertLessEqual(near() - reach_at, 1.6)                     # a reach of 1-1.5 s
        wait_for(lambda: any(a.startswith("grasp cup") for _, a in self.actions), 5.0, "the grasp")
        grasp_at = next(t for t, a in self.actions if a.startswith("grasp cup"))
        wait_for(lambda: "cup" in self.started, 5.0, "Started(cup)")
        rospy.loginfo("sim_check: Started(cup) at %.0f%% of the reach", 100 * (self.started["cup"] - reach_at)
                      / (grasp_at - reach_at))
        self.assertLess(self.started["cup"], grasp_at, "Started(cup) only once the hand had reached the cup")
        early = [o for o, t in self.started.items() if o != "cup" and t < grasp_at]
        self.assertEqual(early, [], "Started for another object during the cup's reach")

        # Baxter's red arm now moves in the camera's view while the person goes on (the teapot)
        arm_from = rospy.get_time()
        self.client.send_goal(PickPlaceGoal(object="burger", use_goal_pose=True))
        wait_for(lambda: self.client.get_state() == GoalStatus.ACTIVE, 10.0, "the burger goal accepted")
        second = actionlib.SimpleActionClient("pick_place", PickPlaceAction)
        second.wait_for_server(rospy.Duration(5.0))
        second.send_goal(PickPlaceGoal(object="apple", use_goal_pose=True))
        wait_for(lambda: second.get_state() in (GoalStatus.REJECTED, GoalStatus.ABORTED), 10.0,
                 "the second goal refused")
        self.assertIn("busy", second.get_result().reason if second.get_result() else second.get_goal_status_text())

        hold = rospy.ServiceProxy("pick_place/hold", SetBool)
        self.assertTrue(hold(True).success)
        rospy.sleep(0.3)
        t0 = rospy.get_time()
        rospy.sleep(1.0)
        frozen = [q for t, q in self.joints if t >= t0]
        self.assertGreater(len(frozen), 10)
        self.assertLess(np.max(np.abs(frozen[-1] - frozen[0])[1:15]), 0.01, "the arms moved while held")
        self.assertTrue(hold(False).success)

        self.assertTrue(self.client.wait_for_result(rospy.Duration(60.0)), "the burger goal never ended")
        result = self.client.get_result()
        self.assertTrue(result.success, result.reason)
        poses = self.latest["/hrc/object_poses"]
        burger = poses.poses[list(poses.names).index("burger")].position
        goal = self.scene.objects["burger"].goal
        self.assertLess(math.hypot(burger.x - goal[0], burger.y - goal[1]), 0.02)

        pairs = [(p, at(self.truth, t)) for t, p in self.detected if t >= arm_from]
        pairs = [(p, q) for p, q in pairs if q is not None]
        self.assertGreater(len(pairs), 20)
        errors = np.array([np.linalg.norm(p - q) for p, q in pairs])
        on_arm = np.array([self._off_forearm(p, q) for p, q in pairs])
        spread = "errors: median %.3f, 90th percentile %.3f m over %d frames; off the person's arm: max %.3f m" % (
            np.median(errors), np.percentile(errors, 90), len(errors), on_arm.max())
        rospy.loginfo("sim_check: detected hand against the true one: %s", spread)
        # (Baxter's arm hides the hand from the camera for a while: then the visible forearm's end is taken)
        self.assertLess(np.median(errors), 0.04, "the detected hand strays from the true one: " + spread)
        self.assertGreater(np.mean(errors < 0.08), 0.7, "the detected hand strays from the true one: " + spread)
        # when Baxter's arm hides the hand, the end of the visible forearm is taken: still the person
        self.assertLess(on_arm.max(), 0.06, "a detection off the person's hand and forearm (the robot?): " + spread)

    def _off_forearm(self, detected: np.ndarray, hand: np.ndarray) -> float:
        """Distance from a detection to the person's hand-forearm axis (hand to elbow)."""
        human = self.scene.human
        back = np.asarray(human.elbow) - hand
        back /= np.linalg.norm(back)
        length = human.hand_size[0] / 2 + human.forearm_length + 2 * human.forearm_radius
        s = float(np.clip(np.dot(detected - hand, back), -human.hand_size[0] / 2, length))
        return float(np.linalg.norm(detected - (hand + s * back))) - human.forearm_radius

    def test_c_bad_goals_end_with_a_reason(self) -> None:
        for name, why in (("plate", "unknown object"), ("burger", "already at its goal")):
            client = actionlib.SimpleActionClient("pick_place", PickPlaceAction)
            client.wait_for_server(rospy.Duration(5.0))
            client.send_goal(PickPlaceGoal(object=name, use_goal_pose=True))
            self.assertTrue(client.wait_for_result(rospy.Duration(10.0)))
            result = client.get_result()
            self.assertFalse(result.success)
            self.assertIn(why, result.reason)


if __name__ == "__main__":
    rostest.rosrun("hrc_tree", "sim_check", SimCheck, sys.argv)
