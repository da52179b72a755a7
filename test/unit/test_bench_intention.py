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
import intention  # noqa: E402
import oracle  # noqa: E402
import persons  # noqa: E402
from hrc_tree.intention import IntentionConfig  # noqa: E402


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
        assert ("oracle_wide" in row) == (row["model"] != "reaim")      # the wide-prior bound of (a)-(d)
        assert ("oracle_wide_sides" in row) == (row["model"] == "via")   # and of (c), not knowing the side
        assert ("oracle_wide_pauses" in row) == (row["model"] == "hesitant")   # (d), not knowing the pause
        assert ("oracle_wide_returns" in row) == ("oracle_wide" in row)      # and facing the returns to rest
        assert ("oracle_wide_pauses_returns" in row) == ("oracle_wide_pauses" in row)
        oracles = [row[k] for k in ("oracle", "oracle_person", "oracle_wide", "oracle_wide_sides",
                                    "oracle_wide_pauses", "oracle_wide_returns", "oracle_wide_pauses_returns")
                   if k in row]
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
    assert "the wide-prior oracle of (a), (b), (c), (d)" in text.stdout
    lines = text.stdout.splitlines()
    wide_table = lines[next(i for i, x in enumerate(lines) if x.startswith("the wide-prior oracle of")):]
    for label in ("(a) hrc_tree.reach", "(b) lognormal", "(c) via point", "(c) either side", "(d) hesitation",
                  "  facing returns"):
        assert any(x.startswith(label) and "wide/model" not in x for x in wide_table), label
    at = next(i for i, x in enumerate(lines) if x.startswith("learning (rule bayes)"))
    assert [x.strip() for x in lines[at + 1].split("|")[1:]] == ["reach 1", "reach 2"]
    learning = lines[at + 3:at + 15]        # (a)-(d) × 3 layouts: rule / model / person / wide oracle
    for line in learning:
        for cell in line.split("|")[1:]:
            shares = [float(x) for x in cell.split("/")]
            assert len(shares) == 4 and all(0 <= x <= 100 for x in shares), line
    models = {x[:21].strip() for x in learning}
    assert models == {"(a) hrc_tree.reach", "(b) lognormal profile", "(c) via point", "(d) hesitation"}
    for line in learning:                   # each cell's columns in their order: the rule's, then the oracles'
        model = next(m for m in persons.MODELS.values() if m.label == line[:21].strip()).name
        layout = line[21:32].strip()
        chosen = [r for r in rows if r["model"] == model and r["layout"] == layout]
        for g, cell in enumerate(line.split("|")[1:]):
            expected = [np.mean([r["rules"]["bayes"]["by_reach"][str(g)]["started"] for r in chosen])]
            expected += [np.mean([r[key]["by_reach_decided"][str(g)] for r in chosen])
                         for key in ("oracle", "oracle_person", "oracle_wide")]
            assert [float(x) for x in cell.split("/")] == pytest.approx([100 * e for e in expected], abs=0.5), line


def test_the_learning_table_pools_the_rates_and_groups_the_reach_numbers():
    """by_reach: reach 1, reach 2, reaches 3-4 and 5-8 apart; the rows of other models or layouts left
    out; a row that did not measure a share (an oracle not run) adds nothing."""
    def row(model, layout, reaches, shares):
        return {"model": model, "layout": layout, "reaches": reaches, "shares": shares}
    rows = [row("lognormal", "row", 32, {str(k): 0.1 * k for k in range(8)}),    # 4 reaches per number
            row("lognormal", "row", 16, {str(k): 0.2 for k in range(8)}),        # 2: weighs half as much
            row("lognormal", "cluster", 32, {str(k): 1.0 for k in range(8)}),
            row("lognormal", "row", 32, {})]
    got = intention.by_reach(rows, "lognormal", "row", lambda r: r["shares"])
    assert got == pytest.approx({0: (0.0 * 4 + 0.2 * 2) / 6, 1: (0.1 * 4 + 0.2 * 2) / 6,
                                 2: ((0.2 + 0.3) * 4 + 0.2 * 2 * 2) / 12,
                                 3: ((0.4 + 0.5 + 0.6 + 0.7) * 4 + 0.2 * 2 * 4) / 24})
    assert [intention._reach_group(g) for g in range(4)] == ["reach 1", "reach 2", "reaches 3-4", "reaches 5-8"]
    assert intention.by_reach(rows, "via", "row", lambda r: r["shares"]) == {}


