"""Text rendering of every agent's task tree side by side, for `rosrun hrc_tree tree_view`.

Pure formatting on plain data (no ROS): the node turns messages into :class:`AgentView` rows and
calls :func:`render`. States are coloured as in the paper's Fig. 5 (brown inactive, orange active,
green working, blue done) with 256-colour ANSI codes, or left plain.
"""

import re
import time
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence

from hrc_tree import dialogue
from hrc_tree.common import State
from hrc_tree.tree import Tree

# 256-colour palette indices: brown, orange, green, blue (Fig. 5).
STATE_COLOURS: Dict[str, int] = {State.INACTIVE: 130, State.ACTIVE: 208, State.WORKING: 34, State.DONE: 33}
RESET = "\x1b[0m"
HOME = "\x1b[H"
CLEAR_LINE = "\x1b[K"
CLEAR_BELOW = "\x1b[J"
CLEAR_SCREEN = "\x1b[2J"
HIDE_CURSOR = "\x1b[?25l"
SHOW_CURSOR = "\x1b[?25h"
_ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]")
GAP = "   "          # between the agents' columns


@dataclass
class NodeRow:
    """One node of one agent's tree as last published."""

    name: str
    kind: str
    state: str
    level: float
    potential: float


@dataclass
class AgentView:
    """The latest status of one agent; `nodes` is None until its first status arrives."""

    agent: str
    kind: str = ""
    tick: int = 0
    age: float = 0.0                     # seconds since the status was received
    nodes: Optional[List[NodeRow]] = None


@dataclass
class Footer:
    """What goes under the trees: the last issue, its answer, the last dialogue lines."""

    issue: str = ""
    resolution: str = ""
    dialogue: List[str] = field(default_factory=list)


def depths(tree: Tree) -> Dict[str, int]:
    """Depth of every node of a tree (root 0), by name."""
    out: Dict[str, int] = {}
    for node in tree.nodes:
        out[node.name] = 0 if node.parent is None else out[node.parent.name] + 1
    return out


def printable(text: str) -> str:
    """`text` as published, with what a terminal would act on (escapes, control characters) shown as
    '?': names and words come from any publisher."""
    return "".join(c if c.isprintable() else "?" for c in str(text))


def shown_number(value: float) -> str:
    """A level or potential, 5 wide ('big' beyond what 5 characters show)."""
    return "%5.2f" % value if not abs(value) >= 100 else "  big"


def visible_len(text: str) -> int:
    """Length of `text` as shown in a terminal (ANSI escapes take no room)."""
    return len(_ANSI.sub("", text))


def pad(text: str, width: int) -> str:
    """`text` padded with spaces to `width` visible characters."""
    return text + " " * max(0, width - visible_len(text))


def paint(text: str, state: str, colour: bool) -> str:
    """`text` in the Fig. 5 colour of `state` when `colour` (unknown states stay plain)."""
    code = STATE_COLOURS.get(state)
    if not colour or code is None:
        return text
    return "\x1b[1;38;5;%dm%s%s" % (code, text, RESET)


def state_word(state: str, colour: bool) -> str:
    """The state, 8 wide, in its Fig. 5 colour when `colour`."""
    return paint("%-8s" % state, state, colour)


def agent_lines(view: AgentView, node_depths: Dict[str, int], colour: bool, silent_after: float = 1.0) -> List[str]:
    """One agent's column: a header line, then one line per node in tree order."""
    if view.nodes is None:
        return ["%s: waiting for /hrc/%s/tree_status" % (view.agent, view.agent)]
    header = "%s (%s) tick %d" % (printable(view.agent), printable(view.kind) or "?", view.tick)
    if view.age > silent_after:
        header += "  SILENT %.0f s" % view.age
    known = all(n.name in node_depths for n in view.nodes)
    if not known and node_depths:
        header += "  (not the tree file's nodes: flat)"
    width = max([len(printable(n.name)) + 2 * (node_depths.get(n.name, 0) if known else 0) for n in view.nodes] + [4])
    lines = [header, "%s %-8s %5s %5s" % (pad("node", width), "state", "level", "pot")]
    for n in view.nodes:
        indent = "  " * (node_depths.get(n.name, 0) if known else 0)
        lines.append("%s %s %s %s" % (pad(indent + printable(n.name), width), state_word(printable(n.state), colour),
                                      shown_number(n.level), shown_number(n.potential)))
    return lines


