"""`intention` node: the robot's view of the human's hand, from camera frames only (paper §3.3).

Subscribes the Kinect-v1 topics (time-synchronised colour, registered depth and camera_info), the
object poses, /hrc/issue (the robot's open questions to the person: while one is open, a person who
stops to listen keeps the Started object it asks about) and /hrc/resolution; publishes /hrc/hand
(table frame), /hrc/objects/<object>/status for every object on every frame, and ~debug_image (the
hand's contour, a red circle on the object once Started, as in the paper's Fig. 3). The synchroniser
callback only keeps the newest frame; a timer processes it, so a slow frame drops frames instead of
queueing them. Bad frames are logged once per cause and skipped; issues and resolutions are checked
against what they claim (hrc_tree.ros.checks; /hrc/senders/issue, /hrc/senders/resolution, /hrc/agents).

Parameters: ~tree (objects; default config/tea_table.yaml), ~config (default config/intention.yaml),
~frame (table), ~agent (human: the person whose questions hold, and whose lost Resolutions withdraw,
their Started object), ~rate (30 Hz),
~rgb (/camera/rgb/image_color), ~depth (/camera/depth_registered/image_raw),
~camera_info (/camera/rgb/camera_info), ~object_poses (/hrc/object_poses), ~slop (0.02 s),
~frame_rate (the camera's Hz, for margin_s; default the config's frame_rate), ~person_file (""):
a YAML file that keeps what was learned of the person's reaches (hrc_tree.person): read at start
(a new person if it does not exist yet), written after every reach learned; "": nothing is kept.
"""

import sys
import threading
from dataclasses import replace
from typing import Any, List, Optional, Tuple

import cv2
import message_filters
import numpy as np
import rospy
import tf2_ros
from cv_bridge import CvBridge, CvBridgeError
from geometry_msgs.msg import PointStamped
from sensor_msgs.msg import CameraInfo, Image

from hrc_tree import hand, intention
from hrc_tree.files import config_file
from hrc_tree.msg import Issue, ObjectPoses, ObjectStatus, Resolution
from hrc_tree.person import PersonModel
from hrc_tree.ros import checks, convert, names, plumbing

Frame = Tuple[Image, Image, CameraInfo]


