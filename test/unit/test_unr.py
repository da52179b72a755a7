"""hrc_tree.unr: the original UNR task-tree format (flat NodeList + Nodes, one file for all agents)."""

import copy
import logging
import os
from typing import Any, Dict, List, Sequence, Tuple

import pytest

from hrc_tree import task_file, unr
from hrc_tree.common import Kind
from hrc_tree.files import read_yaml
from hrc_tree.task_file import load_tree
from hrc_tree.tree import TreeError

PACKAGE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
UNR_FILE = os.path.join(PACKAGE, "config", "unr", "tea_table.yaml")
NESTED_FILE = os.path.join(PACKAGE, "config", "tea_table.yaml")

NESTED = load_tree(NESTED_FILE)
GOOD = read_yaml(UNR_FILE)

# The paper's tree, as nested (kind, label, children | object) for make_unr.
PAPER = ("THEN", "tea_table", [("AND", "drinks", [("LEAF", "cup", "cup"), ("LEAF", "teapot", "teapot")]),
                               ("AND", "food", [("LEAF", "apple", "apple"), ("LEAF", "burger", "burger")])])
TYPE_DIGITS = {"THEN": 0, "OR": 1, "AND": 2, "ROOT": 4, "LEAF": 6}


@pytest.fixture
def good() -> Dict[str, Any]:
    """A fresh copy of config/unr/tea_table.yaml's data, to break."""
    return copy.deepcopy(GOOD)


def load(data: Any, **kwargs: Any) -> Dict[str, Any]:
    """trees_from_data with the real poses (no warning)."""
    return unr.trees_from_data(data, "bad.yaml", objects=NESTED.objects, **kwargs)


def make_unr(spec: Tuple[Any, ...], agents: Sequence[int] = (0, 1)) -> Dict[str, Any]:
    """UNR data for a nested spec under a ROOT, one copy per agent, each node peered with its copies."""
    # (path, kind, label, parent path, child paths, object)
    flat: List[Tuple[Any, ...]] = [((), "ROOT", "ROOT", None, [(0,)], None)]

    def walk(item: Tuple[Any, ...], path: Tuple[int, ...], parent: Tuple[int, ...]) -> None:
        kind, label, rest = item
        kids = [] if kind == "LEAF" else [path + (i,) for i in range(len(rest))]
        flat.append((path, kind, label, parent, kids, rest if kind == "LEAF" else None))
        for i, child in enumerate([] if kind == "LEAF" else rest):
            walk(child, path + (i,), path)

    walk(spec, (0,), ())
    names: Dict[Tuple[int, Tuple[int, ...]], str] = {}
    for agent in agents:
        for path, kind, label, _, _, _ in flat:
            names[(agent, path)] = "%s_%d_%d_%03d" % (label, TYPE_DIGITS[kind], agent, len(names))
    data: Dict[str, Any] = {"NodeList": [], "Nodes": {}}
    for agent in agents:
        for path, kind, _, parent, kids, obj in flat:
            name = names[(agent, path)]
            entry = {"mask": {"type": TYPE_DIGITS[kind], "robot": agent, "node": int(name[-3:])},
                     "parent": "NONE" if parent is None else names[(agent, parent)],
                     "children": [names[(agent, kid)] for kid in kids] or ["NONE"],
                     "peers": [names[(other, path)] for other in agents if other != agent] or ["NONE"]}
            if obj is not None:
                entry["object"] = obj
            data["NodeList"].append(name)
            data["Nodes"][name] = entry
    return data


def rename(data: Dict[str, Any], old: str, new: str) -> None:
    """Rename entry `old` everywhere it appears."""
    data["NodeList"] = [new if name == old else name for name in data["NodeList"]]
    data["Nodes"] = {new if name == old else name: entry for name, entry in data["Nodes"].items()}
    for entry in data["Nodes"].values():
        if entry.get("parent") == old:
            entry["parent"] = new
        for key in ("children", "peers"):
            entry[key] = [new if name == old else name for name in entry.get(key, [])]


