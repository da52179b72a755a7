"""``python -m hrc_tree intention-replay``: the intention tracker on a recorded hand track.

    python -m hrc_tree intention-replay --objects FILE --track CSV [--config FILE] [--rule R]
        [--person FILE] [--frame-rate HZ] [--json]

`--objects`: a task file with an ``objects:`` mapping (config/tea_table.yaml); the objects stay at
their start positions. `--track`: a CSV of hand positions in the table frame (metres), one frame a
line: ``t,x,y,z`` (seconds, any origin), with or without a header line, or the export of the hand
topic by ``rostopic echo -p /hrc/hand > track.csv`` (its ``field.header.stamp`` in nanoseconds and
``field.point.x/y/z`` columns; other columns are ignored). Blank lines are ignored; a frame whose
x, y, z are empty saw no hand. The track may start anywhere (no home zone is needed) and have any
rate: the Started margin counts frames at the track's own rate (its median frame interval) unless
--frame-rate is given. `--person`: a person file (hrc_tree.person) to start from; it is updated
with what the replay learns. Prints every frame's SimScore and Chance per object and the Started /
Done events; with --json one JSON object per line: ``{"type": "frame", "t", "hand": [x, y, z] |
null, "objects": [{object, sim_score, chance, started, done}]}`` and ``{"type": "started" | "done" |
"withdrawn", "t", "object"}``. Exit 2 on a user's mistake.
"""

import argparse
import json
import math
import statistics
import sys
from dataclasses import asdict, replace
from typing import List, Optional, Sequence, Tuple

from hrc_tree.intention import (RULES, IntentionConfig, IntentionTracker, ObjectStatusView,
                                default_config_path, load_intention_config)
from hrc_tree.files import read_text, read_yaml
from hrc_tree.person import PersonModel
from hrc_tree.tree import TreeError, objects_from_data

Frame = Tuple[float, Optional[Tuple[float, float, float]]]
# header names of the time and position columns, and how many seconds one unit of the time is
TIME_COLUMNS = (("t", 1.0), ("time", 1.0), ("stamp", 1.0), ("field.header.stamp", 1e-9), ("%time", 1e-9))
POSITION_COLUMNS = (("x", "y", "z"), ("field.point.x", "field.point.y", "field.point.z"),
                    ("point.x", "point.y", "point.z"))


def _columns(header: List[str], path: str) -> Tuple[int, float, Tuple[int, int, int]]:
    """(time column, its unit in seconds, x/y/z columns) named by a header line."""
    names = [h.strip().lower() for h in header]
    time = next(((names.index(name), unit) for name, unit in TIME_COLUMNS if name in names), None)
    xyz = next((tuple(names.index(n) for n in group) for group in POSITION_COLUMNS
                if all(n in names for n in group)), None)
    if time is None or xyz is None:
        raise TreeError(path, "line 1", "the header names no time column (t, time, stamp, field.header.stamp, "
                        "%%time) or no x, y, z (x, y, z or field.point.x/y/z): %r" % ",".join(header))
    return time[0], time[1], xyz  # type: ignore[return-value]


def read_track(path: str) -> List[Frame]:
    """The frames of a track CSV (see the module's doc); TreeError naming the file and line on a
    bad line."""
    lines = read_text(path, "CSV").splitlines()
    frames: List[Frame] = []
    layout: Optional[Tuple[int, float, Tuple[int, int, int]]] = None
    first = True
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        fields = [f.strip() for f in line.split(",")]
        if first:
            first = False
            if not _is_number(fields[0]):      # a header line
                layout = _columns(fields, path)
                continue
        where = "line %d" % number
        if layout is None:
            if len(fields) != 4:
                raise TreeError(path, where, "expected 4 fields t,x,y,z, got %d: %r" % (len(fields), line))
            column, unit, xyz = 0, 1.0, (1, 2, 3)
        else:
            column, unit, xyz = layout
            if len(fields) <= max(column, *xyz):
                raise TreeError(path, where, "expected at least %d fields, got %d: %r"
                                % (max(column, *xyz) + 1, len(fields), line))
        if not _is_number(fields[column]):
            raise TreeError(path, where, "the time %r is not a finite number" % fields[column])
        t = float(fields[column]) * unit
        if frames and t < frames[-1][0]:
            raise TreeError(path, where, "time goes backwards (%g after %g)" % (t, frames[-1][0]))
        position = [fields[k] for k in xyz]
        if position == ["", "", ""]:
            frames.append((t, None))
            continue
        if not all(_is_number(f) for f in position):
            raise TreeError(path, where, "x, y, z must be finite numbers (or all empty: no hand), got %r"
                            % ",".join(position))
        frames.append((t, (float(position[0]), float(position[1]), float(position[2]))))
    return frames


