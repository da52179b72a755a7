"""`sim_human` node: the simulated person of baxter_sim — the human_script's person (a script of
config/scenarios/ or a random policy; the same answers by voice, topic or Resolution), whose hand
moves like a person's (hrc_tree.reach: minimum-jerk reaches of 1-1.5 s over a lift arc with a
slight lateral curve, ending beside the object; a little tremor) and grasps and places the real
simulated objects. It sees what a person sees: the objects (/hrc/object_poses) and where the
robot is going (its tree status); it never publishes what the robot's intention node computes.

Drives baxter_sim with /sim/human/hand_command (geometry_msgs/PointStamped) and /sim/human/grasp
(std_msgs/String). Ground truth for tests only, never read by the robot's nodes:
/sim/human/hand (PointStamped, the hand without tremor) and /sim/human/action (std_msgs/String,
"<phase> <object>" on every change: wait, reach, grasp, carry, place, return, idle).

Parameters: those of human_script (~agent, ~robots, ~tree, ~scenario, ~random, ~seed, ~config,
~answers, ~voice, ~speed, ~pitch) and ~rate (60 Hz of sim time), ~tremor (0.002 m), ~start_after
(0 s of sim time: the person starts then), ~scene (config/scene.yaml: the hand's home).
"""

import sys
from dataclasses import replace
from typing import Any, List, Optional

import numpy as np
import rospy
from geometry_msgs.msg import PointStamped
from std_msgs.msg import String

from hrc_tree import reach, simulated
from hrc_tree.ros import names, plumbing
from hrc_tree.ros.standins.human_script import HumanScript
from hrc_tree.sim.scene import load_scene


class SimHuman(HumanScript):
    """A human_script person with a body in the simulator."""

    def __init__(self) -> None:
        self.motion = reach.PersonMotion(np.random.default_rng(plumbing.int_param("~seed", 0) + 1))
        self.tremor = plumbing.number_param("~tremor", 0.002, zero_ok=True)
        self.noise = np.random.default_rng(plumbing.int_param("~seed", 0) + 2)
        self.holding = ""
        self.start_after = plumbing.number_param("~start_after", 0.0, zero_ok=True)
        if not rospy.has_param("~rate"):
            rospy.set_param("~rate", 60.0)
        x, y, z = (float(v) for v in load_scene(plumbing.str_param("~scene", "")).human.home)
        home = (x, y, z)                       # (a bad scene is said before the script starts up)
        super().__init__()
        self.person.config = replace(self.person.config, home=home)
        self.person.position = home

    def _update(self, event: Any) -> None:
        """The human_script's tick, once ~start_after (s of sim time) has passed; the hand rests before."""
        now = rospy.get_time()
        if now < self.start_after:
            self.last = now
            self._publish_person(now, rospy.Time.from_sec(now))
            return
        super()._update(event)

    def _motion(self) -> Optional[simulated.Motion]:
        return self.motion

    def _publishers(self) -> None:
        self.hand_pub = rospy.Publisher(names.HUMAN_HAND_COMMAND, PointStamped, queue_size=10)
        self.grasp_pub = rospy.Publisher(names.HUMAN_GRASP, String, queue_size=10, latch=True)
        self.truth_pub = rospy.Publisher(names.HUMAN_HAND, PointStamped, queue_size=10)
        self.action_pub = rospy.Publisher(names.HUMAN_ACTION, String, queue_size=10, latch=True)

    def _publish_person(self, now: float, stamp: rospy.Time) -> None:
        person = self.person
        position: np.ndarray = np.asarray(person.position, dtype=float)
        holding = next((obj for obj, who in self.world.holder.items() if who == self.agent), "")
        if holding != self.holding:
            if holding:                   # the grasp: the object keeps its offset from the hand
                self.motion.carry_offset = np.asarray(self.world.position[holding], dtype=float) - position
            self.grasp_pub.publish(String(holding))
            self.holding = holding
        self._publish_action(now)
        shaken = position + self.noise.normal(0.0, self.tremor, 3) if self.tremor > 0 else position
        for publisher, point in ((self.hand_pub, shaken), (self.truth_pub, position)):
            msg = PointStamped()
            msg.header.stamp, msg.header.frame_id = stamp, "table"
            msg.point.x, msg.point.y, msg.point.z = (float(v) for v in point)
            publisher.publish(msg)


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree sim_human"""
    return plumbing.run_node("sim_human", SimHuman, argv)


if __name__ == "__main__":
    sys.exit(main())