def add(data: Dict[str, Any], name: str, parent: str, children: Sequence[str] = ("NONE",),
        peers: Sequence[str] = ("NONE",), obj: Any = None) -> None:
    """Add an entry (its mask from its name)."""
    _, kind, robot, number = name.rsplit("_", 3)
    entry = {"mask": {"type": int(kind), "robot": int(robot), "node": int(number)}, "parent": parent,
             "children": list(children), "peers": list(peers)}
    if obj is not None:
        entry["object"] = obj
    data["NodeList"].append(name)
    data["Nodes"][name] = entry


def move(data: Dict[str, Any], name: str, new_parent: str) -> None:
    """Hang entry `name` under `new_parent` (consistently on both sides)."""
    nodes = data["Nodes"]
    nodes[nodes[name]["parent"]]["children"].remove(name)
    nodes[new_parent]["children"].append(name)
    nodes[name]["parent"] = new_parent


def node(data: Dict[str, Any], name: str) -> Dict[str, Any]:
    return data["Nodes"][name]


def remove_tea_table(data: Dict[str, Any]) -> None:
    """Both agents: drinks and food straight under the ROOT."""
    for root, then, drinks, food in (("ROOT_4_0_000", "tea_table_0_0_001", "drinks_2_0_002", "food_2_0_005"),
                                     ("ROOT_4_1_008", "tea_table_0_1_009", "drinks_2_1_010", "food_2_1_013")):
        node(data, root)["children"] = [drinks, food]
        node(data, drinks)["parent"] = node(data, food)["parent"] = root
        data["NodeList"].remove(then)
        del data["Nodes"][then]


# --------------------------------------------------------------------------- the paper's tree


def test_paper_tree_has_the_nested_files_shape_for_both_agents() -> None:
    trees = unr.load_unr(UNR_FILE, objects_path=NESTED_FILE)
    assert list(trees) == ["human", "robot"]
    for tree in trees.values():
        assert tree.shape() == NESTED.shape()
        assert tree.root.kind == Kind.THEN and tree.root.name == "tea_table"


def test_paper_tree_peers_pair_by_name() -> None:
    human, robot = unr.load_unr(UNR_FILE, objects_path=NESTED_FILE).values()
    assert [n.name for n in human.nodes] == [n.name for n in robot.nodes] == [n.name for n in NESTED.nodes]
    for name in human.by_name:
        assert human.node(name).index == robot.node(name).index
        assert human.node(name).object == robot.node(name).object
    assert human.conflicts == robot.conflicts == NESTED.conflicts


def test_objects_path_gives_the_nested_files_objects() -> None:
    for tree in unr.load_unr(UNR_FILE, objects_path=NESTED_FILE).values():
        assert tree.objects == NESTED.objects


def test_without_objects_poses_are_made_up_with_a_warning(caplog: pytest.LogCaptureFixture) -> None:
    with caplog.at_level(logging.WARNING, logger="hrc_tree.unr"):
        trees = unr.load_unr(UNR_FILE)
    warnings = [r for r in caplog.records if r.name == "hrc_tree.unr" and r.levelno == logging.WARNING]
    assert len(warnings) == 1
    message = warnings[0].getMessage()
    assert UNR_FILE in message and "made up" in message and "objects_path" in message
    for tree in trees.values():
        assert sorted(tree.objects) == sorted(str(leaf.object) for leaf in tree.leaves)
        for spec in tree.objects.values():
            assert all(abs(c) <= 0.3 for c in spec.start + spec.goal)
            assert spec.start != spec.goal
        assert len({spec.start for spec in tree.objects.values()}) == len(tree.objects)
    assert unr.load_unr(UNR_FILE)["robot"].objects == trees["robot"].objects  # deterministic


def test_objects_argument_must_cover_every_leaf(good: Dict[str, Any]) -> None:
    with pytest.raises(TreeError) as info:
        unr.trees_from_data(good, "bad.yaml", objects={"cup": NESTED.objects["cup"]})
    assert "teapot_6_0_004" in info.value.path and "'teapot' has no start/goal pose" in info.value.problem


