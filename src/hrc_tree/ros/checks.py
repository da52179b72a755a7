"""Incoming messages checked against what they claim (ROS 1 has no authentication).

Each check returns why a message is dropped ('' when it is fine). What a message may claim:
- a Resolution answers an issue of this run (its id, its node), names a winner among that issue's
  agents, and comes from a node allowed to answer (/hrc/senders/resolution, default [/dialogue]);
- an Issue names leaves of the tree with their objects and two agents of the run (/hrc/agents),
  and comes from a robot's tree (/hrc/senders/issue, default [/robot_tree]);
- an ObjectStatus names its topic's object, with a finite chance >= 0, a sim_score in [-1, 1], not
  started and done at once, from the intention tracker (/hrc/senders/object_status, default
  [/intention]);
- ObjectPoses (what the world says is done, where the arm goes) come from the world's own source:
  the simulator, the fake arm, or a lab's object tracker (/hrc/senders/object_poses, default
  [/baxter_sim, /fake_arm]);
- what the person says (hrc_tree/Audio) comes from the microphone or a simulated person
  (/hrc/senders/audio, default [/microphone, /sim_human, /human_script]), and a typed answer
  (std_msgs/String) from a simulated person (/hrc/senders/answer, default [/sim_human, /human_script]):
  an answer from anyone else could give the robot an object the person holds;
- a dialogue line (hrc_tree/DialogueEvent, shown and logged, never acted on) comes from the dialogue
  or a simulated person (/hrc/senders/dialogue, default [/dialogue, /sim_human, /human_script]);
- a TreeStatus is the agent's of its topic, comes from that agent's tree
  (/hrc/senders/tree_status/<agent>, default [/<agent>_tree]) and is stamped within /hrc/stamp_window
  (default STAMP_WINDOW) of now (not a recording of another run played back).
`Inbound` logs a dropped message once per topic, sender and cause, with the reason, and counts
the rest. The sender is the publisher's caller id from the connection header: unique in a ROS
graph (the master shuts down a node whose name is taken), but not proof against a forger that
bypasses the master (README: security).
"""

import math
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

import rospy

from hrc_tree.common import STAMP_WINDOW
from hrc_tree.ros import names, plumbing
from hrc_tree.tree import Tree

DEFAULT_SENDERS = {"resolution": ["/dialogue"], "issue": ["/robot_tree"], "object_status": ["/intention"],
                   "object_poses": ["/baxter_sim", "/fake_arm"],
                   "audio": ["/microphone", "/sim_human", "/human_script"],
                   "answer": ["/sim_human", "/human_script"], "dialogue": ["/dialogue", "/sim_human", "/human_script"]}
DEFAULT_AGENTS = ["robot", "human"]


def caller_of(msg: Any) -> str:
    """The publisher's caller id of a received message ('' when unknown, e.g. a local call)."""
    return (getattr(msg, "_connection_header", None) or {}).get("callerid", "")


class Senders(List[str]):
    """Caller ids allowed to publish a kind of message, and the parameter that lists them (named in
    the log line of a message dropped for its sender, so that a lab knows what to set)."""

    def __init__(self, ids: Sequence[str], param: str) -> None:
        super().__init__(ids)
        self.param = param


def _names(param: str, default: List[str]) -> Senders:
    value = rospy.get_param(param, default)
    if isinstance(value, str):
        value = [v.strip() for v in value.split(",") if v.strip()]
    if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
        raise ValueError("parameter %s must be a list of names, got %r" % (param, value))
    return Senders(["/" + v.lstrip("/") for v in value], param)


def senders(kind: str) -> Senders:
    """Caller ids allowed to publish `kind` (resolution, issue, object_status, object_poses, audio,
    answer, dialogue): /hrc/senders/<kind>."""
    return _names(names.SENDERS + kind, DEFAULT_SENDERS[kind])


