"""`baxter_sim` node: the tea-table deployment in PyBullet (hrc_tree.sim), on the real robot's topics.

Publishes /clock (sim time), /robot/joint_states (Baxter's names; position, velocity, effort),
/hrc/object_poses (30 Hz), and a Kinect-v1-like RGB-D camera: /camera/rgb/image_color (bgr8),
/camera/depth_registered/image_raw (16UC1 mm, registered to colour: the openni encoding),
/camera/rgb/camera_info. Serves Baxter's own SDK API, as the real robot does
(hrc_tree.ros.baxter_api: /robot/*, the IK service, tf of the robot's links; the robot starts
disabled). The calibration (table -> base, table -> camera) is launch/calibration.launch's.
The simulator keeps the robot and the world, nothing else: pick-and-place is the pick_place
node's, over that API, as on the real robot. The simulated person (sim_human) moves the hand with
/sim/human/hand_command (geometry_msgs/PointStamped) and grasps with /sim/human/grasp
(std_msgs/String: an object, '' to let go); nothing of the robot reads /sim/human/*.

The main loop steps the physics and paces it against the wall clock (the only sleep: pacing
the simulator, not control). Callbacks only enqueue.

Parameters: ~scene (config/scene.yaml), ~gui (false), ~real_time_factor (the scene's, or "max"),
~urdf ("": an official baxter_description when found, else the package's), ~camera (true),
~camera_rate, ~camera_width / ~camera_height (the scene's), ~frame (table), ~joint_state_rate
(100 Hz), ~api_rate (100 Hz: robot/state, endpoint_state, the grippers' and the head's states),
~pose_rate (30 Hz), ~tf_rate (50 Hz: the robot's moving links).
"""

import math
import sys
import time
from dataclasses import replace
from typing import List, Optional, Tuple

import rospy
from cv_bridge import CvBridge
from geometry_msgs.msg import PointStamped
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, JointState
from std_msgs.msg import String

from hrc_tree.msg import ObjectPoses
from hrc_tree.ros import convert, names, plumbing
from hrc_tree.ros.baxter_api import BaxterApi
from hrc_tree.sim.scene import load_scene
from hrc_tree.sim.world import World


