"""Task model: THEN / AND / OR / leaf trees plus the objects they act on.

A task file is YAML::

    task:                      # the root node
      name: tea_table
      kind: THEN               # THEN | AND | OR | LEAF
      children:
        - name: drinks
          kind: AND
          children:
            - {name: cup, object: cup}      # kind LEAF is implied by `object`
            - {name: teapot, object: teapot}
        - ...
    objects:
      cup: {start: [x, y, z], goal: [x, y, z]}   # metres, table frame

Every error names the file, the node's path in the file and the problem (:class:`TreeError`).
The original UNR format is read by :mod:`hrc_tree.unr`; both give a :class:`Tree`, and
:func:`hrc_tree.task_file.load_tree` loads a file in either.
"""

import math
import re
from dataclasses import dataclass, field
from typing import Any, Dict, Iterator, List, Optional, Sequence, Set, Tuple


from hrc_tree.common import Kind

Point = Tuple[float, float, float]

_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")   # a ROS base name: objects and agents are parts of topic names


def name_problem(name: Any) -> str:
    """What is wrong with an object's or an agent's name, '' when nothing: it becomes part of ROS
    topic names (/hrc/objects/<object>/status, /hrc/<agent>/tree_status) and of issue ids
    ("<agent>-<incarnation>-<n>"), so it must be a ROS base name."""
    if isinstance(name, str) and _NAME.match(name):
        return ""
    return ("%r is not a name: it must start with a letter and have only letters, digits and "
            "underscores (it becomes part of ROS topic names)" % (name,))


class TreeError(ValueError):
    """A task file or tree that cannot be used; the message names file, path and problem."""

    def __init__(self, source: str, path: str, problem: str) -> None:
        self.source = source
        self.path = path
        self.problem = problem
        where = "%s: %s" % (source, path) if path else source
        super().__init__("%s: %s" % (where, problem))


@dataclass(frozen=True)
class ObjectSpec:
    """An object of the task: where it starts and where it must end up (table frame, metres)."""

    name: str
    start: Point
    goal: Point


@dataclass(eq=False)
class Node:
    """One node of a task tree. `index` is its position in pre-order (tree order)."""

    name: str
    kind: str
    children: List["Node"] = field(default_factory=list)
    object: Optional[str] = None
    parent: Optional["Node"] = None
    index: int = -1

    @property
    def is_leaf(self) -> bool:
        """True for a behaviour node (acts on one object)."""
        return self.kind == Kind.LEAF

    @property
    def leaf_object(self) -> str:
        """The object a leaf acts on (the loaders give every leaf one); a ValueError for an inner node."""
        if self.object is None:
            raise ValueError("%s %s acts on no object: it is not a leaf" % (self.kind, self.name))
        return self.object

    def __repr__(self) -> str:
        return "Node(%s %s)" % (self.kind, self.name)


class Tree:
    """A validated task tree with its objects, indexed for the engine."""

    def __init__(self, root: Node, objects: Dict[str, ObjectSpec], source: str = "<tree>") -> None:
        self.root = root
        self.objects = dict(objects)
        self.source = source
        self.nodes: List[Node] = list(_preorder(root))
        self.by_name: Dict[str, Node] = {}
        for i, node in enumerate(self.nodes):
            node.index = i
            self.by_name[node.name] = node
        self.leaves: List[Node] = [n for n in self.nodes if n.is_leaf]
        self.conflicts: Dict[str, Tuple[str, ...]] = {
            leaf.name: tuple(other.name for other in self._or_rivals(leaf)) for leaf in self.leaves}

    def __len__(self) -> int:
        return len(self.nodes)

    def node(self, name: str) -> Node:
        """The node called `name` (KeyError if there is none)."""
        return self.by_name[name]

    def ancestors(self, node: Node) -> Iterator[Node]:
        """Parent, grandparent, … up to the root."""
        parent = node.parent
        while parent is not None:
            yield parent
            parent = parent.parent

    def leaves_under(self, node: Node) -> List[Node]:
        """Every leaf in the subtree of `node`, in tree order."""
        return [n for n in _preorder(node) if n.is_leaf]

    def _or_rivals(self, leaf: Node) -> List[Node]:
        """Leaves that exclude `leaf`: those under another child of an OR above it."""
        rivals: List[Node] = []
        child = leaf
        for ancestor in self.ancestors(leaf):
            if ancestor.kind == Kind.OR:
                for sibling in ancestor.children:
                    if sibling is not child:
                        rivals.extend(self.leaves_under(sibling))
            child = ancestor
        return rivals

    def shape(self) -> Any:
        """A nested (kind, name, object, children) tuple: equal for structurally equal trees."""
        def walk(node: Node) -> Any:
            return (node.kind, node.name, node.object, tuple(walk(c) for c in node.children))
        return walk(self.root)


