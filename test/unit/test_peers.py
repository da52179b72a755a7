"""Peer statuses as a controller takes them: checked, aligned, live or lapsed (docs/DESIGN.md §4, steps 1-2)."""

from hrc_tree.common import State
from hrc_tree.engine_io import TreeStatus
from hrc_tree.peers import Peers, status_problem, working_on

NAMES = ("drinks", "cup", "teapot")


def status(agent="r2", states=(State.ACTIVE, State.WORKING, State.DONE), names=NAMES, potentials=(0.0, 0.5, 0.0)):
    return TreeStatus(agent, "robot", 1, 1, 0.0, list(names), list(states), [0.0] * len(names), list(potentials),
                      [""] * len(names))


def peers() -> Peers:
    return Peers("robot", NAMES, [1, 2])


def test_a_peer_keeps_its_done_leaves_and_claims_its_working_ones_while_live():
    p = peers()
    assert p.heard(status(), 1.0) is None
    assert p.done == {2}
    assert [peer.agent for peer in p.live(1.5, 1.0)] == ["r2"] and p.live(2.5, 1.0) == []
    assert list(working_on(p.live(1.5, 1.0))) == [1]
    assert p.done == {2}


def test_a_status_in_another_order_is_aligned_to_this_tree():
    p = peers()
    p.heard(status(names=("teapot", "cup", "drinks"), states=(State.DONE, State.WORKING, State.ACTIVE),
                   potentials=(0.0, 0.7, 0.0)), 1.0)
    peer = p.live(1.0, 1.0)[0]
    assert peer.states == [State.ACTIVE, State.WORKING, State.DONE] and peer.potentials[1] == 0.7


def test_bad_statuses_are_dropped_with_a_warning_and_ones_own_is_ignored():
    p = peers()
    assert "different tree" in p.heard(status(names=("drinks", "cup", "kettle")), 1.0)
    assert "invalid values" in p.heard(status(states=("ACTIVE", "BOGUS", "DONE")), 1.0)
    assert "not finite" in p.heard(status(potentials=(0.0, float("nan"), 0.0)), 1.0)
    assert "not finite" in p.heard(status(potentials=(0.0, float("inf"), 0.0)), 1.0)
    assert "different lengths" in p.heard(status(potentials=(0.0, 0.5)), 1.0)
    assert p.heard(status(agent="robot"), 1.0) is None
    assert p.live(1.0, 1.0) == [] and p.done == set()


def test_a_peer_that_stops_working_is_no_longer_on_its_leaf():
    p = peers()
    p.heard(status(), 1.0)
    p.heard(status(), 1.1)          # the same states again
    assert list(working_on(p.live(1.1, 1.0))) == [1]
    p.heard(status(states=(State.ACTIVE, State.ACTIVE, State.DONE)), 1.2)
    assert working_on(p.live(1.2, 1.0)) == {}


def test_the_check_a_node_runs_before_it_counts_a_peer_alive_is_the_one_the_peer_table_runs():
    assert status_problem(status(), NAMES) == ("", "")
    assert status_problem(status(names=("teapot", "cup", "drinks")), NAMES) == ("", "")
    for bad, cause in ((status(names=("drinks", "cup", "kettle")), "tree"), (status(potentials=(0.0,)), "lengths"),
                       (status(states=("ACTIVE", "BOGUS", "DONE")), "values")):
        assert status_problem(bad, NAMES)[0] == cause
        assert peers().heard(bad, 1.0) == status_problem(bad, NAMES)[1]
