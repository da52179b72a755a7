"""Reader for the original UNR task-tree format (Anima, Blankenburg et al., C++/ROS 1 code).

One YAML file holds every agent's tree::

    NodeList: ['ROOT_4_0_000', 'tea_table_0_0_001', ...]   # every entry, once
    Nodes:
      tea_table_0_0_001:                 # LABEL_T_R_NNN: label, type digit, robot digit, node number
        mask: {type: 0, robot: 0, node: 1}
        parent: ROOT_4_0_000             # 'NONE' for the ROOT
        children: ['drinks_2_0_002', ...]  # ['NONE'] (or absent) for a leaf
        peers: ['tea_table_0_1_009']     # the same node in the other agents' trees; ['NONE'] if none
        object: cup                      # behaviour leaves only

Types: 0 THEN, 1 OR, 2 AND, 4 ROOT; 3, 5, 6 and 7 are behaviour leaves (all our LEAF). The mask is
authoritative; the name's digits must agree with it (the type digit only up to the leaf types, which
the original's files mix freely, e.g. ``PLACE_3_0_003`` with ``type: 5``). The robot digit selects
the agent (``agent_names``, default 0 -> human, 1 -> robot).

Our node name is the peer key, so it must be the same in every agent's copy: it is the entry's
label, or ``LABEL_NNN`` when the label repeats within an agent's tree, NNN being the node number of
the copy in the lowest-numbered agent's tree. Peers must pair one to one, with the same kind, label,
object and paired parents, and the agents' trees must have the same shape. The original let a leaf
under an OR list all of the other agent's OR siblings as peers; its peer is then the one with its
label (and, if several share it, its object).

A ROOT with one child collapses: our root is that child (the original builds no node for a ROOT; the
task starts at its child). A ROOT with several children becomes a THEN over them, named after the
ROOT's label: the strictest reading (in the listed order); a file that means AND should say so.

The format carries no object poses (the original read them from a separate ``/ObjectPositions``
parameter): give them as ``objects``/``objects_path``, or they are laid out in a row, with a warning.
"""

import logging
import re
from collections import Counter
from dataclasses import dataclass
from typing import Any, Dict, Iterator, List, Mapping, Optional, Tuple

from hrc_tree.common import Kind
from hrc_tree.files import read_yaml
from hrc_tree.tree import Node, ObjectSpec, Tree, TreeError, name_problem, objects_from_data

LOG = logging.getLogger(__name__)

ROOT = "ROOT"
#: mask/type -> our kind (ROOT is the UNR tree's top, see the module docstring)
TYPE_KINDS = {0: Kind.THEN, 1: Kind.OR, 2: Kind.AND, 3: Kind.LEAF, 4: ROOT, 5: Kind.LEAF, 6: Kind.LEAF, 7: Kind.LEAF}
DEFAULT_AGENT_NAMES = {0: "human", 1: "robot"}
NONE = "NONE"

_TYPES_TEXT = "0 THEN, 1 OR, 2 AND, 4 ROOT; 3, 5, 6, 7 behaviour leaves"
_NAME = re.compile(r"^(?P<label>.+)_(?P<type>\d+)_(?P<robot>\d+)_(?P<node>\d+)$")
_TOP_KEYS = ("NodeList", "Nodes")
_ENTRY_KEYS = ("mask", "parent", "children", "peers", "object")
_MASK_KEYS = ("type", "robot", "node")


@dataclass(eq=False)
class _Entry:
    """One parsed entry of `Nodes`."""

    unr_name: str
    label: str
    number: str  # the node number as written in the name, e.g. "006"
    kind: str  # THEN / AND / OR / LEAF / ROOT
    agent: str
    parent: Optional[str]
    children: List[str]
    peers: List[str]
    object: Optional[str]

    @property
    def where(self) -> str:
        return "Nodes/%s" % self.unr_name


_Pairing = Dict[Tuple[str, str], Dict[str, str]]  # (agent A, agent B) -> A's entry -> its peer in B


