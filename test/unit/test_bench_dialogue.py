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
def test_the_dialogue_bench_runs_and_reports_recognition_held_out_rows_and_latency():
    env = dict(os.environ, PYTHONPATH=SRC)
    result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "dialogue.py"), "--quick", "--json"],
                            env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["quick"] and report["utterances"] == 6 and report["seed"] == 1
    assert sum(t["utterances"] for t in report["by_family"].values()) == report["utterances"]
    assert report["right"] + report["unclear"] + report["wrong"] == report["utterances"]
    assert 0 <= report["yes_for_no"] <= report["wrong"] and 0 <= report["rate"] <= 1
    assert set(report["by_condition"]) == {"clean", "babble 10 dB"}
    assert sum(t["utterances"] for t in report["by_split"].values()) == report["utterances"]
    assert sum(t["utterances"] for t in report["by_voice"].values()) == report["utterances"]
    assert sum(t["utterances"] for t in report["by_phrasing"].values()) == report["utterances"]
    polarity = report["by_polarity"]                # a wrong answer is heard as the other polarity
    assert set(polarity) <= {"yes", "no"} and sum(t["utterances"] for t in polarity.values()) == report["utterances"]
    assert sum(t["yes_for_no"] for t in polarity.values()) == report["yes_for_no"]
    off = report["off_question"]
    assert 0 <= off["yes"] <= off["taken"] <= off["utterances"] == 2
    checks = report["checks"]                       # why answers and off-question speech came out unclear
    assert set(checks) <= {"yes_margin", "yes_free", "yes_score", "no_margin", "no_free", "words"}
    assert sum(t["answers_right"] + t["answers_wrong"] for t in checks.values()) <= report["unclear"]
    assert sum(t["off_question"] for t in checks.values()) <= off["utterances"] - off["taken"]
    barge = report["barge_in"]
    assert barge["alone"] == 2 and 0 <= barge["over_right"] <= barge["over"] == 1
    assert report["aim_ms"] == 300


@pytest.mark.skipif(shutil.which("espeak-ng") is None,
                    reason="espeak-ng is not installed (apt-get install espeak-ng)")
def test_the_dialogue_bench_with_the_recogniser_in_a_child_process_hears_the_same():
    env = dict(os.environ, PYTHONPATH=SRC)
    runs = []
    for extra in ([], ["--child"]):
        result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "dialogue.py"), "--quick", "--json"]
                                + extra, env=env, capture_output=True, text=True, timeout=300)
        assert result.returncode == 0, result.stderr
        runs.append(json.loads(result.stdout))
    here, child = runs
    assert not here["child"] and child["child"]
    for key in ("right", "unclear", "wrong", "yes_for_no", "by_condition", "by_phrasing", "off_question", "barge_in"):
        assert child[key] == here[key], key
    assert child["caller_ms"]["max"] is not None and child["latency_ms"]["median"] is not None


def test_the_dialogue_bench_refuses_a_missing_config_or_an_unknown_word_in_one_line(tmp_path):
    pytest.importorskip("pocketsphinx")
    env = dict(os.environ, PYTHONPATH=SRC)
    with open(os.path.join(ROOT, "config", "dialogue.yaml"), encoding="utf-8") as stream:
        text = stream.read()
    assert '"yes", "yeah",' in text
    unknown = tmp_path / "dialogue.yaml"
    unknown.write_text(text.replace('"yes", "yeah",', '"yes", "yeah", "zzxqvword",', 1))
    for args, says in ((["--config", str(tmp_path / "no.yaml")], ("no.yaml: cannot read the file",)),
                       (["--config", str(unknown)], ("the pocketsphinx dictionary lacks", "zzxqvword")),
                       (["--conditions", "0"], ("argument --conditions: expected a whole number >= 1",))):
        result = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "dialogue.py"), "--quick"] + args,
                                env=env, capture_output=True, text=True, timeout=120)
        assert result.returncode == 2 and all(x in result.stderr for x in says), result.stderr
        assert "Traceback" not in result.stderr and result.stdout == "", result.stderr
