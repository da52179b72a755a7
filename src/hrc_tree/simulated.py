"""The simulated agents of the dry run and of the ROS stand-ins (fake_arm, human_script, sim_human):
the world (where the objects are, who holds and who placed them), a robot's arm whose
pick-and-place takes the time its distances say, and a person who follows a human script or a
random policy, seen by an ideal intention tracker, and the robot's dialogue (the real
hrc_tree.dialogue.Negotiator) with simulated speech between them. No ROS, no clock: each is advanced
by its caller with explicit time."""

import math
import random
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Protocol, Sequence, Set, Tuple, Union

from hrc_tree import dialogue, settings
from hrc_tree.common import Action, Kind, LineKind
from hrc_tree.engine import Command, ExecResult, Executor, Issue, ObjectObservation, Resolution
from hrc_tree.files import read_yaml
from hrc_tree.tree import Node, Point, Tree, TreeError, available_leaves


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

    def __post_init__(self) -> None:
        if self.speed <= 0:
            raise ValueError("speed: expected a number > 0 (m/s), got %r" % (self.speed,))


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
    patience: float = 2.0            # s the hand waits at an object someone else has or goes for

    def __post_init__(self) -> None:
        if not 0.0 <= self.started_after <= 1.0:
            raise ValueError("started_after: expected a share of the reach, 0 to 1, got %r" % (self.started_after,))


@dataclass
class TalkConfig:
    """How long simulated speech takes (the dialogue's own timings: config/dialogue.yaml)."""

    question_time: float = 3.0       # s to say a line (the question, a reply)
    reply_time: float = 1.0          # s from the end of the question to the end of the answer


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
    objects = {leaf.leaf_object for leaf in tree.leaves}
    steps = []
    for i, item in enumerate(data["steps"]):
        where = "steps[%d]" % i
        if not isinstance(item, dict) or "object" not in item:
            raise TreeError(path, where, "a step is a mapping with at least 'object'")
        bad = sorted(set(item) - {"object", "answer", "delay"})
        if bad:
            raise TreeError(path, where, "unknown key(s) %s (expected object, answer, delay)" % ", ".join(bad))
        if not isinstance(item["object"], str):
            raise TreeError(path, where + "/object", "expected an object name, got %r" % (item["object"],))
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
        if leaf.leaf_object in self.holder:
            return "object held by %s" % self.holder[leaf.leaf_object]
        self.holder[leaf.leaf_object] = agent
        return ""

    def place(self, leaf: Node, agent: str, t: float) -> None:
        """Put the object at its goal: the leaf is done, by `agent`."""
        self.holder.pop(leaf.leaf_object, None)
        self.position[leaf.leaf_object] = self.tree.objects[leaf.leaf_object].goal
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
        self.holder.pop(leaf.leaf_object, None)
        self.position[leaf.leaf_object] = (at[0], at[1], 0.0)


class SimArm(Executor):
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
        position = self.world.position[leaf.leaf_object]
        if math.dist(self.config.base, position) > self.config.reach:
            return 0.0
        return 1.0 / (1.0 + math.dist(self.position, position))

    def send(self, command: Command) -> None:
        """Executor interface: start / cancel / hold / resume."""
        if command.action == Action.START:
            putting_down = self.leaf if self.phase == "put_down" else None
            if putting_down is not None:           # a new goal preempts: let go of the old object first
                self.world.put_down(putting_down, self.position)
            self.leaf = self.world.tree.node(command.leaf)
            self.held = False
            self._go("reach", self.world.position[self.leaf.leaf_object])
            if putting_down is not None:
                self.phase_time += self.config.place_time
        elif command.action == Action.CANCEL and self.leaf is not None and self.leaf.name == command.leaf:
            if self.world.holder.get(self.leaf.leaf_object) == self.agent:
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
        self.phase_time = duration if duration is not None else math.dist(self.position, target) / self.config.speed

    def update(self, dt: float, t: float) -> None:
        """Advance by dt; finished behaviours land in `results`."""
        if self.phase == "idle" or self.held:
            return
        self.elapsed += dt
        progress = self.elapsed / self.phase_time if self.phase_time > 0 else 1.0
        self.position = _lerp(self.phase_from, self.phase_to, progress)
        leaf = self.leaf
        if leaf is not None and self.world.holder.get(leaf.leaf_object) == self.agent:
            self.world.position[leaf.leaf_object] = self.position
        if progress < 1.0:
            return
        if self.phase == "return":
            self.phase = "idle"
            return
        assert leaf is not None                    # every phase but idle and return has a leaf
        if self.phase == "reach":
            self._go("grasp", self.position, self.config.grasp_time)
        elif self.phase == "grasp":
            why = self.world.grasp(leaf, self.agent)
            if why:
                self.results.append(ExecResult(leaf.name, False, why))
                self.leaf = None
                self._go("return", self.home)
            else:
                self._go("carry", self.world.tree.objects[leaf.leaf_object].goal)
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


