#!/usr/bin/env python3
"""Benchmark of the activation-spreading engine (hrc_tree.engine.Controller), against py_trees.

Prints µs per tick and ticks per second; measures, asserts nothing. Usage:
    tools/with-env python bench/engine.py [--quick] [--json]
"""

import argparse
import json
import random
import statistics
import sys
import time
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Tuple

try:
    import hrc_tree  # noqa: F401
except ImportError:  # run from a checkout: use src/ next to bench/
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))
from hrc_tree.common import Kind, State
from hrc_tree.engine import Controller, TreeStatus
from hrc_tree.tree import Node, Tree, build_tree

try:
    import py_trees
except ImportError:  # the comparison is skipped, the rest still runs
    py_trees = None

TEA_TABLE = (Kind.THEN, "tea_table", [(Kind.AND, "drinks", [(Kind.LEAF, "cup", "cup"), (Kind.LEAF, "teapot", "teapot")]),
                                 (Kind.AND, "food", [(Kind.LEAF, "apple", "apple"), (Kind.LEAF, "burger", "burger")])])
SHAPE = ("seeded random, exactly N nodes: root and upper inner nodes AND with 4-8 children; "
         "each node directly over leaves (2-10 leaves) is THEN, AND or OR at random; "
         "the 7-node tree is the paper's tea table THEN(AND(cup,teapot),AND(apple,burger))")
DT = 0.1  # s between ticks (10 Hz), the simulated clock