def load_unr(path: str, agent_names: Optional[Mapping[int, str]] = None,
             objects_path: Optional[str] = None) -> Dict[str, Tree]:
    """Load a UNR task file: agent name -> Tree, in agent-index order.

    `objects_path` is a YAML file with an ``objects:`` mapping (as config/tea_table.yaml) giving the
    objects' poses; without it the poses are made up (with a warning)."""
    data = read_yaml(path)
    if objects_path is None:
        return _trees(data, path, agent_names, None, "")
    return _trees(data, path, agent_names, _read_objects(objects_path), objects_path)


def trees_from_data(data: Any, source: str, agent_names: Optional[Mapping[int, str]] = None,
                    objects: Optional[Dict[str, ObjectSpec]] = None) -> Dict[str, Tree]:
    """Build and validate every agent's Tree from parsed UNR data: agent name -> Tree, in agent-index
    order. `objects` (name -> ObjectSpec) gives the poses; without it they are made up (warning)."""
    return _trees(data, source, agent_names, objects, "the objects given")


def _trees(data: Any, source: str, agent_names: Optional[Mapping[int, str]],
           objects: Optional[Dict[str, ObjectSpec]], objects_source: str) -> Dict[str, Tree]:
    names = _agent_names(agent_names, source)
    entries = _parse(data, source, names)
    roots = _roots(entries, names, source)
    _check_links(entries, source)
    _check_cycles(entries, source)
    _check_numbers(entries, source)
    pairing = _pair_all(entries, roots, source)
    node_names = _node_names(entries, roots, pairing, source)
    leaves = [e for e in entries.values() if e.kind == Kind.LEAF]
    if objects is None:
        objects = _row_of_objects(leaves, source)
    else:
        for entry in leaves:
            if entry.object not in objects:
                raise TreeError(source, entry.where, "object %r has no start/goal pose in %s (they have %s)"
                                % (entry.object, objects_source, ", ".join(sorted(objects)) or "none"))
    trees = {}
    for agent, root in roots.items():
        top = root if len(root.children) > 1 else entries[root.children[0]]
        trees[agent] = Tree(_build(top, entries, node_names, None), objects, source)
    return trees


# --------------------------------------------------------------------------- parsing


def _agent_names(agent_names: Optional[Mapping[int, str]], source: str) -> Dict[int, str]:
    names = DEFAULT_AGENT_NAMES if agent_names is None else agent_names
    if not isinstance(names, Mapping):
        raise TreeError(source, "agent_names", "expected a mapping of robot digit to agent name, got %s"
                        % _type_name(names))
    for index, name in names.items():
        if isinstance(index, bool) or not isinstance(index, int) or index < 0 \
                or not isinstance(name, str) or not name:
            raise TreeError(source, "agent_names", "expected robot digit (an int >= 0) -> agent name "
                            "(a non-empty string), got %r: %r" % (index, name))
        if name_problem(name):
            raise TreeError(source, "agent_names/%d" % index, "agent " + name_problem(name))
    if len(set(names.values())) != len(names):
        raise TreeError(source, "agent_names", "two robot digits have the same agent name: %r"
                        % (dict(names),))
    return dict(sorted(names.items()))


def _parse(data: Any, source: str, agent_names: Dict[int, str]) -> Dict[str, _Entry]:
    """The entries in NodeList order, each checked on its own."""
    if not isinstance(data, dict):
        raise TreeError(source, "", "expected a mapping with keys 'NodeList' and 'Nodes', got %s"
                        % _type_name(data))
    unknown = sorted(set(map(str, data)) - set(_TOP_KEYS))
    if unknown:
        raise TreeError(source, "", "unknown top-level key(s) %s (expected NodeList, Nodes)"
                        % ", ".join(unknown))
    for key in _TOP_KEYS:
        if key not in data:
            raise TreeError(source, "", "missing the %r key" % key)
    node_list, nodes = data["NodeList"], data["Nodes"]
    if not isinstance(node_list, list):
        raise TreeError(source, "NodeList", "expected a list of node names, got %s" % _type_name(node_list))
    if not isinstance(nodes, dict):
        raise TreeError(source, "Nodes", "expected a mapping of node name to node entry, got %s"
                        % _type_name(nodes))
    listed: Dict[str, int] = {}
    for i, name in enumerate(node_list):
        if not isinstance(name, str) or not name:
            raise TreeError(source, "NodeList[%d]" % i, "node names must be non-empty strings, got %r"
                            % (name,))
        where = "NodeList[%d] (%s)" % (i, name)
        if name in listed:
            raise TreeError(source, where, "listed twice (also NodeList[%d])" % listed[name])
        if name not in nodes:
            raise TreeError(source, where, "listed in NodeList but has no entry under Nodes")
        listed[name] = i
    for name in nodes:
        if name not in listed:
            raise TreeError(source, "Nodes/%s" % name,
                            "has an entry under Nodes but is missing from NodeList")
    return {name: _parse_entry(name, nodes[name], source, agent_names) for name in node_list}


