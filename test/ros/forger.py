#!/usr/bin/env python3
"""A forger for the fault tests: Resolutions, Issues, ObjectStatus and ObjectPoses at ~rate (50 Hz)
all run long.

~mode `perfect`: well-formed messages that would change the run if believed — answers to the
robot's real open issue (both winners in turn), a real-looking issue about the burger, each
object's status saying the person started it, every object at its goal, a spoken "yes" on
/hrc/audio, the person's tree status (stamped now) saying every leaf is done — from a sender nobody
allows. ~mode `content`:
messages whose contents contradict what they claim, from a sender the launch allows (so that the
content checks, not the sender check, must catch them): answers to issues never raised, to the
real issue with another node, another object or a winner who is not one of its agents; issues about a spoon or
with an agent not in the run; the teapot's status on the cup's topic, out-of-range numbers,
started and done at once, object poses in another frame or with fewer poses than names. It starts
once /fault/forge is true.
"""

import itertools

import numpy as np
import rospy
from geometry_msgs.msg import Pose
from hrc_tree import speech
from hrc_tree.files import config_file
from hrc_tree.msg import Audio, Issue, NodeStatus, ObjectPoses, ObjectStatus, Resolution, TreeStatus
from hrc_tree.task_file import load_tree

OBJECTS = ("cup", "teapot", "apple", "burger")


def main() -> None:
    rospy.init_node("forger")
    mode = rospy.get_param("~mode", "perfect")
    latest = {}
    rospy.Subscriber("/hrc/issue", Issue, lambda m: latest.update(issue=m)
                     if m._connection_header["callerid"] == "/robot_tree" else None, queue_size=10)
    resolution = rospy.Publisher("/hrc/resolution", Resolution, queue_size=10)
    issue = rospy.Publisher("/hrc/issue", Issue, queue_size=10)
    status = {o: rospy.Publisher("/hrc/objects/%s/status" % o, ObjectStatus, queue_size=10) for o in OBJECTS}
    poses = rospy.Publisher("/hrc/object_poses", ObjectPoses, queue_size=10)
    audio = rospy.Publisher("/hrc/audio", Audio, queue_size=10)
    human = rospy.Publisher("/hrc/human/tree_status", TreeStatus, queue_size=10)
    said = np.concatenate([speech.synthesize("yes", "en-us", 150, 50), np.zeros(speech.RATE // 2, np.int16)])
    yes = itertools.cycle(speech.chunks(said, 0.02))          # 20 ms a chunk: real time at 50 Hz
    tree = load_tree(config_file("tea_table.yaml"))
    goals = tree.objects
    all_done = TreeStatus(agent="human", kind="human", index=1,
                          nodes=[NodeStatus(name=n.name, kind=str(n.kind), state="DONE", object=n.object or "")
                                 for n in tree.nodes])
    at_goal = ObjectPoses(names=list(OBJECTS), poses=[Pose() for _ in OBJECTS])
    for pose, obj in zip(at_goal.poses, OBJECTS):
        pose.position.x, pose.position.y, pose.position.z = goals[obj].goal
        pose.orientation.w = 1.0
    rate = rospy.Rate(float(rospy.get_param("~rate", 50.0)))
    k = 0
    while not rospy.is_shutdown():
        rate.sleep()
        if not rospy.get_param("/fault/forge", False):    # the checker listens to /rosout first
            continue
        k += 1
        real = latest.get("issue")
        if mode == "perfect":
            if real is not None:
                resolution.publish(Resolution(issue_id=real.id, node=real.node, object=real.object,
                                              winner=("robot", "human")[k % 2], heard="yes"))
            issue.publish(Issue(id="robot-ffff-%d" % (k % 3), node="burger", object="burger", other_node="burger",
                                other_object="burger", agents=["robot", "human"], kind="collision"))
            for obj in OBJECTS:
                status[obj].publish(ObjectStatus(object=obj, chance=50.0, sim_score=0.9, started=True))
            at_goal.header.stamp, at_goal.header.frame_id = rospy.Time.now(), "table"
            poses.publish(at_goal)
            audio.publish(Audio(sample_rate=speech.RATE, samples=next(yes).tolist()))
            all_done.header.stamp = rospy.Time.now()
            human.publish(all_done)
        else:
            resolution.publish(Resolution(issue_id="robot-ffff-%d" % k, node="cup", winner="robot", heard="yes"))
            resolution.publish(Resolution(issue_id="nobody-7", node="kettle", winner="robot"))
            if real is not None:
                resolution.publish(Resolution(issue_id=real.id, node=real.node, object=real.object, winner="nobody"))
                resolution.publish(Resolution(issue_id=real.id, node="teapot", object="teapot", winner="robot"))
                resolution.publish(Resolution(issue_id=real.id, node=real.node, object="spoon", winner="robot"))
            issue.publish(Issue(id="robot-eeee-1", node="spoon", object="spoon", other_node="spoon",
                                other_object="spoon", agents=["robot", "human"]))
            issue.publish(Issue(id="robot-eeee-2", node="cup", object="cup", other_node="cup",
                                other_object="cup", agents=["robot", "bob"]))
            issue.publish(Issue(id="robot-eeee-3", node="cup", object="teapot", other_node="cup",
                                other_object="cup", agents=["robot", "human"]))
            status["cup"].publish(ObjectStatus(object="teapot", chance=9.0, started=True))
            status["teapot"].publish(ObjectStatus(object="teapot", chance=-1.0))
            status["apple"].publish(ObjectStatus(object="apple", chance=float("nan"), sim_score=5.0))
            status["burger"].publish(ObjectStatus(object="burger", sim_score=5.0))
            status["burger"].publish(ObjectStatus(object="burger", started=True, done=True))
            at_goal.header.stamp, at_goal.header.frame_id = rospy.Time.now(), "camera_rgb_optical_frame"
            poses.publish(at_goal)
            poses.publish(ObjectPoses(names=list(OBJECTS), poses=at_goal.poses[:2]))


if __name__ == "__main__":
    try:
        main()
    except rospy.ROSInterruptException:
        pass
