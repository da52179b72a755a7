"""Hand detection on synthetic RGB-D frames: skin blobs, clutter, a red arm out of the workspace, bad frames."""

from dataclasses import replace

import cv2
import numpy as np
import pytest

from conftest import config_path
from hrc_tree.geometry import look_at
from hrc_tree.hand import (CameraModel, FrameError, HandDetectorConfig, check_depth_encoding, detect_hand,
                           load_hand_config)
from hrc_tree.tree import TreeError

SKIN = (120, 160, 220)    # BGR; HSV (9, 116, 220): inside the default skin range
RED = (0, 0, 200)         # BGR of Baxter's arm; HSV (0, 255, 200): inside the skin range too
HAND = (0.30, 0.10, 0.08)
ARM = (-0.50, -0.20, 0.35)   # on the robot's side of the table: outside the person's workspace
PAPER = HandDetectorConfig(ycrcb_low=None, ycrcb_high=None, hand_length=0.0)   # HSV alone, the centroid


@pytest.fixture(scope="module")
def camera():
    """A 320×240 camera 1.1 m up, 0.9 m behind the table's centre (the robot's side), looking at it."""
    return CameraModel.from_camera_info([262.5, 0, 159.5, 0, 262.5, 119.5, 0, 0, 1], 320, 240,
                                        look_at((-0.9, 0.0, 1.1), (0.35, 0.0, 0.0)))


def scene(camera, seed=0):
    """A cluttered, skin-free table scene: (bgr, 32FC1 depth of the table top and the floor)."""
    rng = np.random.default_rng(seed)
    c = camera.table_coefficients()
    origin = camera.camera_to_table[:3, 3]
    down = np.minimum(c[2], -1e-6)
    to_table = -origin[2] / down
    on_table = (np.abs(origin[0] + to_table * c[0]) < 0.8) & (np.abs(origin[1] + to_table * c[1]) < 0.8)
    depth = np.where(on_table, to_table, -(origin[2] + 0.75) / down).astype(np.float32)
    bgr = np.full((camera.height, camera.width, 3), (150, 140, 130), dtype=np.uint8)
    for _ in range(20):
        x, y = int(rng.integers(camera.width)), int(rng.integers(camera.height))
        colour = [(200, 100, 50), (60, 160, 60), (128, 128, 128), (240, 240, 240), (30, 30, 30)][int(rng.integers(5))]
        cv2.rectangle(bgr, (x, y), (x + int(rng.integers(5, 60)), y + int(rng.integers(5, 45))), colour, -1)
    cv2.add(bgr, rng.integers(0, 12, bgr.shape, dtype=np.uint8), dst=bgr)
    return bgr, depth


def put_disc(camera, bgr, depth, point, radius, colour):
    """A disc of `colour` where table point `point` projects, at that point's depth; its pixel centre."""
    u, v = camera.project(np.array(point))
    disc = np.zeros(depth.shape, dtype=np.uint8)
    cv2.circle(disc, (int(round(float(u))), int(round(float(v)))), radius, 255, -1)
    bgr[disc > 0] = colour
    depth[disc > 0] = camera.to_camera(np.array(point))[2]
    return float(u), float(v)


def test_the_camera_model_projects_and_back_projects_consistently(camera):
    assert (camera.fx, camera.fy, camera.cx, camera.cy) == (262.5, 262.5, 159.5, 119.5)
    u, v = camera.project(np.array(HAND))
    z = camera.to_camera(np.array(HAND))[2]
    assert camera.back_project(float(u), float(v), float(z)) == pytest.approx(HAND, abs=1e-9)
    centre = camera.back_project(159.5, 119.5, 1.0)          # the optical axis, 1 m out
    assert np.linalg.norm(np.subtract(centre, (-0.9, 0.0, 1.1))) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="K must have 9"):
        CameraModel.from_camera_info([1, 2, 3], 320, 240)


def test_a_skin_blob_on_a_cluttered_table_is_found_in_the_table_frame(camera):
    bgr, depth = scene(camera)
    u, v = put_disc(camera, bgr, depth, HAND, 14, SKIN)
    found = detect_hand(bgr, depth, camera)
    assert found is not None
    assert np.linalg.norm(np.subtract(found.position_table, HAND)) < 0.005
    assert found.pixel == pytest.approx((u, v), abs=1.0)
    assert found.area == pytest.approx(np.pi * 14 ** 2, rel=0.15)
    assert found.contour.ndim == 3 and found.contour.shape[1:] == (1, 2)


def test_millimetre_and_metre_depth_give_the_same_hand(camera):
    bgr, depth = scene(camera)
    put_disc(camera, bgr, depth, HAND, 14, SKIN)
    metres = detect_hand(bgr, depth, camera).position_table
    millimetres = detect_hand(bgr, np.round(depth * 1000).astype(np.uint16), camera).position_table
    assert millimetres == pytest.approx(metres, abs=0.002)
    centimetres = detect_hand(bgr, np.round(depth * 100).astype(np.uint16), camera,
                              HandDetectorConfig(depth_unit=0.01)).position_table
    assert centimetres == pytest.approx(metres, abs=0.02)


