"""bench/latency.py --quick still runs over ROS and reports its figures (~15 s; speed not tested)."""

import json
import os
import shutil
import subprocess
import sys

import pytest
from conftest import ROOT


def test_the_latency_bench_runs_and_reports_both_measures():
    if shutil.which("roscore") is None or shutil.which("roslaunch") is None:
        pytest.skip("no roscore/roslaunch here: run with tools/with-env after make build")
    result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "latency.py"), "--quick", "--json"],
                            env=dict(os.environ), capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr[-2000:]
    report = json.loads(result.stdout)
    assert report["trials"] == 10 and report["aim_ms"] == 100.0
    for key in ("issue", "issue_stamp", "claim_to_human", "claim_arrival"):
        assert report[key]["n"] >= 8, (key, report)
        assert 0 <= report[key]["median_ms"] <= report[key]["p95_ms"] < 2000
    assert len(report["failed"]) <= 2, report["failed"]
