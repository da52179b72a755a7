"""Hand detection in RGB-D frames (paper §3.3, Fig. 2): skin colour -> largest contour -> 3D point.

    detection = detect_hand(bgr, depth, camera, config)   # None when no hand is in view

Pipeline: HSV skin threshold (optionally ANDed with a YCrCb range) → drop pixels whose depth is
invalid (0 or NaN) or whose 3D point lies outside the workspace box in the table frame (Baxter's
red arms are skin-coloured in HSV; they are outside the person's workspace) → morphological opening,
then closing → the largest external contour of at least ``min_area`` px → its centroid (moments) →
the median of the valid depths of the hand's pixels in a ``depth_window`` around the centroid →
back-projected with the intrinsics → the table frame. Depth images are 16UC1 (``depth_unit`` m per
unit, millimetres by default) or 32FC1 (metres). A frame that cannot be used raises
:class:`FrameError` (a ValueError): the caller logs it and skips the frame.

No ROS here: :class:`CameraModel` is a minimal pinhole camera. All the projection math is in
:meth:`CameraModel.rays` (pixel -> normalised ray) and :meth:`CameraModel.project` (its inverse);
a ROS node may build the model from a CameraInfo with :meth:`CameraModel.from_camera_info`, or
subclass it and replace those two methods with image_geometry.PinholeCameraModel's
``projectPixelTo3dRay`` / ``project3dToPixel`` (divide the ray by its z). ``rays`` is evaluated
once per pixel of the image when the model is first used, so it may be slow.
"""

import math
from dataclasses import dataclass
from typing import Any, Dict, Optional, Sequence, Tuple, Union

import cv2
import numpy as np

from hrc_tree import settings
from hrc_tree.intention import CONFIG_SECTIONS
from hrc_tree.settings import FieldParser, in_range, optional, vector

Vec3 = Tuple[float, float, float]
HSV = Tuple[int, int, int]
DEPTH_ENCODINGS = {"16UC1": np.dtype(np.uint16), "32FC1": np.dtype(np.float32)}


class FrameError(ValueError):
    """A colour/depth frame that cannot be used (wrong shape, type or size, or no valid depth)."""


@dataclass(frozen=True)
class HandDetectorConfig:
    """Thresholds of the hand detector (pixels; the workspace in the table frame, metres)."""

    hsv_low: HSV = (0, 48, 80)
    hsv_high: HSV = (20, 255, 255)
    ycrcb_low: Optional[HSV] = (0, 133, 77)    # with ycrcb_high: a YCrCb range ANDed with the HSV one
    ycrcb_high: Optional[HSV] = (255, 173, 127)  # (None, None: the HSV range alone)
    open_kernel: int = 5                       # px: side of the elliptic opening kernel (< 2: none)
    close_kernel: int = 9                      # px: side of the elliptic closing kernel (< 2: none)
    min_area: float = 300.0                    # px at 640×480 (scaled to the frame): the smallest hand
    depth_window: int = 9                      # px: side of the window of the median depth
    workspace_min: Vec3 = (-0.30, -0.60, 0.015)  # m: the person's workspace in the table frame
    workspace_max: Vec3 = (1.00, 0.60, 0.50)
    depth_unit: float = 0.001                  # m per unit of a 16UC1 depth image
    hand_length: float = 0.10                  # m; > 0: the hand is the blob's end this long, farthest
    person_side: Vec3 = (1.0, 0.0, 0.0)        # from the person (towards person_side); 0: the centroid

    def __post_init__(self) -> None:
        if (self.ycrcb_low is None) != (self.ycrcb_high is None):
            raise ValueError("give both ycrcb_low and ycrcb_high, or neither")
        pairs = [("hsv", self.hsv_low, self.hsv_high), ("ycrcb", self.ycrcb_low, self.ycrcb_high),
                 ("workspace", self.workspace_min, self.workspace_max)]
        for name, low, high in pairs:
            if low is not None and high is not None and any(a > b for a, b in zip(low, high)):
                raise ValueError("%s: every low bound must be <= its high bound, got %s and %s"
                                 % (name, list(low), list(high)))
        if not any(self.person_side):
            raise ValueError("person_side must not be (0, 0, 0)")
        if self.min_area <= 0 or self.depth_window < 1 or self.depth_unit <= 0:
            raise ValueError("min_area and depth_unit must be > 0 and depth_window >= 1")


