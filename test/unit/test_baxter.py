"""hrc_tree.sim.baxter: the package's Baxter model against Rethink's, self-collision filter, gravity
hold, joint states, IK and the grippers."""

import math
import os

import numpy as np
import pytest

p = pytest.importorskip("pybullet")

from hrc_tree.sim.baxter import (ARM_JOINTS, ARMS, GRIPPER_FRAME, GRIPPER_JOINTS, HEAD_JOINT,  # noqa: E402
                                 JOINT_STATE_NAMES, Baxter, Kinematics, find_urdf, package_urdf)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REFERENCE = os.path.join(ROOT, "..", "shared", "reference", "baxter_description", "urdf", "baxter.urdf")
DT = 1.0 / 240.0
# The frames compared with the reference, besides the movable joints' child links.
FRAMES = ("head_camera", "left_hand", "right_hand", "left_gripper_base", "right_gripper_base",
          "left_gripper", "right_gripper", "left_hand_camera", "right_hand_camera")


def down(yaw: float = 0.0):
    """Gripper pointing down (rotation pi about x), turned by `yaw`."""
    return p.getQuaternionFromEuler((math.pi, 0.0, yaw))


def angle(a, b) -> float:
    x, y, z, w = p.getDifferenceQuaternion(a, b)
    return 2.0 * math.atan2(math.sqrt(x * x + y * y + z * z), abs(w))


def rest_targets(robot: Baxter):
    return {joint: q for arm in ARMS for joint, q in zip(ARM_JOINTS[arm], robot.rest_pose[arm])}


@pytest.fixture()
def world():
    client = p.connect(p.DIRECT)
    p.setGravity(0, 0, -9.81, physicsClientId=client)
    p.setTimeStep(DT, physicsClientId=client)
    yield client
    p.disconnect(client)


@pytest.fixture(scope="module")
def kinematics():
    solver = Kinematics(package_urdf(), (0.0, 0.0, 0.0))
    yield solver
    solver.close()


def step(client: int, seconds: float) -> None:
    for _ in range(int(round(seconds / DT))):
        p.stepSimulation(physicsClientId=client)


# ---------------------------------------------------------------- the model


def test_model_matches_rethinks_kinematics():
    if not os.path.isfile(REFERENCE):
        pytest.skip("no reference baxter_description at %s" % REFERENCE)
    ours, theirs = Kinematics(package_urdf(), (0, 0, 0)), Kinematics(REFERENCE, (0, 0, 0))
    try:
        checked = [HEAD_JOINT] + [j for arm in ARMS for j in ARM_JOINTS[arm] + GRIPPER_JOINTS[arm]]
        assert sorted(ours.limits) == sorted(theirs.limits) == sorted(checked)
        for joint in checked:
            assert ours.limits[joint] == theirs.limits[joint], joint
        moved = {p.getJointInfo(ours.body, ours.joint_index[j], physicsClientId=ours.client)[12].decode()
                 for j in checked}
        frames = sorted(set(FRAMES) | moved)
        rng = np.random.default_rng(7)
        worst = [0.0, 0.0]
        for _ in range(200):
            q = {j: rng.uniform(ours.limits[j][0], ours.limits[j][1]) for j in checked}
            poses = []
            for model in (ours, theirs):
                for joint, value in q.items():
                    p.resetJointState(model.body, model.joint_index[joint], value,
                                      physicsClientId=model.client)
                poses.append([p.getLinkState(model.body, model.link_index[f], computeForwardKinematics=True,
                                             physicsClientId=model.client)[4:6] for f in frames])
            for frame, a, b in zip(frames, *poses):
                distance, turn = float(np.linalg.norm(np.subtract(a[0], b[0]))), angle(a[1], b[1])
                assert distance < 1e-3 and turn < 1e-3, frame
                worst = [max(worst[0], distance), max(worst[1], turn)]
        print("worst frame difference: %.1e m, %.1e rad" % tuple(worst))
    finally:
        ours.close()
        theirs.close()