def test_objects_path_must_cover_every_leaf(tmp_path: Any) -> None:
    objects_file = tmp_path / "objects.yaml"
    objects_file.write_text("objects:\n  cup: {start: [0, 0, 0], goal: [0.1, 0, 0]}\n")
    with pytest.raises(TreeError) as info:
        unr.load_unr(UNR_FILE, objects_path=str(objects_file))
    assert "teapot_6_0_004" in info.value.path and str(objects_file) in info.value.problem
    objects_file.write_text("- cup\n")
    with pytest.raises(TreeError, match="'objects' key"):
        unr.load_unr(UNR_FILE, objects_path=str(objects_file))


def test_load_tree_reads_the_unr_format() -> None:
    assert load_tree(UNR_FILE).shape() == NESTED.shape()


def test_config_file_is_the_paper_tree_in_canonical_form() -> None:
    assert make_unr(PAPER) == GOOD


# --------------------------------------------------------------------------- options and variants


def test_agent_names_option() -> None:
    trees = unr.load_unr(UNR_FILE, agent_names={0: "alice", 1: "baxter"}, objects_path=NESTED_FILE)
    assert list(trees) == ["alice", "baxter"]
    assert trees["alice"].shape() == trees["baxter"].shape() == NESTED.shape()


def test_unmapped_robot_digit_is_a_clear_error(good: Dict[str, Any]) -> None:
    with pytest.raises(TreeError) as info:
        load(good, agent_names={0: "human"})
    assert "ROOT_4_1_008" in info.value.path
    assert "robot digit 1 has no agent name" in info.value.problem and "0 -> 'human'" in info.value.problem


@pytest.mark.parametrize("agent_names", [{0: "a", 1: "a"}, {"0": "a"}, {0: ""}, ["human", "robot"]])
def test_bad_agent_names(good: Dict[str, Any], agent_names: Any) -> None:
    with pytest.raises(TreeError) as info:
        load(good, agent_names=agent_names)
    assert info.value.path == "agent_names"


def test_repeated_labels_are_named_label_nnn_from_the_first_agent() -> None:
    spec = ("THEN", "THEN", [("AND", "AND", [("LEAF", "PLACE", "Cup"), ("LEAF", "PLACE", "Tea_Pot")]),
                             ("AND", "AND", [("LEAF", "PLACE", "Apple"), ("LEAF", "PLACE", "Burger")])])
    objects = {name: NESTED.objects[key] for name, key in
               (("Cup", "cup"), ("Tea_Pot", "teapot"), ("Apple", "apple"), ("Burger", "burger"))}
    human, robot = unr.trees_from_data(make_unr(spec), "orig.yaml", objects=objects).values()
    expected = ["THEN", "AND_002", "PLACE_003", "PLACE_004", "AND_005", "PLACE_006", "PLACE_007"]
    assert [n.name for n in human.nodes] == [n.name for n in robot.nodes] == expected
    assert human.shape() == robot.shape()
    assert [leaf.object for leaf in robot.leaves] == ["Cup", "Tea_Pot", "Apple", "Burger"]


def or_variant(labels: Sequence[str] = ("apple", "burger")) -> Dict[str, Any]:
    """THEN(AND(cup, teapot), OR(apple, burger)), each OR leaf listing all the other agent's OR leaves."""
    spec = ("THEN", "tea_table", [PAPER[2][0], ("OR", "food", [("LEAF", labels[0], "apple"),
                                                               ("LEAF", labels[1], "burger")])])
    data = make_unr(spec)
    leaves = [[n for n, e in data["Nodes"].items() if e["parent"] == "food_1_%d_%03d" % (agent, number)]
              for agent, number in ((0, 5), (1, 13))]
    for agent in (0, 1):
        for name in leaves[agent]:
            node(data, name)["peers"] = list(leaves[1 - agent])
    return data


