#!/usr/bin/env python3
"""Benchmark of pick-and-place through Baxter's SDK API: each object's time with the pick_place
node (IK service, joint commands streamed at 100 Hz, the gripper's acknowledged state) on the
simulated Baxter, beside the same plans run in-process on the same world with no ROS between them
(hrc_tree.sim.direct_arm: the IK service's solver called directly, targets straight into the
motors), measured in the same run. Until the simulator's internal pick-and-place went (issue [G]),
the peer was that path: bench/README.md keeps those figures.

Starts its own roscore on a free port and bench/pick_place.launch (baxter_sim with no person and
no camera, and the pick_place node). Each object is moved from its start to its goal and back by
each path. Times are in sim seconds from the goal's sending to its result (planning included).
Prints figures, asserts nothing. Usage:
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
from arguments import real_time_factor  # noqa: E402
from latency import Graph  # noqa: E402

LAUNCH = str(HERE / "pick_place.launch")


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


def over_ros(rtf: str, tree: Any) -> Dict[str, List[Dict[str, Any]]]:
    """Every object moved to its goal and back by the pick_place node, over Baxter's API."""
    with tempfile.TemporaryDirectory() as logs:
        graph = Graph(logs)
        try:
            graph.start([LAUNCH, "real_time_factor:=" + rtf])
            import actionlib
            import rospy
            from hrc_tree.msg import PickPlaceAction
            rospy.init_node("pick_place_bench", anonymous=True)
            client = actionlib.SimpleActionClient("pick_place", PickPlaceAction)
            if not client.wait_for_server(rospy.Duration(120.0)):
                raise RuntimeError("no pick_place server within 120 s (see the launch log)")
            return {name: [move(client, name, spec.goal), move(client, name, spec.start)]
                    for name, spec in sorted(tree.objects.items())}
        finally:
            graph.stop()


def in_process(tree: Any) -> Dict[str, List[Dict[str, Any]]]:
    """The same: the same plans on the same world, in this process (hrc_tree.sim.direct_arm)."""
    from hrc_tree.sim.direct_arm import DirectArm
    from hrc_tree.sim.scene import load_scene
    from hrc_tree.sim.world import World
    world = World(load_scene())
    arm = DirectArm(world)
    out: Dict[str, List[Dict[str, Any]]] = {}
    try:
        for name, spec in sorted(tree.objects.items()):
            out[name] = []
            for to in (spec.goal, spec.start):
                sim0, wall0 = world.time, time.monotonic()
                why = arm.start(name, place=to)
                while not why and arm.job is not None and world.time - sim0 < 120.0:
                    arm.update(world.dt)
                    world.step()
                outcome = why or arm.outcome or ""
                out[name].append({"success": outcome == "", "reason": outcome, "sim_s": world.time - sim0,
                                  "wall_s": time.monotonic() - wall0})
    finally:
        arm.close()
        world.close()
    return out


def bench(rtf: str) -> Dict[str, Any]:
    """Every object moved by both paths; per object and path: the times and successes."""
    from hrc_tree.files import config_file
    from hrc_tree.task_file import load_tree
    tree = load_tree(config_file("tea_table.yaml"))
    api, direct = over_ros(rtf, tree), in_process(tree)
    return {"rtf": rtf, "objects": {name: {"api": api[name], "direct": direct[name]} for name in api}}


def print_text(r: Dict[str, Any]) -> None:
    print("hrc_tree pick-and-place bench: baxter_sim (real-time factor %s), each object moved start -> goal and "
          "back by each path" % r["rtf"])
    print("%-8s %-28s %-28s %s" % ("object", "API (pick_place node) s", "in-process (DirectArm) s", "API / in-process"))
    ratios = []
    for name, paths in r["objects"].items():
        cells = []
        means = {}
        for path in ("api", "direct"):
            runs = paths[path]
            ok = sum(run["success"] for run in runs)
            means[path] = statistics.mean(run["sim_s"] for run in runs)
            cells.append("%5.2f, %5.2f (%d/%d ok)" % (runs[0]["sim_s"], runs[1]["sim_s"], ok, len(runs)))
        ratio = means["api"] / means["direct"]
        ratios.append(ratio)
        print("%-8s %-28s %-28s %.2f" % (name, cells[0], cells[1], ratio))
        for path in ("api", "direct"):
            for run in paths[path]:
                if not run["success"]:
                    print("         %s failed: %s" % (path, run["reason"]))
    print("mean ratio API / in-process: %.2f (sim seconds, planning included: the IK service over ROS, or the same"
          " solver called directly)" % statistics.mean(ratios))


def main(argv: Optional[List[str]] = None) -> int:
    """Print the bench's figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--rtf", type=real_time_factor, default="1.0", help="the simulator's real_time_factor (1.0)")
    args = parser.parse_args(argv)
    result = bench(args.rtf)
    if args.json:
        print(json.dumps(result))
    else:
        print_text(result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
