#!/usr/bin/env python3
"""The camera's frames for the intention node, relayed from /camera/* to /gated/camera/*, and
stopped for S seconds of ROS time when a test sets /fault/camera_off to S (then reset to 0)."""

import rospy
from sensor_msgs.msg import CameraInfo, Image

TOPICS = (("rgb/image_color", Image), ("depth_registered/image_raw", Image), ("rgb/camera_info", CameraInfo))


def main() -> None:
    rospy.init_node("camera_gate")
    off_until = [0.0]

    def poll(_event: object) -> None:
        seconds = float(rospy.get_param("/fault/camera_off", 0.0))
        if seconds > 0:
            rospy.set_param("/fault/camera_off", 0.0)
            off_until[0] = rospy.get_time() + seconds
            rospy.loginfo("camera_gate: no frames for %.1f s", seconds)

    for name, kind in TOPICS:
        pub = rospy.Publisher("/gated/camera/" + name, kind, queue_size=2)
        rospy.Subscriber("/camera/" + name, kind,
                         lambda msg, pub=pub: pub.publish(msg) if rospy.get_time() >= off_until[0] else None,
                         queue_size=2)
    rospy.Timer(rospy.Duration(0.1), poll)
    rospy.spin()


if __name__ == "__main__":
    main()
