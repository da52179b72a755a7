"""hrc_tree.ros.static_transform: tf2_ros's static_transform_publisher arguments, parsed."""

import math

import numpy as np
import pytest

pytest.importorskip("rospy")
p = pytest.importorskip("pybullet")

from hrc_tree.ros.static_transform import parse, quaternion_from_ypr  # noqa: E402


def test_yaw_pitch_roll_is_tfs_order():
    for yaw, pitch, roll in ((0.3, 0.0, 0.0), (0.4, -0.7, 1.1), (-2.0, 0.2, -0.4)):
        expected = p.getQuaternionFromEuler((roll, pitch, yaw))          # roll about x, pitch y, yaw z
        got = quaternion_from_ypr(yaw, pitch, roll)
        assert abs(abs(float(np.dot(got, expected))) - 1.0) < 1e-9


def test_both_forms_and_their_mistakes():
    frame, child, position, rotation = parse("1 2 3 0 0 0 table base".split())
    assert (frame, child, position, rotation) == ("table", "base", (1.0, 2.0, 3.0), (0.0, 0.0, 0.0, 1.0))
    _, _, _, rotation = parse("0 0 0 0 0 0 2 a b".split())
    assert rotation == (0.0, 0.0, 0.0, 1.0)                              # normalised
    for args, word in (("1 2 3 a b", "arguments"), ("1 x 3 0 0 0 a b", "not a number"),
                       ("1 2 3 0 0 0 0 a b", "zero"), ("1 2 nan 0 0 0 a b", "finite"), ("1 2 3 0 0 0 a a", "two")):
        with pytest.raises(ValueError, match=word):
            parse(args.split())
    assert math.isclose(parse("0 0 0 1.5 0 0 a b".split())[3][3], math.cos(0.75))
