"""Geometry shared by the package's modules: the minimum-jerk profile (the person's reaches, the
intention rules, the arm's moves), a camera pose looking at a point, and a quaternion's rotation."""

from typing import Sequence

import numpy as np


def min_jerk(tau: np.ndarray) -> np.ndarray:
    """The share of a minimum-jerk movement done at time share `tau` (clipped to [0, 1])."""
    tau = np.clip(tau, 0.0, 1.0)
    return tau * tau * tau * (10.0 + tau * (6.0 * tau - 15.0))


def look_at(eye: Sequence[float], target: Sequence[float]) -> np.ndarray:
    """camera_to_table (4×4) of an optical frame (x right, y down, z forward) at `eye` looking at
    `target`, z up in the world."""
    eye_v = np.asarray(eye, dtype=float)
    forward = np.asarray(target, dtype=float) - eye_v
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, (0.0, 0.0, 1.0))
    right /= np.linalg.norm(right)
    transform = np.eye(4)
    transform[:3, 0], transform[:3, 1], transform[:3, 2], transform[:3, 3] = (
        right, np.cross(forward, right), forward, eye_v)
    return transform


def rotation_matrix(orientation: Sequence[float]) -> np.ndarray:
    """The rotation matrix of a unit quaternion (x, y, z, w)."""
    x, y, z, w = orientation
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