class Robot(Protocol):
    """What a simulated person sees of a robot: the leaf it is going for (a SimArm, or a view of
    a robot's published status)."""

    leaf: Optional[Node]


class Motion(Protocol):
    """How a person's hand moves in a phase (reach, grasp, carry, place, return)."""

    def plan(self, phase: str, start: Point, target: Point, duration: float) -> Any:
        """A path with `duration` (s) and `at(t)` (position at t s into the phase)."""


class SimPerson:
    """A person following a script or a random policy, with an ideal intention tracker."""

    def __init__(self, agent: str, config: PersonConfig, world: World, steps: Optional[List[Step]],
                 rng: Optional[random.Random], robots: Sequence[Robot], motion: Optional[Motion] = None) -> None:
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
        self.still: Set[str] = set()           # open issues raised with this person (it stands still)
        self.plans: Dict[str, List[str]] = {}  # issue id -> the answers still to say when asked
        self.settled: Set[str] = set()         # issue ids answered (an open one is published again)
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
        self._begin(leaf, Step(leaf.leaf_object, answers, self.rng.uniform(0.0, 1.5)), t)

    def _begin(self, leaf: Node, step: Step, t: float) -> None:
        self.target, self.step = leaf, step
        self.phase = "wait"
        self.wait_until = t + step.delay

    def answers_for(self, issue: Issue) -> Tuple[str, ...]:
        """What this person says when asked about `issue`."""
        if self.step is None or self.target is None:
            return ("yes",)                          # not going for anything: let the robot have it
        if self.world.holder.get(self.target.leaf_object) == self.agent:
            return ("no",)                           # already holding it
        return self.step.answers

    def hear_issue(self, issue: Issue) -> None:
        """The robot raised `issue` with this person: know the answers to give, from what the person is
        doing now (each issue once: one published again while open, or after it was settled, changes
        nothing). The person stands still, listening, until it is settled."""
        if self.agent not in issue.agents or issue.id in self.plans or issue.id in self.settled:
            return
        self.plans[issue.id] = list(self.answers_for(issue))
        self.still.add(issue.id)

    def answer(self, issue_id: str) -> str:
        """The words for the robot's next question about an issue this person heard ('' is silence):
        the planned answers in turn, the last one again; nothing for an issue not open with it."""
        plan = self.plans.get(issue_id)
        if not plan:
            return ""
        return plan.pop(0) if len(plan) > 1 else plan[0]

    def on_resolution(self, resolution: Resolution, t: float) -> None:
        """An issue with this person is settled; when the robot keeps the object, go elsewhere,
        starting from where the hand is. Resolutions of other issues change nothing."""
        if self.plans.pop(resolution.issue_id, None) is None:
            return
        self.settled.add(resolution.issue_id)
        self.still.discard(resolution.issue_id)
        if resolution.winner == self.agent or self.target is None:
            return
        self._abandon(t)

    def _abandon(self, t: float) -> None:
        if self.target is not None and self.world.holder.get(self.target.leaf_object) == self.agent:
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
        if self.still:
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
                self._go("reach", self.world.position[target.leaf_object], self.config.reach_time)
            return
        self._advance(dt)
        if self.elapsed < self.phase_time:
            return
        if self.phase == "reach":
            if target.name in self.world.placed_by or not self.world.allows(target.name):
                self._abandon(t)                     # gone, or no longer allowed
                return
            if self.world.grasp(target, self.agent):
                if self.elapsed < self.phase_time + self.config.patience:
                    return                           # someone has it or goes for it: wait at it a moment
                self._abandon(t)
                return
            self._go("grasp", self.position, self.config.grasp_time)
        elif not self.world.allows(target.name):
            self._abandon(t)                         # an alternative of it was done meanwhile: put it down
        elif self.phase == "grasp":
            self._go("carry", self.world.tree.objects[target.leaf_object].goal, self.config.carry_time)
        elif self.phase == "carry":
            self._go("place", self.position, self.config.place_time)
        elif self.phase == "place":
            self.world.place(target, self.agent, t)
            self.target, self.step = None, None
            self._go("return", self.config.home, self.config.return_time)

    def _advance(self, dt: float) -> None:
        self.elapsed += dt
        if self.path is not None:
            x, y, z = (float(v) for v in self.path.at(self.elapsed))
            self.position = (x, y, z)
        else:
            progress = self.elapsed / self.phase_time if self.phase_time > 0 else 1.0
            self.position = _lerp(self.phase_from, self.phase_to, progress)
        if self.target is not None and self.world.holder.get(self.target.leaf_object) == self.agent:
            self.world.position[self.target.leaf_object] = self.position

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
            placed = [leaf for leaf in self.world.tree.leaves if leaf.object == name
                      and self.world.placed_by.get(leaf.name) == self.agent]
            if placed:
                done, started, chance = True, False, 0.0
            obs = ObjectObservation(name, chance, started, done)
            if self.reported.get(name) != obs:
                self.reported[name] = obs
                out.append(obs)
                if started and name not in self.started_at:
                    self.started_at[name] = t
        return out


