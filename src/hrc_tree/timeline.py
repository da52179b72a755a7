"""The paper's Fig. 5 from a recorded bag: every node's state over time, per agent.

    rosrun hrc_tree timeline BAG [-o fig5.png] [--csv out.csv] [--leaves-only] [--stamp-window S]

Reads every /hrc/<agent>/tree_status, /hrc/issue and /hrc/resolution message of the bag (times:
the messages' header stamps, the bag's receive time for an unstamped one or one stamped more than
--stamp-window away from it; origin: the first of them), turns the state changes into intervals
(:func:`intervals`, pure) and draws one panel per agent (robots first, then the human, then
others), one row per node in tree order (inner nodes lighter), coloured bars per state, collisions
and answers as vertical lines. Headless (Agg).
Exit 0, or 2 with one line `hrc_tree: error: …` on stderr for a missing, unreadable or empty bag.
What it left out or re-timed (a topic of another type, stamps far from the receive time) is a line
`hrc_tree: warning: …` each.
"""

import argparse
import csv
import os
import re
import struct
import sys
from dataclasses import dataclass, field
from typing import Any, Dict, Iterable, List, NamedTuple, Optional, Sequence, Tuple

from hrc_tree.common import STAMP_WINDOW, Kind, State

# Fig. 5: brown inactive, orange active, green working, blue done.
COLOURS = {State.INACTIVE: "#8c564b", State.ACTIVE: "#ff8c00", State.WORKING: "#2ca02c", State.DONE: "#1f77b4"}
ISSUE_COLOUR = "#d62728"
ANSWER_COLOUR = "#444444"
STATUS_TOPIC = re.compile(r"^/hrc/([^/]+)/tree_status$")
MARKER_TYPES = {"/hrc/issue": "hrc_tree/Issue", "/hrc/resolution": "hrc_tree/Resolution"}

Snapshot = Tuple[float, str, Sequence[Tuple[str, str]]]    # (t, agent, [(node, state), …] in tree order)


class Interval(NamedTuple):
    """One node of one agent in one state from t_start to t_end (seconds)."""

    t_start: float
    t_end: float
    agent: str
    node: str
    state: str


class TimelineError(Exception):
    """A bag that cannot be drawn; the message says why."""


def intervals(snapshots: Iterable[Snapshot], t_end: Optional[float] = None) -> List[Interval]:
    """State intervals from tree snapshots (in any order; sorted by time, stable).

    A node's interval starts at the first snapshot of its agent that shows the node in that state
    and ends at the first one showing another state; the open ones end at `t_end` (default: the
    last snapshot's time). Intervals of zero length (a change in the very last snapshot) are left
    out. Sorted by agent (first seen), node (tree order), then time."""
    ordered = sorted(snapshots, key=lambda s: s[0])
    if not ordered:
        return []
    end = ordered[-1][0] if t_end is None else t_end
    open_: Dict[Tuple[str, str], Tuple[float, str]] = {}
    rank: Dict[Tuple[str, str], Tuple[int, int]] = {}
    agents: Dict[str, int] = {}
    out: List[Interval] = []
    for t, agent, nodes in ordered:
        agents.setdefault(agent, len(agents))
        for position, (node, state) in enumerate(nodes):
            key = (agent, node)
            rank.setdefault(key, (agents[agent], position))
            current = open_.get(key)
            if current is None:
                open_[key] = (t, state)
            elif current[1] != state:
                out.append(Interval(current[0], t, agent, node, current[1]))
                open_[key] = (t, state)
    for (agent, node), (start, state) in open_.items():
        out.append(Interval(start, max(start, end), agent, node, state))
    out = [i for i in out if i.t_end > i.t_start]
    return sorted(out, key=lambda i: (rank[(i.agent, i.node)], i.t_start))


def node_order(snapshots: Iterable[Snapshot]) -> Dict[str, List[str]]:
    """Each agent's nodes in tree order (as first seen), by agent."""
    order: Dict[str, List[str]] = {}
    for _t, agent, nodes in sorted(snapshots, key=lambda s: s[0]):
        seen = order.setdefault(agent, [])
        for node, _state in nodes:
            if node not in seen:
                seen.append(node)
    return order


