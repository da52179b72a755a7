"""`python -m hrc_tree intention-replay`: a recorded hand track through the intention tracker."""

import json

import numpy as np
import pytest

from conftest import config_path
from hrc_tree import replay
from hrc_tree.geometry import min_jerk

TEA_TABLE = config_path("tea_table.yaml")


def teapot_track(path, header=True, gap=False):
    """A noise-free reach from a rest at (0.55, 0, 0.15) to beside the teapot (the cup is in line
    behind it), written as a track CSV; returns the path as a string."""
    rest, end = np.array([0.55, 0.0, 0.15]), np.array([0.23, -0.09, 0.05])
    t = np.arange(0.0, 2.0, 1 / 30)
    hands = rest + min_jerk((t - 0.5) / 1.2)[:, None] * (end - rest)
    lines = ["t,x,y,z"] if header else []
    for k, (time, hand) in enumerate(zip(t, hands)):
        lines.append("%.4f,,," % time if gap and k == 5 else "%.4f,%.4f,%.4f,%.4f" % ((time,) + tuple(hand)))
        if k == 3:
            lines.append("")
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def test_the_replay_prints_scores_and_the_started_event(tmp_path, capsys):
    track = teapot_track(tmp_path / "reach.csv", gap=True)
    assert replay.main(["--objects", TEA_TABLE, "--track", track]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("hrc_tree intention replay of %s: rule bayes, 60 frames" % track)
    assert "cup" in out[1] and "burger" in out[1]
    assert sum("no hand" in line for line in out) == 1
    events = [line.split(None, 1)[1] for line in out if "Started" in line or "Done" in line]
    assert events == ["Started teapot"]


def test_the_json_replay_gives_frames_and_events(tmp_path, capsys):
    track = teapot_track(tmp_path / "reach.csv", header=False)
    assert replay.main(["--objects", TEA_TABLE, "--track", track, "--json"]) == 0
    records = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    frames = [r for r in records if r["type"] == "frame"]
    assert len(frames) == 60 and [o["object"] for o in frames[0]["objects"]] == ["cup", "teapot", "apple", "burger"]
    assert set(frames[-1]["objects"][1]) == {"object", "sim_score", "chance", "started", "done"}
    started = [r for r in records if r["type"] == "started"]
    assert [r["object"] for r in started] == ["teapot"]
    assert frames[-1]["objects"][1]["started"] and started[0]["t"] > 0.5


def test_the_papers_rule_takes_the_cup_behind_the_teapot(tmp_path, capsys):
    track = teapot_track(tmp_path / "reach.csv")
    assert replay.main(["--objects", TEA_TABLE, "--track", track, "--json", "--rule", "paper"]) == 0
    records = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [r["object"] for r in records if r["type"] == "started"] == ["cup"]


@pytest.mark.parametrize("content, problem", [
    ("t,x,y,z\n0.0,0.5,0.0,0.1\n0.1,0.5,zero,0.1\n", "line 3: x, y, z must be finite numbers"),
    ("0.0,0.5,0.0,0.1\n\n0.1,0.5,0.0\n", "line 3: expected 4 fields t,x,y,z, got 3"),
    ("0.5,0.5,0.0,0.1\n0.4,0.5,0.0,0.1\n", "line 2: time goes backwards"),
    ("t,x,y,z\nnow,0.5,0.0,0.1\n", "line 2: the time 'now' is not a finite number"),
])
def test_a_bad_track_line_exits_2_naming_the_file_and_line(tmp_path, capsys, content, problem):
    track = tmp_path / "bad.csv"
    track.write_text(content)
    assert replay.main(["--objects", TEA_TABLE, "--track", str(track)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("hrc_tree: error: %s: %s" % (track, problem)) and err.count("\n") == 1


def test_a_bad_objects_file_exits_2_with_one_line(tmp_path, capsys):
    track = teapot_track(tmp_path / "reach.csv")
    missing = str(tmp_path / "nowhere.yaml")
    assert replay.main(["--objects", missing, "--track", track]) == 2
    err = capsys.readouterr().err
    assert err.startswith("hrc_tree: error: %s: cannot read the file" % missing) and err.count("\n") == 1
    no_objects = tmp_path / "task.yaml"
    no_objects.write_text("task: {name: cup, object: cup}\n")
    assert replay.main(["--objects", str(no_objects), "--track", track]) == 2
    assert "expected a mapping with an 'objects:' key" in capsys.readouterr().err
    bad_pose = tmp_path / "pose.yaml"
    bad_pose.write_text("objects:\n  cup: {start: [0, 0], goal: [0, 0, 0]}\n")
    assert replay.main(["--objects", str(bad_pose), "--track", track]) == 2
    assert "objects/cup/start: expected a position [x, y, z]" in capsys.readouterr().err
    empty = tmp_path / "empty.yaml"
    empty.write_text("objects: {}\n")
    assert replay.main(["--objects", str(empty), "--track", track]) == 2
    assert "%s: objects: empty" % empty in capsys.readouterr().err


def test_a_track_that_is_not_text_exits_2_and_a_byte_order_mark_is_read(tmp_path, capsys):
    binary = tmp_path / "track.csv"
    binary.write_bytes(b"t,x,y,z\n0.0,\xdd0.5,0.0,0.1\n")
    assert replay.main(["--objects", TEA_TABLE, "--track", str(binary)]) == 2
    err = capsys.readouterr().err
    assert err == "hrc_tree: error: %s: not a text CSV file (byte 0xdd at offset 12 is not UTF-8)\n" % binary
    marked = tmp_path / "marked.csv"
    marked.write_bytes(b"\xef\xbb\xbf" + open(teapot_track(tmp_path / "reach.csv"), "rb").read())
    assert len(replay.read_track(str(marked))) == 60
    assert replay.main(["--objects", TEA_TABLE, "--track", str(marked), "--frame-rate", "0"]) == 2
    assert "--frame-rate: expected a rate > 0 Hz, got 0.0" in capsys.readouterr().err


def test_a_bad_config_exits_2(tmp_path, capsys):
    track = teapot_track(tmp_path / "reach.csv")
    config = tmp_path / "config.yaml"
    config.write_text("intention: {margin: -1}\n")
    assert replay.main(["--objects", TEA_TABLE, "--track", track, "--config", str(config)]) == 2
    assert "intention/margin" in capsys.readouterr().err


def rostopic_track(path, rest=(0.4, 0.25, 0.1), end=(0.23, -0.09, 0.05), rate=15.0):
    """The same kind of reach exported by `rostopic echo -p /hrc/hand`: stamps in nanoseconds, the
    position in field.point.*, from a rest that is not the old home zone, at 15 Hz."""
    rest, end = np.array(rest), np.array(end)
    t = np.arange(0.0, 2.4, 1 / rate)
    hands = rest + min_jerk((t - 0.6) / 1.2)[:, None] * (end - rest)
    lines = ["%time,field.header.seq,field.header.stamp,field.header.frame_id,"
             "field.point.x,field.point.y,field.point.z"]
    for k, (time, hand) in enumerate(zip(t, hands)):
        stamp = int(round((1.79e9 + time) * 1e9))
        lines.append("%d,%d,%d,table,%.4f,%.4f,%.4f" % ((stamp + 1000, k, stamp) + tuple(hand)))
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def test_a_rostopic_export_from_anywhere_at_any_rate_is_read(tmp_path, capsys):
    track = rostopic_track(tmp_path / "hand.csv")
    frames = replay.read_track(track)
    assert len(frames) == 36 and frames[0][1] == pytest.approx((0.4, 0.25, 0.1))
    assert frames[1][0] - frames[0][0] == pytest.approx(1 / 15, abs=1e-6)
    assert replay.track_rate(frames) == pytest.approx(15.0, rel=1e-3)
    assert replay.main(["--objects", TEA_TABLE, "--track", track]) == 0
    out = capsys.readouterr().out.splitlines()
    assert "36 frames at 15 Hz" in out[0]
    assert [line.split(None, 1)[1] for line in out if "Started" in line] == ["Started teapot"]


def test_a_header_without_a_time_or_a_position_is_a_mistake(tmp_path, capsys):
    track = tmp_path / "odd.csv"
    track.write_text("when,x,y,z\n0.0,0.5,0.0,0.1\n")
    assert replay.main(["--objects", TEA_TABLE, "--track", str(track)]) == 2
    assert "line 1: the header names no time column" in capsys.readouterr().err


def test_the_replay_learns_into_the_person_file(tmp_path, capsys):
    """A reach that stops beside the teapot and carries it away teaches nothing without Done (the
    objects stay put in a replay); the file is read and left alone."""
    person = tmp_path / "ann.yaml"
    person.write_text("reaches: 2\nrecent: {log_duration: [0.1, 0.2], stop_along: [-0.05, -0.06], "
                      "stop_across: [0.0, 0.01], curve: [0.0, 0.01], skew: [0.0, 0.0]}\n")
    track = teapot_track(tmp_path / "reach.csv")
    assert replay.main(["--objects", TEA_TABLE, "--track", track, "--person", str(person), "--json"]) == 0
    records = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [r["object"] for r in records if r["type"] == "started"] == ["teapot"]
    assert "reaches: 2" in person.read_text()
    person.write_text("reaches: many\n")
    assert replay.main(["--objects", TEA_TABLE, "--track", track, "--person", str(person)]) == 2
    assert "reaches: expected a whole number" in capsys.readouterr().err


def test_the_replay_reports_a_withdrawn_started(tmp_path, capsys):
    """To the teapot, then back to the person's side without it: Started, then withdrawn."""
    rest, end, back = np.array([0.55, 0.0, 0.15]), np.array([0.23, -0.09, 0.05]), np.array([0.6, 0.3, 0.12])
    t = np.arange(0.0, 4.0, 1 / 30)
    hands = (rest + min_jerk((t - 0.5) / 1.2)[:, None] * (end - rest)
             + min_jerk((t - 2.4) / 1.0)[:, None] * (back - end))
    path = tmp_path / "there_and_back.csv"
    path.write_text("\n".join("%.4f,%.4f,%.4f,%.4f" % ((time,) + tuple(h)) for time, h in zip(t, hands)) + "\n")
    assert replay.main(["--objects", TEA_TABLE, "--track", str(path), "--json"]) == 0
    events = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [(r["type"], r["object"]) for r in events if r["type"] != "frame"] == [
        ("started", "teapot"), ("withdrawn", "teapot")]
