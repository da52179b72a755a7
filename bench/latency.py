#!/usr/bin/env python3
"""Latency of the ROS graph: how fast a collision is noticed, and how fast a claim reaches the peer.

Starts its own roscore on a free port, launches bench/latency.launch (robot and human-model
task_tree at 20 Hz, fake_arm; nothing starts by itself), plays the person and the answer itself,
and measures over many trials (each one: reset and start both trees, wait for the robot's claim):

(a) human Started -> robot Issue: from the bench publishing ObjectStatus started=true on
    /hrc/objects/<object>/status for the object the robot is working on (at a random phase of the
    tick) to the robot's Issue on /hrc/issue arriving at the bench (also: to the Issue's stamp);
(b) robot claim -> human model: from the stamp of the robot's first TreeStatus showing the leaf
    WORKING to the stamp of the first human-model TreeStatus whose potential for that leaf is 0
    (claimed by a peer) after having been > 0 (the human model never shows the robot's WORKING:
    its states are the human's); also the claim's arrival at a subscriber (the bench receives the
    same message as the human tree).

Prints figures, asserts nothing. Usage:
    tools/with-env python bench/latency.py [--trials N] [--quick] [--json] [--seed S]
"""

import argparse
import json
import os
import queue
import random
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from hrc_tree.common import Kind, State
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

HERE = Path(__file__).resolve().parent
LAUNCH = HERE / "latency.launch"
AIM = 0.100          # s: within two ticks at 20 Hz
ORIGINAL = 2.0       # s: the original system's "over two seconds"
RATE = 20.0          # Hz of both trees (bench/latency.launch)
STEP_TIMEOUT = 5.0   # s for any one step of a trial
EE_FRAME = "right_gripper"


def free_port() -> int:
    """A TCP port nobody listens on now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def summary(values: List[float]) -> Dict[str, Any]:
    """n, median, 95th percentile (linear interpolation), min, max; in milliseconds."""
    if not values:
        return {"n": 0}
    v = sorted(values)
    pos = 0.95 * (len(v) - 1)
    lo = int(pos)
    p95 = v[lo] + (v[min(lo + 1, len(v) - 1)] - v[lo]) * (pos - lo)
    return {"n": len(v), "median_ms": 1e3 * statistics.median(v), "p95_ms": 1e3 * p95,
            "min_ms": 1e3 * v[0], "max_ms": 1e3 * v[-1]}


class Graph:
    """roscore on a free port and the launch file, as child processes of this one (stopped by id)."""

    def __init__(self, log_dir: str) -> None:
        self.port = free_port()
        self.uri = "http://127.0.0.1:%d" % self.port
        os.environ["ROS_MASTER_URI"] = self.uri          # for this process (rospy) and its children
        self.log_path = os.path.join(log_dir, "latency_bench.log")
        self.log = open(self.log_path, "w")
        self.procs: List[subprocess.Popen] = []

    def _spawn(self, cmd: List[str]) -> subprocess.Popen:
        proc = subprocess.Popen(cmd, stdout=self.log, stderr=subprocess.STDOUT, start_new_session=True,
                                env=dict(os.environ))
        self.procs.append(proc)
        return proc

    def start(self, launch: Optional[List[str]] = None) -> None:
        """roscore, then `roslaunch --wait` of `launch` (its arguments; default bench/latency.launch)."""
        import rosgraph
        self._spawn(["roscore", "-p", str(self.port)])
        master = rosgraph.Master("/latency_bench", master_uri=self.uri)
        deadline = time.monotonic() + 30.0
        while not master.is_online():
            if time.monotonic() > deadline or self.procs[0].poll() is not None:
                raise RuntimeError("roscore did not come up on port %d (see %s)" % (self.port, self.log_path))
            time.sleep(0.1)                       # start-up of the bench, not a control path
        self._spawn(["roslaunch", "--wait"] + (launch or [str(LAUNCH)]))

    def stop(self) -> None:
        """SIGINT to each child's process group (launch first, then roscore), then SIGKILL if needed."""
        for proc in reversed(self.procs):
            if proc.poll() is None:
                try:
                    os.killpg(proc.pid, signal.SIGINT)
                    proc.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    os.killpg(proc.pid, signal.SIGKILL)
                    proc.wait()
                except ProcessLookupError:
                    pass
        self.log.close()


