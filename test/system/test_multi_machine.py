"""The fake-arm paper run over three computers: network namespaces joined by veth links through a
bridge on the robot PC (README "More than one machine"). Robot PC: the master, robot_tree and the
arm; vision PC: human_tree and the stand-in for the camera and intention (human_script); speech PC:
the dialogue. Each PC runs its own roslaunch with ROS_MASTER_URI and ROS_IP. Mid-run, while the
robot's first question is open, the vision PC's link is cut for 3 s and restored: the run
must still finish correctly (test/ros/fault_check.py). Skipped, saying why, where network
namespaces are not allowed (not root, no `ip`, a container that forbids them)."""

import os
import shutil
import signal
import subprocess
import time
from pathlib import Path
from typing import Dict, List

import pytest

ROOT = Path(__file__).resolve().parents[2]
WITH_ENV = str(ROOT / "tools" / "with-env")
LAUNCHES = ROOT / "test" / "multi_machine"
SUFFIX = "%d" % (os.getpid() % 100000)
NS = {pc: "hrc_%s_%s" % (pc, SUFFIX) for pc in ("robot", "vision", "speech")}
SUBNET = "10.%d.%d" % (100 + os.getpid() % 100, (os.getpid() // 100) % 250)
IP = {"robot": SUBNET + ".1", "vision": SUBNET + ".2", "speech": SUBNET + ".3"}
LINK = {"vision": "vis%s" % SUFFIX, "speech": "spk%s" % SUFFIX}   # their ends on the robot PC's bridge


def ip(*args: str) -> None:
    subprocess.run(["ip"] + list(args), check=True, capture_output=True, text=True)


def make_network() -> None:
    """Three namespaces; the robot PC's bridge joins the other two PCs' veth links."""
    for pc, ns in NS.items():
        ip("netns", "add", ns)
        ip("-n", ns, "link", "set", "lo", "up")
    robot = NS["robot"]
    ip("-n", robot, "link", "add", "br0", "type", "bridge")
    ip("-n", robot, "addr", "add", IP["robot"] + "/24", "dev", "br0")
    ip("-n", robot, "link", "set", "br0", "up")
    for pc in ("vision", "speech"):
        ip("link", "add", LINK[pc], "netns", robot, "type", "veth", "peer", "name", "eth0", "netns", NS[pc])
        ip("-n", robot, "link", "set", LINK[pc], "master", "br0")
        ip("-n", robot, "link", "set", LINK[pc], "up")
        ip("-n", NS[pc], "addr", "add", IP[pc] + "/24", "dev", "eth0")
        ip("-n", NS[pc], "link", "set", "eth0", "up")


def remove_network() -> None:
    for ns in NS.values():
        subprocess.run(["ip", "netns", "del", ns], capture_output=True)


def namespaces_allowed() -> str:
    """'' when this machine lets the test make its namespaces, else why not."""
    if os.geteuid() != 0:
        return "network namespaces need root (CI runs as root)"
    if shutil.which("ip") is None:
        return "no `ip` command (iproute2)"
    probe = "hrc_probe_%s" % SUFFIX
    made = subprocess.run(["ip", "netns", "add", probe], capture_output=True, text=True)
    if made.returncode != 0:
        return "network namespaces are not allowed here: %s" % made.stderr.strip()
    subprocess.run(["ip", "netns", "del", probe], capture_output=True)
    return ""


class Lab:
    """Processes started in the PCs' namespaces; all stopped (their process groups) at the end."""

    def __init__(self, logs: Path) -> None:
        self.logs = logs
        self.procs: List[subprocess.Popen] = []
        self.master = "http://%s:11311" % IP["robot"]

    def run(self, pc: str, name: str, *command: str) -> subprocess.Popen:
        env: Dict[str, str] = dict(os.environ, ROS_MASTER_URI=self.master, ROS_IP=IP[pc], ROS_HOME=str(self.logs))
        env.pop("ROS_HOSTNAME", None)
        out = open(self.logs / ("%s-%s.log" % (pc, name)), "w")
        proc = subprocess.Popen(["ip", "netns", "exec", NS[pc], WITH_ENV] + list(command), env=env,
                                stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
        self.procs.append(proc)
        return proc

    def wait_for_param(self, name: str, timeout: float) -> None:
        deadline = time.monotonic() + timeout
        env = dict(os.environ, ROS_MASTER_URI=self.master, ROS_IP=IP["robot"])
        while time.monotonic() < deadline:
            got = subprocess.run(["ip", "netns", "exec", NS["robot"], WITH_ENV, "rosparam", "get", name], env=env,
                                 capture_output=True)
            if got.returncode == 0:
                return
            time.sleep(0.5)
        raise AssertionError("the robot PC never set %s (see %s)" % (name, self.logs))

    def stop(self) -> None:
        for proc in reversed(self.procs):
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGINT)
        deadline = time.monotonic() + 15.0
        for proc in reversed(self.procs):
            try:
                proc.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()


@pytest.fixture
def lab(tmp_path):
    why = namespaces_allowed()
    if why:
        pytest.skip("multi-machine test skipped: " + why)
    make_network()
    lab = Lab(tmp_path)
    try:
        yield lab
    finally:
        lab.stop()
        remove_network()


def test_the_paper_run_over_three_machines_survives_the_vision_pcs_link_cut(lab):
    lab.run("robot", "roscore", "roscore", "-p", "11311")
    time.sleep(2.0)
    lab.run("robot", "launch", "roslaunch", "--wait", str(LAUNCHES / "robot_pc.launch"))
    lab.wait_for_param("/hrc/senders/resolution", 60.0)
    lab.run("speech", "launch", "roslaunch", "--wait", str(LAUNCHES / "speech_pc.launch"))
    check = lab.run("robot", "check", "rostest", "--reuse-master", "--text", str(LAUNCHES / "check.test"),
                    "link:=" + LINK["vision"])
    time.sleep(5.0)                               # the checker listens before the person starts
    lab.run("vision", "launch", "roslaunch", "--wait", str(LAUNCHES / "vision_pc.launch"))
    status = check.wait(timeout=240)
    log = (lab.logs / "robot-check.log").read_text()
    assert status == 0 and "RESULT: SUCCESS" in log, "the run over three machines failed:\n" + log[-4000:]
