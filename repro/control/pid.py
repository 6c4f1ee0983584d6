"""PID baseline (paper 4.3.1): one loop per axis on the relative-pose error.

The error comes back out of the Eq. (9) observation in metres / radians; each loop outputs a
follower body velocity, which is clipped to the robot's command limits and normalised with
Eq. (10). Anti-windup: conditional integration (the integrator freezes while its output is
saturated in the direction of the error) plus a clamp of the integral at output_limit / ki.
The derivative acts on the error, with a first step of zero (no derivative kick).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro.config import RobotConfig, TaskConfig
from repro.envs import task as T


@dataclass(frozen=True)
class PIDGains:
    kp: float
    ki: float
    kd: float


class PIDController:
    name = "PID"  # the factory names it after its registry entry

    def __init__(self, robot: RobotConfig, task: TaskConfig, dt: float, gains: dict[str, PIDGains]):
        """``gains``: per axis "x", "y", "z" (``configs/pid/*.yaml`` via ``repro.control.factory.pid_gains``)."""
        self.robot, self.task, self.dt = robot, task, dt
        g = gains
        self.kp = np.array([g["x"].kp, g["y"].kp, g["z"].kp])
        self.ki = np.array([g["x"].ki, g["y"].ki, g["z"].ki])
        self.kd = np.array([g["x"].kd, g["y"].kd, g["z"].kd])
        self.lo, self.hi = T.action_limits(robot)
        self.reset()

    def reset(self) -> None:
        self.integral = np.zeros(3)
        self.prev_error: np.ndarray | None = None

    def velocity(self, error: np.ndarray) -> np.ndarray:
        """Error (ex, ey, etheta) -> follower body twist, saturated with anti-windup."""
        deriv = np.zeros(3) if self.prev_error is None else (error - self.prev_error) / self.dt
        self.prev_error = error.copy()
        trial_integral = self.integral + error * self.dt
        u = self.kp * error + self.ki * trial_integral + self.kd * deriv
        sat = np.clip(u, self.lo, self.hi)
        # integrate only where the output is not saturated in the direction the error pushes
        pushing = ((u > self.hi) & (error > 0)) | ((u < self.lo) & (error < 0))
        self.integral = np.where(pushing, self.integral, trial_integral)
        limit = np.maximum(np.abs(self.lo), np.abs(self.hi)) / np.maximum(self.ki, 1e-12)
        self.integral = np.clip(self.integral, -limit, limit)
        return sat

    def act(self, obs: np.ndarray) -> np.ndarray:
        error = T.error_from_state(obs, self.task)
        return T.normalize_action(self.velocity(error), self.robot).astype(np.float32)
