"""hrc_tree.sim.ik_solver: the IK service's seed modes, answers within the joint limits that reach
the pose asked, and bad poses and seeds answered invalid with a reason."""

import math

import numpy as np
import pytest

p = pytest.importorskip("pybullet")

from hrc_tree.sim.baxter import ARM_JOINTS, REST_POSE, package_urdf  # noqa: E402
from hrc_tree.sim.ik_solver import (ORIENTATION_TOLERANCE, POSITION_TOLERANCE, RESULT_INVALID,  # noqa: E402
                                    IkSolver, SeedMode)


@pytest.fixture(scope="module")
def solver():
    s = IkSolver(package_urdf())
    yield s
    s.close()


def named(arm, q):
    return dict(zip(ARM_JOINTS[arm], q))


def poses(solver, arm, count, seed):
    """Reachable poses of a generator other than the solver's: forward kinematics of random joints."""
    kin = solver.kinematics
    lower = [kin.limits[j][0] for j in ARM_JOINTS[arm]]
    upper = [kin.limits[j][1] for j in ARM_JOINTS[arm]]
    rng = np.random.default_rng(seed)
    for _ in range(count):
        q = rng.uniform(lower, upper)
        yield q, kin.fk(arm, q)


def test_auto_answers_reach_the_pose_within_the_limits(solver):
    valid = 0
    for arm in ("left", "right"):
        for _, (position, orientation) in poses(solver, arm, 10, 11):
            answer, ignored = solver.solve(arm, position, orientation, SeedMode.AUTO)
            assert ignored == []
            if not answer.valid:
                assert answer.result_type == RESULT_INVALID and answer.joints == []
                continue
            valid += 1
            assert answer.result_type == SeedMode.NS_MAP                     # no user seed, no current
            kin = solver.kinematics
            for joint, value in zip(ARM_JOINTS[arm], answer.joints):
                assert kin.limits[joint][0] - 1e-9 <= value <= kin.limits[joint][1] + 1e-9
            reached = kin.fk(arm, answer.joints)
            assert np.linalg.norm(np.subtract(reached[0], position)) <= POSITION_TOLERANCE
            x, y, z, w = p.getDifferenceQuaternion(reached[1], orientation)
            assert 2 * math.atan2(math.sqrt(x * x + y * y + z * z), abs(w)) <= ORIENTATION_TOLERANCE
    assert valid >= 16


def test_the_seed_modes_say_which_seed_solved_it(solver):
    arm = "left"
    (q, (position, orientation)), = poses(solver, arm, 1, 3)
    near = named(arm, np.asarray(q) + 0.05)
    answer, _ = solver.solve(arm, position, orientation, SeedMode.USER, user_seed=near)
    assert answer.valid and answer.result_type == SeedMode.USER
    answer, _ = solver.solve(arm, position, orientation, SeedMode.CURRENT, current=near)
    assert answer.valid and answer.result_type == SeedMode.CURRENT
    answer, _ = solver.solve(arm, position, orientation, SeedMode.AUTO, current=near)
    assert answer.valid and answer.result_type == SeedMode.CURRENT
    answer, _ = solver.solve(arm, position, orientation, SeedMode.AUTO, user_seed=near,
                             current=named(arm, REST_POSE[arm]))
    assert answer.valid and answer.result_type == SeedMode.USER


def test_bad_requests_are_invalid_and_say_why(solver):
    arm = "right"
    good = (0.7, -0.3, 0.0), p.getQuaternionFromEuler((math.pi, 0.0, 0.0))
    for position, orientation, mode, seed, cause in (
            ((math.nan, 0.0, 0.0), good[1], SeedMode.AUTO, None, "ik-pose"),
            (good[0], (0.0, 0.0, 0.0, 0.0), SeedMode.AUTO, None, "ik-pose"),
            (good[0], good[1], 7, None, "ik-mode"),
            (good[0], good[1], SeedMode.USER, {"right_s0": 0.0}, "ik-seed"),
            (good[0], good[1], SeedMode.USER, None, "ik-seed")):
        answer, ignored = solver.solve(arm, position, orientation, mode, user_seed=seed)
        assert not answer.valid and answer.result_type == RESULT_INVALID
        assert [i.cause for i in ignored] == [cause]
    answer, ignored = solver.solve(arm, good[0], good[1], SeedMode.AUTO, user_seed={"right_s0": 0.0})
    assert answer.valid and [i.cause for i in ignored] == ["ik-seed"]               # skipped, then solved
    answer, _ = solver.solve(arm, (3.0, 0.0, 0.0), good[1], SeedMode.AUTO)
    assert not answer.valid                                                           # out of reach


def test_the_solver_in_a_child_process_gives_the_same_answers():
    from hrc_tree.sim.ik_solver import IkProcess
    child = IkProcess(package_urdf())
    here = IkSolver(package_urdf())
    try:
        for arm, position in (("left", (0.7, 0.3, 0.0)), ("right", (0.6, -0.2, 0.2)), ("right", (3.0, 0.0, 0.0))):
            orientation = p.getQuaternionFromEuler((math.pi, 0.0, 0.2))
            assert child.solve(arm, position, orientation, SeedMode.AUTO) == here.solve(arm, position, orientation,
                                                                                        SeedMode.AUTO)
        with pytest.raises(ValueError, match="unknown arm"):
            child.solve("middle", (0.7, 0.3, 0.0), (0.0, 0.0, 0.0, 1.0), SeedMode.AUTO)
    finally:
        child.close()
        here.close()
    with pytest.raises(RuntimeError, match="ended"):
        child.solve("left", (0.7, 0.3, 0.0), (0.0, 0.0, 0.0, 1.0), SeedMode.AUTO)


def test_a_child_that_died_is_replaced_and_answers_the_request():
    """The IK child may be killed or crash (one CI run lost it at start-up, and every plan of the run
    failed as out of reach): the next request starts a new one."""
    import os
    import signal
    from hrc_tree.sim.ik_solver import IkProcess
    child = IkProcess(package_urdf())
    try:
        orientation = p.getQuaternionFromEuler((math.pi, 0.0, 0.2))
        first, _ = child.solve("left", (0.7, 0.3, 0.0), orientation, SeedMode.AUTO)
        os.kill(child.pid, signal.SIGKILL)
        child._child.process.wait()
        again, _ = child.solve("left", (0.7, 0.3, 0.0), orientation, SeedMode.AUTO)
        assert again == first and again.valid
        assert child.restarts == 1 and child.last_death == "killed by SIGKILL"
    finally:
        child.close()
    with pytest.raises(RuntimeError, match="closed"):
        child.solve("left", (0.7, 0.3, 0.0), orientation, SeedMode.AUTO)


def test_the_child_answers_in_a_process_where_sockets_have_a_default_timeout():
    """rospy calls socket.setdefaulttimeout(60) when a subscriber connects to a publisher; a socket
    pair made after that is non-blocking underneath, and waiting on it for the reply failed at once
    (BlockingIOError), so every request "killed" the child (a CI run of tea_table_sim: each plan out
    of the arm's reach)."""
    import socket
    from hrc_tree.sim.ik_solver import IkProcess
    before = socket.getdefaulttimeout()
    socket.setdefaulttimeout(60.0)
    try:
        child = IkProcess(package_urdf())
    finally:
        socket.setdefaulttimeout(before)
    try:
        orientation = p.getQuaternionFromEuler((math.pi, 0.0, 0.2))
        answer, _ = child.solve("left", (0.7, 0.3, 0.0), orientation, SeedMode.AUTO)
        assert answer.valid and child.restarts == 0
    finally:
        child.close()