@dataclass
class Marker:
    """A collision (Issue) or an answer (Resolution) at time t."""

    t: float
    kind: str          # "issue" | "resolution"
    label: str


@dataclass
class Recording:
    """What a bag holds for the diagram; times in seconds from `origin` (a ROS time)."""

    origin: float
    snapshots: List[Snapshot] = field(default_factory=list)
    kinds: Dict[str, Dict[str, str]] = field(default_factory=dict)     # agent -> node -> NodeStatus.kind
    agent_kinds: Dict[str, str] = field(default_factory=dict)          # agent -> robot | human
    markers: List[Marker] = field(default_factory=list)
    end: float = 0.0
    warnings: List[str] = field(default_factory=list)                  # what was left out or re-timed

    def agents(self) -> List[str]:
        """Robots first (the one called robot before others), then humans (human first), then the rest."""
        def key(agent: str) -> Tuple[int, int, str]:
            kind = self.agent_kinds.get(agent, "")
            rank = {"robot": 0, "human": 1}.get(kind, 2)
            return (rank, 0 if agent == kind else 1, agent)
        return sorted({a for _t, a, _n in self.snapshots}, key=key)


def _stamp(msg: object, received: float, window: float) -> Tuple[float, bool]:
    """The message's time: its header stamp, or the receive time (and True) when it has none or
    one further than `window` s from the receive time (a clock mix-up or a forged stamp)."""
    header = getattr(msg, "header", None)
    t = header.stamp.to_sec() if header is not None else 0.0
    if t <= 0:
        return received, False
    if abs(t - received) > window:
        return received, True
    return t, False


def read_bag(path: str, window: float = STAMP_WINDOW) -> Recording:
    """The tree statuses, issues and resolutions of a bag (TimelineError when it has none or is bad);
    a stamp farther than `window` s from the receive time is replaced by it."""
    if not os.path.exists(path):
        raise TimelineError("%s: no such file" % path)
    if os.path.isdir(path):
        raise TimelineError("%s: is a directory, not a bag" % path)
    try:
        import genpy     # here, so that the pure parts of this module need no ROS
        import rosbag
    except ImportError as err:
        raise TimelineError("the rosbag Python API is not available (%s): run inside tools/with-env" % err)
    try:
        with rosbag.Bag(path, "r") as bag:
            info = bag.get_type_and_topic_info().topics
            expected = {t: "hrc_tree/TreeStatus" for t in info if STATUS_TOPIC.match(t)}
            expected.update({t: kind for t, kind in MARKER_TYPES.items() if t in info})
            wanted = [t for t, kind in expected.items() if info[t].msg_type == kind]
            warnings = ["%s: left out: it carries %s, not %s" % (t, info[t].msg_type, kind)
                        for t, kind in sorted(expected.items()) if t not in wanted]
            if not any(STATUS_TOPIC.match(t) for t in wanted):
                raise TimelineError("%s: no /hrc/<agent>/tree_status messages in this bag (topics: %s)"
                                    % (path, ", ".join(sorted(info)) or "none"))
            raw: List[Tuple[str, Any, float]] = []
            retimed: Dict[str, int] = {}
            for topic, msg, t in bag.read_messages(topics=wanted):
                stamp, off = _stamp(msg, t.to_sec(), window)
                raw.append((topic, msg, stamp))
                retimed[topic] = retimed.get(topic, 0) + off
    except TimelineError:
        raise
    except rosbag.ROSBagUnindexedException:
        raise TimelineError("%s: the bag is not indexed (recording cut short?): run rosbag reindex on it" % path)
    except (rosbag.ROSBagException, genpy.DeserializationError, struct.error, OSError, ValueError, KeyError,
            EOFError) as err:
        raise TimelineError("%s: not a readable bag (%s)" % (path, str(err) or type(err).__name__))
    rec = _recording(raw)
    rec.warnings = warnings + ["%s: %d messages stamped more than %g s from when the bag received them: "
                               "drawn at the receive time" % (t, n, window)
                               for t, n in sorted(retimed.items()) if n]
    return rec


