"""`tree_view` node: every agent's task tree side by side in the terminal, refreshed in place.

    rosrun hrc_tree tree_view [--agents robot,human] [--once] [--tree FILE] [--timeout S]

One line per node in tree order, indented by its depth in the tree file (`--tree`, or the private
parameter ~tree; default the package's config/tea_table.yaml), with its state in the colours of the
paper's Fig. 5, its activation level and potential; under the trees the last Issue, its answer and
the last /hrc/dialogue lines. Agents: `--agents`, or every /hrc/<agent>/tree_status topic published
(looked up again every second). Callbacks only put what arrives in an Inbox; a 5 Hz timer takes it
and redraws.
What it shows is checked as the other nodes check it (hrc_tree.ros.checks): a tree status from its
agent's tree, stamped within /hrc/stamp_window of now; an Issue from a robot's tree, a Resolution
from the dialogue, a dialogue line from the dialogue or a person's stand-in. What is dropped is
logged once per cause; `--any-sender` shows every message, e.g. of a bag played back.
`--once` waits for one status from each agent, prints one snapshot (plain when stdout is not a
terminal) and exits 0, or 1 when a status does not come within `--timeout` seconds.
"""

import argparse
import collections
import re
import shutil
import sys
import threading
from typing import Any, Deque, Dict, List, Optional, Tuple

import rosgraph
import rospy

from hrc_tree import view
from hrc_tree.files import default_config
from hrc_tree.msg import DialogueEvent, Issue, Resolution, TreeStatus
from hrc_tree.ros import checks, names, plumbing
from hrc_tree.task_file import load_tree
from hrc_tree.tree import TreeError

STATUS_TOPIC = re.compile(r"^/hrc/([^/]+)/tree_status$")
TICK = re.compile(r"tick \d+")


def parse_args(argv: List[str]) -> argparse.Namespace:
    """Command-line options (ROS remappings already removed)."""
    parser = argparse.ArgumentParser(prog="rosrun hrc_tree tree_view",
                                     description="Every agent's task tree, live, side by side.")
    parser.add_argument("--agents", help="comma-separated agent names (default: every /hrc/*/tree_status topic)")
    parser.add_argument("--once", action="store_true", help="print one snapshot and exit")
    parser.add_argument("--tree", help="task file for the nodes' depths (default: ~tree, else config/tea_table.yaml)")
    parser.add_argument("--timeout", type=float, default=5.0, help="--once: seconds to wait for the statuses (5)")
    parser.add_argument("--rate", type=float, default=5.0, help="redraws per second (5)")
    parser.add_argument("--dialogue", type=int, default=5, metavar="N", help="dialogue lines shown (5)")
    parser.add_argument("--no-color", action="store_true", help="no colours even on a terminal")
    parser.add_argument("--any-sender", action="store_true",
                        help="show messages from any sender and at any stamp (a bag played back)")
    args = parser.parse_args(argv)
    if args.agents is not None:
        args.agents = [a.strip() for a in args.agents.split(",") if a.strip()]
        bad = [a for a in args.agents if not re.match(r"^[A-Za-z][A-Za-z0-9_]*$", a)]
        if bad:
            parser.error("--agents: %r is not an agent name (expected e.g. robot,human)" % bad[0])
        if not args.agents:
            parser.error("--agents: no agent named (expected e.g. robot,human)")
    if not args.timeout > 0 or not args.rate > 0 or args.dialogue < 0:
        parser.error("--timeout and --rate must be > 0 and --dialogue >= 0")
    return args


