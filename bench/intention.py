#!/usr/bin/env python3
"""Benchmark of human-intention recognition: hand-detection speed, and the intention rules against a
Bayes-limit oracle on reach models that no rule is built from.

Prints figures; measures, asserts nothing. Usage:
    tools/with-env python bench/intention.py [--quick] [--json] [--persons N] [--seed S] [--config FILE]
        [--models a,b,..] [--layouts ..] [--rates 15,30] [--rules bayes,reach,paper] [--jobs N] [--oracle-check]

(1) hrc_tree.hand.detect_hand: frames per second at 640×480 on one core (cv2.setNumThreads(1)), on
    synthetic RGB-D frames, for 16UC1 and 32FC1 depth.
(2) hrc_tree.intention.IntentionTracker, each rule, on simulated persons of five reach models
    (bench/persons.py: (a) hrc_tree.reach, (b) a lognormal velocity profile, (c) via points round
    another object, (d) hesitations, (e) re-aims), each person with hyperparameters of their own,
    resting at varying places and fidgeting, 5-15 mm of noise, dropouts of 1-5 frames, at 15 and 30 Hz,
    on three layouts (the tea table, a row, a tight cluster). Beside each rule, the oracle of
    bench/oracle.py: the Bayes limit of each model. Per tenth of the reach: the share of reaches whose
    leading object (highest SimScore) is the target, and whose target is Started; wrong Started;
    the rule's shares as ratios to the oracle's.
"""

import argparse
import json
import math
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")   # one core: before numpy is imported
os.environ.setdefault("OMP_NUM_THREADS", "1")
import cv2  # noqa: E402
import numpy as np  # noqa: E402

try:
    import hrc_tree  # noqa: F401
except ImportError:  # run from a checkout: use src/ next to bench/
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))
sys.path.insert(0, str(Path(__file__).resolve().parent))
import oracle  # noqa: E402
import persons  # noqa: E402
from arguments import fail, positive_float, positive_floats, positive_int  # noqa: E402
from hrc_tree.files import read_yaml  # noqa: E402
from hrc_tree.geometry import look_at  # noqa: E402
from hrc_tree.hand import CameraModel, HandDetectorConfig, detect_hand, load_hand_config  # noqa: E402
from hrc_tree.intention import (RULES, IntentionConfig, IntentionTracker, default_config_path,  # noqa: E402
                                load_intention_config)
from hrc_tree.person import PersonModel  # noqa: E402
from hrc_tree.tree import TreeError, objects_from_data  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
TENTHS = tuple(round(0.1 * k, 1) for k in range(1, 11))
HALF = TENTHS.index(0.5)
CONFIDENT = 0.95         # the oracle's posterior of the target that counts as sure
DECIDE = 0.98            # the oracle decides (its Started) once its posterior of an object is this high
WIDE_QUADRATURE = 768    # points of the wide-prior oracle of (a) (model (a)'s shape, the issue's wide ranges)
WIDE_MODELS = ("reach", "lognormal", "via", "hesitant")      # the models with a wide-prior oracle
NULL_SHARES = (0.3, 0.1, 0.03)   # the prior shares of a movement for no object that the wide oracle faces
RETURNS = "returns"              # oracle_posteriors: the null of the returns to rest
Null = Union[str, Tuple[float, float]]    # RETURNS, or (spread, share) of a movement for no object
SKIN = (120, 160, 220)   # BGR of the synthetic hand (HSV 9, 116, 220)
RED = (0, 0, 200)        # BGR of Baxter's arm: skin for the HSV range, outside the workspace


# --------------------------------------------------------------------------- (1) hand detection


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


# --------------------------------------------------------------------------- (2) intention

MODEL_KEYS = {"a": "reach", "b": "lognormal", "c": "via", "d": "hesitant", "e": "reaim"}
TARGET_MODELS = ("reach", "lognormal", "via", "hesitant")     # the targets of (a)-(d)
TARGETS = {"leading": 0.95, "started": 0.85, "wrong": 0.02}


def tea_table() -> Dict[str, Tuple[Any, Any]]:
    path = str(ROOT / "config" / "tea_table.yaml")
    return {name: (o.start, o.goal) for name, o in objects_from_data(read_yaml(path).get("objects"), path).items()}


def run_tracker(tracker: IntentionTracker, session: persons.Session, times: np.ndarray, seen: np.ndarray,
                missing: np.ndarray, names: List[str]) -> Tuple[np.ndarray, np.ndarray]:
    """Feed a session's frames (and the carried objects' poses) to the tracker: per frame, the leading
    object (the highest SimScore, alone and above 0; -1: none) and the Started object (-1: none)."""
    leader = np.full(times.size, -1)
    started = np.full(times.size, -1)
    index = {name: i for i, name in enumerate(names)}
    for k, t in enumerate(times):
        for carry in session.carries:
            if carry.begin <= t <= carry.begin + carry.seconds + 0.5:
                where = carry.at(np.array([min(t - carry.begin, carry.seconds)]))[0]
                tracker.update_objects({names[carry.target]: tuple(where)}, float(t))
        views = tracker.update_hand(None if missing[k] else seen[k], float(t))
        scores = np.array([v.sim_score for v in views])
        best = scores.max()
        if best > 0 and np.count_nonzero(scores == best) == 1:
            leader[k] = int(np.argmax(scores))
        if tracker.started is not None:
            started[k] = index[tracker.started]
    return leader, started


