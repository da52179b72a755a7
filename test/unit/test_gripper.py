"""hrc_tree.sim.gripper: the electric gripper's commands, acknowledgements, parameters and state,
on fingers of our own (no physics), then on the simulated robot's fingers closing on the cup."""

import json
import math

import pytest

from hrc_tree.sim.gripper import DEFAULT_PARAMETERS, FULL_STROKE_TIME, HARDWARE_ID, ElectricGripper

DT = 1.0 / 240.0


class Fingers:
    """Fingers that move to their target at their speed and hold an object `width` wide."""

    def __init__(self, width: float = 0.0) -> None:
        self.opening, self.target, self.speed, self.force_limit = 1.0, 1.0, 1.0, 0.0
        self.width, self.held, self.force = width, "", 0.0

    def drive(self, opening, force=None, speed=None):
        if opening > self.opening + 0.02:
            self.held = ""
        self.target, self.speed = opening, speed if speed is not None else 100.0
        self.force_limit = force if force is not None else 20.0

    def step(self):
        step = self.speed * DT
        self.opening += max(-step, min(step, self.target - self.opening))
        if self.width and self.opening <= self.width:
            self.opening, self.held, self.force = self.width, "cup", self.force_limit


def run(gripper, fingers, seconds):
    for _ in range(int(round(seconds / DT))):
        fingers.step()
        gripper.update(DT)


def send(gripper, name, args=None, sequence=1, enabled=True, hardware_id=HARDWARE_ID, raw=None):
    text = raw if raw is not None else (json.dumps(args) if args is not None else "")
    return gripper.command(hardware_id, name, text, "/client_%s" % name, sequence, enabled)


@pytest.fixture
def fingers():
    return Fingers(width=0.4)


@pytest.fixture
def gripper(fingers):
    return ElectricGripper("left", fingers, max_force=20.0)


def test_properties_are_an_electric_gripper_that_baxter_interface_accepts(gripper):
    props = gripper.properties
    assert props.ui_type == 2 and props.id == HARDWARE_ID and props.controls_position
    assert props.firmware_date > "2014/05/20"             # the date baxter_interface 1.2.0 warns below
    assert props.serial_number.endswith("left")


def test_it_starts_uncalibrated_and_calibrates_acknowledged(gripper, fingers):
    state = gripper.state()
    assert (state.calibrated, state.ready, state.moving, state.command_sequence) == (0, 1, 0, 0)
    assert [i.cause for i in send(gripper, "go", {"position": 0.0})] == ["uncalibrated"]
    assert send(gripper, "calibrate", sequence=7) == []
    state = gripper.state()
    assert (state.command, state.command_sender, state.command_sequence) == ("calibrate", "/client_calibrate", 7)
    assert state.moving == 1 and state.ready == 0
    run(gripper, fingers, 3.0)
    state = gripper.state()
    assert (state.calibrated, state.ready, state.moving) == (1, 1, 0) and state.position == pytest.approx(100.0)


def calibrated(gripper, fingers):
    send(gripper, "calibrate")
    run(gripper, fingers, 3.0)
    fingers.width = 0.4
    return gripper


def test_closing_on_an_object_grips_with_the_holding_force(gripper, fingers):
    calibrated(gripper, fingers)
    assert send(gripper, "go", {"position": 0.0}, sequence=2) == []
    assert fingers.force_limit == pytest.approx(20.0 * DEFAULT_PARAMETERS["moving_force"] / 100)
    # velocity 50: the full stroke in 2 × FULL_STROKE_TIME
    assert fingers.speed == pytest.approx(0.5 / FULL_STROKE_TIME)
    run(gripper, fingers, 2.0)
    state = gripper.state()
    assert (state.gripping, state.missed, state.moving) == (1, 0, 0)
    assert fingers.force_limit == pytest.approx(20.0 * DEFAULT_PARAMETERS["holding_force"] / 100)
    assert state.position == pytest.approx(40.0) and state.force == pytest.approx(30.0)
    assert send(gripper, "release", sequence=3) == []
    run(gripper, fingers, 2.0)
    state = gripper.state()
    assert (state.gripping, state.missed, state.command_sequence) == (0, 0, 3) and state.position > 95


def test_a_command_republished_until_acknowledged_is_taken_once(gripper, fingers):
    send(gripper, "calibrate", sequence=5)
    run(gripper, fingers, 0.3)
    for _ in range(50):                  # baxter_interface republishes at 100 Hz while it waits
        assert send(gripper, "calibrate", sequence=5) == []
        run(gripper, fingers, 0.01)
    run(gripper, fingers, 2.0)
    assert gripper.state().calibrated == 1
    send(gripper, "calibrate", sequence=6)                  # a new sequence: a new command
    assert gripper.state().moving == 1 and gripper.state().calibrated == 0


