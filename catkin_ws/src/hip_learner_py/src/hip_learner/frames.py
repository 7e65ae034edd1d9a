"""The one world <-> robot-frame conversion of the Python side (x ahead, y left), as
hip_planner::Pose2D's toRobot does it in C++."""

from __future__ import annotations

import numpy as np


def to_robot_frame(xy: np.ndarray, pose: tuple[float, float, float]) -> np.ndarray:
    """Positions (N, 2) in the odom (or map) frame -> the robot frame of pose (x, y, yaw)."""
    x, y, yaw = pose
    c, s = np.cos(yaw), np.sin(yaw)
    d = np.asarray(xy) - np.array([x, y])
    return np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)