@dataclass(frozen=True)
class HandDetection:
    """A hand: where it is (table frame, m), its centroid (px), area (px), depth (m) and contour."""

    position_table: Vec3
    pixel: Tuple[float, float]
    area: float
    depth: float
    contour: np.ndarray          # N×1×2 int32, as cv2.findContours gives it (for a debug image)


class CameraModel:
    """A pinhole camera (no distortion) and its pose: camera_to_table maps camera-frame points
    (x right, y down, z forward, metres) to the table frame (4×4 homogeneous)."""

    def __init__(self, fx: float, fy: float, cx: float, cy: float, width: int, height: int,
                 camera_to_table: Optional[np.ndarray] = None) -> None:
        if not (fx > 0 and fy > 0 and math.isfinite(fx) and math.isfinite(fy) and math.isfinite(cx)
                and math.isfinite(cy) and width > 0 and height > 0):
            raise ValueError("a camera needs finite fx, fy > 0, cx, cy and a size > 0, got fx=%r fy=%r cx=%r cy=%r "
                             "%r×%r" % (fx, fy, cx, cy, width, height))
        transform = np.eye(4) if camera_to_table is None else np.asarray(camera_to_table, dtype=float)
        if transform.shape != (4, 4) or not np.allclose(transform[3], (0, 0, 0, 1)):
            raise ValueError("camera_to_table must be a 4×4 homogeneous transform")
        self.fx, self.fy, self.cx, self.cy = float(fx), float(fy), float(cx), float(cy)
        self.width, self.height = int(width), int(height)
        self.camera_to_table = transform
        self._coefficients: Optional[np.ndarray] = None

    @classmethod
    def from_camera_info(cls, k: Sequence[float], width: int, height: int,
                         camera_to_table: Optional[np.ndarray] = None) -> "CameraModel":
        """From a sensor_msgs/CameraInfo's K (row-major 3×3: fx 0 cx / 0 fy cy / 0 0 1)."""
        if len(k) != 9:
            raise ValueError("K must have 9 numbers (row-major 3×3), got %d" % len(k))
        return cls(k[0], k[4], k[2], k[5], width, height, camera_to_table)

    def rays(self, u: Union[float, np.ndarray], v: Union[float, np.ndarray]) -> Tuple[np.ndarray, np.ndarray]:
        """Pixel (u, v) -> the camera-frame ray (x/z, y/z). The one place of the back-projection."""
        return (np.asarray(u, dtype=float) - self.cx) / self.fx, (np.asarray(v, dtype=float) - self.cy) / self.fy

    def project(self, points: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """Table-frame points (…×3) -> pixels (u, v): the inverse of :meth:`rays` (to draw objects
        on a debug image, or to make synthetic frames)."""
        cam = self.to_camera(points)
        return self.fx * cam[..., 0] / cam[..., 2] + self.cx, self.fy * cam[..., 1] / cam[..., 2] + self.cy

    def to_camera(self, points: np.ndarray) -> np.ndarray:
        """Table-frame points (…×3) -> camera-frame points."""
        inverse = np.linalg.inv(self.camera_to_table)
        return np.asarray(points, dtype=float) @ inverse[:3, :3].T + inverse[:3, 3]

    def back_project(self, u: float, v: float, depth: float) -> Vec3:
        """Pixel (u, v) at depth z (m, along the optical axis) -> the table-frame point."""
        x, y = self.rays(u, v)
        point = self.camera_to_table[:3, :3] @ np.array([x * depth, y * depth, depth]) + self.camera_to_table[:3, 3]
        return (float(point[0]), float(point[1]), float(point[2]))

    def table_coefficients(self) -> np.ndarray:
        """Per pixel, the table-frame point at depth 1 minus the camera's origin (3×H×W float32):
        the table point of pixel (u, v) at depth z is z·C[:, v, u] + camera_to_table[:3, 3]."""
        if self._coefficients is None:
            u, v = np.meshgrid(np.arange(self.width), np.arange(self.height))
            x, y = self.rays(u, v)
            r = self.camera_to_table[:3, :3]
            self._coefficients = np.stack([r[k, 0] * x + r[k, 1] * y + r[k, 2] for k in range(3)]).astype(np.float32)
        return self._coefficients


def check_depth_encoding(encoding: str, depth: np.ndarray) -> None:
    """FrameError unless `depth` is an array of a supported ROS encoding (16UC1 or 32FC1)."""
    expected = DEPTH_ENCODINGS.get(encoding)
    if expected is None:
        raise FrameError("depth encoding %r is not supported (use %s)" % (encoding, " or ".join(DEPTH_ENCODINGS)))
    if getattr(depth, "dtype", None) != expected:
        raise FrameError("a %s depth image must be %s, got %s"
                         % (encoding, expected, getattr(depth, "dtype", type(depth))))


def depth_metres(depth: np.ndarray, config: HandDetectorConfig) -> np.ndarray:
    """A depth image (16UC1 in depth_unit, or float metres) in metres, float32; 0/NaN stay invalid."""
    if depth.dtype == np.uint16:
        return depth.astype(np.float32) * np.float32(config.depth_unit)
    return depth.astype(np.float32, copy=False)


def detect_hand(bgr: np.ndarray, depth: np.ndarray, camera: CameraModel,
                config: Optional[HandDetectorConfig] = None) -> Optional[HandDetection]:
    """The largest skin-coloured blob inside the workspace, in the table frame; None if none."""
    config = config or DEFAULT_CONFIG
    _check_frame(bgr, depth, camera)
    skin = cv2.inRange(cv2.cvtColor(bgr, cv2.COLOR_BGR2HSV), config.hsv_low, config.hsv_high)
    if config.ycrcb_low is not None:
        ycrcb = cv2.inRange(cv2.cvtColor(bgr, cv2.COLOR_BGR2YCrCb), config.ycrcb_low, config.ycrcb_high)
        cv2.bitwise_and(skin, ycrcb, dst=skin)
    x, y, w, h = cv2.boundingRect(skin)
    if w == 0:
        return _nothing(depth)
    region = (slice(y, y + h), slice(x, x + w))
    z = depth_metres(depth[region], config)
    coefficients = camera.table_coefficients()[:, y:y + h, x:x + w]
    origin = camera.camera_to_table[:3, 3]
    inside = z > 0                                 # False for 0 and NaN
    for k in range(3):
        c = z * coefficients[k]
        c += np.float32(origin[k])
        inside &= c >= config.workspace_min[k]
        inside &= c <= config.workspace_max[k]
    skin_region = skin[region]
    skin_region &= inside.view(np.uint8) * np.uint8(255)   # skin[region] is a view: skin is masked
    bx, by, w, h = cv2.boundingRect(skin_region)
    if w == 0:
        return _nothing(depth)
    pad = max(config.open_kernel, config.close_kernel, 1)   # the morphology stays inside the box
    x0, y0 = max(x + bx - pad, 0), max(y + by - pad, 0)
    x1, y1 = min(x + bx + w + pad, skin.shape[1]), min(y + by + h + pad, skin.shape[0])
    mask = _clean(skin[y0:y1, x0:x1].copy(), config)
    found = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE,
                             offset=(x0, y0))[-2]                 # [-2]: OpenCV 3 and 4
    best, best_area = None, 0.0
    min_area = config.min_area * (camera.width * camera.height) / (640.0 * 480.0)
    for contour in found:
        area = cv2.contourArea(contour)
        if area >= min_area and area > best_area:
            best, best_area = contour, area
    if best is None:
        return _nothing(depth)
    if config.hand_length > 0:
        end = _far_end(best, skin, depth, camera, config)
        if end is not None:
            return end
    moments = cv2.moments(best)
    u, v = moments["m10"] / moments["m00"], moments["m01"] / moments["m00"]
    z_hand = _hand_depth(best, skin, depth, (u, v), config)
    return HandDetection(camera.back_project(u, v, z_hand), (u, v), best_area, z_hand, best)


