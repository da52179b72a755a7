#!/usr/bin/env python3
"""Benchmark of the whole simulated tea-table run (launch/tea_table_sim.launch).

Runs the paper's run (the scripted person) and the robot alone (human:=none), each headless to its
end, and prints: wall time and real-time factor of the whole run, the makespans (sim time) with and
without the person (the peer: the robot alone, measured in the same run), and, from the bag, the
delay from the person's first movement towards an object (/sim/human/action, ground truth the
robot never reads) to the robot's Issue and to its spoken question. Prints figures, asserts
nothing. Usage:
    tools/with-env python bench/scenario.py [--json] [--runs N] [--rtf R]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Dict, List, Optional

import rosbag

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bench"))
from arguments import positive_int, real_time_factor  # noqa: E402


def run(human: str, rtf: str, out: str) -> Dict[str, Any]:
    """One headless run; its summary, wall time and bag-derived delays."""
    start = time.monotonic()
    subprocess.run(["roslaunch", "--skip-log-check", "hrc_tree", "tea_table_sim.launch", "report:=true",
                    "record:=true", "output:=log", "human:=" + human, "real_time_factor:=" + rtf, "out:=" + out],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    wall = time.monotonic() - start
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as stream:
        summary = json.load(stream)
    summary["launch_wall_s"] = round(wall, 1)
    summary["delays"] = delays(os.path.join(out, "run.bag"))
    return summary


def delays(bag_path: str) -> List[Dict[str, Any]]:
    """Per Issue: seconds from the start of the person's reach for that object to the Issue and to
    the robot's question."""
    reaches: Dict[str, float] = {}
    out: List[Dict[str, Any]] = []
    questions: List[float] = []
    issues: List[Any] = []
    if not os.path.exists(bag_path):
        return out
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, t in bag.read_messages(topics=["/sim/human/action", "/hrc/issue", "/hrc/dialogue"]):
            if topic == "/sim/human/action" and msg.data.startswith("reach "):
                reaches.setdefault(msg.data.split()[1], t.to_sec())
            elif topic == "/hrc/issue":
                issues.append((msg.header.stamp.to_sec(), msg))
            elif topic == "/hrc/dialogue" and msg.kind in ("question", "follow_up"):
                questions.append(t.to_sec())
    seen = set()
    for at, issue in issues:
        if issue.id in seen or issue.object not in reaches:
            continue
        seen.add(issue.id)
        asked = next((q for q in questions if q >= at - 1e-6), None)
        out.append({"object": issue.object, "reach_to_issue_s": round(at - reaches[issue.object], 3),
                    "reach_to_question_s": round(asked - reaches[issue.object], 3) if asked else None})
    return out


def main(argv: Optional[List[str]] = None) -> int:
    """Print the scenario's figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--runs", type=positive_int, default=1, help="runs of each (1)")
    parser.add_argument("--rtf", type=real_time_factor, default="1.0",
                        help="the simulator's real_time_factor (1.0; max)")
    args = parser.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.runs):
            for human in ("paper", "none"):
                out = os.path.join(tmp, "%s-%d" % (human, k))
                rows.append(dict(run(human, args.rtf, out), mode=human))
    if args.json:
        print(json.dumps({"rtf": args.rtf, "load": os.getloadavg()[0], "rows": rows}, indent=1))
        return 0
    print("tea-table run in simulation, real_time_factor %s, load %.2f" % (args.rtf, os.getloadavg()[0]))
    print("%-6s %9s %13s %11s %7s  %s" % ("person", "completed", "makespan sim", "launch wall", "RTF", "delays"))
    for row in rows:
        print("%-6s %9s %11.1f s %9.1f s %7.2f  %s" % (
            row["mode"], row["completed"], row["makespan_sim_s"], row["launch_wall_s"], row["real_time_factor"] or 0,
            ", ".join("%s: reach->issue %.2f s, reach->question %s" % (
                d["object"], d["reach_to_issue_s"],
                "%.2f s" % d["reach_to_question_s"] if d["reach_to_question_s"] is not None else "-")
                for d in row["delays"]) or "-"))
    paper = [r["makespan_sim_s"] for r in rows if r["mode"] == "paper" and r["completed"]]
    alone = [r["makespan_sim_s"] for r in rows if r["mode"] == "none" and r["completed"]]
    if paper and alone:
        print("makespan robot alone / with the person: %.2f× (collaboration %s)" % (
            (sum(alone) / len(alone)) / (sum(paper) / len(paper)),
            "faster" if sum(paper) / len(paper) < sum(alone) / len(alone) else "NOT faster"))
    walls = [r["launch_wall_s"] for r in rows if r["mode"] == "paper"]
    if walls:
        print("aim: the whole paper run under 3 min of wall time: %s (%.0f s)" % (
            "met" if max(walls) < 180 else "NOT met", max(walls)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
