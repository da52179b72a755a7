"""`static_transform_publisher` node: tf2_ros's static_transform_publisher, with its arguments, for
the ROS installations that do not package it (Debian's ROS 1 ships the tf2_ros library, not its
executables):

    static_transform_publisher x y z yaw pitch roll frame_id child_frame_id
    static_transform_publisher x y z qx qy qz qw frame_id child_frame_id

Publishes the one transform (child_frame_id in frame_id; metres, radians) on /tf_static, latched,
and stays up. launch/calibration.launch runs two of them.
"""

import math
import sys
from typing import List, Optional, Sequence, Tuple

import rospy
import tf2_ros

from hrc_tree.ros import convert

USAGE = ("usage: static_transform_publisher x y z yaw pitch roll frame_id child_frame_id | "
         "x y z qx qy qz qw frame_id child_frame_id")


def quaternion_from_ypr(yaw: float, pitch: float, roll: float) -> Tuple[float, float, float, float]:
    """(x, y, z, w) of the rotation yaw about z, then pitch about y, then roll about x (tf's order)."""
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def parse(args: Sequence[str]) -> Tuple[str, str, Tuple[float, ...], Tuple[float, ...]]:
    """(frame_id, child_frame_id, position, quaternion) of the arguments; ValueError saying what is wrong."""
    if len(args) not in (8, 9):
        raise ValueError("%d arguments (%s)" % (len(args), USAGE))
    try:
        numbers = [float(v) for v in args[:-2]]
    except ValueError:
        raise ValueError("not a number among %s (%s)" % (" ".join(args[:-2]), USAGE)) from None
    if not all(math.isfinite(v) for v in numbers):
        raise ValueError("a number that is not finite among %s" % " ".join(args[:-2]))
    frame, child = args[-2], args[-1]
    if not frame or not child or frame == child:
        raise ValueError("frame_id %r and child_frame_id %r must be two names" % (frame, child))
    if len(numbers) == 6:
        rotation = quaternion_from_ypr(*numbers[3:])
    else:
        norm = math.sqrt(sum(v * v for v in numbers[3:]))
        if norm < 1e-9:
            raise ValueError("the quaternion %s is zero" % " ".join(args[3:7]))
        rotation = tuple(v / norm for v in numbers[3:])
    return frame, child, tuple(numbers[:3]), rotation


class StaticTransform:
    """Broadcasts one static transform."""

    def __init__(self, args: Sequence[str]) -> None:
        frame, child, position, rotation = parse(args)
        self.broadcaster = tf2_ros.StaticTransformBroadcaster()
        self.broadcaster.sendTransform(convert.transform_msg(rospy.Time.now(), frame, child, position, rotation))
        rospy.loginfo("%s: %s in %s at (%.4f, %.4f, %.4f), rotation (%.6f, %.6f, %.6f, %.6f)",
                      rospy.get_name(), child, frame, *position, *rotation)


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree static_transform_publisher x y z (yaw pitch roll | qx qy qz qw) frame child"""
    args = rospy.myargv(argv if argv is not None else sys.argv)[1:]
    return convert.run_node("static_transform_publisher", lambda: StaticTransform(args), argv)


if __name__ == "__main__":
    sys.exit(main())
