"""The passes of activation spreading, as functions over a tree's arrays (docs/DESIGN.md §4, steps 3-6).

Each pass reads and writes plain per-node lists indexed as `TreeArrays`; none keeps state of its own.
"""

from typing import Dict, List, Optional, Sequence, Set, Tuple

from hrc_tree.common import Kind
from hrc_tree.peers import Peer
from hrc_tree.tree_arrays import TreeArrays

Claim = Optional[Tuple[float, int]]    # (claim potential, -agent index): the higher wins
DONE_CLAIM = (float("inf"), 0)         # a done leaf beats any claim


def mark_done(tree: TreeArrays, done: List[bool], finished: Sequence[Set[int]]) -> None:
    """DONE, bottom-up, in place: a leaf in any of the `finished` sets, a THEN or AND node whose
    children all are DONE, an OR node with one DONE child. DONE never reverts."""
    for i in tree.leaves:
        if not done[i] and any(i in leaves for leaves in finished):
            done[i] = True
    kinds, children = tree.kinds, tree.children
    for i in tree.inner_bottom_up:
        if done[i]:
            continue
        if kinds[i] == Kind.OR:
            done[i] = any(map(done.__getitem__, children[i]))
        else:
            done[i] = all(map(done.__getitem__, children[i]))


def strongest_claims(tree: TreeArrays, done: List[bool], own: Dict[int, float], own_index: int,
                     peer_working: Dict[int, List[Peer]]) -> List[Claim]:
    """Per node, the strongest claim on a leaf below it, for OR commitment. `own`: this agent's
    working leaves and their claim potentials; `peer_working`: the live peers on each leaf. A done
    leaf beats any claim; claims rank by claim potential, then the lower agent index (as conflicts do)."""
    claims: List[Claim] = [None] * len(tree.names)
    for i in tree.leaves:
        if done[i]:
            claims[i] = DONE_CLAIM
            continue
        ranks = [(p.potentials[i], -p.index) for p in peer_working.get(i, ())]
        if i in own:
            ranks.append((own[i], -own_index))
        if ranks:
            claims[i] = max(ranks)
    children = tree.children
    for i in tree.inner_bottom_up:
        below = [claim for claim in map(claims.__getitem__, children[i]) if claim is not None]
        claims[i] = max(below) if below else None
    return claims


def spread(tree: TreeArrays, done: List[bool], running: bool, threshold: float,
           claims: Optional[List[Claim]]) -> Tuple[List[float], List[bool]]:
    """Top-down: the level each node receives (the root 1.0 while the task runs), and which nodes are
    eligible (the level above `threshold`, not done). THEN feeds its first child not done, AND every
    child not done, OR every child until one is claimed, then only the strongest claim (`claims` is
    None for a tree without OR nodes)."""
    n = len(tree.names)
    levels = [0.0] * n
    eligible = [False] * n
    kinds, children = tree.kinds, tree.children
    levels[0] = 1.0 if running else 0.0
    for i in range(n):                 # pre-order: parents before children
        value = levels[i]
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
                    levels[c] = value
                    break
        elif kind == Kind.AND or claims is None:
            for c in kids:
                if not done[c]:
                    levels[c] = value
        else:
            strongest = _strongest_child(kids, claims)
            if strongest >= 0:
                levels[strongest] = value
            else:
                for c in kids:
                    levels[c] = value
    return levels, eligible


def _strongest_child(kids: List[int], claims: List[Claim]) -> int:
    """The first of `kids` with the strongest claim, or -1 when none is claimed."""
    best, best_claim = -1, None
    for c in kids:
        claim = claims[c]
        if claim is not None and (best_claim is None or claim > best_claim):
            best, best_claim = c, claim
    return best


def decay_levels(levels: List[float], spread_levels: List[float], falloff: float) -> List[float]:
    """Each node's new level: what its parent spreads, or its old level times `falloff` when that
    is more (a branch no longer fed decays on its own)."""
    if levels == spread_levels:
        return levels                  # settled: every level is what its parent spreads
    return [value if value > old * falloff else old * falloff for value, old in zip(spread_levels, levels)]


def roll_up(tree: TreeArrays, done: List[bool], potential: List[float], best: List[str]) -> None:
    """Bottom-up, in place, from the leaves' potentials and best leaves: THEN reports its current
    child's, AND and OR their strongest child's; a done node reports nothing."""
    kinds, children = tree.kinds, tree.children
    for i in tree.inner_bottom_up:
        kids = children[i]
        if done[i]:
            potential[i], best[i] = 0.0, ""
            continue
        if kinds[i] == Kind.THEN:
            pick = next((c for c in kids if not done[c]), kids[-1])
        else:
            pick = max(kids, key=potential.__getitem__)
        potential[i], best[i] = potential[pick], best[pick]