def tree_status_senders(agents: Sequence[str]) -> Dict[str, Senders]:
    """Caller ids allowed to publish each agent's tree status: /hrc/senders/tree_status/<agent>,
    default that agent's tree node, /<agent>_tree (the launch files' name)."""
    return {a: _names(names.SENDERS + "tree_status/" + a, ["/%s_tree" % a]) for a in agents}


def stamp_window() -> float:
    """How far from now a tree status may be stamped, in s (/hrc/stamp_window, default STAMP_WINDOW)."""
    return plumbing.number_param(names.STAMP_WINDOW, STAMP_WINDOW)


def run_agents() -> List[str]:
    """The agents of the run (/hrc/agents, default robot and human)."""
    return plumbing.agents_param(names.AGENTS, DEFAULT_AGENTS)


class Inbound:
    """Drops bad messages: one log line per topic, sender and cause; the rest are counted."""

    def __init__(self, node: str) -> None:
        self.node = node
        self.counts: Dict[Tuple[str, str, str], int] = {}

    def drop(self, topic: str, msg: Any, cause: str, reason: str) -> None:
        """Log (once per cause) and count a dropped message."""
        sender = caller_of(msg) or "an unknown sender"
        key = (topic, sender, cause)
        count = self.counts.get(key, 0)
        self.counts[key] = count + 1
        if count == 0:
            rospy.logwarn("%s: dropped %s from %s: %s (logged once per cause; later ones are counted)",
                          self.node, topic, sender, reason)

    def allowed(self, topic: str, msg: Any, allowed: Sequence[str]) -> bool:
        """Whether the sender is one of `allowed`; drops (and logs) the message otherwise."""
        if caller_of(msg) in allowed:
            return True
        param = getattr(allowed, "param", "")
        self.drop(topic, msg, "sender", "only %s may publish it%s" % (", ".join(allowed) or "nobody",
                                                                      " (parameter %s)" % param if param else ""))
        return False

    def poses(self, topic: str, msg: Any, allowed: Sequence[str], frame: str) -> bool:
        """Whether ObjectPoses are the world's: from one of `allowed`, a pose per name, in `frame` (or
        in no frame); drops (and logs) them otherwise."""
        if not self.allowed(topic, msg, allowed):
            return False
        if len(msg.names) != len(msg.poses):
            self.drop(topic, msg, "length", "%d names and %d poses" % (len(msg.names), len(msg.poses)))
            return False
        if msg.header.frame_id and msg.header.frame_id.lstrip("/") != frame:
            self.drop(topic, msg, "frame", "poses in frame %r, not %r" % (msg.header.frame_id, frame))
            return False
        return True

    def tree_status(self, agent: str, msg: Any, allowed: Sequence[str], now: float, window: float) -> bool:
        """Whether a TreeStatus on `agent`'s topic is that agent's tree's, of now (received at `now`,
        within `window` s: tree_status_problem); drops (and logs) it otherwise."""
        topic = names.tree_status(agent)
        if not self.allowed(topic, msg, allowed):
            return False
        cause, reason = tree_status_problem(msg, agent, now, window)
        if cause:
            self.drop(topic, msg, cause, reason)
            return False
        return True

    def total(self) -> int:
        """How many messages were dropped."""
        return sum(self.counts.values())


def issue_problem(msg: Any, tree: Tree, agents: Sequence[str]) -> Tuple[str, str]:
    """(cause, reason) for an Issue that is not one this run can raise; ('', '') when fine."""
    leaves = {leaf.name: leaf.object for leaf in tree.leaves}
    if not msg.id:
        return "id", "an issue without an id"
    for field, obj_field in (("node", "object"), ("other_node", "other_object")):
        node = getattr(msg, field)
        if node not in leaves:
            return field, "%s %r is not a leaf of the task (leaves: %s)" % (field, node, ", ".join(sorted(leaves)))
        obj = getattr(msg, obj_field)
        if obj and obj != leaves[node]:
            return obj_field, "%s %r is not the object of %s (%s)" % (obj_field, obj, node, leaves[node])
    if len(msg.agents) != 2 or msg.agents[0] == msg.agents[1]:
        return "agents", "agents must be a robot and a person, got %s" % list(msg.agents)
    unknown = [a for a in msg.agents if a not in agents]
    if unknown:
        return "agents", "agent %r is not in this run (agents: %s)" % (unknown[0], ", ".join(agents))
    if msg.kind not in ("", "collision"):
        return "kind", "unknown kind %r" % msg.kind
    return "", ""