def _parse_entry(name: str, data: Any, source: str, agent_names: Dict[int, str]) -> _Entry:
    where = "Nodes/%s" % name
    match = _NAME.match(name)
    if match is None:
        raise TreeError(source, where, "the name does not follow LABEL_T_R_NNN (label, type digit, robot "
                        "digit, node number, e.g. cup_6_0_003)")
    if not isinstance(data, dict):
        raise TreeError(source, where, "expected a mapping with %s, got %s"
                        % (", ".join(_ENTRY_KEYS), _type_name(data)))
    unknown = sorted(set(map(str, data)) - set(_ENTRY_KEYS))
    if unknown:
        raise TreeError(source, where, "unknown key(s) %s (an entry has %s)"
                        % (", ".join(unknown), ", ".join(_ENTRY_KEYS)))
    mask = _mask(data.get("mask"), source, where)
    kind = TYPE_KINDS.get(mask["type"])
    if kind is None:
        raise TreeError(source, where + "/mask/type", "unknown node type %d (known: %s)"
                        % (mask["type"], _TYPES_TEXT))
    name_type = int(match.group("type"))
    if TYPE_KINDS.get(name_type) != kind:
        raise TreeError(source, where, "the name's type digit %d (%s) disagrees with mask type %d (%s)"
                        % (name_type, TYPE_KINDS.get(name_type, "unknown"), mask["type"], kind))
    for key in ("robot", "node"):
        if int(match.group(key)) != mask[key]:
            raise TreeError(source, where, "the name's %s number %s disagrees with mask %s %d"
                            % (key, match.group(key), key, mask[key]))
    agent = agent_names.get(mask["robot"])
    if agent is None:
        raise TreeError(source, where, "robot digit %d has no agent name (agent_names maps %s); give "
                        "agent_names an entry for %d"
                        % (mask["robot"], _mapping_text(agent_names), mask["robot"]))
    parent = data.get("parent")
    if not isinstance(parent, str) or not parent:
        raise TreeError(source, where, "'parent' must be a node name, or 'NONE' for the ROOT, got %r"
                        % (parent,))
    children = _name_list(data, "children", source, where)
    obj = data.get("object")
    if obj is not None and name_problem(obj):
        raise TreeError(source, where, "'object' " + name_problem(obj))
    if kind == Kind.LEAF:
        if children:
            raise TreeError(source, where, "a behaviour leaf cannot have children (use children: ['NONE'])")
        if obj is None:
            raise TreeError(source, where, "a behaviour leaf needs an 'object' (the object it acts on)")
    else:
        if obj is not None:
            raise TreeError(source, where, "only behaviour leaves act on an object; a %s node has children"
                            % kind)
        if not children:
            raise TreeError(source, where, "an empty %s node: it needs at least one child" % kind)
    if kind == ROOT and parent != NONE:
        raise TreeError(source, where, "a ROOT's parent must be 'NONE', not %r" % parent)
    return _Entry(unr_name=name, label=match.group("label"), number=match.group("node"), kind=kind,
                  agent=agent, parent=None if parent == NONE else parent, children=children,
                  peers=_name_list(data, "peers", source, where), object=obj)


def _mask(mask: Any, source: str, where: str) -> Dict[str, int]:
    if not isinstance(mask, dict):
        raise TreeError(source, where + "/mask", "expected a mapping {type, robot, node}, got %s"
                        % _type_name(mask))
    unknown = sorted(set(map(str, mask)) - set(_MASK_KEYS))
    if unknown:
        raise TreeError(source, where + "/mask", "unknown key(s) %s (a mask has type, robot, node)"
                        % ", ".join(unknown))
    values = {}
    for key in _MASK_KEYS:
        value = mask.get(key)
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise TreeError(source, "%s/mask/%s" % (where, key), "expected an integer >= 0, got %r"
                            % (value,))
        values[key] = value
    return values


