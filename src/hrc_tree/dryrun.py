"""Offline dry run: every agent's controller in one process, on simulated time.

Robots get simulated arms (a pick-and-place takes the time the distances and the arm speed say);
a human agent gets a simulated person (a script, or a random policy with random answers) and an
ideal intention tracker (Started a set share into each reach). Collisions are negotiated by a
simulated dialogue that takes the time speaking takes. Statuses reach peers one tick later, as over
ROS. The run records every state change, issue and answer, and checks the task's rules as it goes.
"""

import math
import random
from dataclasses import dataclass, field, replace
from typing import Any, Dict, List, Optional, Protocol, Sequence, Tuple

from hrc_tree import dialogue, settings
from hrc_tree.common import Action, AgentKind, Kind, State
from hrc_tree.engine import Command, Controller, EngineParams, ExecResult, Issue, ObjectObservation, Resolution
from hrc_tree.tree import Node, Point, Tree, TreeError, available_leaves, order_met, read_yaml



# --------------------------------------------------------------------------- configuration


@dataclass
class ArmConfig:
    """A simulated robot arm."""

    home: Point = (-0.45, 0.0, 0.25)   # end-effector rest position (table frame)
    base: Point = (-0.75, 0.0, 0.0)    # where reach is measured from
    reach: float = 1.1               # m; objects farther from the base are unreachable
    speed: float = 0.25              # m/s of the end effector
    grasp_time: float = 1.0
    place_time: float = 1.0


@dataclass
class PersonConfig:
    """A simulated person and an ideal intention tracker."""

    home: Point = (0.55, 0.0, 0.15)
    reach_time: float = 1.2
    grasp_time: float = 0.5
    carry_time: float = 1.5
    place_time: float = 0.5
    return_time: float = 1.0
    started_after: float = 0.4       # share of a reach after which the tracker says Started


@dataclass
class TalkConfig:
    """How long the simulated dialogue takes."""

    question_time: float = 3.0       # s to say the question
    reply_time: float = 1.0          # s from the end of the question to the end of the answer
    answer_timeout: float = 5.0      # s of silence before asking again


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


# --------------------------------------------------------------------------- human scripts


@dataclass(frozen=True)
class Step:
    """One step of a human script: go for `object` (once the task allows it, after `delay` s)
    and, if the robot asks about it, say `answers` (first answer, then the one to a repeat)."""

    object: str
    answers: Tuple[str, ...] = ("no",)
    delay: float = 0.0


def load_script(path: str, tree: Tree) -> Tuple[List[Step], Dict[str, Any]]:
    """Read a human script: `steps:` (object, answer, delay) and optional `person:` overrides."""
    data = read_yaml(path)
    if not isinstance(data, dict) or "steps" not in data:
        raise TreeError(path, "", "a human script is a mapping with a 'steps' list")
    unknown = sorted(set(data) - {"steps", "person", "description"})
    if unknown:
        raise TreeError(path, "", "unknown key(s) %s (expected steps, person, description)"
                        % ", ".join(unknown))
    if not isinstance(data["steps"], list):
        raise TreeError(path, "steps", "expected a list of steps")
    objects = {leaf.object for leaf in tree.leaves}
    steps = []
    for i, item in enumerate(data["steps"]):
        where = "steps[%d]" % i
        if not isinstance(item, dict) or "object" not in item:
            raise TreeError(path, where, "a step is a mapping with at least 'object'")
        bad = sorted(set(item) - {"object", "answer", "delay"})
        if bad:
            raise TreeError(path, where, "unknown key(s) %s (expected object, answer, delay)" % ", ".join(bad))
        if item["object"] not in objects:
            raise TreeError(path, where + "/object", "no leaf of the task acts on %r (objects: %s)"
                            % (item["object"], ", ".join(sorted(objects))))
        steps.append(Step(item["object"], _answers(item.get("answer", "no"), path, where + "/answer"),
                          settings.number(item.get("delay", 0.0), path, where + "/delay")))
    person = data.get("person") or {}
    return steps, person


def _answers(value: Any, source: str, path: str) -> Tuple[str, ...]:
    # YAML 1.1 reads a bare yes / no as a boolean: take it as the word
    if isinstance(value, bool):
        return ("yes" if value else "no",)
    if value is None:
        return ("", "")
    if isinstance(value, str):
        return (value,)
    if isinstance(value, list) and all(isinstance(v, (str, bool)) or v is None for v in value) and value:
        return tuple("yes" if v is True else "no" if v is False else (v or "") for v in value)
    raise TreeError(source, path, "expected the words said (e.g. yes, no, or a list for a repeat), got %r"
                    % (value,))


