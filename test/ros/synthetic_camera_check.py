#!/usr/bin/env python3
"""rostest of the intention node on synthetic Kinect-like frames, with the human model's task_tree.

Renders, at 30 Hz: the table top (depth from the camera's rays), a skin-coloured hand and a red blob
on the robot's side of the table (outside the workspace, like Baxter's arm). (a) The hand rests for
1 s at a place of its own (no home zone), then reaches for the cup with a minimum-jerk profile
(1.3 s, lifted, ending beside it); among the frames, one shorter than its rows and one whose camera
matrix is not finite, skipped with a reason. Checks from /hrc/hand and /hrc/objects/*/status: the hand is found
where it is, never at the red blob, and Started names the cup, and nothing else, before the hand
reaches it. (b) The hand rests beside the cup, then leaves it (the cup stays where it is) for the
teapot: the cup's Started is withdrawn (not Done), the teapot is Started, and the human model's tree
(/hrc/human/tree_status) goes from the cup WORKING to the cup ACTIVE and the teapot WORKING. (c) The
hand carries the teapot to its goal (its pose on /hrc/object_poses moves with the hand): Done, the
human model's teapot DONE, and the node's ~person_file holds the reach it learned. (d) The hand goes
back to rest and reaches for the cup again; once the cup is Started it stops (the person listens to
the robot's question: an Issue on the cup, repeated every second, after a forged one that names the
wrong object, dropped and logged once): the cup stays Started and the human model's cup WORKING long
after withdraw_after; once the Resolution leaves the cup to the person, who stays still, the Started
is withdrawn withdraw_after later, not at once.
"""

import math
import os
import sys
import time
import unittest
from typing import Callable, Dict, List, Optional, Tuple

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
from hrc_tree.msg import Issue, ObjectPoses, ObjectStatus, Resolution, TreeStatus
from rosgraph_msgs.msg import Log
from hrc_tree.person import PersonModel
from hrc_tree.task_file import load_tree

W, H, F = 640, 480, 525.0                 # Kinect v1
CAMERA_AT = np.array([1.3, 0.0, 0.9])            # on the human's side, above the table
REST = np.array([0.5, 0.12, 0.13])               # where this person rests the hand (no home zone)
RED_BLOB = np.array([-0.85, 0.25, 0.25])          # robot side: outside the workspace box
REST_S, REACH_S = 1.0, 1.3
HOLD_S, LEAVE_S = 1.0, 1.2                        # (b): beside the cup, then on to the teapot
CARRY_S = 1.0                                     # (c): the teapot to its goal
BACK_S, LISTEN_S, AFTER_S = 1.0, 3.5, 3.0         # (d): back to REST; still with the question; after it
WITHDRAW_AFTER = 1.5                              # config/intention.yaml


def min_jerk(s: float) -> float:
    s = min(1.0, max(0.0, s))
    return 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5


def hand_at(t: float, cup: np.ndarray) -> np.ndarray:
    """(a): rest, then a lifted minimum-jerk reach ending 5 cm beside the cup."""
    end = cup + np.array([0.05, 0.0, 0.06])
    m = min_jerk((t - REST_S) / REACH_S)
    return REST + (end - REST) * m + np.array([0.0, 0.03 * math.sin(math.pi * m), 0.12 * math.sin(math.pi * m)])


def leaving_at(t: float, cup: np.ndarray, teapot: np.ndarray) -> np.ndarray:
    """(b): beside the cup, then over to the teapot, stopping short of it (the cup stays)."""
    start = cup + np.array([0.05, 0.0, 0.06])
    end = teapot + np.array([-0.05, 0.0, 0.06])
    m = min_jerk((t - HOLD_S) / LEAVE_S)
    return start + (end - start) * m + np.array([0.0, 0.0, 0.08 * math.sin(math.pi * m)])


def back_and_reach_at(t: float, start: np.ndarray, cup: np.ndarray) -> np.ndarray:
    """(d): from where (c) ended back to REST, a rest there, then (a)'s reach for the cup."""
    if t < BACK_S:
        lift = np.array([0.0, 0.0, 0.05 * math.sin(math.pi * t / BACK_S)])
        return start + (REST - start) * min_jerk(t / BACK_S) + lift
    return hand_at(t - BACK_S, cup)


