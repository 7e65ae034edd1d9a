"""The one frame conversion of the Python side, as hip_planner::Pose2D does it in C++.

A pose is (x, y, yaw) of a frame in its parent (map or odom): its robot frame has x
ahead and y left. Positions are arrays (..., 2).
"""

from __future__ import annotations

import numpy as np

Pose = tuple[float, float, float]


def to_robot_frame(xy: np.ndarray, pose: Pose) -> np.ndarray:
    """Positions (..., 2) in the pose's parent frame -> the pose's robot frame."""
    x, y, yaw = pose
    c, s = np.cos(yaw), np.sin(yaw)
    d = np.asarray(xy) - np.array([x, y])
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)


def to_world_frame(xy: np.ndarray, pose: Pose) -> np.ndarray:
    """Positions (..., 2) in the pose's robot frame -> its parent frame."""
    x, y, yaw = pose
    c, s = np.cos(yaw), np.sin(yaw)
    p = np.asarray(xy)
    return np.stack([x + c * p[..., 0] - s * p[..., 1], y + s * p[..., 0] + c * p[..., 1]], -1)


def compose(parent: Pose, child: Pose) -> Pose:
    """The pose `child`, given in the frame of `parent`, in parent's own parent frame
    (map <- odom composed with odom <- base gives map <- base)."""
    x, y = to_world_frame(np.array(child[:2], dtype=float), parent)
    return float(x), float(y), float(parent[2] + child[2])


def pose_of(matrix: np.ndarray) -> Pose:
    """(x, y, yaw) of a 3x3 planar or 4x4 homogeneous transform (its yaw about z)."""
    m = np.asarray(matrix, dtype=float)
    last = m.shape[0] - 1
    return float(m[0, last]), float(m[1, last]), float(np.arctan2(m[1, 0], m[0, 0]))