def test_gripper_opening_is_the_real_one(world):
    """The inner faces of the long finger boxes: 18 mm apart closed, 59.7 mm open."""
    robot = Baxter(world, package_urdf(), (0, 0, 0))

    def gap(arm):
        inner = []
        g_pos, g_orn = robot.link_pose(GRIPPER_FRAME[arm])
        to_gripper = p.invertTransform(g_pos, g_orn)
        for joint in GRIPPER_JOINTS[arm]:
            link = robot.joint_index[joint]
            shapes = p.getCollisionShapeData(robot.body, link, physicsClientId=world)
            shape = max(shapes, key=lambda s: s[3][2])          # the long box
            com = p.getLinkState(robot.body, link, computeForwardKinematics=True, physicsClientId=world)[:2]
            centre = p.multiplyTransforms(*to_gripper, *p.multiplyTransforms(*com, shape[5], shape[6]))[0]
            inner.append((centre[1], shape[3][1] / 2))
        (y_l, half_l), (y_r, half_r) = sorted(inner)
        return (y_r - half_r) - (y_l + half_l)

    for arm in ARMS:
        for joint in GRIPPER_JOINTS[arm]:
            p.resetJointState(robot.body, robot.joint_index[joint], 0.0, physicsClientId=world)
        assert robot.gripper_opening(arm) == pytest.approx(0.0)
        assert gap(arm) == pytest.approx(0.018, abs=5e-4)
        for joint in GRIPPER_JOINTS[arm]:
            lower, upper = robot.limits[joint][:2]
            opened = lower if abs(lower) > abs(upper) else upper
            p.resetJointState(robot.body, robot.joint_index[joint], opened, physicsClientId=world)
        assert robot.gripper_opening(arm) == pytest.approx(1.0)
        assert gap(arm) == pytest.approx(0.0597, abs=5e-4)


def test_find_urdf(tmp_path):
    path, origin = find_urdf("")
    assert origin in ("baxter_description", "hrc_tree") and os.path.isfile(path)
    assert package_urdf().endswith(os.path.join("urdf", "baxter.urdf")) and os.path.isfile(package_urdf())
    mine = tmp_path / "my_baxter.urdf"
    mine.write_text("<robot name='b'/>")
    assert find_urdf(str(mine)) == (str(mine), "param")
    with pytest.raises(ValueError, match="nowhere.urdf"):
        find_urdf(str(tmp_path / "nowhere.urdf"))


def test_find_urdf_prefers_an_official_baxter_description_on_the_package_path(tmp_path, monkeypatch):
    pytest.importorskip("rospkg")
    package = tmp_path / "baxter_description"
    (package / "urdf").mkdir(parents=True)
    (package / "package.xml").write_text(
        "<package format='2'><name>baxter_description</name><version>1.0.0</version>"
        "<description>test</description><maintainer email='a@b.c'>a</maintainer><license>BSD</license></package>")
    (package / "urdf" / "baxter.urdf").write_text("<robot name='baxter'/>")
    monkeypatch.setenv("ROS_PACKAGE_PATH", "%s:%s" % (tmp_path, os.environ.get("ROS_PACKAGE_PATH", "")))
    assert find_urdf("") == (str(package / "urdf" / "baxter.urdf"), "baxter_description")
    mine = tmp_path / "my_baxter.urdf"
    mine.write_text("<robot name='b'/>")
    assert find_urdf(str(mine)) == (str(mine), "param")            # ~urdf still wins


# ---------------------------------------------------------------- the simulated robot


def test_self_collision_filter(world):
    robot = Baxter(world, package_urdf(), (0, 0, 0))
    print("disabled pairs:", robot.disabled_pairs)
    assert 1 <= len(robot.disabled_pairs) <= 20
    assert ("l_gripper_l_finger", "l_gripper_r_finger") in robot.disabled_pairs
    p.stepSimulation(physicsClientId=world)
    assert p.getContactPoints(robot.body, robot.body, physicsClientId=world) == ()
    # the arms still collide with each other: the left forearm across the right one
    robot.reset_arm("left", [-1.2, -0.6, -0.9, 1.4, 0.6, 0.8, -0.4])
    p.performCollisionDetection(physicsClientId=world)
    names = {i: n for n, i in robot.link_index.items()}
    contacts = p.getContactPoints(robot.body, robot.body, physicsClientId=world)
    sides = [{names[c[3]].split("_")[0], names[c[4]].split("_")[0]} for c in contacts]
    assert {"left", "right"} in sides, sides


def test_gravity_hold_and_joint_states(world):
    robot = Baxter(world, package_urdf(), (0, 0, 0))
    for arm in ARMS:
        robot.reset_arm(arm, [0.0] * 7)
        robot.reset_arm(arm, robot.rest_pose[arm])
    robot.hold_position(rest_targets(robot))
    step(world, 2.0)
    for arm in ARMS:
        assert np.max(np.abs(np.subtract(robot.arm_positions(arm), robot.rest_pose[arm]))) < 0.01, arm
        z = robot.link_pose(GRIPPER_FRAME[arm])[0][2]
        assert 0.0 < z < 0.3, "rest pose: grippers just above the base"
    names, positions, velocities, efforts = robot.joint_states()
    assert names == list(JOINT_STATE_NAMES) and len(names) == 19
    assert len(positions) == len(velocities) == len(efforts) == len(names)
    assert np.all(np.isfinite(positions + velocities + efforts))
    effort = dict(zip(names, efforts))
    assert abs(effort["left_s1"]) > 5.0 and abs(effort["right_s1"]) > 5.0
    with pytest.raises(ValueError):
        robot.hold_position({"l_gripper_l_finger_joint": 0.0})


