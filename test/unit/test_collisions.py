"""The collision book alone: what it decides for the robot's leaf (docs/DESIGN.md §4, step 7, "Answers")."""

from hrc_tree.collisions import CollisionBook
from hrc_tree.common import Action, State
from hrc_tree.engine_io import Resolution, TickResult, TreeStatus
from hrc_tree.peers import Peer
from hrc_tree.tree import build_tree
from hrc_tree.tree_arrays import TreeArrays

TEA = ("AND", "drinks", [("LEAF", "cup"), ("LEAF", "teapot")])
TREE = TreeArrays.of(build_tree(TEA))
CUP = TREE.index_of["cup"]


def out() -> TickResult:
    return TickResult(TreeStatus("robot", "robot", 0, 0, 0.0, (), (), (), (), ()))


def on_cup(agent: str, kind: str, index: int, potential: float = 0.5) -> Peer:
    states = [State.WORKING if i == CUP else State.ACTIVE for i in range(len(TREE.names))]
    return Peer(agent, kind, index, 1, 0.0, states, [potential] * len(TREE.names), [CUP])


def book() -> CollisionBook:
    return CollisionBook(TREE, "robot", "robot-7")


def test_a_person_on_the_robots_leaf_raises_one_issue_and_asks_for_a_hold():
    b, o = book(), out()
    verdict = b.check(CUP, [on_cup("human", "human", 1)], (0.5, 0), 1.0, 60.0, 15.0, o)
    assert verdict.hold and not verdict.give_up
    assert [i.id for i in o.issues] == ["robot-7-1"] and o.issues[0].agents == ("robot", "human")
    again = out()
    assert not b.check(CUP, [on_cup("human", "human", 1)], (0.5, 0), 2.0, 60.0, 15.0, again).hold
    assert again.issues == []


def test_against_a_robot_the_higher_claim_keeps_the_leaf_without_a_question():
    o = out()
    verdict = book().check(CUP, [on_cup("r2", "robot", 1, potential=0.9)], (0.5, 0), 1.0, 60.0, 15.0, o)
    assert verdict.give_up and o.issues == []
    assert [(c.node, c.winner) for c in o.conflicts] == [("cup", "r2")]
    assert not book().check(CUP, [on_cup("r2", "robot", 1, potential=0.5)], (0.5, 0), 1.0, 60.0, 15.0, out()).give_up


def test_an_unanswered_question_gives_the_leaf_up_and_keeps_the_robot_off_it():
    b = book()
    b.check(CUP, [on_cup("human", "human", 1)], (0.5, 0), 1.0, 60.0, 15.0, out())
    o = out()
    assert b.check(CUP, [], (0.5, 0), 61.5, 60.0, 15.0, o).give_up
    assert b.open is None and b.yielded[CUP] == 76.5 and "no answer" in o.warnings[0]


def test_a_won_answer_resumes_a_lost_one_cancels_and_yields():
    b = book()
    b.check(CUP, [on_cup("human", "human", 1)], (0.5, 0), 1.0, 60.0, 15.0, out())
    assert b.resolve(Resolution("robot-7-1", "cup", "robot"), CUP, CUP, 2.0, 15.0) == Action.RESUME
    assert b.open is None and b.yielded == {}
    b = book()
    b.check(CUP, [on_cup("human", "human", 1)], (0.5, 0), 1.0, 60.0, 15.0, out())
    assert b.resolve(Resolution("robot-7-1", "cup", "human"), CUP, CUP, 2.0, 15.0) == Action.CANCEL
    assert b.yielded == {CUP: 17.0}
    assert b.resolve(Resolution("robot-7-2", "cup", "robot"), CUP, -1, 3.0, 15.0) is None   # the follow-up: yes
    assert b.yielded == {}


def test_someone_elses_answer_changes_nothing():
    b = book()
    b.check(CUP, [on_cup("human", "human", 1)], (0.5, 0), 1.0, 60.0, 15.0, out())
    assert b.resolve(Resolution("r2-3", "cup", "human"), CUP, CUP, 2.0, 15.0) is None
    assert b.open is not None and b.yielded == {}


def test_a_yield_lasts_while_a_peer_works_on_the_leaf_and_a_hold_after():
    b = book()
    b.yielded[CUP] = 5.0
    b.refresh_yields({CUP: [on_cup("human", "human", 1)]}, 10.0, 15.0)
    assert b.yielded[CUP] == 25.0
    b.refresh_yields({}, 26.0, 15.0)
    assert b.yielded == {}


SNACK = ("OR", "snack", [("THEN", "sandwich", [("LEAF", "bread"), ("LEAF", "ham")]), ("LEAF", "apple")])
SNACK_TREE = TreeArrays.of(build_tree(SNACK))
BREAD, HAM, APPLE = (SNACK_TREE.index_of[n] for n in ("bread", "ham", "apple"))


def on_apple() -> Peer:
    n = len(SNACK_TREE.names)
    states = [State.WORKING if i == APPLE else State.ACTIVE for i in range(n)]
    return Peer("human", "human", 1, 1, 0.0, states, [0.5] * n, [APPLE])


def test_a_no_to_an_or_collision_keeps_the_robot_off_the_whole_alternative_the_person_ruled_out():
    """The person took the apple, the robot was on the bread: after the person's "no" the robot stays
    off the ham as well (before, it went for the ham and asked again, one sibling after another)."""
    for answer in ("no", "silence"):
        b = CollisionBook(SNACK_TREE, "robot", "robot-7")
        o = out()
        assert b.check(BREAD, [on_apple()], (0.5, 0), 1.0, 60.0, 15.0, o).hold
        assert (o.issues[0].node, o.issues[0].other_node) == ("bread", "apple")
        if answer == "no":
            assert b.resolve(Resolution("robot-7-1", "bread", "human"), BREAD, BREAD, 2.0, 15.0) == Action.CANCEL
            assert b.yielded == {BREAD: 17.0, HAM: 17.0}
        else:
            assert b.check(BREAD, [on_apple()], (0.5, 0), 61.5, 60.0, 15.0, out()).give_up
            assert b.yielded == {BREAD: 76.5, HAM: 76.5}
        b.refresh_yields({APPLE: [on_apple()]}, 100.0, 15.0)          # the person still on the apple
        assert b.yielded == {BREAD: 115.0, HAM: 115.0}
        b.refresh_yields({}, 116.0, 15.0)
        assert b.yielded == {}
