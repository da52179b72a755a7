"""hrc_tree.sim.limb: joint commands in position, velocity and torque modes, the speed ratio, the
timeout, and the bad commands ignored whole or in part."""

import math

import pytest

from hrc_tree.sim.limb import DEFAULT_SPEED_RATIO, DEFAULT_TIMEOUT, Limb, Mode

JOINTS = ["left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2"]
LIMITS = [(-1.7, 1.7, 1.5, 50.0), (-2.1, 1.0, 1.5, 50.0), (-3.0, 3.0, 1.5, 50.0), (-0.05, 2.6, 1.5, 50.0),
          (-3.0, 3.0, 4.0, 15.0), (-1.5, 2.0, 4.0, 15.0), (-3.0, 3.0, 4.0, 15.0)]
REST = [0.1, -1.0, -1.2, 1.9, 0.7, 1.0, -0.5]


@pytest.fixture
def limb():
    return Limb(JOINTS, LIMITS, REST)


def test_it_starts_holding_its_position_at_the_default_speed_ratio(limb):
    out = limb.output()
    assert out.mode == Mode.POSITION and out.values == pytest.approx(REST)
    assert limb.speed_ratio == DEFAULT_SPEED_RATIO and limb.timeout == DEFAULT_TIMEOUT
    assert out.max_velocity == pytest.approx([DEFAULT_SPEED_RATIO * lim[2] for lim in LIMITS])


def test_position_names_in_any_order_and_a_subset_keep_the_others(limb):
    assert limb.command(Mode.POSITION, ["left_w2", "left_s0"], [0.3, -0.2], 0.0, REST) == []
    values = limb.output().values
    assert values[6] == 0.3 and values[0] == -0.2 and values[1:6] == pytest.approx(REST[1:6])
    assert limb.command(Mode.RAW_POSITION, ["left_e1"], [9.0], 0.1, REST) == []     # raw: position, clipped
    assert limb.output().mode == Mode.POSITION and limb.output().values[3] == 2.6


def test_unknown_names_are_ignored_and_the_known_ones_applied(limb):
    ignored = limb.command(Mode.POSITION, ["right_s0", "left_s1", "elbow"], [1.0, -0.5, 2.0], 0.0, REST)
    assert [i.cause for i in ignored] == ["names"]
    assert "'elbow'" in ignored[0].text and "'right_s0'" in ignored[0].text
    assert limb.output().values[1] == -0.5


@pytest.mark.parametrize("mode, names, values, cause", [
    (99, ["left_s0"], [0.1], "mode"),
    (Mode.POSITION, ["left_s0", "left_s1"], [0.1], "length"),
    (Mode.POSITION, ["left_s0"], [0.1, 0.2], "length"),
    (Mode.POSITION, ["left_s0", "left_s1"], [0.1, math.nan], "finite"),
    (Mode.VELOCITY, ["left_s0"], [math.inf], "finite"),
])
def test_a_bad_command_is_ignored_whole(limb, mode, names, values, cause):
    before = limb.output()
    ignored = limb.command(mode, names, values, 0.0, REST)
    assert [i.cause for i in ignored] == [cause] and "left arm" in ignored[0].text
    assert limb.output() == before


def test_velocity_mode_clips_to_the_limits_and_holds_when_commands_stop(limb):
    assert limb.command(Mode.VELOCITY, ["left_e1", "left_w0"], [0.5, -9.0], 1.0, REST) == []
    out = limb.output()
    assert out.mode == Mode.VELOCITY and out.values == [0, 0, 0, 0.5, -4.0, 0, 0]
    assert not limb.expire(1.0 + DEFAULT_TIMEOUT - 0.01, REST)
    moved = list(REST)
    moved[3] += 0.1
    assert limb.expire(1.0 + DEFAULT_TIMEOUT + 0.01, moved)
    out = limb.output()
    assert out.mode == Mode.POSITION and out.values == pytest.approx(moved)      # holds where it got to


def test_torque_mode_and_the_timeout_setting(limb):
    assert limb.set_timeout(0.5) == []
    assert limb.command(Mode.TORQUE, ["left_w2"], [-20.0], 2.0, REST) == []
    assert limb.output().mode == Mode.TORQUE and limb.output().values[6] == -15.0
    assert not limb.expire(2.4, REST) and limb.expire(2.6, REST)
    assert [i.cause for i in limb.set_timeout(0.0)] == ["timeout"]
    assert [i.cause for i in limb.set_timeout(math.nan)] == ["timeout"] and limb.timeout == 0.5


def test_back_to_position_mode_the_joints_not_named_hold_where_they_are(limb):
    limb.command(Mode.VELOCITY, ["left_s0"], [0.2], 0.0, REST)
    here = [0.3] + REST[1:]
    limb.command(Mode.POSITION, ["left_w2"], [0.0], 0.05, here)
    assert limb.output().values == pytest.approx(here[:6] + [0.0])


def test_the_speed_ratio_is_clipped_to_0_1(limb):
    assert limb.set_speed_ratio(1.7) == [] and limb.speed_ratio == 1.0
    assert limb.set_speed_ratio(-0.2) == [] and limb.output().max_velocity == [0.0] * 7
    assert [i.cause for i in limb.set_speed_ratio(math.nan)] == ["speed-ratio"] and limb.speed_ratio == 0.0