class Bench:
    """Plays the person and the dialogue; every callback only enqueues (with its arrival time)."""

    def __init__(self, rng: random.Random) -> None:
        import rospy
        from std_srvs.srv import Trigger
        from tf2_msgs.msg import TFMessage

        from hrc_tree.msg import Issue, ObjectStatus, Resolution, TreeStatus
        self.rospy, self.ObjectStatus, self.Resolution = rospy, ObjectStatus, Resolution
        self.rng = rng
        self.events: "queue.Queue[Tuple[str, Any, float]]" = queue.Queue()
        self.gripper: Optional[Tuple[float, float, float]] = None
        self.home: Optional[Tuple[float, float, float]] = None
        self.robot: Any = None           # latest robot and human TreeStatus (main thread only)
        self.human: Any = None
        for agent in ("robot", "human"):
            rospy.Subscriber("/hrc/%s/tree_status" % agent, TreeStatus, self._put(agent), queue_size=50)
        rospy.Subscriber("/hrc/issue", Issue, self._put("issue"), queue_size=50)
        rospy.Subscriber("/tf", TFMessage, self._tf, queue_size=50)
        self.resolution_pub = rospy.Publisher("/hrc/resolution", Resolution, queue_size=10)
        self.objects: List[str] = []
        self.status_pubs: Dict[str, Any] = {}
        self.services: Dict[str, Any] = {}
        for tree in ("robot_tree", "human_tree"):
            for what in ("reset", "start"):
                name = "/%s/%s" % (tree, what)
                rospy.wait_for_service(name, timeout=60.0)
                self.services[name] = rospy.ServiceProxy(name, Trigger, persistent=True)

    def _put(self, what: str) -> Any:
        def callback(msg: Any) -> None:
            self.events.put((what, msg, self.rospy.get_time()))
        return callback

    def _tf(self, msg: Any) -> None:
        for t in msg.transforms:
            if t.child_frame_id == EE_FRAME:
                p = t.transform.translation
                self.gripper = (p.x, p.y, p.z)      # a plain store

    # ------------------------------------------------------------------ helpers

    def next_event(self, until: float) -> Optional[Tuple[str, Any, float]]:
        """The next message (or None at `until`, a ROS time); keeps the latest tree statuses."""
        timeout = until - self.rospy.get_time()
        if timeout <= 0:
            return None
        try:
            what, msg, received = self.events.get(timeout=timeout)
        except queue.Empty:
            return None
        if what == "robot":
            self.robot = msg
        elif what == "human":
            self.human = msg
        return what, msg, received

    def wait_until(self, test: Any, timeout: float = STEP_TIMEOUT) -> Optional[Tuple[str, Any, float]]:
        """Consume messages until `test(what, msg)` holds; None on timeout."""
        until = self.rospy.get_time() + timeout
        while True:
            event = self.next_event(until)
            if event is None or test(event[0], event[1]):
                return event

    def publish_objects(self, started: Dict[str, bool]) -> None:
        """One ObjectStatus per object (chance 0.5 each: the human model's potentials are > 0)."""
        stamp = self.rospy.Time.from_sec(self.rospy.get_time())
        for obj in self.objects:
            msg = self.ObjectStatus(object=obj, sim_score=0.5, chance=0.5, started=started.get(obj, False),
                                    done=False)
            msg.header.stamp = stamp
            self.status_pubs[obj].publish(msg)

    def call(self, tree: str, what: str) -> None:
        reply = self.services["/%s/%s" % (tree, what)]()
        if not reply.success:
            raise RuntimeError("/%s/%s refused: %s" % (tree, what, reply.message))

    def arm_home(self, timeout: float = STEP_TIMEOUT) -> bool:
        """Wait (on the tf stream) until the stand-in arm is back at its rest position."""
        until = self.rospy.get_time() + timeout
        while self.rospy.get_time() < until:
            g = self.gripper
            if g is not None and self.home is not None and max(abs(a - b) for a, b in zip(g, self.home)) < 1e-3:
                return True
            self.next_event(min(until, self.rospy.get_time() + 0.02))
        return False

    def setup(self) -> None:
        """Learn the objects (from the robot's status) and the arm's rest position."""
        first = self.wait_until(lambda what, msg: what == "robot", 30.0)
        if first is None:
            raise RuntimeError("no /hrc/robot/tree_status within 30 s")
        self.objects = sorted({n.object for n in first[1].nodes if n.kind == Kind.LEAF})
        self.status_pubs = {obj: self.rospy.Publisher("/hrc/objects/%s/status" % obj, self.ObjectStatus,
                                                      queue_size=10, latch=False) for obj in self.objects}
        until = self.rospy.get_time() + 30.0
        while self.gripper is None and self.rospy.get_time() < until:
            self.next_event(self.rospy.get_time() + 0.05)
        if self.gripper is None:
            raise RuntimeError("no tf for %s from fake_arm within 30 s" % EE_FRAME)
        self.home = self.gripper
        # the human tree must hear the object topics before the first trial
        until = self.rospy.get_time() + 10.0
        while (any(p.get_num_connections() == 0 for p in self.status_pubs.values())
               or self.resolution_pub.get_num_connections() < 2) and self.rospy.get_time() < until:
            self.next_event(self.rospy.get_time() + 0.05)

    # ------------------------------------------------------------------ one trial

    def trial(self) -> Dict[str, Any]:
        """Reset, start, claim, collide, clean up. Returns the measures (s) or a failure."""
        rospy = self.rospy
        out: Dict[str, Any] = {}
        self.publish_objects({})
        for tree in ("robot_tree", "human_tree"):
            self.call(tree, "reset")
        self.publish_objects({})                         # after the reset: the human model's chances
        for tree in ("robot_tree", "human_tree"):
            self.call(tree, "start")
        started = rospy.get_time()

        def leaves(msg: Any) -> List[Any]:
            return [n for n in msg.nodes if n.kind == Kind.LEAF]

        # the robot's claim: its first status after the start with a leaf WORKING
        human_positive: Dict[str, bool] = {}

        def claim_test(what: str, msg: Any) -> bool:
            if msg.header.stamp.to_sec() <= started:
                return False
            if what == "human":
                for n in leaves(msg):
                    if n.activation_potential > 0:
                        human_positive[n.name] = True
            return what == "robot" and any(n.state == State.WORKING for n in leaves(msg))
        event = self.wait_until(claim_test)
        if event is None:
            return {"failed": "no robot claim within %.0f s of the start" % STEP_TIMEOUT}
        claim_msg, claim_received = event[1], event[2]
        claim_stamp = claim_msg.header.stamp.to_sec()
        leaf = next(n for n in leaves(claim_msg) if n.state == State.WORKING)
        out["leaf"] = leaf.name
        out["claim_arrival"] = claim_received - claim_stamp

        # (a) publish Started at a random phase of the tick; (b) watch the human model meanwhile
        publish_at = claim_received + self.rng.uniform(0.0, 1.0 / RATE)
        t0: Optional[float] = None
        issue = None
        deadline = claim_received + STEP_TIMEOUT
        while issue is None or ("claim_to_human" not in out and rospy.get_time() < claim_stamp + 1.0):
            if rospy.get_time() >= deadline:
                break
            if t0 is None and rospy.get_time() >= publish_at:
                t0 = rospy.get_time()
                self.publish_objects({leaf.object: True})
            event = self.next_event(min(deadline, publish_at) if t0 is None else deadline)
            if event is None:
                continue
            what, msg, received = event
            if what == "human" and "claim_to_human" not in out and msg.header.stamp.to_sec() > started:
                node = next((n for n in msg.nodes if n.name == leaf.name), None)
                if node is not None and node.state in (State.ACTIVE, State.WORKING):
                    if node.activation_potential > 0:
                        human_positive[leaf.name] = True
                    elif human_positive.get(leaf.name) and msg.header.stamp.to_sec() >= claim_stamp:
                        out["claim_to_human"] = msg.header.stamp.to_sec() - claim_stamp
            elif what == "issue" and t0 is not None and issue is None and msg.node == leaf.name:
                issue = msg
                out["issue"] = received - t0
                out["issue_stamp"] = msg.header.stamp.to_sec() - t0
        if issue is None:
            out["failed"] = "no Issue within %.0f s" % STEP_TIMEOUT
        problem = self.clean_up(leaf.name, leaf.object, issue)
        if problem and "failed" not in out:
            out["failed"] = problem
        return out

    def clean_up(self, leaf: str, obj: str, issue: Any) -> str:
        """Send the arm home: the person takes every other object too (so the robot has nothing
        else to claim), then the answer "no" (winner: human) makes the robot cancel; wait for the arm."""
        rospy = self.rospy
        self.publish_objects({o: True for o in self.objects})
        now = rospy.get_time()

        def others_taken(what: str, msg: Any) -> bool:
            return (what == "robot" and msg.header.stamp.to_sec() > now
                    and all(n.activation_potential == 0 for n in msg.nodes if n.kind == Kind.LEAF and n.name != leaf))
        if self.wait_until(others_taken) is None:
            return "the robot kept a potential for another leaf"
        if issue is not None:
            answer = self.Resolution(issue_id=issue.id, node=leaf, object=obj, winner="human", heard="no")
            answer.header.stamp = rospy.Time.from_sec(rospy.get_time())
            self.resolution_pub.publish(answer)
        now = rospy.get_time()
        idle = self.wait_until(lambda what, msg: what == "robot" and msg.header.stamp.to_sec() > now and not any(
            n.state == State.WORKING for n in msg.nodes if n.kind == Kind.LEAF))
        if idle is None:
            return "the robot did not let go of %s" % leaf
        if not self.arm_home():
            return "the arm did not return home"
        self.publish_objects({})
        return ""