def _far_end(contour: np.ndarray, skin: np.ndarray, depth: np.ndarray, camera: CameraModel,
             config: HandDetectorConfig) -> Optional[HandDetection]:
    """The hand as the end of a hand-and-forearm blob: its skin pixels (table frame) within
    hand_length of the one farthest from the person, their median point and mean pixel."""
    x0, y0, w, h = cv2.boundingRect(contour)
    blob: np.ndarray = np.zeros((h, w), dtype=np.uint8)
    cv2.drawContours(blob, [contour], -1, 255, thickness=-1, offset=(-x0, -y0))
    z = depth_metres(depth[y0:y0 + h, x0:x0 + w], config)
    rows, cols = np.nonzero((blob > 0) & (skin[y0:y0 + h, x0:x0 + w] > 0) & (z > 0) & np.isfinite(z))
    if not rows.size:
        return None
    zs = z[rows, cols]
    c = camera.table_coefficients()[:, y0 + rows, x0 + cols]
    points = (c * zs).T + camera.camera_to_table[:3, 3]
    side: np.ndarray = np.asarray(config.person_side, dtype=float)
    reach = points @ (side / np.linalg.norm(side))
    hand = reach <= reach.min() + config.hand_length
    position = np.median(points[hand], axis=0)
    pixel = (float(x0 + cols[hand].mean()), float(y0 + rows[hand].mean()))
    return HandDetection((float(position[0]), float(position[1]), float(position[2])), pixel,
                         cv2.contourArea(contour), float(np.median(zs[hand])), contour)


