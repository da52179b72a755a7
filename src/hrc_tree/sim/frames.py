"""The robot's link tree as tf carries it (no ROS), as robot_state_publisher would publish it from
the model: one transform per URDF joint, from its parent link to its child link. Across a fixed
joint the transform never changes (tf_static); across a moving joint it follows the joint.

    tree = FrameTree(robot)
    for frame in tree.fixed + tree.moving:
        parent, child, position, orientation = frame.parent, frame.child, *tree.transform(frame)
"""

from dataclasses import dataclass
from typing import Any, List, Tuple

import pybullet as p

Pose = Tuple[Tuple[float, float, float], Tuple[float, float, float, float]]


@dataclass(frozen=True)
class Frame:
    """One joint of the model: its parent link and its child link."""

    parent: str
    child: str


class FrameTree:
    """The frames of a hrc_tree.sim.baxter.Baxter (or any body with link_index and link_pose)."""

    def __init__(self, robot: Any) -> None:
        self.robot = robot
        names = {index: name for name, index in robot.link_index.items()}
        self.root = names[-1]
        self.fixed: List[Frame] = []
        self.moving: List[Frame] = []
        for link in sorted(i for i in names if i >= 0):
            info = p.getJointInfo(robot.body, link, physicsClientId=robot.client)
            frame = Frame(names[info[16]], names[link])
            (self.fixed if info[2] == p.JOINT_FIXED else self.moving).append(frame)

    def transform(self, frame: Frame) -> Pose:
        """The child link's pose in its parent link's frame now."""
        parent = self.robot.link_pose(frame.parent)
        child = self.robot.link_pose(frame.child)
        inv_pos, inv_orn = p.invertTransform(*parent)
        position, orientation = p.multiplyTransforms(inv_pos, inv_orn, *child)
        return tuple(position), tuple(orientation)   # type: ignore[return-value]
