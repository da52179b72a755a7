"""Activation-spreading controller: one per agent, ticked at a fixed rate (docs/DESIGN.md §4).

The controller is plain Python driven by method calls with explicit time stamps. Inputs are queued
(`on_peer_status`, `on_exec_result`, `on_object_status`, `on_resolution`, `on_world`, `set_paused`,
`adopt`) and consumed by `tick(now)`, which returns the agent's whole tree status, executor commands,
new issues and the state changes.

Agent kinds: ``robot`` (selects and executes leaves through an injected executor) and ``human`` (the
robot's model of a person: driven by the intention tracker's object statuses, never selects).
"""

import math
from dataclasses import dataclass, field
from typing import Callable, Dict, Iterable, List, NamedTuple, Optional, Sequence, Set, Tuple

from hrc_tree.common import Action, AgentKind, Kind, State
from hrc_tree.tree import Node, Tree


@dataclass
class EngineParams:
    """Tuning of one controller; every field is a ROS param of the task_tree node."""

    threshold: float = 0.1      # activation level above which a node is eligible
    falloff: float = 0.5        # per-tick decay of a level that is no longer refreshed
    peer_timeout: float = 1.0   # s of silence after which a peer's claims lapse
    max_attempts: int = 2       # failed executions of a leaf before this robot leaves it to others
    yield_hold: float = 15.0    # s a robot stays off a leaf it yielded, after the peer stops working on it
    issue_timeout: float = 60.0  # s without a Resolution after which the robot yields to the human


@dataclass(frozen=True)
class NodeStatus:
    """One node of a TreeStatus, as published (mirrors hrc_tree/NodeStatus.msg)."""

    name: str
    kind: str
    state: str
    activation_level: float
    activation_potential: float
    object: str
    best_leaf: str


class TreeStatus(NamedTuple):
    """An agent's whole tree at one tick. Per-node fields are parallel sequences in tree order."""

    agent: str
    kind: str
    index: int
    tick: int
    stamp: float
    names: Sequence[str]
    states: Sequence[str]
    levels: Sequence[float]
    potentials: Sequence[float]
    best_leaves: Sequence[str]
    kinds: Sequence[str] = ()
    objects: Sequence[str] = ()

    def state_of(self, name: str) -> str:
        """The state of node `name` (ValueError if unknown)."""
        return self.states[list(self.names).index(name)]

    def nodes(self) -> List[NodeStatus]:
        """Every node as a NodeStatus."""
        kinds = self.kinds or [""] * len(self.names)
        objects = self.objects or [""] * len(self.names)
        return [NodeStatus(*row) for row in zip(self.names, kinds, self.states, self.levels,
                                                 self.potentials, objects, self.best_leaves)]


@dataclass(frozen=True)
class ExecResult:
    """What the executor reports when a leaf's behaviour ends."""

    leaf: str
    success: bool
    reason: str = ""


@dataclass(frozen=True)
class ObjectObservation:
    """The intention tracker's view of one object (mirrors hrc_tree/ObjectStatus.msg)."""

    object: str
    chance: float = 0.0
    started: bool = False
    done: bool = False
    sim_score: float = 0.0


@dataclass(frozen=True)
class Issue:
    """A collision between this robot and a human: somebody must ask."""

    id: str
    node: str
    object: str
    other_node: str
    other_object: str
    agents: Tuple[str, ...]
    kind: str = "collision"


@dataclass(frozen=True)
class Resolution:
    """The answer to an Issue: which agent keeps the node."""

    issue_id: str
    node: str
    winner: str
    heard: str = ""


@dataclass(frozen=True)
class Command:
    """An order to the executor: start / cancel / hold / resume a leaf."""

    action: str
    leaf: str
    object: str


@dataclass(frozen=True)
class StateChange:
    """A node's display state changed during a tick."""

    node: str
    old: str
    new: str


@dataclass(frozen=True)
class Conflict:
    """Two robots on the same node (or OR alternatives): settled without dialogue."""

    node: str
    other_node: str
    agents: Tuple[str, ...]
    winner: str


@dataclass
class TickResult:
    """Everything one tick produced."""

    status: TreeStatus
    commands: List[Command] = field(default_factory=list)
    issues: List[Issue] = field(default_factory=list)
    changes: List[StateChange] = field(default_factory=list)
    conflicts: List[Conflict] = field(default_factory=list)
    warnings: List[str] = field(default_factory=list)


