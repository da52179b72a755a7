"""Command line: ``python -m hrc_tree <command> …`` (see README). Exit 2 on a user's mistake."""

import argparse
import json
import logging
import sys
from typing import Any, Callable, Dict, List, Optional, Sequence

from hrc_tree import dryrun, listen, replay, simulated, task_file
from hrc_tree.common import AgentKind, State
from hrc_tree.files import config_file
from hrc_tree.tree import Tree, TreeError


def _prog_error(message: str) -> int:
    print("hrc_tree: error: %s" % message, file=sys.stderr)
    return 2


def parse_agent_names(text: str) -> Dict[int, str]:
    """'0=human,1=robot' -> {0: 'human', 1: 'robot'} (UNR robot digit to agent name)."""
    names: Dict[int, str] = {}
    for part in text.split(","):
        digit, _, name = part.strip().partition("=")
        if not digit.isdigit() or not name:
            raise ValueError("--unr-agents: %r is not DIGIT=NAME (e.g. 0=human,1=robot)" % part)
        names[int(digit)] = name
    return names


def dry_run_main(argv: Sequence[str]) -> int:
    """`dry-run`: run the agents' controllers on simulated time and print the timeline."""
    parser = argparse.ArgumentParser(
        prog="python -m hrc_tree dry-run",
        description="Run every agent's activation-spreading controller in one process on simulated "
                    "time, with simulated arms, a simulated person and a simulated dialogue.")
    parser.add_argument("tree", help="task file (nested YAML, or the original UNR format)")
    parser.add_argument("--agents", default="robot:robot,human:human",
                        help="NAME[:KIND],… with KIND robot or human (default %(default)s)")
    who = parser.add_mutually_exclusive_group()
    who.add_argument("--human-script", metavar="FILE", help="a human script (config/scenarios/*.yaml)")
    who.add_argument("--human", choices=["random", "idle"], default=None,
                     help="random: random choices, timings and answers; idle (default without a "
                          "script): the person does nothing")
    parser.add_argument("--seed", type=int, default=0, help="seed of the random person (default 0)")
    parser.add_argument("--config", default=None, help="dry-run settings (default config/dry_run.yaml)")
    parser.add_argument("--objects", default=None, help="object poses for a UNR tree (a file with 'objects:')")
    parser.add_argument("--unr-agents", default=None, metavar="0=human,1=robot",
                        help="UNR robot digit to agent name (default 0=human,1=robot)")
    parser.add_argument("--json", action="store_true", help="one JSON object per line instead of text")
    args = parser.parse_args(argv)
    try:
        names = parse_agent_names(args.unr_agents) if args.unr_agents else None
        tree = task_file.load_tree(args.tree, objects=args.objects or "", agent_names=names)
        agents = dryrun.parse_agents(args.agents)
        config_path = args.config or config_file("dry_run.yaml")
        config = dryrun.load_config(config_path) if config_path else dryrun.DryRunConfig()
        steps = None
        if args.human_script:
            steps, person = simulated.load_script(args.human_script, tree)
            if person:
                config = dryrun.with_person(config, person, args.human_script)
        if (steps is not None or args.human == "random") and not any(a.kind == AgentKind.HUMAN for a in agents):
            raise ValueError("a human script or --human random needs a human agent in --agents")
    except (TreeError, ValueError) as err:
        return _prog_error(str(err))
    events = dryrun.run(tree, agents, config, steps, random_human=args.human == "random", seed=args.seed)
    if args.json:
        for event in events:
            event = {k: v for k, v in event.items() if k not in ("old", "leaf")}
            print(json.dumps(event, sort_keys=False))
    else:
        print(format_timeline(events, tree, args))
    summary = events[-1]
    return 0 if summary["done"] and not summary["violations"] else 1


def format_timeline(events: List[Dict[str, Any]], tree: Tree, args: Any) -> str:
    """The readable form of a dry run: leaf state changes, commands, dialogue, then a summary."""
    width = max(len(name) for name in events[-1]["agents"])
    lines = ["hrc_tree dry run of %s: %s" % (args.tree, ", ".join(
        "%s (%s)" % item for item in events[-1]["agents"].items()))]
    for e in events[:-1]:
        t = "%7.2f s  " % e["t"]
        if e["type"] == "state" and (e["leaf"] or (e["node"] == tree.root.name and e["state"] == State.DONE)):
            lines.append(t + "%-*s  %-10s %s -> %s" % (width, e["agent"], e["node"], e["old"], e["state"]))
        elif e["type"] == "issue":
            lines.append(t + "%-*s  COLLISION %s: %s and %s both on %s" % (
                width, e["agents"][0], e["id"], e["agents"][0], e["agents"][1], e["node"]))
        elif e["type"] in ("say", "hear"):
            lines.append(t + "%-*s  says \"%s\"" % (width, e["agent"], e["text"]))
        elif e["type"] == "resolution":
            lines.append(t + "%-*s  -> %s keeps %s" % (width, "", e["winner"], e["node"]))
        elif e["type"] == "conflict":
            lines.append(t + "%-*s  CONFLICT on %s between %s: %s keeps it" % (
                width, "", e["node"], " and ".join(e["agents"]), e["winner"]))
        elif e["type"] == "warning":
            lines.append(t + "%-*s  warning: %s" % (width, e["agent"], e["text"]))
    s = events[-1]
    by_agent: Dict[str, List[str]] = {}
    for leaf, agent in s["executed_by"].items():
        by_agent.setdefault(agent, []).append(leaf)
    lines.append("")
    lines.append("summary: %s" % ("task DONE in %.2f s of simulated time" % s["makespan_s"]
                                  if s["done"] else "task NOT done"))
    for agent in s["agents"]:
        lines.append("  %-*s did %s" % (width, agent, ", ".join(by_agent.get(agent, [])) or "nothing"))
    answers = ", ".join("%s: \"%s\" -> %s" % (a["node"], a["heard"], a["winner"]) for a in s["answers"])
    lines.append("  collisions: %d%s" % (s["collisions"], " (%s)" % answers if answers else ""))
    lines.append("  violations: %s" % ("; ".join(s["violations"]) if s["violations"] else "none"))
    return "\n".join(lines)


COMMANDS: Dict[str, Callable[[Sequence[str]], int]] = {
    "dry-run": dry_run_main, "intention-replay": replay.main, "listen": listen.main}


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Dispatch `python -m hrc_tree COMMAND …`."""
    logging.basicConfig(level=logging.WARNING, format="hrc_tree: warning: %(message)s")
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help") or argv[0] not in COMMANDS:
        print("usage: python -m hrc_tree {%s} …" % ",".join(COMMANDS), file=sys.stderr)
        if argv and argv[0] not in ("-h", "--help"):
            print("hrc_tree: error: unknown command %r" % argv[0], file=sys.stderr)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    return COMMANDS[argv[0]](argv[1:])
