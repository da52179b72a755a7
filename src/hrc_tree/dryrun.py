"""Offline dry run: every agent's controller in one process, on simulated time.

Robots get simulated arms (a pick-and-place takes the time the distances and the arm speed say);
a human agent gets a simulated person (a script, or a random policy with random answers) and an
ideal intention tracker (Started a set share into each reach). Collisions are negotiated by a
simulated dialogue that takes the time speaking takes. Statuses reach peers one tick later, as over
ROS. The run records every state change, issue and answer, and checks the task's rules as it goes.
"""

import random
from dataclasses import dataclass, field, replace
from typing import Any, Dict, List, Optional, Sequence, Tuple

from hrc_tree import dialogue, settings
from hrc_tree.common import Action, AgentKind, Kind, State
from hrc_tree.engine import Controller, EngineParams, Issue, Resolution
from hrc_tree.simulated import ArmConfig, PersonConfig, SimArm, SimPerson, Step, TalkConfig, World
from hrc_tree.tree import Tree, TreeError, order_met, read_yaml


# --------------------------------------------------------------------------- configuration


@dataclass
class DryRunConfig:
    """Everything a dry run needs besides the tree and the agents."""

    rate: float = 20.0
    max_time: float = 600.0
    robot_spacing: float = 0.5       # m between the homes of several robots, along y
    arm: ArmConfig = field(default_factory=ArmConfig)
    person: PersonConfig = field(default_factory=PersonConfig)
    talk: TalkConfig = field(default_factory=TalkConfig)
    engine: EngineParams = field(default_factory=EngineParams)


def config_from_data(data: Any, source: str) -> DryRunConfig:
    """Read a dry-run config mapping (see config/dry_run.yaml); unknown keys are errors."""
    config = DryRunConfig()
    if data is None:
        return config
    if not isinstance(data, dict):
        raise TreeError(source, "", "expected a mapping, got %s" % type(data).__name__)
    sections = {"arm": ArmConfig, "person": PersonConfig, "talk": TalkConfig, "engine": EngineParams}
    updates: Dict[str, Any] = {}
    for key, value in data.items():
        if key in sections:
            updates[key] = settings.fill(getattr(config, key), value, source, key)
        elif key in ("rate", "max_time", "robot_spacing"):
            updates[key] = settings.number(value, source, key, positive=key != "robot_spacing")
        else:
            raise TreeError(source, key, "unknown key (expected rate, max_time, robot_spacing, %s)"
                            % ", ".join(sections))
    return replace(config, **updates)


def load_config(path: str) -> DryRunConfig:
    """Load a dry-run config file."""
    return config_from_data(read_yaml(path), path)


def with_person(config: DryRunConfig, data: Any, source: str) -> DryRunConfig:
    """`config` with the `person:` overrides of a human script applied."""
    return replace(config, person=settings.fill(config.person, data, source, "person"))


class SimTalk:
    """The dialogue, simulated: one question at a time, taking the time speech takes."""

    def __init__(self, config: TalkConfig) -> None:
        self.config = config
        self.queue: List[Tuple[Issue, Tuple[str, ...]]] = []
        self.current: Optional[Tuple[Issue, Tuple[str, ...], float, int]] = None

    def ask(self, issue: Issue, answers: Tuple[str, ...]) -> None:
        """Queue an Issue with what the person will say."""
        self.queue.append((issue, answers))

    def update(self, t: float) -> List[Dict[str, Any]]:
        """Events: lines said and heard, and resolutions ({'type': 'resolution', ...})."""
        events: List[Dict[str, Any]] = []
        if self.current is None and self.queue:
            issue, answers = self.queue.pop(0)
            self.current = (issue, answers, t, 0)
            events.append({"type": "say", "t": t, "agent": issue.agents[0],
                           "text": dialogue.question(issue.object)})
        if self.current is None:
            return events
        issue, answers, since, attempt = self.current
        words = answers[attempt] if attempt < len(answers) else ""
        wait = self.config.question_time + (self.config.reply_time if words else self.config.answer_timeout)
        if t - since < wait:
            return events
        robot, human = issue.agents[0], issue.agents[1]
        if words:
            events.append({"type": "hear", "t": t, "agent": human, "text": words})
        answer = dialogue.classify(words)
        if answer is None and attempt == 0:
            self.current = (issue, answers, t, 1)
            events.append({"type": "say", "t": t, "agent": robot, "text": dialogue.question(issue.object)})
            return events
        if answer is None:
            events.append({"type": "say", "t": t, "agent": robot, "text": dialogue.yield_line(issue.object)})
            winner = human
        else:
            events.append({"type": "say", "t": t, "agent": robot, "text": dialogue.reply(answer, issue.object)})
            winner = robot if answer == dialogue.YES else human
        events.append({"type": "resolution", "t": t, "issue": issue.id, "node": issue.node,
                       "object": issue.object, "winner": winner, "heard": words,
                       "agents": list(issue.agents)})
        self.current = None
        return events


