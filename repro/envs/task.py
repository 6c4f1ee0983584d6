"""The paper's state, action and reward (Eq. 7, 9-12), shared by every environment.

Pose bounds are symmetric half-widths about the desired relative pose: x in
[x_e - bound_x, x_e + bound_x], and so on, so Eq. (12) gives Delta_max = bound and the range
of Eq. (9) is 2 * bound. The observation of Eq. (9) is ordered as in the paper:
[theta, x, y]. It lies in [-0.5, 0.5] inside the bounds; the environment clips it to [-1, 1].
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from repro.config import RobotConfig, TaskConfig
from repro.sim.kinematics import relative_pose, slot_pose, wrap_scalar

# a pose, twist or action: an array or a plain sequence of numbers
Vec = np.ndarray | Sequence[float]


def desired_relative_pose(distance: float, bearing_deg: float, heading_deg: float = 0.0) -> np.ndarray:
    """r*_lf: where the leader should appear in the follower frame, and theta*_lf."""
    b = np.deg2rad(bearing_deg)
    return np.array([distance * np.cos(b), distance * np.sin(b), np.deg2rad(heading_deg)])


def pose_error(rel: Vec, desired: Vec) -> np.ndarray:
    """(x_lf - x_e, y_lf - y_e, wrap(theta_lf - theta_e))."""
    return np.array([rel[0] - desired[0], rel[1] - desired[1], wrap_scalar(rel[2] - desired[2])])


def bounds(task: TaskConfig) -> np.ndarray:
    return np.array([task.bound_x, task.bound_y, task.bound_theta])


def normalized_state(rel: Vec, desired: Vec, task: TaskConfig) -> np.ndarray:
    """Eq. (9): [(theta - theta_e)/(theta_max - theta_min), (x - x_e)/(x_max - x_min), (y - y_e)/(y_max - y_min)]."""
    return normalized_error(pose_error(rel, desired), task)


def root_desired_poses(leader_of: dict[str, str], desired: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Where each follower should see the root leader (its pose in the follower frame) when every
    edge of its chain holds its desired relative pose: the edges' slots composed from the root."""
    slot: dict[str, np.ndarray] = {}

    def slot_of(n: str) -> np.ndarray:  # the robot's slot in the root frame (root at the origin)
        if n not in leader_of:
            return np.zeros(3)
        if n not in slot:
            slot[n] = slot_pose(slot_of(leader_of[n]), desired[n])
        return slot[n]

    return {f: relative_pose(np.zeros(3), slot_of(f)) for f in leader_of}


def root_error(measured_root: Vec, root_desired: Vec) -> np.ndarray:
    """(ex, ey, etheta) of the follower against its slot in the *root's* frame, expressed in the
    follower frame: the exact counterpart of :func:`pose_error` for a broadcast root pose (no
    small-angle step, so a far root's heading error is not mistaken for a position error)."""
    here = slot_pose(np.zeros(3), measured_root)  # the follower in the root frame, from the measurement
    want = slot_pose(np.zeros(3), root_desired)
    c, s = np.cos(here[2]), np.sin(here[2])
    d = want[:2] - here[:2]
    return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1], wrap_scalar(measured_root[2] - root_desired[2])])


def normalized_error(error: Vec, task: TaskConfig) -> np.ndarray:
    """An (ex, ey, etheta) error in Eq. (9)'s scaling and order: [theta, x, y] / (2 bounds), clipped to [-1, 1]."""
    e = np.asarray(error, float) / (2.0 * bounds(task))
    return np.clip(np.array([e[2], e[0], e[1]], dtype=np.float32), -1.0, 1.0)


def error_from_state(state: Vec, task: TaskConfig) -> np.ndarray:
    """Inverse of :func:`normalized_state` (before clipping): (ex, ey, etheta) in m, m, rad."""
    s = np.asarray(state, float)
    b = bounds(task)
    return np.array([s[1] * 2 * b[0], s[2] * 2 * b[1], s[0] * 2 * b[2]])


def action_limits(robot: RobotConfig) -> tuple[np.ndarray, np.ndarray]:
    return (
        np.array([robot.vx.low, robot.vy.low, robot.wz.low]),
        np.array([robot.vx.high, robot.vy.high, robot.wz.high]),
    )


def normalize_action(twist: Vec, robot: RobotConfig) -> np.ndarray:
    """Eq. (10): v_n = 2 (v - v_min) / (v_max - v_min) - 1, in [-1, 1]."""
    lo, hi = action_limits(robot)
    return 2.0 * (np.asarray(twist, float) - lo) / (hi - lo) - 1.0


def denormalize_action(action: Vec, robot: RobotConfig) -> np.ndarray:
    """Inverse of Eq. (10) after clipping to [-1, 1]; NaN maps to zero velocity."""
    lo, hi = action_limits(robot)
    a = np.clip(np.asarray(action, float), -1.0, 1.0)
    twist = lo + (a + 1.0) * 0.5 * (hi - lo)
    return np.where(np.isfinite(twist), twist, 0.0)


def formation_reward(rel: Vec, desired: Vec, task: TaskConfig) -> float:
    """Eq. (11)-(12): A - (1/3)(|e_theta|/D_theta + |e_x|/D_x + |e_y|/D_y)."""
    e = np.abs(pose_error(rel, desired)) / bounds(task)
    return float(task.reward_offset - e.mean())


def out_of_bounds(rel: Vec, desired: Vec, task: TaskConfig) -> bool:
    return bool(np.any(np.abs(pose_error(rel, desired)) > bounds(task)))


def distance_error(rel: Vec, desired: Vec) -> float:
    """Eq. (7): |r_lf - r*_lf| in metres."""
    return float(np.hypot(rel[0] - desired[0], rel[1] - desired[1]))


def angle_error(rel: Vec, desired: Vec) -> float:
    """Eq. (7): |theta_lf - theta*_lf| in radians, wrapped."""
    return abs(wrap_scalar(rel[2] - desired[2]))
