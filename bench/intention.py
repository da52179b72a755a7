#!/usr/bin/env python3
"""Benchmark of human-intention recognition: hand-detection speed, intention earliness and accuracy.

Prints figures; measures, asserts nothing. Usage:
    tools/with-env python bench/intention.py [--quick] [--json] [--reaches N] [--config FILE]

(a) hrc_tree.hand.detect_hand: frames per second at 640×480 on one core (cv2.setNumThreads(1)), on
    synthetic RGB-D frames, for 16UC1 and 32FC1 depth. (b) hrc_tree.intention.IntentionTracker on
    simulated reaches shaped like a person's, for both rules × 2 layouts × 2 noise levels × 2 rates:
    how often Started names the right object, a wrong one or none, and how early.
"""

import argparse
import json
import math
import os
import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")   # one core: before numpy is imported
os.environ.setdefault("OMP_NUM_THREADS", "1")
import cv2  # noqa: E402
import numpy as np  # noqa: E402

try:
    import hrc_tree  # noqa: F401
except ImportError:  # run from a checkout: use src/ next to bench/
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))
from hrc_tree.geometry import look_at  # noqa: E402
from hrc_tree.hand import CameraModel, HandDetectorConfig, detect_hand, load_hand_config  # noqa: E402
from hrc_tree.intention import (RULES, IntentionConfig, IntentionTracker, default_config_path,  # noqa: E402
                                load_intention_config)
from hrc_tree.files import read_yaml  # noqa: E402
from hrc_tree.reach import random_reach  # noqa: E402
from hrc_tree.tree import objects_from_data  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SHARES = tuple(round(0.1 * k, 1) for k in range(1, 11))
TIGHT_SCALE = 0.5        # the tight layout: the tea table's positions pulled halfway to their centre
REST_S = 0.5             # s the hand rests before a reach
HOME_JITTER = 0.015      # m between the home zone's centre and where the hand rests
IN_LINE = 0.10           # m: another object this close to the target's line (seen from the rest) is "in line"
SKIN = (120, 160, 220)   # BGR of the synthetic hand (HSV 9, 116, 220)
RED = (0, 0, 200)        # BGR of Baxter's arm: skin for the HSV range, outside the workspace


# --------------------------------------------------------------------------- (a) hand detection


def bench_camera() -> CameraModel:
    """A Kinect-v1-like 640×480 camera 1.1 m up behind the robot, looking at the person's side."""
    return CameraModel(525.0, 525.0, 319.5, 239.5, 640, 480, look_at((-0.9, 0.0, 1.1), (0.35, 0.0, 0.0)))


def synthetic_frame(camera: CameraModel, rng: np.random.Generator) -> Tuple[np.ndarray, np.ndarray]:
    """A cluttered table scene (32FC1 depth of the table and the floor), a skin-coloured hand over the
    table, and a red arm on the robot's side outside the workspace."""
    c = camera.table_coefficients()
    origin = camera.camera_to_table[:3, 3]
    down = np.minimum(c[2], -1e-6)
    to_table = -origin[2] / down
    on_table = (np.abs(origin[0] + to_table * c[0]) < 0.8) & (np.abs(origin[1] + to_table * c[1]) < 0.8)
    depth = np.where(on_table, to_table, np.minimum(-(origin[2] + 0.75) / down, 8.0)).astype(np.float32)
    bgr = np.full((camera.height, camera.width, 3), (150, 140, 130), dtype=np.uint8)
    palette = [(200, 100, 50), (60, 160, 60), (128, 128, 128), (240, 240, 240), (30, 30, 30), (180, 60, 120)]
    for _ in range(25):
        x, y = int(rng.integers(camera.width)), int(rng.integers(camera.height))
        cv2.rectangle(bgr, (x, y), (x + int(rng.integers(10, 120)), y + int(rng.integers(10, 90))),
                      palette[int(rng.integers(len(palette)))], -1)
    cv2.add(bgr, rng.integers(0, 12, bgr.shape, dtype=np.uint8), dst=bgr)
    hand = (rng.uniform(0.1, 0.5), rng.uniform(-0.3, 0.3), rng.uniform(0.05, 0.2))
    for point, radius, colour in ((hand, 25, SKIN), ((-0.5, rng.uniform(-0.3, 0.3), 0.35), 45, RED)):
        u, v = camera.project(np.array(point))
        disc = np.zeros(depth.shape, dtype=np.uint8)
        cv2.circle(disc, (int(round(float(u))), int(round(float(v)))), radius, 255, -1)
        bgr[disc > 0] = colour
        depth[disc > 0] = camera.to_camera(np.array(point))[2]
    return bgr, depth


