"""The scenario bench refuses bad arguments in one line (the runs themselves are not started here)."""

import os
import subprocess
import sys

import pytest

from conftest import ROOT

pytest.importorskip("rosbag")


@pytest.mark.parametrize("args, says", [
    (["--runs", "0"], "argument --runs: expected a whole number >= 1, got '0'"),
    (["--runs", "-2"], "argument --runs: expected a whole number >= 1, got '-2'"),
    (["--rtf", "0"], "argument --rtf: expected a number > 0 or max, got '0'"),
])
def test_the_scenario_bench_refuses_a_bad_argument_in_one_line(args, says):
    result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "scenario.py")] + args,
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2 and says in result.stderr and "Traceback" not in result.stderr, result.stderr
    assert result.stdout == ""