def test_closing_on_nothing_is_a_miss(gripper, fingers):
    calibrated(gripper, fingers)
    fingers.width = 0.0
    assert send(gripper, "grip") == []
    run(gripper, fingers, 2.0)
    state = gripper.state()
    assert (state.gripping, state.missed, state.moving) == (0, 1, 0) and state.position < 5


def test_configure_sets_the_parameters_a_bad_one_is_ignored_whole(gripper, fingers):
    assert send(gripper, "configure", {"velocity": 100.0, "moving_force": 80.0, "holding_force": 50.0,
                                       "dead_zone": 2.0}) == []
    assert gripper.parameters["velocity"] == 100.0
    for args, word in (({"velocity": 150.0}, "velocity"), ({"speed": 10}, "speed"), ({"dead_zone": True}, "dead_zone")):
        ignored = send(gripper, "configure", args, sequence=9)
        assert [i.cause for i in ignored] == ["configure"] and word in ignored[0].text
    assert gripper.parameters["velocity"] == 100.0 and gripper.state().command_sequence == 1
    calibrated(gripper, fingers)
    send(gripper, "go", {"position": 0.0})
    assert fingers.speed == pytest.approx(1.0 / FULL_STROKE_TIME) and fingers.force_limit == pytest.approx(16.0)


@pytest.mark.parametrize("name, args, raw, cause", [
    ("go", {"position": 150}, None, "go"),
    ("go", {"position": math.nan}, None, "go"),
    ("go", {}, None, "go"),
    ("go", None, "{position: 50", "json"),
    ("go", None, "[50]", "json"),
    ("fly", {}, None, "command"),
])
def test_a_bad_command_is_ignored_and_not_acknowledged(gripper, fingers, name, args, raw, cause):
    calibrated(gripper, fingers)
    before = gripper.state()
    ignored = send(gripper, name, args, sequence=42, raw=raw)
    assert [i.cause for i in ignored] == [cause] and "left_gripper" in ignored[0].text
    after = gripper.state()
    assert after.command_sequence == before.command_sequence and after.moving == 0


def test_a_wrong_id_or_a_disabled_robot_is_ignored(gripper, fingers):
    assert [i.cause for i in send(gripper, "calibrate", hardware_id=1)] == ["id"]
    assert [i.cause for i in send(gripper, "calibrate", enabled=False)] == ["disabled"]
    assert send(gripper, "configure", {"velocity": 20.0}, enabled=False) == []     # settings need no motion
    assert gripper.state().command == "configure"


def test_stop_holds_where_it_is_and_reboot_forgets_the_calibration(gripper, fingers):
    calibrated(gripper, fingers)
    fingers.width = 0.0
    send(gripper, "go", {"position": 0.0})
    run(gripper, fingers, 0.3)
    assert send(gripper, "stop") == []
    here = fingers.opening
    run(gripper, fingers, 0.5)
    assert gripper.state().moving == 0 and fingers.opening == pytest.approx(here, abs=1e-6)
    assert send(gripper, "reboot") == [] and gripper.state().calibrated == 0
    assert gripper.parameters == DEFAULT_PARAMETERS


def test_on_the_simulated_robot_the_gripper_holds_the_cup():
    pytest.importorskip("pybullet")
    from hrc_tree.sim.baxter import ARM_JOINTS
    from hrc_tree.pick_place import Motion, down
    from hrc_tree.sim.scene import load_scene
    from hrc_tree.sim.world import World

    world = World(load_scene())
    try:
        gripper = ElectricGripper("right", world.grasps["right"], world.scene.robot.grasp_force)

        def steps(seconds):
            for _ in range(int(round(seconds / world.dt))):
                world.step()
                gripper.update(world.dt)

        send(gripper, "calibrate")
        steps(3.0)
        cup = world.scene.objects["cup"]
        target = list(cup.start)
        target[2] += cup.grasp_height - Motion().grasp_below
        q = world.kinematics.ik("right", target, down(), seed=world.robot.arm_positions("right"))
        assert q is not None
        world.robot.reset_arm("right", q)
        steps(0.5)
        send(gripper, "grip", sequence=2)
        steps(2.0)
        state = gripper.state()
        assert (state.gripping, state.missed) == (1, 0) and world.robot_holds("cup")
        assert 5.0 < state.position < 95.0                      # stopped on the cup, not closed
        up = list(q)
        up[ARM_JOINTS["right"].index("right_s1")] -= 0.3          # lift
        world.robot.set_arm_targets("right", up)
        steps(1.5)
        assert world.object_resting_position("cup")[2] > 0.02                 # lifted with the hand
        send(gripper, "release", sequence=3)
        steps(1.5)
        assert gripper.state().gripping == 0 and not world.robot_holds("cup")
    finally:
        world.close()