def tree_status_problem(msg: Any, topic_agent: str, now: float, window: float = STAMP_WINDOW) -> Tuple[str, str]:
    """(cause, reason) for a TreeStatus that is not `topic_agent`'s of now (stamped within `window`
    s); ('', '') when fine. Its sender is checked apart (Inbound.allowed, tree_status_senders)."""
    if msg.agent != topic_agent:
        return "agent", "it says it is agent %r" % msg.agent
    t = msg.header.stamp.to_sec()
    if abs(t - now) > window:
        return "stamp", "stamped %.1f s, %.1f s from now (more than %g s: not of this run)" % (t, t - now, window)
    return "", ""


def object_status_problem(msg: Any, topic_object: str) -> Tuple[str, str]:
    """(cause, reason) for an ObjectStatus that does not hold for its topic; ('', '') when fine."""
    if msg.object != topic_object:
        return "object", "it names %r on the topic of %r" % (msg.object, topic_object)
    if not (math.isfinite(msg.chance) and msg.chance >= 0.0):
        return "chance", "chance %r is not a finite number >= 0" % msg.chance
    if not (math.isfinite(msg.sim_score) and -1.0 <= msg.sim_score <= 1.0):
        return "sim_score", "sim_score %r is not in [-1, 1]" % msg.sim_score
    if msg.started and msg.done:
        return "flags", "started and done at once"
    return "", ""


class IssueBook:
    """The issues of this run one tree knows (its own, or those naming its agent), to check the
    Resolutions that claim to answer them; `objects` maps the task's leaves to their objects."""

    def __init__(self, objects: Mapping[str, str]) -> None:
        self.objects = dict(objects)
        self.issues: Dict[str, Any] = {}
        self.inherited: Optional[Tuple[str, str]] = None   # (id prefix, node): a previous incarnation's

    def add(self, issue_id: str, node: str, agents: Sequence[str]) -> None:
        """An issue raised (by this tree) or seen (naming this tree's agent)."""
        self.issues[issue_id] = (node, tuple(agents))

    def inherit(self, prefix: str, node: str) -> None:
        """An open question of a previous incarnation of this robot on `node`, id unknown: its ids
        start with `prefix` ("<agent>-")."""
        self.inherited = (prefix, node)

    def problem(self, msg: Any, own_prefix: str = "") -> Tuple[str, str]:
        """(cause, reason) for a Resolution that answers none of these issues (its id, its node, a
        winner among its agents) or names another object than its node's; ('', '') when fine."""
        known = self.issues.get(msg.issue_id)
        if known is None and self.inherited is not None:
            prefix, node = self.inherited
            if (msg.issue_id.startswith(prefix) and not (own_prefix and msg.issue_id.startswith(own_prefix))
                    and msg.node == node):
                known = (node, ())                     # its agents unknown: any winner
        if known is None:
            return "issue", "issue %r was never raised in this run" % msg.issue_id
        node, agents = known
        if msg.node != node:
            return "node", "issue %s is about %s, not %r" % (msg.issue_id, node, msg.node)
        if agents and msg.winner not in agents:
            return "winner", "winner %r is not one of the issue's agents (%s)" % (msg.winner, ", ".join(agents))
        if msg.object != self.objects.get(node):
            return "object", "object %r is not the object of %s (%s)" % (msg.object, node, self.objects.get(node))
        return "", ""
