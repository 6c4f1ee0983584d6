"""Closed-form kinematics of SPEC section 1 (paper Eq. 1-6) and mecanum wheel kinematics.

Pure numpy, no simulator: tests use it as the reference the SAPIEN world must track.
Poses are (x, y, theta) in the world frame F0; twists are body-frame (vx, vy, wz).
"""

from __future__ import annotations

import math

import numpy as np


def wrap_scalar(a: float) -> float:
    """Wrap one angle to (-pi, pi] (fast path for scalars)."""
    w = math.remainder(float(a), 2 * math.pi)
    return math.pi if w == -math.pi else w


def wrap_angle(a):
    """Wrap angles to (-pi, pi]."""
    a = np.asarray(a, dtype=float)
    w = np.mod(a + np.pi, 2 * np.pi) - np.pi
    return np.where(w == -np.pi, np.pi, w)


def rotation_world_to_body(theta: float) -> np.ndarray:
    """Eq. (3): R(theta) maps world-frame vectors into the body frame."""
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, s], [-s, c]])


def body_to_world_velocity(pose, twist) -> np.ndarray:
    """Eq. (1): world-frame (xdot, ydot, thetadot) of a body twist."""
    th = pose[2]
    vx, vy, wz = twist
    return np.array([vx * np.cos(th) - vy * np.sin(th), vx * np.sin(th) + vy * np.cos(th), wz])


def integrate_pose(pose, twist, dt: float) -> np.ndarray:
    """Exact integration of Eq. (1) for a body twist held constant over ``dt`` (an arc)."""
    x, y, th = pose
    vx, vy, wz = twist
    if abs(wz * dt) < 1e-9:
        dx, dy = vx * dt, vy * dt
    else:
        s, c = np.sin(wz * dt), np.cos(wz * dt)
        dx = (vx * s - vy * (1 - c)) / wz
        dy = (vx * (1 - c) + vy * s) / wz
    ct, st = np.cos(th), np.sin(th)
    return np.array([x + ct * dx - st * dy, y + st * dx + ct * dy, wrap_scalar(th + wz * dt)])


def relative_pose(leader_pose, follower_pose) -> np.ndarray:
    """Eq. (2)-(5): leader pose in the follower frame, (x_lf, y_lf, theta_lf)."""
    dx, dy = leader_pose[0] - follower_pose[0], leader_pose[1] - follower_pose[1]
    c, s = math.cos(follower_pose[2]), math.sin(follower_pose[2])
    return np.array([c * dx + s * dy, -s * dx + c * dy, wrap_scalar(leader_pose[2] - follower_pose[2])])


def relative_pose_rate(rel, leader_twist, follower_twist) -> np.ndarray:
    """Eq. (6): time derivative of the relative pose."""
    x, y, th = rel
    vlx, vly, wl = leader_twist
    vfx, vfy, wf = follower_twist
    return np.array(
        [
            wf * y + vlx * np.cos(th) - vly * np.sin(th) - vfx,
            -wf * x + vlx * np.sin(th) + vly * np.cos(th) - vfy,
            wl - wf,
        ]
    )


def slot_pose(leader_pose, desired_rel) -> np.ndarray:
    """World pose where the follower should be so that its relative pose equals ``desired_rel``."""
    th_f = wrap_scalar(leader_pose[2] - desired_rel[2])
    c, s = np.cos(th_f), np.sin(th_f)
    # leader = follower + R(th_f)^T desired_xy
    x = leader_pose[0] - (c * desired_rel[0] - s * desired_rel[1])
    y = leader_pose[1] - (s * desired_rel[0] + c * desired_rel[1])
    return np.array([x, y, th_f])


def mecanum_inverse(twist, half_length: float, half_width: float, wheel_radius: float) -> np.ndarray:
    """Body twist -> wheel speeds (rad/s) in the order FL, FR, RL, RR (X roller layout)."""
    vx, vy, wz = twist
    k = half_length + half_width
    return np.array([vx - vy - k * wz, vx + vy + k * wz, vx + vy - k * wz, vx - vy + k * wz]) / wheel_radius


def mecanum_forward(wheel_speeds, half_length: float, half_width: float, wheel_radius: float) -> np.ndarray:
    """Wheel speeds (FL, FR, RL, RR) -> body twist; the exact inverse of :func:`mecanum_inverse`."""
    w1, w2, w3, w4 = wheel_speeds
    k = half_length + half_width
    r = wheel_radius
    return np.array([r / 4 * (w1 + w2 + w3 + w4), r / 4 * (-w1 + w2 + w3 - w4), r / (4 * k) * (-w1 + w2 - w3 + w4)])


def saturate_twist(twist, half_length: float, half_width: float, wheel_radius: float, max_wheel_speed: float):
    """Scale the whole twist down when any wheel would exceed ``max_wheel_speed``.

    Keeps the direction of motion (a roboticist's usual choice). Returns (twist, wheel_speeds).
    """
    twist = np.asarray(twist, float)
    wheels = mecanum_inverse(twist, half_length, half_width, wheel_radius)
    peak = np.max(np.abs(wheels))
    if peak > max_wheel_speed:
        scale = max_wheel_speed / peak
        twist, wheels = twist * scale, wheels * scale
    return twist, wheels