@pytest.mark.parametrize("labels", [("apple", "burger"), ("PLACE", "PLACE")])
def test_or_leaf_may_list_all_the_other_agents_or_siblings(labels: Sequence[str]) -> None:
    human, robot = load(or_variant(labels)).values()
    assert human.shape() == robot.shape()
    assert human.node("food").kind == "OR"
    assert [c.object for c in robot.node("food").children] == ["apple", "burger"]
    assert human.conflicts == robot.conflicts


def test_or_leaf_peers_must_be_the_peer_ors_children() -> None:
    data = or_variant()
    node(data, "apple_6_0_006")["peers"] = ["apple_6_1_014", "teapot_6_1_012"]
    with pytest.raises(TreeError) as info:
        load(data)
    assert "apple_6_0_006" in info.value.path and "not children of 'food_1_1_013'" in info.value.problem


def test_or_leaf_peers_need_one_with_its_label() -> None:
    data = or_variant()
    rename(data, "apple_6_1_014", "pear_6_1_014")
    with pytest.raises(TreeError) as info:
        load(data)
    assert "apple_6_0_006" in info.value.path and "none of its peers" in info.value.problem


def test_root_with_several_children_becomes_a_then(good: Dict[str, Any]) -> None:
    remove_tea_table(good)
    for tree in load(good).values():
        assert tree.root.kind == Kind.THEN and tree.root.name == "ROOT"
        assert tree.shape()[3] == NESTED.shape()[3]


def test_single_agent_file() -> None:
    trees = load(make_unr(PAPER, agents=(0,)))
    assert list(trees) == ["human"] and trees["human"].shape() == NESTED.shape()


def test_three_agents() -> None:
    trees = load(make_unr(PAPER, agents=(0, 1, 2)), agent_names={0: "human", 1: "robot", 2: "pr2"})
    assert list(trees) == ["human", "robot", "pr2"]
    assert all(tree.shape() == NESTED.shape() for tree in trees.values())


def test_every_behaviour_type_is_a_leaf(good: Dict[str, Any]) -> None:
    for name, leaf_type in (("cup_6_0_003", 3), ("teapot_6_0_004", 5), ("apple_6_0_006", 7)):
        node(good, name)["mask"]["type"] = leaf_type  # the name's digit 6 is another leaf type: fine
    assert all(tree.shape() == NESTED.shape() for tree in load(good).values())
    assert all(n.kind == Kind.LEAF for n in load(good)["human"].leaves)


def test_leaf_children_may_be_absent(good: Dict[str, Any]) -> None:
    del node(good, "cup_6_0_003")["children"]
    assert load(good)["human"].shape() == NESTED.shape()


# --------------------------------------------------------------------------- errors


def blocks(agents: Sequence[int] = (0, 1)) -> Dict[str, Any]:
    """AND(PLACE block, PLACE block): labels and objects repeat, only the peers tell the copies apart."""
    return make_unr(("AND", "AND", [("LEAF", "PLACE", "block"), ("LEAF", "PLACE", "block")]), agents)


def load_blocks(data: Dict[str, Any], **kwargs: Any) -> Dict[str, Any]:
    return unr.trees_from_data(data, "bad.yaml", objects={"block": NESTED.objects["cup"]}, **kwargs)


def test_peers_pair_one_to_one() -> None:
    data = blocks()  # human AND_2_0_001(PLACE_6_0_002, PLACE_6_0_003), robot AND_2_1_005(PLACE_6_1_006, ...)
    assert [n.name for n in load_blocks(data)["robot"].nodes] == ["AND", "PLACE_002", "PLACE_003"]
    node(data, "PLACE_6_0_003")["peers"] = ["PLACE_6_1_006"]
    with pytest.raises(TreeError) as info:
        load_blocks(data)
    assert "PLACE_6_0_003" in info.value.path and "already the peer of 'PLACE_6_0_002'" in info.value.problem


def test_derived_names_must_be_unique() -> None:
    data = blocks()
    rename(data, "AND_2_0_001", "PLACE_002_2_0_001")
    rename(data, "AND_2_1_005", "PLACE_002_2_1_005")
    with pytest.raises(TreeError) as info:
        load_blocks(data)
    assert "PLACE_6_0_002" in info.value.path and "'PLACE_002' is also the name of" in info.value.problem


