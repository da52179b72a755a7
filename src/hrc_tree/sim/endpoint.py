"""The endpoint state of an arm (no ROS): the pose, twist and wrench of its gripper frame
(GRIPPER_FRAME) in the robot's `base` frame, as /robot/limb/<side>/endpoint_state carries them.

The wrench is what the world applies to the hand beyond the wrist (the hand, the gripper and its
fingers): the contact forces on those links from other bodies and, while the gripper holds an
object rigidly, the object's weight and the contacts on it (as a table pushing up on a placed
object); the torque is taken about the gripper frame's origin. Inertial forces are left out (a real
Baxter estimates its wrench from the joint torques, noisier and biased).
"""

from dataclasses import dataclass
from typing import Any, Iterable, Sequence, Set, Tuple

import numpy as np
import pybullet as p

from hrc_tree.sim.baxter import ARM_JOINTS, GRIPPER_FRAME

Vector = Tuple[float, float, float]


@dataclass
class Endpoint:
    """The gripper frame of one arm in `base`: pose, twist (of the frame's origin) and wrench."""

    position: Vector
    orientation: Tuple[float, float, float, float]
    linear: Vector
    angular: Vector
    force: Vector
    torque: Vector


def hand_links(robot: Any, arm: str) -> Set[int]:
    """The links beyond the arm's last joint (w2): hand, gripper, fingers, cameras."""
    parent = {i: p.getJointInfo(robot.body, i, physicsClientId=robot.client)[16] for i in robot.link_index.values()
              if i >= 0}
    wrist = robot.joint_index[ARM_JOINTS[arm][-1]]
    links = {wrist}
    grew = True
    while grew:
        more = {i for i, up in parent.items() if up in links} - links
        links |= more
        grew = bool(more)
    return links


def endpoint_state(world: Any, arm: str, hand: Iterable[int]) -> Endpoint:
    """The endpoint state of `arm` now (`hand`: :func:`hand_links`)."""
    robot, client = world.robot, world.client
    link = robot.link_index[GRIPPER_FRAME[arm]]
    state = p.getLinkState(robot.body, link, computeLinkVelocity=1, computeForwardKinematics=True,
                           physicsClientId=client)
    centre, frame, frame_orn = np.asarray(state[0]), np.asarray(state[4]), state[5]
    angular = np.asarray(state[7])
    linear = np.asarray(state[6]) + np.cross(angular, frame - centre)      # of the frame's origin
    force, torque = _wrench(world, arm, set(hand), frame)
    base_pos, base_orn = world.base_pose()
    inv_pos, inv_orn = p.invertTransform(base_pos, base_orn)
    position, orientation = p.multiplyTransforms(inv_pos, inv_orn, frame.tolist(), frame_orn)
    rotation = np.asarray(p.getMatrixFromQuaternion(inv_orn)).reshape(3, 3)
    return Endpoint(tuple(position), tuple(orientation), _vector(rotation @ linear), _vector(rotation @ angular),
                    _vector(rotation @ force), _vector(rotation @ torque))


def _wrench(world: Any, arm: str, hand: Set[int], origin: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """World-frame force and torque (about `origin`) on the hand from everything else."""
    robot, client = world.robot, world.client
    force, torque = np.zeros(3), np.zeros(3)
    held = world.grasps[arm].held
    held_body = world.objects[held] if held else -1
    for contact in p.getContactPoints(robot.body, physicsClientId=client):
        if contact[3] in hand and contact[2] not in (robot.body, held_body):
            f = _contact_force(contact)
            force += f
            torque += np.cross(np.asarray(contact[6]) - origin, f)
    if held:
        mass = p.getDynamicsInfo(held_body, -1, physicsClientId=client)[0]
        centre, _ = world.object_pose(held)
        weight = np.array([0.0, 0.0, mass * world.scene.physics.gravity])
        force += weight
        torque += np.cross(np.asarray(centre) - origin, weight)
        for contact in p.getContactPoints(held_body, physicsClientId=client):
            if contact[2] != robot.body:               # the fingers' own squeeze is internal to the hold
                f = _contact_force(contact)
                force += f
                torque += np.cross(np.asarray(contact[5]) - origin, f)
    return force, torque


def _contact_force(contact: Sequence[Any]) -> np.ndarray:
    """The force on body A of a pybullet contact point (normal and both frictions)."""
    return (contact[9] * np.asarray(contact[7]) + contact[10] * np.asarray(contact[11])
            + contact[12] * np.asarray(contact[13]))


def _vector(values: Iterable[float]) -> Vector:
    x, y, z = (float(v) for v in values)
    return x, y, z
