"""hrc_tree.sim.head: pan targets, speed, the pan's enable and the nod."""

import math

from hrc_tree.sim.head import MAX_SPEED, NOD_TIME, Head, PanRequest


def test_pan_targets_are_clipped_and_the_speed_is_a_share_of_the_maximum():
    head = Head(-1.4, 1.4, 0.0)
    assert head.command_pan(0.8, 0.5, PanRequest.ENABLE, 0.0) == []
    assert head.motor() == (0.8, 0.5 * MAX_SPEED)
    assert head.status(0.0, 0.0).is_turning and not head.status(0.8, 0.0).is_turning
    head.command_pan(3.0, 2.0, PanRequest.VOID, 0.8)
    assert head.motor() == (1.4, MAX_SPEED)


def test_a_disabled_pan_holds_and_bad_commands_are_ignored():
    head = Head(-1.4, 1.4, 0.2)
    head.command_pan(-1.0, 1.0, PanRequest.DISABLE, 0.2)
    assert head.motor()[0] == 0.2 and not head.status(0.2, 0.0).is_pan_enabled
    head.command_pan(-1.0, 1.0, PanRequest.VOID, 0.2)
    assert head.motor()[0] == 0.2                                  # still disabled
    assert [i.cause for i in head.command_pan(math.nan, 1.0, PanRequest.ENABLE, 0.2)] == ["pan-finite"]
    assert [i.cause for i in head.command_pan(0.5, 1.0, 7, 0.2)] == ["pan-request"]
    assert head.motor()[0] == 0.2


def test_a_nod_lasts_nod_time():
    head = Head(-1.4, 1.4, 0.0)
    head.nod(False, 1.0)
    assert not head.status(0.0, 1.0).is_nodding
    head.nod(True, 1.0)
    assert head.status(0.0, 1.0 + NOD_TIME / 2).is_nodding and not head.status(0.0, 1.0 + NOD_TIME).is_nodding