class Executor:
    """Interface of an injected executor: receives commands; must not block."""

    def send(self, command: Command) -> None:  # pragma: no cover - interface
        """Act on `command` asynchronously; report the outcome later with on_exec_result."""
        raise NotImplementedError


Efficiency = Callable[[Node], float]
Claim = Optional[Tuple[float, int]]
_DONE_CLAIM = (float("inf"), 0)


@dataclass
class _Peer:
    agent: str
    kind: str
    index: int
    tick: int
    received: float
    states: List[str]
    potentials: List[float]
    working: List[int]


@dataclass
class _OpenIssue:
    issue: Issue
    leaf: int
    peer: str
    raised: float


class Controller:
    """The activation-spreading controller of one agent over its own copy of the task tree."""

    def __init__(self, tree: Tree, agent: str, kind: str = AgentKind.ROBOT, index: int = 0,
                 efficiency: Optional[Efficiency] = None, executor: Optional[Executor] = None,
                 params: Optional[EngineParams] = None, issue_prefix: str = "") -> None:
        if kind not in tuple(AgentKind):
            raise ValueError("agent kind must be one of %s, got %r" % (", ".join(tuple(AgentKind)), kind))
        self.tree = tree
        self.agent = agent
        self.kind = kind
        self.index = index
        self.efficiency: Efficiency = efficiency or (lambda leaf: 1.0)
        self.executor = executor
        self.params = params or EngineParams()
        self.issue_prefix = issue_prefix or agent   # issue ids: "<prefix>-<n>" (unique per incarnation)
        nodes = tree.nodes
        self._names = tuple(n.name for n in nodes)
        self._kinds = tuple(n.kind for n in nodes)
        self._objects = tuple(n.object or "" for n in nodes)
        self._index_of = {n.name: n.index for n in nodes}
        self._children = [[c.index for c in n.children] for n in nodes]
        self._parent = [n.parent.index if n.parent is not None else -1 for n in nodes]
        self._leaves = [n.index for n in nodes if n.is_leaf]
        self._inner_bottom_up = [n.index for n in reversed(nodes) if not n.is_leaf]
        self._has_or = any(k == Kind.OR for k in self._kinds)
        self._rivals = {tree.by_name[name].index: [tree.by_name[r].index for r in rivals]
                        for name, rivals in tree.conflicts.items()}
        self._leaves_of_object: Dict[str, List[int]] = {}
        for i in self._leaves:
            self._leaves_of_object.setdefault(self._objects[i], []).append(i)
        self.reset()

    # ------------------------------------------------------------------ control

    def reset(self) -> None:
        """Forget all progress; the task is stopped until start()."""
        n = len(self._names)
        self.running = False
        self.tick_count = 0
        self._done = [False] * n
        self._done_count = 0
        self._spread_key: Optional[Tuple[object, ...]] = None
        self._spread_cache: Tuple[List[float], List[bool]] = ([], [])
        self._own_done: Set[int] = set()
        self._peer_done: Set[int] = set()
        self._world_done: Set[int] = set()    # leaves whose object the world shows resting at its goal
        self._unavailable: Set[int] = set()   # leaves whose object is at its goal or in a hand: not started
        self._paused = False                  # robot: start no new leaf (perception silent, arm busy)
        self._level = [0.0] * n
        self._potential = [0.0] * n
        self._best = [""] * n
        self._states = [State.INACTIVE] * n
        self._peers: Dict[str, _Peer] = {}
        self._inbox: List[Tuple[str, object]] = []
        self._executing = -1          # robot: the leaf its executor runs
        self._claim_potential = 0.0   # robot: potential frozen when it claimed that leaf
        self._held = False
        self._attempts: Dict[int, int] = {}
        self._yielded: Dict[int, float] = {}   # leaf -> time until which the robot stays off it
        self._open: Optional[_OpenIssue] = None
        self._settled: Dict[str, Tuple[int, str]] = {}   # issue id -> (leaf, winner), robot
        self._agreed: Set[Tuple[int, str]] = set()   # (leaf, peer) collisions settled for the robot
        self._issue_count = 0
        self._observations: Dict[str, ObjectObservation] = {}
        self._conceded: Set[int] = set()    # human model: leaves the human left to a robot
        self._human_working: Set[int] = set()

    def start(self) -> None:
        """Start the task: the root gets activation level 1.0 from the next tick on."""
        self.running = True

    # ------------------------------------------------------------------ inputs (queued)

    def on_peer_status(self, status: TreeStatus, received: float) -> None:
        """Queue a peer's tree status; `received` is the local time it arrived."""
        self._inbox.append(("peer", (status, received)))

    def on_exec_result(self, result: ExecResult) -> None:
        """Queue the executor's outcome for a leaf."""
        self._inbox.append(("result", result))

    def on_object_status(self, observation: ObjectObservation) -> None:
        """Queue the intention tracker's latest view of an object (human model)."""
        self._inbox.append(("object", observation))

    def on_resolution(self, resolution: Resolution) -> None:
        """Queue the answer to an Issue."""
        self._inbox.append(("resolution", resolution))

    def on_world(self, unavailable: Iterable[str], resting: Iterable[str]) -> None:
        """Queue what the world shows: the objects at their goals or in someone's hand now (their
        leaves are never started) and those resting at their goals (their leaves are DONE, whoever
        placed them)."""
        self._inbox.append(("world", (frozenset(unavailable), frozenset(resting))))

    def set_paused(self, paused: bool) -> None:
        """Queue whether this robot may start a new leaf (a leaf under way goes on)."""
        self._inbox.append(("paused", paused))

    def adopt(self, leaf: str, held: bool = False, peer: str = "") -> None:
        """Queue, for a restarted robot, the leaf its arm is already working on: it becomes this
        robot's execution (a START, which the arm continues). `held`: the arm is held for a question
        a previous incarnation raised with `peer`; it stays open until a Resolution on that leaf
        comes (or issue_timeout passes)."""
        self._inbox.append(("adopt", (leaf, held, peer)))

    # ------------------------------------------------------------------ the tick

    def tick(self, now: float) -> TickResult:
        """Run one control cycle at time `now` (seconds) and return what it produced."""
        self.tick_count += 1
        out = TickResult(status=None)  # type: ignore[arg-type]
        inbox, self._inbox = self._inbox, []
        for what, item in inbox:
            if what == "peer":
                self._ingest_peer(item[0], item[1], out)  # type: ignore[index]
            elif what == "result":
                self._ingest_result(item, out)  # type: ignore[arg-type]
            elif what == "object":
                self._ingest_object(item, out)  # type: ignore[arg-type]
            elif what == "world":
                self._ingest_world(*item)  # type: ignore[misc]
            elif what == "paused":
                self._paused = bool(item)
            elif what == "adopt":
                self._adopt(*item, now, out)  # type: ignore[misc]
            else:
                self._ingest_resolution(item, now, out)  # type: ignore[arg-type]
        timeout = self.params.peer_timeout
        live = [p for p in self._peers.values() if now - p.received <= timeout] if self._peers else []
        peer_working: Dict[int, List[_Peer]] = {}
        for peer in live:
            for i in peer.working:
                peer_working.setdefault(i, []).append(peer)

        if self.kind == AgentKind.HUMAN:
            self._update_human_done()
        done_count = len(self._own_done) + len(self._peer_done) + len(self._world_done)
        if done_count != self._done_count:      # DONE only grows: the count tells when to redo it
            self._done_count = done_count
            self._compute_done()
        if self._executing >= 0 and self._done[self._executing]:
            self._stop_executing(out, Action.CANCEL)           # a peer (or the world) says it is done
        if self.kind == AgentKind.HUMAN and self._has_or:
            # what the task's order allows, whatever the agents' claims: a person going for an OR
            # alternative that another agent has claimed is a collision, not something to ignore
            self._update_human_working(self._spread(self._compute_claims(set(), {}))[1])
        # spreading depends only on DONE, who works where (through the ORs) and whether the task runs
        key: Tuple[object, ...] = (done_count, self.running)
        if self._has_or:
            key += (frozenset(self._own_working()),
                    frozenset((i, p.agent) for i, peers in peer_working.items() for p in peers))
        if key != self._spread_key:
            claims = self._compute_claims(self._own_working(), peer_working) if self._has_or else None
            self._spread_key = key
            self._spread_cache = self._spread(claims)
        spread, eligible = self._spread_cache
        if self.kind == AgentKind.HUMAN and not self._has_or:
            self._update_human_working(eligible)
        self._update_levels(spread)
        self._compute_potentials(eligible, peer_working, now)
        if self.kind == AgentKind.ROBOT:
            self._settle_conflicts(live, now, out)
            self._select(eligible, out)
        self._publish(eligible, now, out)
        return out

    # ------------------------------------------------------------------ ingest

    def _ingest_peer(self, status: TreeStatus, received: float, out: TickResult) -> None:
        if status.agent == self.agent:
            return
        if tuple(status.names) != self._names:
            if set(status.names) != set(self._names):
                missing = sorted(set(self._names) - set(status.names))[:3]
                extra = sorted(set(status.names) - set(self._names))[:3]
                out.warnings.append(
                    "peer %r runs a different tree (missing %s, unknown %s): its status is ignored"
                    % (status.agent, missing or "-", extra or "-"))
                return
            order = [list(status.names).index(name) for name in self._names]
            states = [status.states[j] for j in order]
            potentials = [float(status.potentials[j]) for j in order]
        else:
            states = list(status.states)
            potentials = list(map(float, status.potentials))
        if len(states) != len(self._names) or len(potentials) != len(self._names):
            out.warnings.append("peer %r sent a status whose fields have different lengths: ignored"
                                % status.agent)
            return
        bad = [s for s in set(states) if s not in tuple(State)]
        if bad or any(map(math.isnan, potentials)):
            out.warnings.append("peer %r sent invalid values (%s): ignored"
                                % (status.agent, "state %r" % bad[0] if bad else "NaN potential"))
            return
        leaves = self._leaves
        self._peer_done.update(i for i in leaves if states[i] == State.DONE)
        working = [i for i in leaves if states[i] == State.WORKING]
        self._peers[status.agent] = _Peer(status.agent, status.kind, status.index, status.tick,
                                          received, states, potentials, working)

    def _ingest_result(self, result: ExecResult, out: TickResult) -> None:
        i = self._index_of.get(result.leaf, -1)
        if i < 0 or self._kinds[i] != Kind.LEAF:
            out.warnings.append("executor result for unknown leaf %r ignored" % result.leaf)
            return
        if result.success:
            self._own_done.add(i)
        elif i == self._executing:
            self._attempts[i] = self._attempts.get(i, 0) + 1
            out.warnings.append("%s failed on %s (%s)" % (self.agent, result.leaf, result.reason or "no reason"))
        if i == self._executing:
            self._executing = -1
            self._held = False
            if self._open is not None and self._open.leaf == i:
                self._open = None

    def _ingest_object(self, observation: ObjectObservation, out: TickResult) -> None:
        if observation.object not in self._leaves_of_object:
            out.warnings.append("status for unknown object %r ignored" % observation.object)
            return
        if observation.chance != observation.chance or observation.sim_score != observation.sim_score:
            out.warnings.append("status for object %r has NaN values: ignored" % observation.object)
            return
        self._observations[observation.object] = observation

    def _ingest_world(self, unavailable: Set[str], resting: Set[str]) -> None:
        of = self._leaves_of_object
        self._unavailable = {i for obj in unavailable for i in of.get(obj, ())}
        self._world_done.update(i for obj in resting for i in of.get(obj, ()))

    def _adopt(self, leaf: str, held: bool, peer: str, now: float, out: TickResult) -> None:
        i = self._index_of.get(leaf, -1)
        if (self.kind != AgentKind.ROBOT or i < 0 or self._kinds[i] != Kind.LEAF or self._executing >= 0 or self._done[i]
                or i in self._world_done or i in self._peer_done or i in self._own_done):
            return
        self._executing = i
        self._claim_potential = max(float(self.efficiency(self.tree.nodes[i])), 1e-6)
        self._held = held
        self._command(out, Action.START, i)
        if held:                # a question of a previous incarnation: its id is not known here
            self._command(out, Action.HOLD, i)
            obj = self._objects[i]
            self._open = _OpenIssue(Issue("", leaf, obj, leaf, obj, (self.agent, peer)), i, peer, now)

    def _ingest_resolution(self, resolution: Resolution, now: float, out: TickResult) -> None:
        i = self._index_of.get(resolution.node, -1)
        if i < 0:
            out.warnings.append("resolution for unknown node %r ignored" % resolution.node)
            return
        if self.kind == AgentKind.HUMAN:
            if resolution.winner != self.agent:
                for leaf in [i] + self._rivals.get(i, []):
                    if leaf in self._human_working:
                        self._conceded.add(leaf)
            return
        issue = self._open
        inherited = (issue is not None and issue.issue.id == "" and issue.leaf == i
                     and resolution.issue_id.startswith(self.agent + "-"))
        if issue is None or (issue.issue.id != resolution.issue_id and not inherited):
            settled = self._settled.get(resolution.issue_id)
            # the follow-up of a "no" ("Should I place the X?" - "yes"): the yielded leaf is ours again
            if (resolution.winner == self.agent and resolution.issue_id.startswith(self.agent + "-")
                    and i in self._yielded):
                del self._yielded[i]
            # a question asked again (a restarted dialogue) and answered otherwise: the person's word
            elif (settled is not None and settled == (i, self.agent) and resolution.winner != self.agent
                  and self._executing == i):
                self._settled[resolution.issue_id] = (i, resolution.winner)
                self._yielded[i] = now + self.params.yield_hold
                self._stop_executing(out, Action.CANCEL)
            return                                         # another robot's, or one already settled
        self._settled[resolution.issue_id] = (issue.leaf, resolution.winner)
        self._agreed.add((issue.leaf, issue.peer))
        if resolution.winner == self.agent:
            self._close_issue(out, resume=True)
        else:
            self._yielded[issue.leaf] = now + self.params.yield_hold
            self._close_issue(out, resume=False)

    # ------------------------------------------------------------------ the passes

    def _update_human_done(self) -> None:
        """Human model: DONE follows the tracker's Done."""
        for obj, obs in self._observations.items():
            if obs.done:
                self._own_done.update(self._leaves_of_object[obj])

    def _update_human_working(self, allowed: List[bool]) -> None:
        """Human model: WORKING follows the tracker's Started, once the task's order allows the leaf."""
        working: Set[int] = set()
        for obj, obs in self._observations.items():
            for i in self._leaves_of_object[obj]:
                if not obs.started:
                    self._conceded.discard(i)              # a new episode: the concession is spent
                elif allowed[i] and i not in self._conceded:
                    working.add(i)
        self._human_working = working

    def _own_working(self) -> Set[int]:
        if self.kind == AgentKind.ROBOT:
            return {self._executing} if self._executing >= 0 else set()
        return self._human_working

    def _compute_done(self) -> None:
        done = self._done
        for i in self._leaves:
            if not done[i] and (i in self._own_done or i in self._peer_done or i in self._world_done):
                done[i] = True
        kinds, children = self._kinds, self._children
        for i in self._inner_bottom_up:
            if done[i]:
                continue
            if kinds[i] == Kind.OR:
                done[i] = any(map(done.__getitem__, children[i]))
            else:
                done[i] = all(map(done.__getitem__, children[i]))

    def _compute_claims(self, working: Set[int], peer_working: Dict[int, List[_Peer]]) -> List[Claim]:
        """Per node, the strongest claim on a leaf below it, for OR commitment: a done leaf beats
        any claim; claims rank by claim potential, then the lower agent index (as conflicts do)."""
        claims: List[Claim] = [None] * len(self._names)
        done = self._done
        for i in self._leaves:
            if done[i]:
                claims[i] = _DONE_CLAIM
                continue
            ranks = [(p.potentials[i], -p.index) for p in peer_working.get(i, ())]
            if i in working:
                ranks.append((self._claim_potential if self.kind == AgentKind.ROBOT else self._potential[i], -self.index))
            if ranks:
                claims[i] = max(ranks)
        children = self._children
        for i in self._inner_bottom_up:
            ranks = [claims[c] for c in children[i] if claims[c] is not None]
            claims[i] = max(ranks) if ranks else None  # type: ignore[type-var]
        return claims

    def _spread(self, claims: Optional[List[Claim]]) -> Tuple[List[float], List[bool]]:
        """Top-down activation spreading: the level each node receives, and which are eligible.
        `claims` (per node: the strongest claim below it) lets an OR commit to one child."""
        n = len(self._names)
        spread = [0.0] * n
        eligible = [False] * n
        done, kinds, children = self._done, self._kinds, self._children
        threshold = self.params.threshold
        spread[0] = 1.0 if self.running else 0.0
        for i in range(n):                 # pre-order: parents before children
            value = spread[i]
            if value <= threshold or done[i]:
                continue
            eligible[i] = True
            kind = kinds[i]
            if kind == Kind.LEAF:
                continue
            kids = children[i]
            if kind == Kind.THEN:
                for c in kids:
                    if not done[c]:
                        spread[c] = value
                        break
            elif kind == Kind.AND or claims is None:
                for c in kids:
                    if not done[c]:
                        spread[c] = value
            else:                          # OR: every child until one is claimed, then the strongest
                claimed = [c for c in kids if claims[c] is not None]
                if claimed:
                    spread[max(claimed, key=claims.__getitem__)] = value
                else:
                    for c in kids:
                        spread[c] = value
        return spread, eligible

    def _update_levels(self, spread: List[float]) -> None:
        """A level follows what the parent spreads, and decays by the falloff when not refreshed."""
        if self._level == spread:
            return                         # settled: every level is what its parent spreads
        falloff = self.params.falloff
        self._level = [value if value > old * falloff else old * falloff
                       for value, old in zip(spread, self._level)]

    def _compute_potentials(self, eligible: List[bool], peer_working: Dict[int, List[_Peer]],
                            now: float) -> None:
        n = len(self._names)
        potential, best, names = [0.0] * n, [""] * n, self._names
        self._potential, self._best = potential, best   # fresh lists: published statuses keep theirs
        nodes = self.tree.nodes
        total = 0.0
        if self.kind == AgentKind.HUMAN:
            total = sum(obs.chance for obs in self._observations.values() if not obs.done)
        robot = self.kind == AgentKind.ROBOT
        executing = self._executing if robot else -2
        attempts, yielded, max_attempts = self._attempts, self._yielded, self.params.max_attempts
        eff = self.efficiency
        for i in self._leaves:
            value = 0.0
            if i == executing:
                value = self._claim_potential
            elif eligible[i] and i not in peer_working:
                if robot:
                    if i in self._unavailable:
                        pass                        # at its goal or in a hand: never started
                    elif ((not attempts or attempts.get(i, 0) < max_attempts)
                            and (not yielded or yielded.get(i, -1.0) < now)):
                        value = float(eff(nodes[i]))
                        if value < 0.0:
                            value = 0.0
                else:
                    obs = self._observations.get(self._objects[i])
                    if obs is not None and total > 0:
                        value = obs.chance / total
            potential[i] = value
            best[i] = names[i] if value > 0 else ""
        kinds, children, done = self._kinds, self._children, self._done
        for i in self._inner_bottom_up:
            kids = children[i]
            if done[i]:
                potential[i], best[i] = 0.0, ""
                continue
            if kinds[i] == Kind.THEN:
                pick = next((c for c in kids if not done[c]), kids[-1])
            else:
                pick = max(kids, key=potential.__getitem__)
            potential[i], best[i] = potential[pick], best[pick]
        for i, until in list(self._yielded.items()) if self._yielded else ():
            if i in peer_working:           # stay off while the peer works on it, and a while after
                self._yielded[i] = max(until, now + self.params.yield_hold)
            elif until < now:
                del self._yielded[i]

    def _settle_conflicts(self, live: List[_Peer], now: float, out: TickResult) -> None:
        leaf = self._executing
        if leaf < 0:
            self._agreed.clear()
            return
        rivals = [leaf] + self._rivals.get(leaf, [])
        for peer in live:
            theirs = next((r for r in rivals if peer.states[r] == State.WORKING), -1)
            if theirs < 0:
                self._agreed.discard((leaf, peer.agent))  # they left it: a new collision would be new
                continue
            if (leaf, peer.agent) in self._agreed:
                continue
            if peer.kind == AgentKind.HUMAN:
                if self._open is None:
                    self._raise_issue(leaf, theirs, peer, now, out)
            else:
                mine = (self._claim_potential, -self.index)
                other = (peer.potentials[theirs], -peer.index)
                won = mine > other
                out.conflicts.append(Conflict(self._names[leaf], self._names[theirs],
                                              (self.agent, peer.agent),
                                              self.agent if won else peer.agent))
                if not won:
                    self._stop_executing(out, Action.CANCEL)
                    return
        if self._open is not None and now - self._open.raised > self.params.issue_timeout:
            out.warnings.append("no answer to issue %s in %.0f s: yielding %s to %s"
                                % (self._open.issue.id, self.params.issue_timeout,
                                   self._names[self._open.leaf], self._open.peer))
            self._agreed.add((self._open.leaf, self._open.peer))
            self._settled[self._open.issue.id] = (self._open.leaf, self._open.peer)
            self._yielded[self._open.leaf] = now + self.params.yield_hold
            self._close_issue(out, resume=False)

    def _raise_issue(self, leaf: int, theirs: int, peer: _Peer, now: float, out: TickResult) -> None:
        self._issue_count += 1
        issue = Issue(id="%s-%d" % (self.issue_prefix, self._issue_count), node=self._names[leaf],
                      object=self._objects[leaf], other_node=self._names[theirs],
                      other_object=self._objects[theirs], agents=(self.agent, peer.agent))
        self._open = _OpenIssue(issue, leaf, peer.agent, now)
        out.issues.append(issue)
        if not self._held:
            self._held = True
            self._command(out, Action.HOLD, leaf)

    def _close_issue(self, out: TickResult, resume: bool) -> None:
        issue, self._open = self._open, None
        if issue is None or issue.leaf != self._executing:
            return
        if resume:
            if self._held:
                self._held = False
                self._command(out, Action.RESUME, issue.leaf)
        else:
            self._stop_executing(out, Action.CANCEL)

    def _stop_executing(self, out: TickResult, action: str) -> None:
        leaf = self._executing
        self._executing = -1
        self._held = False
        if self._open is not None and self._open.leaf == leaf:
            self._open = None
        self._command(out, action, leaf)

    def _select(self, eligible: List[bool], out: TickResult) -> None:
        if not self.running or self._executing >= 0 or self._paused:
            return
        best = self._best[0]
        if not best:
            return
        i = self._index_of[best]
        if self._states[i] != State.ACTIVE:
            return      # newly eligible: show it ACTIVE for one tick before claiming it
        self._executing = i
        self._claim_potential = self._potential[i]
        self._held = False
        self._command(out, Action.START, i)

    def _command(self, out: TickResult, action: str, leaf: int) -> None:
        command = Command(action, self._names[leaf], self._objects[leaf])
        out.commands.append(command)
        if self.executor is not None:
            self.executor.send(command)

    # ------------------------------------------------------------------ output

    def _publish(self, eligible: List[bool], now: float, out: TickResult) -> None:
        working = self._own_working()
        done = self._done
        states = [State.DONE if done[i] else State.WORKING if i in working else State.ACTIVE if eligible[i] else State.INACTIVE
                  for i in range(len(self._names))]
        parent = self._parent
        for leaf in working:              # an inner node is WORKING while this agent works below it
            i = parent[leaf]
            while i >= 0 and states[i] == State.ACTIVE:
                states[i] = State.WORKING
                i = parent[i]
        old = self._states
        if old != states:
            out.changes = [StateChange(self._names[i], old[i], states[i])
                           for i in range(len(states)) if old[i] != states[i]]
        self._states = states
        out.status = TreeStatus(self.agent, self.kind, self.index, self.tick_count, now, self._names,
                                states, self._level, self._potential, self._best,
                                self._kinds, self._objects)

    # ------------------------------------------------------------------ introspection

    @property
    def executing(self) -> Optional[str]:
        """The leaf this robot's executor is running, if any."""
        return self._names[self._executing] if self._executing >= 0 else None

    @property
    def open_issue(self) -> Optional[Issue]:
        """The Issue this robot is waiting on, if any."""
        return self._open.issue if self._open is not None else None

    def state(self, name: str) -> str:
        """The display state of node `name` after the last tick."""
        return self._states[self._index_of[name]]