# --------------------------------------------------------------------------- the world


def _dist(a: Sequence[float], b: Sequence[float]) -> float:
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def _lerp(a: Sequence[float], b: Sequence[float], s: float) -> Point:
    s = min(1.0, max(0.0, s))
    return (a[0] + (b[0] - a[0]) * s, a[1] + (b[1] - a[1]) * s, a[2] + (b[2] - a[2]) * s)


class World:
    """Ground truth: where objects are, who holds them, who placed which leaf."""

    def __init__(self, tree: Tree) -> None:
        self.tree = tree
        self.position: Dict[str, Point] = {name: spec.start for name, spec in tree.objects.items()}
        self.holder: Dict[str, str] = {}
        self.placed_by: Dict[str, str] = {}       # leaf -> agent
        self.placed_at: Dict[str, float] = {}
        self.violations: List[str] = []

    def available(self) -> List[Node]:
        """Leaves the task's order allows now."""
        return available_leaves(self.tree, set(self.placed_by))

    def allows(self, leaf: str) -> bool:
        """May `leaf` be started now?"""
        return any(n.name == leaf for n in self.available())

    def grasp(self, leaf: Node, agent: str) -> str:
        """Take the leaf's object; returns why not, or ''."""
        if leaf.name in self.placed_by:
            return "already placed by %s" % self.placed_by[leaf.name]
        if leaf.object in self.holder:
            return "object held by %s" % self.holder[leaf.object]
        self.holder[leaf.object] = agent
        return ""

    def place(self, leaf: Node, agent: str, t: float) -> None:
        """Put the object at its goal: the leaf is done, by `agent`."""
        self.holder.pop(leaf.object, None)
        self.position[leaf.object] = self.tree.objects[leaf.object].goal
        if leaf.name in self.placed_by:
            self.violations.append("%.2f s: %s placed %s, already placed by %s"
                                   % (t, agent, leaf.name, self.placed_by[leaf.name]))
        for ancestor in self.tree.ancestors(leaf):
            if ancestor.kind == Kind.OR:
                others = [n for n in self.tree.leaves_under(ancestor) if n.name in self.placed_by
                          and leaf.name in self.tree.conflicts[n.name]]
                if others:
                    self.violations.append("%.2f s: %s placed %s under OR %s, whose alternative %s was "
                                           "already done" % (t, agent, leaf.name, ancestor.name,
                                                             others[0].name))
        self.placed_by[leaf.name] = agent
        self.placed_at[leaf.name] = t

    def put_down(self, leaf: Node, at: Point) -> None:
        """Let go of the object where it is."""
        self.holder.pop(leaf.object, None)
        self.position[leaf.object] = (at[0], at[1], 0.0)


