"""`timeline` (hrc_tree.timeline): the intervals (pure), and the whole command on a small bag."""

import csv
import os
import subprocess
import sys

import pytest
from conftest import ROOT

from hrc_tree import timeline
from hrc_tree.timeline import Interval, intervals, node_order

# matplotlib 3.7 calls pyparsing 3.3's old names: not this package's business
pytestmark = pytest.mark.filterwarnings("ignore:.*deprecated - use:DeprecationWarning")

TEA = ["tea_table", "drinks", "cup", "teapot", "food", "apple", "burger"]
KINDS = {"tea_table": "THEN", "drinks": "AND", "food": "AND"}


def test_state_changes_become_intervals_per_agent_and_node_in_tree_order():
    snaps = [
        (0.0, "robot", [("cup", "ACTIVE"), ("teapot", "ACTIVE")]),
        (0.0, "human", [("cup", "ACTIVE"), ("teapot", "ACTIVE")]),
        (1.0, "robot", [("cup", "WORKING"), ("teapot", "ACTIVE")]),
        (2.0, "human", [("cup", "ACTIVE"), ("teapot", "WORKING")]),
        (3.0, "robot", [("cup", "DONE"), ("teapot", "ACTIVE")]),
        (4.0, "human", [("cup", "DONE"), ("teapot", "DONE")]),
    ]
    assert intervals(snaps, 5.0) == [
        Interval(0.0, 1.0, "robot", "cup", "ACTIVE"), Interval(1.0, 3.0, "robot", "cup", "WORKING"),
        Interval(3.0, 5.0, "robot", "cup", "DONE"), Interval(0.0, 5.0, "robot", "teapot", "ACTIVE"),
        Interval(0.0, 4.0, "human", "cup", "ACTIVE"), Interval(4.0, 5.0, "human", "cup", "DONE"),
        Interval(0.0, 2.0, "human", "teapot", "ACTIVE"), Interval(2.0, 4.0, "human", "teapot", "WORKING"),
        Interval(4.0, 5.0, "human", "teapot", "DONE"),
    ]
    assert node_order(snaps) == {"robot": ["cup", "teapot"], "human": ["cup", "teapot"]}


def test_unsorted_input_the_default_end_and_zero_length_intervals():
    snaps = [(2.0, "r", [("a", "DONE")]), (0.0, "r", [("a", "ACTIVE")]), (1.0, "r", [("a", "ACTIVE")])]
    # ends at the last snapshot by default: the DONE of the last one has no length and is left out
    assert intervals(snaps) == [Interval(0.0, 2.0, "r", "a", "ACTIVE")]
    assert intervals(snaps, 3.0)[-1] == Interval(2.0, 3.0, "r", "a", "DONE")
    assert intervals([]) == []


def test_a_state_flicker_of_one_tick_is_kept_and_intervals_tile_the_time():
    states = ["ACTIVE", "WORKING", "ACTIVE", "WORKING", "WORKING", "DONE"]
    snaps = [(0.05 * k, "robot", [("burger", s)]) for k, s in enumerate(states)]
    out = intervals(snaps, 1.0)
    assert [i.state for i in out] == ["ACTIVE", "WORKING", "ACTIVE", "WORKING", "DONE"]
    assert all(a.t_end == b.t_start for a, b in zip(out, out[1:]))
    assert out[0].t_start == 0.0 and out[-1].t_end == 1.0


def test_a_node_seen_late_starts_at_its_first_snapshot():
    snaps = [(0.0, "r", [("a", "ACTIVE")]), (1.0, "r", [("a", "ACTIVE"), ("b", "INACTIVE")])]
    assert intervals(snaps, 2.0) == [Interval(0.0, 2.0, "r", "a", "ACTIVE"), Interval(1.0, 2.0, "r", "b", "INACTIVE")]


# ---------------------------------------------------------------------------- the whole command


def messages():
    """hrc_tree.msg from the catkin devel space (skip in a plain checkout without a build)."""
    try:
        import rosbag  # noqa: F401
        from hrc_tree import msg
    except ImportError as err:
        pytest.skip("no ROS messages here (%s): run with tools/with-env after make build" % err)
    return msg


def status(msg, agent, kind, t, states):
    import rospy
    out = msg.TreeStatus(agent=agent, kind=kind, tick=int(t * 20))
    out.header.stamp = rospy.Time.from_sec(t)
    out.nodes = [msg.NodeStatus(name=n, kind=KINDS.get(n, "LEAF"), state=s, object="" if n in KINDS else n)
                 for n, s in zip(TEA, states)]
    return out


