"""The peers' tree statuses as one controller knows them: checked, aligned to its own tree, and live
or lapsed (docs/DESIGN.md §4, steps 1 and 2)."""

import math
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Set, Tuple

from hrc_tree.common import State
from hrc_tree.engine_io import TreeStatus

_STATES = tuple(State)


@dataclass
class Peer:
    """A peer's latest valid status, its per-node fields in this controller's tree order."""

    agent: str
    kind: str
    index: int
    tick: int
    received: float
    states: List[str]
    potentials: List[float]
    working: List[int]   # the leaves it is WORKING on


class Peers:
    """Every peer's latest status, and the leaves any peer has ever reported DONE."""

    def __init__(self, agent: str, names: Tuple[str, ...], leaves: Sequence[int]) -> None:
        self.agent = agent
        self.names = names
        self.leaves = leaves
        self.done: Set[int] = set()
        self._latest: Dict[str, Peer] = {}

    def heard(self, status: TreeStatus, received: float) -> Optional[str]:
        """Take a peer's status that arrived at local time `received`; a warning when it is ignored
        (status_problem)."""
        if status.agent == self.agent:
            return None
        cause, problem = status_problem(status, self.names)
        if cause:
            return problem
        order = [list(status.names).index(name) for name in self.names] if tuple(status.names) != self.names \
            else range(len(self.names))
        states = [status.states[j] for j in order]
        potentials = [float(status.potentials[j]) for j in order]
        previous = self._latest.get(status.agent)
        if previous is not None and previous.states == states:
            working = previous.working       # the same states: DONE taken already, the same WORKING
        else:
            leaves, is_done, is_working = self.leaves, State.DONE, State.WORKING
            self.done.update(i for i in leaves if states[i] == is_done)
            working = [i for i in leaves if states[i] == is_working]
        self._latest[status.agent] = Peer(status.agent, status.kind, status.index, status.tick,
                                          received, states, potentials, working)
        return None

    def live(self, now: float, timeout: float) -> List[Peer]:
        """The peers heard within `timeout` s: their claims hold (a silent one's DONE flags stay)."""
        return [p for p in self._latest.values() if now - p.received <= timeout] if self._latest else []


def status_problem(status: TreeStatus, names: Tuple[str, ...]) -> Tuple[str, str]:
    """('', '') for a peer's status this tree can take, else (cause, why it is ignored): another
    tree (other node names), fields of different lengths, an unknown state, a potential not finite."""
    if tuple(status.names) != names and set(status.names) != set(names):
        missing = sorted(set(names) - set(status.names))[:3]
        extra = sorted(set(status.names) - set(names))[:3]
        return "tree", ("peer %r runs a different tree (missing %s, unknown %s): its status is ignored"
                        % (status.agent, missing or "-", extra or "-"))
    if len(status.names) != len(names) or len(status.states) != len(names) or len(status.potentials) != len(names):
        return "lengths", "peer %r sent a status whose fields have different lengths: ignored" % status.agent
    bad = [s for s in set(status.states) if s not in _STATES]
    if bad or not all(map(math.isfinite, status.potentials)):
        return "values", ("peer %r sent invalid values (%s): ignored"
                          % (status.agent, "state %r" % bad[0] if bad else "a potential not finite"))
    return "", ""


def working_on(live: Sequence[Peer]) -> Dict[int, List[Peer]]:
    """Per leaf, the live peers WORKING on it."""
    working: Dict[int, List[Peer]] = {}
    for peer in live:
        for i in peer.working:
            working.setdefault(i, []).append(peer)
    return working
