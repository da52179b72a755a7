"""The benchmarks still run and print their figures (their speed is not tested here)."""

import json
import os
import subprocess
import sys

from conftest import ROOT, SRC


def test_the_engine_bench_runs_and_reports_every_size():
    env = dict(os.environ, PYTHONPATH=SRC)
    result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "engine.py"), "--quick", "--json"],
                            env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert [row["nodes"] for row in report["single"]] == [7, 100, 1000]
    assert all(row["us_per_tick"] > 0 for row in report["single"])
