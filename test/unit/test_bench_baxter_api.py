"""bench/baxter_api.py --quick still runs over ROS and reports its figures (~20 s; speed not tested)."""

import json
import os
import shutil
import subprocess
import sys

import pytest
from conftest import ROOT


def test_the_baxter_api_bench_reports_motion_latency_and_ik_rates():
    if shutil.which("roscore") is None or shutil.which("roslaunch") is None:
        pytest.skip("no roscore/roslaunch here: run with tools/with-env after make build")
    result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "baxter_api.py"), "--quick", "--json"],
                            env=dict(os.environ), capture_output=True, text=True, timeout=240)
    assert result.returncode == 0, result.stderr[-2000:]
    report = json.loads(result.stdout[result.stdout.index("{"):])
    assert report["trials"] == 8 and report["failed"] <= 1
    assert 0 < report["motion_wall"]["median_ms"] < 1000
    for key in ("ik_service", "ik_direct"):
        assert report[key]["calls"] == 10 and report[key]["calls_per_s"] > 0
        assert report[key]["valid"] >= 5                      # the same poses: most are reachable
    assert report["ik_service"]["valid"] == report["ik_direct"]["valid"]
    assert report["rtf_quiet"] > 0
