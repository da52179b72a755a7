"""Activation-spreading controller: one per agent, ticked at a fixed rate (docs/DESIGN.md §4).

The controller is plain Python driven by method calls with explicit time stamps. Inputs are queued
(`on_peer_status`, `on_exec_result`, `on_object_status`, `on_resolution`, `on_world`, `set_paused`,
`adopt`) and consumed by `tick(now)`, which returns the agent's whole tree status, executor commands,
new issues and the state changes.

Agent kinds: ``robot`` (selects and executes leaves through an injected executor) and ``human`` (the
robot's model of a person: driven by the intention tracker's object statuses, never selects).

The controller runs the robot's own leaf and composes the other jobs, each in its own module: the
typed inbox and the tick's products (`engine_io`), peer statuses (`peers`), the spreading passes
(`spreading`, over `tree_arrays`), the human model (`human_model`) and the collision book
(`collisions`).
"""

from dataclasses import dataclass
from typing import Callable, Dict, FrozenSet, Iterable, List, Optional, Set, Tuple

from hrc_tree.collisions import CollisionBook
from hrc_tree.common import Action, AgentKind, Kind, State
from hrc_tree.engine_io import (Adopt, Command, Conflict, ExecResult, InboxMessage, Issue, NodeStatus,
                                ObjectObservation, Paused, PeerHeard, Resolution, StateChange, TickResult,
                                TreeStatus, WorldView)
from hrc_tree.human_model import HumanModel, observation_problem
from hrc_tree.peers import Peer, Peers, status_problem, working_on
from hrc_tree.spreading import Claim, decay_levels, mark_done, roll_up, spread, strongest_claims
from hrc_tree.tree import Node, Tree
from hrc_tree.tree_arrays import TreeArrays

__all__ = ["Command", "Conflict", "Controller", "EngineParams", "ExecResult", "Executor", "Issue", "NodeStatus",
           "ObjectObservation", "Resolution", "StateChange", "TickResult", "TreeStatus"]


@dataclass
class EngineParams:
    """Tuning of one controller; every field is a ROS param of the task_tree node."""

    threshold: float = 0.1      # activation level above which a node is eligible
    falloff: float = 0.5        # per-tick decay of a level that is no longer refreshed
    peer_timeout: float = 1.0   # s of silence after which a peer's claims lapse
    max_attempts: int = 2       # failed executions of a leaf before this robot leaves it to others
    yield_hold: float = 15.0    # s a robot stays off a leaf it yielded, after the peer stops working on it
    issue_timeout: float = 60.0  # s without a Resolution after which the robot yields to the human


class Executor:
    """Interface of an injected executor: receives commands; must not block."""

    def send(self, command: Command) -> None:  # pragma: no cover - interface
        """Act on `command` asynchronously; report the outcome later with on_exec_result."""
        raise NotImplementedError