def test_a_reach_that_begins_where_a_carry_ended_is_marked_and_the_others_begin_at_a_rest():
    """build_session marks the reaches that could have been returns: those that begin where the hand
    let go of the last target (the segment before is a hold there); the others follow a rest."""
    rng = np.random.default_rng(5)
    model = persons.MODELS["lognormal"]
    objects = np.array([[0.0, -0.2, 0.0], [0.2, 0.0, 0.0], [0.0, 0.2, 0.0], [-0.1, 0.0, 0.0]])
    goals = objects + np.array([0.0, 0.3, 0.0])
    marked = []
    for _ in range(12):
        session = persons.build_session(rng, model, model.draw_person(rng), objects, goals, 4)
        for before, seg in zip(session.segments, session.segments[1:]):
            if seg.reach is None:
                continue
            held = before.at(np.array([0.0, before.seconds * 0.5]))
            marked.append(seg.after_carry)
            assert np.allclose(held[0], held[1]) == seg.after_carry      # a hold is still; a rest fidgets
            assert np.allclose(held[1], seg.reach.start) or not seg.after_carry
    assert 10 < sum(marked) < 26 and len(marked) == 48      # 36 reaches after a carry, half without a return


def test_the_oracle_facing_returns_tells_a_return_from_a_reach_and_its_terms_are_exact():
    """A return from a goal to a rest place takes the posterior from every object by its end; a
    reach from the same place to an object keeps it. One cell and one duration of the return's
    terms give the dense Gaussian marginal likelihood; the cells' mixture has the box's mean and
    spread."""
    start = np.array([0.0, -0.35, 0.05])
    objects = np.array([[-0.15, -0.2, 0.0], [0.2, -0.1, 0.0], [-0.15, 0.2, 0.0]])
    times = np.arange(0.0, 0.8, 1 / 30)
    rng = np.random.default_rng(6)
    rest = np.array([0.55, 0.1])
    back = start[:2] + persons.min_jerk(times / 0.8)[:, None] * (rest - start[:2])
    model = persons.MODELS["lognormal"]
    crowd = persons.stack([model.draw_person(rng, persons.wide_traits) for _ in range(256)])
    parts = [(model, crowd, model.draws(256, rng), 0.0)]
    counts = [6, 12, 18, 24]
    null = (persons.return_terms(start, times), persons.RETURN_SHARE)
    for path, is_return in ((back, True),
                            (model.draw(rng, model.draw_person(rng), start, objects, 1).plane(times), False)):
        y = path + rng.normal(0.0, 0.01, path.shape)
        post = oracle.posterior(parts, start, objects, [0, 1, 2], times, y, counts, 0.01, null)
        assert np.all(post.sum(axis=1) <= 1.0 + 1e-12)
        if is_return:
            assert post[-1].sum() < 0.01
        else:
            assert post[-1, 1] > 0.99 and post[-1].sum() > 0.99
        unlikely = (null[0], 1e-300)
        assert np.allclose(oracle.posterior(parts, start, objects, [0, 1, 2], times, y, counts, 0.01, unlikely),
                           oracle.posterior(parts, start, objects, [0, 1, 2], times, y, counts, 0.01))
    one = persons.return_terms(start, times, cells=1, durations=1)
    y = back + rng.normal(0.0, 0.01, back.shape)
    got = oracle.log_evidence(one, y, 0.01, [times.size])[0]
    assert got == pytest.approx(_dense_log_evidence(one, y, 0.01), rel=1e-9, abs=1e-6)
    box = persons.return_terms(start, times)
    (x0, x1), (y0, y1) = persons.REST_BOX[0], persons.REST_BOX[1]
    assert box.mean.mean(axis=0) == pytest.approx([(x0 + x1) / 2, (y0 + y1) / 2])
    spread = box.mean.var(axis=0) + (box.sd ** 2).mean(axis=0)
    assert spread == pytest.approx([(x1 - x0) ** 2 / 12, (y1 - y0) ** 2 / 12])


