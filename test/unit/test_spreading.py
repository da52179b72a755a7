"""The spreading passes alone, on a tree's arrays (docs/DESIGN.md §4, steps 3-6)."""

from hrc_tree.common import State
from hrc_tree.peers import Peer
from hrc_tree.spreading import DONE_CLAIM, decay_levels, mark_done, roll_up, spread, strongest_claims
from hrc_tree.tree import build_tree
from hrc_tree.tree_arrays import TreeArrays

MENU = ("THEN", "menu", [("OR", "main", [("LEAF", "fish"), ("AND", "veg", [("LEAF", "bean"), ("LEAF", "pea")])]),
                         ("LEAF", "tea")])


def arrays() -> TreeArrays:
    return TreeArrays.of(build_tree(MENU))


def at(tree: TreeArrays, values, *names):
    return [values[tree.index_of[n]] for n in names]


def peer(tree: TreeArrays, index: int, potentials=None) -> Peer:
    n = len(tree.names)
    return Peer("p%d" % index, "robot", index, 1, 0.0, [State.ACTIVE] * n, potentials or [0.0] * n, [])


def test_the_arrays_are_in_pre_order_with_children_before_parents_bottom_up():
    tree = arrays()
    assert tree.names == ("menu", "main", "fish", "veg", "bean", "pea", "tea")
    assert tree.parent == [-1, 0, 1, 1, 3, 3, 0]
    assert [tree.names[i] for i in tree.inner_bottom_up] == ["veg", "main", "menu"]
    assert tree.has_or and tree.rivals[tree.index_of["fish"]] == [tree.index_of["bean"], tree.index_of["pea"]]
    assert tree.leaves_of_object["tea"] == [tree.index_of["tea"]]


def test_done_rises_from_any_finished_set_or_needs_one_child_then_and_all():
    tree = arrays()
    done = [False] * len(tree.names)
    mark_done(tree, done, [set(), {tree.index_of["bean"]}, set()])
    assert at(tree, done, "bean", "veg", "main") == [True, False, False]
    mark_done(tree, done, [{tree.index_of["pea"]}])
    assert at(tree, done, "veg", "main", "menu", "tea") == [True, True, False, False]
    mark_done(tree, done, [{tree.index_of["tea"]}])
    assert done[0]


def test_then_feeds_its_first_open_child_and_an_unclaimed_or_every_child():
    tree = arrays()
    done = [False] * len(tree.names)
    levels, eligible = spread(tree, done, True, 0.1, strongest_claims(tree, done, {}, 0, {}))
    assert at(tree, levels, "main", "fish", "bean", "tea") == [1.0, 1.0, 1.0, 0.0]
    assert at(tree, eligible, "tea") == [False]
    levels, eligible = spread(tree, done, False, 0.1, None)
    assert not any(eligible) and not any(levels)


def test_an_or_commits_to_its_strongest_claim_the_lower_index_winning_a_tie():
    tree = arrays()
    done = [False] * len(tree.names)
    fish, bean = tree.index_of["fish"], tree.index_of["bean"]
    claims = strongest_claims(tree, done, {fish: 0.5}, 1, {bean: [peer(tree, 0, [0.5] * len(tree.names))]})
    assert claims[tree.index_of["veg"]] == (0.5, 0) > claims[fish] == (0.5, -1)
    levels, _ = spread(tree, done, True, 0.1, claims)
    assert at(tree, levels, "fish", "veg", "bean") == [0.0, 1.0, 1.0]


def test_a_done_leaf_beats_any_claim():
    tree = arrays()
    done = [False] * len(tree.names)
    done[tree.index_of["bean"]] = True
    claims = strongest_claims(tree, done, {tree.index_of["fish"]: 9.0}, 0, {})
    assert claims[tree.index_of["veg"]] == DONE_CLAIM
    assert claims[tree.index_of["main"]] == DONE_CLAIM


def test_a_level_no_longer_fed_decays_by_the_falloff_and_a_settled_one_is_kept():
    old = [1.0, 1.0, 0.0]
    assert decay_levels(old, [1.0, 0.0, 1.0], 0.5) == [1.0, 0.5, 1.0]
    assert decay_levels(old, [1.0, 1.0, 0.0], 0.5) is old


def test_then_reports_its_current_childs_potential_and_and_its_strongest():
    tree = arrays()
    done = [False] * len(tree.names)
    potential, best = [0.0] * len(tree.names), [""] * len(tree.names)
    for name, value in (("fish", 0.2), ("bean", 0.7), ("pea", 0.4), ("tea", 0.9)):
        potential[tree.index_of[name]], best[tree.index_of[name]] = value, name
    roll_up(tree, done, potential, best)
    assert at(tree, best, "veg", "main", "menu") == ["bean", "bean", "bean"]
    assert at(tree, potential, "menu") == [0.7]
    done[tree.index_of["main"]] = True
    roll_up(tree, done, potential, best)
    assert at(tree, best, "main", "menu") == ["", "tea"]
