"""What goes into an agent's controller and what comes out of it (docs/DESIGN.md §4).

Out: the tree status of one tick, executor commands, issues, conflicts, state changes (`TickResult`).
In: one type per kind of message in the controller's inbox (`InboxMessage`), consumed by the next tick.
"""

from dataclasses import dataclass, field
from typing import FrozenSet, List, NamedTuple, Sequence, Tuple, Union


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
    index: int      # type: ignore[assignment]  # the message's field name; it shadows tuple.index, unused here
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


# ---------------------------------------------------------------- the inbox: one type per kind


class PeerHeard(NamedTuple):
    """A peer's tree status, and the local time it arrived."""

    status: TreeStatus
    received: float


class WorldView(NamedTuple):
    """What the world shows: objects at their goals or in a hand now, and those resting at their goals."""

    unavailable: FrozenSet[str]
    resting: FrozenSet[str]


class Paused(NamedTuple):
    """Whether this robot may start a new leaf."""

    paused: bool


class Adopt(NamedTuple):
    """A restarted robot's arm is already on `leaf` (held for a question raised with `peer`)."""

    leaf: str
    held: bool
    peer: str


InboxMessage = Union[PeerHeard, ExecResult, ObjectObservation, Resolution, WorldView, Paused, Adopt]