class TreeView:
    """Subscriptions (callbacks only put what arrives in an Inbox) and the snapshot they make: each
    snapshot first takes what came and keeps what passes the checks."""

    def __init__(self, agents: Optional[List[str]], node_depths: Dict[str, int], dialogue_lines: int,
                 any_sender: bool = False) -> None:
        self.fixed = agents is not None
        self.any_sender = any_sender
        self.inbound = checks.Inbound("tree_view")
        self.senders = {kind: checks.senders(kind) for kind in ("issue", "resolution", "dialogue")}
        self.tree_senders: Dict[str, checks.Senders] = {}
        self.stamp_window = checks.stamp_window()
        self.node_depths = node_depths
        self.inbox = plumbing.Inbox()
        self.latest: Dict[str, Tuple[TreeStatus, float]] = {}
        self.watched: List[str] = []
        self.subscribers: List[rospy.Subscriber] = []
        self.issue: Optional[Issue] = None
        self.resolution: Optional[Resolution] = None
        self.dialogue: Deque[str] = collections.deque(maxlen=max(1, dialogue_lines))
        self.dialogue_lines = dialogue_lines
        self.changed = threading.Event()
        for agent in agents or []:
            self.watch(agent)
        rospy.Subscriber(names.ISSUE, Issue, self._put("issue"), queue_size=10)
        rospy.Subscriber(names.RESOLUTION, Resolution, self._put("resolution"), queue_size=10)
        rospy.Subscriber(names.DIALOGUE, DialogueEvent, self._put("dialogue"), queue_size=20)

    def _put(self, kind: str, agent: str = "") -> Any:
        def callback(msg: Any) -> None:
            self.inbox.put((kind, agent, msg, rospy.get_time()))
            self.changed.set()
        return callback

    def watch(self, agent: str) -> None:
        """Subscribe to one agent's tree status."""
        if agent in self.watched:
            return
        self.tree_senders[agent] = checks.tree_status_senders([agent])[agent]   # (ValueError: a bad parameter)
        self.watched.append(agent)
        self.subscribers.append(rospy.Subscriber(names.tree_status(agent), TreeStatus, self._put("status", agent),
                                                 queue_size=1))

    def take(self) -> None:
        """Keep what arrived since the last take and passes the checks (unless --any-sender)."""
        for kind, agent, msg, received in self.inbox.take():
            if kind == "status":
                if self.any_sender or self.inbound.tree_status(agent, msg, self.tree_senders[agent], received,
                                                               self.stamp_window):
                    self.latest[agent] = (msg, received)
                continue
            topic = {"issue": names.ISSUE, "resolution": names.RESOLUTION, "dialogue": names.DIALOGUE}[kind]
            if not self.any_sender and not self.inbound.allowed(topic, msg, self.senders[kind]):
                continue
            if kind == "dialogue":
                self.dialogue.append(view.dialogue_text(msg.header.stamp.to_sec(), msg.speaker, msg.kind, msg.text))
            elif not (kind == "issue" and self.issue is not None and self.issue.id == msg.id):
                setattr(self, kind, msg)      # (an open issue published again: keep when it was raised)

    def discover(self) -> None:
        """Watch every agent whose /hrc/<agent>/tree_status is published now (unless --agents)."""
        if self.fixed:
            return
        try:
            topics = rospy.get_published_topics("/hrc")
        except (rospy.ROSException, OSError) as err:
            rospy.logwarn_throttle(10.0, "tree_view: cannot list topics: %s", err)
            return
        for name, _type in topics:
            match = STATUS_TOPIC.match(name)
            if match and match.group(1) not in self.watched:
                try:
                    self.watch(match.group(1))
                except ValueError as err:     # its sender parameter is of the wrong kind: not shown
                    rospy.logerr_throttle(10.0, "tree_view: %s" % err)

    def missing(self) -> List[str]:
        """Watched agents with no status yet."""
        self.take()
        return [a for a in self.watched if a not in self.latest]

    def snapshot(self, colour: bool, width: Optional[int]) -> str:
        """The current picture as text."""
        self.take()
        now = rospy.get_time()
        latest = self.latest
        kinds = {a: m.kind for a, (m, _) in latest.items()}
        views = []
        for agent in view.agent_order(self.watched, kinds):
            if agent not in latest:
                views.append(view.AgentView(agent))
                continue
            msg, received = latest[agent]
            views.append(view.AgentView(agent, msg.kind, msg.tick, max(0.0, now - received),
                                        [view.NodeRow(n.name, n.kind, n.state, n.activation_level,
                                                      n.activation_potential) for n in msg.nodes]))
        footer = view.Footer()
        issue, resolution = self.issue, self.resolution
        if issue is not None:
            footer.issue = view.issue_text(issue.id, issue.node, issue.agents, issue.header.stamp.to_sec())
        if resolution is not None:
            footer.resolution = view.resolution_text(resolution.issue_id, resolution.winner, resolution.heard,
                                                     resolution.header.stamp.to_sec())
        footer.dialogue = list(self.dialogue)[-self.dialogue_lines:] if self.dialogue_lines else []
        return view.render(views, self.node_depths, footer, colour, width)