def test_the_oracle_facing_no_object_yields_to_a_movement_for_none_and_its_terms_are_exact():
    """A movement that ends where no object is (past one, on its way) takes the posterior from every
    object once it slows there; a reach that stops 8 cm from its object keeps most of it, and holds
    less of it on the way than the oracle told it is a reach (the price of facing no object), the
    more so the larger the null's share. One profile and one
    duration give the dense Gaussian marginal likelihood; the profiles are minimum-jerk and
    lognormal, all of them ending at the place by the end of DURATION_RANGE."""
    start = np.array([0.0, -0.35, 0.05])
    objects = np.array([[-0.15, -0.2, 0.0], [0.2, -0.1, 0.0], [-0.15, 0.2, 0.0]])
    times = np.arange(0.0, 1.2, 1 / 30)
    rng = np.random.default_rng(8)
    model = persons.MODELS["lognormal"]
    crowd = persons.stack([model.draw_person(rng, persons.wide_traits) for _ in range(256)])
    parts = [(model, crowd, model.draws(256, rng), 0.0)]
    counts = [9, 18, 27, 36]
    nowhere = np.array([0.35, -0.05])                     # 20 cm from the nearest object
    aside = start[:2] + persons.min_jerk(times / 1.0)[:, None] * (nowhere - start[:2])
    reach = model.draw(rng, model.draw_person(rng), start, objects, 1).plane(times)
    for path, is_reach in ((aside, False), (reach, True)):
        y = path + rng.normal(0.0, 0.01, path.shape)
        nulls = [None] + [(persons.null_terms(start, times, 0.4), share) for share in (0.03, 0.3)]
        told, low, high = oracle.posteriors(parts, start, objects, [0, 1, 2], times, y, counts, 0.01, nulls)
        assert np.all(high.sum(axis=1) <= low.sum(axis=1) + 1e-12) and np.all(low.sum(axis=1) <= 1.0 + 1e-12)
        if is_reach:
            assert told[-1, 1] > 0.99 and high[-1, 1] > 0.85 and high[1, 1] < low[1, 1] < told[1, 1]
        else:
            assert told[-1].sum() == pytest.approx(1.0) and high[-1].sum() < 0.01
    one = persons.null_terms(start, times, 0.4, durations=1, sigmas=())
    y = aside + rng.normal(0.0, 0.01, aside.shape)
    got = oracle.log_evidence(one, y, 0.01, [times.size])[0]
    assert got == pytest.approx(_dense_log_evidence(one, y, 0.01), rel=1e-9, abs=1e-6)
    terms = persons.null_terms(start, np.array([0.0, persons.DURATION_RANGE[1]]), 0.4)
    assert terms.mu.shape[0] == 8 * (1 + len(persons.NULL_SIGMAS)) and np.allclose(terms.phi[:, -1], np.eye(2))
    assert np.allclose(terms.mean, start[:2]) and np.allclose(terms.sd, 0.4)


def test_a_via_point_of_the_other_side_passes_the_obstacle_on_its_other_side_or_bows_the_other_way():
    """Model (c)'s side: +1 (the persons drawn, who have none) round an object on the side of the
    straight way, −1 (in the side-agnostic oracle's crowd) round its other side, at the same
    clearance; with nothing in the way the bow flips."""
    model = persons.MODELS["via"]
    person = model.draw_person(np.random.default_rng(4))
    assert "side" not in person
    start = np.array([0.6, 0.0, 0.1])
    objects = np.array([[0.0, 0.0, 0.0], [0.3, 0.03, 0.0], [0.3, 0.5, 0.0]])   # object 1 in the way to 0
    crowd = dict(persons.stack([person, person]), side=np.array([1.0, -1.0]))
    own, _ = model.via_point(person, start, objects, 0)
    both, _ = model.via_point(crowd, start, objects, 0)
    assert both[0] == pytest.approx(own[0])
    lateral = both[:, 1] - objects[1, 1]                      # the way runs along x: across is y
    assert lateral[0] < 0 < lateral[1] and abs(lateral) == pytest.approx([person["clearance"]] * 2)
    bow = model.via_point(crowd, start, objects, 2)[0] - model.via_point(dict(person, side=0.0), start, objects, 2)[0]
    assert bow[0] == pytest.approx(-bow[1]) and np.linalg.norm(bow[0]) == pytest.approx(0.5 * person["clearance"])
    sides = persons.either_side(persons.stack([person] * 400), np.random.default_rng(1))["side"]
    assert set(sides) == {-1.0, 1.0} and 150 < np.sum(sides > 0) < 250


