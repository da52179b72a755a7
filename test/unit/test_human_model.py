"""The human model alone: the tracker's object statuses on the person's tree (docs/DESIGN.md §4)."""

from hrc_tree.engine_io import ObjectObservation
from hrc_tree.human_model import HumanModel, observation_problem
from hrc_tree.tree import build_tree
from hrc_tree.tree_arrays import TreeArrays

TREE = TreeArrays.of(build_tree(("AND", "drinks", [("LEAF", "cup"), ("LEAF", "teapot")])))
CUP, TEAPOT = TREE.index_of["cup"], TREE.index_of["teapot"]
ALL = [True] * len(TREE.names)


def test_an_unknown_object_or_nan_values_are_a_problem():
    assert "unknown object" in observation_problem(TREE, ObjectObservation("kettle"))
    assert "NaN" in observation_problem(TREE, ObjectObservation("cup", chance=float("nan")))
    assert observation_problem(TREE, ObjectObservation("cup", chance=0.4)) is None


def test_working_follows_started_where_the_order_allows_and_done_follows_done():
    model = HumanModel(TREE)
    model.observe(ObjectObservation("cup", 0.8, started=True))
    model.observe(ObjectObservation("teapot", 0.2, started=True, done=True))
    model.follow([i != TEAPOT for i in range(len(TREE.names))])
    assert model.working == {CUP}
    done = set()
    model.add_done(done)
    assert done == {TEAPOT}


def test_a_conceded_leaf_stays_left_until_a_new_episode():
    model = HumanModel(TREE)
    model.observe(ObjectObservation("cup", 0.8, started=True))
    model.follow(ALL)
    model.concede(CUP)
    model.follow(ALL)
    assert model.working == set()
    model.observe(ObjectObservation("cup", 0.8, started=False))
    model.follow(ALL)
    model.observe(ObjectObservation("cup", 0.8, started=True))
    model.follow(ALL)
    assert model.working == {CUP}


def test_potentials_are_each_objects_share_of_chance_unless_a_peer_has_it():
    model = HumanModel(TREE)
    model.observe(ObjectObservation("cup", 0.75))
    model.observe(ObjectObservation("teapot", 0.25))
    potential, best = [0.0] * len(TREE.names), [""] * len(TREE.names)
    model.leaf_potentials(ALL, {TEAPOT: []}, potential, best)
    assert potential[CUP] == 0.75 and best[CUP] == "cup"
    assert potential[TEAPOT] == 0.0 and best[TEAPOT] == ""
