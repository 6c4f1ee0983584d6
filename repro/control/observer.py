"""``pid_observer``: a PID with leader-velocity feedforward from a Kalman filter (a classical baseline).

The paper's PID sees only the relative-pose error, so behind a moving leader it must lag (or wind
up an integral). A controls engineer would estimate the leader's motion and feed it forward. This
controller does that with nothing but what the learned controllers get -- the delayed, noisy Eq. (9)
observation -- plus what a follower always knows about itself: its own commanded twist.

Per step ``k`` (observation ``e_k`` = error of the relative pose measured ``d`` steps ago):

1. **Odometry.** The follower integrates its own commands through a model of its drive (first-order
   lag ``drive_time_constant``, acceleration limits; both from ``configs/robot.yaml``) into a pose
   ``O_k`` in a local odometry frame. Drift does not matter: only differences over a few steps are used.
2. **Measurement.** The slot point -- where the follower should be -- seen at step ``k - d`` is
   ``q = O_{k-d} (+) e_k`` (position ``O_{k-d} + R(psi) e_xy``, heading ``psi + e_theta``); exact
   when the heading error is zero, a first-order approximation otherwise (the observation carries the
   error, not the desired pose).
3. **Kalman filter.** A constant-velocity model of the slot in the odometry frame: state
   ``[x, y, psi, vx, vy, w]``, white-noise acceleration (spectral densities ``accel_psd``,
   ``yaw_accel_psd``), measurement noise = the sensor's sigma (``configs/env.yaml``). It is linear,
   so it is exact numpy (no filterpy: six states, three measurements, no dependency needed).
4. **Delay compensation.** The estimate is propagated ``d`` steps to now (a Smith-predictor-like
   step): the predicted current error is the predicted slot in the current odometry pose.
5. **Command.** feedforward (the slot's velocity in the follower frame, its yaw rate) + PID on the
   predicted error, saturated to the command limits with the same anti-windup as the PID.

Gains and noise densities: ``configs/pid/observer.yaml``, tuned once by ``repro tune observer`` on
tuning seeds that no evaluation uses (see that file for the procedure and its result).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from repro.config import EnvConfig
from repro.control.pid import PIDController, PIDGains
from repro.envs import task as T
from repro.sim.kinematics import wrap_scalar


@dataclass(frozen=True)
class ObserverParams:
    accel_psd: float  # (m/s^2)^2 / Hz: how fast the slot's velocity may change (leader manoeuvres)
    yaw_accel_psd: float  # (rad/s^2)^2 / Hz
    feedforward: float = 1.0  # 0 turns the observer off: a plain PID on the delay-compensated error


class SlotKalmanFilter:
    """Constant-velocity Kalman filter on (x, y, psi) with velocities; linear, in numpy."""

    def __init__(self, dt: float, params: ObserverParams, pos_sigma: float, ang_sigma: float):
        self.dt = dt
        f = np.eye(6)
        f[0, 3] = f[1, 4] = f[2, 5] = dt
        self.F = f
        self.H = np.hstack([np.eye(3), np.zeros((3, 3))])
        # discrete white-noise-acceleration covariance, one block per axis
        q = lambda s: s * np.array([[dt**3 / 3, dt**2 / 2], [dt**2 / 2, dt]])
        self.Q = np.zeros((6, 6))
        for i, s in ((0, params.accel_psd), (1, params.accel_psd), (2, params.yaw_accel_psd)):
            b = q(s)
            self.Q[np.ix_([i, i + 3], [i, i + 3])] = b
        self.R = np.diag([max(pos_sigma, 1e-4) ** 2] * 2 + [max(ang_sigma, 1e-4) ** 2])
        self.x = np.zeros(6)
        self.P = np.eye(6)
        self.initialised = False

    def reset(self) -> None:
        self.x[:] = 0.0
        self.P = np.diag([1.0, 1.0, 1.0, 4.0, 4.0, 4.0])  # velocities unknown at the start: up to ~2 m/s
        self.initialised = False

    def step(self, z: np.ndarray | None) -> None:
        """Predict one period, then update with the measured slot pose ``z`` (x, y, psi); ``None``:
        no measurement arrived (predict only)."""
        if not self.initialised:
            if z is not None:
                self.x[:3] = z
                self.initialised = True
            return
        self.x = self.F @ self.x
        self.P = self.F @ self.P @ self.F.T + self.Q
        if z is None:
            return
        innov = z - self.H @ self.x
        innov[2] = wrap_scalar(innov[2])
        s = self.H @ self.P @ self.H.T + self.R
        k = self.P @ self.H.T @ np.linalg.inv(s)
        self.x = self.x + k @ innov
        self.P = (np.eye(6) - k @ self.H) @ self.P

    def predicted(self, steps: int) -> np.ndarray:
        """The state ``steps`` periods ahead (constant velocity)."""
        x = self.x.copy()
        x[:3] += steps * self.dt * x[3:]
        return x


class DriveOdometry:
    """Dead reckoning from the follower's own commands through its drive model (lag + accel limit)."""

    SUBSTEPS = 10

    def __init__(self, env_cfg: EnvConfig):
        r = env_cfg.robot
        self.dt = env_cfg.world.control_dt
        self.tau = r.drive_time_constant
        self.acc = np.array([r.max_linear_accel, r.max_linear_accel, r.max_angular_accel])
        self.reset()

    def reset(self) -> None:
        self.pose = np.zeros(3)
        self.twist = np.zeros(3)

    def advance(self, command: np.ndarray) -> None:
        # plain Python floats: the same IEEE operations in the same order as the numpy form it replaced
        # (bit-identical poses), at a tenth of the cost -- it runs 10 substeps per control period
        h = self.dt / self.SUBSTEPS
        gain = (1.0 - math.exp(-h / self.tau)) if self.tau > 0 else None
        cmd = [float(v) for v in command]
        tw = [float(v) for v in self.twist]
        x, y, th = (float(v) for v in self.pose)
        lim = [float(a) * h for a in self.acc]
        for _ in range(self.SUBSTEPS):
            for i in range(3):
                dv = (cmd[i] - tw[i]) * gain if gain is not None else cmd[i] - tw[i]
                tw[i] = tw[i] + min(max(dv, -lim[i]), lim[i])
            c, s = math.cos(th), math.sin(th)
            x, y, th = x + h * (c * tw[0] - s * tw[1]), y + h * (s * tw[0] + c * tw[1]), th + h * tw[2]
        self.twist = np.array(tw)
        self.pose = np.array([x, y, th])