def reach_outcome(reach: persons.Reach, onset: float, window_end: float, times: np.ndarray, leader: np.ndarray,
                  started: np.ndarray) -> Dict[str, Any]:
    """One rule on one reach: leading and Started by each tenth; Started events in the reach's window
    (its onset to the target's placement)."""
    T = reach.duration
    lead, by = [], []
    for f in TENTHS:
        upto = np.nonzero(times <= onset + f * T + 1e-9)[0]
        k = upto[-1] if upto.size else -1
        lead.append(bool(k >= 0 and times[k] >= onset and leader[k] == reach.target))
        inside = (times >= onset) & (times <= onset + f * T + 1e-9)
        by.append(bool(np.any(started[inside] == reach.target)))
    inside = np.nonzero((times >= onset) & (times < window_end))[0]
    events = [int(started[k]) for k in inside if started[k] >= 0 and (k == 0 or started[k] != started[k - 1])]
    end_state = int(started[inside[-1]]) if inside.size else -1
    taking = np.nonzero((times >= onset) & (times <= window_end + 0.5))[0]     # and 0.5 s of the carry
    taken = [int(started[k]) for k in taking if started[k] >= 0 and (k == 0 or started[k] != started[k - 1])]
    return {"lead": lead, "by": by, "events": events, "end_state": end_state,
            "taken_right": bool(taken) and taken[-1] == reach.target,
            "wrong": any(e != reach.target and e != reach.first for e in events),
            "first_started": reach.first >= 0 and reach.first in events}


def oracle_posteriors(parts: Sequence[oracle.Part], noise: float, reach: persons.Reach, onset: float,
                      positions: np.ndarray, candidates: List[int], times: np.ndarray, seen: np.ndarray,
                      missing: np.ndarray, nulls: Sequence[Optional[Null]] = (None,)) -> List[np.ndarray]:
    """An oracle's posterior of each candidate at each tenth of one reach (parts: oracle.posterior),
    one per null of `nulls`: None, told that the movement is a reach; RETURNS, it also weighs that the
    movement is a return to rest (persons.return_terms), at the share of returns among the movements
    that begin where a carry ended; (spread, share), a movement for no object as rule bayes has it
    (persons.null_terms) at that prior share."""
    T = reach.duration
    mask = (times >= onset) & (times <= onset + T + 1e-9) & ~missing
    rel = times[mask] - onset
    counts = [int(np.sum(rel <= f * T + 1e-9)) for f in TENTHS]
    terms = [None if null is None else
             (persons.return_terms(reach.start, rel), persons.RETURN_SHARE) if null == RETURNS else
             (persons.null_terms(reach.start, rel, null[0]), null[1]) for null in nulls]
    return oracle.posteriors(parts, reach.start, positions, candidates, rel, seen[mask, :2], counts, noise, terms)


def _oracle_tally() -> Dict[str, Any]:
    return {"map": np.zeros(10), "sure": np.zeros(10), "decided": np.zeros(10), "decided_wrong": 0, "by_reach": {}}


def _add_oracle(tally: Dict[str, Any], post: np.ndarray, j: int, number: int) -> None:
    """One reach's posterior (tenths × candidates; the target is column j) into the tally."""
    best = np.argmax(post, axis=1)
    tally["map"] += best == j
    tally["sure"] += post[:, j] >= CONFIDENT
    decided = np.nonzero(post.max(axis=1) >= DECIDE)[0]
    by_half = False
    if decided.size:
        k = int(decided[0])
        if best[k] == j:
            tally["decided"][k:] += 1
            by_half = k <= HALF
        else:
            tally["decided_wrong"] += 1
    slot = tally["by_reach"].setdefault(number, [0, 0, 0])
    slot[0] += 1
    slot[1] += int(best[HALF] == j)
    slot[2] += int(by_half)


def _oracle_row(tally: Dict[str, Any], n: int) -> Dict[str, Any]:
    return {"map": list(tally["map"] / n), "sure": list(tally["sure"] / n), "decided": list(tally["decided"] / n),
            "decided_wrong": tally["decided_wrong"] / n,
            "by_reach": {str(k): v[1] / v[0] for k, v in sorted(tally["by_reach"].items())},
            "by_reach_decided": {str(k): v[2] / v[0] for k, v in sorted(tally["by_reach"].items())}}


