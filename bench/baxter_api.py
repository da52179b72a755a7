#!/usr/bin/env python3
"""Benchmark of Baxter's SDK API as baxter_sim serves it: how soon a joint command moves the arm,
and how many IK calls the service answers per second.

Starts its own roscore on a free port and launch/baxter_sim.launch (the robot alone: no person, no
camera; real-time factor 1), enables the robot the way RobotEnable does, then measures:

(a) joint command -> start of motion: a single POSITION_MODE command 0.05 rad away on one joint
    (alternating arms and joints, at a random phase of the 100 Hz joint_states), until the first
    /robot/joint_states showing that joint 0.5 mrad from where it was: the wall time from the
    publication to that message's arrival, and how often the first joint state after the command
    already shows it. The floor it is held against, independent of the simulator's code: Baxter's
    documented /robot/joint_states rate (100 Hz): a subscriber sees a motion on average half a
    period (5 ms) after it starts, at worst a period.
(b) IK: poses from a generator the solver was not shaped around (forward kinematics of joint
    configurations drawn uniformly within the limits, a fixed seed), one pose per call, SEED_AUTO:
    calls per second, valid share, ms per call; the peer, in the same run: the same poses through
    hrc_tree.sim.ik_solver.IkSolver in this process (no ROS), seeded with the same joints, in
    alternating batches of 10 so that both see the same load. While the service is busy, the
    simulator's real-time factor (sim seconds of /clock per wall second) beside the quiet one
    shows whether the IK stalls the physics loop.

Prints figures, asserts nothing. Usage:
    tools/with-env python bench/baxter_api.py [--trials N] [--poses N] [--quick] [--json] [--seed S]
"""

import argparse
import json
import random
import shutil
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
try:
    import hrc_tree  # noqa: F401
except ImportError:  # run from a checkout: use src/ next to bench/
    sys.path.insert(0, str(HERE.parent / "src"))
from latency import Graph, fmt, summary  # noqa: E402

LAUNCH = str(HERE.parent / "launch" / "baxter_sim.launch")
STEP = 0.05               # rad of each test command
MOVED = 0.0005            # rad: the joint has started to move
JOINT_STATE_RATE = 100.0  # Hz: Baxter's documented /robot/joint_states rate
JOINTS = ("s0", "e0", "w0", "w2")


