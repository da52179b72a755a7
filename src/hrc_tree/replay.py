"""``python -m hrc_tree intention-replay``: the intention tracker on a recorded hand track.

    python -m hrc_tree intention-replay --objects FILE --track CSV [--config FILE] [--rule R] [--json]

`--objects`: a task file with an ``objects:`` mapping (config/tea_table.yaml); the objects stay at
their start positions. `--track`: CSV lines ``t,x,y,z`` (seconds; table frame, metres), an optional
header line, blank lines ignored; ``t,,,`` is a frame in which no hand was seen. Prints every frame's
SimScore and Chance per object and the Started / Done events; with --json one JSON object per line:
``{"type": "frame", "t", "hand": [x, y, z] | null, "objects": [{object, sim_score, chance, started,
done}]}`` and ``{"type": "started" | "done", "t", "object"}``. Exit 2 on a user's mistake.
"""

import argparse
import json
import math
import sys
from dataclasses import asdict, replace
from typing import List, Optional, Sequence, Tuple

from hrc_tree.intention import (RULES, IntentionConfig, IntentionTracker, ObjectStatusView,
                                default_config_path, load_intention_config)
from hrc_tree.files import read_yaml
from hrc_tree.tree import TreeError, objects_from_data

Frame = Tuple[float, Optional[Tuple[float, float, float]]]


def read_track(path: str) -> List[Frame]:
    """The frames of a track CSV (t,x,y,z); TreeError naming the file and line on a bad line."""
    try:
        with open(path, "r", encoding="utf-8") as stream:
            lines = stream.read().splitlines()
    except OSError as err:
        raise TreeError(path, "", "cannot read the file (%s)" % (err.strerror or err)) from None
    frames: List[Frame] = []
    first = True
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        fields = [f.strip() for f in line.split(",")]
        if first:
            first = False
            if not _is_number(fields[0]):      # a header line
                continue
        where = "line %d" % number
        if len(fields) != 4:
            raise TreeError(path, where, "expected 4 fields t,x,y,z, got %d: %r" % (len(fields), line))
        if not _is_number(fields[0]):
            raise TreeError(path, where, "the time %r is not a finite number" % fields[0])
        t = float(fields[0])
        if frames and t < frames[-1][0]:
            raise TreeError(path, where, "time goes backwards (%g after %g)" % (t, frames[-1][0]))
        if fields[1:] == ["", "", ""]:
            frames.append((t, None))
            continue
        if not all(_is_number(f) for f in fields[1:]):
            raise TreeError(path, where, "x, y, z must be finite numbers (or all empty: no hand), got %r"
                            % ",".join(fields[1:]))
        frames.append((t, (float(fields[1]), float(fields[2]), float(fields[3]))))
    return frames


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
    parser.add_argument("--track", required=True, metavar="CSV", help="hand positions: t,x,y,z per line")
    parser.add_argument("--config", default=None, metavar="FILE",
                        help="intention settings (default config/intention.yaml)")
    parser.add_argument("--rule", choices=RULES, default=None, help="override the config's rule")
    parser.add_argument("--json", action="store_true", help="one JSON object per line instead of text")
    args = parser.parse_args(list(sys.argv[1:] if argv is None else argv))
    try:
        data = read_yaml(args.objects)
        if not isinstance(data, dict) or "objects" not in data:
            raise TreeError(args.objects, "", "expected a mapping with an 'objects:' key")
        objects = objects_from_data(data["objects"], args.objects)
        config_path = args.config or default_config_path()
        config = load_intention_config(config_path) if config_path else IntentionConfig()
        if args.rule:
            config = replace(config, rule=args.rule)
        frames = read_track(args.track)
    except TreeError as err:
        print("hrc_tree: error: %s" % err, file=sys.stderr)
        return 2
    tracker = IntentionTracker(objects, config)
    names = tracker.names
    if not args.json:
        print("hrc_tree intention replay of %s: rule %s, %d frames" % (args.track, config.rule, len(frames)))
        print("%8s  %-20s  %s" % ("t (s)", "hand x, y, z (m)", "  ".join("%-12s" % n[:12] for n in names)))
    before = tracker.status()
    for t, hand in frames:
        views = tracker.update_hand(hand, t)
        events = [(kind, new.object) for old, new in zip(before, views)
                  for kind, was, now in (("started", old.started, new.started), ("done", old.done, new.done))
                  if now and not was]
        before = views
        if args.json:
            print(json.dumps({"type": "frame", "t": t, "hand": list(hand) if hand else None,
                              "objects": [asdict(view) for view in views]}))
            for kind, name in events:
                print(json.dumps({"type": kind, "t": t, "object": name}))
        else:
            print(_frame_line(t, hand, views))
            for kind, name in events:
                print("%8.3f  %s %s" % (t, "Started" if kind == "started" else "Done", name))
    return 0


def _frame_line(t: float, hand: Optional[Tuple[float, float, float]], views: List[ObjectStatusView]) -> str:
    where = "%6.3f %6.3f %6.3f" % hand if hand else "%-20s" % "no hand"
    cells = ["%5.2f %4.0f%s%s" % (v.sim_score, v.chance, "S" if v.started else " ", "D" if v.done else " ")
             for v in views]
    return "%8.3f  %-20s  %s" % (t, where, "  ".join(cells))