def run_row(task: Dict[str, Any]) -> Dict[str, Any]:
    """One model × layout × rate: `persons` persons × `sessions` sessions × `reaches` reaches, every
    rule on the same frames, and the oracle."""
    started_at = time.perf_counter()
    model = persons.MODELS[task["model"]]
    objects = task["objects"]
    names = list(objects)
    positions = np.array([objects[n][0] for n in names], dtype=float)
    goals = np.array([objects[n][1] for n in names], dtype=float)
    rate = task["rate"]
    rng = np.random.default_rng(task["seed"])
    rules = task["rules"]
    count = 0
    tally: Dict[str, Dict[str, Any]] = {rule: {"lead": np.zeros(10), "by": np.zeros(10), "wrong": 0,
                                               "first_started": 0, "withdrawn": 0, "last_right": 0, "taken_right": 0,
                                               "spurious": 0, "by_reach": {}} for rule in rules}
    oracles = {"model": _oracle_tally(), "person": _oracle_tally()}
    size = int(round(model.population * task["population"]))      # the model oracle's crowd, and the wide one's
    wide = task.get("wide") and task["model"] in WIDE_MODELS
    if wide:                      # the wide-prior oracle: the model's shape, the wide ranges
        oracles["wide"] = _oracle_tally()
        oracles["wide_returns"] = _oracle_tally()      # the same, facing the returns to rest as well
        for share in NULL_SHARES:                      # the same, facing movements for no object
            oracles["wide_null%g" % share] = _oracle_tally()
        if task["model"] == "reach":            # one "person" whose uniform ranges span them
            wide_person = persons.wide_reach_person()
            wide_draws = model.draws(WIDE_QUADRATURE, None)
        else:                                   # a crowd: the model's shape parameters, wide_traits
            wide_rng = np.random.default_rng(list(task["seed"]) + [8])
            wide_person = persons.stack([model.draw_person(wide_rng, persons.wide_traits) for _ in range(size)])
            wide_draws = model.draws(size, wide_rng)
        if task["model"] == "via":              # the same crowd, not knowing the side each person takes
            oracles["wide_sides"] = _oracle_tally()
            sides_person = persons.either_side(wide_person, np.random.default_rng(list(task["seed"]) + [9]))
        if task["model"] == "hesitant":         # the same crowd, not knowing whether a person pauses or
            oracles["wide_pauses"] = _oracle_tally()      # reaches in one movement (model (b)'s, as many)
            oracles["wide_pauses_returns"] = _oracle_tally()
            for share in NULL_SHARES:
                oracles["wide_pauses_null%g" % share] = _oracle_tally()
            smooth = persons.MODELS["lognormal"]
            smooth_rng = np.random.default_rng(list(task["seed"]) + [10])
            smooth_person = persons.stack([smooth.draw_person(smooth_rng, persons.wide_traits) for _ in range(size)])
            smooth_draws = smooth.draws(size, smooth_rng)
    if task["oracles"]:            # (their own random streams: the persons are the same without them)
        crowd_rng = np.random.default_rng(list(task["seed"]) + [7])
        crowd = persons.stack([model.draw_person(crowd_rng) for _ in range(size)])
        crowd_draws = model.draws(size, crowd_rng)
        own_draws = model.draws(max(4, int(round(model.quadrature * task["quality"]))), None)
    rest_seconds = 0.0
    for _ in range(task["persons"]):
        person = model.draw_person(rng)
        trackers = {rule: IntentionTracker(objects, replace(task["config"], rule=rule, frame_rate=rate),
                                           PersonModel()) for rule in rules}
        number = 0
        for _ in range(task["sessions"]):
            session = persons.build_session(rng, model, person, positions, goals, task["reaches"])
            times, seen, missing = persons.observe(rng, session, person, rate)
            windows, after_carry = [], []
            placed_at = {c.target: c.begin for c in session.carries}
            for seg in session.segments:
                if seg.reach is not None:
                    windows.append((seg.reach, seg.begin, placed_at[seg.reach.target]))
                    after_carry.append(seg.after_carry)
            outside = np.ones(times.size, dtype=bool)             # neither reaching nor carrying
            for _, onset, end in windows:
                outside &= ~((times >= onset) & (times < end))
            carrying = np.full(times.size, -1)
            for c in session.carries:
                carrying[(times >= c.begin) & (times <= c.begin + c.seconds + 0.5)] = c.target
            rest_seconds += float(outside.sum()) / rate
            for i, (reach, onset, _) in enumerate(windows if task["oracles"] else []):
                candidates = [j for j in range(len(names)) if placed_at.get(j, math.inf) > onset]
                j = candidates.index(reach.target)
                which = [("model", [(model, crowd, crowd_draws, 0.0)]), ("person", [(model, person, own_draws, 0.0)])]
                if wide:
                    which.append(("wide", [(model, wide_person, wide_draws, 0.0)]))
                if "wide_sides" in oracles:
                    which.append(("wide_sides", [(model, sides_person, wide_draws, 0.0)]))
                if "wide_pauses" in oracles:
                    which.append(("wide_pauses", [(model, wide_person, wide_draws, math.log(0.5)),
                                                  (smooth, smooth_person, smooth_draws, math.log(0.5))]))
                for key, parts in which:
                    keys, nulls = [key], [None]       # and the same, not told that this movement is a reach:
                    if key + "_returns" in oracles:   # it may be a return to rest (those after a carry) or
                        keys.append(key + "_returns")  # a movement for no object
                        nulls.append(RETURNS if after_carry[i] else None)
                    for share in NULL_SHARES:
                        if "%s_null%g" % (key, share) in oracles:
                            keys.append("%s_null%g" % (key, share))
                            nulls.append((task["config"].bayes_null_spread, share))
                    posts = oracle_posteriors(parts, person["noise"], reach, onset, positions, candidates, times,
                                              seen, missing, nulls)
                    for name, post in zip(keys, posts):
                        _add_oracle(oracles[name], post, j, number + i)
            for rule in rules:
                trackers[rule].reset()
                leader, started = run_tracker(trackers[rule], session, times, seen, missing, names)
                t = tally[rule]
                for k in np.nonzero(outside)[0]:
                    if started[k] >= 0 and started[k] != carrying[k] and (k == 0 or started[k] != started[k - 1]):
                        t["spurious"] += 1
                for i, (reach, onset, end) in enumerate(windows):
                    out = reach_outcome(reach, onset, end, times, leader, started)
                    t["lead"] += out["lead"]
                    t["by"] += out["by"]
                    t["wrong"] += out["wrong"]
                    t["first_started"] += out["first_started"]
                    t["withdrawn"] += out["first_started"] and out["end_state"] != reach.first
                    t["last_right"] += bool(out["events"]) and out["events"][-1] == reach.target
                    t["taken_right"] += out["taken_right"]
                    slot = t["by_reach"].setdefault(number + i, [0, 0, 0, 0])
                    slot[0] += 1
                    slot[1] += out["lead"][HALF]
                    slot[2] += out["by"][HALF]
                    slot[3] += out["wrong"]
            number += len(windows)
            count += len(windows)
    n = max(count, 1)
    row: Dict[str, Any] = {
        "model": task["model"], "layout": task["layout"], "rate_hz": rate, "reaches": count,
        "rest_minutes": rest_seconds / 60.0, "seconds": time.perf_counter() - started_at,
        "oracle": _oracle_row(oracles["model"], n), "oracle_person": _oracle_row(oracles["person"], n),
        "rules": {}}
    if wide:
        row["oracle_wide"] = _oracle_row(oracles["wide"], n)
    for key in oracles:
        if key.startswith("wide_"):
            row["oracle_" + key] = _oracle_row(oracles[key], n)
    for rule, t in tally.items():
        row["rules"][rule] = {
            "lead": list(t["lead"] / n), "started": list(t["by"] / n), "wrong": t["wrong"] / n,
            "first_started": t["first_started"] / n, "withdrawn": t["withdrawn"] / max(t["first_started"], 1),
            "last_right": t["last_right"] / n, "taken_right": t["taken_right"] / n, "spurious": t["spurious"],
            "by_reach": {str(k): {"lead": v[1] / v[0], "started": v[2] / v[0], "wrong": v[3] / v[0]}
                         for k, v in sorted(t["by_reach"].items())}}
    return row


