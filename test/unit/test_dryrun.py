"""The offline dry run: the paper's scenario, the command line, its errors and its JSON schema."""

import json
import os
import subprocess
import sys

import pytest

from conftest import ROOT, SRC, config_path
from hrc_tree import dryrun, simulated
from hrc_tree.cli import main
from hrc_tree.task_file import load_tree
from hrc_tree.tree import TreeError


def paper_run(tree_file="tea_table.yaml"):
    tree = load_tree(config_path(tree_file))
    steps, _ = simulated.load_script(config_path("scenarios", "paper.yaml"), tree)
    return dryrun.run(tree, dryrun.parse_agents("robot:robot,human:human"),
                      dryrun.load_config(config_path("dry_run.yaml")), steps)


def test_the_paper_run_gives_the_papers_allocation_and_answers():
    events = paper_run()
    summary = events[-1]
    assert summary["done"] and summary["violations"] == []
    assert summary["executed_by"] == {"cup": "robot", "teapot": "human", "apple": "human", "burger": "robot"}
    assert summary["collisions"] == 2
    assert [(a["node"], a["heard"], a["winner"]) for a in summary["answers"]] == [
        ("cup", "yes", "robot"), ("apple", "no", "human")]


def test_the_paper_run_tells_the_papers_story_in_both_trees():
    events = paper_run()
    leaf_states = [(e["t"], e["agent"], e["node"], e["state"]) for e in events if e["type"] == "state" and e["leaf"]]
    first_active = [(a, n) for t, a, n, s in leaf_states if s == "ACTIVE" and t == 0.0]
    assert sorted(first_active) == sorted((a, n) for a in ("robot", "human") for n in ("cup", "teapot"))
    done_at = {(a, n): t for t, a, n, s in leaf_states if s == "DONE"}
    for agent in ("robot", "human"):
        food_active = min(t for t, a, n, s in leaf_states if a == agent and n in ("apple", "burger") and s == "ACTIVE")
        assert food_active >= max(done_at[(agent, "cup")], done_at[(agent, "teapot")])
    # after the "no" on the apple: the robot's apple goes back to ACTIVE and it works the burger
    no_at = next(e["t"] for e in events if e["type"] == "resolution" and e["node"] == "apple")
    after = [(a, n, s) for t, a, n, s in leaf_states if t == no_at and a == "robot"]
    assert ("robot", "apple", "ACTIVE") in after and ("robot", "burger", "WORKING") in after
    assert len(done_at) == 8                                  # every leaf DONE in both trees


def test_the_unr_file_with_the_real_poses_runs_the_same():
    result = subprocess.run(
        [sys.executable, "-m", "hrc_tree", "dry-run", config_path("unr", "tea_table.yaml"),
         "--objects", config_path("tea_table.yaml"), "--human-script", config_path("scenarios", "paper.yaml"),
         "--json"], cwd=ROOT, env={"PYTHONPATH": SRC, "PATH": "/usr/bin:/bin"}, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout.splitlines()[-1])
    assert summary["executed_by"] == paper_run()[-1]["executed_by"]


def test_json_lines_follow_the_documented_schema(capsys):
    code = main(["dry-run", config_path("tea_table.yaml"), "--human-script", config_path("scenarios", "paper.yaml"),
                 "--json"])
    assert code == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert lines[-1]["type"] == "summary"
    assert {"done", "executed_by", "collisions", "makespan_s", "violations"} <= set(lines[-1])
    states = [e for e in lines if e["type"] == "state"]
    assert states and all(set(e) == {"type", "t", "agent", "node", "state"} for e in states)
    assert [e["winner"] for e in lines if e["type"] == "resolution"] == ["robot", "human"]
    assert len([e for e in lines if e["type"] == "issue"]) == 2


def test_the_text_timeline_shows_the_dialogue_and_a_summary(capsys):
    assert main(["dry-run", config_path("tea_table.yaml"),
                 "--human-script", config_path("scenarios", "paper.yaml")]) == 0
    out = capsys.readouterr().out
    assert "It appears that you are going to grab the cup. Should I grab the cup?" in out
    assert "Okay, then please place the apple. Thank you." in out
    assert "robot did cup, burger" in out and "human did teapot, apple" in out


@pytest.mark.parametrize("agents", ["r1:robot,r2:robot", "r1,r2,r3,human:human", "a:robot,b:robot,c:robot,d:robot"])
def test_other_teams_finish_the_task(agents, capsys):
    assert main(["dry-run", config_path("tea_table.yaml"), "--agents", agents, "--human", "random",
                 "--seed", "3", "--json"] if "human" in agents else
                ["dry-run", config_path("tea_table.yaml"), "--agents", agents, "--json"]) == 0
    summary = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert summary["done"] and len(summary["executed_by"]) == 4


