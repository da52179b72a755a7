#!/usr/bin/env python3
"""Benchmark of pick-and-place through Baxter's SDK API: each object's time with the pick_place
node (IK service, joint commands, gripper) on the simulated Baxter, beside the simulator's own
internal pick-and-place in the same run.

Starts its own roscore on a free port and bench/pick_place.launch (baxter_sim with no person and
no camera, and the pick_place node serving `pick_place_api`). Each object is moved four times,
between its start and its goal, alternating the two paths and the directions, so that both paths
carry each object both ways from the same places: internal start -> goal, API goal -> start, API
start -> goal, internal goal -> start. Times are in sim seconds from the goal's sending to its
result (planning included), and in wall seconds. Prints figures, asserts nothing. Usage:
    tools/with-env python bench/pick_place.py [--json] [--rtf R]
"""

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Dict, List, Optional

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
try:
    import hrc_tree  # noqa: F401
except ImportError:  # run from a checkout: use src/ next to bench/
    sys.path.insert(0, str(HERE.parent / "src"))
from latency import Graph  # noqa: E402

LAUNCH = str(HERE / "pick_place.launch")
PATHS = {"api": "pick_place_api", "internal": "pick_place"}


def move(client: Any, name: str, to: Any) -> Dict[str, Any]:
    """One goal: move `name` to stand at `to` (table frame); its outcome and times."""
    import rospy
    from geometry_msgs.msg import Pose
    from hrc_tree.msg import PickPlaceGoal
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = to
    pose.orientation.w = 1.0
    sim0, wall0 = rospy.get_time(), time.monotonic()
    client.send_goal(PickPlaceGoal(object=name, place_pose=pose, use_goal_pose=False))
    client.wait_for_result(rospy.Duration(120.0))
    result = client.get_result()
    return {"success": bool(result and result.success), "reason": result.reason if result else "no result",
            "sim_s": rospy.get_time() - sim0, "wall_s": time.monotonic() - wall0}


def bench(rtf: str) -> Dict[str, Any]:
    """Every object moved by both paths; per object and path: the times and successes."""
    with tempfile.TemporaryDirectory() as logs:
        graph = Graph(logs)
        try:
            graph.start([LAUNCH, "action:=" + PATHS["api"], "real_time_factor:=" + rtf])
            import actionlib
            import rospy
            from hrc_tree.msg import PickPlaceAction
            from hrc_tree.tree import config_file, load_tree
            rospy.init_node("pick_place_bench", anonymous=True)
            clients = {path: actionlib.SimpleActionClient(action, PickPlaceAction) for path, action in PATHS.items()}
            for path, client in clients.items():
                if not client.wait_for_server(rospy.Duration(120.0)):
                    raise RuntimeError("no %s server within 120 s (see the launch log)" % PATHS[path])
            tree = load_tree(config_file("tea_table.yaml"))
            rows: Dict[str, Dict[str, List[Dict[str, Any]]]] = {}
            for name, spec in sorted(tree.objects.items()):
                rows[name] = {"api": [], "internal": []}
                for path, to in (("internal", spec.goal), ("api", spec.start), ("api", spec.goal),
                                 ("internal", spec.start)):
                    rows[name][path].append(move(clients[path], name, to))
            return {"rtf": rtf, "objects": rows}
        finally:
            graph.stop()


def print_text(r: Dict[str, Any]) -> None:
    print("hrc_tree pick-and-place bench: baxter_sim (real-time factor %s), each object moved start -> goal and "
          "goal -> start by each path" % r["rtf"])
    print("%-8s %-26s %-26s %s" % ("object", "API (pick_place node) s", "internal (baxter_sim) s", "API / internal"))
    ratios = []
    for name, paths in r["objects"].items():
        cells = []
        means = {}
        for path in ("api", "internal"):
            runs = paths[path]
            ok = sum(run["success"] for run in runs)
            means[path] = statistics.mean(run["sim_s"] for run in runs)
            cells.append("%5.2f, %5.2f (%d/%d ok)" % (runs[0]["sim_s"], runs[1]["sim_s"], ok, len(runs)))
        ratio = means["api"] / means["internal"]
        ratios.append(ratio)
        print("%-8s %-26s %-26s %.2f" % (name, cells[0], cells[1], ratio))
        for path in ("api", "internal"):
            for run in r["objects"][name][path]:
                if not run["success"]:
                    print("         %s failed: %s" % (path, run["reason"]))
    print("mean ratio API / internal: %.2f (sim seconds, planning through the IK service included)"
          % statistics.mean(ratios))


def main(argv: Optional[List[str]] = None) -> int:
    """Print the bench's figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--rtf", default="1.0", help="the simulator's real_time_factor (1.0)")
    args = parser.parse_args(argv)
    result = bench(args.rtf)
    if args.json:
        print(json.dumps(result))
    else:
        print_text(result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