def intention_bench(config: IntentionConfig, models: Sequence[str], layout_names: Sequence[str],
                    rates: Sequence[float], rules: Sequence[str], persons_per_row: int, sessions: int,
                    seed: int, jobs: int, population: int, quality: float = 1.0,
                    wide: bool = False, oracles: bool = True) -> List[Dict[str, Any]]:
    """Every model × layout × rate (the same persons and frames for every rule). A row's seed holds
    the model's and the layout's places in the full lists, so a run of some of them draws the same
    persons on those rows as the full run; so does a run without the oracles (`oracles` False: their
    shares are then 0), which draw nothing from the persons' stream."""
    all_layouts = persons.layouts(tea_table())
    tasks = []
    for model in models:
        m = list(persons.MODELS).index(model)
        for layout in layout_names:
            k = list(all_layouts).index(layout)
            for rate in rates:
                tasks.append({"model": model, "layout": layout, "objects": all_layouts[layout], "rate": rate,
                              "persons": persons_per_row, "sessions": sessions, "reaches": 2,
                              "seed": [seed, m, k, int(rate)], "config": config, "rules": list(rules),
                              "quality": quality, "population": population, "wide": wide and oracles,
                              "oracles": oracles})
    if jobs > 1:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            return list(pool.map(run_row, tasks))
    return [run_row(task) for task in tasks]