def _name_list(data: Dict[Any, Any], key: str, source: str, where: str) -> List[str]:
    """`children` / `peers`: a list of entry names; ['NONE'], [] or an absent key means none."""
    value = data.get(key, [])
    if not isinstance(value, list) or not all(isinstance(item, str) and item for item in value):
        raise TreeError(source, "%s/%s" % (where, key), "expected a list of node names (or ['NONE']), got %r"
                        % (value,))
    if value == [NONE]:
        return []
    if NONE in value:
        raise TreeError(source, "%s/%s" % (where, key), "write ['NONE'] alone for no %s, got %r"
                        % (key, value))
    twice = sorted(name for name, count in Counter(value).items() if count > 1)
    if twice:
        raise TreeError(source, "%s/%s" % (where, key), "lists %s more than once"
                        % ", ".join(map(repr, twice)))
    return list(value)


# --------------------------------------------------------------------------- one agent's tree


def _roots(entries: Dict[str, _Entry], agent_names: Dict[int, str], source: str) -> Dict[str, _Entry]:
    """Each agent's ROOT, in agent-index order; exactly one per agent and the only parentless entry."""
    roots: Dict[str, _Entry] = {}
    for entry in entries.values():
        if entry.kind == ROOT:
            if entry.agent in roots:
                raise TreeError(source, entry.where, "a second ROOT in agent %r's tree (the first is %r); "
                                "each agent's tree has exactly one"
                                % (entry.agent, roots[entry.agent].unr_name))
            roots[entry.agent] = entry
    for entry in entries.values():
        if entry.agent not in roots:
            raise TreeError(source, entry.where, "agent %r's tree has no ROOT (an entry of type 4 with "
                            "parent 'NONE'), so this node hangs nowhere" % entry.agent)
        if entry.kind != ROOT and entry.parent is None:
            raise TreeError(source, entry.where, "parent 'NONE' is for the ROOT only (agent %r's ROOT is %r)"
                            % (entry.agent, roots[entry.agent].unr_name))
    return {agent: roots[agent] for agent in agent_names.values() if agent in roots}


def _check_links(entries: Dict[str, _Entry], source: str) -> None:
    """Parents, children and peers exist, lie in the right trees and agree with each other."""
    for entry in entries.values():
        if entry.parent is None:
            continue
        parent = entries.get(entry.parent)
        if parent is None:
            raise TreeError(source, entry.where, "parent %r is not in the file" % entry.parent)
        if parent.agent != entry.agent:
            raise TreeError(source, entry.where, "parent %r is in agent %r's tree, this node in agent %r's"
                            % (parent.unr_name, parent.agent, entry.agent))
        if entry.unr_name not in parent.children:
            raise TreeError(source, entry.where, "parent %r does not list this node among its children"
                            % parent.unr_name)
    for entry in entries.values():
        for name in entry.children:
            child = entries.get(name)
            if child is None:
                raise TreeError(source, entry.where, "child %r is not in the file" % name)
            if child.parent != entry.unr_name:
                raise TreeError(source, entry.where, "child %r names %r as its parent, not this node"
                                % (name, child.parent or NONE))
        for name in entry.peers:
            peer = entries.get(name)
            if peer is None:
                raise TreeError(source, entry.where, "peer %r is not in the file" % name)
            if peer.agent == entry.agent:
                raise TreeError(source, entry.where, "peer %r is in this node's own agent's tree (%r); peers "
                                "are the same node in the other agents' trees" % (name, entry.agent))


def _check_cycles(entries: Dict[str, _Entry], source: str) -> None:
    """Following parents from every entry reaches its ROOT."""
    reaches_root = set()
    for entry in entries.values():
        path = [entry.unr_name]
        current = entry
        while current.parent is not None and current.unr_name not in reaches_root:
            current = entries[current.parent]
            if current.unr_name in path:
                cycle = path[path.index(current.unr_name):] + [current.unr_name]
                raise TreeError(source, current.where, "cycle: %s (following the parents never reaches "
                                "the ROOT)" % " -> ".join(cycle))
            path.append(current.unr_name)
        reaches_root.update(path)


