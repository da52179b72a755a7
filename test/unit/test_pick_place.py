"""hrc_tree.pick_place: the settings file, plans solved with an IK function, and a plan's run
(timing, gripper phases, hold, the failures the gripper's state reveals)."""

import math

import numpy as np
import pytest

from hrc_tree import pick_place
from hrc_tree.geometry import min_jerk
from hrc_tree.pick_place import GRIP, RELEASE, GripperReading, Phase, Planner, Run, along, trajectory_duration
from hrc_tree.task_file import load_tree
from hrc_tree.tree import TreeError

from conftest import config_path

OPEN = GripperReading(True, False, False, False, 100.0)
HOLDING = GripperReading(True, True, False, False, 30.0)


@pytest.fixture(scope="module")
def config():
    return pick_place.load_config(config_path("pick_place.yaml"))


def test_the_settings_file_holds_the_defaults(config):
    defaults = pick_place.Config()
    assert (config.motion, config.gripper, config.checks) == (defaults.motion, defaults.gripper, defaults.checks)
    assert set(config.objects) == set(load_tree(config_path("tea_table.yaml")).objects)
    assert not config.objects["apple"].upright and config.objects["cup"].upright


def test_the_grasp_heights_are_the_simulated_objects(config):
    scene = pytest.importorskip("hrc_tree.sim.scene").load_scene(config_path("scene.yaml"))
    for name, spec in scene.objects.items():
        assert config.objects[name].grasp_height == pytest.approx(spec.grasp_height, abs=1e-9), name


@pytest.mark.parametrize("text, where", [
    ("motion: {speed_scale: -1}", "motion/speed_scale"),
    ("motion: {spede: 1}", "motion/spede"),
    ("objects: {cup: {yaws: []}}", "objects/cup/yaws"),
    ("objects: {cup: {grasp_height: fast}}", "objects/cup/grasp_height"),
    ("gripper: 3", "gripper"),
])
def test_a_mistake_in_the_settings_names_the_file_and_the_key(tmp_path, text, where):
    path = tmp_path / "pick_place.yaml"
    path.write_text(text)
    with pytest.raises(TreeError) as err:
        pick_place.load_config(str(path))
    assert str(path) in str(err.value) and where in str(err.value)


# ----------------------------------------------------------------------------- plans

@pytest.fixture(scope="module")
def kinematics():
    """The simulator's Baxter model with its base at the origin: world frame = base frame."""
    baxter = pytest.importorskip("hrc_tree.sim.baxter")
    kin = baxter.Kinematics(baxter.package_urdf(), (0.0, 0.0, 0.0))
    yield kin
    kin.close()


@pytest.fixture(scope="module")
def ik(kinematics):
    def solve(arm, position, orientation, seed):
        return kinematics.ik(arm, position, orientation, seed=seed, tolerance=0.005)
    return solve


def rest_q(kinematics, arm):
    from hrc_tree.sim.baxter import REST_POSE
    return list(REST_POSE[arm])


def in_base(point):
    """A table-frame point in `base` (the scene: base 0.50 m behind the table's centre, 0.10 m up)."""
    return np.asarray(point) - (-0.50, 0.0, 0.10)


def test_a_plan_moves_each_object_of_the_tea_table_through_every_phase(config, ik, kinematics):
    tree = load_tree(config_path("tea_table.yaml"))
    for name, spec in tree.objects.items():
        arm = "left" if spec.start[1] > 0 else "right"
        plan = Planner(config, ik).pick_and_place(arm, name, in_base(spec.start), in_base(spec.goal),
                                                  rest_q(kinematics, arm))
        assert not isinstance(plan, str), plan
        assert [phase.name for phase in plan] == ["approach", "descend", "grasp", "lift", "carry", "place",
                                                  "release", "retreat", "home"]
        grasp_height = config.objects[name].grasp_height - config.motion.grasp_below
        at_grasp = kinematics.fk(arm, plan[1].waypoints[-1])[0]
        assert np.linalg.norm(np.asarray(at_grasp) - in_base(spec.start) - (0, 0, grasp_height)) <= 0.005
        at_place = kinematics.fk(arm, plan[5].waypoints[-1])[0]
        assert np.linalg.norm(np.asarray(at_place)[:2] - in_base(spec.goal)[:2]) <= 0.005
        for phase in plan:            # straight vertical lines: every waypoint above the grasp point
            for q in phase.waypoints:
                x, y, _ = kinematics.fk(arm, q)[0]
                if phase.name in ("descend", "lift"):
                    assert np.hypot(x - in_base(spec.start)[0], y - in_base(spec.start)[1]) <= 0.006