def pooled(rows: List[Dict[str, Any]], model: str, layout: Optional[str], key: str, rule: str = "oracle") -> Any:
    """A share pooled over the rates (and layouts if layout is None), weighted by reaches. `rule`: a
    rule's name, "oracle" (the model oracle) or "oracle_person"."""
    chosen = [r for r in rows if r["model"] == model and (layout is None or r["layout"] == layout)]
    total = sum(r["reaches"] for r in chosen) or 1
    values = [(r[rule] if rule.startswith("oracle") else r["rules"][rule])[key] for r in chosen]
    weights = [r["reaches"] / total for r in chosen]
    if isinstance(values[0], list):
        return [sum(w * v[k] for w, v in zip(weights, values)) for k in range(len(values[0]))]
    return sum(w * v for w, v in zip(weights, values))


def ratio(rule_share: float, oracle_share: float) -> float:
    return rule_share / oracle_share if oracle_share > 0 else math.nan


def _met(value: float, target: float, below: bool = False) -> str:
    """met / NOT against a target; "-" where the ratio is undefined (the reference's share is 0)."""
    if math.isnan(value):
        return "-"
    return "met" if (value <= target if below else value >= target) else "NOT"


def _wide_line(rows: List[Dict[str, Any]], chosen: List[Dict[str, Any]], model: str, layout: str, key: str,
               label: str, rule: str) -> str:
    """One line of the wide-prior table: oracle `key` against the model oracle at half of the reach,
    with the rule beside it."""
    first = [r for r in chosen if "0" in r[key]["by_reach"]]
    wide_decided = pooled(rows, model, layout, "decided", key)[HALF]
    decided = pooled(rows, model, layout, "decided")[HALF]
    wide_first = float(np.mean([r[key]["by_reach_decided"]["0"] for r in first]))
    model_first = float(np.mean([r["oracle"]["by_reach_decided"]["0"] for r in first]))
    wide_map = pooled(rows, model, layout, "map", key)[HALF]
    model_map = pooled(rows, model, layout, "map")[HALF]
    return ("%-21s %-9s | %3.0f/%3.0f %% = %4.2f %-3s | %4.1f %% | %3.0f/%3.0f %% = %4.2f %-3s | "
            "%3.0f/%3.0f %% = %4.2f %-3s | %3.0f %%, %3.0f %%, %3.0f %%" % (
                label, layout, 100 * wide_decided, 100 * decided,
                ratio(wide_decided, decided), _met(ratio(wide_decided, decided), TARGETS["started"]),
                100 * pooled(rows, model, layout, "decided_wrong", key),
                100 * wide_first, 100 * model_first, ratio(wide_first, model_first),
                _met(ratio(wide_first, model_first), TARGETS["started"]),
                100 * wide_map, 100 * model_map, ratio(wide_map, model_map),
                _met(ratio(wide_map, model_map), TARGETS["leading"]),
                100 * pooled(rows, model, layout, "started", rule)[HALF],
                100 * np.mean([r["rules"][rule]["by_reach"]["0"]["started"] for r in first]),
                100 * pooled(rows, model, layout, "lead", rule)[HALF]))


def _reach_group(group: int) -> str:
    """The label of a group of reach numbers: 0 is the person's first reach, g the reaches 2^(g-1)+1 to 2^g."""
    if group < 2:
        return "reach %d" % (group + 1)
    return "reaches %d-%d" % (2 ** (group - 1) + 1, 2 ** group)


def _decided_by_reach(key: str) -> Callable[[Dict[str, Any]], Optional[Dict[str, float]]]:
    """For by_reach: oracle `key`'s deciding by half, by reach number, in a row (None where it did not run)."""
    return lambda row: row.get(key, {}).get("by_reach_decided")


def by_reach(rows: List[Dict[str, Any]], model: str, layout: str,
             pick: Callable[[Dict[str, Any]], Optional[Dict[str, float]]]) -> Dict[int, float]:
    """A share at half of the reach by group of the person's reach number (the person's reach k, from 0, is
    in group k.bit_length(): the 1st, the 2nd, the 3rd-4th, the 5th-8th, ...), pooled over the rows of
    `model` × `layout` (their rates); `pick(row)`: the share by reach number, as the JSON keeps it
    (empty or None: not measured in that row)."""
    sums: Dict[int, List[float]] = {}
    for r in rows:
        shares = pick(r) if r["model"] == model and r["layout"] == layout else None
        if not shares:
            continue
        per = r["reaches"] / len(shares)        # every person makes as many reaches
        for k, share in shares.items():
            total = sums.setdefault(int(k).bit_length(), [0.0, 0.0])
            total[0] += share * per
            total[1] += per
    return {g: total / count for g, (total, count) in sums.items()}