def test_of_two_skin_blobs_the_larger_wins(camera):
    bgr, depth = scene(camera)
    put_disc(camera, bgr, depth, (0.40, -0.25, 0.10), 9, SKIN)
    put_disc(camera, bgr, depth, HAND, 15, SKIN)
    found = detect_hand(bgr, depth, camera, PAPER)
    assert np.linalg.norm(np.subtract(found.position_table, HAND)) < 0.005


def test_a_red_arm_outside_the_workspace_is_not_the_hand(camera):
    bgr, depth = scene(camera)
    put_disc(camera, bgr, depth, ARM, 30, RED)
    hsv = cv2.cvtColor(np.uint8([[RED]]), cv2.COLOR_BGR2HSV)
    assert cv2.inRange(hsv, (0, 48, 80), (20, 255, 255))[0, 0] == 255      # skin by colour alone
    assert detect_hand(bgr, depth, camera, PAPER) is None
    put_disc(camera, bgr, depth, HAND, 12, SKIN)                          # smaller than the arm
    found = detect_hand(bgr, depth, camera, PAPER)
    assert np.linalg.norm(np.subtract(found.position_table, HAND)) < 0.005
    wide = replace(PAPER, workspace_min=(-1.0, -1.0, 0.015))
    assert np.linalg.norm(np.subtract(detect_hand(bgr, depth, camera, wide).position_table, ARM)) < 0.01
    # the shipped YCrCb range rejects the red arm by colour, even inside the workspace
    wide_ycrcb = replace(HandDetectorConfig(), workspace_min=(-1.0, -1.0, 0.015), hand_length=0.0)
    assert np.linalg.norm(np.subtract(detect_hand(bgr, depth, camera, wide_ycrcb).position_table, HAND)) < 0.005


def test_the_hand_is_the_far_end_of_a_hand_and_forearm_blob(camera):
    bgr, depth = scene(camera)
    for k in range(13):                                  # a forearm from the hand towards the person (+x)
        point = np.add(HAND, (0.025 * k, 0.0, 0.004 * k))
        put_disc(camera, bgr, depth, tuple(point), 9, SKIN)
    centroid = detect_hand(bgr, depth, camera, PAPER).position_table
    assert np.linalg.norm(np.subtract(centroid, HAND)) > 0.10           # up the forearm
    far_end = detect_hand(bgr, depth, camera).position_table
    assert np.linalg.norm(np.subtract(far_end, HAND)) < 0.05
    assert far_end[0] < centroid[0] - 0.08


def test_no_skin_no_hand(camera):
    bgr, depth = scene(camera)
    assert detect_hand(bgr, depth, camera) is None


def test_blobs_below_the_minimum_area_are_ignored(camera):
    bgr, depth = scene(camera)
    put_disc(camera, bgr, depth, HAND, 6, SKIN)                 # about 113 px
    scale = camera.width * camera.height / (640.0 * 480.0)     # min_area is in px of a 640×480 frame
    assert detect_hand(bgr, depth, camera, HandDetectorConfig(min_area=130 / scale)) is None
    assert detect_hand(bgr, depth, camera, HandDetectorConfig(min_area=90 / scale)) is not None


def test_the_depth_is_the_median_of_the_hand_and_survives_holes(camera):
    bgr, depth = scene(camera)
    u, v = put_disc(camera, bgr, depth, HAND, 14, SKIN)
    true_depth = float(depth[int(round(v)), int(round(u))])
    patches = np.zeros(depth.shape, dtype=np.uint8)
    for du, dv in ((0, 0), (6, 3), (-5, 6), (3, -7)):          # holes, one right on the centroid
        cv2.circle(patches, (int(round(u)) + du, int(round(v)) + dv), 3, 255, -1)
    depth[patches > 0] = np.nan
    patches[:] = 0
    for du, dv in ((-3, -3), (4, 0)):                          # and outliers 5 cm nearer
        cv2.circle(patches, (int(round(u)) + du, int(round(v)) + dv), 2, 255, -1)
    depth[patches > 0] -= 0.05
    found = detect_hand(bgr, depth, camera, PAPER)
    assert found.depth == pytest.approx(true_depth, abs=1e-6)
    assert np.linalg.norm(np.subtract(found.position_table, HAND)) < 0.005