class Bench:
    """The bench's ROS side; callbacks only store (the latest joint state, its arrival time)."""

    def __init__(self) -> None:
        import rospy
        from baxter_core_msgs.msg import AssemblyState, JointCommand
        from baxter_core_msgs.srv import SolvePositionIK
        from rosgraph_msgs.msg import Clock
        from sensor_msgs.msg import JointState
        from std_msgs.msg import Bool
        self.rospy, self.JointCommand = rospy, JointCommand
        self.lock = threading.Lock()
        self.states: List[Tuple[float, Any]] = []       # (wall arrival, JointState)
        self.clock: List[Tuple[float, float]] = []       # (wall arrival, sim time)
        self.enabled = False
        rospy.Subscriber("/robot/joint_states", JointState, self._joints, queue_size=100, tcp_nodelay=True)
        rospy.Subscriber("/clock", Clock, self._clock, queue_size=100)
        rospy.Subscriber("/robot/state", AssemblyState, self._state, queue_size=10)
        self.enable_pub = rospy.Publisher("/robot/set_super_enable", Bool, queue_size=10)
        self.command_pubs = {side: rospy.Publisher("/robot/limb/%s/joint_command" % side, JointCommand,
                                                   queue_size=1, tcp_nodelay=True) for side in ("left", "right")}
        service = "/ExternalTools/%s/PositionKinematicsNode/IKService"
        for side in ("left", "right"):
            rospy.wait_for_service(service % side, timeout=120.0)
        self.ik = {side: rospy.ServiceProxy(service % side, SolvePositionIK, persistent=True)
                   for side in ("left", "right")}

    def _joints(self, msg: Any) -> None:
        with self.lock:
            self.states.append((time.monotonic(), msg))
            del self.states[:-200]

    def _clock(self, msg: Any) -> None:
        with self.lock:
            self.clock.append((time.monotonic(), msg.clock.to_sec()))
            del self.clock[:-5000]

    def _state(self, msg: Any) -> None:
        self.enabled = msg.enabled

    def latest(self) -> Tuple[float, Any]:
        with self.lock:
            return self.states[-1] if self.states else (0.0, None)

    def enable(self) -> None:
        """Publish true on set_super_enable at 100 Hz until the state says enabled (RobotEnable)."""
        deadline = time.monotonic() + 30.0
        while not self.enabled:
            if time.monotonic() > deadline:
                raise RuntimeError("the robot did not enable within 30 s")
            self.enable_pub.publish(True)
            time.sleep(0.01)

    def motion_trial(self, k: int, rng: random.Random) -> Dict[str, float]:
        """One command, until the joint moves: the wall delay (s), and how many joint states came
        in between that did not show the motion yet."""
        side = ("left", "right")[k % 2]
        joint = "%s_%s" % (side, JOINTS[(k // 2) % len(JOINTS)])
        time.sleep(rng.uniform(0.3, 0.31))                     # the arm at rest; a random phase
        _, msg = self.latest()
        start = msg.position[list(msg.name).index(joint)]
        target = start + (STEP if (k // (2 * len(JOINTS))) % 2 == 0 else -STEP)
        command = self.JointCommand(mode=self.JointCommand.POSITION_MODE, names=[joint], command=[target])
        wall0 = time.monotonic()
        self.command_pubs[side].publish(command)
        while time.monotonic() < wall0 + 5.0:
            with self.lock:
                fresh = [(t, m) for t, m in self.states if t >= wall0]
            for before, (arrived, m) in enumerate(fresh):
                if abs(m.position[list(m.name).index(joint)] - start) > MOVED:
                    return {"wall": arrived - wall0, "states_before": float(before)}
            time.sleep(0.0005)
        return {"failed": 1.0}

    def sim_rate(self, since: float, until: float) -> float:
        """Sim seconds per wall second between two wall times (from /clock)."""
        with self.lock:
            span = [(w, s) for w, s in self.clock if since <= w <= until]
        if len(span) < 2:
            return float("nan")
        return (span[-1][1] - span[0][1]) / (span[-1][0] - span[0][0])


def ik_poses(count: int, seed: int) -> List[Tuple[str, Tuple[float, ...], Tuple[float, ...]]]:
    """(arm, position, orientation) in base: forward kinematics of random joints within the limits."""
    import numpy as np
    from hrc_tree.sim.baxter import ARM_JOINTS, Kinematics, find_urdf
    kinematics = Kinematics(find_urdf("")[0], (0.0, 0.0, 0.0))
    rng = np.random.default_rng(seed)
    poses = []
    for k in range(count):
        arm = ("left", "right")[k % 2]
        lower = [kinematics.limits[j][0] for j in ARM_JOINTS[arm]]
        upper = [kinematics.limits[j][1] for j in ARM_JOINTS[arm]]
        position, orientation = kinematics.fk(arm, rng.uniform(lower, upper))
        poses.append((arm, tuple(position), tuple(orientation)))
    kinematics.close()
    return poses


def ik_calls(bench: Bench, poses: List[Tuple[str, Tuple[float, ...], Tuple[float, ...]]],
             current: Dict[str, float], batch: int = 10) -> Dict[str, Any]:
    """The poses, one per call, through the ROS service and through the solver in this process
    (no ROS, seeded with the same joints), in alternating batches: both see the same load."""
    from baxter_core_msgs.srv import SolvePositionIKRequest
    from geometry_msgs.msg import PoseStamped
    from hrc_tree.sim.baxter import find_urdf
    from hrc_tree.sim.ik_solver import IkSolver, SeedMode
    solver = IkSolver(find_urdf("")[0])
    times: Dict[str, List[float]] = {"service": [], "direct": []}
    valid = {"service": 0, "direct": 0}
    busy: List[Tuple[float, float]] = []
    for start in range(0, len(poses), batch):
        chunk = poses[start:start + batch]
        wall0 = time.monotonic()
        for arm, position, orientation in chunk:
            stamped = PoseStamped()
            stamped.header.frame_id = "base"
            p, o = stamped.pose.position, stamped.pose.orientation
            p.x, p.y, p.z = position
            o.x, o.y, o.z, o.w = orientation
            t0 = time.perf_counter()
            reply = bench.ik[arm](SolvePositionIKRequest(pose_stamp=[stamped],
                                                         seed_mode=SolvePositionIKRequest.SEED_AUTO))
            times["service"].append(time.perf_counter() - t0)
            valid["service"] += bool(reply.isValid[0])
        busy.append((wall0, time.monotonic()))
        for arm, position, orientation in chunk:
            t0 = time.perf_counter()
            answer, _ = solver.solve(arm, position, orientation, SeedMode.AUTO, current=current)
            times["direct"].append(time.perf_counter() - t0)
            valid["direct"] += answer.valid
    solver.close()
    out: Dict[str, Any] = {}
    for key, spent in times.items():
        out[key] = {"calls": len(spent), "valid": valid[key], "calls_per_s": len(spent) / sum(spent),
                    "ms_per_call": 1e3 * statistics.median(spent)}
    rates = [bench.sim_rate(a, b) for a, b in busy if b - a > 0.2]
    out["rtf_during_service"] = statistics.median(rates) if rates else float("nan")
    return out


def run(trials: int, pose_count: int, seed: int) -> Dict[str, Any]:
    """Start the graph, measure, stop it."""
    log_dir = tempfile.mkdtemp(prefix="hrc_baxter_api_")
    graph = Graph(log_dir)
    import rospy
    rng = random.Random(seed)
    try:
        graph.start([LAUNCH, "human:=none", "camera:=false", "output:=log"])
        rospy.init_node("baxter_api_bench", disable_signals=True)
        bench = Bench()
        bench.enable()
        time.sleep(1.0)
        motions = [bench.motion_trial(k, rng) for k in range(trials)]
        quiet0 = time.monotonic()
        time.sleep(3.0)
        quiet = bench.sim_rate(quiet0, time.monotonic())
        poses = ik_poses(pose_count, seed)
        _, joints = bench.latest()
        current = dict(zip(joints.name, joints.position))      # the service seeds SEED_AUTO with these too
        ik = ik_calls(bench, poses, current)
        rospy.signal_shutdown("bench done")
    except (RuntimeError, OSError, rospy.ROSException, rospy.ServiceException) as err:
        raise RuntimeError("%s (log: %s)" % (err, graph.log_path)) from None
    finally:
        graph.stop()
    shutil.rmtree(log_dir, ignore_errors=True)
    ok = [m for m in motions if "failed" not in m]
    floor_ms = 1e3 * 0.5 / JOINT_STATE_RATE
    result: Dict[str, Any] = {
        "trials": trials, "failed": len(motions) - len(ok), "master_port": graph.port,
        "motion_wall": summary([m["wall"] for m in ok]),
        "first_state_share": sum(m["states_before"] == 0 for m in ok) / len(ok) if ok else 0.0,
        "floor_ms": floor_ms, "ik_service": ik["service"], "ik_direct": ik["direct"],
        "rtf_quiet": quiet, "rtf_during_ik": ik["rtf_during_service"]}
    if ok:
        result["motion_wall"]["median_over_floor"] = result["motion_wall"]["median_ms"] / floor_ms
    result["service_over_direct"] = ik["service"]["calls_per_s"] / ik["direct"]["calls_per_s"]
    return result


def print_text(r: Dict[str, Any]) -> None:
    print("hrc_tree Baxter API bench: baxter_sim alone (no person, no camera), own roscore on port %d"
          % r["master_port"])
    print()
    print("(a) joint command -> start of motion (%d single position commands of %.2f rad; %d failed):"
          % (r["trials"], STEP, r["failed"]))
    print("    wall, publication -> joint_states arrival:   " + fmt(r["motion_wall"]))
    print("    motion shown by the first joint_states after the command: %.0f%% of the commands"
          % (100 * r["first_state_share"]))
    if "median_over_floor" in r["motion_wall"]:
        print("    floor (Baxter's 100 Hz joint_states: half a period): %.1f ms; median / floor = %.1f"
              % (r["floor_ms"], r["motion_wall"]["median_over_floor"]))
    s, d = r["ik_service"], r["ik_direct"]
    print("(b) IK, one pose per call, SEED_AUTO, poses from forward kinematics of random joints:")
    print("    service (ROS):        %6.1f calls/s   %6.1f ms/call (median)   valid %d/%d"
          % (s["calls_per_s"], s["ms_per_call"], s["valid"], s["calls"]))
    print("    solver in-process:    %6.1f calls/s   %6.1f ms/call (median)   valid %d/%d"
          % (d["calls_per_s"], d["ms_per_call"], d["valid"], d["calls"]))
    print("    service / in-process: %.2f" % r["service_over_direct"])
    print("    simulator's real-time factor: %.2f quiet, %.2f while the IK service is busy"
          % (r["rtf_quiet"], r["rtf_during_ik"]))


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--trials", type=int, default=40, help="joint commands (default 40)")
    parser.add_argument("--poses", type=int, default=100, help="IK poses (default 100)")
    parser.add_argument("--quick", action="store_true", help="a smoke run: 8 commands, 10 poses")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--json", action="store_true", help="one JSON object instead of the text")
    args = parser.parse_args(argv)
    if args.quick:
        args.trials, args.poses = 8, 10
    if args.trials < 1 or args.poses < 1:
        parser.error("--trials and --poses must be >= 1")
    try:
        result = run(args.trials, args.poses, args.seed)
    except RuntimeError as err:
        print("baxter_api bench: error: %s" % err, file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("baxter_api bench: interrupted", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(result, indent=1))
    else:
        print_text(result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