class SimArm:
    """A robot's arm: pick-and-place phases timed from distances; honours hold and cancel."""

    def __init__(self, agent: str, config: ArmConfig, world: World, home: Point) -> None:
        self.agent = agent
        self.config = config
        self.world = world
        self.home = home
        self.position: Point = home
        self.leaf: Optional[Node] = None
        self.phase = "idle"
        self.phase_from: Point = home
        self.phase_to: Point = home
        self.phase_time = 0.0
        self.elapsed = 0.0
        self.held = False
        self.results: List[ExecResult] = []

    def efficiency(self, leaf: Node) -> float:
        """Higher when the end effector is nearer the object; 0 when the object is out of reach."""
        position = self.world.position[leaf.object]
        if _dist(self.config.base, position) > self.config.reach:
            return 0.0
        return 1.0 / (1.0 + _dist(self.position, position))

    def send(self, command: Command) -> None:
        """Executor interface: start / cancel / hold / resume."""
        if command.action == Action.START:
            putting_down = self.phase == "put_down" and self.leaf is not None
            if putting_down:                       # a new goal preempts: let go of the old object first
                self.world.put_down(self.leaf, self.position)
            self.leaf = self.world.tree.node(command.leaf)
            self.held = False
            self._go("reach", self.world.position[self.leaf.object])
            if putting_down:
                self.phase_time += self.config.place_time
        elif command.action == Action.CANCEL and self.leaf is not None and self.leaf.name == command.leaf:
            if self.world.holder.get(self.leaf.object) == self.agent:
                self._go("put_down", self.position, self.config.place_time)
            else:
                self.leaf = None
                self._go("return", self.home)
            self.held = False
        elif command.action == Action.HOLD:
            self.held = True
        elif command.action == Action.RESUME:
            self.held = False

    def _go(self, phase: str, target: Point, duration: Optional[float] = None) -> None:
        self.phase, self.phase_from, self.phase_to, self.elapsed = phase, self.position, target, 0.0
        self.phase_time = duration if duration is not None else _dist(self.position, target) / self.config.speed

    def update(self, dt: float, t: float) -> None:
        """Advance by dt; finished behaviours land in `results`."""
        if self.phase == "idle" or self.held:
            return
        self.elapsed += dt
        progress = self.elapsed / self.phase_time if self.phase_time > 0 else 1.0
        self.position = _lerp(self.phase_from, self.phase_to, progress)
        leaf = self.leaf
        if leaf is not None and self.world.holder.get(leaf.object) == self.agent:
            self.world.position[leaf.object] = self.position
        if progress < 1.0:
            return
        if self.phase == "reach":
            self._go("grasp", self.position, self.config.grasp_time)
        elif self.phase == "grasp":
            why = self.world.grasp(leaf, self.agent)
            if why:
                self.results.append(ExecResult(leaf.name, False, why))
                self.leaf = None
                self._go("return", self.home)
            else:
                self._go("carry", self.world.tree.objects[leaf.object].goal)
        elif self.phase == "carry":
            self._go("place", self.position, self.config.place_time)
        elif self.phase == "place":
            self.world.place(leaf, self.agent, t)
            self.results.append(ExecResult(leaf.name, True))
            self.leaf = None
            self._go("return", self.home)
        elif self.phase == "put_down":
            self.world.put_down(leaf, self.position)
            self.results.append(ExecResult(leaf.name, False, "cancelled"))
            self.leaf = None
            self._go("return", self.home)
        else:
            self.phase = "idle"


class Motion(Protocol):
    """How a person's hand moves in a phase (reach, grasp, carry, place, return)."""

    def plan(self, phase: str, start: Point, target: Point, duration: float) -> Any:
        """A path with `duration` (s) and `at(t)` (position at t s into the phase)."""


