"""Property tests of the engine over random trees, teams, timings and answers (dry-run harness).

Checked from the run's events, independently of the dry run's own bookkeeping: the root ends DONE
within a bound; no leaf starts before the task's order allows it; every leaf that is executed is
executed by one agent, and the executed leaves are exactly one way of doing the task (under an OR,
one child); two robots are never WORKING on the same leaf beyond one tick; DONE never reverts.
"""

import itertools
from typing import Any, Dict, List, Set, Tuple

from hypothesis import given, note, strategies as st

from hrc_tree import dryrun, simulated
from hrc_tree.common import AgentKind, Kind, State
from hrc_tree.dialogue import DialogueConfig
from hrc_tree.tree import Node, ObjectSpec, Tree, build_tree, order_met

MAX_DEPTH = 4


@st.composite
def task_trees(draw) -> Tree:
    """A random THEN/AND/OR tree of depth <= 4 with 1-12 leaves, objects on the table."""
    names = itertools.count()

    def node(depth: int, leaves: int) -> Tuple[Any, ...]:
        if leaves == 1 and (depth == MAX_DEPTH or draw(st.integers(0, 3)) > 0):
            return (Kind.LEAF, "l%d" % next(names))
        kind = draw(st.sampled_from([Kind.THEN, Kind.AND, Kind.OR]))
        name = "%s%d" % (kind.lower(), next(names))
        if depth + 1 == MAX_DEPTH:
            sizes = [1] * leaves
        else:
            k = draw(st.integers(1, min(leaves, 4)))
            cuts = sorted(draw(st.lists(st.integers(1, leaves - 1), min_size=k - 1, max_size=k - 1,
                                        unique=True))) if k > 1 and leaves > 1 else []
            bounds = [0] + cuts + [leaves]
            sizes = [b - a for a, b in zip(bounds, bounds[1:]) if b > a]
        return (kind, name, [node(depth + 1, size) for size in sizes])

    spec = node(0, draw(st.integers(1, 12)))
    if spec[0] == Kind.LEAF:
        spec = (Kind.THEN, "root", [spec])
    coordinate = st.floats(-0.3, 0.3, allow_nan=False)
    tree = build_tree(spec)
    objects = {leaf.object: ObjectSpec(leaf.object, (draw(coordinate), draw(coordinate), 0.0),
                                       (draw(coordinate), draw(coordinate), 0.0)) for leaf in tree.leaves}
    return Tree(tree.root, objects)


@st.composite
def teams(draw) -> List[dryrun.AgentSpec]:
    humans = draw(st.integers(0, 1))
    robots = draw(st.integers(max(1, 2 - humans), 4 - humans))
    agents = [dryrun.AgentSpec("r%d" % i, AgentKind.ROBOT) for i in range(robots)]
    if humans:
        agents.insert(draw(st.integers(0, robots)), dryrun.AgentSpec("person", AgentKind.HUMAN))
    return agents


@st.composite
def timings(draw) -> dryrun.DryRunConfig:
    seconds = st.floats(0.05, 1.0, allow_nan=False)
    return dryrun.DryRunConfig(
        rate=20.0,
        arm=simulated.ArmConfig(speed=draw(st.floats(0.3, 3.0)), grasp_time=draw(seconds), place_time=draw(seconds)),
        person=simulated.PersonConfig(reach_time=draw(st.floats(0.2, 1.5)), grasp_time=draw(seconds),
                                   carry_time=draw(seconds), place_time=draw(seconds),
                                   return_time=draw(seconds), started_after=draw(st.floats(0.1, 0.8))),
        talk=simulated.TalkConfig(question_time=draw(seconds), reply_time=draw(seconds)),
        dialogue=DialogueConfig(answer_timeout=draw(seconds), retries=draw(st.integers(0, 2))))


