"""The simulator's scene file (config/scene.yaml): table, robot placement, camera, the person's hand
and the objects, as dataclasses of defaults; every mistake is a TreeError naming file and key."""

import math
from dataclasses import dataclass, field, replace
from typing import Any, Dict, Tuple

from hrc_tree import settings
from hrc_tree.files import config_file, read_yaml
from hrc_tree.tree import Point, TreeError

Colour = Tuple[float, float, float, float]

SHAPE_SIZES = {            # shape -> what its `size` lists
    "cylinder": ("radius", "height"),
    "sphere": ("radius",),
    "box": ("x", "y", "z"),
    "teapot": ("body radius", "body height", "knob radius", "knob height"),
}


@dataclass
class PhysicsSpec:
    """Physics stepping and the sim clock."""

    rate: float = 240.0
    gravity: float = -9.81
    solver_iterations: int = 10
    real_time_factor: float = 1.0
    clock_rate: float = 100.0


@dataclass
class TableSpec:
    """The table; its top's centre is the origin of the table frame."""

    size: Tuple[float, float] = (0.60, 1.20)
    height: float = 0.75
    colour: Colour = (0.78, 0.78, 0.75, 1.0)


@dataclass
class RobotSpec:
    """Where Baxter stands, where its arms rest, its grippers' force."""

    base: Point = (-0.50, 0.0, 0.10)
    yaw: float = 0.0
    urdf: str = ""
    rest: Point = (-0.25, 0.40, 0.25)
    grasp_force: float = 20.0


@dataclass
class CameraSpec:
    """A Kinect-v1-like RGB-D camera (pinhole, depth registered to colour)."""

    eye: Point = (0.05, 0.95, 1.35)
    target: Point = (0.28, -0.05, 0.05)
    width: int = 320
    height: int = 240
    rate: float = 15.0
    fov: float = 45.6
    near: float = 0.5
    far: float = 4.0
    frame: str = "camera_rgb_optical_frame"

    @property
    def focal(self) -> float:
        """Focal length in pixels (square pixels)."""
        return 0.5 * self.height / math.tan(math.radians(self.fov) / 2.0)


@dataclass
class HumanSpec:
    """The person's hand and forearm (skin-coloured bodies)."""

    home: Point = (0.55, 0.0, 0.15)
    elbow: Point = (0.85, 0.10, 0.10)
    hand_size: Point = (0.10, 0.085, 0.03)
    forearm_radius: float = 0.035
    forearm_length: float = 0.26
    colour: Colour = (0.86, 0.63, 0.47, 1.0)


@dataclass
class ObjectSpec:
    """One object: a simple shape resting on the table at `start`, to be placed at `goal`."""

    shape: str = "cylinder"
    size: Tuple[float, ...] = (0.026, 0.10)
    colour: Colour = (0.8, 0.8, 0.8, 1.0)
    mass: float = 0.2
    start: Point = (0.0, 0.0, 0.0)
    goal: Point = (0.0, 0.0, 0.0)

    @property
    def height(self) -> float:
        """Total height of the shape."""
        s = self.size
        if self.shape == "sphere":
            return 2 * s[0]
        return s[1] + s[3] if self.shape == "teapot" else s[-1]

    @property
    def grasp_height(self) -> float:
        """Height above the object's bottom where the fingers close (the knob of a teapot)."""
        if self.shape == "teapot":
            return self.size[1] + 0.5 * self.size[3]
        return 0.5 * self.height if self.shape == "sphere" else max(0.5 * self.height, self.height - 0.03)


@dataclass
class SceneSpec:
    """The whole scene."""

    physics: PhysicsSpec = field(default_factory=PhysicsSpec)
    table: TableSpec = field(default_factory=TableSpec)
    robot: RobotSpec = field(default_factory=RobotSpec)
    camera: CameraSpec = field(default_factory=CameraSpec)
    human: HumanSpec = field(default_factory=HumanSpec)
    objects: Dict[str, ObjectSpec] = field(default_factory=dict)


def default_scene_path() -> str:
    """config/scene.yaml of the checkout or the installed package."""
    return config_file("scene.yaml")


def load_scene(path: str = "") -> SceneSpec:
    """Read a scene file (default config/scene.yaml)."""
    path = path or default_scene_path()
    return scene_from_data(read_yaml(path), path)


def scene_from_data(data: Any, source: str) -> SceneSpec:
    """A SceneSpec from a parsed scene mapping."""
    if not isinstance(data, dict):
        raise TreeError(source, "", "expected a mapping, got %s" % type(data).__name__)
    unknown = sorted(set(data) - set(SceneSpec.__dataclass_fields__))
    if unknown:
        raise TreeError(source, unknown[0], "unknown key (expected one of %s)"
                        % ", ".join(SceneSpec.__dataclass_fields__))
    scene = SceneSpec()
    sections = {k: settings.fill(getattr(scene, k), data[k], source, k)
                for k in ("physics", "table", "robot", "camera", "human") if data.get(k) is not None}
    scene = replace(scene, **sections)
    if scene.physics.rate <= 0 or scene.camera.rate <= 0 or scene.physics.clock_rate <= 0:
        raise TreeError(source, "physics/rate", "rates must be > 0")
    if (scene.camera.width, scene.camera.height) not in ((640, 480), (320, 240)):
        raise TreeError(source, "camera/width", "a Kinect v1 gives 640×480 or 320×240, got %d×%d"
                        % (scene.camera.width, scene.camera.height))
    objects = data.get("objects") or {}
    if not isinstance(objects, dict) or not objects:
        raise TreeError(source, "objects", "expected a mapping of object names to objects")
    scene.objects = {str(name): _object(spec, source, "objects/%s" % name) for name, spec in objects.items()}
    return scene


def _object(data: Any, source: str, path: str) -> ObjectSpec:
    if not isinstance(data, dict):
        raise TreeError(source, path, "expected a mapping, got %s" % type(data).__name__)
    shape = data.get("shape", "cylinder")
    if shape not in SHAPE_SIZES:
        raise TreeError(source, path + "/shape", "expected one of %s, got %r" % (", ".join(SHAPE_SIZES), shape))
    size = data.get("size")
    names = SHAPE_SIZES[shape]
    if not isinstance(size, (list, tuple)) or len(size) != len(names):
        raise TreeError(source, path + "/size", "a %s needs [%s], got %r" % (shape, ", ".join(names), size))
    rest = {k: v for k, v in data.items() if k not in ("shape", "size")}
    spec = settings.fill(ObjectSpec(), rest, source, path)
    sizes = tuple(settings.number(v, source, path + "/size", positive=True) for v in size)
    if spec.mass <= 0:
        raise TreeError(source, path + "/mass", "expected a mass > 0")
    return replace(spec, shape=shape, size=sizes)
