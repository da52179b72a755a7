"""The PyBullet world of the tea-table deployment: table, objects, Baxter, the person's hand and
forearm, and a Kinect-v1-like RGB-D camera. No ROS: hrc_tree.ros.baxter_sim publishes it.

The table frame is the world frame (origin at the centre of the table top, z up). The person's
hand and forearm are kinematic bodies without collisions (the person is scripted, not simulated);
an object the person holds follows the hand rigidly and drops onto the table when released.
"""

import math
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
import pybullet as p

from hrc_tree.geometry import look_at
from hrc_tree.sim.baxter import ARMS, Baxter, Kinematics, find_urdf
from hrc_tree.sim.grasp import Grasp
from hrc_tree.sim.scene import ObjectSpec, SceneSpec

Pose = Tuple[Tuple[float, float, float], Tuple[float, float, float, float]]


class World:
    """One PyBullet client holding the scene; `step()` advances it by 1 / physics rate."""

    def __init__(self, scene: SceneSpec, gui: bool = False, urdf: str = "") -> None:
        self.scene = scene
        self.client = p.connect(p.GUI if gui else p.DIRECT)
        self.dt = 1.0 / scene.physics.rate
        self.time = 0.0
        p.setGravity(0, 0, scene.physics.gravity, physicsClientId=self.client)
        p.setTimeStep(self.dt, physicsClientId=self.client)
        p.setPhysicsEngineParameter(numSolverIterations=max(1, scene.physics.solver_iterations),
                                    physicsClientId=self.client)
        if gui:
            p.configureDebugVisualizer(p.COV_ENABLE_GUI, 0, physicsClientId=self.client)
        self.table = self._table()
        self.objects: Dict[str, int] = {name: self._object(spec) for name, spec in scene.objects.items()}
        robot = scene.robot
        self.urdf, self.urdf_origin = find_urdf(urdf or robot.urdf)
        base_orientation = p.getQuaternionFromEuler((0.0, 0.0, robot.yaw))
        self.robot = Baxter(self.client, self.urdf, robot.base, base_orientation)
        self.kinematics = Kinematics(self.urdf, robot.base, base_orientation)
        for arm, q in self.robot.rest_pose.items():       # the scene's rest, pointing down
            x, y, z = robot.rest
            target = (x, y if arm == "left" else -y, z)
            rest = self.kinematics.ik(arm, target, p.getQuaternionFromEuler((math.pi, 0.0, 0.0)), seed=q)
            if rest is None:
                raise ValueError("the scene's robot/rest %s is out of the %s arm's reach" % (target, arm))
            self.robot.rest_pose[arm] = rest
            self.robot.reset_arm(arm, rest)
        self.robot.hold_position({})
        self.hand, self.forearm = self._person()
        self.hand_position = np.asarray(scene.human.home, dtype=float)
        self.held_by_person: Optional[Tuple[str, np.ndarray]] = None   # (object, offset from the hand)
        self.grasps: Dict[str, Grasp] = {arm: Grasp(self, arm) for arm in ARMS}
        self.set_hand(self.hand_position)
        cam = scene.camera
        self.camera_to_table = look_at(cam.eye, cam.target)
        self._view = p.computeViewMatrix(cam.eye, cam.target, (0.0, 0.0, 1.0))
        self._projection = p.computeProjectionMatrixFOV(cam.fov, cam.width / cam.height, cam.near, cam.far)

    # ------------------------------------------------------------- building

    def _table(self) -> int:
        t = self.scene.table
        half = (t.size[0] / 2, t.size[1] / 2, 0.02)
        top_c = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self.client)
        top_v = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=t.colour, physicsClientId=self.client)
        leg = (0.025, 0.025, (t.height - 0.04) / 2)
        leg_v = p.createVisualShape(p.GEOM_BOX, halfExtents=leg, rgbaColor=t.colour, physicsClientId=self.client)
        corners = [(sx * (half[0] - 0.05), sy * (half[1] - 0.05), -0.02 - leg[2]) for sx in (-1, 1) for sy in (-1, 1)]
        table = p.createMultiBody(0, top_c, top_v, (0, 0, -0.02), linkMasses=[0] * 4,
                                  linkCollisionShapeIndices=[-1] * 4, linkVisualShapeIndices=[leg_v] * 4,
                                  linkPositions=corners, linkOrientations=[(0, 0, 0, 1)] * 4,
                                  linkInertialFramePositions=[(0, 0, 0)] * 4,
                                  linkInertialFrameOrientations=[(0, 0, 0, 1)] * 4,
                                  linkParentIndices=[0] * 4, linkJointTypes=[p.JOINT_FIXED] * 4,
                                  linkJointAxis=[(0, 0, 1)] * 4, physicsClientId=self.client)
        floor = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=self.client)
        floor_body = p.createMultiBody(0, floor, -1, (0, 0, -t.height), physicsClientId=self.client)
        # invisible: drawing the floor doubled the camera's cost; the Kinect gets no reading there
        p.changeVisualShape(floor_body, -1, rgbaColor=(0, 0, 0, 0), physicsClientId=self.client)
        p.changeDynamics(table, -1, lateralFriction=0.8, physicsClientId=self.client)
        return table

    def _object(self, spec: ObjectSpec) -> int:
        c = self.client
        s = spec.size
        if spec.shape == "cylinder":
            col = p.createCollisionShape(p.GEOM_CYLINDER, radius=s[0], height=s[1], physicsClientId=c)
            vis = p.createVisualShape(p.GEOM_CYLINDER, radius=s[0], length=s[1], rgbaColor=spec.colour,
                                      physicsClientId=c)
        elif spec.shape == "sphere":
            col = p.createCollisionShape(p.GEOM_SPHERE, radius=s[0], physicsClientId=c)
            vis = p.createVisualShape(p.GEOM_SPHERE, radius=s[0], rgbaColor=spec.colour, physicsClientId=c)
        elif spec.shape == "box":
            half = [v / 2 for v in s]
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=spec.colour, physicsClientId=c)
        else:                                    # teapot: a body and a knob on its lid, as one shape
            body_r, body_h, knob_r, knob_h = s
            centre = spec.height / 2
            frames = [(0, 0, body_h / 2 - centre), (0, 0, body_h + knob_h / 2 - centre)]
            col = p.createCollisionShapeArray([p.GEOM_CYLINDER] * 2, radii=[body_r, knob_r],
                                              lengths=[body_h, knob_h], collisionFramePositions=frames,
                                              physicsClientId=c)
            vis = p.createVisualShapeArray([p.GEOM_CYLINDER] * 2, radii=[body_r, knob_r], lengths=[body_h, knob_h],
                                           visualFramePositions=frames, rgbaColors=[spec.colour] * 2,
                                           physicsClientId=c)
        start = (spec.start[0], spec.start[1], spec.start[2] + spec.height / 2)
        body = p.createMultiBody(spec.mass, col, vis, start, physicsClientId=c)
        p.changeDynamics(body, -1, lateralFriction=1.0, spinningFriction=0.002, rollingFriction=0.002,
                         physicsClientId=c)
        return body

    def _person(self) -> Tuple[int, int]:
        h = self.scene.human
        hand_v = p.createVisualShape(p.GEOM_BOX, halfExtents=[v / 2 for v in h.hand_size], rgbaColor=h.colour,
                                     physicsClientId=self.client)
        arm_v = p.createVisualShape(p.GEOM_CAPSULE, radius=h.forearm_radius, length=h.forearm_length,
                                    rgbaColor=h.colour, physicsClientId=self.client)
        hand = p.createMultiBody(0, -1, hand_v, h.home, physicsClientId=self.client)
        forearm = p.createMultiBody(0, -1, arm_v, h.home, physicsClientId=self.client)
        return hand, forearm

    # ------------------------------------------------------------- the person

    def set_hand(self, position: Sequence[float]) -> None:
        """Put the hand's centre at `position`, the forearm behind it towards the elbow."""
        h = self.scene.human
        hand = np.asarray(position, dtype=float)
        back = np.asarray(h.elbow, dtype=float) - hand
        back /= max(float(np.linalg.norm(back)), 1e-9)
        yaw = math.atan2(-back[1], -back[0])                 # the fingers point away from the elbow
        pitch = math.asin(max(-1.0, min(1.0, back[2])))
        p.resetBasePositionAndOrientation(self.hand, hand.tolist(), p.getQuaternionFromEuler((0.0, pitch, yaw)),
                                          physicsClientId=self.client)
        wrist = hand + back * (h.hand_size[0] / 2)
        centre = wrist + back * (h.forearm_length / 2 + h.forearm_radius)
        axis_pitch = math.atan2(math.hypot(back[0], back[1]), back[2])   # the capsule's axis is z
        axis_yaw = math.atan2(back[1], back[0])
        p.resetBasePositionAndOrientation(self.forearm, centre.tolist(),
                                          p.getQuaternionFromEuler((0.0, axis_pitch, axis_yaw)),
                                          physicsClientId=self.client)
        self.hand_position = hand

    def person_grasp(self, name: str) -> str:
        """The person takes `name` (it then follows the hand); '' or why not."""
        if name not in self.objects:
            return "no object %r" % name
        if self.robot_holds(name):
            return "the robot holds %s" % name
        position, _ = self.object_pose(name)
        self.held_by_person = (name, np.asarray(position) - self.hand_position)
        # moved kinematically, it would shove whatever it passes through: no collisions while held
        p.setCollisionFilterGroupMask(self.objects[name], -1, 0, 0, physicsClientId=self.client)
        return ""

    def person_release(self) -> None:
        """The person lets go: the object is set upright on the table under where it is."""
        if self.held_by_person is None:
            return
        name, _ = self.held_by_person
        self.held_by_person = None
        position, _ = self.object_pose(name)
        spec = self.scene.objects[name]
        p.setCollisionFilterGroupMask(self.objects[name], -1, 1, -1, physicsClientId=self.client)   # Bullet's default
        p.resetBasePositionAndOrientation(self.objects[name], (position[0], position[1], spec.height / 2 + 0.002),
                                          (0, 0, 0, 1), physicsClientId=self.client)
        p.resetBaseVelocity(self.objects[name], (0, 0, 0), (0, 0, 0), physicsClientId=self.client)

    # ------------------------------------------------------------- the robot

    def base_pose(self) -> Pose:
        """The robot's `base` frame in the world (table) frame."""
        robot = self.scene.robot
        return tuple(robot.base), tuple(p.getQuaternionFromEuler((0.0, 0.0, robot.yaw)))  # type: ignore[return-value]

    def robot_holds(self, name: str) -> bool:
        """Whether one of the robot's grippers holds `name`."""
        return any(grasp.held == name for grasp in self.grasps.values())

    # ------------------------------------------------------------- the world

    def object_pose(self, name: str) -> Pose:
        """Position of the object's centre and its orientation (quaternion x, y, z, w)."""
        position, orientation = p.getBasePositionAndOrientation(self.objects[name], physicsClientId=self.client)
        return tuple(position), tuple(orientation)   # type: ignore[return-value]

    def object_resting_position(self, name: str) -> np.ndarray:
        """Where the object stands: its centre projected to its bottom (the scene's start/goal points)."""
        position, _ = self.object_pose(name)
        return np.asarray(position) - (0.0, 0.0, self.scene.objects[name].height / 2)

    def upright(self, name: str, tolerance: float = 0.2) -> bool:
        """Whether the object's z axis is within `tolerance` rad of vertical (spheres always are)."""
        if self.scene.objects[name].shape == "sphere":
            return True
        _, q = self.object_pose(name)
        z_axis = np.asarray(p.getMatrixFromQuaternion(q)).reshape(3, 3)[:, 2]
        return math.acos(max(-1.0, min(1.0, float(z_axis[2])))) <= tolerance

    def step(self) -> None:
        """One physics step; a held object follows the person's hand; the grippers' grasps see their
        touches (hrc_tree.sim.grasp)."""
        if self.held_by_person is not None:
            name, offset = self.held_by_person
            p.resetBasePositionAndOrientation(self.objects[name], (self.hand_position + offset).tolist(),
                                              (0, 0, 0, 1), physicsClientId=self.client)
            p.resetBaseVelocity(self.objects[name], (0, 0, 0), (0, 0, 0), physicsClientId=self.client)
        p.stepSimulation(physicsClientId=self.client)
        for grasp in self.grasps.values():
            grasp.update()
        self.time += self.dt

    def render(self) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A camera frame: (bgr8 H×W×3, depth H×W uint16 mm registered to colour, 0 = no reading;
        segmentation H×W int32 of body ids, for tests)."""
        cam = self.scene.camera
        _, _, rgba, depth_buffer, seg = p.getCameraImage(
            cam.width, cam.height, self._view, self._projection, renderer=p.ER_TINY_RENDERER,
            shadow=0, lightDirection=(-0.3, 0.6, 1.0), lightAmbientCoeff=0.6, lightDiffuseCoeff=0.45,
            lightSpecularCoeff=0.05, physicsClientId=self.client)
        rgba = np.asarray(rgba, dtype=np.uint8).reshape(cam.height, cam.width, 4)
        bgr = np.ascontiguousarray(rgba[:, :, 2::-1])
        buffer = np.asarray(depth_buffer, dtype=np.float32).reshape(cam.height, cam.width)
        z = cam.far * cam.near / (cam.far - (cam.far - cam.near) * buffer)     # metres along the optical axis
        depth = np.where((buffer < 1.0) & (z >= cam.near), np.round(z * 1000.0), 0).astype(np.uint16)
        segmentation = np.asarray(seg, dtype=np.int32).reshape(cam.height, cam.width)
        return bgr, depth, segmentation

    def intrinsics(self) -> List[float]:
        """K (row-major 3×3) of the camera, matching :meth:`render`."""
        cam = self.scene.camera
        f = cam.focal
        return [f, 0.0, (cam.width - 1) / 2.0, 0.0, f, (cam.height - 1) / 2.0, 0.0, 0.0, 1.0]

    def close(self) -> None:
        """Disconnect the clients."""
        self.kinematics.close()
        if p.isConnected(self.client):
            p.disconnect(self.client)
