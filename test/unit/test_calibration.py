"""launch/calibration.launch's defaults are config/scene.yaml's: the table -> base and table ->
camera transforms the simulator renders (a real robot passes its own)."""

import math
import os
import xml.etree.ElementTree as ElementTree

import numpy as np

from hrc_tree.geometry import look_at
from hrc_tree.sim.scene import load_scene

from conftest import ROOT, config_path


def defaults():
    root = ElementTree.parse(os.path.join(ROOT, "launch", "calibration.launch")).getroot()
    return {arg.get("name"): arg.get("default") for arg in root.iter("arg")}


def rotation(qx, qy, qz, qw):
    q = np.array([qx, qy, qz, qw]) / np.linalg.norm([qx, qy, qz, qw])
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def test_the_calibration_defaults_are_the_scenes():
    scene = load_scene(config_path("scene.yaml"))
    args = defaults()
    number = lambda name: float(args[name])                      # noqa: E731
    assert [number("base_x"), number("base_y"), number("base_z")] == list(scene.robot.base)
    assert math.isclose(number("base_yaw"), scene.robot.yaw, abs_tol=1e-9)
    camera = look_at(scene.camera.eye, scene.camera.target)
    assert np.allclose([number("camera_" + k) for k in "xyz"], camera[:3, 3], atol=1e-6)
    launched = rotation(*(number("camera_q" + k) for k in "xyzw"))
    assert np.allclose(launched, camera[:3, :3], atol=1e-5)
    assert args["camera_frame"] == scene.camera.frame and args["table_frame"] == "table"


def test_every_argument_is_used_by_the_transforms():
    root = ElementTree.parse(os.path.join(ROOT, "launch", "calibration.launch")).getroot()
    used = " ".join(node.get("args") for node in root.iter("node"))
    assert all("$(arg %s)" % name in used for name in defaults())