def test_not_a_mapping() -> None:
    with pytest.raises(TreeError) as info:
        load(["ROOT_4_0_000"])
    assert info.value.source == "bad.yaml" and "'NodeList' and 'Nodes'" in info.value.problem


def second_root(data: Dict[str, Any]) -> None:
    add(data, "ROOT_4_0_016", "NONE", children=["milk_6_0_017"])
    add(data, "milk_6_0_017", "ROOT_4_0_016", obj="cup")


def no_root(data: Dict[str, Any]) -> None:
    rename(data, "ROOT_4_1_008", "start_0_1_008")
    node(data, "start_0_1_008")["mask"]["type"] = 0


def badly_named(data: Dict[str, Any]) -> None:
    add(data, "bogus_6_0_016", "NONE")
    rename(data, "bogus_6_0_016", "bogus")


def extra_robot_leaf(data: Dict[str, Any]) -> None:
    add(data, "milk_6_1_016", "drinks_2_1_010", obj="cup")
    node(data, "drinks_2_1_010")["children"].append("milk_6_1_016")


def duplicate_number(data: Dict[str, Any]) -> None:
    rename(data, "teapot_6_0_004", "teapot_6_0_003")
    node(data, "teapot_6_0_003")["mask"]["node"] = 3


CUP, TEAPOT, DRINKS = "cup_6_0_003", "teapot_6_0_004", "drinks_2_0_002"

