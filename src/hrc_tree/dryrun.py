"""Offline dry run: every agent's controller in one process, on simulated time.

Robots get simulated arms (a pick-and-place takes the time the distances and the arm speed say);
a human agent gets a simulated person (a script, or a random policy with random answers) and an
ideal intention tracker (Started a set share into each reach). Collisions are negotiated by the
robot's dialogue (hrc_tree.dialogue.Negotiator, as the dialogue node runs it) with simulated speech
that takes the time speaking takes (simulated.SimDialogue). Statuses reach peers one tick later, as over
ROS. The run records every state change, issue and answer, and checks the task's rules as it goes.
"""

import random
from dataclasses import dataclass, field, replace
from typing import Any, Dict, List, Optional, Sequence

from hrc_tree import dialogue, settings
from hrc_tree.common import Action, AgentKind, Kind, LineKind, State
from hrc_tree.dialogue import DialogueConfig
from hrc_tree.engine import Controller, EngineParams
from hrc_tree.files import read_yaml
from hrc_tree.simulated import ArmConfig, PersonConfig, SimArm, SimDialogue, SimPerson, Step, TalkConfig, World
from hrc_tree.tree import Tree, TreeError, name_problem, order_met


# --------------------------------------------------------------------------- configuration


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
    dialogue: DialogueConfig = field(default_factory=DialogueConfig)   # its code defaults


MAX_TICKS = 1_000_000          # a dry run of more ticks than this (minutes of computing) is a mistake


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
    config = replace(config, **updates)
    if config.rate * config.max_time > MAX_TICKS:
        raise TreeError(source, "rate", "%g Hz for max_time %g s is %.3g ticks, more than a dry run takes (%d): "
                        "lower rate or max_time" % (config.rate, config.max_time, config.rate * config.max_time,
                                                    MAX_TICKS))
    return config


def load_config(path: str) -> DryRunConfig:
    """Load a dry-run config file."""
    return config_from_data(read_yaml(path), path)


def with_person(config: DryRunConfig, data: Any, source: str) -> DryRunConfig:
    """`config` with the `person:` overrides of a human script applied."""
    return replace(config, person=settings.fill(config.person, data, source, "person"))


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
        if name_problem(name):
            raise ValueError("--agents: agent " + name_problem(name))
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
    return DryRun(tree, agents, config or DryRunConfig(), steps, random_human, seed).run()