def write_bag(path):
    """The paper's story, coarsely: both on the cup, the robot keeps it, the human the teapot."""
    import rosbag
    import rospy
    msg = messages()
    t0 = 1000.0
    robot = [(0.0, "AAAAIII"), (0.5, "WWWAIII"), (4.0, "AADAIII"), (6.0, "DDDDAAA"), (8.0, "DDDDDDD")]
    human = [(0.0, "AAAAIII"), (1.0, "WWWAIII"), (3.0, "AAAAIII"), (4.0, "WWDWIII"), (6.0, "DDDDAAA"),
             (8.0, "DDDDDDD")]
    code = {"A": "ACTIVE", "I": "INACTIVE", "W": "WORKING", "D": "DONE"}
    with rosbag.Bag(path, "w") as bag:
        for agent, kind, story in (("robot", "robot", robot), ("human", "human", human)):
            for (t, states), nxt in zip(story, story[1:] + [(9.0, None)]):
                k = t
                while k < nxt[0] - 1e-9:          # every tick, as the trees publish
                    bag.write("/hrc/%s/tree_status" % agent,
                              status(msg, agent, kind, t0 + k, [code[c] for c in states]),
                              rospy.Time.from_sec(t0 + k + 0.001))
                    k = round(k + 0.05, 6)
        issue = msg.Issue(id="robot-1", node="cup", object="cup", other_node="cup", other_object="cup",
                          agents=["robot", "human"], kind="collision")
        issue.header.stamp = rospy.Time.from_sec(t0 + 1.05)
        bag.write("/hrc/issue", issue, issue.header.stamp)
        issue.header.stamp = rospy.Time.from_sec(t0 + 2.05)      # published again while open: one marker
        bag.write("/hrc/issue", issue, issue.header.stamp)
        answer = msg.Resolution(issue_id="robot-1", node="cup", object="cup", winner="robot", heard="yes")
        answer.header.stamp = rospy.Time.from_sec(t0 + 3.0)
        bag.write("/hrc/resolution", answer, answer.header.stamp)
        line = msg.DialogueEvent(issue_id="robot-1", speaker="robot", kind="question", text="Should I grab the cup?")
        line.header.stamp = rospy.Time.from_sec(t0 + 1.1)
        bag.write("/hrc/dialogue", line, line.header.stamp)


@pytest.fixture(scope="module")
def bag(tmp_path_factory):
    path = str(tmp_path_factory.mktemp("bag") / "run.bag")
    write_bag(path)
    return path


def test_timeline_writes_the_png_and_the_csv(bag, tmp_path, capsys):
    png, table = str(tmp_path / "fig5.png"), str(tmp_path / "out.csv")
    assert timeline.main([bag, "-o", png, "--csv", table]) == 0
    assert "2 agents" in capsys.readouterr().out
    with open(png, "rb") as stream:
        data = stream.read()
    assert len(data) > 1000 and data[:8] == b"\x89PNG\r\n\x1a\n"
    with open(table, newline="", encoding="utf-8") as stream:
        rows = list(csv.reader(stream))
    assert rows[0] == ["t_start", "t_end", "agent", "node", "state"]
    body = [(float(a), float(b), agent, node, state) for a, b, agent, node, state in rows[1:]]
    assert (0.5, 4.0, "robot", "cup", "WORKING") in body
    assert (4.0, 6.0, "human", "teapot", "WORKING") in body
    assert (1.0, 3.0, "human", "cup", "WORKING") in body
    assert {r[2] for r in body} == {"robot", "human"}
    assert min(r[0] for r in body) == 0.0 and max(r[1] for r in body) == pytest.approx(8.95)
    for agent in ("robot", "human"):               # each agent's intervals tile its time, node by node
        for node in TEA:
            spans = sorted((r[0], r[1]) for r in body if r[2] == agent and r[3] == node)
            assert spans[0][0] == 0.0 and all(a[1] == b[0] for a, b in zip(spans, spans[1:]))


def test_the_title_is_the_bag_s_name_or_the_one_given(bag, tmp_path, monkeypatch):
    titles = []
    draw = timeline.draw
    monkeypatch.setattr(timeline, "draw", lambda *args: titles.append(args[3]) or draw(*args))
    png = str(tmp_path / "fig5.png")
    assert timeline.main([bag, "-o", png]) == 0
    assert timeline.main([bag, "-o", png, "--title", "The tea-table run"]) == 0
    assert titles == [os.path.basename(bag), "The tea-table run"]


def test_the_figure_has_one_panel_per_agent_robot_first_and_one_bar_row_per_node(bag):
    rec = timeline.read_bag(bag)
    assert rec.agents() == ["robot", "human"]
    assert [m.kind for m in rec.markers] == ["issue", "resolution"]
    assert rec.markers[0].t == pytest.approx(1.05) and "cup" in rec.markers[0].label
    assert '"yes"' in rec.markers[1].label and "robot" in rec.markers[1].label
    fig = timeline.draw(rec, intervals(rec.snapshots, rec.end))
    axes = fig.axes
    assert [ax.get_ylabel() for ax in axes] == ["robot", "human"]
    for ax in axes:
        labels = [t.get_text().split(" ")[0] for t in ax.get_yticklabels()]
        assert labels == TEA
        rows = sorted({round(b.get_paths()[0].vertices[:, 1].mean()) for b in ax.collections
                       if len(b.get_paths())})
        assert rows == list(range(len(TEA)))           # bars on every row
    leaves = timeline.draw(rec, intervals(rec.snapshots, rec.end), leaves_only=True)
    assert [t.get_text() for t in leaves.axes[0].get_yticklabels()] == ["cup", "teapot", "apple", "burger"]


