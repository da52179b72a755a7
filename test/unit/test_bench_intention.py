"""The intention bench still runs and reports its figures (their values are not tested here)."""

import json
import os
import subprocess
import sys

from conftest import ROOT, SRC


def test_the_intention_bench_runs_and_reports_speed_and_accuracy():
    env = dict(os.environ, PYTHONPATH=SRC)
    result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "intention.py"), "--quick", "--json"],
                            env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    hand = report["hand"]
    assert (hand["width"], hand["height"]) == (640, 480)
    assert hand["fps_16UC1"] > 0 and hand["fps_32FC1"] > 0 and hand["detected"] == "8/8"
    rows = report["intention"]
    assert {(r["rule"], r["layout"], r["noise_mm"], r["rate_hz"]) for r in rows} == {
        (rule, layout, noise, rate) for rule in ("paper", "reach", "bayes") for layout in ("tea_table", "tight")
        for noise in (5.0, 10.0) for rate in (15.0, 30.0)}
    for row in rows:
        assert abs(row["right"] + row["wrong"] + row["none"] - 1) < 1e-9
        assert list(row["by_share"]) == ["%.1f" % (k / 10) for k in range(1, 11)]
        assert set(row["leader_right"]) == {"0.33", "0.50"} and all(0 <= v <= 1 for v in row["leader_right"].values())
        assert row["by_share"]["1.0"] <= row["right"] and set(row["geometry"]) == {
            "apart", "target in front", "target behind"}