def report(trials: List[Dict[str, Any]], warmup: int, port: int) -> Dict[str, Any]:
    """The figures of the measured trials (after the warm-up)."""
    measured = trials[warmup:]
    ok = [t for t in measured if "failed" not in t]
    result = {
        "trials": len(measured), "warmup": warmup, "rate_hz": RATE, "aim_ms": AIM * 1e3, "original_ms": ORIGINAL * 1e3,
        "master_port": port,
        "issue": summary([t["issue"] for t in ok if "issue" in t]),
        "issue_stamp": summary([t["issue_stamp"] for t in ok if "issue_stamp" in t]),
        "claim_to_human": summary([t["claim_to_human"] for t in ok if "claim_to_human" in t]),
        "claim_arrival": summary([t["claim_arrival"] for t in ok if "claim_arrival" in t]),
        "leaves": sorted({t["leaf"] for t in measured if "leaf" in t}),
        "failed": [t["failed"] for t in measured if "failed" in t],
    }
    for key in ("issue", "claim_to_human"):
        s = result[key]
        if s.get("n"):
            s["p95_over_aim"] = s["p95_ms"] / (AIM * 1e3)
            s["original_over_p95"] = ORIGINAL * 1e3 / s["p95_ms"] if s["p95_ms"] > 0 else float("inf")
    return result