def hand_bench(config: HandDetectorConfig, frames: int, repeats: int) -> Dict[str, Any]:
    """Frames per second of detect_hand on `frames` synthetic frames, best of `repeats`."""
    cv2.setNumThreads(1)
    camera = bench_camera()
    rng = np.random.default_rng(7)
    scenes = [synthetic_frame(camera, rng) for _ in range(8)]
    found = sum(detect_hand(bgr, depth, camera, config) is not None for bgr, depth in scenes)
    result: Dict[str, Any] = {"width": 640, "height": 480, "frames": frames, "repeats": repeats,
                              "detected": "%d/%d" % (found, len(scenes)), "load": os.getloadavg()[0]}
    for name, convert in (("32FC1", lambda d: d), ("16UC1", lambda d: (d * 1000).astype(np.uint16))):
        inputs = [(bgr, convert(depth)) for bgr, depth in scenes]
        best = math.inf
        for _ in range(repeats):
            start = time.perf_counter()
            for i in range(frames):
                bgr, depth = inputs[i % len(inputs)]
                detect_hand(bgr, depth, camera, config)
            best = min(best, time.perf_counter() - start)
        result["fps_" + name] = frames / best
    return result


# --------------------------------------------------------------------------- (b) intention


def simulate_reach(rng: np.random.Generator, objects: np.ndarray, rate: float,
                   noise: float) -> Tuple[int, float, np.ndarray, np.ndarray, np.ndarray]:
    """One reach: (target index, duration T, frame times, hand positions n×3, rest position).

    The onset is at t = 0. The hand rests (0.5 s) at a random spot on the person's side of the
    table, then moves as hrc_tree.reach.random_reach draws it (minimum-jerk over 1-1.5 s, a lift
    arc of 3-12 cm, a lateral curve of up to ±4 cm, to a grasp point 3-6 cm beside the object and
    2-6 cm above it); it rests there 0.3 s. Every position gets Gaussian noise of `noise` m per axis.
    """
    target = int(rng.integers(len(objects)))
    start = np.array([rng.uniform(0.45, 0.65), rng.uniform(-0.30, 0.30), rng.uniform(0.05, 0.20)])
    path = random_reach(rng, start, objects[target])
    t = np.arange(-REST_S + rng.uniform(0.0, 1.0 / rate), path.duration + 0.3, 1.0 / rate)
    hands = path.at(t)
    return target, path.duration, t, hands + rng.normal(0.0, noise, hands.shape), start


def geometry(objects: np.ndarray, target: int, rest: np.ndarray) -> str:
    """'apart', or, when another object lies within IN_LINE of the target's line from the rest,
    'target in front' (the target is the nearer of the two) or 'target behind'."""
    gaps = objects[:, :2] - rest[:2]
    lengths = np.linalg.norm(gaps, axis=1)
    angles = np.arctan2(gaps[:, 1], gaps[:, 0])
    apart = np.abs((angles - angles[target] + math.pi) % (2 * math.pi) - math.pi)
    lateral = np.minimum(lengths, lengths[target]) * np.sin(np.minimum(apart, math.pi / 2))
    lateral[target] = math.inf
    other = int(np.argmin(lateral))
    if lateral[other] > IN_LINE:
        return "apart"
    return "target in front" if lengths[target] < lengths[other] else "target behind"


GEOMETRIES = ("apart", "target in front", "target behind")
LEADER_AT = (1 / 3, 0.5)     # shares of the reach at which the leading SimScore is read


