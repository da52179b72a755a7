"""The intention bench still runs and reports its figures (their values are not tested here), and
its oracle is the Bayes posterior it claims to be on a case small enough to check by hand."""

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, SRC

sys.path.insert(0, os.path.join(ROOT, "bench"))
import oracle  # noqa: E402
import persons  # noqa: E402


def test_the_intention_bench_runs_and_reports_speed_and_the_rules_beside_the_oracles(tmp_path):
    env = dict(os.environ, PYTHONPATH=SRC)
    saved = tmp_path / "run.json"
    result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "intention.py"), "--quick", "--json",
                             "--wide-oracle"], env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    hand = report["hand"]
    assert (hand["width"], hand["height"]) == (640, 480)
    assert hand["fps_16UC1"] > 0 and hand["fps_32FC1"] > 0 and hand["detected"] == "8/8"
    rows = report["intention"]
    assert {(r["model"], r["layout"], r["rate_hz"]) for r in rows} == {
        (model, layout, rate) for model in ("reach", "lognormal", "via", "hesitant", "reaim")
        for layout in ("tea_table", "row", "cluster") for rate in (15.0, 30.0)}
    for row in rows:
        assert row["reaches"] == 2 and set(row["rules"]) == {"bayes", "reach", "paper"}
        assert ("oracle_wide" in row) == (row["model"] == "reach")      # the wide-prior bound of (a)
        oracles = [row[k] for k in ("oracle", "oracle_person", "oracle_wide") if k in row]
        for who in oracles + list(row["rules"].values()):
            shares = who.get("map") or who["lead"]
            assert len(shares) == 10 and all(0 <= v <= 1 for v in shares)
        for rule in row["rules"].values():
            assert all(0 <= v <= 1 for v in rule["started"]) and rule["started"] == sorted(rule["started"])
            assert 0 <= rule["wrong"] <= 1 and set(rule["by_reach"]) == {"0", "1"}
    saved.write_text(result.stdout)
    text = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "intention.py"), "--report", str(saved)],
                          env=env, capture_output=True, text=True, timeout=60)
    assert text.returncode == 0, text.stderr
    assert "targets at half of the reach" in text.stdout and "(e) re-aims" in text.stdout
    assert "the wide-prior oracle of (a)" in text.stdout


def test_the_oracle_is_the_exact_posterior_of_a_model_with_one_linear_parameter():
    """Model (b) with one duration (a quadrature of one point) and a Gaussian stop, curve and bump:
    the oracle's evidence equals the Gaussian marginal likelihood computed densely."""
    model = persons.MODELS["lognormal"]
    person = dict(persons.draw_traits(np.random.default_rng(2)), sigma=0.3, duration_sd=1e-9)
    draws = {"T": np.zeros(1)}
    start = np.array([0.5, 0.1, 0.1])
    objects = np.array([[0.0, -0.1, 0.0], [0.05, 0.2, 0.0]])
    times = np.arange(0.0, 0.6, 1 / 15)
    rng = np.random.default_rng(3)
    y = rng.normal(0.0, 0.01, (times.size, 2)) + start[:2]
    terms = model.terms(person, draws, start, objects, [0, 1], 0, times)
    got = oracle.log_evidence(terms, y, 0.01, [times.size])[0]
    mu, phi = terms.mu[0].reshape(-1), terms.phi[0].reshape(-1, terms.phi.shape[-1])
    cov = 1e-4 * np.eye(mu.size) + phi @ np.diag(terms.sd[0] ** 2) @ phi.T
    r = y.reshape(-1) - mu - phi @ terms.mean[0]
    _, logdet = np.linalg.slogdet(cov)
    want = -0.5 * (r @ np.linalg.solve(cov, r) + logdet + mu.size * math.log(2 * math.pi))
    assert got == pytest.approx(want, rel=1e-9, abs=1e-6)
