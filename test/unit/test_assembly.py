"""hrc_tree.sim.assembly: Baxter's enable state as RobotEnable sees it."""

from hrc_tree.sim.assembly import Assembly, EstopSource


def test_the_robot_starts_disabled_and_enables():
    a = Assembly()
    assert not a.enabled and not a.ready and not a.stopped
    assert a.enable(True) == []
    assert a.enabled and a.ready
    assert a.enable(False) == [] and not a.ready


def test_a_stopped_robot_stays_disabled_until_reset():
    a = Assembly()
    a.enable(True)
    a.stop()
    assert a.stopped and not a.enabled and a.estop_source == EstopSource.UNKNOWN
    ignored = a.enable(True)
    assert [i.cause for i in ignored] == ["enable-stopped"] and "set_super_reset" in ignored[0].text
    assert not a.enabled
    a.reset()
    # RobotEnable.reset() waits for exactly this
    assert (a.enabled, a.stopped, a.error, a.estop_button, a.estop_source) == (False, False, False, 0, 0)
    assert a.enable(True) == [] and a.ready
