"""The simulator's benchmark still runs and reports its real-time factors (their speed is not tested)."""

import json
import os
import subprocess
import sys

import pytest

from conftest import ROOT

pytest.importorskip("pybullet")


def test_the_sim_bench_reports_physics_and_camera_rows():
    result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "sim.py"), "--quick", "--json", "--no-peer",
                             "--seconds", "2"], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    rows = json.loads(result.stdout[result.stdout.index("{"):])["rows"]
    assert [row["camera"] for row in rows] == ["off", "320×240 @ 15 Hz"]
    assert all(row["rtf"] > 0 and row["sim_s"] >= 2.0 for row in rows)
    assert rows[0]["frames"] == 0 and rows[1]["frames"] >= 30      # 15 Hz over (at least) 2 s


@pytest.mark.parametrize("seconds", ["-1", "0", "inf"])
def test_the_sim_bench_refuses_a_span_of_sim_time_not_above_0(seconds):
    result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "sim.py"), "--quick", "--no-peer",
                             "--seconds", seconds], capture_output=True, text=True, timeout=60)
    assert result.returncode == 2 and "Traceback" not in result.stderr, result.stderr
    assert "argument --seconds: expected a finite number > 0" in result.stderr