def format_report(hand: Dict[str, Any], rows: List[Dict[str, Any]], config_name: str, args: Dict[str, Any]) -> str:
    """The figures as text."""
    lines = ["(1) hand detection, 640×480, one core, best of %d × %d frames (load average %.1f): "
             "%.0f frames/s with 32FC1 depth, %.0f frames/s with 16UC1; hand found in %s scenes"
             % (hand["repeats"], hand["frames"], hand["load"], hand["fps_32FC1"], hand["fps_16UC1"],
                hand["detected"]), ""]
    models = list(dict.fromkeys(r["model"] for r in rows))
    layout_names = list(dict.fromkeys(r["layout"] for r in rows))
    rules = list(rows[0]["rules"])
    reaches = sum(r["reaches"] for r in rows)
    labels = {m.name: m.label for m in persons.MODELS.values()}
    lines.append("(2) intention: %d reaches, about %d per model × layout (%s Hz pooled), settings of %s, seed %d, "
                 "%.0f s of computing" % (reaches, reaches / max(len(models) * len(layout_names), 1),
                                          " and ".join("%g" % r for r in sorted({r["rate_hz"] for r in rows})),
                                          config_name, args["seed"], sum(r["seconds"] for r in rows)))
    lines.append("leading: the object with the highest SimScore is the target; the oracles: their most likely target "
                 "is. Shares of the reaches at each tenth of the reach: rule / model oracle [person oracle]")
    for rule in rules:
        lines.append("")
        head = "%-6s %-20s %-9s | %s" % ("rule", "model", "layout", " ".join("%7.1f" % f for f in TENTHS))
        lines += [head, "-" * len(head)]
        for model in models:
            for layout in layout_names:
                lead = pooled(rows, model, layout, "lead", rule)
                orc = pooled(rows, model, layout, "map")
                lines.append("%-6s %-20s %-9s | %s" % (rule, labels[model], layout, " ".join(
                    "%3.0f/%-3.0f" % (100 * a, 100 * b) for a, b in zip(lead, orc))))
                if rule == rules[0]:
                    lines.append("%-6s %-20s %-9s | %s" % ("", "", "", " ".join(
                        "   [%3.0f]" % (100 * b) for b in pooled(rows, model, layout, "map", "oracle_person"))))
    lines += ["", "targets at half of the reach, on (a)-(d): leading >= %.0f %% of the model oracle's share, "
              "a Started on the target >= %.0f %% of it, wrong Started <= %.0f %% of the reaches. Beside them: "
              "the model oracle deciding (Started once its posterior of an object reaches %.2f: right by half, "
              "and wrong in all) and the rule's Started as a ratio to it (a commitment against a commitment), "
              "the person oracle's share, and the rule's last Started by 0.5 s into the target's carry names it"
              % (100 * TARGETS["leading"], 100 * TARGETS["started"], 100 * TARGETS["wrong"], DECIDE)]
    head = "%-6s %-20s %-9s | %-20s | %-20s | %-10s | %-16s | %-11s | %-6s | %s" % (
        "rule", "model", "layout", "leading rule/oracle", "Started rule/oracle", "wrong", "oracle decides",
        "Started/dec", "person", "once taken")
    lines += [head, "-" * len(head)]
    for rule in rules:
        for model in [m for m in models if m in TARGET_MODELS]:
            for layout in layout_names:
                lead = pooled(rows, model, layout, "lead", rule)[HALF]
                started = pooled(rows, model, layout, "started", rule)[HALF]
                orc = pooled(rows, model, layout, "map")[HALF]
                decided = pooled(rows, model, layout, "decided")[HALF]
                decided_wrong = pooled(rows, model, layout, "decided_wrong")
                person = pooled(rows, model, layout, "map", "oracle_person")[HALF]
                wrong = pooled(rows, model, layout, "wrong", rule)
                rl, rs = ratio(lead, orc), ratio(started, orc)
                rd = ratio(started, decided)
                lines.append("%-6s %-20s %-9s | %3.0f/%3.0f %% %4.2f %s | %3.0f/%3.0f %% %4.2f %s | %4.1f %% %s | "
                             "%3.0f %%, %4.1f %% | %4.2f %-6s | %3.0f %% | %3.0f %%" % (
                                 rule, labels[model], layout, 100 * lead, 100 * orc, rl, _met(rl, TARGETS["leading"]),
                                 100 * started, 100 * orc, rs, _met(rs, TARGETS["started"]), 100 * wrong,
                                 _met(wrong, TARGETS["wrong"], below=True), 100 * decided, 100 * decided_wrong,
                                 rd, _met(rd, TARGETS["started"]), 100 * person,
                                 100 * pooled(rows, model, layout, "taken_right", rule)))
    if "reaim" in models:
        lines += ["", "(e) re-aims: the last Started before the target is taken names it; and by 0.5 s into its carry; "
                  "of the reaches with a Started of the object first headed for, the share in which it was withdrawn "
                  "before the target was taken; Started of a third object"]
        head = "%-6s %-9s | %-12s | %-12s | %-14s | %-10s | %s" % (
            "rule", "layout", "last right", "once taken", "first Started", "withdrawn", "third object")
        lines += [head, "-" * len(head)]
        for rule in rules:
            for layout in layout_names:
                lines.append("%-6s %-9s | %10.1f %% | %10.1f %% | %12.1f %% | %8.1f %% | %5.1f %%" % (
                    rule, layout, 100 * pooled(rows, "reaim", layout, "last_right", rule),
                    100 * pooled(rows, "reaim", layout, "taken_right", rule),
                    100 * pooled(rows, "reaim", layout, "first_started", rule),
                    100 * pooled(rows, "reaim", layout, "withdrawn", rule),
                    100 * pooled(rows, "reaim", layout, "wrong", rule)))
    if "bayes" in rules and any(r["model"] in TARGET_MODELS for r in rows):
        lines += ["", "learning (rule bayes): a Started on the target by half of the reach, by the person's reach "
                  "number: rule / model oracle deciding / person oracle deciding / wide-prior oracle deciding (-: "
                  "not run). The rule learns the person reach by reach; the oracles learn nothing: the person "
                  "oracle knows the person, the model and wide-prior oracles a person never measured"]
        numbers = sorted({int(k) for r in rows for k in r["rules"]["bayes"]["by_reach"]})
        groups = sorted({k.bit_length() for k in numbers})
        head = "%-21s %-9s | %s" % ("model", "layout", " | ".join("%-15s" % _reach_group(g) for g in groups))
        lines += [head, "-" * len(head)]
        picks: List[Callable[[Dict[str, Any]], Optional[Dict[str, float]]]] = [
            lambda r: {k: v["started"] for k, v in r["rules"]["bayes"]["by_reach"].items()}]
        picks += [_decided_by_reach(key) for key in ("oracle", "oracle_person", "oracle_wide")]
        for model in [m for m in models if m in TARGET_MODELS]:
            for layout in layout_names:
                shares = [by_reach(rows, model, layout, pick) for pick in picks]
                lines.append("%-21s %-9s | %s" % (labels[model], layout, " | ".join(
                    "%-15s" % "/".join("%3.0f" % (100 * s[g]) if g in s else "  -" for s in shares)
                    for g in groups)))
    wide_rows = [r for r in rows if "oracle_wide" in r]
    wide_models = [m for m in models if any(r["model"] == m for r in wide_rows)]
    if wide_rows:
        lines += ["", "the wide-prior oracle of %s: it knows the model's shape (for (b)-(d) its own shape parameters "
                  "at their model ranges), the onset and the start, and of the person only the issue's wide ranges "
                  "(durations 0.6-2.0 s, a stop 0-8 cm short of or beside the object, a curve of up to ±8 cm). At "
                  "half of the reach: deciding at %.2f (right by half), and its ratio to the model oracle deciding "
                  "(the bound of the Started target, %.2f), wrong in all; the same on the person's first reach; "
                  "its most likely target against the model oracle's (the bound of the leading target, %.2f); "
                  "beside them the rule %s" % (", ".join(labels[m].split()[0] for m in wide_models), DECIDE,
                                               TARGETS["started"], TARGETS["leading"], rules[0])]
        head = "%-21s %-9s | %-22s | %-7s | %-22s | %-22s | %s" % (
            "model", "layout", "decides wide/model", "wrong", "first reach wide/model", "most likely wide/model",
            "rule: Started, 1st, leading")
        lines += [head, "-" * len(head)]
        for model in wide_models:
            nulls = [("_null%g" % share, "  facing no obj. %g" % share) for share in NULL_SHARES]
            for key, label in ([("oracle_wide", labels[model]), ("oracle_wide_returns", "  facing returns")]
                               + [("oracle_wide" + k, text) for k, text in nulls]
                               + [("oracle_wide_sides", "(c) either side"), ("oracle_wide_pauses", "(d) either pause"),
                                  ("oracle_wide_pauses_returns", "  facing returns")]
                               + [("oracle_wide_pauses" + k, text) for k, text in nulls]):
                for layout in layout_names:
                    chosen = [r for r in wide_rows if r["model"] == model and r["layout"] == layout and key in r]
                    if chosen:
                        lines.append(_wide_line(rows, chosen, model, layout, key, label, rules[0]))
        lines.append("(met / NOT: whether the bound leaves room for the target; NOT: the target is beyond any rule "
                     "with those priors on that row, for a person never measured; -: the model oracle decides in "
                     "none of them; (c) either side: the same crowd, each person's side of the way at random; "
                     "(d) either pause: the same crowd at half the prior, and at the other half as many persons of "
                     "the lognormal model (b) with the same wide ranges, who reach in one movement; facing returns: "
                     "the oracle above, not told whether a movement that begins where a carry ended is a reach or a "
                     "return to rest, which half of them are; facing no obj. P: the oracle above, not told that "
                     "any movement is a reach: at prior share P it may be a movement for no object, as rule bayes's "
                     "*no object*, to anywhere around its start (bayes_null_spread), minimum-jerk or lognormal)")
    minutes = sum(r["rest_minutes"] for r in rows)
    for rule in rules:
        spurious = sum(r["rules"][rule]["spurious"] for r in rows)
        lines.append("%s: %d Started while the hand rested or returned (in %.1f minutes of it)"
                     % (rule, spurious, minutes))
    return "\n".join(lines)