def _recording(raw: List[Tuple[str, Any, float]]) -> Recording:
    rec = Recording(origin=min(t for _topic, _msg, t in raw))
    issues = set()                     # an open issue is published again each second: its first only
    for topic, msg, stamp in sorted(raw, key=lambda r: r[2]):
        t = stamp - rec.origin
        rec.end = max(rec.end, t)
        match = STATUS_TOPIC.match(topic)
        if match:
            agent = match.group(1)
            rec.agent_kinds.setdefault(agent, getattr(msg, "kind", ""))
            kinds = rec.kinds.setdefault(agent, {})
            for n in msg.nodes:
                kinds.setdefault(n.name, n.kind)
            rec.snapshots.append((t, agent, [(n.name, n.state) for n in msg.nodes]))
        elif topic == "/hrc/issue":
            if msg.id not in issues:
                issues.add(msg.id)
                rec.markers.append(Marker(t, "issue", "collision: %s" % msg.node))
        else:
            heard = '"%s"' % msg.heard if msg.heard else "no answer"
            rec.markers.append(Marker(t, "resolution", "%s → %s" % (heard, msg.winner or "?")))
    return rec


def write_csv(path: str, rows: Sequence[Interval]) -> None:
    """Header `t_start,t_end,agent,node,state`, then one row per interval (seconds, 3 decimals)."""
    with open(path, "w", newline="", encoding="utf-8") as stream:
        writer = csv.writer(stream)
        writer.writerow(["t_start", "t_end", "agent", "node", "state"])
        for i in rows:
            writer.writerow(["%.3f" % i.t_start, "%.3f" % i.t_end, i.agent, i.node, i.state])