def test_wide_traits_span_the_issues_ranges_and_contain_every_measured_persons():
    """The wide-prior crowd's generic traits cover the issue's ranges for a person never measured,
    and so every person the bench draws (draw_traits); they take the same draws in the same order,
    so a model's own shape parameters that follow are drawn alike."""
    wide = [persons.wide_traits(np.random.default_rng(k)) for k in range(3000)]
    narrow = [persons.draw_traits(np.random.default_rng(k)) for k in range(3000)]
    for key, low, high in (("duration", 0.6, 2.0), ("curve", -0.08, 0.08), ("across", -0.08, 0.08)):
        values = [p[key] for p in wide]
        assert low <= min(values) < low + 0.02 and high - 0.02 < max(values) <= high, key
        inner = [p[key] for p in narrow]
        assert low < min(inner) and max(inner) < high, key
    assert all(math.hypot(p["along"], p["across"]) <= 0.08 + 1e-12 and p["along"] <= 0 for p in wide)
    for model in persons.MODELS.values():
        one, two = np.random.default_rng(5), np.random.default_rng(5)
        plain, broad = model.draw_person(one), model.draw_person(two, persons.wide_traits)
        assert set(plain) == set(broad) and one.random() == two.random(), model.name
        shape = set(plain) - set(persons.draw_traits(np.random.default_rng(0)))
        assert all(plain[k] == broad[k] for k in shape), model.name       # the model's own parameters alike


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
    assert got == pytest.approx(_dense_log_evidence(terms, y, 0.01), rel=1e-9, abs=1e-6)


def _dense_log_evidence(terms, y, sigma):
    """log p(y) of the first quadrature point of `terms` with beta integrated out, computed densely:
    y ~ N(mu + Phi·mean, sigma²·I + Phi·diag(sd²)·Phiᵀ), by numpy's slogdet and solve."""
    mu, phi = terms.mu[0].reshape(-1), terms.phi[0].reshape(-1, terms.phi.shape[-1])
    cov = sigma ** 2 * np.eye(mu.size) + phi @ np.diag(terms.sd[0] ** 2) @ phi.T
    r = y.reshape(-1) - mu - phi @ terms.mean[0]
    _, logdet = np.linalg.slogdet(cov)
    return -0.5 * (r @ np.linalg.solve(cov, r) + logdet + mu.size * math.log(2 * math.pi))


def test_a_run_of_some_models_and_layouts_draws_the_same_persons_on_their_rows_as_a_wider_run():
    def rows(models, layouts):
        found = intention.intention_bench(IntentionConfig(), models, layouts, [15.0], ["bayes"], 1, 1, 3, 1, 1 / 64)
        return {(r["model"], r["layout"]): {k: v for k, v in r.items() if k != "seconds"} for r in found}

    wide = rows(["reach", "lognormal"], ["tea_table", "row"])
    alone = rows(["lognormal"], ["row"])
    assert alone[("lognormal", "row")] == wide[("lognormal", "row")]
    assert wide[("lognormal", "row")] != wide[("reach", "row")]


def test_a_run_without_the_oracles_gives_the_rules_the_same_figures_and_the_oracles_none():
    def row(oracles):
        found = intention.intention_bench(IntentionConfig(), ["hesitant"], ["cluster"], [15.0], ["bayes"], 1, 1, 3, 1,
                                          1 / 64, oracles=oracles)
        return found[0]

    full, alone = row(True), row(False)
    assert alone["rules"] == full["rules"] and alone["reaches"] == full["reaches"]
    assert any(full["oracle"]["map"]) and not any(alone["oracle"]["map"])