Efficiency = Callable[[Node], float]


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
        self._arrays = TreeArrays.of(tree)
        self.reset()

    # ------------------------------------------------------------------ control

    def reset(self) -> None:
        """Forget all progress; the task is stopped until start()."""
        n = len(self._arrays.names)
        self.running = False
        self.tick_count = 0
        self._done = [False] * n
        self._done_count = 0
        self._spread_key: Optional[Tuple[object, ...]] = None
        self._spread_cache: Tuple[List[float], List[bool]] = ([], [])
        self._own_done: Set[int] = set()
        self._world_done: Set[int] = set()    # leaves whose object the world shows resting at its goal
        self._unavailable: Set[int] = set()   # leaves whose object is at its goal or in a hand: not started
        self._paused = False                  # robot: start no new leaf (perception silent, arm busy)
        self._level = [0.0] * n
        self._potential = [0.0] * n
        self._best = [""] * n
        self._states = [State.INACTIVE] * n
        self._status = TreeStatus(self.agent, self.kind, self.index, 0, 0.0, self._arrays.names, self._states,
                                  self._level, self._potential, self._best, self._arrays.kinds, self._arrays.objects)
        self._peers = Peers(self.agent, self._arrays.names, self._arrays.leaves)
        self._inbox: List[InboxMessage] = []
        self._executing = -1          # robot: the leaf its executor runs
        self._claim_potential = 0.0   # robot: potential frozen when it claimed that leaf
        self._held = False
        self._attempts: Dict[int, int] = {}
        self._book = CollisionBook(self._arrays, self.agent, self.issue_prefix)
        self._human = HumanModel(self._arrays) if self.kind == AgentKind.HUMAN else None

    def start(self) -> None:
        """Start the task: the root gets activation level 1.0 from the next tick on."""
        self.running = True

    # ------------------------------------------------------------------ inputs (queued)

    def on_peer_status(self, status: TreeStatus, received: float) -> None:
        """Queue a peer's tree status; `received` is the local time it arrived."""
        self._inbox.append(PeerHeard(status, received))

    def peer_status_problem(self, status: TreeStatus) -> Tuple[str, str]:
        """('', '') when a peer's status fits this tree, else (cause, why it would be ignored): for a
        node to drop it before it counts as a sign of the peer's life."""
        return status_problem(status, self._arrays.names)

    def on_exec_result(self, result: ExecResult) -> None:
        """Queue the executor's outcome for a leaf."""
        self._inbox.append(result)

    def on_object_status(self, observation: ObjectObservation) -> None:
        """Queue the intention tracker's latest view of an object (human model)."""
        self._inbox.append(observation)

    def on_resolution(self, resolution: Resolution) -> None:
        """Queue the answer to an Issue."""
        self._inbox.append(resolution)

    def on_world(self, unavailable: Iterable[str], resting: Iterable[str]) -> None:
        """Queue what the world shows: the objects at their goals or in someone's hand now (their
        leaves are never started) and those resting at their goals (their leaves are DONE, whoever
        placed them)."""
        self._inbox.append(WorldView(frozenset(unavailable), frozenset(resting)))

    def set_paused(self, paused: bool) -> None:
        """Queue whether this robot may start a new leaf (a leaf under way goes on)."""
        self._inbox.append(Paused(bool(paused)))

    def adopt(self, leaf: str, held: bool = False, peer: str = "") -> None:
        """Queue, for a restarted robot, the leaf its arm is already working on: it becomes this
        robot's execution (a START, which the arm continues). `held`: the arm is held for a question
        a previous incarnation raised with `peer`; it stays open until a Resolution on that leaf
        comes (or issue_timeout passes)."""
        self._inbox.append(Adopt(leaf, held, peer))

    # ------------------------------------------------------------------ the tick

    def tick(self, now: float) -> TickResult:
        """Run one control cycle at time `now` (seconds) and return what it produced."""
        self.tick_count += 1
        out = TickResult(self._status)   # _publish puts this tick's status in
        inbox, self._inbox = self._inbox, []
        for message in inbox:
            self._ingest(message, now, out)
        live = self._peers.live(now, self.params.peer_timeout)
        peer_working = working_on(live) if live else {}

        human = self._human
        if human is not None:
            human.add_done(self._own_done)
        done_count = len(self._own_done) + len(self._peers.done) + len(self._world_done)
        if done_count != self._done_count:      # DONE only grows: the count tells when to redo it
            self._done_count = done_count
            mark_done(self._arrays, self._done, (self._own_done, self._peers.done, self._world_done))
        if self._executing >= 0 and self._done[self._executing]:
            self._stop_executing(out, Action.CANCEL)           # a peer (or the world) says it is done
        if human is not None and self._arrays.has_or:
            # what the task's order allows, whatever the agents' claims: a person going for an OR
            # alternative that another agent has claimed is a collision, not something to ignore
            human.follow(self._spread(strongest_claims(self._arrays, self._done, {}, self.index, {}))[1])
        # spreading depends only on DONE, who works where (through the ORs) and whether the task runs
        key: Tuple[object, ...] = (done_count, self.running)
        if self._arrays.has_or:
            key += (frozenset(self._own_working()),
                    frozenset((i, p.agent) for i, peers in peer_working.items() for p in peers))
        if key != self._spread_key:
            claims = (strongest_claims(self._arrays, self._done, self._own_claims(), self.index, peer_working)
                      if self._arrays.has_or else None)
            self._spread_key = key
            self._spread_cache = self._spread(claims)
        fed, eligible = self._spread_cache
        if human is not None and not self._arrays.has_or:
            human.follow(eligible)
        self._level = decay_levels(self._level, fed, self.params.falloff)
        self._compute_potentials(eligible, peer_working, now)
        if human is None:
            self._check_collisions(live, now, out)
            self._select(eligible, out)
        self._publish(eligible, now, out)
        return out

    # ------------------------------------------------------------------ ingest

    def _ingest(self, message: InboxMessage, now: float, out: TickResult) -> None:
        """Hand one queued message to the step that takes its kind."""
        if isinstance(message, PeerHeard):
            warning = self._peers.heard(message.status, message.received)
            if warning:
                out.warnings.append(warning)
        elif isinstance(message, ExecResult):
            self._ingest_result(message, out)
        elif isinstance(message, ObjectObservation):
            warning = observation_problem(self._arrays, message)
            if warning:
                out.warnings.append(warning)
            elif self._human is not None:
                self._human.observe(message)
        elif isinstance(message, WorldView):
            self._ingest_world(message.unavailable, message.resting)
        elif isinstance(message, Paused):
            self._paused = message.paused
        elif isinstance(message, Adopt):
            self._adopt(message.leaf, message.held, message.peer, now, out)
        else:
            self._ingest_resolution(message, now, out)

    def _ingest_result(self, result: ExecResult, out: TickResult) -> None:
        i = self._arrays.index_of.get(result.leaf, -1)
        if i < 0 or self._arrays.kinds[i] != Kind.LEAF:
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
            self._book.stopped(i)

    def _ingest_world(self, unavailable: FrozenSet[str], resting: FrozenSet[str]) -> None:
        of = self._arrays.leaves_of_object
        self._unavailable = {i for obj in unavailable for i in of.get(obj, ())}
        self._world_done.update(i for obj in resting for i in of.get(obj, ()))

    def _adopt(self, leaf: str, held: bool, peer: str, now: float, out: TickResult) -> None:
        i = self._arrays.index_of.get(leaf, -1)
        if (self.kind != AgentKind.ROBOT or i < 0 or self._arrays.kinds[i] != Kind.LEAF or self._executing >= 0
                or self._done[i] or i in self._world_done or i in self._peers.done or i in self._own_done):
            return
        self._executing = i
        self._claim_potential = max(float(self.efficiency(self.tree.nodes[i])), 1e-6)
        self._held = held
        self._command(out, Action.START, i)
        if held:                # a question of a previous incarnation: its id is not known here
            self._command(out, Action.HOLD, i)
            self._book.inherit(i, peer, now)

    def _ingest_resolution(self, resolution: Resolution, now: float, out: TickResult) -> None:
        i = self._arrays.index_of.get(resolution.node, -1)
        if i < 0:
            out.warnings.append("resolution for unknown node %r ignored" % resolution.node)
            return
        if self._human is not None:
            if resolution.winner != self.agent:
                self._human.concede(i)
            return
        action = self._book.resolve(resolution, i, self._executing, now, self.params.yield_hold)
        if action == Action.RESUME and self._held:
            self._held = False
            self._command(out, Action.RESUME, self._executing)
        elif action == Action.CANCEL:
            self._stop_executing(out, Action.CANCEL)

    # ------------------------------------------------------------------ the passes

    def _spread(self, claims: Optional[List[Claim]]) -> Tuple[List[float], List[bool]]:
        """The levels this tick feeds, and the eligible nodes (spreading.spread)."""
        return spread(self._arrays, self._done, self.running, self.params.threshold, claims)

    def _own_claims(self) -> Dict[int, float]:
        """The leaves this agent works on, with its claim potential on each."""
        if self._human is None:
            return {self._executing: self._claim_potential} if self._executing >= 0 else {}
        return {i: self._potential[i] for i in self._human.working}

    def _own_working(self) -> Set[int]:
        """The leaves this agent works on."""
        if self._human is None:
            return {self._executing} if self._executing >= 0 else set()
        return self._human.working

    def _compute_potentials(self, eligible: List[bool], peer_working: Dict[int, List[Peer]],
                            now: float) -> None:
        n = len(self._arrays.names)
        potential, best = [0.0] * n, [""] * n
        self._potential, self._best = potential, best   # fresh lists: published statuses keep theirs
        if self._human is None:
            self._robot_leaf_potentials(eligible, peer_working, now, potential, best)
        else:
            self._human.leaf_potentials(eligible, peer_working, potential, best)
        roll_up(self._arrays, self._done, potential, best)
        if self._book.yielded:
            self._book.refresh_yields(peer_working, now, self.params.yield_hold)

    def _robot_leaf_potentials(self, eligible: List[bool], peer_working: Dict[int, List[Peer]], now: float,
                               potential: List[float], best: List[str]) -> None:
        """Each leaf's potential for this robot: its efficiency, or 0 when the leaf is not eligible, a
        live peer works on it, its object is at its goal or in a hand, it failed max_attempts times or
        the robot stays off it; the leaf it executes keeps its claim potential."""
        names, nodes = self._arrays.names, self.tree.nodes
        executing, unavailable = self._executing, self._unavailable
        attempts, yielded, max_attempts = self._attempts, self._book.yielded, self.params.max_attempts
        eff = self.efficiency
        for i in self._arrays.leaves:
            value = 0.0
            if i == executing:
                value = self._claim_potential
            elif eligible[i] and i not in peer_working:
                if i in unavailable:
                    pass                        # at its goal or in a hand: never started
                elif ((not attempts or attempts.get(i, 0) < max_attempts)
                        and (not yielded or yielded.get(i, -1.0) < now)):
                    value = float(eff(nodes[i]))
                    if value < 0.0:
                        value = 0.0
            potential[i] = value
            best[i] = names[i] if value > 0 else ""

    def _check_collisions(self, live: List[Peer], now: float, out: TickResult) -> None:
        """The collision book's verdict on the leaf this robot executes, carried out."""
        verdict = self._book.check(self._executing, live, (self._claim_potential, -self.index), now,
                                   self.params.issue_timeout, self.params.yield_hold, out)
        if verdict.hold and not self._held:
            self._held = True
            self._command(out, Action.HOLD, self._executing)
        if verdict.give_up:
            self._stop_executing(out, Action.CANCEL)

    def _stop_executing(self, out: TickResult, action: str) -> None:
        leaf = self._executing
        self._executing = -1
        self._held = False
        self._book.stopped(leaf)
        self._command(out, action, leaf)

    def _select(self, eligible: List[bool], out: TickResult) -> None:
        if not self.running or self._executing >= 0 or self._paused:
            return
        best = self._best[0]
        if not best:
            return
        i = self._arrays.index_of[best]
        if self._states[i] != State.ACTIVE:
            return      # newly eligible: show it ACTIVE for one tick before claiming it
        self._executing = i
        self._claim_potential = self._potential[i]
        self._held = False
        self._command(out, Action.START, i)

    def _command(self, out: TickResult, action: str, leaf: int) -> None:
        command = Command(action, self._arrays.names[leaf], self._arrays.objects[leaf])
        out.commands.append(command)
        if self.executor is not None:
            self.executor.send(command)

    # ------------------------------------------------------------------ output

    def _publish(self, eligible: List[bool], now: float, out: TickResult) -> None:
        working = self._own_working()
        done = self._done
        is_done, active, inactive = State.DONE, State.ACTIVE, State.INACTIVE
        states = [is_done if d else active if e else inactive for d, e in zip(done, eligible)]
        parent = self._arrays.parent
        for leaf in working:              # an inner node is WORKING while this agent works below it
            if not done[leaf]:
                states[leaf] = State.WORKING
            i = parent[leaf]
            while i >= 0 and states[i] == State.ACTIVE:
                states[i] = State.WORKING
                i = parent[i]
        old = self._states
        if old != states:
            out.changes = [StateChange(self._arrays.names[i], old[i], states[i])
                           for i in range(len(states)) if old[i] != states[i]]
        self._states = states
        out.status = self._status = TreeStatus(self.agent, self.kind, self.index, self.tick_count, now,
                                               self._arrays.names, states, self._level, self._potential,
                                               self._best, self._arrays.kinds, self._arrays.objects)

    # ------------------------------------------------------------------ introspection

    @property
    def executing(self) -> Optional[str]:
        """The leaf this robot's executor is running, if any."""
        return self._arrays.names[self._executing] if self._executing >= 0 else None

    @property
    def open_issue(self) -> Optional[Issue]:
        """The Issue this robot is waiting on, if any."""
        return self._book.open.issue if self._book.open is not None else None

    def state(self, name: str) -> str:
        """The display state of node `name` after the last tick."""
        return self._states[self._arrays.index_of[name]]