def matrix(transform: Any) -> np.ndarray:
    """geometry_msgs/Transform -> 4×4 homogeneous matrix."""
    q, t = transform.rotation, transform.translation
    x, y, z, w = q.x, q.y, q.z, q.w
    m = np.eye(4)
    m[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    m[:3, 3] = (t.x, t.y, t.z)
    return m


class IntentionNode:
    """Hand detection and the intention tracker behind the camera topics."""

    def __init__(self) -> None:
        tree = plumbing.tree_param()
        config = plumbing.str_param("~config", "") or config_file("intention.yaml")
        self.hand_config = hand.load_hand_config(config) if config else hand.HandDetectorConfig()
        settings = intention.load_intention_config(config) if config else intention.IntentionConfig()
        if rospy.has_param("~frame_rate"):          # the camera's rate: margin_s counts its frames
            settings = replace(settings, frame_rate=plumbing.number_param("~frame_rate", settings.frame_rate))
        self.person_file = plumbing.str_param("~person_file", "")
        person = PersonModel.load(self.person_file) if self.person_file else PersonModel()
        # (re)started mid-reach: the tracker takes the first hand it sees as where the hand rested
        # and scores the movement from there (no home zone to wait for)
        self.tracker = intention.IntentionTracker(tree.objects, settings, person)
        self.learned = 0
        self.inbound = checks.Inbound("intention")
        self.resolution_senders = checks.senders("resolution")
        self.issue_senders = checks.senders("issue")
        self.tree = tree
        self.run_agents = checks.run_agents()
        self.leaf_objects = {leaf.name: leaf.leaf_object for leaf in tree.leaves}
        self.book = checks.IssueBook(self.leaf_objects)   # the questions to this person: what they may answer
        self.pose_senders = checks.senders("object_poses")
        self.positions = {name: spec.start for name, spec in tree.objects.items()}
        self.frame = plumbing.str_param("~frame", "table")
        self.agent = plumbing.agent_param("~agent", "human")
        self.bridge = CvBridge()
        self.log = plumbing.LogOnce()
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.lock = threading.Lock()
        self.latest: Optional[Frame] = None
        self.poses: Optional[ObjectPoses] = None
        self.resolutions: List[Resolution] = []
        self.issues: List[Issue] = []
        self.frames = self.dropped = 0
        self.hand_pub = rospy.Publisher(names.HAND, PointStamped, queue_size=10)
        self.status_pubs = {name: rospy.Publisher(names.object_status(name), ObjectStatus, queue_size=10)
                            for name in self.tracker.names}
        self.debug_pub = rospy.Publisher("~debug_image", Image, queue_size=2)
        subscribers = [message_filters.Subscriber(plumbing.str_param("~rgb", "/camera/rgb/image_color"), Image),
                       message_filters.Subscriber(plumbing.str_param("~depth", "/camera/depth_registered/image_raw"),
                                                  Image),
                       message_filters.Subscriber(plumbing.str_param("~camera_info", "/camera/rgb/camera_info"),
                                                  CameraInfo)]
        self.sync = message_filters.ApproximateTimeSynchronizer(subscribers, 5, plumbing.number_param("~slop", 0.02))
        self.sync.registerCallback(self._frame)
        rospy.Subscriber(rospy.get_param("~object_poses", names.OBJECT_POSES), ObjectPoses, self._poses,
                         queue_size=5)
        rospy.Subscriber(names.ISSUE, Issue, self._issue, queue_size=10)
        rospy.Subscriber(names.RESOLUTION, Resolution, self._resolution, queue_size=10)
        rate = plumbing.number_param("~rate", 30.0)
        self.timer = rospy.Timer(rospy.Duration(1.0 / rate), plumbing.timer_callback(self._process))
        rospy.loginfo("intention: watching %s for %s (rule %s; %s)", ", ".join(s.name for s in subscribers),
                      ", ".join(self.tracker.names), settings.rule,
                      "person %s: %d reaches learned before" % (self.person_file, person.reaches)
                      if self.person_file else "the person is not kept")

    # ---------------------------------------------------------------- callbacks: keep the newest only

    def _frame(self, rgb: Image, depth: Image, info: CameraInfo) -> None:
        with self.lock:
            if self.latest is not None:
                self.dropped += 1
            self.latest = (rgb, depth, info)

    def _poses(self, msg: ObjectPoses) -> None:
        with self.lock:
            self.poses = msg

    def _issue(self, msg: Issue) -> None:
        with self.lock:
            self.issues.append(msg)

    def _resolution(self, msg: Resolution) -> None:
        with self.lock:
            self.resolutions.append(msg)

    # ---------------------------------------------------------------- processing

    def _process(self, _event: Any) -> None:
        with self.lock:
            frame, self.latest = self.latest, None
            poses, self.poses = self.poses, None
            resolutions, self.resolutions = self.resolutions, []
            issues, self.issues = self.issues, []
        now = rospy.get_time()
        if poses is not None:
            self._update_objects(poses, now)
        for issue in issues:
            self._open_issue(issue, now)
        for msg in resolutions:          # the robot keeps the object: a new episode from here
            if not self.inbound.allowed(names.RESOLUTION, msg, self.resolution_senders):
                continue
            cause, reason = self.book.problem(msg)
            if cause:
                self.inbound.drop(names.RESOLUTION, msg, cause, reason)
                continue
            self.tracker.issue_closed(msg.issue_id, now)
            if msg.winner != self.agent and msg.object == self.tracker.started:
                self.tracker.new_episode(now)
        if frame is None:
            return
        rgb, depth, info = frame
        try:
            for image in (rgb, depth):
                if len(image.data) < image.height * image.step:
                    raise hand.FrameError("image data short: %d bytes for %d rows of %d" % (
                        len(image.data), image.height, image.step))
            bgr = self.bridge.imgmsg_to_cv2(rgb, "bgr8")
            depth_image = self.bridge.imgmsg_to_cv2(depth)
            hand.check_depth_encoding(depth.encoding, depth_image)
            camera = hand.CameraModel.from_camera_info(info.K, info.width, info.height, self._camera_pose(info))
            seen = hand.detect_hand(bgr, depth_image, camera, self.hand_config)
        except (hand.FrameError, CvBridgeError, ValueError, tf2_ros.TransformException) as err:
            cause = str(err).split(":")[0][:60]
            self.log.warn("frame-" + cause, "intention: frame skipped: %s" % err)
            return
        stamp = rgb.header.stamp
        self.frames += 1
        views = self.tracker.update_hand(seen.position_table if seen else None, stamp.to_sec())
        if seen is not None:
            point = PointStamped()
            point.header.stamp, point.header.frame_id = stamp, self.frame
            point.point.x, point.point.y, point.point.z = seen.position_table
            self.hand_pub.publish(point)
        for view in views:
            self.status_pubs[view.object].publish(convert.object_status_msg(view, stamp))
        if self.debug_pub.get_num_connections():
            self.debug_pub.publish(self._debug(bgr, seen, camera, rgb.header))
        if self.tracker.learned != self.learned:
            self.learned = self.tracker.learned
            self._keep_person()

    def _open_issue(self, msg: Issue, now: float) -> None:
        """A question to this person (checked against what it claims): its object's Started holds."""
        if not self.inbound.allowed(names.ISSUE, msg, self.issue_senders):
            return
        cause, reason = checks.issue_problem(msg, self.tree, self.run_agents)
        if cause:
            self.inbound.drop(names.ISSUE, msg, cause, reason)
            return
        if self.agent not in msg.agents:
            return                       # between robots: no question to this person
        self.book.add(msg.id, msg.node, msg.agents)
        leaf = msg.other_node if msg.agents[1] == self.agent else msg.node
        # its stamp (fresh on each repeat; an old one latched before a restart has lapsed), not after now
        self.tracker.issue_open(msg.id, self.leaf_objects[leaf], min(msg.header.stamp.to_sec() or now, now))

    def _keep_person(self) -> None:
        """Write what was learned of the person to ~person_file (a few hundred bytes, rarely)."""
        if not self.person_file:
            return
        try:
            self.tracker.person.save(self.person_file)
        except OSError as err:
            self.log.warn("person-file", "intention: cannot write ~person_file %s (%s): the person is not kept"
                          % (self.person_file, err.strerror or err))

    def _update_objects(self, msg: ObjectPoses, now: float) -> None:
        topic = rospy.resolve_name(rospy.get_param("~object_poses", names.OBJECT_POSES))
        if not self.inbound.poses(topic, msg, self.pose_senders, self.frame):
            return
        positions = {name: (p.position.x, p.position.y, p.position.z) for name, p in zip(msg.names, msg.poses)
                     if name in self.status_pubs}
        try:     # the poses' own stamp: the tracker compares it with the frames' (is the hand seen?)
            self.tracker.update_objects(positions, msg.header.stamp.to_sec() or now)
        except ValueError as err:
            self.log.warn("poses", "intention: object poses dropped: %s" % err)
            return
        self.positions.update(positions)

    def _camera_pose(self, info: CameraInfo) -> np.ndarray:
        """camera_to_table from tf (latest); raises tf2_ros.TransformException when unknown."""
        return matrix(self.buffer.lookup_transform(self.frame, info.header.frame_id, rospy.Time(0)).transform)

    def _debug(self, bgr: np.ndarray, seen: Optional[hand.HandDetection], camera: hand.CameraModel,
               header: Any) -> Image:
        image = bgr.copy()
        if seen is not None:
            cv2.drawContours(image, [seen.contour], -1, (0, 255, 0), 2)
        started = self.tracker.started
        if started is not None:
            u, v = camera.project(np.array([self.positions[started]]))
            cv2.circle(image, (int(u[0]), int(v[0])), 25, (0, 0, 255), 3)
        msg = self.bridge.cv2_to_imgmsg(image, "bgr8")
        msg.header = header
        return msg


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree intention"""
    return plumbing.run_node("intention", IntentionNode, argv)


if __name__ == "__main__":
    sys.exit(main())
