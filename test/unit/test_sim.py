"""The PyBullet world: the scene's poses are reachable, the pick_place node's plans (run in-process
by DirectArm) place every object, cancel and hold behave, bad requests are refused with a reason,
the camera sees the hand with metric depth."""

import math

import numpy as np
import pytest

pytest.importorskip("pybullet")

from hrc_tree.pick_place import Motion, down  # noqa: E402
from hrc_tree.sim.baxter import ARM_JOINTS, ARMS  # noqa: E402
from hrc_tree.sim.direct_arm import DirectArm  # noqa: E402
from hrc_tree.sim.scene import load_scene  # noqa: E402
from hrc_tree.sim.world import World  # noqa: E402

from conftest import config_path  # noqa: E402


@pytest.fixture(scope="module")
def scene():
    return load_scene(config_path("scene.yaml"))


@pytest.fixture
def world(scene):
    w = World(scene)
    yield w
    w.close()


def run(world, pick, until, limit=60.0):
    """Step until `until()` or `limit` s of sim time; returns the sim time taken."""
    start = world.time
    while not until() and world.time - start < limit:
        pick.update(world.dt)
        world.step()
    return world.time - start


def finish(world, pick, limit=60.0):
    run(world, pick, lambda: pick.job is None, limit)
    return pick.outcome


def test_both_arms_reach_every_start_and_goal(world, scene):
    kin = world.kinematics
    for arm in ARMS:
        for name, obj in scene.objects.items():
            for point in (obj.start, obj.goal):
                target = np.asarray(point) + (0, 0, obj.grasp_height - Motion().grasp_below)
                q = None
                for yaw in (0.0, math.pi / 2, -math.pi / 2):
                    q = kin.ik(arm, target, down(yaw), tolerance=0.01)
                    if q is not None:
                        break
                assert q is not None, "%s arm cannot reach %s at %s" % (arm, name, point)
                position, _ = kin.fk(arm, q)
                assert np.linalg.norm(np.asarray(position) - target) <= 0.01
                for joint, value in zip(ARM_JOINTS[arm], q):
                    lower, upper = world.robot.limits[joint][:2]
                    assert lower - 1e-6 <= value <= upper + 1e-6, joint


@pytest.mark.parametrize("name", ["cup", "teapot", "apple", "burger"])
def test_the_plans_put_each_object_on_its_goal_upright(world, scene, name):
    pick = DirectArm(world)
    assert pick.start(name) == ""
    phases = set()
    run(world, pick, lambda: (phases.add(pick.phase), pick.job is None)[1])
    assert pick.outcome == "", pick.outcome
    assert {"approach", "descend", "grasp", "lift", "carry", "place", "release", "retreat", "home"} <= phases
    rest = world.object_resting_position(name)
    assert np.linalg.norm(rest[:2] - np.asarray(scene.objects[name].goal[:2])) <= 0.02
    assert abs(rest[2]) < 0.01 and world.upright(name)
    assert not world.robot_holds(name)
    assert pick.start(name).endswith("already at its goal")


def test_cancel_before_the_grasp_retreats_and_leaves_the_object(world, scene):
    pick = DirectArm(world)
    assert pick.start("cup") == ""
    arm = pick.arm
    run(world, pick, lambda: pick.phase == "descend")
    pick.cancel()
    assert finish(world, pick) == "cancelled"
    rest = world.object_resting_position("cup")
    assert np.linalg.norm(rest[:2] - np.asarray(scene.objects["cup"].start[:2])) < 0.01
    assert world.upright("cup")
    home, _ = world.robot.link_pose("%s_gripper" % arm)
    base = np.asarray(world.base_pose()[0])
    assert np.linalg.norm(np.asarray(home) - base - Motion().home_position(arm)) < 0.02


def test_cancel_after_the_grasp_puts_the_object_back_then_retreats(world, scene):
    pick = DirectArm(world)
    assert pick.start("apple") == ""
    arm = pick.arm
    run(world, pick, lambda: pick.phase == "carry")
    assert world.robot_holds("apple")
    pick.cancel()
    assert finish(world, pick) == "cancelled"
    assert not world.robot_holds("apple")
    rest = world.object_resting_position("apple")
    assert abs(rest[2]) < 0.01 and np.linalg.norm(rest[:2] - np.asarray(scene.objects["apple"].start[:2])) < 0.03
    gripper, _ = world.robot.link_pose("%s_gripper" % arm)
    assert np.linalg.norm(np.asarray(gripper) - rest) > 0.10                   # the arm went away


def test_hold_freezes_the_joints_and_resume_finishes(world):
    pick = DirectArm(world)
    assert pick.start("burger") == ""
    arm = pick.arm
    run(world, pick, lambda: pick.phase == "approach" and pick.job.run.elapsed > 0.5)
    pick.hold(True)
    run(world, pick, lambda: False, limit=0.3)                                 # let it stop
    before = np.asarray(world.robot.arm_positions(arm))
    run(world, pick, lambda: False, limit=2.0)
    assert np.max(np.abs(np.asarray(world.robot.arm_positions(arm)) - before)) < 0.01
    assert pick.phase == "approach"
    pick.hold(False)
    assert finish(world, pick) == ""


def test_bad_requests_are_refused_with_a_reason(world):
    pick = DirectArm(world)
    assert "unknown object 'plate'" in pick.start("plate")
    assert "unknown arm" in pick.start("cup", arm="middle")
    assert "not on the table" in pick.start("cup", place=(2.0, 0.0, 0.0))
    assert pick.start("cup") == ""
    assert pick.start("apple").startswith("busy with cup")
    world.person_grasp("teapot")
    assert "someone holds it" in DirectArm(world).start("teapot")


def test_closing_on_nothing_is_missed_and_the_arm_goes_home(world, scene):
    pick = DirectArm(world)
    assert pick.start("cup") == ""
    run(world, pick, lambda: pick.phase == "grasp")
    world.person_grasp("cup")                                                  # taken from under the fingers
    outcome = finish(world, pick)
    assert outcome.startswith("cup: missed"), outcome
    assert not world.robot_holds("cup")


def test_the_camera_sees_the_hand_at_the_cup_with_metric_depth(world, scene):
    cam = scene.camera
    cup = np.asarray(scene.objects["cup"].start) + (0.05, 0.0, 0.05)
    world.set_hand(cup)
    world.step()
    bgr, depth, segmentation = world.render()
    assert bgr.shape == (cam.height, cam.width, 3) and depth.dtype == np.uint16
    assert bgr.std() > 10 and (depth > 0).mean() > 0.3          # the table, the robot, the objects
    hand = segmentation == world.hand
    assert hand.sum() > 100                                                    # visible
    expected = np.linalg.norm(world.camera_to_table[:3, :3].T @ (cup - world.camera_to_table[:3, 3]))
    measured = np.median(depth[hand]) / 1000.0
    assert abs(measured - expected) < 0.08           # z-depth of the hand's surface, near its centre's range


def test_at_rest_the_robot_touches_neither_the_table_nor_the_objects(world):
    import pybullet as p
    for _ in range(48):
        world.step()
    for body in [world.table] + list(world.objects.values()):
        assert not p.getContactPoints(world.robot.body, body, physicsClientId=world.client)
