"""Conversions between the core's plain types and the package's ROS messages, with validation."""

import math
from typing import Any, Optional, Sequence

import rospy
from geometry_msgs.msg import Pose, TransformStamped

from hrc_tree import dialogue, engine
from hrc_tree.msg import DialogueEvent, Issue, NodeStatus, ObjectStatus, Resolution, TreeStatus


def tree_status_msg(status: engine.TreeStatus, stamp: rospy.Time) -> TreeStatus:
    """The engine's status of one tick as a hrc_tree/TreeStatus."""
    msg = TreeStatus(agent=status.agent, kind=status.kind, index=status.index, tick=status.tick)
    msg.header.stamp = stamp
    msg.nodes = [NodeStatus(name=n.name, kind=n.kind, state=n.state, activation_level=n.activation_level,
                            activation_potential=n.activation_potential, object=n.object, best_leaf=n.best_leaf)
                 for n in status.nodes()]
    return msg


def tree_status_from_msg(msg: TreeStatus) -> engine.TreeStatus:
    """A peer's hrc_tree/TreeStatus for the engine (the engine checks names, states and values)."""
    nodes = msg.nodes
    return engine.TreeStatus(msg.agent, msg.kind, msg.index, msg.tick, msg.header.stamp.to_sec(),
                             [n.name for n in nodes], [n.state for n in nodes],
                             [n.activation_level for n in nodes], [n.activation_potential for n in nodes],
                             [n.best_leaf for n in nodes], [n.kind for n in nodes], [n.object for n in nodes])


def observation_from_msg(msg: ObjectStatus) -> Optional[engine.ObjectObservation]:
    """An ObjectStatus for the human model, or None when its numbers are not finite."""
    if not (math.isfinite(msg.chance) and math.isfinite(msg.sim_score)):
        return None
    return engine.ObjectObservation(msg.object, msg.chance, msg.started, msg.done, msg.sim_score)


def object_status_msg(obs: Any, stamp: rospy.Time) -> ObjectStatus:
    """A tracker's view of one object (an engine.ObjectObservation, an intention.ObjectStatusView: any with
    object, sim_score, chance, started and done) as a hrc_tree/ObjectStatus."""
    msg = ObjectStatus(object=obs.object, sim_score=obs.sim_score, chance=obs.chance, started=obs.started,
                       done=obs.done)
    msg.header.stamp = stamp
    return msg


def issue_msg(issue: engine.Issue, stamp: rospy.Time) -> Issue:
    """An engine Issue as a hrc_tree/Issue."""
    msg = Issue(id=issue.id, node=issue.node, object=issue.object, other_node=issue.other_node,
                other_object=issue.other_object, agents=list(issue.agents), kind=issue.kind)
    msg.header.stamp = stamp
    return msg


def issue_from_msg(msg: Issue) -> engine.Issue:
    """A hrc_tree/Issue as the engine's Issue."""
    return engine.Issue(msg.id, msg.node, msg.object, msg.other_node, msg.other_object, tuple(msg.agents), msg.kind)


def resolution_msg(resolution: engine.Resolution, obj: str, stamp: rospy.Time) -> Resolution:
    """An engine Resolution as a hrc_tree/Resolution."""
    msg = Resolution(issue_id=resolution.issue_id, node=resolution.node, object=obj,
                     winner=resolution.winner, heard=resolution.heard)
    msg.header.stamp = stamp
    return msg


def resolution_from_msg(msg: Resolution) -> engine.Resolution:
    """A hrc_tree/Resolution for the engine."""
    return engine.Resolution(msg.issue_id, msg.node, msg.winner, msg.heard)


def dialogue_event_msg(line: dialogue.Line) -> DialogueEvent:
    """A line of the dialogue as a hrc_tree/DialogueEvent (stamped with the line's time)."""
    msg = DialogueEvent(issue_id=line.issue_id, speaker=line.speaker, kind=str(line.kind), text=line.text)
    msg.header.stamp = rospy.Time.from_sec(line.t)
    return msg


def pose_msg(position: Sequence[float], orientation: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> Pose:
    """geometry_msgs/Pose of a position and an (x, y, z, w) quaternion."""
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = (float(v) for v in position)
    q = pose.orientation
    q.x, q.y, q.z, q.w = (float(v) for v in orientation)
    return pose


def transform_msg(stamp: rospy.Time, parent: str, child: str, position: Sequence[float],
                  orientation: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> TransformStamped:
    """geometry_msgs/TransformStamped of child in parent."""
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = stamp, parent, child
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = (float(v) for v in position)
    r = t.transform.rotation
    r.x, r.y, r.z, r.w = (float(v) for v in orientation)
    return t