def _check_numbers(entries: Dict[str, _Entry], source: str) -> None:
    seen: Dict[Tuple[str, int], str] = {}
    for entry in entries.values():
        key = (entry.agent, int(entry.number))
        if key in seen:
            raise TreeError(source, entry.where, "node number %d is also used by %r in agent %r's tree"
                            % (key[1], seen[key], entry.agent))
        seen[key] = entry.unr_name


def _preorder(entry: _Entry, entries: Dict[str, _Entry]) -> Iterator[_Entry]:
    yield entry
    for name in entry.children:
        yield from _preorder(entries[name], entries)


def _members(root: _Entry, entries: Dict[str, _Entry]) -> List[_Entry]:
    """The entries that become nodes of our tree (a ROOT with one child collapses)."""
    return list(_preorder(root, entries))[1 if len(root.children) == 1 else 0:]


# --------------------------------------------------------------------------- peers and names


def _pair_all(entries: Dict[str, _Entry], roots: Dict[str, _Entry], source: str) -> _Pairing:
    """Every ordered pair of agents, so that each node of each tree has its peers checked. Each pairing
    ends up the one order-preserving match of the two trees, so they agree with each other."""
    return {(a, b): _pair(entries, roots[a], roots[b], source) for a in roots for b in roots if a != b}


def _pair(entries: Dict[str, _Entry], root_a: _Entry, root_b: _Entry, source: str) -> Dict[str, str]:
    """Each entry of A's tree -> its peer in B's tree, checked; parents are paired before children."""
    forward: Dict[str, str] = {}
    taken: Dict[str, str] = {}
    for entry in _preorder(root_a, entries):
        peer = _choose_peer(entry, entries, root_b, forward, source)
        _check_peer(entry, peer, forward, source)
        if peer.unr_name in taken:
            raise TreeError(source, entry.where, "peer %r is already the peer of %r; peers pair one to one"
                            % (peer.unr_name, taken[peer.unr_name]))
        taken[peer.unr_name] = entry.unr_name
        forward[entry.unr_name] = peer.unr_name
    for entry in _preorder(root_a, entries):
        peer = entries[forward[entry.unr_name]]
        paired = [forward[name] for name in entry.children]
        if paired != peer.children:
            raise TreeError(source, entry.where, "agents' trees differ in shape: this node's children pair "
                            "with %s, but its peer %r has the children %s"
                            % (paired, peer.unr_name, peer.children))
    return forward


def _choose_peer(entry: _Entry, entries: Dict[str, _Entry], root_b: _Entry, forward: Dict[str, str],
                 source: str) -> _Entry:
    agent_b = root_b.agent
    candidates = [entries[name] for name in entry.peers if entries[name].agent == agent_b]
    if entry.kind == ROOT:  # ROOTs pair with each other, listed as peers or not
        if candidates not in ([], [root_b]):
            raise TreeError(source, entry.where, "a ROOT's peer in agent %r's tree must be its ROOT %r, "
                            "got %s" % (agent_b, root_b.unr_name, [c.unr_name for c in candidates]))
        return root_b
    if not candidates:
        raise TreeError(source, entry.where, "node has no peer in agent %r's tree" % agent_b)
    if len(candidates) == 1:
        return candidates[0]
    listed = [c.unr_name for c in candidates]
    assert entry.parent is not None  # only the ROOT has none
    if entry.kind != Kind.LEAF or entries[entry.parent].kind != Kind.OR:
        raise TreeError(source, entry.where, "lists %d peers in agent %r's tree %s; only a leaf under an OR "
                        "may list several (the other agent's OR siblings)" % (len(listed), agent_b, listed))
    peer_or = forward[entry.parent]
    strays = [c.unr_name for c in candidates if c.parent != peer_or]
    if strays:
        raise TreeError(source, entry.where, "peers %s are not children of %r, the peer of this leaf's OR"
                        % (strays, peer_or))
    matches = [c for c in candidates if c.label == entry.label]
    if len(matches) > 1:
        matches = [c for c in matches if c.object == entry.object]
    if len(matches) != 1:
        raise TreeError(source, entry.where, "%s of its peers %s has its label %r (and object %r); exactly "
                        "one must" % ("none" if not matches else "more than one", listed, entry.label,
                                      entry.object))
    return matches[0]