def bound(tree: Tree, config: dryrun.DryRunConfig) -> float:
    """A generous upper bound on the makespan: every leaf done one after the other, each with a
    dialogue asked as often as it may be and its follow-up, a failed attempt per robot, and the
    robot's stand-off after yielding."""
    arm = 2.0 / config.arm.speed + config.arm.grasp_time + config.arm.place_time
    person = sum((config.person.reach_time, config.person.grasp_time, config.person.carry_time,
                  config.person.place_time, config.person.return_time)) + 1.5
    asked = (config.dialogue.retries + 2) * (config.talk.question_time + config.dialogue.answer_timeout
                                             + config.talk.reply_time)
    talk = asked + 2 * config.talk.question_time + config.dialogue.follow_up_timeout
    return 30.0 + len(tree.leaves) * (2 * arm + person + talk + config.engine.yield_hold)


def executed_is_one_way_of_doing(node: Node, executed: Set[str]) -> bool:
    """The executed leaves complete `node` exactly: all children of THEN/AND, one child of an OR."""
    if node.kind == Kind.LEAF:
        return node.name in executed
    if node.kind == Kind.OR:
        touched = [c for c in node.children if any(l.name in executed for l in _leaves(c))]
        return len(touched) == 1 and executed_is_one_way_of_doing(touched[0], executed)
    return all(executed_is_one_way_of_doing(c, executed) for c in node.children)


def _leaves(node: Node) -> List[Node]:
    return [node] if node.kind == Kind.LEAF else [l for c in node.children for l in _leaves(c)]


@given(tree=task_trees(), agents=teams(), config=timings(), seed=st.integers(0, 2 ** 16))
def test_random_teams_finish_every_task_by_its_rules(tree, agents, config, seed):
    config = dryrun.replace(config, max_time=bound(tree, config))
    note("shape=%r" % (tree.shape(),))
    note("objects=%r" % ({k: (v.start, v.goal) for k, v in tree.objects.items()},))
    events = dryrun.run(tree, agents, config, random_human=True, seed=seed)
    summary = events[-1]
    assert summary["violations"] == []
    assert summary["done"], "root not DONE within %.0f s" % config.max_time

    executed = set(summary["executed_by"])
    assert executed_is_one_way_of_doing(tree.root, executed)
    placed = sorted((t, leaf) for leaf, t in summary["placed_at"].items())

    kinds = {a.name: a.kind for a in agents}
    working: Dict[Tuple[str, str], bool] = {}
    overlap_ticks: Dict[str, int] = {}
    by_time: Dict[float, List[Dict[str, Any]]] = {}
    for e in events:
        if e["type"] == "state" and e["leaf"]:
            by_time.setdefault(e["t"], []).append(e)
    dt = 1.0 / config.rate
    for k in range(int(round(summary["makespan_s"] / dt)) + 1):
        t = round(k * dt, 6)
        for e in by_time.get(t, []):
            assert e["old"] != State.DONE, "%s's %s left DONE at %.2f" % (e["agent"], e["node"], t)
            working[(e["agent"], e["node"])] = e["state"] == State.WORKING
            if e["state"] == State.WORKING:
                done_by_then = {leaf for when, leaf in placed if when <= t}
                assert order_met(tree, e["node"], done_by_then), \
                    "%s WORKING on %s at %.2f before every earlier sibling of a THEN above it was done" % (
                        e["agent"], e["node"], t)
        robots_on: Dict[str, int] = {}
        for (agent, leaf), on in working.items():
            if on and kinds[agent] == AgentKind.ROBOT:
                robots_on[leaf] = robots_on.get(leaf, 0) + 1
        for leaf in list(overlap_ticks):
            if robots_on.get(leaf, 0) < 2:
                del overlap_ticks[leaf]
        for leaf, count in robots_on.items():
            if count > 1:
                overlap_ticks[leaf] = overlap_ticks.get(leaf, 0) + 1
                assert overlap_ticks[leaf] <= 1, "two robots WORKING on %s beyond one tick (%.2f s)" % (leaf, t)