# --------------------------------------------------------------------------- the dialogue


DialogueOutput = Union[dialogue.Line, dialogue.Resolve]


class SimDialogue:
    """The robot's dialogue as the `dialogue` node runs it (a hrc_tree.dialogue.Negotiator: its
    retries, its OR questions, its follow-up), with simulated speech: every line the robot says
    takes `question_time`; the person (if any) answers each question `reply_time` after its end
    with SimPerson.answer. The robot's Hold actions are not simulated: the engine's own hold
    keeps a simulated arm still while its issue is open."""

    def __init__(self, talk: TalkConfig, config: dialogue.DialogueConfig,
                 person: Optional[SimPerson] = None) -> None:
        self.talk = talk
        self.person = person
        self.negotiator = dialogue.Negotiator(config)
        self.issues: Dict[str, Issue] = {}
        self._speech_ends: List[float] = []          # when each line being said ends
        self._words: List[Tuple[float, str]] = []    # (when heard, words) still to come

    def ask(self, issue: Issue, t: float) -> None:
        """A new Issue (each id once)."""
        if issue.id in self.issues:
            return
        self.issues[issue.id] = issue
        if self.person is not None:
            self.person.hear_issue(issue)
        self.negotiator.on_issue(issue, t)

    def see(self, observations: Sequence[ObjectObservation], t: float) -> None:
        """What the intention tracker says of the objects (the follow-up question watches them)."""
        for obs in observations:
            self.negotiator.on_object_status(obs.object, obs.started, obs.done, t)

    def update(self, t: float) -> List[DialogueOutput]:
        """Advance to `t`: the lines said and heard and the resolutions decided, in order."""
        for end in [e for e in self._speech_ends if e <= t]:
            self._speech_ends.remove(end)
            self.negotiator.on_speech_done(t)
        for when, words in [w for w in self._words if w[0] <= t]:
            self._words.remove((when, words))
            self.negotiator.on_heard(words, t)
        out: List[DialogueOutput] = []
        for action in self.negotiator.tick(t):
            if isinstance(action, dialogue.Say):
                self._speech_ends.append(max([t] + self._speech_ends) + self.talk.question_time)
            elif isinstance(action, dialogue.Line):
                out.append(action)
                if action.kind in (LineKind.QUESTION, LineKind.FOLLOW_UP) and self.person is not None:
                    words = self.person.answer(action.issue_id)
                    if words:
                        self._words.append((self._speech_ends[-1] + self.talk.reply_time, words))
            elif isinstance(action, dialogue.Resolve):
                out.append(action)
        return out
