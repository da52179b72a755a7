#!/usr/bin/env python3
"""rostest of the intention node on synthetic Kinect-like frames (until [C]'s renderer exists).

Renders, at 30 Hz: the table top (depth from the camera's rays), a skin-coloured hand that rests at
home for 1 s, then reaches for the cup with a minimum-jerk profile (1.3 s, lifted, ending beside
it), and a red blob on the robot's side of the table (outside the workspace, like Baxter's arm).
Checks from /hrc/hand and /hrc/objects/*/status: the hand is found where it is, never at the red
blob, and Started names the cup, and nothing else, before the hand reaches it.
"""

import math
import sys
import unittest
from typing import Dict, List, Tuple

import cv2
import numpy as np
import rospy
import rostest
import tf2_ros
from cv_bridge import CvBridge
from geometry_msgs.msg import Pose, PointStamped, TransformStamped
from sensor_msgs.msg import CameraInfo, Image

from hrc_tree.files import config_file
from hrc_tree.geometry import look_at
from hrc_tree.hand import CameraModel
from hrc_tree.msg import ObjectPoses, ObjectStatus
from hrc_tree.task_file import load_tree

W, H, F = 640, 480, 525.0                 # Kinect v1
CAMERA_AT = np.array([1.3, 0.0, 0.9])            # on the human's side, above the table
HOME = np.array([0.55, 0.0, 0.15])
RED_BLOB = np.array([-0.85, 0.25, 0.25])          # robot side: outside the workspace box
REST_S, REACH_S = 1.0, 1.3


def hand_at(t: float, cup: np.ndarray) -> np.ndarray:
    """The hand's path: rest, then a lifted minimum-jerk reach ending 5 cm beside the cup."""
    end = cup + np.array([0.05, 0.0, 0.06])
    s = min(1.0, max(0.0, (t - REST_S) / REACH_S))
    m = 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5
    return HOME + (end - HOME) * m + np.array([0.0, 0.03 * math.sin(math.pi * m), 0.12 * math.sin(math.pi * m)])


class SyntheticCameraCheck(unittest.TestCase):
    def test_started_names_the_cup_before_the_hand_reaches_it(self) -> None:
        tree = load_tree(config_file("tea_table.yaml"))
        cup = np.array(tree.objects["cup"].start)
        pose = look_at(CAMERA_AT, np.array([0.1, 0.0, 0.0]))
        camera = CameraModel(F, F, W / 2.0, H / 2.0, W, H, pose)
        bridge = CvBridge()
        seen: List[Tuple[float, np.ndarray]] = []
        started: Dict[str, float] = {}
        rospy.Subscriber("/hrc/hand", PointStamped, lambda m: seen.append(
            (m.header.stamp.to_sec(), np.array([m.point.x, m.point.y, m.point.z]))))

        last: Dict[str, ObjectStatus] = {}

        def status(msg: ObjectStatus) -> None:
            last[msg.object] = msg
            if msg.started and msg.object not in started:
                started[msg.object] = msg.header.stamp.to_sec()
        for name in tree.objects:
            rospy.Subscriber("/hrc/objects/%s/status" % name, ObjectStatus, status)
        rgb_pub = rospy.Publisher("/camera/rgb/image_color", Image, queue_size=5)
        depth_pub = rospy.Publisher("/camera/depth_registered/image_raw", Image, queue_size=5)
        info_pub = rospy.Publisher("/camera/rgb/camera_info", CameraInfo, queue_size=5)
        poses_pub = rospy.Publisher("/hrc/object_poses", ObjectPoses, queue_size=5)
        tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.frame_id, t.child_frame_id = "table", "camera_rgb_optical_frame"
        t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = pose[:3, 3]
        w = math.sqrt(max(1e-12, 1 + pose[0, 0] + pose[1, 1] + pose[2, 2])) / 2
        t.transform.rotation.w = w
        t.transform.rotation.x = (pose[2, 1] - pose[1, 2]) / (4 * w)
        t.transform.rotation.y = (pose[0, 2] - pose[2, 0]) / (4 * w)
        t.transform.rotation.z = (pose[1, 0] - pose[0, 1]) / (4 * w)
        tf.sendTransform(t)
        coefficients = camera.table_coefficients()
        table_depth = (-pose[2, 3] / coefficients[2]).astype(np.float32)     # rays hit z = 0
        table_depth[~np.isfinite(table_depth) | (table_depth <= 0)] = 0.0
        rospy.sleep(1.0)                                  # let the node connect (a test's wait)
        start = rospy.get_time()
        rate = rospy.Rate(30)
        while not rospy.is_shutdown() and rospy.get_time() - start < REST_S + REACH_S + 1.0:
            now = rospy.get_time()
            hand = hand_at(now - start, cup)
            bgr = np.full((H, W, 3), (90, 90, 90), np.uint8)
            depth = table_depth.copy()
            for point, colour, radius in ((RED_BLOB, (0, 0, 200), 0.07), (hand, (90, 130, 200), 0.045)):
                u, v = camera.project(point[None, :])
                z = float(camera.to_camera(point[None, :])[0, 2])
                r = max(2, int(F * radius / z))
                mask = np.zeros((H, W), np.uint8)
                cv2.circle(mask, (int(u[0]), int(v[0])), r, 255, -1)
                bgr[mask > 0] = colour
                depth[mask > 0] = z
            stamp = rospy.Time.from_sec(now)
            info = CameraInfo(width=W, height=H, K=[F, 0, W / 2.0, 0, F, H / 2.0, 0, 0, 1])
            images = [bridge.cv2_to_imgmsg(bgr, "bgr8"), bridge.cv2_to_imgmsg(depth, "32FC1"), info]
            for msg in images:
                msg.header.stamp, msg.header.frame_id = stamp, "camera_rgb_optical_frame"
            poses = ObjectPoses(names=sorted(tree.objects))
            poses.poses = [Pose() for _ in poses.names]
            for name, p in zip(poses.names, poses.poses):
                p.position.x, p.position.y, p.position.z = tree.objects[name].start
                p.orientation.w = 1.0
            poses_pub.publish(poses)
            rgb_pub.publish(images[0])
            depth_pub.publish(images[1])
            info_pub.publish(images[2])
            rate.sleep()
        self.assertGreater(len(seen), 30, "the hand was hardly seen")
        for stamp, position in seen:
            truth = hand_at(stamp - start, cup)
            self.assertLess(np.linalg.norm(position[:2] - truth[:2]), 0.04, "hand at %s, truly %s" % (position, truth))
            self.assertGreater(np.linalg.norm(position - RED_BLOB), 0.3, "the red blob was taken for the hand")
        self.assertEqual(list(started), ["cup"], "Started: %r; last statuses %r; hand seen first at %s, last at %s" % (
            started, {k: (v.chance, v.sim_score) for k, v in last.items()}, seen[0], seen[-1]))
        self.assertLess(started["cup"] - start, REST_S + REACH_S, "Started came after the hand reached the cup")
        print("Started(cup) at %.0f %% of the reach" % (100 * (started["cup"] - start - REST_S) / REACH_S))


if __name__ == "__main__":
    rospy.init_node("synthetic_camera_check")
    rostest.rosrun("hrc_tree", "synthetic_camera_check", SyntheticCameraCheck, sys.argv)