BAD_FILES = [
    # (mutation of the good data, the node the error must name, part of the problem)
    pytest.param(lambda d: d.update(Objects={}), "", "unknown top-level key(s) Objects", id="top-key"),
    pytest.param(lambda d: d.pop("Nodes"), "", "missing the 'Nodes' key", id="no-Nodes"),
    pytest.param(lambda d: d.update(NodeList="ROOT_4_0_000"), "NodeList", "expected a list",
                 id="NodeList-type"),
    pytest.param(lambda d: d.update(Nodes=[]), "Nodes", "expected a mapping", id="Nodes-type"),
    pytest.param(lambda d: d["NodeList"].append(3), "NodeList[16]", "non-empty strings, got 3",
                 id="NodeList-item-type"),
    pytest.param(lambda d: d["NodeList"].remove("cup_6_1_011"), "cup_6_1_011", "missing from NodeList",
                 id="NodeList-missing"),
    pytest.param(lambda d: d["NodeList"].append("milk_6_0_016"), "milk_6_0_016", "no entry under Nodes",
                 id="NodeList-extra"),
    pytest.param(lambda d: d["NodeList"].append(CUP), CUP, "listed twice", id="NodeList-twice"),
    pytest.param(badly_named, "bogus", "LABEL_T_R_NNN", id="name-format"),
    pytest.param(lambda d: d["Nodes"].update({CUP: "cup"}), CUP, "expected a mapping", id="entry-type"),
    pytest.param(lambda d: node(d, CUP).update(pose=[0, 0, 0]), CUP, "unknown key(s) pose", id="entry-key"),
    pytest.param(lambda d: node(d, CUP).pop("mask"), CUP + "/mask", "expected a mapping {type, robot, node}",
                 id="mask-missing"),
    pytest.param(lambda d: node(d, CUP)["mask"].update(agent=0), CUP + "/mask", "unknown key(s) agent",
                 id="mask-key"),
    pytest.param(lambda d: node(d, "teapot_6_1_012")["mask"].update(robot="1Z"), "teapot_6_1_012/mask/robot",
                 "expected an integer >= 0, got '1Z'", id="mask-type"),
    pytest.param(lambda d: node(d, DRINKS)["mask"].update(type=9), DRINKS, "unknown node type 9",
                 id="unknown-type"),
    pytest.param(lambda d: rename(d, CUP, "cup_9_0_003"), "cup_9_0_003", "type digit 9 (unknown)",
                 id="unknown-type-digit"),
    pytest.param(lambda d: node(d, DRINKS)["mask"].update(type=0), DRINKS,
                 "type digit 2 (AND) disagrees with mask type 0 (THEN)", id="mask-vs-name-type"),
    pytest.param(lambda d: node(d, CUP)["mask"].update(robot=1), CUP,
                 "robot number 0 disagrees with mask robot 1",
                 id="mask-vs-name-robot"),
    pytest.param(lambda d: node(d, CUP)["mask"].update(node=42), CUP,
                 "node number 003 disagrees with mask node 42",
                 id="mask-vs-name-node"),
    pytest.param(lambda d: node(d, CUP).update(parent=None), CUP, "'parent' must be", id="parent-type"),
    pytest.param(lambda d: node(d, DRINKS).update(children=CUP), DRINKS + "/children", "expected a list",
                 id="children-type"),
    pytest.param(lambda d: node(d, CUP).update(peers=[7]), CUP + "/peers", "expected a list",
                 id="peers-type"),
    pytest.param(lambda d: node(d, DRINKS).update(children=[CUP, "NONE"]), DRINKS, "['NONE'] alone",
                 id="children-NONE-mixed"),
    pytest.param(lambda d: node(d, DRINKS).update(children=[CUP, CUP]), DRINKS, "more than once",
                 id="children-twice"),
    pytest.param(lambda d: node(d, CUP).update(children=[TEAPOT]), CUP, "cannot have children",
                 id="leaf-children"),
    pytest.param(lambda d: node(d, CUP).pop("object"), CUP, "needs an 'object'", id="leaf-no-object"),
    pytest.param(lambda d: node(d, CUP).update(object=3), CUP, "'object' 3 is not a name: it must start with a letter",
                 id="object-type"),
    pytest.param(lambda d: node(d, CUP).update(object="tea cup"), CUP, "'object' 'tea cup' is not a name",
                 id="object-not-a-topic-name"),
    pytest.param(lambda d: node(d, DRINKS).update(object="cup"), DRINKS, "only behaviour leaves",
                 id="composite-object"),
    pytest.param(lambda d: node(d, DRINKS).update(children=["NONE"]), DRINKS, "an empty AND node",
                 id="empty-AND"),
    pytest.param(lambda d: node(d, "ROOT_4_0_000").update(parent="tea_table_0_0_001"), "ROOT_4_0_000",
                 "a ROOT's parent must be 'NONE'", id="root-parent"),
    pytest.param(second_root, "ROOT_4_0_016", "a second ROOT in agent 'human'", id="two-roots"),
    pytest.param(no_root, "start_0_1_008", "agent 'robot''s tree has no ROOT", id="no-root"),
    pytest.param(lambda d: node(d, CUP).update(parent="NONE"), CUP, "parent 'NONE' is for the ROOT only",
                 id="parent-NONE"),
    pytest.param(lambda d: node(d, CUP).update(parent="nothing_2_0_099"), CUP,
                 "parent 'nothing_2_0_099' is not in the file", id="parent-missing"),
    pytest.param(lambda d: node(d, CUP).update(parent="drinks_2_1_010"), CUP, "is in agent 'robot''s tree",
                 id="parent-other-agent"),
    pytest.param(lambda d: node(d, DRINKS).update(children=[CUP]), TEAPOT,
                 "parent 'drinks_2_0_002' does not list this node", id="parent-does-not-list"),
    pytest.param(lambda d: node(d, "food_2_0_005")["children"].append(TEAPOT), "food_2_0_005",
                 "child 'teapot_6_0_004' names 'drinks_2_0_002' as its parent", id="child-parent"),
    pytest.param(lambda d: node(d, DRINKS)["children"].append("milk_6_0_099"), DRINKS,
                 "child 'milk_6_0_099' is not in the file", id="child-missing"),
    pytest.param(lambda d: add(d, "loop_0_0_016", "loop_0_0_016", children=["loop_0_0_016"]), "loop_0_0_016",
                 "cycle: loop_0_0_016 -> loop_0_0_016", id="cycle"),
    pytest.param(duplicate_number, "teapot_6_0_003", "node number 3 is also used by 'cup_6_0_003'",
                 id="node-number-twice"),
    pytest.param(lambda d: node(d, CUP).update(peers=["cup_3_0_006"]), CUP,
                 "peer 'cup_3_0_006' is not in the file",
                 id="peer-missing"),
    pytest.param(lambda d: node(d, CUP).update(peers=[TEAPOT]), CUP, "own agent's tree", id="peer-own-agent"),
    pytest.param(lambda d: node(d, CUP).update(peers=["NONE"]), CUP,
                 "node has no peer in agent 'robot''s tree",
                 id="no-peer"),
    pytest.param(lambda d: node(d, "cup_6_1_011").update(peers=["NONE"]), "cup_6_1_011",
                 "node has no peer in agent 'human''s tree", id="no-peer-back"),
    pytest.param(lambda d: node(d, DRINKS).update(peers=["tea_table_0_1_009"]), DRINKS,
                 "peer kinds differ: AND vs THEN", id="peer-kind"),
    pytest.param(lambda d: node(d, CUP).update(peers=["teapot_6_1_012"]), CUP, "has the label 'teapot'",
                 id="peer-label"),
    pytest.param(lambda d: node(d, "cup_6_1_011").update(object="mug"), CUP,
                 "peer objects differ: 'cup' vs 'mug'",
                 id="peer-object"),
    pytest.param(lambda d: move(d, "cup_6_1_011", "food_2_1_013"), CUP,
                 "hangs under 'food_2_1_013', but this node's parent 'drinks_2_0_002' pairs with "
                 "'drinks_2_1_010'",
                 id="peer-parent"),
    pytest.param(lambda d: node(d, "tea_table_0_1_009")["children"].reverse(), "tea_table_0_0_001",
                 "agents' trees differ in shape", id="shape-order"),
    pytest.param(extra_robot_leaf, DRINKS, "agents' trees differ in shape", id="shape-extra-node"),
    pytest.param(lambda d: node(d, "ROOT_4_0_000").update(peers=["tea_table_0_1_009"]), "ROOT_4_0_000",
                 "a ROOT's peer in agent 'robot''s tree must be its ROOT 'ROOT_4_1_008'", id="root-peer"),
    pytest.param(lambda d: node(d, CUP).update(peers=["cup_6_1_011", "teapot_6_1_012"]), CUP,
                 "only a leaf under an OR may list several", id="several-peers-not-under-OR"),
]