class SimPerson:
    """A person following a script or a random policy, with an ideal intention tracker."""

    def __init__(self, agent: str, config: PersonConfig, world: World, steps: Optional[List[Step]],
                 rng: Optional[random.Random], robots: Sequence[SimArm], motion: Optional[Motion] = None) -> None:
        self.agent = agent
        self.motion = motion                    # None: straight lines at constant speed
        self.config = config
        self.world = world
        self.steps = list(steps) if steps is not None else None
        self.rng = rng
        self.robots = robots
        self.position: Point = config.home
        self.target: Optional[Node] = None
        self.step: Optional[Step] = None
        self.phase = "idle"
        self.phase_from: Point = config.home
        self.phase_to: Point = config.home
        self.phase_time = 0.0
        self.elapsed = 0.0
        self.path: Any = None                   # the motion's path of the phase, if any
        self.wait_until = 0.0
        self.listening = 0                     # open questions addressed to this person
        self.reported: Dict[str, ObjectObservation] = {}
        self.started_at: Dict[str, float] = {}
        self.reach_starts: List[Tuple[float, str]] = []

    # ------------------------------------------------------------- decisions

    def _next_step(self, t: float) -> None:
        if self.steps is not None:
            while self.steps:
                step = self.steps[0]
                leaf = next((n for n in self.world.tree.leaves if n.object == step.object), None)
                if leaf is None or leaf.name in self.world.placed_by:
                    self.steps.pop(0)                # done by someone already: skip it
                    continue
                if not self.world.allows(leaf.name):
                    return                           # the task does not allow it yet: wait
                self.steps.pop(0)
                self._begin(leaf, step, t)
                return
            return
        assert self.rng is not None
        free = [n for n in self.world.available() if n.object not in self.world.holder]
        if not free:
            return
        robot_targets = {arm.leaf.name for arm in self.robots if arm.leaf is not None}
        others = [n for n in free if n.name not in robot_targets]
        pool = others if others and self.rng.random() < 0.7 else free
        leaf = self.rng.choice(pool)
        answers = tuple(self.rng.choice(["yes", "no", "no", "yes", "", "banana"]) for _ in range(2))
        self._begin(leaf, Step(leaf.object, answers, self.rng.uniform(0.0, 1.5)), t)

    def _begin(self, leaf: Node, step: Step, t: float) -> None:
        self.target, self.step = leaf, step
        self.phase = "wait"
        self.wait_until = t + step.delay

    def answers_for(self, issue: Issue) -> Tuple[str, ...]:
        """What this person says when asked about `issue`."""
        if self.step is None or self.target is None:
            return ("yes",)                          # not going for anything: let the robot have it
        if self.world.holder.get(self.target.object) == self.agent:
            return ("no",)                           # already holding it
        return self.step.answers

    def on_resolution(self, resolution: Resolution, t: float) -> None:
        """The robot keeps the object: go elsewhere, starting from where the hand is."""
        if resolution.winner == self.agent or self.target is None:
            return
        self._abandon(t)

    def _abandon(self, t: float) -> None:
        if self.target is not None and self.world.holder.get(self.target.object) == self.agent:
            self.world.put_down(self.target, self.position)
        self.target, self.step = None, None
        self._go("return", self.config.home, self.config.return_time)

    # ------------------------------------------------------------- motion

    def _go(self, phase: str, target: Point, duration: float) -> None:
        self.phase, self.phase_from, self.phase_to = phase, self.position, target
        self.phase_time, self.elapsed = duration, 0.0
        self.path = self.motion.plan(phase, self.position, target, duration) if self.motion else None
        if self.path is not None:
            self.phase_time = self.path.duration

    def update(self, dt: float, t: float) -> None:
        """Advance by dt."""
        if self.listening:
            return                                   # a person listening to the robot's question
        if self.phase in ("idle", "return") and self.target is None:
            if self.phase == "return":
                self._advance(dt)
                if self.elapsed >= self.phase_time:
                    self.phase = "idle"
            if self.phase == "idle":
                self._next_step(t)
            return
        target = self.target
        assert target is not None
        if self.phase == "wait":
            if t >= self.wait_until:
                if target.name in self.world.placed_by or not self.world.allows(target.name):
                    self._abandon(t)
                    return
                self.reach_starts.append((t, target.name))
                self._go("reach", self.world.position[target.object], self.config.reach_time)
            return
        self._advance(dt)
        if self.elapsed < self.phase_time:
            return
        if self.phase == "reach":
            if target.name in self.world.placed_by or not self.world.allows(target.name) \
                    or self.world.grasp(target, self.agent):
                self._abandon(t)                     # gone, taken, or no longer allowed
                return
            self._go("grasp", self.position, self.config.grasp_time)
        elif self.phase == "grasp":
            self._go("carry", self.world.tree.objects[target.object].goal, self.config.carry_time)
        elif self.phase == "carry":
            self._go("place", self.position, self.config.place_time)
        elif self.phase == "place":
            self.world.place(target, self.agent, t)
            self.target, self.step = None, None
            self._go("return", self.config.home, self.config.return_time)

    def _advance(self, dt: float) -> None:
        self.elapsed += dt
        if self.path is not None:
            self.position = tuple(float(v) for v in self.path.at(self.elapsed))   # type: ignore[assignment]
        else:
            progress = self.elapsed / self.phase_time if self.phase_time > 0 else 1.0
            self.position = _lerp(self.phase_from, self.phase_to, progress)
        if self.target is not None and self.world.holder.get(self.target.object) == self.agent:
            self.world.position[self.target.object] = self.position

    # ------------------------------------------------------------- the ideal tracker

    def observations(self, t: float) -> List[ObjectObservation]:
        """Object statuses that changed since the last call."""
        out = []
        for name in self.world.tree.objects:
            started = done = False
            chance = 0.0
            leaf = self.target
            if leaf is not None and leaf.object == name and self.phase != "wait":
                share = 1.0 if self.phase != "reach" else self.elapsed / max(1e-9, self.phase_time)
                started = share >= self.config.started_after
                chance = round(10.0 * share, 3)
            placed = [l for l in self.world.tree.leaves if l.object == name
                      and self.world.placed_by.get(l.name) == self.agent]
            if placed:
                done, started, chance = True, False, 0.0
            obs = ObjectObservation(name, chance, started, done)
            if self.reported.get(name) != obs:
                self.reported[name] = obs
                out.append(obs)
                if started and name not in self.started_at:
                    self.started_at[name] = t
        return out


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
