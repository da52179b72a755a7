"""The pick_place node's pick-and-place carried out in-process on the simulated world (no ROS):
the same plans and jobs (hrc_tree.pick_place), solved by the IK service's own solver
(hrc_tree.sim.ik_solver, seed mode auto) and driven straight into the motors and the electric
grippers (hrc_tree.sim.gripper). For the
simulator's tests and benches, where a whole ROS graph would only add noise.

    arm = DirectArm(world)
    why = arm.start("cup")                   # '' or why the goal is refused
    while arm.job is not None:
        arm.update(world.dt)                 # before every physics step
        world.step()
    arm.outcome                              # '' placed, "cancelled", or why it failed
"""

import json
from typing import Dict, List, Optional, Sequence

import numpy as np
import pybullet as p

from hrc_tree import pick_place
from hrc_tree.pick_place import ARMS, GRIP, ArmReading, GripperReading, Job, Planner
from hrc_tree.sim.baxter import GRIPPER_FRAME
from hrc_tree.sim.gripper import HARDWARE_ID, ElectricGripper
from hrc_tree.sim.ik_solver import IkSolver, SeedMode

SENDER = "direct_arm"


class DirectArm:
    """Both arms of the simulated Baxter, one goal at a time, stepped with the physics."""

    def __init__(self, world, config: Optional[pick_place.Config] = None) -> None:
        self.world = world
        self.config = config or pick_place.load_config()
        self.base = world.base_pose()
        self._base_inverse = p.invertTransform(*self.base)
        self.solver = IkSolver(world.urdf)
        self.planner = Planner(self.config, self._ik)
        self.grippers = {arm: ElectricGripper(arm, world.grasps[arm], world.scene.robot.grasp_force) for arm in ARMS}
        self.sent: Dict[str, tuple] = {}
        self.sequence = 0
        for arm in ARMS:
            self.grippers[arm].calibrated = True
        self.job: Optional[Job] = None
        self.place = np.zeros(3)
        self.outcome: Optional[str] = None
        self.time = 0.0

    # ------------------------------------------------------------- requests

    def start(self, name: str, arm: str = "", place: Optional[Sequence[float]] = None) -> str:
        """Begin a goal (its plan is solved at once); '' when accepted, else why it is refused."""
        if self.job is not None:
            return "busy with %s: cancel it first" % self.job.name
        objects = self.world.scene.objects
        here = self.world.object_resting_position(name) if name in objects else np.zeros(3)
        if self.world.held_by_person is not None and self.world.held_by_person[0] == name:
            here = here + (0.0, 0.0, 1.0)                 # lifted: someone holds it
        goal = np.asarray(place if place is not None else (objects[name].goal if name in objects else here), dtype=float)
        why = pick_place.refusal(self.config.checks, name, list(objects), arm, here, goal)
        if why:
            return why
        pick = self._to_base(here)
        self.place, self.outcome = goal, None
        self.job = Job(self.config, name, pick_place.arms_for(arm, pick), pick, self._to_base(goal), self.readings())
        self._solve()
        return "" if self.job is not None else self.outcome or ""

    def cancel(self) -> None:
        """Preempt the goal: retreat, or put the object back down first if it is held."""
        if self.job is not None:
            self.job.cancel(self.readings())
            self._solve()

    def hold(self, on: bool) -> None:
        """Freeze the arm (True) or go on (False)."""
        if self.job is not None:
            self.job.hold(on, self.readings())

    # ------------------------------------------------------------- stepping

    def update(self, dt: float) -> None:
        """Advance the goal by dt (call before each physics step)."""
        self.time += dt
        for gripper in self.grippers.values():
            gripper.update(dt)
        job = self.job
        if job is None:
            return
        step = job.tick(self.time, self.readings())
        self._solve()
        if step.target is not None:
            self.world.robot.set_arm_targets(job.arm, step.target)
        if step.gripper:
            self._gripper(job.arm, step.gripper)
        if job.outcome is not None:
            self.job = None
            self.outcome = job.outcome or self._placement(job)

    @property
    def arm(self) -> str:
        """The arm of the goal being carried out ('' when none)."""
        return self.job.arm if self.job is not None else ""

    @property
    def phase(self) -> str:
        """The running phase ('idle' when no goal runs)."""
        return self.job.phase if self.job is not None else "idle"

    def readings(self) -> Dict[str, ArmReading]:
        """Each arm as Baxter's topics would tell it: joints, the gripper frame in base, the gripper."""
        out = {}
        for arm in ARMS:
            position, orientation = self.world.robot.link_pose(GRIPPER_FRAME[arm])
            at, turned = p.multiplyTransforms(*self._base_inverse, position, orientation)
            state = self.grippers[arm].state()
            sent = self.sent.get(arm)
            acknowledged = sent is not None and (state.command_sender, state.command_sequence) == (SENDER, sent[1])
            out[arm] = ArmReading(self.world.robot.arm_positions(arm), tuple(at), tuple(turned),
                                  GripperReading(acknowledged, bool(state.gripping), bool(state.missed),
                                                 bool(state.moving), float(state.position)))
        return out

    # ------------------------------------------------------------- helpers

    def _solve(self) -> None:
        """Solve the job's plan request at once (in-process IK: blocking is fine here)."""
        if self.job is None:
            return
        request = self.job.take_request()
        if request is not None:
            self.job.planned(request.id, self.planner.solve(request))
            if self.job.outcome is not None:
                self.outcome, self.job = self.job.outcome, None

    def _gripper(self, arm: str, what: str) -> None:
        args = json.dumps({"position": 0.0 if what == GRIP else 100.0})
        if self.sent.get(arm, ("", 0))[0] == args:
            return
        self.sequence += 1
        self.sent[arm] = (args, self.sequence)
        self.grippers[arm].command(HARDWARE_ID, "go", args, SENDER, self.sequence, robot_enabled=True)

    def _ik(self, arm: str, position: Sequence[float], orientation: Sequence[float],
            seed: Optional[Sequence[float]]) -> Optional[List[float]]:
        """IK of a base-frame pose as the IK service solves it (seed mode auto)."""
        names = pick_place.joint_names(arm)
        user = dict(zip(names, seed)) if seed is not None else None
        current = dict(zip(names, self.world.robot.arm_positions(arm)))
        answer, _ = self.solver.solve(arm, position, orientation, SeedMode.AUTO, user, current)
        return answer.joints if answer.valid else None

    def close(self) -> None:
        """Disconnect the solver's private client (the world is the caller's)."""
        self.solver.close()

    def _to_base(self, point: Sequence[float]) -> np.ndarray:
        return np.asarray(p.multiplyTransforms(*self._base_inverse, point, (0.0, 0.0, 0.0, 1.0))[0])

    def _placement(self, job: Job) -> str:
        position, orientation = self.world.object_pose(job.name)
        return pick_place.placement(self.config, job.name, self.world.object_resting_position(job.name),
                                    orientation, self.place)
