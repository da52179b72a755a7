"""A person's hand paths: minimum-jerk reaches that end beside the object."""

import numpy as np
import pytest

from hrc_tree.reach import HandPath, PersonMotion, ReachStyle, random_reach


def test_path_starts_and_ends_at_its_points_with_the_arc_in_the_middle():
    path = HandPath(np.array([0.5, 0.0, 0.1]), np.array([0.0, 0.2, 0.05]), 1.2, lift=0.1, curve=0.03)
    assert path.at(0.0) == pytest.approx([0.5, 0.0, 0.1])
    assert path.at(1.2) == pytest.approx([0.0, 0.2, 0.05])
    assert path.at(5.0) == pytest.approx([0.0, 0.2, 0.05])     # clipped after the end
    middle = path.at(0.6)
    assert middle[2] == pytest.approx(0.075 + 0.1)               # lifted by the full arc at half time
    speeds = np.linalg.norm(np.diff(path.at(np.linspace(0, 1.2, 121)), axis=0), axis=1)
    assert speeds[0] < 0.05 * speeds.max() and speeds[-1] < 0.05 * speeds.max()   # smooth start and stop
    assert abs(int(np.argmax(speeds)) - 60) <= 6                                    # bell-shaped


def test_random_reaches_end_beside_the_object_within_the_style():
    rng = np.random.default_rng(3)
    style = ReachStyle()
    obj = np.array([-0.15, -0.20, 0.0])
    for _ in range(200):
        path = random_reach(rng, (0.55, 0.0, 0.15), obj, style)
        assert style.duration[0] <= path.duration <= style.duration[1]
        side = np.linalg.norm(path.end[:2] - obj[:2])
        assert style.beside[0] - 1e-9 <= side <= style.beside[1] + 1e-9
        assert style.above[0] <= path.end[2] - obj[2] <= style.above[1]
        assert np.dot(path.end[:2] - obj[:2], np.array([0.55, 0.0]) - obj[:2]) > 0   # on the person's side


def test_carry_aims_the_hand_so_the_object_lands_on_its_goal():
    motion = PersonMotion(np.random.default_rng(0))
    motion.carry_offset = np.array([-0.04, 0.01, -0.05])      # object minus hand at the grasp
    path = motion.plan("carry", (0.1, 0.1, 0.05), (0.0, 0.35, 0.0), 1.5)
    assert path.at(path.duration) + motion.carry_offset == pytest.approx([0.0, 0.35, 0.0])
    still = motion.plan("grasp", (0.1, 0.1, 0.05), (0.3, 0.3, 0.3), 0.5)
    assert still.at(0.25) == pytest.approx([0.1, 0.1, 0.05])