def test_an_object_out_of_reach_is_refused_with_a_reason(config, ik, kinematics):
    plan = Planner(config, ik).pick_and_place("left", "cup", (2.5, 0.0, -0.1), (0.6, 0.3, -0.1),
                                              rest_q(kinematics, "left"))
    assert isinstance(plan, str) and "out of the left arm's reach" in plan


def test_putting_down_and_retreating_end_at_home(config, ik, kinematics):
    planner = Planner(config, ik)
    q = rest_q(kinematics, "right")
    at, orientation = kinematics.fk("right", q)
    down = planner.put_down("right", "cup", in_base((-0.15, -0.20, 0.0)), at, orientation, q)
    assert [phase.name for phase in down] == ["put_down", "release", "retreat", "home"]
    out = planner.retreat("right", at, orientation, q, release=True)
    assert [phase.name for phase in out] == ["release", "retreat", "home"]
    home = kinematics.fk("right", out[-1].waypoints[-1])[0]
    assert np.linalg.norm(np.asarray(home) - config.motion.home_position("right")) <= 0.005


# ----------------------------------------------------------------------------- running

def test_a_trajectory_keeps_every_joint_under_its_share_of_the_limits():
    limits = (1.5, 1.5, 1.5, 1.5, 4.0, 4.0, 4.0)
    path = [[0.0] * 7, [0.3, -0.2, 0.1, 0.5, 1.0, 0.0, -0.4], [0.6, 0.1, 0.1, 0.2, 0.0, 0.3, 0.0]]
    duration = trajectory_duration(path, limits, 0.6)
    motion = pick_place.Motion()
    times = np.linspace(0.0, duration, 2001)
    points = np.array([along(path, float(min_jerk(np.array(t / duration))), limits) for t in times])
    speeds = np.abs(np.diff(points, axis=0)) / np.diff(times)[:, None]
    assert np.all(speeds.max(axis=0) <= np.asarray(limits) * motion.speed_scale * 1.02)
    assert np.allclose(points[-1], path[-1])


class IdealArm:
    """Joints that reach every command at once; a gripper that grips when told to."""

    def __init__(self, holds=True):
        self.q = [0.0] * 7
        self.gripper = OPEN
        self.holds = holds

    def drive(self, run, start=0.0, dt=0.01, limit=60.0, each=None):
        t = start
        phases = []
        while t - start < limit:
            step = run.tick(t, self.q, self.gripper)
            if not phases or phases[-1] != step.phase:
                phases.append(step.phase)
            if step.target is not None:
                self.q = list(step.target)
            if step.gripper == GRIP:
                self.gripper = HOLDING if self.holds else GripperReading(True, False, True, False, 0.0)
            elif step.gripper == RELEASE:
                self.gripper = OPEN
            if each is not None:
                each(t, step)
            if step.finished:
                return t, phases, step
            t += dt
        raise AssertionError("the run did not finish")


def plan_of(*names):
    q1 = [0.5] * 7
    phases = []
    for name in names:
        if name in ("grasp", "release"):
            phases.append(Phase(name, gripper=GRIP if name == "grasp" else RELEASE))
        else:
            phases.append(Phase(name, [q1]))
            q1 = [-v for v in q1]
    return phases


def test_a_run_goes_through_its_phases_in_the_time_the_trajectories_take():
    motion, gripper = pick_place.Motion(), pick_place.Gripper()
    run = Run(plan_of("approach", "grasp", "lift", "carry", "release", "home"), motion, gripper)
    arm = IdealArm()
    t, phases, step = arm.drive(run)
    assert phases == ["approach", "grasp", "lift", "carry", "release", "home", "done"]
    assert step.failure == "" and step.progress == 1.0
    one = trajectory_duration([[0.0] * 7, [0.5] * 7], motion.velocity_limits, motion.speed_scale)
    four = sum(trajectory_duration([[v] * 7, [-v] * 7], motion.velocity_limits, motion.speed_scale)
               for v in (0.5, -0.5, 0.5))
    assert one + four <= t <= one + four + 0.2


def test_a_held_run_stays_still_and_its_clock_stands():
    motion, gripper = pick_place.Motion(), pick_place.Gripper()
    free = Run(plan_of("approach", "home"), motion, gripper)
    t_free, _, _ = IdealArm().drive(free)
    held = Run(plan_of("approach", "home"), motion, gripper)
    arm = IdealArm()
    frozen = []

    def hold_for_two_seconds(t, step):
        if abs(t - 0.3) < 1e-6:
            held.hold(True, arm.q)
        if 0.3 < t < 2.3:
            frozen.append(list(step.target))
        if abs(t - 2.3) < 1e-6:
            held.hold(False, arm.q)
    t_held, _, _ = arm.drive(held, each=hold_for_two_seconds)
    assert all(q == frozen[0] for q in frozen)
    assert t_held == pytest.approx(t_free + 2.0, abs=0.05)