def track_rate(frames: Sequence[Frame]) -> Optional[float]:
    """The track's frame rate (Hz) from its median frame interval; None for fewer than 2 frames."""
    gaps = [b[0] - a[0] for a, b in zip(frames, frames[1:]) if b[0] > a[0]]
    return 1.0 / statistics.median(gaps) if gaps else None


def _is_number(text: str) -> bool:
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Replay a hand track through the intention tracker; 0, or 2 on a user's mistake."""
    parser = argparse.ArgumentParser(
        prog="python -m hrc_tree intention-replay",
        description="Run the intention tracker (SimScore, Chance, Started, Done) on a recorded hand track.")
    parser.add_argument("--objects", required=True, metavar="FILE", help="a task file with an 'objects:' mapping")
    parser.add_argument("--track", required=True, metavar="CSV",
                        help="hand positions: t,x,y,z per line, or a 'rostopic echo -p /hrc/hand' export")
    parser.add_argument("--config", default=None, metavar="FILE",
                        help="intention settings (default config/intention.yaml)")
    parser.add_argument("--rule", choices=RULES, default=None, help="override the config's rule")
    parser.add_argument("--person", default=None, metavar="FILE",
                        help="a person file to start from; updated with what the replay learns")
    parser.add_argument("--frame-rate", type=float, default=None, metavar="HZ",
                        help="the track's frame rate (default: from its median frame interval)")
    parser.add_argument("--json", action="store_true", help="one JSON object per line instead of text")
    args = parser.parse_args(list(sys.argv[1:] if argv is None else argv))
    try:
        data = read_yaml(args.objects)
        if not isinstance(data, dict) or "objects" not in data:
            raise TreeError(args.objects, "", "expected a mapping with an 'objects:' key")
        objects = objects_from_data(data["objects"], args.objects)
        if not objects:
            raise TreeError(args.objects, "objects", "empty: the tracker needs at least one object")
        config_path = args.config or default_config_path()
        config = load_intention_config(config_path) if config_path else IntentionConfig()
        if args.rule:
            config = replace(config, rule=args.rule)
        frames = read_track(args.track)
        rate = args.frame_rate if args.frame_rate is not None else track_rate(frames)
        if rate is not None:
            if not (math.isfinite(rate) and rate > 0):
                raise TreeError("--frame-rate", "", "expected a rate > 0 Hz, got %r" % rate)
            config = replace(config, frame_rate=rate)
        person = PersonModel.load(args.person) if args.person else PersonModel()
    except TreeError as err:
        print("hrc_tree: error: %s" % err, file=sys.stderr)
        return 2
    tracker = IntentionTracker(objects, config, person)
    names = tracker.names
    if not args.json:
        print("hrc_tree intention replay of %s: rule %s, %d frames at %s Hz" % (
            args.track, config.rule, len(frames), "%.3g" % rate if rate else "?"))
        print("%8s  %-20s  %s" % ("t (s)", "hand x, y, z (m)", "  ".join("%-12s" % n[:12] for n in names)))
    before = tracker.status()
    for t, hand in frames:
        views = tracker.update_hand(hand, t)
        events = [(kind, new.object) for old, new in zip(before, views)
                  for kind, now in (("started", new.started and not old.started), ("done", new.done and not old.done),
                                    ("withdrawn", old.started and not new.started and not new.done))
                  if now]
        before = views
        if args.json:
            print(json.dumps({"type": "frame", "t": t, "hand": list(hand) if hand else None,
                              "objects": [asdict(view) for view in views]}))
            for kind, name in events:
                print(json.dumps({"type": kind, "t": t, "object": name}))
        else:
            print(_frame_line(t, hand, views))
            for kind, name in events:
                print("%8.3f  %s %s" % (t, kind.capitalize(), name))
    if args.person and tracker.learned:
        try:
            person.save(args.person)
        except OSError as err:
            print("hrc_tree: error: %s: cannot write the person file (%s)" % (args.person, err.strerror or err),
                  file=sys.stderr)
            return 2
    return 0


def _frame_line(t: float, hand: Optional[Tuple[float, float, float]], views: List[ObjectStatusView]) -> str:
    where = "%6.3f %6.3f %6.3f" % hand if hand else "%-20s" % "no hand"
    cells = ["%5.2f %4.0f%s%s" % (v.sim_score, v.chance, "S" if v.started else " ", "D" if v.done else " ")
             for v in views]
    return "%8.3f  %-20s  %s" % (t, where, "  ".join(cells))