class DryRun:
    """One dry run: the agents, the world, the dialogue and what has been recorded so far."""

    def __init__(self, tree: Tree, agents: Sequence[AgentSpec], config: DryRunConfig,
                 steps: Optional[List[Step]], random_human: bool, seed: int) -> None:
        self.tree = tree
        self.config = config
        self.world = World(tree)
        self.controllers: List[Controller] = []
        self.arms: Dict[str, SimArm] = {}
        robots = [a for a in agents if a.kind == AgentKind.ROBOT]
        for index, spec in enumerate(agents):
            if spec.kind == AgentKind.ROBOT:
                offset = (robots.index(spec) - (len(robots) - 1) / 2.0) * config.robot_spacing
                home = (config.arm.home[0], config.arm.home[1] + offset, config.arm.home[2])
                base = (config.arm.base[0], config.arm.base[1] + offset, config.arm.base[2])
                arm = SimArm(spec.name, replace(config.arm, base=base), self.world, home)
                self.arms[spec.name] = arm
                self.controllers.append(Controller(tree, spec.name, AgentKind.ROBOT, index, arm.efficiency, arm,
                                                   config.engine))
            else:
                self.controllers.append(Controller(tree, spec.name, AgentKind.HUMAN, index, params=config.engine))
        self.human = next((c for c in self.controllers if c.kind == AgentKind.HUMAN), None)
        self.person: Optional[SimPerson] = None
        if self.human is not None and (steps is not None or random_human):
            self.person = SimPerson(self.human.agent, config.person, self.world, steps,
                                    random.Random(seed) if random_human else None, list(self.arms.values()))
        self.talk = SimDialogue(config.talk, config.dialogue, self.person)
        self.events: List[Dict[str, Any]] = []
        self.issues = 0
        self.answers: List[Dict[str, Any]] = []
        self.conflicts = 0
        self.overlap: Dict[str, int] = {}
        self.question_delays: List[float] = []

    def run(self) -> List[Dict[str, Any]]:
        """Tick every agent at the config's rate until every root is DONE or max_time."""
        finished_at: Optional[float] = None
        for controller in self.controllers:
            controller.start()
        dt = 1.0 / self.config.rate
        step = 0
        while True:
            t = round(step * dt, 6)
            self._advance_world(dt if step else 0.0, t)
            self._advance_dialogue(t)
            results = [c.tick(t) for c in self.controllers]
            for controller, result in zip(self.controllers, results):
                self._record(controller, result, t)
            _check_overlap(results, self.overlap, t, self.world.violations)
            for sender in results:                  # statuses reach the peers one tick later
                for controller in self.controllers:
                    if controller.agent != sender.status.agent:
                        controller.on_peer_status(sender.status, t)
            if all(r.status.states[0] == State.DONE for r in results):
                finished_at = t
                break
            if t >= self.config.max_time:
                self.world.violations.append("%.0f s: the task did not finish (max_time)" % self.config.max_time)
                break
            step += 1
        self.events.append(_summary(self.tree, self.world, self.controllers, self.issues, self.conflicts,
                                    self.answers, finished_at, self.question_delays))
        return self.events

    def _advance_world(self, dt: float, t: float) -> None:
        """The arms and the person move; the tracker's statuses and the arms' results reach the engines."""
        for arm in self.arms.values():
            arm.update(dt, t)
        if self.person is not None and self.human is not None:
            self.person.update(dt, t)
            observations = self.person.observations(t)
            for obs in observations:
                self.human.on_object_status(obs)
            self.talk.see(observations, t)
        for name, arm in self.arms.items():
            for result in arm.results:
                _controller(self.controllers, name).on_exec_result(result)
            arm.results = []

    def _advance_dialogue(self, t: float) -> None:
        """The dialogue's lines become events; its resolutions reach every engine and the person."""
        for output in self.talk.update(t):
            if isinstance(output, dialogue.Line):
                self.events.append({"type": "hear" if output.kind == LineKind.HEARD else "say", "t": t,
                                    "issue": output.issue_id, "agent": output.speaker, "kind": output.kind,
                                    "text": output.text})
                continue
            resolution = output.resolution
            issue = self.talk.issues[resolution.issue_id]
            event = {"type": "resolution", "t": t, "issue": resolution.issue_id, "node": resolution.node,
                     "object": self.tree.node(resolution.node).object, "winner": resolution.winner,
                     "heard": resolution.heard, "agents": list(issue.agents)}
            self.events.append(event)
            self.answers.append(event)
            for controller in self.controllers:
                controller.on_resolution(resolution)
            if self.person is not None:
                self.person.on_resolution(resolution, t)

    def _record(self, controller: Controller, result: Any, t: float) -> None:
        """One engine's tick: its changes, commands, issues, conflicts and warnings, checked and kept."""
        tree, world = self.tree, self.world
        for change in result.changes:
            if change.old == State.DONE:
                world.violations.append("%.2f s: %s's %s left DONE" % (t, controller.agent, change.node))
            node = tree.node(change.node)
            if change.new == State.DONE and node.is_leaf and node.name not in world.placed_by:
                world.violations.append("%.2f s: %s's %s DONE but not placed" % (t, controller.agent, node.name))
            self.events.append({"type": "state", "t": t, "agent": controller.agent, "node": change.node,
                                "state": change.new, "old": change.old, "leaf": node.is_leaf})
        for command in result.commands:
            self.events.append({"type": "command", "t": t, "agent": controller.agent,
                                "action": command.action, "node": command.leaf})
            if command.action == Action.START and not order_met(tree, command.leaf, set(world.placed_by)):
                world.violations.append("%.2f s: %s started %s before the THEN order allowed it"
                                        % (t, controller.agent, command.leaf))
        for issue in result.issues:
            self.issues += 1
            self.events.append({"type": "issue", "t": t, "id": issue.id, "node": issue.node,
                                "object": issue.object, "other_node": issue.other_node,
                                "agents": list(issue.agents)})
            if self.person is not None and self.person.agent in issue.agents:
                reaches = [s for s, leaf in self.person.reach_starts if leaf == issue.other_node]
                if reaches:
                    self.question_delays.append(round(t - reaches[-1], 3))
            self.talk.ask(issue, t)
        for conflict in result.conflicts:
            if conflict.winner != controller.agent:
                self.conflicts += 1
                self.events.append({"type": "conflict", "t": t, "node": conflict.node,
                                    "agents": list(conflict.agents), "winner": conflict.winner})
        for warning in result.warnings:
            self.events.append({"type": "warning", "t": t, "agent": controller.agent, "text": warning})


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
            "makespan_s": round(finished_at, 3) if finished_at is not None else None,
            "placed_at": {leaf: round(t, 3) for leaf, t in world.placed_at.items()},
            "question_delay_s": question_delays,
            "agents": {c.agent: c.kind for c in controllers},
            "violations": list(world.violations)}
