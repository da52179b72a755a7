"""hrc_tree.sim.endpoint: the gripper frame's pose in base is forward kinematics, its twist the
pose's rate of change, its wrench the weight of what it holds; hrc_tree.sim.frames: the link
tree that tf carries reproduces every link's pose."""

import numpy as np
import pytest

p = pytest.importorskip("pybullet")

from hrc_tree.sim.baxter import ARM_JOINTS, ARMS, GRIPPER_FRAME, Kinematics  # noqa: E402
from hrc_tree.sim.endpoint import endpoint_state, hand_links  # noqa: E402
from hrc_tree.sim.frames import FrameTree  # noqa: E402
from hrc_tree.pick_place import Motion, down  # noqa: E402
from hrc_tree.sim.scene import load_scene  # noqa: E402
from hrc_tree.sim.world import World  # noqa: E402


@pytest.fixture
def world():
    w = World(load_scene())
    yield w
    w.close()


def angle(a, b):
    x, y, z, w = p.getDifferenceQuaternion(a, b)
    return 2.0 * np.arctan2(np.sqrt(x * x + y * y + z * z), abs(w))


def test_the_endpoint_pose_is_forward_kinematics_in_base(world):
    kinematics = Kinematics(world.urdf, (0.0, 0.0, 0.0))          # the robot alone, base at the origin
    try:
        for arm in ARMS:
            e = endpoint_state(world, arm, hand_links(world.robot, arm))
            position, orientation = kinematics.fk(arm, world.robot.arm_positions(arm))
            assert np.linalg.norm(np.subtract(e.position, position)) < 1e-6
            assert angle(e.orientation, orientation) < 1e-6
            assert np.linalg.norm(e.linear) < 1e-3 and np.linalg.norm(e.force) < 1e-6    # at rest, touching nothing
    finally:
        kinematics.close()


def test_the_twist_is_the_rate_of_change_of_the_pose(world):
    arm = "left"
    hand = hand_links(world.robot, arm)
    q = world.robot.arm_positions(arm)
    q[ARM_JOINTS[arm].index("left_s0")] += 0.5
    world.robot.set_arm_targets(arm, q, max_velocity=0.4)
    for _ in range(60):
        world.step()
    before = endpoint_state(world, arm, hand)
    world.step()
    after = endpoint_state(world, arm, hand)
    numeric = (np.subtract(after.position, before.position)) / world.dt
    assert np.linalg.norm(numeric) > 0.05                                  # it moves
    assert np.linalg.norm(np.subtract(after.linear, numeric)) < 0.05 * np.linalg.norm(numeric)
    assert abs(after.angular[2] - 0.4) < 0.05                              # s0 turns about base's z


def test_holding_the_cup_the_wrench_is_its_weight(world):
    arm, cup = "right", world.scene.objects["cup"]
    target = np.asarray(cup.start) + (0.0, 0.0, cup.grasp_height - Motion().grasp_below)
    q = world.kinematics.ik(arm, target, down(), seed=world.robot.arm_positions(arm))
    world.robot.reset_arm(arm, q)
    grasp = world.grasps[arm]
    grasp.drive(0.0)
    for _ in range(240):
        world.step()
    assert grasp.held == "cup"
    up = world.kinematics.ik(arm, target + (0.0, 0.0, 0.1), down(), seed=q)
    world.robot.set_arm_targets(arm, up, max_velocity=0.5)
    for _ in range(480):
        world.step()
    e = endpoint_state(world, arm, hand_links(world.robot, arm))
    assert np.allclose(e.force, (0.0, 0.0, -cup.mass * 9.81), atol=0.02)


def test_the_link_tree_gives_every_links_pose(world):
    tree = FrameTree(world.robot)
    assert tree.root == "base"
    children = [f.child for f in tree.fixed + tree.moving]
    assert len(children) == len(set(children)) == len(world.robot.link_index) - 1   # one parent each
    assert {GRIPPER_FRAME[a] for a in ARMS} <= set(children)
    assert {f.child for f in tree.moving} >= {"left_lower_shoulder", "head", "l_gripper_l_finger"}
    world.robot.reset_arm("left", [0.3, -0.4, 0.2, 1.2, -0.5, 0.8, 0.1])
    poses = {tree.root: world.base_pose()}
    pending = list(tree.fixed + tree.moving)
    while pending:                                       # compose down the tree from base
        frame = next(f for f in pending if f.parent in poses)
        pending.remove(frame)
        poses[frame.child] = p.multiplyTransforms(*poses[frame.parent], *tree.transform(frame))
    for name in ("left_gripper", "right_gripper", "head_camera", "l_gripper_r_finger"):
        actual = world.robot.link_pose(name)
        assert np.linalg.norm(np.subtract(poses[name][0], actual[0])) < 1e-6, name
        assert angle(poses[name][1], actual[1]) < 1e-6, name
