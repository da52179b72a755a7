"""The text of `tree_view` (hrc_tree.view): no ROS needed; and the command's start-up checks."""

import pytest

from conftest import config_path

from hrc_tree import view
from hrc_tree.task_file import load_tree

TEA = ["tea_table", "drinks", "cup", "teapot", "food", "apple", "burger"]
KINDS = {"tea_table": "THEN", "drinks": "AND", "food": "AND"}


def rows(states):
    return [view.NodeRow(n, KINDS.get(n, "LEAF"), s, 0.5, 0.25) for n, s in zip(TEA, states)]


def snapshot(colour=False, width=None, footer=None):
    depths = view.depths(load_tree(config_path("tea_table.yaml")))
    robot = view.AgentView("robot", "robot", 42, 0.0, rows(["WORKING", "WORKING", "WORKING", "ACTIVE",
                                                            "INACTIVE", "INACTIVE", "INACTIVE"]))
    human = view.AgentView("human", "human", 41, 0.0, rows(["ACTIVE", "ACTIVE", "ACTIVE", "DONE",
                                                            "INACTIVE", "INACTIVE", "INACTIVE"]))
    return view.render([robot, human], depths, footer or view.Footer(), colour, width)


def test_depths_follow_the_tree_file():
    depths = view.depths(load_tree(config_path("tea_table.yaml")))
    assert depths == {"tea_table": 0, "drinks": 1, "cup": 2, "teapot": 2, "food": 1, "apple": 2, "burger": 2}


def test_plain_snapshot_shows_both_trees_side_by_side_in_tree_order_indented():
    text = snapshot()
    assert "\x1b" not in text
    lines = text.splitlines()
    assert lines[0].startswith("robot (robot) tick 42")
    assert "human (human) tick 41" in lines[0]
    assert [line.split()[0] for line in lines[2:9]] == TEA
    cup = lines[4]
    assert cup.startswith("    cup ") and cup.count("cup") == 2        # indented by depth 2, both agents
    assert "WORKING" in cup and "ACTIVE" in cup
    assert "0.50  0.25" in cup
    assert "last issue: none seen" in text and "dialogue: none" in text


def test_colours_are_the_fig5_256_colour_codes_and_take_no_width():
    plain, colour = snapshot(), snapshot(colour=True)
    for state, code in (("INACTIVE", 130), ("ACTIVE", 208), ("WORKING", 34), ("DONE", 33)):
        assert "\x1b[1;38;5;%dm" % code in colour
        assert view.STATE_COLOURS[state] == code
    # the same layout once the escapes are gone (the colour legend is extra)
    stripped = [view._ANSI.sub("", line) for line in colour.splitlines()]
    assert stripped[:len(plain.splitlines())] == plain.splitlines()


def test_footer_has_the_issue_answer_and_last_dialogue_lines():
    footer = view.Footer(issue=view.issue_text("robot-1", "cup", ["robot", "human"], 12.5),
                         resolution=view.resolution_text("robot-1", "robot", "yes", 16.0),
                         dialogue=[view.dialogue_text(1797145236.65, "robot", "question", "Should I grab the cup?"),
                                   view.dialogue_text(17.0, "human", "heard", "yes")])
    text = snapshot(footer=footer)
    assert "last issue: robot-1 on cup (robot vs human) at 12.50 s" in text
    assert 'robot-1: robot keeps it (heard "yes") at 16.00 s' in text
    assert "robot asks: Should I grab the cup?" in text and "1797145236" not in text
    assert "  17.00 s heard from human: yes" in text


def test_narrow_terminal_stacks_the_columns_and_cuts_long_plain_lines():
    footer = view.Footer(dialogue=["x" * 200])
    text = snapshot(width=40, footer=footer)
    lines = text.splitlines()
    assert lines[0].startswith("robot (robot)") and "human" not in lines[0]
    assert any(line.startswith("human (human)") for line in lines)
    assert all(view.visible_len(line) <= 40 for line in lines)


def test_unknown_nodes_are_shown_flat_and_a_missing_agent_waits():
    other = view.AgentView("r2", "robot", 1, 3.5, [view.NodeRow("kettle", "LEAF", "ACTIVE", 1.0, 0.0)])
    waiting = view.AgentView("human")
    text = view.render([other, waiting], {"tea_table": 0, "cup": 2}, view.Footer())
    assert "SILENT 4 s" in text and "(not the tree file's nodes: flat)" in text
    assert "human: waiting for /hrc/human/tree_status" in text
    assert any(line.startswith("kettle ") for line in text.splitlines())
    assert view.render([], {}, view.Footer()).startswith("no agents yet")


def test_redraw_goes_home_clears_each_line_and_below():
    out = view.redraw("a\nb\n")
    assert out == view.HOME + "a" + view.CLEAR_LINE + "\n" + "b" + view.CLEAR_LINE + "\n" + view.CLEAR_BELOW


def test_agent_order_is_robots_then_humans_then_unknown():
    kinds = {"human": "human", "r2": "robot", "robot": "robot"}
    assert view.agent_order(["human", "x", "r2", "robot"], kinds) == ["robot", "r2", "human", "x"]


def test_the_view_module_needs_no_ros():
    import sys
    assert "rospy" not in vars(view) and view.__name__ in sys.modules
    with open(view.__file__, encoding="utf-8") as stream:
        assert "rospy" not in stream.read()


def test_what_a_publisher_sends_cannot_drive_the_terminal_or_widen_the_columns():
    row = view.NodeRow("cup\x1b[31m", "LEAF", "bogus\x07", -1e308, float("nan"))
    bad = view.AgentView("robot\x1b[2J", "robot", 1, 0.0, [row])
    text = view.render([bad], {}, view.Footer(issue=view.issue_text("r-1\x1b]0;x\x07", "cup", ["a"], 1.0)))
    assert "\x1b" not in text and "\x07" not in text
    assert "robot?[2J" in text and "cup?[31m" in text and "  big" in text and "nan" in text


def test_tree_view_says_a_bad_tree_file_before_it_looks_for_a_master(tmp_path, monkeypatch, capsys):
    tree_view = pytest.importorskip("hrc_tree.ros.tree_view")
    monkeypatch.setenv("ROS_MASTER_URI", "http://127.0.0.1:9")        # nothing listens there
    assert tree_view.main(["tree_view", "--tree", str(tmp_path / "missing.yaml")]) == 2
    assert "missing.yaml: cannot read the file" in capsys.readouterr().err
    assert tree_view.main(["tree_view", "--tree", config_path("tea_table.yaml")]) == 1
    assert "no ROS master at http://127.0.0.1:9" in capsys.readouterr().err