def _check_frame(bgr: Any, depth: Any, camera: CameraModel) -> None:
    if not isinstance(bgr, np.ndarray) or bgr.dtype != np.uint8 or bgr.ndim != 3 or bgr.shape[-1] != 3:
        raise FrameError("the colour image must be an H×W×3 uint8 BGR array, got %s"
                         % _describe(bgr))
    if not isinstance(depth, np.ndarray) or depth.ndim != 2 or depth.dtype not in (
            np.uint16, np.float32, np.float64):
        raise FrameError("the depth image must be an H×W uint16 (16UC1) or float32 (32FC1) array, got %s"
                         % _describe(depth))
    if bgr.size == 0 or depth.size == 0:
        raise FrameError("empty image (colour %s, depth %s)" % (bgr.shape, depth.shape))
    if bgr.shape[:2] != depth.shape:
        raise FrameError("the colour image is %d×%d but the depth image is %d×%d (width×height)"
                         % (bgr.shape[1], bgr.shape[0], depth.shape[1], depth.shape[0]))
    if depth.shape != (camera.height, camera.width):
        raise FrameError("the images are %d×%d but the camera model is %d×%d (width×height)"
                         % (depth.shape[1], depth.shape[0], camera.width, camera.height))


def _describe(image: Any) -> str:
    if isinstance(image, np.ndarray):
        return "shape %s, dtype %s" % (image.shape, image.dtype)
    return "a %s" % type(image).__name__