def draw(rec: Recording, rows: Sequence[Interval], leaves_only: bool = False, title: str = ""):
    """The figure (matplotlib, Agg): one panel per agent, one row per node (y tick labels = node names)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    order = node_order(rec.snapshots)
    agents = rec.agents()
    shown = {a: [n for n in order[a] if not leaves_only or rec.kinds[a].get(n) == Kind.LEAF] or order[a]
             for a in agents}
    heights = [max(1, len(shown[a])) + 0.6 for a in agents]
    fig, axes = plt.subplots(len(agents), 1, sharex=True, squeeze=False,
                             figsize=(11, 1.2 + 0.42 * sum(heights)),
                             gridspec_kw={"height_ratios": heights})
    by_row: Dict[Tuple[str, str], List[Interval]] = {}
    for i in rows:
        by_row.setdefault((i.agent, i.node), []).append(i)
    t_max = max([rec.end] + [i.t_end for i in rows])
    for ax, agent in zip(axes[:, 0], agents):
        names = shown[agent]
        for y, node in enumerate(names):
            leaf = rec.kinds[agent].get(node) == Kind.LEAF
            for state in (State.INACTIVE, State.ACTIVE, State.WORKING, State.DONE):
                spans = [(i.t_start, i.t_end - i.t_start) for i in by_row.get((agent, node), []) if i.state == state]
                if spans:
                    height = 0.7 if leaf else 0.4
                    ax.broken_barh(spans, (y - height / 2, height), facecolors=COLOURS[state],
                                   alpha=1.0 if leaf else 0.45, linewidth=0)
        labels = [n if rec.kinds[agent].get(n) == Kind.LEAF else "%s (%s)" % (n, rec.kinds[agent].get(n, "?"))
                  for n in names]
        ax.set_yticks(range(len(names)))
        ax.set_yticklabels(labels)
        for tick, node in zip(ax.get_yticklabels(), names):
            if rec.kinds[agent].get(node) != Kind.LEAF:
                tick.set_color("#777777")
                tick.set_fontstyle("italic")
        ax.set_ylim(len(names) - 0.4, -0.6)
        kind = rec.agent_kinds.get(agent, "")
        ax.set_ylabel("%s%s" % (agent, " (%s)" % kind if kind and kind != agent else ""), fontsize=11,
                      fontweight="bold")
        ax.grid(axis="x", color="#dddddd", linewidth=0.6)
        ax.set_axisbelow(True)
        for m in rec.markers:
            ax.axvline(m.t, color=ISSUE_COLOUR if m.kind == "issue" else ANSWER_COLOUR,
                       linestyle="--" if m.kind == "issue" else ":", linewidth=1.2)
    top = axes[0, 0]
    for n, m in enumerate(sorted(rec.markers, key=lambda m: m.t)):
        level = 1.02 + 0.09 * (n % 2)          # alternate heights so that close labels do not overlap
        top.text(m.t, level, m.label, transform=top.get_xaxis_transform(), fontsize=8, ha="center", va="bottom",
                 color=ISSUE_COLOUR if m.kind == "issue" else ANSWER_COLOUR, clip_on=False)
    axes[-1, 0].set_xlim(0, t_max * 1.01 if t_max > 0 else 1.0)
    axes[-1, 0].set_xlabel("time [s] (0 = first message of the bag)")
    handles = [Patch(color=COLOURS[s], label=s.lower())
               for s in (State.INACTIVE, State.ACTIVE, State.WORKING, State.DONE)]
    handles += [Line2D([], [], color=ISSUE_COLOUR, linestyle="--", label="collision (Issue)"),
                Line2D([], [], color=ANSWER_COLOUR, linestyle=":", label="answer (Resolution)")]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
    if title:
        fig.suptitle(title, fontsize=11)
    fig.tight_layout(rect=(0, 0.05, 1, 0.97 if title else 1.0))
    return fig


def _output_problem(output: str, bag: str) -> str:
    """Why the figure cannot be written to `output` ('' if it can): a folder, the bag itself, or a
    file type matplotlib does not write."""
    import matplotlib.figure
    if os.path.isdir(output):
        return "a folder: give the figure's file name"
    if os.path.exists(output) and os.path.exists(bag) and os.path.samefile(output, bag):
        return "the bag itself: give the figure another name"
    kinds = matplotlib.figure.Figure().canvas.get_supported_filetypes()
    kind = os.path.splitext(output)[1].lstrip(".").lower()
    if kind not in kinds:
        return "matplotlib writes no %s file (give one of .%s)" % (
            "'.%s'" % kind if kind else "extension-less", ", .".join(sorted(kinds)))
    return ""


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree timeline BAG [-o PNG] [--csv CSV] [--leaves-only] [--title TEXT]"""
    parser = argparse.ArgumentParser(prog="rosrun hrc_tree timeline",
                                     description="Draw the paper's Fig. 5 (every node's state over time, "
                                                 "per agent) from a bag of the /hrc/* topics.")
    parser.add_argument("bag", help="a bag recorded with the /hrc/* topics (e.g. record:=true)")
    parser.add_argument("-o", "--output", help="PNG to write (default: the bag's name with .png)")
    parser.add_argument("--csv", help="also write the intervals: t_start,t_end,agent,node,state")
    parser.add_argument("--leaves-only", action="store_true", help="rows for the leaves only")
    parser.add_argument("--title", help="the figure's title (default: the bag's file name)")
    parser.add_argument("--stamp-window", type=float, default=STAMP_WINDOW, metavar="S",
                        help="a stamp farther than S s from the bag's receive time is drawn at the receive "
                             "time (default %g, the run's /hrc/stamp_window default)" % STAMP_WINDOW)
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    if not args.stamp_window > 0:
        parser.error("--stamp-window must be > 0 s, got %g" % args.stamp_window)
    output = args.output or os.path.splitext(args.bag)[0] + ".png"
    problem = _output_problem(output, args.bag)
    if problem:
        print("hrc_tree: error: -o %s: %s" % (output, problem), file=sys.stderr)
        return 2
    try:
        rec = read_bag(args.bag, args.stamp_window)
        rows = intervals(rec.snapshots, rec.end)
        if args.csv:
            write_csv(args.csv, rows)
        fig = draw(rec, rows, args.leaves_only, args.title or os.path.basename(args.bag))
        fig.savefig(output, dpi=120)
    except TimelineError as err:
        print("hrc_tree: error: %s" % err, file=sys.stderr)
        return 2
    except OSError as err:
        print("hrc_tree: error: cannot write %s (%s)" % (err.filename or output, err.strerror or err),
              file=sys.stderr)
        return 2
    for warning in rec.warnings:
        print("hrc_tree: warning: %s" % warning, file=sys.stderr)
    markers = rec.markers
    print("%s: %d agents, %d intervals, %d collisions, %d answers, %.1f s -> %s%s" % (
        args.bag, len(rec.agents()), len(rows), sum(m.kind == "issue" for m in markers),
        sum(m.kind == "resolution" for m in markers), rec.end, output,
        " and %s" % args.csv if args.csv else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