def test_an_oracle_of_several_models_weighs_each_models_evidence_by_its_share():
    """Two copies of one model at half a share each are that model; a mixture of two models lies
    between them; a share of nearly all is nearly that model."""
    start = np.array([0.5, 0.1, 0.0])
    objects = np.array([[0.0, -0.15, 0.0], [0.05, 0.15, 0.0], [0.1, 0.0, 0.0]])
    times = np.arange(0.0, 0.8, 1 / 15)
    rng = np.random.default_rng(4)
    parts = {}
    for name in ("hesitant", "lognormal"):
        model = persons.MODELS[name]
        crowd = persons.stack([model.draw_person(rng, persons.wide_traits) for _ in range(64)])
        parts[name] = (model, crowd, model.draws(64, rng))
    truth = persons.MODELS["hesitant"].path(persons.stack([persons.MODELS["hesitant"].draw_person(rng)]),
                                            {"T": np.zeros(1), "at": np.zeros(1), "pause": np.zeros(1),
                                             "first": np.zeros(1)}, start, objects, 0, -1, times)[0]
    y = truth.reshape(times.size, 2) + rng.normal(0.0, 0.01, (times.size, 2))
    counts = [5, 8, 12]

    def post(*weighted):
        return oracle.posterior([parts[name] + (math.log(w),) for name, w in weighted], start, objects, [0, 1, 2],
                                times, y, counts, 0.01)

    one, other = post(("hesitant", 1.0)), post(("lognormal", 1.0))
    assert np.allclose(post(("hesitant", 0.5), ("hesitant", 0.5)), one)
    both = post(("hesitant", 0.5), ("lognormal", 0.5))
    assert np.all((both >= np.minimum(one, other) - 1e-9) & (both <= np.maximum(one, other) + 1e-9))
    assert np.allclose(post(("hesitant", 1 - 1e-12), ("lognormal", 1e-12)), one, atol=1e-6)


def _bench_error(args):
    """Run bench/intention.py with `args`; its exit status and stderr."""
    result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "intention.py")] + args,
                            env=dict(os.environ, PYTHONPATH=SRC), capture_output=True, text=True, timeout=60)
    return result.returncode, result.stderr


@pytest.mark.parametrize("args, says", [
    (["--rates", "abc"], "argument --rates: expected a finite number > 0, got 'abc'"),
    (["--rates", "15,0"], "argument --rates: expected a finite number > 0, got '0'"),
    (["--rates", ","], "argument --rates: expected comma-separated numbers > 0"),
    (["--jobs", "-3"], "argument --jobs: expected a whole number >= 1, got '-3'"),
    (["--persons", "-1"], "argument --persons: expected a whole number >= 1, got '-1'"),
    (["--sessions", "0"], "argument --sessions: expected a whole number >= 1"),
    (["--population", "-1"], "argument --population: expected a finite number > 0"),
    (["--quadrature", "nan"], "argument --quadrature: expected a finite number > 0"),
    (["--models", ","], "--models, --layouts and --rules need one name each at least"),
])
def test_the_intention_bench_refuses_a_bad_argument_in_one_line(args, says):
    status, stderr = _bench_error(args)
    assert status == 2 and says in stderr and "Traceback" not in stderr, stderr


def test_the_intention_bench_refuses_a_missing_config_or_report_in_one_line(tmp_path):
    empty, other = tmp_path / "empty.json", tmp_path / "other.json"
    empty.write_text("")
    other.write_text("{}")
    for args, says in ((["--config", str(tmp_path / "no.yaml")], "no.yaml: cannot read the file"),
                       (["--report", str(tmp_path / "no.json")], "no.json: cannot read the file"),
                       (["--report", str(empty)], "empty.json: not JSON"),
                       (["--report", str(other)], "other.json: not a report saved with --json")):
        status, stderr = _bench_error(args)
        assert status == 2 and "Traceback" not in stderr, stderr
        assert stderr.startswith("bench/intention.py: error: ") and says in stderr and stderr.count("\n") == 1, stderr
