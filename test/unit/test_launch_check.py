"""launch_check's rules: one line naming a bad launch argument, the tree before its scenario."""

import pytest

pytest.importorskip("rospy")
launch_check = pytest.importorskip("hrc_tree.ros.launch_check")

from hrc_tree.files import config_file  # noqa: E402

TREE = config_file("tea_table.yaml")
SCENARIO = config_file("scenarios/paper.yaml")


@pytest.mark.parametrize("value, rule, why", [
    ("paper", "one of paper random none", ""),
    ("bogus", "one of paper random none", "one of paper, random, none, not 'bogus'"),
    ("7", "int", ""),
    ("abc", "int", "an integer, not 'abc'"),
    ("1.5", "number > 0", ""),
    ("0", "number > 0", "a number > 0, not '0'"),
    ("0", "number >= 0", ""),
    ("-1", "number >= 0", "a number >= 0, not '-1'"),
    ("nan", "number > 0", "a number > 0, not 'nan'"),
    ("-0.52", "number", ""),
    ("left", "number", "a number, not 'left'"),
    ("max", "number > 0 or max", ""),
    ("fast", "number > 0 or max", "a number > 0 or max, not 'fast'"),
    ("true", "bool", ""),
    ("maybe", "bool", "true or false, not 'maybe'"),
    ("/nope.yaml", "tree", "no such file: '/nope.yaml'"),
])
def test_each_rule(value, rule, why):
    assert launch_check.check("arg", value, rule, {}) == why


def test_a_file_that_is_no_task_is_reported_with_its_problem():
    why = launch_check.check("tree", SCENARIO, "tree", {})       # a human script given as the tree
    assert why.startswith(SCENARIO + ":"), why


def test_all_bad_arguments_are_found_and_a_scenario_is_checked_against_its_tree():
    pairs = {"human": ["bogus", "one of paper random none"], "seed": ["abc", "int"],
             "tree": [TREE, "tree"], "scenario": [SCENARIO, "scenario"]}
    assert [b[0] for b in launch_check.problems(pairs)] == ["human", "seed"]
    pairs["tree"] = ["/nope.yaml", "tree"]
    assert [b[0] for b in launch_check.problems(pairs)] == ["human", "seed", "tree"]   # no scenario noise


def test_an_unknown_rule_is_the_launch_files_mistake():
    with pytest.raises(ValueError, match="unknown rule"):
        launch_check.check("x", "1", "prime", {})