class BaxterSim:
    """The world, its publishers and Baxter's API."""

    def __init__(self) -> None:
        scene = load_scene(plumbing.str_param("~scene", ""))
        camera = replace(scene.camera, rate=plumbing.number_param("~camera_rate", scene.camera.rate),
                         width=plumbing.int_param("~camera_width", scene.camera.width),
                         height=plumbing.int_param("~camera_height", scene.camera.height))
        if (camera.width, camera.height) not in ((640, 480), (320, 240)):
            raise ValueError("~camera_width/~camera_height must be 640×480 or 320×240, got %d×%d"
                             % (camera.width, camera.height))
        scene = replace(scene, camera=camera)
        rtf = rospy.get_param("~real_time_factor", scene.physics.real_time_factor)
        if rtf == "max":
            self.rtf = math.inf
        elif isinstance(rtf, (int, float)) and not isinstance(rtf, bool) and rtf > 0:
            self.rtf = float(rtf)
        else:
            raise ValueError("parameter ~real_time_factor must be a number > 0 or \"max\", got %r" % (rtf,))
        self.world = World(scene, gui=plumbing.bool_param("~gui", False), urdf=plumbing.str_param("~urdf", ""))
        self.frame = plumbing.str_param("~frame", "table")
        self.camera_on = plumbing.bool_param("~camera", True)
        self.bridge = CvBridge()
        self.log = plumbing.LogOnce()
        self.inbox = plumbing.Inbox()
        self.schedules = {"clock": plumbing.Schedule(scene.physics.clock_rate),
                          "joints": plumbing.Schedule(plumbing.number_param("~joint_state_rate", 100.0)),
                          "poses": plumbing.Schedule(plumbing.number_param("~pose_rate", 30.0)),
                          "camera": plumbing.Schedule(camera.rate)}
        self.clock_pub = rospy.Publisher("/clock", Clock, queue_size=10)
        self.joints_pub = rospy.Publisher("/robot/joint_states", JointState, queue_size=10)
        self.poses_pub = rospy.Publisher(names.OBJECT_POSES, ObjectPoses, queue_size=10)
        self.rgb_pub = rospy.Publisher("/camera/rgb/image_color", Image, queue_size=2)
        self.depth_pub = rospy.Publisher("/camera/depth_registered/image_raw", Image, queue_size=2)
        self.info_pub = rospy.Publisher("/camera/rgb/camera_info", CameraInfo, queue_size=2)
        self.api = BaxterApi(self.world, self.log, plumbing.number_param("~api_rate", 100.0),
                             plumbing.number_param("~tf_rate", 50.0))
        rospy.Subscriber(names.HUMAN_HAND_COMMAND, PointStamped, lambda m: self.inbox.put(("hand", m)),
                         queue_size=10)
        rospy.Subscriber(names.HUMAN_GRASP, String, lambda m: self.inbox.put(("grasp", m)), queue_size=10)
        rospy.loginfo("baxter_sim: %s (%s), camera %s, real-time factor %s, "
                      "serving Baxter's API (the robot is disabled)",
                      self.world.urdf, self.world.urdf_origin,
                      "%d×%d at %g Hz" % (camera.width, camera.height, camera.rate) if self.camera_on else "off",
                      "max" if math.isinf(self.rtf) else "%g" % self.rtf)

    # ------------------------------------------------------------- the loop

    def spin(self) -> None:
        """Step, publish and pace until shutdown."""
        self.api.publish_static(rospy.Time.from_sec(self.world.time))
        wall0, sim0 = time.monotonic(), self.world.time
        while not rospy.is_shutdown():
            self._drain()
            self.api.control(self.world.time, self.world.dt)
            self.world.step()
            self._publish(self.world.time)
            self.api.publish(self.world.time)
            if not math.isinf(self.rtf):
                ahead = (self.world.time - sim0) / self.rtf - (time.monotonic() - wall0)
                if ahead > 0:
                    time.sleep(ahead)                 # pacing the simulator against the wall clock
                elif ahead < -0.5:                     # fell behind (slow frames): do not try to catch up
                    wall0, sim0 = time.monotonic(), self.world.time
        self.api.close()

    def _drain(self) -> None:
        for what, item in self.inbox.take():
            if what == "hand":
                point = (item.point.x, item.point.y, item.point.z)
                if all(math.isfinite(v) for v in point):
                    self.world.set_hand(point)
                else:
                    self.log.warn("hand-nan", "/sim/human/hand_command with a non-finite point dropped")
            elif what == "grasp":
                if item.data:
                    why = self.world.person_grasp(item.data)
                    if why:
                        self.log.warn("grasp-" + item.data, "/sim/human/grasp %s: %s" % (item.data, why))
                else:
                    self.world.person_release()

    # ------------------------------------------------------------- publishing

    def _publish(self, now: float) -> None:
        stamp = rospy.Time.from_sec(now)
        s = self.schedules
        if s["clock"].due(now):
            self.clock_pub.publish(Clock(clock=stamp))
        if s["joints"].due(now):
            joints, positions, velocities, efforts = self.world.robot.joint_states()
            msg = JointState(name=joints, position=positions, velocity=velocities, effort=efforts)
            msg.header.stamp = stamp
            self.joints_pub.publish(msg)
        if s["poses"].due(now):
            msg = ObjectPoses(names=sorted(self.world.objects))
            msg.header.stamp, msg.header.frame_id = stamp, self.frame
            msg.poses = [convert.pose_msg(*self._resting(name)) for name in msg.names]
            self.poses_pub.publish(msg)
        if self.camera_on and s["camera"].due(now):
            self._publish_camera(stamp)

    def _resting(self, name: str) -> Tuple[Tuple[float, ...], Tuple[float, ...]]:
        """An object's pose as the scene gives positions: the bottom centre, its orientation."""
        _, orientation = self.world.object_pose(name)
        return tuple(self.world.object_resting_position(name)), orientation

    def _publish_camera(self, stamp: rospy.Time) -> None:
        bgr, depth, _ = self.world.render()
        cam = self.world.scene.camera
        rgb_msg = self.bridge.cv2_to_imgmsg(bgr, "bgr8")
        depth_msg = self.bridge.cv2_to_imgmsg(depth, "16UC1")
        info = CameraInfo(width=cam.width, height=cam.height, distortion_model="plumb_bob",
                          D=[0.0] * 5, K=self.world.intrinsics(), R=[1, 0, 0, 0, 1, 0, 0, 0, 1])
        k = info.K
        info.P = [k[0], 0.0, k[2], 0.0, 0.0, k[4], k[5], 0.0, 0.0, 0.0, 1.0, 0.0]
        for msg in (rgb_msg, depth_msg, info):
            msg.header.stamp, msg.header.frame_id = stamp, cam.frame
        self.rgb_pub.publish(rgb_msg)
        self.depth_pub.publish(depth_msg)
        self.info_pub.publish(info)


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree baxter_sim"""
    return plumbing.run_node("baxter_sim", BaxterSim, argv, spin=lambda node: node.spin())


if __name__ == "__main__":
    sys.exit(main())
