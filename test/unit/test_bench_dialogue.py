"""The dialogue bench still runs and reports its figures (their values are not tested here)."""

import json
import os
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT, SRC


@pytest.mark.skipif(shutil.which("espeak-ng") is None,
                    reason="espeak-ng is not installed (apt-get install espeak-ng)")
def test_the_dialogue_bench_runs_and_reports_recognition_and_latency():
    env = dict(os.environ, PYTHONPATH=SRC)
    result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "dialogue.py"), "--quick", "--json"],
                            env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["quick"] and report["utterances"] == 40
    assert report["right"] + report["unclear"] + report["wrong"] == report["utterances"]
    assert 0 <= report["yes_for_no"] <= report["wrong"] and 0 <= report["rate"] <= 1
    assert set(report["by_noise"]) == {"clean", "noisy"}
    oov = report["out_of_vocabulary"]
    assert oov["yes"] + oov["no"] + oov["unclear"] == oov["utterances"] > 0
    for key in ("latency_ms", "endpoint_ms", "compute_ms"):
        assert report[key]["median"] > 0 and report[key]["p95"] >= report[key]["median"]
    assert report["aim_ms"] == 300