def is_leader(views: Sequence[Any], target: int) -> bool:
    """Does the target have the highest SimScore of the frame, alone and above 0? (After Started,
    the Started object counts.)"""
    scores = [v.sim_score for v in views]
    best = max(scores)
    return best > 0 and scores[target] == best and scores.count(best) == 1


def run_reaches(config: IntentionConfig, objects: Dict[str, Tuple[Any, Any]], count: int, rate: float,
                noise: float, seed: int) -> Dict[str, Any]:
    """`count` simulated reaches, a fresh tracker each: the shares of right / wrong / no Started, and
    the share right by each share of the reach elapsed (time since the onset / duration)."""
    rng = np.random.default_rng(seed)
    names = list(objects)
    positions = np.array([objects[n][0] for n in names], dtype=float)
    right_at: List[float] = []
    wrong = 0
    by_geometry = {g: [0, 0] for g in GEOMETRIES}    # reaches, right by half of the reach
    leader = {share: 0 for share in LEADER_AT}        # reaches whose leading SimScore names the target
    for _ in range(count):
        target, duration, times, hands, rest = simulate_reach(rng, positions, rate, noise)
        offset = rng.normal(size=3)
        home = rest + offset * (HOME_JITTER * rng.uniform() ** (1 / 3) / np.linalg.norm(offset))
        tracker = IntentionTracker(objects, replace(config, home_centre=tuple(home), frame_rate=rate))
        started, at = None, math.inf
        due = list(LEADER_AT)                          # shares at which the leading SimScore is read
        for t, hand in zip(times, hands):
            views = tracker.update_hand(hand, float(t))
            while due and t >= due[0] * duration:
                leader[due.pop(0)] += is_leader(views, target) if started is None else started == names[target]
            if tracker.started is not None and started is None:
                started, at = tracker.started, float(t) / duration
            if started is not None and not due:
                break
        for share in due:
            leader[share] += started == names[target]
        kind = by_geometry[geometry(positions, target, rest)]
        kind[0] += 1
        if started == names[target]:
            right_at.append(at)
            kind[1] += at <= 0.5
        elif started is not None:
            wrong += 1
    return {
        "reaches": count,
        "right": len(right_at) / count,
        "wrong": wrong / count,
        "none": (count - len(right_at) - wrong) / count,
        "median_share": statistics.median(right_at) if right_at else None,
        "by_share": {"%.1f" % s: sum(1 for a in right_at if a <= s + 1e-9) / count for s in SHARES},
        "right_by_third": sum(1 for a in right_at if a <= 1 / 3) / count,
        "leader_right": {"%.2f" % share: k / count for share, k in leader.items()},
        "geometry": {g: {"share": n / count, "right_by_half": (k / n if n else None)}
                     for g, (n, k) in by_geometry.items()},
    }


def layouts(task_file: str) -> Dict[str, Dict[str, Tuple[Any, Any]]]:
    """The objects of `task_file` at their start positions, and the tight layout."""
    objects = objects_from_data(read_yaml(task_file).get("objects"), task_file)
    starts = np.array([o.start for o in objects.values()])
    centre = starts.mean(axis=0)
    tight = {name: (tuple(centre + TIGHT_SCALE * (np.array(o.start) - centre)), o.goal)
             for name, o in objects.items()}
    return {"tea_table": {name: (o.start, o.goal) for name, o in objects.items()}, "tight": tight}


def intention_bench(config: IntentionConfig, count: int) -> List[Dict[str, Any]]:
    """Every rule × layout × noise × rate, `count` reaches each (the same reaches for both rules)."""
    rows = []
    for rule in [config.rule] + [r for r in RULES if r != config.rule]:
        for layout, objects in layouts(str(ROOT / "config" / "tea_table.yaml")).items():
            for noise in (0.005, 0.010):
                for rate in (15.0, 30.0):
                    row = run_reaches(replace(config, rule=rule), objects, count, rate, noise, seed=1)
                    row.update(rule=rule, layout=layout, noise_mm=noise * 1000, rate_hz=rate)
                    rows.append(row)
    return rows