def test_arm_targets_move_the_arm(world):
    robot = Baxter(world, package_urdf(), (0, 0, 0))
    target = [0.3, -0.6, -1.0, 1.6, 0.5, 1.2, -0.3]
    robot.set_arm_targets("left", target)
    step(world, 2.5)      # 0.6 rad at 1.5 rad/s and the settling
    assert np.max(np.abs(np.subtract(robot.arm_positions("left"), target))) < 0.01
    with pytest.raises(ValueError):
        robot.set_arm_targets("left", [0.0] * 6)


def test_grippers_open_and_close(world):
    robot = Baxter(world, package_urdf(), (0, 0, 0))
    for arm in ARMS:
        robot.set_gripper(arm, 0.0)
    step(world, 0.5)
    for arm in ARMS:
        assert robot.gripper_opening(arm) < 0.05
        robot.set_gripper(arm, 1.0)
    step(world, 0.5)
    for arm in ARMS:
        assert robot.gripper_opening(arm) > 0.9
        robot.set_gripper(arm, 0.0)
    step(world, 0.5)
    assert all(robot.gripper_opening(arm) < 0.05 for arm in ARMS)


# ---------------------------------------------------------------- kinematics


def test_ik_round_trip_in_front_of_the_robot(kinematics):
    worst = [0.0, 0.0]
    for arm, side in (("left", 1.0), ("right", -1.0)):
        lower = [kinematics.limits[j][0] for j in ARM_JOINTS[arm]]
        upper = [kinematics.limits[j][1] for j in ARM_JOINTS[arm]]
        for x in (0.5, 0.65, 0.8):
            for y in (0.0, 0.2, 0.4):
                for z in (-0.15, 0.1):
                    target, orientation = (x, side * y, z), down(0.3 * side)
                    q = kinematics.ik(arm, target, orientation)
                    assert q is not None, (arm, target)
                    assert len(q) == 7 and all(lo <= v <= hi for lo, v, hi in zip(lower, q, upper))
                    position, reached = kinematics.fk(arm, q)
                    error = float(np.linalg.norm(np.subtract(position, target)))
                    assert error < 0.01 and angle(reached, orientation) < 0.1
                    worst = [max(worst[0], error), max(worst[1], angle(reached, orientation))]
    print("IK round trip, worst: %.1e m, %.1e rad" % tuple(worst))
    assert kinematics.ik("left", (3.0, 0.0, 0.0), down()) is None
    assert not kinematics.reachable("right", (0.0, -3.0, 0.5), down())


def test_kinematics_matches_the_simulated_robot_on_a_moved_base(world):
    base, orientation = (-0.55, 0.0, 0.10), p.getQuaternionFromEuler((0.0, 0.0, 0.4))
    robot = Baxter(world, package_urdf(), base, orientation)
    solver = Kinematics(package_urdf(), base, orientation)
    try:
        rng = np.random.default_rng(3)
        for arm in ARMS:
            lower = [solver.limits[j][0] for j in ARM_JOINTS[arm]]
            upper = [solver.limits[j][1] for j in ARM_JOINTS[arm]]
            for _ in range(5):
                q = list(rng.uniform(lower, upper))
                robot.reset_arm(arm, q)
                expected = robot.link_pose(GRIPPER_FRAME[arm])
                actual = solver.fk(arm, q)
                assert np.linalg.norm(np.subtract(actual[0], expected[0])) < 1e-6
                assert angle(actual[1], expected[1]) < 1e-6
            # a world-frame IK target in front of the moved robot
            in_front = (0.65, 0.25 if arm == "left" else -0.25, -0.1)
            target = p.multiplyTransforms(base, orientation, in_front, down())
            q = solver.ik(arm, target[0], target[1], seed=robot.rest_pose[arm])
            assert q is not None
            robot.reset_arm(arm, q)
            reached = robot.link_pose(GRIPPER_FRAME[arm])
            assert np.linalg.norm(np.subtract(reached[0], target[0])) < 0.002
            assert angle(reached[1], target[1]) < 0.01
    finally:
        solver.close()
