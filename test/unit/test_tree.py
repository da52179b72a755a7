"""The nested task format: loading, validation errors that name file, path and problem."""

import copy

import pytest
import yaml

from conftest import config_path
from hrc_tree.common import Kind
from hrc_tree.task_file import load_tree
from hrc_tree.tree import TreeError, available_leaves, build_tree, order_met, tree_from_data

GOOD = {
    "task": {"name": "tea_table", "kind": "THEN", "children": [
        {"name": "drinks", "kind": "AND", "children": [{"name": "cup", "object": "cup"},
                                                       {"name": "teapot", "object": "teapot"}]},
        {"name": "food", "kind": "AND", "children": [{"object": "apple"}, {"object": "burger"}]}]},
    "objects": {name: {"start": [0.1 * i, 0.2, 0.0], "goal": [0.1 * i, -0.2, 0.0]}
                for i, name in enumerate(["cup", "teapot", "apple", "burger"])},
}


def bad(mutate):
    data = copy.deepcopy(GOOD)
    mutate(data)
    with pytest.raises(TreeError) as err:
        tree_from_data(data, "bad.yaml")
    return str(err.value)


def test_the_paper_tree_loads_with_objects_ranked_for_the_robot():
    tree = load_tree(config_path("tea_table.yaml"))
    assert tree.shape() == (Kind.THEN, "tea_table", None, (
        (Kind.AND, "drinks", None, ((Kind.LEAF, "cup", "cup", ()), (Kind.LEAF, "teapot", "teapot", ()))),
        (Kind.AND, "food", None, ((Kind.LEAF, "apple", "apple", ()), (Kind.LEAF, "burger", "burger", ())))))
    robot_home = (-0.45, 0.0, 0.25)

    def distance(name):
        return sum((a - b) ** 2 for a, b in zip(tree.objects[name].start, robot_home)) ** 0.5
    assert distance("cup") < distance("teapot") and distance("apple") < distance("burger")


def test_leaf_names_default_to_their_object_and_indices_follow_tree_order():
    tree = tree_from_data(copy.deepcopy(GOOD), "good.yaml")
    assert [n.name for n in tree.nodes] == ["tea_table", "drinks", "cup", "teapot", "food", "apple", "burger"]
    assert [n.index for n in tree.nodes] == list(range(7))
    assert tree.node("apple").parent.name == "food"


@pytest.mark.parametrize("mutate,expected", [
    (lambda d: d["task"]["children"][0].update(kind="XOR"),
     "bad.yaml: task (tea_table)/children[0] (drinks): unknown kind 'XOR'"),
    (lambda d: d["task"]["children"][1]["children"][0].update(name="cup"),
     "task (tea_table)/children[1] (food)/children[0] (cup): duplicate node name 'cup'"),
    (lambda d: d["task"]["children"][0].update(children=[]),
     "task (tea_table)/children[0] (drinks): an empty AND node"),
    (lambda d: d["task"]["children"][0]["children"][0].pop("object"),
     "children[0] (cup): missing 'kind'"),
    (lambda d: d["task"]["children"][0]["children"][0].update(kind="LEAF", object=None),
     "children[0] (cup): a leaf needs an 'object'"),
    (lambda d: d["objects"]["cup"].pop("goal"),
     "bad.yaml: objects/cup: object without a goal pose"),
    (lambda d: d["objects"].pop("teapot"),
     "leaf 'teapot' acts on object 'teapot', which has no entry here"),
    (lambda d: d["objects"]["cup"].update(start=[0, "x", 0]),
     "objects/cup/start: coordinates must be finite numbers, got 'x'"),
    (lambda d: d["objects"]["cup"].update(start=[0, 0]),
     "objects/cup/start: expected a position [x, y, z]"),
    (lambda d: d["task"].update(children="cup"),
     "task (tea_table): 'children' must be a list, got a str"),
    (lambda d: d["objects"].update({"tea-pot": d["objects"].pop("teapot")}),
     "objects/tea-pot: object 'tea-pot' is not a name: it must start with a letter and have only letters, "
     "digits and underscores (it becomes part of ROS topic names)"),
    (lambda d: d["task"].update(name=3),
     "task: every node needs a non-empty string 'name', got 3"),
    (lambda d: d["task"].update(colour="red"),
     "task: unknown key(s) colour"),
    (lambda d: d.pop("objects"),
     "bad.yaml: objects: missing"),
    (lambda d: d.update(tasks=1),
     "bad.yaml: unknown top-level key(s) tasks"),
    (lambda d: d["task"]["children"][0]["children"][0].update(children=[{"object": "x"}]),
     "a leaf cannot have children"),
    (lambda d: d["task"]["children"][0].update(object="cup"),
     "only leaves act on an object"),
])
def test_each_mistake_gets_one_clear_message(mutate, expected):
    assert expected in bad(mutate)


def test_unreadable_and_malformed_files_name_the_file(tmp_path):
    with pytest.raises(TreeError, match="missing.yaml: cannot read the file"):
        load_tree(str(tmp_path / "missing.yaml"))
    broken = tmp_path / "broken.yaml"
    broken.write_text("task: [unclosed\n")
    with pytest.raises(TreeError, match=r"broken.yaml: not valid YAML at line \d+"):
        load_tree(str(broken))
    listing = tmp_path / "list.yaml"
    listing.write_text(yaml.safe_dump([1, 2]))
    with pytest.raises(TreeError, match="expected a mapping with keys 'task' and 'objects', got a list"):
        load_tree(str(listing))


def test_or_rivals_are_the_leaves_under_the_other_children():
    tree = build_tree((Kind.THEN, "r", [(Kind.OR, "o", [(Kind.LEAF, "a"),
                                                        (Kind.AND, "b", [(Kind.LEAF, "b1"), (Kind.LEAF, "b2")])]),
                                        (Kind.LEAF, "c")]))
    assert tree.conflicts == {"a": ("b1", "b2"), "b1": ("a",), "b2": ("a",), "c": ()}


def test_available_leaves_follow_then_and_or_and_commit_an_or_on_progress():
    tree = build_tree((Kind.THEN, "r", [(Kind.OR, "o", [(Kind.LEAF, "a"),
                                                        (Kind.THEN, "b", [(Kind.LEAF, "b1"), (Kind.LEAF, "b2")])]),
                                        (Kind.AND, "n", [(Kind.LEAF, "c"), (Kind.LEAF, "d")])]))

    def names(done):
        return [n.name for n in available_leaves(tree, set(done))]
    assert names([]) == ["a", "b1"]
    assert names(["b1"]) == ["b2"]                  # the OR is committed to b
    assert names(["b1", "b2"]) == ["c", "d"]
    assert names(["a", "c"]) == ["d"]
    assert names(["a", "c", "d"]) == []


def test_order_met_checks_the_earlier_siblings_of_every_then_above():
    tree = build_tree((Kind.THEN, "r", [(Kind.AND, "a", [(Kind.LEAF, "a1"), (Kind.LEAF, "a2")]),
                                        (Kind.THEN, "b", [(Kind.OR, "o", [(Kind.LEAF, "x"), (Kind.LEAF, "y")]),
                                                          (Kind.LEAF, "b2")])]))
    assert order_met(tree, "a2", set())
    assert not order_met(tree, "x", {"a1"})
    assert order_met(tree, "x", {"a1", "a2"})
    assert not order_met(tree, "b2", {"a1", "a2"})
    assert order_met(tree, "b2", {"a1", "a2", "y"})          # an OR is done by any child