def run_timeline(*args):
    return subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "timeline")] + list(args),
                          capture_output=True, text=True, timeout=120)


def test_errors_are_one_line_and_exit_2(tmp_path):
    messages()
    missing = run_timeline(str(tmp_path / "nope.bag"))
    junk = tmp_path / "junk.bag"
    junk.write_text("not a bag\n")
    bad = run_timeline(str(junk))
    for result, words in ((missing, "no such file"), (bad, "not a readable bag")):
        assert result.returncode == 2, result.stderr
        assert result.stderr.startswith("hrc_tree: error: ") and words in result.stderr
        assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr


def test_a_bag_without_tree_statuses_is_an_error(tmp_path, capsys):
    msg = messages()
    import rosbag
    import rospy
    path = str(tmp_path / "empty.bag")
    with rosbag.Bag(path, "w") as bag:
        bag.write("/hrc/dialogue", msg.DialogueEvent(speaker="robot", kind="said", text="hello"),
                  rospy.Time.from_sec(5.0))
    assert timeline.main([path, "-o", str(tmp_path / "x.png")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("hrc_tree: error: ") and "no /hrc/<agent>/tree_status" in err
    assert not (tmp_path / "x.png").exists()


@pytest.mark.parametrize("output,problem", [
    ("x.xyz", "matplotlib writes no '.xyz' file (give one of ."),
    ("BAG", "the bag itself: give the figure another name"),
    ("DIR", "a folder: give the figure's file name"),
])
def test_an_output_the_figure_cannot_be_written_to_is_refused_before_the_bag_is_read(bag, tmp_path, capsys,
                                                                                     output, problem):
    output = {"BAG": bag, "DIR": str(tmp_path)}.get(output, str(tmp_path / output))
    size = os.path.getsize(bag)
    assert timeline.main([bag, "-o", output]) == 2
    err = capsys.readouterr().err
    assert err.startswith("hrc_tree: error: -o %s: %s" % (output, problem)) and err.count("\n") == 1, err
    assert os.path.getsize(bag) == size and not (tmp_path.parent / (tmp_path.name + ".png")).exists()


def test_a_topic_of_another_type_is_left_out_and_absurd_stamps_are_redrawn_at_receive_time(tmp_path, capsys):
    msg = messages()
    import rosbag
    import rospy
    from std_msgs.msg import String
    path = str(tmp_path / "odd.bag")
    with rosbag.Bag(path, "w") as bag:
        for k in range(10):                      # 0.5 s of the robot; the last stamp is a year off
            stamp = 100.0 + 0.05 * k + (365 * 86400.0 if k == 9 else 0.0)
            bag.write("/hrc/robot/tree_status", status(msg, "robot", "robot", stamp, ["ACTIVE"] * len(TEA)),
                      rospy.Time.from_sec(100.0 + 0.05 * k))
        bag.write("/hrc/human/tree_status", String(data="not a tree"), rospy.Time.from_sec(100.1))
        bag.write("/hrc/issue", String(data="not an issue"), rospy.Time.from_sec(100.2))
    assert timeline.main([path, "-o", str(tmp_path / "odd.png")]) == 0
    captured = capsys.readouterr()
    assert "hrc_tree: warning: /hrc/human/tree_status: left out: it carries std_msgs/String, not hrc_tree/TreeStatus" \
        in captured.err
    assert "hrc_tree: warning: /hrc/issue: left out: it carries std_msgs/String, not hrc_tree/Issue" in captured.err
    assert "/hrc/robot/tree_status: 1 messages stamped more than 10 s from when the bag received them" in captured.err
    assert "1 agents" in captured.out and "0 collisions" in captured.out
    assert timeline.read_bag(path).end < 1.0                  # not a year long


def test_the_stamp_window_is_an_option(tmp_path, capsys):
    msg = messages()
    import rosbag
    import rospy
    path = str(tmp_path / "late.bag")
    with rosbag.Bag(path, "w") as bag:               # every status stamped 0.5 s before it was received
        for k in range(10):
            bag.write("/hrc/robot/tree_status", status(msg, "robot", "robot", 100.0 + 0.05 * k, ["ACTIVE"] * len(TEA)),
                      rospy.Time.from_sec(100.5 + 0.05 * k))
    assert timeline.read_bag(path).warnings == []
    assert timeline.read_bag(path, 0.3).warnings == [
        "/hrc/robot/tree_status: 10 messages stamped more than 0.3 s from when the bag received them: "
        "drawn at the receive time"]
    assert timeline.main([path, "-o", str(tmp_path / "late.png"), "--stamp-window", "0.3"]) == 0
    assert "10 messages stamped more than 0.3 s" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_:
        timeline.main([path, "--stamp-window", "0"])
    assert exit_.value.code == 2
    assert "--stamp-window must be > 0 s, got 0" in capsys.readouterr().err