def test_closing_on_nothing_fails_the_run_as_missed():
    run = Run(plan_of("approach", "grasp", "lift"), pick_place.Motion(), pick_place.Gripper())
    _, phases, step = IdealArm(holds=False).drive(run)
    assert phases[-1] == "grasp" and "missed" in step.failure and step.finished


def test_losing_the_hold_while_carrying_fails_the_run_as_slipped():
    run = Run(plan_of("approach", "grasp", "lift", "carry"), pick_place.Motion(), pick_place.Gripper())
    arm = IdealArm()

    def drop_it(t, step):
        if step.phase == "carry":
            arm.gripper = OPEN
    _, _, step = arm.drive(run, each=drop_it)
    assert "slipped" in step.failure


def test_a_gripper_that_never_answers_fails_the_run_after_its_timeout():
    gripper = pick_place.Gripper(timeout=1.5)
    run = Run(plan_of("grasp"), pick_place.Motion(), gripper)
    silent = GripperReading(False, False, False, False, 100.0)
    t = 0.0
    while True:
        step = run.tick(t, [0.0] * 7, silent)
        if step.finished:
            break
        assert step.gripper == GRIP              # asked again and again until acknowledged
        t += 0.01
    assert "did not grip within 1.5 s" in step.failure and t == pytest.approx(1.5, abs=0.02)


