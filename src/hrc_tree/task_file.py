"""One loader for a task file in either format: the nested YAML of hrc_tree.tree, or the original
UNR format of hrc_tree.unr (every agent's tree in one file)."""

from typing import Any, Mapping, Optional

from hrc_tree import unr
from hrc_tree.files import read_yaml
from hrc_tree.tree import Tree, TreeError, tree_from_data


def is_unr(data: Any) -> bool:
    """Whether parsed YAML is in the UNR format (it lists its entries under NodeList)."""
    return isinstance(data, dict) and "NodeList" in data


def load_tree(path: str, agent: str = "", objects: str = "",
              agent_names: Optional[Mapping[int, str]] = None) -> Tree:
    """The task of the file at `path`, in either format. A UNR file holds every agent's tree: that
    of `agent` (default the first), its robot digits named by `agent_names`, its object poses read
    from `objects` (a file with an ``objects:`` mapping; without one they are laid out in a row).
    A nested file is every agent's tree; `objects` and `agent_names` are for UNR files only."""
    data = read_yaml(path)
    if not is_unr(data):
        if objects or agent_names:
            raise TreeError(path, "", "object poses and agent names are only for trees in the UNR format "
                                      "(this file is in the nested format, with its own objects)")
        return tree_from_data(data, path)
    trees = unr.load_unr(path, agent_names, objects or None)
    if not agent:
        return next(iter(trees.values()))
    if agent not in trees:
        raise TreeError(path, "", "no tree for agent %r in this UNR file (agents: %s)" % (agent, ", ".join(trees)))
    return trees[agent]