def make_spec(size: int, seed: int = 1) -> Any:
    """A nested-tuple spec of exactly `size` nodes (shape: see SHAPE)."""
    if size == 7:
        return TEA_TABLE
    rng = random.Random(seed)
    count = [0]

    def name(prefix: str) -> str:
        count[0] += 1
        return "%s%d" % (prefix, count[0])

    def grow(budget: int) -> Any:
        if budget == 1:
            leaf = name("l")
            return (Kind.LEAF, leaf, leaf)
        rest = budget - 1
        if rest <= 10:                       # over leaves only: the kind mix lives here
            kind = rng.choice((Kind.THEN, Kind.AND, Kind.OR))
            return (kind, name(kind.lower()), [grow(1) for _ in range(rest)])
        k = min(rng.randint(4, 8), rest // 3)  # every part >= 3 nodes: no one-child inner node
        weights = [rng.random() + 0.5 for _ in range(k)]
        spare = rest - 3 * k
        parts = [3 + int(spare * w / sum(weights)) for w in weights]
        for _ in range(rest - sum(parts)):
            parts[rng.randrange(k)] += 1
        return (Kind.AND, name("and"), [grow(p) for p in parts])

    return grow(size)


def describe(tree: Tree) -> str:
    """Counts per kind and the depth of a tree."""
    def depth(node: Node) -> int:
        return 1 + max((depth(c) for c in node.children), default=0)
    kinds = {k: sum(1 for n in tree.nodes if n.kind == k) for k in (Kind.THEN, Kind.AND, Kind.OR, Kind.LEAF)}
    return "%d nodes, depth %d, %s" % (len(tree), depth(tree.root),
                                       " ".join("%s=%d" % kv for kv in kinds.items()))


def efficiency(leaf: Node) -> float:
    """Cheap, almost constant efficiency."""
    return 0.5 + 0.01 * (leaf.index % 7)


def timed(steps: Dict[str, Callable[[], Any]], repeats: int, budget: float) -> Dict[str, float]:
    """Median seconds per call of each step (and its best as key+"_best"), over `repeats` batches of
    about `budget` seconds each; the steps' batches alternate, so that they see the same load."""
    calls: Dict[str, int] = {}
    for key, step in steps.items():
        start = time.perf_counter()
        step()
        calls[key] = max(1, int(budget / max(time.perf_counter() - start, 1e-9)))
    samples: Dict[str, List[float]] = {key: [] for key in steps}
    for _ in range(repeats):
        for key, step in steps.items():
            start = time.perf_counter()
            for _ in range(calls[key]):
                step()
            samples[key].append((time.perf_counter() - start) / calls[key])
    best = {key + "_best": min(values) for key, values in samples.items()}
    return dict(best, **{key: statistics.median(values) for key, values in samples.items()})


def agents_round(spec: Any, agents: int) -> Tuple[Callable[[], None], Callable[[], int]]:
    """A round of `agents` started robots (every agent ticks once, having got every peer's latest
    status), warmed up; and a function counting agent r0's eligible (ACTIVE/WORKING) nodes."""
    ctrls = [Controller(build_tree(spec), "r%d" % i, index=i, efficiency=efficiency) for i in range(agents)]
    latest: Dict[str, TreeStatus] = {}
    clock = [0.0]

    def round_() -> None:
        clock[0] += DT
        now = clock[0]
        for ctrl in ctrls:
            for agent, status in latest.items():
                if agent != ctrl.agent:
                    ctrl.on_peer_status(status, now)
            latest[ctrl.agent] = ctrl.tick(now).status

    for ctrl in ctrls:
        ctrl.start()
    for _ in range(10):                      # warm up: leaves claimed, conflicts settled
        round_()
    return round_, lambda: sum(1 for s in latest["r0"].states if s in (State.ACTIVE, State.WORKING))


def py_tree(spec: Any) -> Any:
    """The same shape in py_trees: THEN=Sequence(memory), AND=Parallel(SuccessOnAll), OR=Selector."""
    kind, name = spec[0], spec[1]
    if kind == Kind.LEAF:
        return py_trees.behaviours.Running(name=name)
    children = [py_tree(c) for c in spec[2]]
    if kind == Kind.THEN:
        return py_trees.composites.Sequence(name=name, memory=True, children=children)
    if kind == Kind.AND:
        return py_trees.composites.Parallel(name=name, policy=py_trees.common.ParallelPolicy.SuccessOnAll(),
                                            children=children)
    return py_trees.composites.Selector(name=name, memory=False, children=children)


def running(root: Any) -> int:
    """How many behaviours of a ticked py_trees tree are RUNNING."""
    return sum(1 for b in root.iterate() if b.status == py_trees.common.Status.RUNNING)


def run(quick: bool) -> Dict[str, Any]:
    """All benches; a dict of their figures."""
    repeats, budget = (3, 0.01) if quick else (15, 0.05)
    sizes = [7, 100, 1000] if quick else [7, 100, 1000, 10000]
    out: Dict[str, Any] = {"shape": SHAPE, "quick": quick, "repeats": repeats, "single": [], "multi": [],
                           "py_trees_version": getattr(getattr(py_trees, "version", None), "__version__", None)}
    for size in sizes:
        spec = make_spec(size)
        steps = {}  # type: Dict[str, Callable[[], Any]]
        steps["hrc"], eligible = agents_round(spec, 1)
        if py_trees is not None:
            root = py_tree(spec)
            steps["py_trees"] = root.tick_once
        secs = timed(steps, repeats, budget)
        sec = secs["hrc"]
        row = {"nodes": size, "tree": describe(build_tree(spec)), "us_per_tick": sec * 1e6,
               "best_us_per_tick": secs["hrc_best"] * 1e6, "ticks_per_s": 1 / sec, "eligible": eligible()}
        if py_trees is not None:
            row.update(py_trees_us_per_tick=secs["py_trees"] * 1e6, py_trees_running=running(root),
                       ratio=secs["py_trees"] / sec)
        out["single"].append(row)
    for size in (100, 1000):
        for agents in (2, 4, 8):
            sec = timed({"round": agents_round(make_spec(size), agents)[0]}, repeats, budget)["round"]
            out["multi"].append({"nodes": size, "agents": agents, "us_per_round": sec * 1e6,
                                 "rounds_per_s": 1 / sec, "us_per_agent_tick": sec * 1e6 / agents,
                                 "agent_ticks_per_s": agents / sec})
    k = next(r for r in out["single"] if r["nodes"] == 1000)
    slower = ["%d nodes (%.2fx)" % (r["nodes"], r["ratio"]) for r in out["single"] if r.get("ratio", 1) < 1]
    out["targets"] = [
        {"target": "a 1000-node tick under 1 ms", "met": k["us_per_tick"] < 1000,
         "detail": "median %.0f us, best %.0f us" % (k["us_per_tick"], k["best_us_per_tick"])},
        {"target": "no slower than py_trees on the same shape", "met": not slower if py_trees else None,
         "detail": "slower at " + ", ".join(slower) if slower else "at every size" if py_trees else "no py_trees"}]
    return out


def report(res: Dict[str, Any]) -> None:
    """The readable tables."""
    print("hrc_tree engine bench%s (median of %d repeats, time.perf_counter, Python %s)"
          % (" --quick" if res["quick"] else "", res["repeats"], sys.version.split()[0]))
    print("trees: " + res["shape"] + "\n")
    print("1. one robot agent (started, constant-ish efficiency), vs py_trees %s root.tick_once()"
          % (res["py_trees_version"] or "(not installed)"))
    print("%6s  %-40s %10s %10s %9s %12s %9s %7s" % ("nodes", "tree", "us/tick", "ticks/s", "eligible",
                                                   "py_trees us", "running", "ratio"))
    for r in res["single"]:
        pt = ("%12.1f %9d %6.2fx" % (r["py_trees_us_per_tick"], r["py_trees_running"], r["ratio"])
              if "ratio" in r else "%12s" % "-")
        print("%6d  %-40s %10.1f %10.0f %9d %s" % (r["nodes"], r["tree"].split(", ", 1)[1], r["us_per_tick"],
                                                 r["ticks_per_s"], r["eligible"], pt))
    print("   eligible = nodes ACTIVE/WORKING after a tick; running = py_trees behaviours RUNNING "
          "after a tick; ratio = py_trees time / hrc_tree time\n")
    print("2. N robot agents exchanging statuses (each gets every peer's latest TreeStatus before its tick)")
    print("%6s %7s %12s %10s %15s %14s" % ("nodes", "agents", "us/round", "rounds/s", "us/agent-tick",
                                         "agent-ticks/s"))
    for r in res["multi"]:
        print("%6d %7d %12.1f %10.0f %15.1f %14.0f" % (r["nodes"], r["agents"], r["us_per_round"],
                                                       r["rounds_per_s"], r["us_per_agent_tick"],
                                                       r["agent_ticks_per_s"]))
    print("\ntargets:")
    for t in res["targets"]:
        met = "n/a" if t["met"] is None else "MET" if t["met"] else "NOT MET"
        print("  %-43s %-8s %s" % (t["target"], met, t["detail"]))


def main(argv: Optional[List[str]] = None) -> int:
    """Entry point."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer, shorter repeats; skip 10000 nodes")
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = parser.parse_args(argv)
    res = run(args.quick)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        report(res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