def _preorder(node: Node) -> Iterator[Node]:
    stack = [node]
    while stack:
        current = stack.pop()
        yield current
        stack.extend(reversed(current.children))


# --------------------------------------------------------------------------- loading


def tree_from_data(data: Any, source: str = "<tree>") -> Tree:
    """Build and validate a Tree from the parsed nested format."""
    if not isinstance(data, dict):
        raise TreeError(source, "", "expected a mapping with keys 'task' and 'objects', got %s"
                        % _type_name(data))
    unknown = sorted(set(data) - {"task", "objects", "name", "description"})
    if unknown:
        raise TreeError(source, "", "unknown top-level key(s) %s (expected task, objects)"
                        % ", ".join(map(str, unknown)))
    if "task" not in data:
        raise TreeError(source, "", "missing the 'task' key (the root node)")
    objects = objects_from_data(data.get("objects"), source, "objects")
    names: Dict[str, str] = {}
    root = _node_from_data(data["task"], source, "task", names)
    _check_objects_used(root, objects, source)
    return Tree(root, objects, source)


def objects_from_data(data: Any, source: str, path: str = "objects") -> Dict[str, ObjectSpec]:
    """Parse an `objects:` mapping of name -> {start: [x,y,z], goal: [x,y,z]}."""
    if data is None:
        raise TreeError(source, path, "missing: every leaf's object needs a start and a goal pose")
    if not isinstance(data, dict):
        raise TreeError(source, path, "expected a mapping of object name to poses, got %s"
                        % _type_name(data))
    objects = {}
    for name, spec in data.items():
        where = "%s/%s" % (path, name)
        if name_problem(name):
            raise TreeError(source, where, "object " + name_problem(name))
        if not isinstance(spec, dict):
            raise TreeError(source, where, "expected a mapping with 'start' and 'goal', got %s"
                            % _type_name(spec))
        for key in ("start", "goal"):
            if key not in spec:
                raise TreeError(source, where, "object without a %s pose" % key)
        unknown = sorted(set(spec) - {"start", "goal"})
        if unknown:
            raise TreeError(source, where, "unknown key(s) %s (expected start, goal)" % ", ".join(unknown))
        objects[name] = ObjectSpec(name, parse_point(spec["start"], source, where + "/start"),
                                   parse_point(spec["goal"], source, where + "/goal"))
    return objects


def parse_point(value: Any, source: str, path: str) -> Point:
    """[x, y, z] in metres, finite numbers."""
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise TreeError(source, path, "expected a position [x, y, z] in metres, got %r" % (value,))
    point = []
    for item in value:
        if isinstance(item, bool) or not isinstance(item, (int, float)) or not math.isfinite(item):
            raise TreeError(source, path, "coordinates must be finite numbers, got %r" % (item,))
        point.append(float(item))
    return (point[0], point[1], point[2])


_NODE_KEYS = {"name", "kind", "children", "object"}


def _node_from_data(data: Any, source: str, path: str, names: Dict[str, str]) -> Node:
    if not isinstance(data, dict):
        raise TreeError(source, path, "expected a node (a mapping with name, kind, children or object), got %s"
                        % _type_name(data))
    unknown = sorted(set(map(str, data)) - _NODE_KEYS)
    if unknown:
        raise TreeError(source, path, "unknown key(s) %s (a node has %s)"
                        % (", ".join(unknown), ", ".join(sorted(_NODE_KEYS))))
    obj = data.get("object")
    label = data.get("name", obj)
    if isinstance(label, str) and label:
        path = "%s (%s)" % (path, label)
    if obj is not None and (not isinstance(obj, str) or not obj):
        raise TreeError(source, path, "'object' must be a non-empty string, got %r" % (obj,))
    kind = data.get("kind", Kind.LEAF if obj is not None else None)
    if kind is None:
        raise TreeError(source, path, "missing 'kind' (one of %s)" % ", ".join(tuple(Kind)))
    if not isinstance(kind, str) or kind.upper() not in tuple(Kind):
        raise TreeError(source, path, "unknown kind %r (expected one of %s)" % (kind, ", ".join(tuple(Kind))))
    kind = kind.upper()
    name = data.get("name", obj if kind == Kind.LEAF else None)
    if not isinstance(name, str) or not name:
        raise TreeError(source, path, "every node needs a non-empty string 'name', got %r" % (name,))
    if name in names:
        raise TreeError(source, path, "duplicate node name %r (first used at %s)" % (name, names[name]))
    names[name] = path
    node = Node(name=name, kind=kind, object=obj)
    children = data.get("children")
    if kind == Kind.LEAF:
        if obj is None:
            raise TreeError(source, path, "a leaf needs an 'object'")
        if children:
            raise TreeError(source, path, "a leaf cannot have children")
        return node
    if obj is not None:
        raise TreeError(source, path, "only leaves act on an object; a %s node has children instead" % kind)
    if children is None or children == []:
        raise TreeError(source, path, "an empty %s node: it needs at least one child" % kind)
    if not isinstance(children, list):
        raise TreeError(source, path, "'children' must be a list, got %s" % _type_name(children))
    for i, child_data in enumerate(children):
        child = _node_from_data(child_data, source, "%s/children[%d]" % (path, i), names)
        child.parent = node
        node.children.append(child)
    return node