def test_the_robot_alone_does_everything(capsys):
    assert main(["dry-run", config_path("tea_table.yaml"), "--agents", "robot", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert set(summary["executed_by"].values()) == {"robot"} and summary["collisions"] == 0


@pytest.mark.parametrize("argv,message", [
    (["dry-run", "missing.yaml"], "missing.yaml: cannot read the file"),
    (["dry-run", "TREE", "--agents", "a:cyborg"], "--agents: 'a:cyborg' is not NAME[:KIND]"),
    (["dry-run", "TREE", "--agents", "robot-1,human:human"], "--agents: agent 'robot-1' is not a name"),
    (["dry-run", "TREE", "--agents", "a,a"], "agent names must be unique"),
    (["dry-run", "TREE", "--agents", "h:human,g:human"], "at most one human"),
    (["dry-run", "TREE", "--agents", "a", "--human", "random"], "needs a human agent"),
    (["dry-run", "TREE", "--objects", "TREE"], "only for trees in the UNR format"),
    (["dry-run", "TREE", "--human-script", "SCRIPT"], "steps[0]/object: no leaf of the task acts on 'kettle'"),
    (["dry-run", "TREE", "--config", "CONFIG"], "arm/speed: expected a finite number, got 'fast'"),
])
def test_user_mistakes_exit_2_with_one_clear_line(argv, message, tmp_path, capsys):
    script = tmp_path / "script.yaml"
    script.write_text("steps:\n  - object: kettle\n")
    config = tmp_path / "config.yaml"
    config.write_text("arm: {speed: fast}\n")
    argv = [{"TREE": config_path("tea_table.yaml"), "SCRIPT": str(script), "CONFIG": str(config)}.get(a, a)
            for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("hrc_tree: error: ") and message in err[0]
    assert "Traceback" not in err[0]


@pytest.mark.parametrize("option,text,message", [
    ("--human-script", "steps:\n  - object: [cup]\n", "steps[0]/object: expected an object name, got ['cup']"),
    ("--config", "arm: {speed: 0}\n", "arm: speed: expected a number > 0 (m/s), got 0"),
    ("--config", "person: {started_after: 5}\n", "person: started_after: expected a share of the reach, 0 to 1"),
    ("--config", "rate: 1.0e+6\n", "rate: 1e+06 Hz for max_time 600 s is 6e+08 ticks, more than a dry run takes"),
])
def test_a_file_a_run_could_not_use_is_one_clear_line_before_the_run(option, text, message, tmp_path, capsys):
    path = tmp_path / "file.yaml"
    path.write_text(text)
    person = ["--human", "random"] if option == "--config" else []
    assert main(["dry-run", config_path("tea_table.yaml"), option, str(path)] + person) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("hrc_tree: error: %s: %s" % (path, message)), err


def test_script_answers_accept_yaml_booleans_and_repeats(tmp_path):
    tree = load_tree(config_path("tea_table.yaml"))
    script = tmp_path / "s.yaml"
    script.write_text("steps:\n  - {object: cup, answer: yes}\n  - {object: teapot, answer: [banana, no]}\n"
                      "  - {object: apple, answer: null}\n")
    steps, _ = simulated.load_script(str(script), tree)
    assert [s.answers for s in steps] == [("yes",), ("banana", "no"), ("", "")]
    with pytest.raises(TreeError, match="steps\\[0\\]: unknown key\\(s\\) when"):
        script.write_text("steps:\n  - {object: cup, when: now}\n")
        simulated.load_script(str(script), tree)


def test_silence_twice_yields_to_the_human(tmp_path):
    tree = load_tree(config_path("tea_table.yaml"))
    script = tmp_path / "s.yaml"
    script.write_text("steps:\n  - {object: cup, answer: null}\n")
    steps, _ = simulated.load_script(str(script), tree)
    events = dryrun.run(tree, dryrun.parse_agents("robot,human:human"), dryrun.DryRunConfig(), steps)
    said = [e["text"] for e in events if e["type"] == "say"]
    assert said[:2] == [said[0], said[0]] and "I will leave the cup to you" in said[2]
    assert events[-1]["executed_by"]["cup"] == "human"


def test_the_wrapper_passes_every_option_to_the_tool():
    wrapper = os.path.join(ROOT, "tools", "hrc")
    if not os.path.exists(os.path.join(ROOT, "build", "ws", "devel", "setup.bash")):
        pytest.skip("the environment is not built (make build)")
    result = subprocess.run([wrapper, "dry-run", "--help"], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0 and "usage: python -m hrc_tree dry-run" in result.stdout, result.stderr


def test_an_unknown_command_is_named(capsys):
    assert main(["frob"]) == 2
    assert "hrc_tree: error: unknown command 'frob'" in capsys.readouterr().err
    assert main(["--help"]) == 0 and "unknown command" not in capsys.readouterr().err