def _nothing(depth: np.ndarray) -> Optional[HandDetection]:
    """No hand: None, unless the depth image has no valid pixel at all (FrameError)."""
    if depth.dtype == np.uint16:
        valid = cv2.countNonZero(depth) > 0
    else:
        valid = bool(np.any((depth > 0) & np.isfinite(depth)))
    if not valid:
        raise FrameError("the depth image has no valid pixel (all 0 or NaN)")
    return None


def _kernel(size: int) -> Optional[np.ndarray]:
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (size, size)) if size >= 2 else None


_KERNELS: Dict[int, Optional[np.ndarray]] = {}


def _clean(mask: np.ndarray, config: HandDetectorConfig) -> np.ndarray:
    """Opening (specks away), then closing (holes filled)."""
    for size, operation in ((config.open_kernel, cv2.MORPH_OPEN), (config.close_kernel, cv2.MORPH_CLOSE)):
        if size not in _KERNELS:
            _KERNELS[size] = _kernel(size)
        kernel = _KERNELS[size]
        if kernel is not None:
            mask = cv2.morphologyEx(mask, operation, kernel)
    return mask


def _hand_depth(contour: np.ndarray, skin: np.ndarray, depth: np.ndarray, centre: Tuple[float, float],
                config: HandDetectorConfig) -> float:
    """The median valid depth (m) of the hand's skin pixels in the window around the centre, or of
    all the hand's skin pixels if the window has none (a centroid off the hand). The hand always
    holds skin pixels with a valid depth: the mask was cut to them before the morphology."""
    height, width = depth.shape
    half = config.depth_window // 2
    u, v = int(round(centre[0])), int(round(centre[1]))
    z = _skin_depths(contour, skin, depth, config, (max(u - half, 0), max(v - half, 0),
                                                    min(u + half + 1, width), min(v + half + 1, height)))
    if not z.size:
        bx, by, bw, bh = cv2.boundingRect(contour)
        z = _skin_depths(contour, skin, depth, config, (bx, by, bx + bw, by + bh))
    return float(np.median(z))


def _skin_depths(contour: np.ndarray, skin: np.ndarray, depth: np.ndarray, config: HandDetectorConfig,
                 box: Tuple[int, int, int, int]) -> np.ndarray:
    """The valid depths (m) of the skin pixels inside `contour` within box (x0, y0, x1, y1)."""
    x0, y0, x1, y1 = box
    if x1 <= x0 or y1 <= y0:
        return np.zeros(0, dtype=np.float32)
    blob: np.ndarray = np.zeros((y1 - y0, x1 - x0), dtype=np.uint8)
    cv2.drawContours(blob, [contour], -1, 255, thickness=-1, offset=(-x0, -y0))
    z = depth_metres(depth[y0:y1, x0:x1], config)
    return z[(blob > 0) & (skin[y0:y1, x0:x1] > 0) & (z > 0) & np.isfinite(z)]


DEFAULT_CONFIG = HandDetectorConfig()

_HSV = vector(3, in_range(0, 255, integer=True))
HAND_FIELDS: Dict[str, FieldParser] = {
    "hsv_low": _HSV,
    "hsv_high": _HSV,
    "ycrcb_low": optional(_HSV),
    "ycrcb_high": optional(_HSV),
    "open_kernel": in_range(0, 99, integer=True),
    "close_kernel": in_range(0, 99, integer=True),
    "min_area": in_range(0.0, low_open=True),
    "depth_window": in_range(1, 99, integer=True),
    "workspace_min": vector(3, in_range()),
    "workspace_max": vector(3, in_range()),
    "depth_unit": in_range(0.0, low_open=True),
    "hand_length": in_range(0.0),
    "person_side": vector(3, in_range()),
}


def load_hand_config(path: str) -> HandDetectorConfig:
    """The `hand:` section of a config file such as config/intention.yaml."""
    return settings.load_section(path, "hand", DEFAULT_CONFIG, HAND_FIELDS, CONFIG_SECTIONS)
