"""The robot's grasp in the simulated world (no ROS): one gripper's fingers driven with a force
and a speed, and the rigid hold.

While the fingers close, every object that a finger touches is noted; once both fingers have
touched the same object, a fixed constraint between the gripper frame and the object, at their
relative pose of that moment, makes the hold rigid (the fingers alone would let it slip in
PyBullet). Driving the fingers wider than they are lets go. The electric gripper of Baxter's API
(hrc_tree.sim.gripper) grasps through this class; `update()` runs after every physics step
(World.step does it).

    grasp = world.grasps["left"]
    grasp.drive(0.0, force=8.0)     # close with 8 N per finger
    ...                             # world.step() until grasp.held or the fingers stop
    grasp.drive(1.0)                # open: the hold ends at once
"""

from typing import Any, Dict, Optional, Set

import pybullet as p

from hrc_tree.sim.baxter import GRIPPER_FRAME, GRIPPER_JOINTS

HOLD_FORCE = 200.0      # N the fixed constraint may apply (the held objects weigh well under 1 kg)
WIDER = 0.02            # share of the full opening: a drive this much wider than now lets go


class Grasp:
    """The fingers and the hold of one arm's gripper in `world` (a hrc_tree.sim.world.World)."""

    def __init__(self, world: Any, arm: str) -> None:
        self.world = world
        self.arm = arm
        robot = world.robot
        prefix = arm[0] + "_gripper_"
        # finger link -> 'l' or 'r' (the finger links are the children of the finger joints)
        self.fingers: Dict[int, str] = {robot.joint_index[joint]: joint[len(prefix)]
                                        for joint in GRIPPER_JOINTS[arm]}
        self.closing = False
        self.touched: Dict[str, Set[str]] = {}     # object -> fingers that touched it while closing
        self.held = ""                             # the object held rigidly ('' when none)
        self._constraint = -1

    @property
    def opening(self) -> float:
        """How far the gripper is open: 0 closed .. 1 open."""
        return self.world.robot.gripper_opening(self.arm)

    @property
    def force(self) -> float:
        """N: the mean of the fingers' motor forces in the last step."""
        return self.world.robot.gripper_force(self.arm)

    def drive(self, opening: float, force: Optional[float] = None, speed: Optional[float] = None) -> None:
        """Drive both fingers towards `opening` (0 closed .. 1 open) with at most `force` N each and
        `speed` (share of the full opening per second); None: the fingers' own limits. A target
        narrower than the fingers are starts a close (the touches are counted afresh); one wider
        lets go of a held object."""
        opening = min(max(float(opening), 0.0), 1.0)
        now = self.opening
        if opening > now + WIDER:
            self.release()
        elif opening < now - WIDER and not self.closing:
            self.closing, self.touched = True, {}
        self.world.robot.set_gripper(self.arm, opening, force=force, speed=speed)

    def release(self) -> None:
        """End the hold (nothing held: nothing happens) and stop counting touches."""
        self.closing, self.touched = False, {}
        if self._constraint >= 0:
            p.removeConstraint(self._constraint, physicsClientId=self.world.client)
        self._constraint, self.held = -1, ""

    def update(self) -> None:
        """After a physics step: while closing, note the fingers' touches; make the hold rigid once
        both fingers have touched one object."""
        if not self.closing or self.held:
            return
        robot, client = self.world.robot, self.world.client
        bodies = {body: name for name, body in self.world.objects.items()}
        for link, side in self.fingers.items():
            for contact in p.getContactPoints(robot.body, linkIndexA=link, physicsClientId=client):
                name = bodies.get(contact[2])
                if name is not None:
                    self.touched.setdefault(name, set()).add(side)
        for name, sides in self.touched.items():
            if sides == {"l", "r"}:
                self._attach(name)
                return

    def _attach(self, name: str) -> None:
        robot, client = self.world.robot, self.world.client
        g_pos, g_orn = robot.link_pose(GRIPPER_FRAME[self.arm])
        o_pos, o_orn = self.world.object_pose(name)
        inv_pos, inv_orn = p.invertTransform(g_pos, g_orn)
        rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, o_pos, o_orn)
        self._constraint = p.createConstraint(robot.body, robot.link_index[GRIPPER_FRAME[self.arm]],
                                              self.world.objects[name], -1, p.JOINT_FIXED, (0, 0, 0), rel_pos,
                                              (0, 0, 0), rel_orn, physicsClientId=client)
        p.changeConstraint(self._constraint, maxForce=HOLD_FORCE, physicsClientId=client)
        self.held = name