def test_a_ycrcb_range_is_anded_with_the_hsv_one(camera):
    bgr, depth = scene(camera)
    put_disc(camera, bgr, depth, HAND, 14, SKIN)
    ycrcb = cv2.cvtColor(np.uint8([[SKIN]]), cv2.COLOR_BGR2YCrCb)[0, 0]
    accepting = HandDetectorConfig(ycrcb_low=(0, int(ycrcb[1]) - 5, 0), ycrcb_high=(255, 255, 255))
    rejecting = HandDetectorConfig(ycrcb_low=(0, int(ycrcb[1]) + 5, 0), ycrcb_high=(255, 255, 255))
    assert detect_hand(bgr, depth, camera, accepting) is not None
    assert detect_hand(bgr, depth, camera, rejecting) is None


def test_pixels_without_depth_are_not_skin_even_if_the_camera_is_in_the_box(camera):
    bgr, depth = scene(camera)
    put_disc(camera, bgr, depth, HAND, 14, SKIN)
    u, v = camera.project(np.array(HAND))
    cv2.circle(depth, (int(round(float(u))), int(round(float(v)))), 16, 0.0, -1)   # no depth on the hand
    everywhere = HandDetectorConfig(workspace_min=(-5.0, -5.0, -5.0), workspace_max=(5.0, 5.0, 5.0))
    assert detect_hand(bgr, depth, camera, everywhere) is None


def test_skin_outside_the_workspace_box_is_not_a_hand(camera):
    bgr, depth = scene(camera)
    put_disc(camera, bgr, depth, (0.30, 0.10, 0.70), 14, SKIN)     # above the box's top (0.5 m)
    assert detect_hand(bgr, depth, camera) is None


@pytest.mark.parametrize("make, message", [
    (lambda bgr, depth: (bgr.astype(np.float32), depth), "H×W×3 uint8"),
    (lambda bgr, depth: (bgr[:, :, 0], depth), "H×W×3 uint8"),
    (lambda bgr, depth: (bgr, depth.astype(np.uint8)), "uint16 \\(16UC1\\) or float32"),
    (lambda bgr, depth: (bgr, depth[:, :, None]), "uint16 \\(16UC1\\) or float32"),
    (lambda bgr, depth: (bgr[:100], depth), "the colour image is 320×100 but the depth image is 320×240"),
    (lambda bgr, depth: (bgr[:, :160], depth[:, :160]), "the camera model is 320×240"),
    (lambda bgr, depth: (bgr[:0], depth[:0]), "empty image"),
    (lambda bgr, depth: (bgr, np.zeros(depth.shape, np.uint16)), "no valid pixel"),
    (lambda bgr, depth: (bgr, np.full(depth.shape, np.nan, np.float32)), "no valid pixel"),
    (lambda bgr, depth: ("an image", depth), "got a str"),
])
def test_bad_frames_raise_frame_errors(camera, make, message):
    bgr, depth = scene(camera)
    put_disc(camera, bgr, depth, HAND, 14, SKIN)
    bgr, depth = make(bgr, depth)
    with pytest.raises(FrameError, match=message):
        detect_hand(bgr, depth, camera)


def test_a_frame_error_is_a_value_error():
    assert issubclass(FrameError, ValueError)


def test_depth_encodings_are_checked():
    check_depth_encoding("16UC1", np.zeros((2, 2), np.uint16))
    check_depth_encoding("32FC1", np.zeros((2, 2), np.float32))
    with pytest.raises(FrameError, match="must be uint16"):
        check_depth_encoding("16UC1", np.zeros((2, 2), np.float32))
    with pytest.raises(FrameError, match="not supported"):
        check_depth_encoding("rgb8", np.zeros((2, 2), np.uint8))


def test_the_shipped_config_holds_the_papers_skin_range():
    config = load_hand_config(config_path("intention.yaml"))
    assert config.hsv_low == (0, 48, 80) and config.hsv_high == (20, 255, 255)
    assert config.ycrcb_low == (0, 133, 77) and config.ycrcb_high == (255, 173, 127)
    assert config.min_area == 300 and config.depth_window == 9 and config.hand_length == 0.10
    assert config.workspace_min == (-0.30, -0.60, 0.015) and config.depth_unit == 0.001


@pytest.mark.parametrize("body, where", [
    ("hand: {hsv_low: [0, 48, 300]}\n", "hand/hsv_low: expected a whole number in [0, 255]"),
    ("hand: {open_kernel: 2.5}\n", "hand/open_kernel: expected a whole number"),
    ("hand: {size: 3}\n", "hand/size: unknown key"),
    ("hand: {ycrcb_low: [0, 133, 77], ycrcb_high: null}\n", "hand: give both ycrcb_low and ycrcb_high"),
    ("hand: {person_side: [0, 0, 0]}\n", "hand: person_side"),
    ("hand: {workspace_min: [0, 0, 1], workspace_max: [1, 1, 0]}\n", "hand: workspace"),
])
def test_hand_config_mistakes_name_the_file_and_the_key(tmp_path, body, where):
    path = tmp_path / "bad.yaml"
    path.write_text(body)
    with pytest.raises(TreeError) as err:
        load_hand_config(str(path))
    assert str(err.value).startswith(str(path)) and where in str(err.value)