@pytest.mark.parametrize("mutate, where, problem", BAD_FILES)
def test_bad_file_names_the_node_and_the_problem(good: Dict[str, Any], mutate: Any, where: str,
                                                 problem: str) -> None:
    mutate(good)
    with pytest.raises(TreeError) as info:
        load(good)
    error = info.value
    assert error.source == "bad.yaml"
    assert where in error.path
    assert problem in error.problem
    assert str(error).startswith("bad.yaml")


def test_one_loader_reads_either_format_and_a_unr_files_agents():
    assert task_file.load_tree(NESTED_FILE).shape() == task_file.load_tree(UNR_FILE, objects=NESTED_FILE).shape()
    robot = task_file.load_tree(UNR_FILE, agent="robot", objects=NESTED_FILE)
    assert robot.objects == NESTED.objects
    with pytest.raises(TreeError, match="no tree for agent 'bob' in this UNR file"):
        task_file.load_tree(UNR_FILE, agent="bob", objects=NESTED_FILE)
    with pytest.raises(TreeError, match="only for trees in the UNR format"):
        task_file.load_tree(NESTED_FILE, objects=NESTED_FILE)


def test_an_agent_name_that_cannot_be_in_a_topic_name_is_refused(good: Dict[str, Any]) -> None:
    with pytest.raises(TreeError, match=r"agent 'the-robot' is not a name: it must start with a letter") as info:
        load(good, agent_names={0: "human", 1: "the-robot"})
    assert info.value.path == "agent_names/1"