def fmt(s: Dict[str, Any]) -> str:
    if not s.get("n"):
        return "no data"
    return "median %6.1f ms   p95 %6.1f ms   min %6.1f   max %6.1f   (n=%d)" % (
        s["median_ms"], s["p95_ms"], s["min_ms"], s["max_ms"], s["n"])


def print_text(r: Dict[str, Any]) -> None:
    print("hrc_tree latency bench: %d trials (+%d warm-up), robot and human-model task_tree at %.0f Hz, fake_arm, "
          "own roscore on port %d; leaves claimed: %s" % (r["trials"], r["warmup"], r["rate_hz"], r["master_port"],
                                                         ", ".join(r["leaves"]) or "none"))
    print()
    print("(a) human Started -> robot Issue: the bench publishes ObjectStatus started=true for the object the")
    print("    robot works on (at a random phase of the 50 ms tick); until the Issue arrives at the bench:")
    print("    arrival   " + fmt(r["issue"]))
    print("    Issue stamp (the robot's tick) - publication:")
    print("              " + fmt(r["issue_stamp"]))
    print("    (the human-model tree sees Started on its next tick, the robot sees the human WORKING on its")
    print("    next tick: one to two ticks by design)")
    print("(b) robot claim -> human model: stamp of the robot's first TreeStatus with the leaf WORKING to the")
    print("    stamp of the first human-model TreeStatus with that leaf's potential at 0 (claimed by a peer):")
    print("              " + fmt(r["claim_to_human"]))
    print("    claim's arrival at a subscriber (receive time - robot's stamp; the human tree gets the same message):")
    print("              " + fmt(r["claim_arrival"]))
    print()
    print("aim: within two ticks (%.0f ms at %.0f Hz); the original: over two seconds" % (r["aim_ms"], r["rate_hz"]))
    for key, name in (("issue", "(a)"), ("claim_to_human", "(b)")):
        s = r[key]
        if s.get("n"):
            print("    %s p95 / aim = %.2f (%s); two seconds / p95 = %.0fx" % (
                name, s["p95_over_aim"], "within" if s["p95_over_aim"] <= 1.0 else "over", s["original_over_p95"]))
    if r["failed"]:
        print("failed trials: %d (%s)" % (len(r["failed"]), "; ".join(sorted(set(r["failed"])))))
    else:
        print("failed trials: 0")


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--trials", type=int, default=100, help="measured trials (default 100)")
    parser.add_argument("--quick", action="store_true", help="a smoke run: 10 trials, 1 warm-up")
    parser.add_argument("--warmup", type=int, default=2, help="trials run first and not counted (default 2)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the publication phases")
    parser.add_argument("--json", action="store_true", help="one JSON object instead of the text")
    args = parser.parse_args(argv)
    if args.quick:
        args.trials, args.warmup = 10, 1
    if args.trials < 1 or args.warmup < 0:
        parser.error("--trials must be >= 1 and --warmup >= 0")
    log_dir = tempfile.mkdtemp(prefix="hrc_latency_")
    graph = Graph(log_dir)
    trials: List[Dict[str, Any]] = []
    import rospy
    try:
        graph.start()
        rospy.init_node("latency_bench", disable_signals=True)
        bench = Bench(random.Random(args.seed))
        bench.setup()
        for _ in range(args.warmup + args.trials):
            trials.append(bench.trial())
        rospy.signal_shutdown("bench done")
    except (RuntimeError, OSError, rospy.ROSException, rospy.ServiceException) as err:
        print("latency bench: error: %s (log: %s)" % (err, graph.log_path), file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("latency bench: interrupted", file=sys.stderr)
        return 1
    finally:
        graph.stop()
    shutil.rmtree(log_dir, ignore_errors=True)      # kept (and named) only when something went wrong
    result = report(trials, args.warmup, graph.port)
    if args.json:
        print(json.dumps(result, indent=1))
    else:
        print_text(result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