def _check_peer(entry: _Entry, peer: _Entry, forward: Dict[str, str], source: str) -> None:
    if peer.kind != entry.kind:
        raise TreeError(source, entry.where, "peer kinds differ: %s vs %s (peer %r)"
                        % (entry.kind, peer.kind, peer.unr_name))
    if peer.label != entry.label:
        raise TreeError(source, entry.where, "peer %r has the label %r, this node %r; the label is the "
                        "node's name and must be the same in every agent's tree"
                        % (peer.unr_name, peer.label, entry.label))
    if peer.object != entry.object:
        raise TreeError(source, entry.where, "peer objects differ: %r vs %r (peer %r)"
                        % (entry.object, peer.object, peer.unr_name))
    if entry.parent is not None and peer.parent != forward[entry.parent]:
        raise TreeError(source, entry.where, "peer %r hangs under %r, but this node's parent %r pairs with %r"
                        % (peer.unr_name, peer.parent, entry.parent, forward[entry.parent]))


def _node_names(entries: Dict[str, _Entry], roots: Dict[str, _Entry], pairing: _Pairing,
                source: str) -> Dict[str, str]:
    """UNR name -> our node name: the label, or LABEL_NNN (NNN of the first agent's copy) if it repeats."""
    first = next(iter(roots))
    names: Dict[str, str] = {}
    for agent, root in roots.items():
        members = _members(root, entries)
        counts = Counter(entry.label for entry in members)
        owners: Dict[str, str] = {}
        for entry in members:
            name = entry.label
            if counts[name] > 1:
                original = entry if agent == first else entries[pairing[(agent, first)][entry.unr_name]]
                name = "%s_%s" % (entry.label, original.number)
            if name in owners:
                raise TreeError(source, entry.where, "its node name %r is also the name of %r; rename a label"
                                % (name, owners[name]))
            owners[name] = entry.unr_name
            names[entry.unr_name] = name
    return names


# --------------------------------------------------------------------------- objects and nodes


def _read_objects(path: str) -> Dict[str, ObjectSpec]:
    data = read_yaml(path)
    if not isinstance(data, dict):
        raise TreeError(path, "", "expected a mapping with an 'objects' key, got %s" % _type_name(data))
    return objects_from_data(data.get("objects"), path, "objects")


def _row_of_objects(leaves: List[_Entry], source: str) -> Dict[str, ObjectSpec]:
    """Made-up poses: the objects in a row across the table (y from -0.25 to 0.25 m), each to move
    0.3 m in x (from x = -0.15 to x = 0.15)."""
    names = list(dict.fromkeys(entry.object for entry in leaves if entry.object is not None))
    objects = {}
    for i, name in enumerate(names):
        y = 0.0 if len(names) == 1 else -0.25 + 0.5 * i / (len(names) - 1)
        objects[name] = ObjectSpec(name, (-0.15, y, 0.0), (0.15, y, 0.0))
    LOG.warning("%s: the UNR format carries no object poses, so these are made up (%s in a row across "
                "the table); give the real ones in a YAML file with an 'objects:' mapping, as in "
                "config/tea_table.yaml (command line: --objects FILE; Python: objects_path=FILE)",
                source, ", ".join(names))
    return objects


def _build(entry: _Entry, entries: Dict[str, _Entry], names: Dict[str, str], parent: Optional[Node]) -> Node:
    node = Node(names[entry.unr_name], Kind.THEN if entry.kind == ROOT else entry.kind, object=entry.object,
                parent=parent)
    node.children = [_build(entries[name], entries, names, node) for name in entry.children]
    return node


def _mapping_text(agent_names: Dict[int, str]) -> str:
    return ", ".join("%d -> %r" % item for item in agent_names.items()) or "nothing"


def _type_name(value: Any) -> str:
    return "nothing" if value is None else "a %s" % type(value).__name__
