"""``pid_observer_stamped`` (issue 39): the observer-PID driven by each packet's age, read from its stamp.

A robot whose clock is synchronised with its leader's (PTP, chrony) reads, for the measurement it holds, how old it
is (``info["stamp_age_s"]``: the true age plus the sync error ``sensing.clock_sync_s``). It learns that age and
nothing else about the run's condition: not the delay setting, not the loss, not the noise. The controller:

- filters the measurements in *capture time*: a constant-velocity Kalman filter on the slot (as ``pid_observer``'s),
  predicted from one packet's capture to the next's by their time apart, updated with each new packet;
- places each measurement with the odometry pose at its capture (the odometry history, the age rounded to a period);
- predicts the slot from the held packet's capture to now by its age, and tracks it with ``pid_observer``'s PID and
  feedforward.

The rollout hands the age to a controller with a ``read_stamp`` method only, and the factory builds one only for a
registry entry with ``reads_stamp`` (``tests/test_link.py`` holds both).
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from repro.config import EnvConfig
from repro.control.observer import DriveOdometry, ObserverParams, SlotKalmanFilter, SlotTracking
from repro.control.pid import PIDController, PIDGains
from repro.envs import task as T
from repro.sim.kinematics import wrap_scalar

HISTORY_S = 3.0  # [s] the oldest capture a packet may be placed at (older ones use the oldest pose kept)


class CaptureTimeFilter(SlotKalmanFilter):
    """:class:`~repro.control.observer.SlotKalmanFilter` stepped by the time between two captures, not a period."""

    def __init__(self, params: ObserverParams, pos_sigma: float, ang_sigma: float):
        super().__init__(1.0, params, pos_sigma, ang_sigma)
        self.params = params

    def advance(self, dt: float) -> None:
        if dt <= 0:
            return
        f = np.eye(6)
        f[0, 3] = f[1, 4] = f[2, 5] = dt
        q = np.zeros((6, 6))
        for i, s in ((0, self.params.accel_psd), (1, self.params.accel_psd), (2, self.params.yaw_accel_psd)):
            q[np.ix_([i, i + 3], [i, i + 3])] = s * np.array([[dt**3 / 3, dt**2 / 2], [dt**2 / 2, dt]])
        self.x = f @ self.x
        self.P = f @ self.P @ f.T + q

    def update(self, z: np.ndarray) -> None:
        if not self.initialised:
            self.x[:3] = z
            self.initialised = True
            return
        innov = z - self.H @ self.x
        innov[2] = wrap_scalar(innov[2])
        s = self.H @ self.P @ self.H.T + self.R
        k = self.P @ self.H.T @ np.linalg.inv(s)
        self.x = self.x + k @ innov
        self.P = (np.eye(6) - k @ self.H) @ self.P

    def at(self, ahead_s: float) -> np.ndarray:
        """The state ``ahead_s`` seconds after the last capture (constant velocity)."""
        x = self.x.copy()
        x[:3] += ahead_s * x[3:]
        return x


class StampedObserverPIDController(SlotTracking):
    """PID on the slot predicted to now by the held packet's read age, with the slot velocity as feedforward."""

    name = "stamped observer PID"  # the factory names it after its registry entry

    def __init__(self, env_cfg: EnvConfig, gains: dict[str, PIDGains], params: ObserverParams):
        self.cfg, self.params = env_cfg, params
        self.dt = env_cfg.world.control_dt
        self.pid = PIDController(env_cfg.robot, env_cfg.task, self.dt, gains)
        self.kf = CaptureTimeFilter(params, env_cfg.sensing.position_noise_std, env_cfg.sensing.angle_noise_std)
        self.odo = DriveOdometry(env_cfg)
        self.lo, self.hi = T.action_limits(env_cfg.robot)
        self.horizon = int(math.ceil(HISTORY_S / self.dt))
        self.reset()

    def reset(self) -> None:
        self.pid.reset()
        self.kf.reset()
        self.odo.reset()
        self.history = deque([self.odo.pose.copy()], maxlen=self.horizon + 1)
        self._last_obs = None
        self.ticks = 0  # control periods since the reset: now = ticks * dt
        self.age_s = float(self.cfg.sensing.delay_s)  # until the first reading: the nominal delay
        self.capture_s: float | None = None  # capture time of the last packet used

    def telemetry(self) -> dict[str, float]:
        """The age it acted on this period (its reading of the stamp), for the recording beside the true age."""
        return {"stamp_age_s": self.age_s}

    def read_stamp(self, age_s: float) -> None:
        """This period's reading of the held packet's age [s] (from its stamp; synchronised clocks)."""
        self.age_s = max(0.0, float(age_s))

    def command(self, error: np.ndarray, fresh: bool = True) -> np.ndarray:
        now = self.ticks * self.dt
        capture = now - self.age_s
        if self.capture_s is None or capture > self.capture_s + 1e-9:  # a new packet: filter it at its capture
            n = min(int(round(self.age_s / self.dt)), len(self.history) - 1)
            then = self.history[-1 - n]  # the odometry pose when it was captured
            c, s = math.cos(then[2]), math.sin(then[2])
            z = np.array(
                [then[0] + c * error[0] - s * error[1], then[1] + s * error[0] + c * error[1], then[2] + error[2]]
            )
            self.kf.advance(capture - self.capture_s if self.capture_s is not None else 0.0)
            self.kf.update(z)
            self.capture_s = capture
        self.ticks += 1  # the command acts over the next period
        return self.track(self.kf.at(now - (self.capture_s or 0.0)))