# --------------------------------------------------------------------------- the run


@dataclass
class AgentSpec:
    """An agent of the run: its name and kind (robot or human)."""

    name: str
    kind: str


def parse_agents(text: str) -> List[AgentSpec]:
    """'robot:robot,human:human' -> agents (the kind defaults to robot); at most one human."""
    agents = []
    for part in text.split(","):
        name, _, kind = part.strip().partition(":")
        kind = kind or AgentKind.ROBOT
        if not name or kind not in (AgentKind.ROBOT, AgentKind.HUMAN):
            raise ValueError("--agents: %r is not NAME[:KIND] with KIND robot or human" % part)
        agents.append(AgentSpec(name, kind))
    names = [a.name for a in agents]
    if len(set(names)) != len(names):
        raise ValueError("--agents: agent names must be unique, got %s" % ", ".join(names))
    if sum(a.kind == AgentKind.HUMAN for a in agents) > 1:
        raise ValueError("--agents: at most one human (the simulated person is one)")
    if not any(a.kind == AgentKind.ROBOT for a in agents):
        raise ValueError("--agents: at least one robot")
    return agents


def run(tree: Tree, agents: Sequence[AgentSpec], config: Optional[DryRunConfig] = None,
        steps: Optional[List[Step]] = None, random_human: bool = False, seed: int = 0) -> List[Dict[str, Any]]:
    """Run the task to the end (or max_time) and return the events; the last is the summary."""
    config = config or DryRunConfig()
    world = World(tree)
    dt = 1.0 / config.rate
    controllers: List[Controller] = []
    arms: Dict[str, SimArm] = {}
    robots = [a for a in agents if a.kind == AgentKind.ROBOT]
    for index, spec in enumerate(agents):
        if spec.kind == AgentKind.ROBOT:
            k = robots.index(spec)
            offset = (k - (len(robots) - 1) / 2.0) * config.robot_spacing
            home = (config.arm.home[0], config.arm.home[1] + offset, config.arm.home[2])
            base = (config.arm.base[0], config.arm.base[1] + offset, config.arm.base[2])
            arm = SimArm(spec.name, replace(config.arm, base=base), world, home)
            arms[spec.name] = arm
            controllers.append(Controller(tree, spec.name, AgentKind.ROBOT, index, arm.efficiency, arm, config.engine))
        else:
            controllers.append(Controller(tree, spec.name, AgentKind.HUMAN, index, params=config.engine))
    human = next((c for c in controllers if c.kind == AgentKind.HUMAN), None)
    person: Optional[SimPerson] = None
    if human is not None and (steps is not None or random_human):
        person = SimPerson(human.agent, config.person, world, steps,
                           random.Random(seed) if random_human else None, list(arms.values()))
    talk = SimTalk(config.talk)
    events: List[Dict[str, Any]] = []
    issues = 0
    answers: List[Dict[str, Any]] = []
    conflicts = 0
    overlap: Dict[str, int] = {}
    question_delays: List[float] = []
    finished_at: Optional[float] = None
    for controller in controllers:
        controller.start()
    step = 0
    while True:
        t = round(step * dt, 6)
        for arm in arms.values():
            arm.update(dt if step else 0.0, t)
        if person is not None:
            person.update(dt if step else 0.0, t)
            for obs in person.observations(t):
                human.on_object_status(obs)
        for name, arm in arms.items():
            for result in arm.results:
                _controller(controllers, name).on_exec_result(result)
            arm.results = []
        for event in talk.update(t):
            events.append(event)
            if event["type"] == "resolution":
                answers.append(event)
                resolution = Resolution(event["issue"], event["node"], event["winner"], event["heard"])
                for controller in controllers:
                    controller.on_resolution(resolution)
                if person is not None and person.agent in event["agents"]:
                    person.listening -= 1
                    person.on_resolution(resolution, t)
        results = [c.tick(t) for c in controllers]
        for controller, result in zip(controllers, results):
            for change in result.changes:
                if change.old == State.DONE:
                    world.violations.append("%.2f s: %s's %s left DONE" % (t, controller.agent, change.node))
                node = tree.node(change.node)
                if change.new == State.DONE and node.is_leaf and node.name not in world.placed_by:
                    world.violations.append("%.2f s: %s's %s DONE but not placed" % (t, controller.agent, node.name))
                events.append({"type": "state", "t": t, "agent": controller.agent, "node": change.node,
                               "state": change.new, "old": change.old, "leaf": node.is_leaf})
            for command in result.commands:
                events.append({"type": "command", "t": t, "agent": controller.agent,
                               "action": command.action, "node": command.leaf})
                if command.action == Action.START and not order_met(tree, command.leaf, set(world.placed_by)):
                    world.violations.append("%.2f s: %s started %s before the THEN order allowed it"
                                            % (t, controller.agent, command.leaf))
            for issue in result.issues:
                issues += 1
                events.append({"type": "issue", "t": t, "id": issue.id, "node": issue.node,
                               "object": issue.object, "other_node": issue.other_node,
                               "agents": list(issue.agents)})
                if person is not None and person.agent in issue.agents:
                    reaches = [s for s, leaf in person.reach_starts if leaf == issue.other_node]
                    if reaches:
                        question_delays.append(round(t - reaches[-1], 3))
                    person.listening += 1
                    talk.ask(issue, person.answers_for(issue))
                else:
                    talk.ask(issue, ("",))
            for conflict in result.conflicts:
                if conflict.winner != controller.agent:
                    conflicts += 1
                    events.append({"type": "conflict", "t": t, "node": conflict.node,
                                   "agents": list(conflict.agents), "winner": conflict.winner})
            for warning in result.warnings:
                events.append({"type": "warning", "t": t, "agent": controller.agent, "text": warning})
        _check_overlap(results, overlap, t, world.violations)
        for sender in results:
            for controller in controllers:
                if controller.agent != sender.status.agent:
                    controller.on_peer_status(sender.status, t)
        if all(r.status.states[0] == State.DONE for r in results):
            finished_at = t
            break
        if t >= config.max_time:
            world.violations.append("%.0f s: the task did not finish (max_time)" % config.max_time)
            break
        step += 1
    events.append(_summary(tree, world, controllers, issues, conflicts, answers, finished_at,
                           question_delays))
    return events