def _check_objects_used(root: Node, objects: Dict[str, ObjectSpec], source: str) -> None:
    for node in _preorder(root):
        if node.is_leaf and node.object not in objects:
            raise TreeError(source, "objects", "leaf %r acts on object %r, which has no entry here"
                            % (node.name, node.object))


def _type_name(value: Any) -> str:
    return "nothing" if value is None else "a %s" % type(value).__name__


def build_tree(spec: Any, objects: Optional[Dict[str, ObjectSpec]] = None) -> Tree:
    """Build a tree from nested tuples, for tests and tools: ``("THEN", "root", [child, …])`` or
    ``("LEAF", "cup", "cup")``. Objects default to a row on the table."""
    def make(item: Sequence[Any], parent: Optional[Node]) -> Node:
        kind, name = item[0], item[1]
        if kind == Kind.LEAF:
            node = Node(name, Kind.LEAF, object=item[2] if len(item) > 2 else name, parent=parent)
        else:
            node = Node(name, kind, parent=parent)
            node.children = [make(child, node) for child in item[2]]
        return node
    root = make(spec, None)
    leaves = [n for n in _preorder(root) if n.is_leaf]
    if objects is None:
        objects = {}
        for i, leaf in enumerate(leaves):
            x = -0.3 + 0.6 * i / max(1, len(leaves) - 1)
            objects.setdefault(leaf.leaf_object, ObjectSpec(leaf.leaf_object, (x, 0.2, 0.0), (x, -0.2, 0.0)))
    data_names = [n.name for n in _preorder(root)]
    if len(set(data_names)) != len(data_names):
        raise TreeError("<built>", "", "duplicate node names")
    return Tree(root, objects, "<built>")


def available_leaves(tree: Tree, done: Set[str]) -> List[Node]:
    """The leaves the task's order allows next, given the names of the leaves done: the current
    child of each THEN, every open child of an AND, and every child of an OR until one of them
    has progress (a leaf done below it), then that one. This is the constraint oracle of the dry
    run and of the tests."""
    finished: Dict[str, bool] = {}
    progress: Dict[str, bool] = {}
    for node in reversed(tree.nodes):
        if node.is_leaf:
            finished[node.name] = progress[node.name] = node.name in done
            continue
        progress[node.name] = any(progress[c.name] for c in node.children)
        if node.kind == Kind.OR:
            finished[node.name] = any(finished[c.name] for c in node.children)
        else:
            finished[node.name] = all(finished[c.name] for c in node.children)
    out: List[Node] = []
    stack = [tree.root]
    while stack:
        node = stack.pop()
        if finished[node.name]:
            continue
        if node.is_leaf:
            out.append(node)
        elif node.kind == Kind.THEN:
            stack.append(next(c for c in node.children if not finished[c.name]))
        elif node.kind == Kind.OR and progress[node.name]:
            stack.append(next(c for c in node.children if progress[c.name]))
        else:
            stack.extend(reversed(node.children))
    return out


def order_met(tree: Tree, leaf: str, done: Set[str]) -> bool:
    """Is every earlier sibling of each THEN above `leaf` done, given the names of the leaves done?
    (An OR counts as done when any child is.) The ordering rule of the task, alone: whether an OR
    alternative may still be taken is a separate rule."""
    def finished(node: Node) -> bool:
        if node.is_leaf:
            return node.name in done
        if node.kind == Kind.OR:
            return any(finished(c) for c in node.children)
        return all(finished(c) for c in node.children)
    child = tree.node(leaf)
    for ancestor in tree.ancestors(child):
        if ancestor.kind == Kind.THEN:
            for sibling in ancestor.children:
                if sibling is child:
                    break
                if not finished(sibling):
                    return False
        child = ancestor
    return True
