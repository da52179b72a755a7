"""A robot's collision book: its issues with people, its conflicts with robots, the leaves it yielded
and the questions that went unanswered (docs/DESIGN.md §4, step 7, and "Answers").

The book decides; the controller acts: `check` and `resolve` say whether the robot's arm must hold,
resume or give its leaf up, and the controller sends the command.
"""

from dataclasses import dataclass
from typing import Dict, List, NamedTuple, Optional, Sequence, Set, Tuple

from hrc_tree.common import Action, AgentKind, State
from hrc_tree.engine_io import Conflict, Issue, Resolution, TickResult
from hrc_tree.peers import Peer
from hrc_tree.tree_arrays import TreeArrays


@dataclass
class OpenIssue:
    """The question the robot waits on: for which of its leaves, with whom, since when."""

    issue: Issue
    leaf: int
    peer: str
    raised: float
    theirs: int = -1            # the person's leaf: the robot's, or an OR rival of it (-1: not known)


class Verdict(NamedTuple):
    """What a check of the robot's leaf asks of its arm."""

    hold: bool      # a question was raised: hold the arm
    give_up: bool   # lost to a robot, or the question timed out: cancel the leaf


_CARRY_ON = Verdict(False, False)


class CollisionBook:
    """Issues (one open at a time), the settled ones, the collisions agreed for now, and yields."""

    def __init__(self, tree: TreeArrays, agent: str, issue_prefix: str) -> None:
        self.tree = tree
        self.agent = agent
        self.issue_prefix = issue_prefix       # issue ids: "<prefix>-<n>"
        self.open: Optional[OpenIssue] = None
        self.yielded: Dict[int, float] = {}    # leaf -> time until which the robot stays off it
        self._settled: Dict[str, Tuple[int, str]] = {}   # issue id -> (leaf, winner)
        self._agreed: Set[Tuple[int, str]] = set()       # (leaf, peer) collisions settled
        self._count = 0

    def check(self, leaf: int, live: Sequence[Peer], claim: Tuple[float, int], now: float,
              issue_timeout: float, yield_hold: float, out: TickResult) -> Verdict:
        """The robot's executing `leaf` (-1: none) against the live peers WORKING on it or an OR rival
        of it. A person: one Issue (in `out.issues`). A robot: the higher `claim` (claim potential,
        -agent index) keeps the leaf (a Conflict in `out.conflicts`). An issue unanswered for
        `issue_timeout` s: the leaf goes to the person."""
        if leaf < 0:
            self._agreed.clear()
            return _CARRY_ON
        hold = False
        rivals = [leaf] + self.tree.rivals.get(leaf, [])
        for peer in live:
            theirs = next((r for r in rivals if peer.states[r] == State.WORKING), -1)
            if theirs < 0:
                self._agreed.discard((leaf, peer.agent))  # they left it: a new collision would be new
                continue
            if (leaf, peer.agent) in self._agreed:
                continue
            if peer.kind == AgentKind.HUMAN:
                if self.open is None:
                    out.issues.append(self._raise(leaf, theirs, peer.agent, now))
                    hold = True
            else:
                won = claim > (peer.potentials[theirs], -peer.index)
                names = self.tree.names
                out.conflicts.append(Conflict(names[leaf], names[theirs], (self.agent, peer.agent),
                                              self.agent if won else peer.agent))
                if not won:
                    return Verdict(hold, True)
        issue = self.open
        if issue is not None and now - issue.raised > issue_timeout:
            out.warnings.append("no answer to issue %s in %.0f s: yielding %s to %s"
                                % (issue.issue.id, issue_timeout, self.tree.names[issue.leaf], issue.peer))
            self._agreed.add((issue.leaf, issue.peer))
            self._settled[issue.issue.id] = (issue.leaf, issue.peer)
            self._yield(issue, now + yield_hold)
            self.open = None
            return Verdict(hold, issue.leaf == leaf)
        return Verdict(True, False) if hold else _CARRY_ON

    def _raise(self, leaf: int, theirs: int, peer: str, now: float) -> Issue:
        self._count += 1
        names, objects = self.tree.names, self.tree.objects
        issue = Issue(id="%s-%d" % (self.issue_prefix, self._count), node=names[leaf], object=objects[leaf],
                      other_node=names[theirs], other_object=objects[theirs], agents=(self.agent, peer))
        self.open = OpenIssue(issue, leaf, peer, now, theirs)
        return issue

    def _yield(self, issue: OpenIssue, until: float) -> None:
        """The person keeps their leaf: stay off the robot's, and after an OR collision off every leaf
        the person's alternative rules out (the robot's siblings too: else it asks about each in turn)."""
        self.yielded[issue.leaf] = until
        if issue.theirs >= 0 and issue.theirs != issue.leaf:
            for rival in self.tree.rivals.get(issue.theirs, []):
                self.yielded[rival] = max(until, self.yielded.get(rival, until))

    def inherit(self, leaf: int, peer: str, now: float) -> None:
        """A previous incarnation asked about `leaf` with `peer` (its id is not known here): wait for
        a Resolution on that leaf."""
        name, obj = self.tree.names[leaf], self.tree.objects[leaf]
        self.open = OpenIssue(Issue("", name, obj, name, obj, (self.agent, peer)), leaf, peer, now)

    def stopped(self, leaf: int) -> None:
        """The robot no longer executes `leaf`: a question about it is moot."""
        if self.open is not None and self.open.leaf == leaf:
            self.open = None

    def resolve(self, resolution: Resolution, node: int, executing: int, now: float,
                yield_hold: float) -> Optional[str]:
        """Take the answer about `node`; RESUME or CANCEL for the robot's `executing` leaf, or None.
        Won: resume. Lost: cancel and stay off it for `yield_hold` s. A "yes" to the follow-up lifts
        the yield; a question asked again and answered otherwise follows the person's last word."""
        issue = self.open
        mine = resolution.issue_id.startswith(self.agent + "-")
        inherited = issue is not None and issue.issue.id == "" and issue.leaf == node and mine
        if issue is None or (issue.issue.id != resolution.issue_id and not inherited):
            settled = self._settled.get(resolution.issue_id)
            if resolution.winner == self.agent and mine and node in self.yielded:
                del self.yielded[node]
            elif (settled is not None and settled == (node, self.agent) and resolution.winner != self.agent
                  and executing == node):
                self._settled[resolution.issue_id] = (node, resolution.winner)
                self.yielded[node] = now + yield_hold
                return Action.CANCEL
            return None                                    # another robot's, or one already settled
        self._settled[resolution.issue_id] = (issue.leaf, resolution.winner)
        self._agreed.add((issue.leaf, issue.peer))
        self.open = None
        if resolution.winner == self.agent:
            return Action.RESUME if issue.leaf == executing else None
        self._yield(issue, now + yield_hold)
        return Action.CANCEL if issue.leaf == executing else None

    def refresh_yields(self, peer_working: Dict[int, List[Peer]], now: float, yield_hold: float) -> None:
        """Stay off a yielded leaf while a peer works on it or on a leaf that rules it out (an OR
        rival), and `yield_hold` s after; forget the rest once they expire."""
        yielded, rivals = self.yielded, self.tree.rivals
        for i, until in list(yielded.items()):
            if i in peer_working or any(r in peer_working for r in rivals.get(i, ())):
                yielded[i] = max(until, now + yield_hold)
            elif until < now:
                del yielded[i]
