"""A lab's own workspace: the package cloned into a fresh catkin workspace, `catkin_make` and
`catkin_make install`, then, from the install space only: every module of src/ imports, every
installed script's entry point imports and is callable, the data files are there, and make demo's
launch runs the paper's run to its end. (setup.py once listed only hrc_tree and hrc_tree.ros: an install
space lacked hrc_tree.sim and `rosrun hrc_tree baxter_sim` failed there.)"""

import ast
import json
import os
import shutil
import socket
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PYTHON = sys.executable          # the environment's python (build/venv): it has the PyPI packages

if shutil.which("catkin_make") is None:
    pytest.skip("install-space test skipped: catkin_make is not on PATH (run it through tools/with-env)",
                allow_module_level=True)


def modules() -> list:
    """Every module of src/hrc_tree, dotted."""
    src = ROOT / "src"
    return sorted(".".join(p.relative_to(src).with_suffix("").parts) for p in (src / "hrc_tree").rglob("*.py")
                  if p.name != "__init__.py" and p.name != "__main__.py")


def entry_points(script: Path) -> list:
    """The `from X import main` modules of an installed script."""
    tree = ast.parse(script.read_text())
    return [node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)
            and node.module and node.module.startswith("hrc_tree") and any(a.name == "main" for a in node.names)]


@pytest.fixture(scope="module")
def install(tmp_path_factory) -> Path:
    ws = tmp_path_factory.mktemp("lab_ws")
    pkg = ws / "src" / "hrc_tree"
    files = subprocess.run(["git", "-C", str(ROOT), "ls-files", "--cached", "--others", "--exclude-standard"],
                           check=True, capture_output=True, text=True).stdout.split()
    for name in files:                            # a clone: the repository's files, no build/;
        if (ROOT / name).is_file():               # its own baxter_core_msgs beside it (tools/build.sh)
            target = ws / "src" / name if name.startswith("baxter_core_msgs/") else pkg / name
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, target)
    env = {k: v for k, v in os.environ.items() if k not in ("ROS_PACKAGE_PATH", "CMAKE_PREFIX_PATH",
                                                            "PYTHONPATH", "LD_LIBRARY_PATH", "PKG_CONFIG_PATH")}
    env["CMAKE_PREFIX_PATH"] = "/opt/ros/noetic" if Path("/opt/ros/noetic").is_dir() else ""
    for args in ([], ["install"]):
        made = subprocess.run(["catkin_make", "-C", str(ws), "-DPYTHON_EXECUTABLE=" + PYTHON] + args, env=env,
                              capture_output=True, text=True)
        assert made.returncode == 0, "catkin_make %s failed:\n%s" % (" ".join(args), (made.stdout + made.stderr)[-3000:])
    return ws / "install"


def in_install(install: Path, command: str) -> subprocess.CompletedProcess:
    """A bash command with only the install space's setup sourced (and ROS's, where it lives apart)."""
    ros = "source /opt/ros/noetic/setup.bash; " if Path("/opt/ros/noetic/setup.bash").exists() else ""
    env = {k: v for k, v in os.environ.items() if not k.startswith("ROS") and k not in (
        "CMAKE_PREFIX_PATH", "PYTHONPATH", "LD_LIBRARY_PATH", "HRC_TREE_ROOT")}
    return subprocess.run(["bash", "-c", "%ssource %s/setup.bash && cd / && %s" % (ros, install, command)],
                          env=env, capture_output=True, text=True)


def test_every_module_imports_from_the_install_space(install):
    code = "import importlib, hrc_tree; [importlib.import_module(m) for m in %r]; print(hrc_tree.__file__)" % modules()
    run = in_install(install, "%s -c %s" % (PYTHON, _quote(code)))
    assert run.returncode == 0, run.stderr[-3000:]
    assert str(install) in run.stdout, "hrc_tree came from %s, not the install space" % run.stdout.strip()


def test_every_script_is_installed_and_its_entry_point_imports(install):
    scripts = sorted(p.name for p in (ROOT / "scripts").iterdir() if p.is_file())
    installed = install / "lib" / "hrc_tree"
    for name in scripts:
        script = installed / name
        assert script.is_file() and os.access(script, os.X_OK), "%s is not installed in %s" % (name, installed)
        targets = entry_points(ROOT / "scripts" / name)
        assert targets, "scripts/%s names no hrc_tree module with a main" % name
        code = "import importlib; assert all(callable(importlib.import_module(m).main) for m in %r)" % targets
        run = in_install(install, "%s -c %s" % (PYTHON, _quote(code)))
        assert run.returncode == 0, "scripts/%s: %s" % (name, run.stderr[-2000:])


def test_the_data_files_and_launch_files_are_found_in_the_install_space(install):
    run = in_install(install, "rospack find hrc_tree && %s -c %s && roslaunch --files hrc_tree tea_table_sim.launch"
                     % (PYTHON, _quote("from hrc_tree.files import config_file, share_file; "
                                       "print(config_file('tea_table.yaml')); print(share_file('urdf', 'baxter.urdf'))")))
    assert run.returncode == 0, run.stderr[-3000:]
    lines = run.stdout.split()
    share = str(install / "share" / "hrc_tree")
    assert lines[0] == share
    assert lines[1] == share + "/config/tea_table.yaml" and lines[2] == share + "/urdf/baxter.urdf"
    assert share + "/launch/baxter_sim.launch" in lines


def test_the_install_space_runs_the_demo(install, tmp_path):
    """make demo's launch, from the install space alone, on a master of its own: the task is done."""
    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        port = probe.getsockname()[1]
    out = tmp_path / "demo"
    run = in_install(install, "ROS_MASTER_URI=http://localhost:%d ROS_HOME=%s timeout 240 roslaunch -p %d "
                     "--skip-log-check hrc_tree tea_table_sim.launch report:=true output:=log out:=%s"
                     % (port, tmp_path, port, out))
    summary = out / "summary.json"
    assert summary.is_file(), "no summary: %s" % (run.stdout + run.stderr)[-3000:]
    assert json.loads(summary.read_text())["completed"], summary.read_text()


def _quote(text: str) -> str:
    return "'" + text.replace("'", "'\"'\"'") + "'"