def carrying_at(t: float, teapot: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """(c): from beside the teapot (where (b) ended) to beside its goal, holding it."""
    start = teapot + np.array([-0.05, 0.0, 0.06])
    m = min_jerk((t - 0.3) / CARRY_S)
    return start + (goal - teapot) * m + np.array([0.0, 0.0, 0.06 * math.sin(math.pi * m)])


class SyntheticCameraCheck(unittest.TestCase):
    """Both phases run in one node's life, (a) then (b)."""

    @classmethod
    def setUpClass(cls) -> None:
        cls.tree = load_tree(config_file("tea_table.yaml"))
        cls.pose = look_at(CAMERA_AT, np.array([0.1, 0.0, 0.0]))
        cls.camera = CameraModel(F, F, W / 2.0, H / 2.0, W, H, cls.pose)
        cls.bridge = CvBridge()
        cls.seen: List[Tuple[float, np.ndarray]] = []
        cls.events: List[Tuple[float, str, bool, bool]] = []     # (t, object, started, done) on changes
        cls.last: Dict[str, ObjectStatus] = {}
        cls.human: List[Tuple[float, Dict[str, str]]] = []       # the human model's leaf states
        cls.warnings: List[str] = []                              # the intention node's
        cls.last_hand = REST
        rospy.Subscriber("/rosout", Log, lambda m: cls.warnings.append(m.msg)
                         if m.name == "/intention" and m.level == Log.WARN else None)
        rospy.Subscriber("/hrc/hand", PointStamped, lambda m: cls.seen.append(
            (m.header.stamp.to_sec(), np.array([m.point.x, m.point.y, m.point.z]))))

        def status(msg: ObjectStatus) -> None:
            old = cls.last.get(msg.object)
            if old is None or (old.started, old.done) != (msg.started, msg.done):
                cls.events.append((msg.header.stamp.to_sec(), msg.object, msg.started, msg.done))
            cls.last[msg.object] = msg
        for name in cls.tree.objects:
            rospy.Subscriber("/hrc/objects/%s/status" % name, ObjectStatus, status)
        rospy.Subscriber("/hrc/human/tree_status", TreeStatus, lambda m: cls.human.append(
            (rospy.get_time(), {n.name: n.state for n in m.nodes})))
        cls.rgb_pub = rospy.Publisher("/camera/rgb/image_color", Image, queue_size=5)
        cls.depth_pub = rospy.Publisher("/camera/depth_registered/image_raw", Image, queue_size=5)
        cls.info_pub = rospy.Publisher("/camera/rgb/camera_info", CameraInfo, queue_size=5)
        cls.poses_pub = rospy.Publisher("/hrc/object_poses", ObjectPoses, queue_size=5)
        cls.issue_pub = rospy.Publisher("/hrc/issue", Issue, queue_size=5, latch=True)
        cls.resolution_pub = rospy.Publisher("/hrc/resolution", Resolution, queue_size=5)
        cls.tf = tf2_ros.StaticTransformBroadcaster()
        pose = cls.pose
        tf = cls.tf
        t = TransformStamped()
        t.header.frame_id, t.child_frame_id = "table", "camera_rgb_optical_frame"
        t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = pose[:3, 3]
        w = math.sqrt(max(1e-12, 1 + pose[0, 0] + pose[1, 1] + pose[2, 2])) / 2
        t.transform.rotation.w = w
        t.transform.rotation.x = (pose[2, 1] - pose[1, 2]) / (4 * w)
        t.transform.rotation.y = (pose[0, 2] - pose[2, 0]) / (4 * w)
        t.transform.rotation.z = (pose[1, 0] - pose[0, 1]) / (4 * w)
        tf.sendTransform(t)
        coefficients = cls.camera.table_coefficients()
        cls.table_depth = (-pose[2, 3] / coefficients[2]).astype(np.float32)     # rays hit z = 0
        cls.table_depth[~np.isfinite(cls.table_depth) | (cls.table_depth <= 0)] = 0.0
        rospy.sleep(1.0)                                  # let the nodes connect (a test's wait)

    def play(self, path, seconds: float, moved=None, until: Optional[Callable[[], bool]] = None,
             each: Optional[Callable[[float], None]] = None, lockstep: bool = False) -> float:
        """Render and publish frames of the hand at path(t) for `seconds` at 30 Hz (or until until()
        is true), the objects at their starts but those moved(t) returns, each(t) called before
        each frame; the start time. The last hand drawn is left in last_hand. `lockstep`: each frame
        waits (up to 1 s) for the node's statuses of the one before, so that until() sees what the
        node made of the last hand drawn, however loaded the machine is."""
        camera, bridge, tree = self.camera, self.bridge, self.tree
        start = rospy.get_time()
        rate = rospy.Rate(30)
        while not rospy.is_shutdown() and rospy.get_time() - start < seconds and not (until and until()):
            now = rospy.get_time()
            if each is not None:
                each(now - start)
            hand = path(now - start)
            type(self).last_hand = hand
            bgr = np.full((H, W, 3), (90, 90, 90), np.uint8)
            depth = self.table_depth.copy()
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
            where = moved(now - start) if moved is not None else {}
            for name, p in zip(poses.names, poses.poses):
                p.position.x, p.position.y, p.position.z = where.get(name, tree.objects[name].start)
                p.orientation.w = 1.0
            self.poses_pub.publish(poses)
            self.rgb_pub.publish(images[0])
            self.depth_pub.publish(images[1])
            self.info_pub.publish(images[2])
            if lockstep:
                self.wait_statuses(stamp.to_sec())
            rate.sleep()
        return start

    def wait_statuses(self, stamp: float, timeout: float = 1.0) -> None:
        """Wait until the node has published its statuses of the frame stamped `stamp` (a test's wait)."""
        deadline = time.monotonic() + timeout
        while not rospy.is_shutdown() and time.monotonic() < deadline and \
                max([m.header.stamp.to_sec() for m in list(self.last.values())] or [0.0]) < stamp - 1e-6:
            time.sleep(0.002)

    def human_state(self, leaf: str, since: float) -> List[str]:
        """The human model's states of `leaf` since `since`, without repeats."""
        out: List[str] = []
        for t, states in self.human:
            if t >= since and (not out or out[-1] != states.get(leaf)):
                out.append(states.get(leaf, "?"))
        return out

    def broken_frames(self, t: float) -> None:
        """In the first second of (a), a frame whose colour image is shorter than its rows say, then
        one with a camera matrix that is not finite, each alone for 0.15 s (the node takes the
        newest frame at its tick): dropped with a reason."""
        size = CameraInfo(width=W, height=H, K=[F, 0, W / 2.0, 0, F, H / 2.0, 0, 0, 1])
        rgb = self.bridge.cv2_to_imgmsg(np.zeros((H, W, 3), np.uint8), "bgr8")
        if t > 0.5 and self.broken == 0:
            rgb.data = rgb.data[:W * 3 * 10]                      # 10 rows of 480
        elif t > 0.8 and self.broken == 1:
            size.K = [float("nan")] + list(size.K[1:])
        else:
            return
        type(self).broken += 1
        depth = self.bridge.cv2_to_imgmsg(self.table_depth, "32FC1")
        for msg in (rgb, depth, size):
            msg.header.stamp, msg.header.frame_id = rospy.Time.now(), "camera_rgb_optical_frame"
        self.rgb_pub.publish(rgb)
        self.depth_pub.publish(depth)
        self.info_pub.publish(size)
        rospy.sleep(0.15)

    broken = 0

    def test_a_started_names_the_cup_before_the_hand_reaches_it(self) -> None:
        cup = np.array(self.tree.objects["cup"].start)
        start = self.play(lambda t: hand_at(t, cup), REST_S + REACH_S + 1.0, each=self.broken_frames)
        skipped = [w for w in self.warnings if "frame skipped" in w]
        self.assertTrue(any("image data short" in w for w in skipped), "the short frame: %r" % skipped)
        self.assertTrue(any("finite" in w for w in skipped), "the camera matrix: %r" % skipped)
        seen = self.seen
        self.assertGreater(len(seen), 30, "the hand was hardly seen")
        for stamp, position in seen:
            truth = hand_at(stamp - start, cup)
            self.assertLess(np.linalg.norm(position[:2] - truth[:2]), 0.04, "hand at %s, truly %s" % (position, truth))
            self.assertGreater(np.linalg.norm(position - RED_BLOB), 0.3, "the red blob was taken for the hand")
        started = [(t, obj) for t, obj, on, _ in self.events if on]
        self.assertEqual([obj for _, obj in started], ["cup"], "Started: %r; last statuses %r" % (
            started, {k: (v.chance, v.sim_score) for k, v in self.last.items()}))
        self.assertLess(started[0][0] - start, REST_S + REACH_S, "Started came after the hand reached the cup")
        print("Started(cup) at %.0f %% of the reach" % (100 * (started[0][0] - start - REST_S) / REACH_S))
        rospy.sleep(0.3)
        self.assertEqual(self.human_state("cup", start)[-1], "WORKING")

    def test_b_leaving_the_cup_without_it_withdraws_it_and_the_teapot_is_started(self) -> None:
        cup = np.array(self.tree.objects["cup"].start)
        teapot = np.array(self.tree.objects["teapot"].start)
        start = self.play(lambda t: leaving_at(t, cup, teapot), HOLD_S + LEAVE_S + 1.0)
        rospy.sleep(0.3)
        events = [(obj, on, done) for t, obj, on, done in self.events if t >= start]
        self.assertIn(("cup", False, False), events, "the cup's Started was not withdrawn: %r" % events)
        self.assertIn(("teapot", True, False), events, "the teapot was not Started: %r" % events)
        self.assertLess(events.index(("cup", False, False)), events.index(("teapot", True, False)))
        self.assertFalse(self.last["cup"].started or self.last["cup"].done)
        self.assertEqual(self.human_state("cup", start)[-1], "ACTIVE")
        self.assertEqual(self.human_state("teapot", start)[-1], "WORKING")

    def test_c_carrying_the_teapot_to_its_goal_is_done_and_the_person_is_learned(self) -> None:
        teapot = np.array(self.tree.objects["teapot"].start)
        goal = np.array(self.tree.objects["teapot"].goal)
        offset = teapot - carrying_at(0.0, teapot, goal)
        start = self.play(lambda t: carrying_at(t, teapot, goal), 0.3 + CARRY_S + 0.8,
                          moved=lambda t: {"teapot": tuple(carrying_at(t, teapot, goal) + offset)})
        rospy.sleep(0.3)
        events = [(obj, on, done) for t, obj, on, done in self.events if t >= start]
        self.assertIn(("teapot", False, True), events, "the teapot was not Done: %r" % events)
        self.assertEqual(self.human_state("teapot", start)[-1], "DONE")
        path = rospy.get_param("/intention/person_file")
        self.assertTrue(os.path.exists(path), "%s was not written" % path)
        self.assertEqual(PersonModel.load(path).reaches, 1)
        os.unlink(path)

    def issue(self, issue_id: str, other_object: str = "cup") -> Issue:
        msg = Issue(id=issue_id, node="cup", object="cup", other_node="cup", other_object=other_object,
                    agents=["robot", "human"], kind="collision")
        msg.header.stamp = rospy.Time.now()
        return msg

    def test_d_a_person_who_stops_to_listen_keeps_the_started_until_the_question_is_answered(self) -> None:
        cup = np.array(self.tree.objects["cup"].start)
        begin = self.last_hand.copy()
        self.play(lambda t: back_and_reach_at(t, begin, cup), BACK_S + REST_S + REACH_S + 1.0,
                  until=lambda: self.last["cup"].started, lockstep=True)
        self.assertTrue(self.last["cup"].started, "the cup was not Started again")
        frozen = self.last_hand.copy()
        print("(d) the hand stops %.2f m from the cup" % np.linalg.norm(frozen[:2] - cup[:2]))
        self.assertGreater(np.linalg.norm(frozen[:2] - cup[:2]), 0.12, "it stopped where it reached the cup "
                           "(reach_radius): the Started came too late for this check")
        for _ in range(2):       # from the issue sender, but not what the robot can raise: dropped, logged once
            self.issue_pub.publish(self.issue("robot-9-0", other_object="burger"))
        asked = []

        def ask(t: float) -> None:   # the robot's tree: the open question again every second
            if len(asked) <= t:
                self.issue_pub.publish(self.issue("robot-9-1"))
                asked.append(t)
        frozen_at = self.play(lambda t: frozen, LISTEN_S, each=ask)
        events = [(obj, on, done) for t, obj, on, done in self.events if t >= frozen_at]
        self.assertNotIn(("cup", False, False), events, "the cup's Started was withdrawn while the question was open")
        self.assertTrue(self.last["cup"].started)
        self.assertEqual(self.human_state("cup", frozen_at + 0.3), ["WORKING"])
        drops = [w for w in self.warnings if "dropped /hrc/issue" in w]
        self.assertEqual(len(drops), 1, "the forged issue: %r" % drops)
        self.assertIn("other_object", drops[0])
        forged_at = rospy.get_time()    # from the resolution sender, but answering no question asked: dropped
        for issue_id, obj in (("robot-9-7", "cup"), ("robot-9-1", "teapot")):
            forged = Resolution(issue_id=issue_id, node="cup", object=obj, winner="robot", heard="yes")
            forged.header.stamp = rospy.Time.now()
            self.resolution_pub.publish(forged)
        self.play(lambda t: frozen, 0.5)
        self.assertNotIn(("cup", False, False), [(o, on, d) for t, o, on, d in self.events if t >= forged_at],
                         "a forged Resolution for the robot withdrew the cup's Started")
        drops = [w for w in self.warnings if "dropped /hrc/resolution" in w]
        self.assertEqual(len(drops), 2, "the forged resolutions: %r" % drops)
        answer = Resolution(issue_id="robot-9-1", node="cup", object="cup", winner="human", heard="no")
        answer.header.stamp = rospy.Time.now()
        self.resolution_pub.publish(answer)
        answered = rospy.get_time()
        self.play(lambda t: frozen, AFTER_S)
        rospy.sleep(0.3)
        withdrawn = [t for t, obj, on, done in self.events
                     if t >= answered and (obj, on, done) == ("cup", False, False)]
        self.assertTrue(withdrawn, "the cup's Started was not withdrawn after the answer")
        self.assertGreater(withdrawn[0] - answered, WITHDRAW_AFTER - 0.5, "withdrawn at once after the answer")
        self.assertEqual(self.human_state("cup", answered)[-1], "ACTIVE")


if __name__ == "__main__":
    rospy.init_node("synthetic_camera_check")
    rostest.rosrun("hrc_tree", "synthetic_camera_check", SyntheticCameraCheck, sys.argv)