def side_by_side(columns: Sequence[List[str]], width: Optional[int] = None) -> List[str]:
    """Columns next to each other; stacked instead when they do not fit in `width` characters."""
    if not columns:
        return []
    widths = [max([visible_len(line) for line in col] + [0]) for col in columns]
    if width is not None and sum(widths) + len(GAP) * (len(columns) - 1) > width:
        stacked: List[str] = []
        for i, col in enumerate(columns):
            stacked.extend(([""] if i else []) + list(col))
        return stacked
    rows = max(len(col) for col in columns)
    out = []
    for r in range(rows):
        cells = [pad(col[r] if r < len(col) else "", w) for col, w in zip(columns, widths)]
        out.append(GAP.join(cells).rstrip())
    return out


def render(views: Sequence[AgentView], node_depths: Dict[str, int], footer: Footer, colour: bool = False,
           width: Optional[int] = None) -> str:
    """The whole snapshot as text (no cursor movement; see :func:`redraw`)."""
    if views:
        lines = side_by_side([agent_lines(v, node_depths, colour) for v in views], width)
    else:
        lines = ["no agents yet: waiting for /hrc/<agent>/tree_status topics"]
    lines.append("")
    lines.append("last issue: %s" % (footer.issue or "none seen"))
    if footer.resolution:
        lines.append("answer:     %s" % footer.resolution)
    lines.append("dialogue:%s" % ("" if footer.dialogue else " none"))
    lines.extend("  " + line for line in footer.dialogue)
    if width is not None:       # plain lines that would wrap (and break an in-place redraw)
        lines = [line if visible_len(line) <= width or "\x1b" in line else line[:max(1, width - 1)] + "…"
                 for line in lines]
    if colour:
        legend = " ".join(paint(s, s, True) for s in (State.INACTIVE, State.ACTIVE, State.WORKING, State.DONE))
        lines.append("")
        lines.append("states: " + legend)
    return "\n".join(lines) + "\n"


def redraw(text: str) -> str:
    """`text` as an in-place redraw of the terminal: cursor home, each line cleared to its end, the
    rest of the screen cleared (no flicker of a full clear)."""
    return HOME + "".join(line + CLEAR_LINE + "\n" for line in text.rstrip("\n").split("\n")) + CLEAR_BELOW


def clock(t: float) -> str:
    """A stamp for people: local time of day for wall-clock stamps, seconds for simulated time."""
    if t < 1e8:
        return "%.2f s" % t
    return time.strftime("%H:%M:%S", time.localtime(t)) + (".%02d" % int((t % 1.0) * 100))


def issue_text(issue_id: str, node: str, agents: Sequence[str], t: float) -> str:
    """One line for an Issue stamped `t`."""
    return printable("%s on %s (%s) at %s" % (issue_id, node, " vs ".join(agents), clock(t)))


def resolution_text(issue_id: str, winner: str, heard: str, t: float) -> str:
    """One line for a Resolution stamped `t`."""
    return printable("%s: %s keeps it (heard %s) at %s" % (issue_id, winner, '"%s"' % heard if heard else "nothing",
                                                           clock(t)))


def dialogue_text(t: float, speaker: str, kind: str, text: str) -> str:
    """One dialogue line (a hrc_tree/DialogueEvent's fields) stamped `t`: '12.50 s robot asks: …'."""
    return printable("%s %s" % (clock(t), dialogue.describe(speaker, kind, text)))


def agent_order(agents: Sequence[str], kinds: Dict[str, str]) -> List[str]:
    """Robots first (the one called robot before others), then humans (human first), then agents of
    unknown kind; by name within each."""
    rank = {"robot": 0, "human": 1}
    return sorted(agents, key=lambda a: (rank.get(kinds.get(a, ""), 2), 0 if a == kinds.get(a) else 1, a))