class Screen:
    """Writes snapshots: in place on a terminal, or on a pipe or file each one that differs from the
    last in more than the tick counters."""

    def __init__(self, tree_view: TreeView, tty: bool, colour: bool) -> None:
        self.view, self.tty, self.colour = tree_view, tty, colour
        self.last = ""
        if tty:
            self._write(view.HIDE_CURSOR + view.CLEAR_SCREEN)
            rospy.on_shutdown(lambda: self._write(view.SHOW_CURSOR))

    def _write(self, text: str) -> None:
        try:
            sys.stdout.write(text)
            sys.stdout.flush()
        except (BrokenPipeError, ValueError):      # the reader went away (e.g. `| head`)
            rospy.signal_shutdown("stdout closed")

    def draw(self, _event: Any = None) -> None:
        """Timer callback: redraw."""
        if rospy.is_shutdown():
            return
        width = shutil.get_terminal_size().columns if self.tty else None
        text = self.view.snapshot(self.colour, width)
        if self.tty:
            self._write(view.redraw(text))
            return
        key = TICK.sub("", text)              # on a pipe: a new snapshot only when something changed
        if key != self.last:
            self._write(text + "\n")
        self.last = key


def load_depths(path: str) -> Dict[str, int]:
    """Node depths from the tree file `path` (a TreeError for a bad one); without a path, from the
    package's config/tea_table.yaml, and an unusable default only means a flat view."""
    if path:
        return view.depths(load_tree(path))
    try:
        return view.depths(load_tree(default_config("tea_table.yaml")))
    except TreeError as err:
        rospy.logwarn("tree_view: no default tree file (%s): nodes shown flat", err)
        return {}


def wait_once(tree_view: TreeView, timeout: float) -> Optional[str]:
    """--once: wait for a status from every agent; None when there, else what is missing."""
    deadline = rospy.get_time() + timeout
    while not rospy.is_shutdown():
        tree_view.discover()
        missing = tree_view.missing()
        if tree_view.watched and not missing:
            return None
        if rospy.get_time() >= deadline:
            if not tree_view.watched:
                return ("no /hrc/<agent>/tree_status topic is published within %.0f s (is a task_tree "
                        "running? name the agents with --agents)" % timeout)
            return "no status from %s within %.0f s" % (
                ", ".join("%s (/hrc/%s/tree_status)" % (a, a) for a in missing), timeout)
        tree_view.changed.clear()
        tree_view.changed.wait(0.1)       # a user command's wait, not a control path
    return "interrupted"


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree tree_view [--agents …] [--once] [--tree FILE]"""
    argv = list(sys.argv if argv is None else argv)
    args = parse_args(rospy.myargv(argv)[1:])
    try:                                   # a --tree file's mistake is said with or without a master
        node_depths = load_depths(args.tree) if args.tree else None
        if not rosgraph.Master("/tree_view").is_online():
            print("hrc_tree: error: no ROS master at %s (start roscore, or set ROS_MASTER_URI)"
                  % rosgraph.get_master_uri(), file=sys.stderr)
            return 1
        rospy.init_node("tree_view", anonymous=True, argv=argv)
        if node_depths is None:
            node_depths = load_depths(rospy.get_param("~tree", ""))
    except TreeError as err:
        print("hrc_tree: error: %s" % err, file=sys.stderr)
        return 2
    try:
        tree_view = TreeView(args.agents, node_depths, args.dialogue, args.any_sender)
    except ValueError as err:                # a sender or stamp-window parameter of the wrong kind
        print("hrc_tree: error: %s" % err, file=sys.stderr)
        return 2
    tty = sys.stdout.isatty()
    colour = tty and not args.no_color
    if args.once:
        problem = wait_once(tree_view, args.timeout)
        if problem is not None:
            print("hrc_tree: error: %s" % problem, file=sys.stderr)
            return 1
        sys.stdout.write(tree_view.snapshot(colour, None))
        sys.stdout.flush()
        rospy.signal_shutdown("done")
        return 0
    screen = Screen(tree_view, tty, colour)
    tree_view.discover()
    rospy.Timer(rospy.Duration(1.0), lambda _event: tree_view.discover())
    rospy.Timer(rospy.Duration(1.0 / args.rate), screen.draw)
    rospy.spin()
    return 0


if __name__ == "__main__":
    sys.exit(main())
