"""A task tree flattened into index arrays: the form every pass of the engine works on (docs/DESIGN.md §4).

Node `i` is `tree.nodes[i]`, in pre-order (parents before children); every per-node list of the engine
is indexed the same way.
"""

from dataclasses import dataclass
from typing import Dict, List, Tuple

from hrc_tree.common import Kind
from hrc_tree.tree import Tree


@dataclass(frozen=True)
class TreeArrays:
    """Names, kinds, objects and the links of a tree's nodes, by node index."""

    names: Tuple[str, ...]
    kinds: Tuple[str, ...]
    objects: Tuple[str, ...]                # "" for inner nodes
    index_of: Dict[str, int]
    children: List[List[int]]
    parent: List[int]                       # -1 for the root
    leaves: List[int]
    inner_bottom_up: List[int]              # inner nodes, children before parents
    has_or: bool
    rivals: Dict[int, List[int]]            # leaf -> the leaves an OR rules out when it is taken
    leaves_of_object: Dict[str, List[int]]

    @classmethod
    def of(cls, tree: Tree) -> "TreeArrays":
        """The arrays of `tree`."""
        nodes = tree.nodes
        kinds = tuple(n.kind for n in nodes)
        objects = tuple(n.object or "" for n in nodes)
        leaves = [n.index for n in nodes if n.is_leaf]
        leaves_of_object: Dict[str, List[int]] = {}
        for i in leaves:
            leaves_of_object.setdefault(objects[i], []).append(i)
        return cls(names=tuple(n.name for n in nodes), kinds=kinds, objects=objects,
                   index_of={n.name: n.index for n in nodes},
                   children=[[c.index for c in n.children] for n in nodes],
                   parent=[n.parent.index if n.parent is not None else -1 for n in nodes],
                   leaves=leaves, inner_bottom_up=[n.index for n in reversed(nodes) if not n.is_leaf],
                   has_or=any(k == Kind.OR for k in kinds),
                   rivals={tree.by_name[name].index: [tree.by_name[r].index for r in rivals]
                           for name, rivals in tree.conflicts.items()},
                   leaves_of_object=leaves_of_object)