def test_the_gripper_pointing_down_is_a_half_turn_about_x_then_the_yaw():
    for yaw in (0.0, math.pi / 2, -0.3):
        x, y, z, w = pick_place.down(yaw)
        rotation = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                             [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                             [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        assert np.allclose(rotation[:, 2], (0, 0, -1), atol=1e-9)           # the approach axis points down
        assert np.allclose(rotation[:, 1], (math.sin(yaw), -math.cos(yaw), 0), atol=1e-9)   # the fingers' axis


# ----------------------------------------------------------------------------- jobs

def readings(q=None, gripper=OPEN):
    q = q or [0.0] * 7
    return {arm: pick_place.ArmReading(list(q), (0.6, 0.3 if arm == "left" else -0.3, 0.0), pick_place.down(0.0),
                                       gripper) for arm in pick_place.ARMS}


def drive(job, arm, t, until):
    """Tick `job` every 10 ms on the ideal `arm` until `until()`; the time reached."""
    while not until():
        step = job.tick(t, readings(arm.q, arm.gripper))
        if step.target is not None:
            arm.q = list(step.target)
        if step.gripper == GRIP:
            arm.gripper = HOLDING if arm.holds else GripperReading(True, False, True, False, 0.0)
        elif step.gripper == RELEASE:
            arm.gripper = OPEN
        t += 0.01
    return t


def test_a_job_asks_for_its_plan_then_runs_it_to_its_end():
    config = pick_place.Config()
    job = pick_place.Job(config, "cup", ("right", "left"), (0.35, -0.2, -0.1), (0.5, -0.35, -0.1), readings())
    request = job.take_request()
    assert request.kind == pick_place.PICK and request.arms == ("right", "left") and job.take_request() is None
    assert job.tick(0.0, readings()).target is None and job.phase == "planning"   # nothing commanded meanwhile
    job.planned(request.id, ("left", plan_of("approach", "home")))
    assert job.arm == "left"
    drive(job, IdealArm(), 0.0, lambda: job.outcome is not None)
    assert job.outcome == ""


def test_a_job_without_a_plan_ends_with_the_planners_reason():
    job = pick_place.Job(pick_place.Config(), "cup", ("right",), (2.0, 0, 0), (0.5, 0, 0), readings())
    job.planned(job.take_request().id, "cup (2.00, 0.00) is out of the right arm's reach")
    assert job.outcome == "cup (2.00, 0.00) is out of the right arm's reach"


def test_cancelling_a_held_object_asks_to_put_it_back_and_a_stale_plan_is_ignored():
    job = pick_place.Job(pick_place.Config(), "cup", ("right",), (0.35, -0.2, -0.1), (0.5, -0.35, -0.1), readings())
    first = job.take_request()
    job.planned(first.id, ("right", plan_of("approach", "grasp", "lift", "carry")))
    arm = IdealArm()
    t = drive(job, arm, 0.0, lambda: job.phase == "carry")
    job.cancel(readings(arm.q, HOLDING))
    back = job.take_request()
    assert back.kind == pick_place.PUT_DOWN and back.pick == (0.35, -0.2, -0.1)
    job.planned(first.id, ("right", plan_of("approach")))        # an old plan: ignored
    assert job.run is None
    job.planned(back.id, ("right", plan_of("release", "home")))
    drive(job, arm, t, lambda: job.outcome is not None)
    assert job.outcome == pick_place.CANCELLED


def test_a_failed_plan_releases_and_retreats_and_reports_the_failure():
    job = pick_place.Job(pick_place.Config(), "cup", ("right",), (0.35, -0.2, -0.1), (0.5, -0.35, -0.1), readings())
    job.planned(job.take_request().id, ("right", plan_of("approach", "grasp", "lift")))
    arm = IdealArm(holds=False)
    t = drive(job, arm, 0.0, lambda: job.run is None)      # until the failure replaces the plan by the way out
    way_out = job.take_request()
    assert way_out.kind == pick_place.RETREAT and not way_out.release    # nothing was ever lifted
    job.planned(way_out.id, ("right", plan_of("home")))
    drive(job, arm, t, lambda: job.outcome is not None)
    assert job.outcome.startswith("cup: missed")


@pytest.mark.parametrize("here, place, why", [
    ((0.0, 0.0, 0.10), (0.0, -0.3, 0.0), "someone holds it"),
    ((0.5, 0.0, 0.0), (0.0, -0.3, 0.0), "not on the table (at 0.50"),
    ((0.0, -0.30, 0.0), (0.01, -0.30, 0.0), "already at its goal"),
    ((0.0, 0.0, 0.0), (0.0, 0.9, 0.0), "place pose (0.00, 0.90) is not on the table"),
])
def test_a_goal_is_refused_with_a_reason(here, place, why):
    assert why in pick_place.refusal(pick_place.Checks(), "cup", ["cup"], "", here, place)
    assert "unknown object 'mug'" in pick_place.refusal(pick_place.Checks(), "mug", ["cup"], "", here, place)
    assert pick_place.refusal(pick_place.Checks(), "cup", ["cup"], "", (0.0, 0.0, 0.0), (0.0, -0.3, 0.0)) == ""


def test_home_is_where_the_simulated_arms_rest(config):
    scene = pytest.importorskip("hrc_tree.sim.scene").load_scene(config_path("scene.yaml"))
    left = np.asarray(scene.robot.rest) - np.asarray(scene.robot.base)        # the scene's yaw is 0
    assert np.allclose(config.motion.home_position("left"), left)
    assert np.allclose(config.motion.home_position("right"), left * (1, -1, 1))


def test_a_plan_that_never_comes_fails_the_job_after_its_timeout():
    config = pick_place.Config(motion=pick_place.Motion(plan_timeout=2.0))
    job = pick_place.Job(config, "cup", ("right",), (0.35, -0.2, -0.1), (0.5, -0.35, -0.1), readings())
    job.take_request()
    t = 0.0
    while job.outcome is None and t < 5.0:
        job.tick(t, readings())
        t += 0.01
    assert "no plan within 2 s" in job.outcome and t == pytest.approx(2.0, abs=0.02)


def test_a_plan_asked_by_an_earlier_job_is_not_taken_by_the_next():
    config = pick_place.Config()
    first = pick_place.Job(config, "apple", ("left",), (0.35, 0.2, -0.1), (0.5, 0.15, -0.1), readings())
    old = first.take_request()
    second = pick_place.Job(config, "burger", ("left",), (0.7, 0.25, -0.1), (0.5, 0.35, -0.1), readings())
    second.planned(old.id, ("left", plan_of("approach")))
    assert second.run is None and second.take_request().id != old.id


def test_a_job_for_an_object_already_in_the_gripper_asks_only_for_its_place(config, ik, kinematics):
    q = rest_q(kinematics, "right")
    at, orientation = kinematics.fk("right", q)
    reading = {arm: pick_place.ArmReading(q, at, orientation, HOLDING) for arm in pick_place.ARMS}
    job = pick_place.Job(config, "cup", ("right",), in_base((-0.15, -0.2, 0.0)), in_base((0.0, -0.35, 0.0)),
                         reading, holding=True)
    request = job.take_request()
    assert request.kind == pick_place.PLACE_HELD and job.grasped
    arm, phases = Planner(config, ik).solve(request)
    assert arm == "right" and [p.name for p in phases] == ["carry", "place", "release", "retreat", "home"]
    at_place = kinematics.fk("right", phases[1].waypoints[-1])[0]
    assert np.linalg.norm(np.asarray(at_place)[:2] - in_base((0.0, -0.35, 0.0))[:2]) <= 0.005


def test_a_cancel_once_the_object_is_at_its_place_finishes_the_place_and_succeeds():
    job = pick_place.Job(pick_place.Config(), "cup", ("right",), (0.35, -0.2, -0.1), (0.5, -0.35, -0.1), readings())
    job.planned(job.take_request().id, ("right", plan_of("approach", "grasp", "lift", "place", "release", "home")))
    arm = IdealArm()
    t = drive(job, arm, 0.0, lambda: job.phase == "place")
    assert not job.cancel(readings(arm.q, HOLDING)) and job.take_request() is None
    drive(job, arm, t, lambda: job.outcome is not None)
    assert job.outcome == ""