def saved_report(path: str, args: Dict[str, Any]) -> str:
    """The text of a report saved with --json (`args`: the arguments if it has none); a file that cannot
    be read, or is not such a report, ends the bench with a one-line error."""
    try:
        with open(path, "r", encoding="utf-8") as stream:
            saved = json.load(stream)
    except OSError as err:
        fail(__file__, "%s: cannot read the file (%s)" % (path, err.strerror or err))
    except ValueError as err:        # JSONDecodeError, UnicodeDecodeError
        fail(__file__, "%s: not JSON (%s): --report takes a report saved with --json" % (path, err))
    if not (isinstance(saved, dict) and isinstance(saved.get("hand"), dict) and saved.get("intention")
            and isinstance(saved["intention"], list) and "config" in saved):
        fail(__file__, "%s: not a report saved with --json (no hand, intention and config)" % path)
    try:
        return format_report(saved["hand"], saved["intention"], str(saved["config"]), saved.get("args", args))
    except (KeyError, TypeError, IndexError, AttributeError) as err:
        fail(__file__, "%s: not a report saved with --json (%s: %s)" % (path, type(err).__name__, err))


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Run the bench and print its figures."""
    parser = argparse.ArgumentParser(description=(__doc__ or "").split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="a short smoke run (one person per row)")
    parser.add_argument("--json", action="store_true", help="one JSON object instead of text")
    parser.add_argument("--persons", type=positive_int, default=None, help="persons per row (default 25; 1 quick)")
    parser.add_argument("--sessions", type=positive_int, default=None,
                        help="sessions of 2 reaches per person (default 4)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--models", default="a,b,c,d,e", help="of a (reach), b (lognormal), c (via), d "
                        "(hesitant), e (reaim)")
    parser.add_argument("--layouts", default="tea_table,row,cluster")
    parser.add_argument("--rates", type=positive_floats, default="15,30", help="frame rates, Hz (15,30)")
    parser.add_argument("--rules", default=",".join(("bayes", "reach", "paper")))
    parser.add_argument("--jobs", type=positive_int, default=1, help="rows computed in parallel processes")
    parser.add_argument("--population", type=positive_float, default=None,
                        help="scale of the model oracle's points (a person each; default 1, 1/16 quick)")
    parser.add_argument("--quadrature", type=positive_float, default=1.0,
                        help="scale of the person oracle's quadrature")
    parser.add_argument("--wide-oracle", action="store_true",
                        help="also the wide-prior oracle on models (a)-(d): the model's shape, only the issue's wide "
                        "ranges of the person; and the same facing returns to rest, and movements for no object")
    parser.add_argument("--no-oracle", action="store_true",
                        help="the rules' figures only, on the same persons and reaches (minutes, not the "
                        "oracles' half hour; their shares read 0 and the ratios '-')")
    parser.add_argument("--config", default=None, help="settings (default config/intention.yaml)")
    parser.add_argument("--report", default=None, metavar="JSON", help="print the report of a saved --json run")
    args = parser.parse_args(argv)
    if args.report:
        print(saved_report(args.report, vars(args)))
        return 0
    config_path = args.config or default_config_path()
    try:
        hand_config = load_hand_config(config_path) if config_path else HandDetectorConfig()
        config = load_intention_config(config_path) if config_path else IntentionConfig()
    except TreeError as err:
        fail(__file__, err)
    models = [MODEL_KEYS.get(m.strip(), m.strip()) for m in args.models.split(",") if m.strip()]
    layout_names = [x.strip() for x in args.layouts.split(",") if x.strip()]
    rules = [x.strip() for x in args.rules.split(",") if x.strip()]
    unknown = ([m for m in models if m not in persons.MODELS] + [x for x in rules if x not in RULES]
               + [x for x in layout_names if x not in ("tea_table", "row", "cluster")])
    if unknown:
        parser.error("unknown model, layout or rule: %s" % ", ".join(unknown))
    if not (models and layout_names and rules):
        parser.error("--models, --layouts and --rules need one name each at least")
    rates = args.rates
    hand = hand_bench(hand_config, frames=40 if args.quick else 600, repeats=1 if args.quick else 5)
    rows = intention_bench(config, models, layout_names, rates, rules,
                           args.persons or (1 if args.quick else 25), args.sessions or (1 if args.quick else 4),
                           args.seed, args.jobs, args.population or (1 / 16 if args.quick else 1.0), args.quadrature,
                           args.wide_oracle, not args.no_oracle)
    if args.json:
        print(json.dumps({"hand": hand, "intention": rows, "config": config_path or "defaults", "args": vars(args)}))
    else:
        print(format_report(hand, rows, config_path or "the defaults", vars(args)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