def format_report(hand: Dict[str, Any], rows: List[Dict[str, Any]], config_name: str) -> str:
    """The figures as text."""
    lines = ["(a) hand detection, 640×480, one core, best of %d × %d frames (load average %.1f): "
             "%.0f frames/s with 32FC1 depth, %.0f frames/s with 16UC1; hand found in %s scenes"
             % (hand["repeats"], hand["frames"], hand["load"], hand["fps_32FC1"], hand["fps_16UC1"],
                hand["detected"]),
             "",
             "(b) intention, %d simulated reaches per row, settings of %s (rule varied): share of reaches "
             "whose Started names the right object by each share of the reach elapsed"
             % (rows[0]["reaches"], config_name)]
    head = "%-6s %-9s %5s %4s | %s | %6s %6s %6s %6s | %s" % (
        "rule", "layout", "noise", "Hz", " ".join("%4d%%" % (s * 100) for s in SHARES),
        "right", "wrong", "none", "median", "right by half, of the reaches: apart / target in front / target behind")
    lines += [head, "-" * len(head)]
    for r in rows:
        geo = " / ".join("%3.0f%% of %2.0f%%" % (100 * (g["right_by_half"] or 0), 100 * g["share"])
                         for g in r["geometry"].values())
        lines.append("%-6s %-9s %3.0fmm %4.0f | %s | %5.1f%% %5.1f%% %5.1f%% %6s | %s" % (
            r["rule"], r["layout"], r["noise_mm"], r["rate_hz"],
            " ".join("%4.0f%%" % (100 * r["by_share"]["%.1f" % s]) for s in SHARES),
            100 * r["right"], 100 * r["wrong"], 100 * r["none"],
            "%.2f" % r["median_share"] if r["median_share"] is not None else "-", geo))
    lines.append("")
    lines.append("anchor: >= 70% right within the first third of the reach; aim: >= 90% right by half "
                 "and <= 2% wrong Started. 'leading': the object with the highest SimScore at a third / at "
                 "half of the reach is the target (a classification read off the status topics, before Started)")
    for r in rows:
        lines.append("  %-6s %-9s %3.0fmm %4.0fHz: Started by a third %5.1f%% (%s), by half %5.1f%%, wrong %4.1f%% "
                     "(%s); leading at a third %5.1f%% (%s), at half %5.1f%%" % (
                         r["rule"], r["layout"], r["noise_mm"], r["rate_hz"], 100 * r["right_by_third"],
                         "met" if r["right_by_third"] >= 0.7 else "not met", 100 * r["by_share"]["0.5"],
                         100 * r["wrong"],
                         "aim met" if r["by_share"]["0.5"] >= 0.9 and r["wrong"] <= 0.02 else "aim not met",
                         100 * r["leader_right"]["0.33"],
                         "met" if r["leader_right"]["0.33"] >= 0.7 else "not met", 100 * r["leader_right"]["0.50"]))
    return "\n".join(lines)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Run the bench and print its figures."""
    parser = argparse.ArgumentParser(description=(__doc__ or "").split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="a short smoke run (few frames and reaches)")
    parser.add_argument("--json", action="store_true", help="one JSON object instead of text")
    parser.add_argument("--reaches", type=int, default=None, help="reaches per row (default 500; 8 quick)")
    parser.add_argument("--config", default=None, help="settings (default config/intention.yaml)")
    args = parser.parse_args(argv)
    config_path = args.config or default_config_path()
    hand_config = load_hand_config(config_path) if config_path else HandDetectorConfig()
    config = load_intention_config(config_path) if config_path else IntentionConfig()
    hand = hand_bench(hand_config, frames=40 if args.quick else 600, repeats=1 if args.quick else 5)
    rows = intention_bench(config, args.reaches or (8 if args.quick else 500))
    if args.json:
        print(json.dumps({"hand": hand, "intention": rows, "config": config_path or "defaults"}))
    else:
        print(format_report(hand, rows, config_path or "the defaults"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