def body_frame_error(slot: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """The error (ex, ey, etheta) to ``slot`` (x, y, heading, ...: odometry frame) seen from the odometry ``pose``, in
    the follower's body frame: what an observer-PID tracks, and what the blend's raw PID reads while it holds a slot."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    d = slot[:2] - pose[:2]
    return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1], wrap_scalar(slot[2] - pose[2])])


class SlotTracking:
    """What every observer-PID shares: from the slot's predicted state (x, y, psi, vx, vy, w) in the odometry
    frame, feedforward of its velocity plus PID on the predicted error; and the lost-packet detection of ``act``.
    A subclass has ``cfg``, ``params``, ``pid``, ``odo``, ``history``, ``lo``, ``hi``, ``_last_obs`` and
    ``command(error, fresh)``. ``command_out``: this period's command (body twist) before anything is added to it."""

    cfg: EnvConfig
    params: ObserverParams
    pid: PIDController
    odo: DriveOdometry
    history: deque[np.ndarray]
    lo: np.ndarray
    hi: np.ndarray
    _last_obs: np.ndarray | None

    def command(self, error: np.ndarray, fresh: bool = True) -> np.ndarray:
        raise NotImplementedError

    def track(self, slot: np.ndarray, send: bool = True) -> np.ndarray:
        now = self.odo.pose
        c, s = math.cos(now[2]), math.sin(now[2])
        e_now = body_frame_error(slot, now)
        v = slot[3:]
        ff = self.params.feedforward * np.array([c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2]])
        self.slot_velocity = ff.copy()  # the feedforward, in the follower frame (a residual controller reads it)
        # the PID's anti-windup acts on the total command: shift its limits by the feedforward
        self.pid.lo, self.pid.hi = self.lo - ff, self.hi - ff
        u = np.clip(ff + self.pid.velocity(e_now), self.lo, self.hi)
        return self.send(u) if send else u

    def send(self, u: np.ndarray) -> np.ndarray:
        """``u`` is this period's command: record it and, unless a composer sends its own, dead-reckon it."""
        self.command_out = u
        if not self.sends_own_command:
            self.sent(u)
        return u

    # True when a composer sends the robot a command of its own (a residual on this base): the composer then calls
    # ``sent`` with what it really sent, so the dead reckoning -- and with it every delay compensation -- follows the
    # robot's real motion, not the motion this controller asked for
    sends_own_command = False

    def sent(self, u: np.ndarray) -> None:
        """The body twist the robot was sent this period: the odometry integrates it."""
        self.odo.advance(u)
        self.history.append(self.odo.pose.copy())

    def act(self, obs: np.ndarray) -> np.ndarray:
        # a lost packet repeats the last measurement bit for bit: with sensor noise two real
        # measurements never coincide, so an exact repeat is a lost packet (without noise it can only
        # be a still error, where skipping the update loses nothing)
        fresh = self._last_obs is None or not np.array_equal(obs, self._last_obs)
        self._last_obs = np.array(obs, copy=True)
        error = T.error_from_state(obs, self.cfg.task)
        return T.normalize_action(self.command(error, fresh), self.cfg.robot).astype(np.float32)


class ObserverPIDController(SlotTracking):
    """PID on the delay-compensated error + Kalman-estimated slot velocity as feedforward."""

    name = "observer PID"  # the factory names it after its registry entry

    def __init__(self, env_cfg: EnvConfig, gains: dict[str, PIDGains], params: ObserverParams):
        self.cfg, self.params = env_cfg, params
        dt = env_cfg.world.control_dt
        self.delay_steps = int(round(env_cfg.sensing.delay_s / dt))
        self.pid = PIDController(env_cfg.robot, env_cfg.task, dt, gains)
        self.kf = SlotKalmanFilter(dt, params, env_cfg.sensing.position_noise_std, env_cfg.sensing.angle_noise_std)
        self.odo = DriveOdometry(env_cfg)
        self.lo, self.hi = T.action_limits(env_cfg.robot)
        self.reset()

    def reset(self) -> None:
        self.pid.reset()
        self.kf.reset()
        self.odo.reset()
        self.history = deque([self.odo.pose.copy()], maxlen=self.delay_steps + 1)
        self._last_obs = None

    def command(self, error: np.ndarray, fresh: bool = True) -> np.ndarray:
        """Error (ex, ey, etheta) measured ``delay`` ago -> follower body twist (m/s, m/s, rad/s).

        ``fresh=False``: the link lost this period's packet and repeated the last one; the filter
        then only predicts (the feedback still acts on the predicted error)."""
        then = self.history[0]  # odometry pose when the measurement was taken
        c, s = math.cos(then[2]), math.sin(then[2])
        z = np.array([then[0] + c * error[0] - s * error[1], then[1] + s * error[0] + c * error[1], then[2] + error[2]])
        self.kf.step(z if fresh else None)
        return self.track(self.kf.predicted(self.delay_steps))