def _controller(controllers: Sequence[Controller], name: str) -> Controller:
    return next(c for c in controllers if c.agent == name)


def _check_overlap(results: Sequence[Any], overlap: Dict[str, int], t: float, violations: List[str]) -> None:
    """Two robots WORKING on the same leaf for more than one tick is a violation."""
    robots = [r.status for r in results if r.status.kind == AgentKind.ROBOT]
    if len(robots) < 2:
        return
    now: Dict[str, int] = {}
    names = robots[0].names
    for status in robots:
        for i, state in enumerate(status.states):
            if state == State.WORKING and status.kinds[i] == Kind.LEAF:
                now[names[i]] = now.get(names[i], 0) + 1
    for name in list(overlap):
        if now.get(name, 0) < 2:
            del overlap[name]
    for name, count in now.items():
        if count >= 2:
            overlap[name] = overlap.get(name, 0) + 1
            if overlap[name] == 2:
                violations.append("%.2f s: two robots WORKING on %s for more than one tick" % (t, name))


def _summary(tree: Tree, world: World, controllers: Sequence[Controller], issues: int, conflicts: int,
             answers: List[Dict[str, Any]], finished_at: Optional[float],
             question_delays: List[float]) -> Dict[str, Any]:
    done = finished_at is not None
    return {"type": "summary", "done": done,
            "executed_by": {leaf.name: world.placed_by[leaf.name] for leaf in tree.leaves
                            if leaf.name in world.placed_by},
            "collisions": issues + conflicts, "issues": issues, "robot_conflicts": conflicts,
            "answers": [{"node": a["node"], "heard": a["heard"], "winner": a["winner"]} for a in answers],
            "makespan_s": round(finished_at, 3) if done else None,
            "placed_at": {leaf: round(t, 3) for leaf, t in world.placed_at.items()},
            "question_delay_s": question_delays,
            "agents": {c.agent: c.kind for c in controllers},
            "violations": list(world.violations)}
