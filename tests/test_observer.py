"""pid_observer: the Kalman filter, the drive odometry, and what the controller buys over the PID."""

import numpy as np

from repro.config import load_env_config, load_observer_config
from repro.control.factory import make_controller, make_observer
from repro.control.observer import DriveOdometry, ObserverParams, SlotKalmanFilter
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.experiments.random_motion import random_motion_env
from repro.io import REPO_ROOT
from repro.rollout import rollout
from repro.sim.leader import CallableMotion


def test_kalman_filter_recovers_a_constant_velocity_from_noisy_positions():
    dt, v = 0.1, np.array([0.8, -0.3, 0.2])
    kf = SlotKalmanFilter(dt, ObserverParams(accel_psd=0.01, yaw_accel_psd=0.01), 0.01, 0.01)
    kf.reset()
    rng = np.random.default_rng(0)
    p0 = np.array([1.0, 2.0, 0.5])
    for k in range(100):
        kf.step(p0 + v * k * dt + rng.normal(0, 0.01, 3))
    assert np.allclose(kf.x[3:], v, atol=0.05)
    # the prediction extrapolates along the estimated velocity
    assert np.allclose(kf.predicted(10)[:3], kf.x[:3] + 10 * dt * kf.x[3:])


def test_drive_odometry_follows_the_sapien_robot():
    """Dead reckoning through the drive model agrees with where SAPIEN moves the follower."""
    cfg = load_env_config(REPO_ROOT / "configs/env.yaml")
    env = LeaderFollowerEnv(cfg, leader_motion=CallableMotion(lambda t: (0.0, 0.0, 0.0)))
    _, info = env.reset(seed=0)
    start = info["poses"][1].copy()
    odo = DriveOdometry(cfg)
    from repro.envs import task as T

    for k in range(30):  # 3 s: accelerate forward, then sideways while turning
        u = np.array([1.0, 0.0, 0.0]) if k < 15 else np.array([0.2, 0.6, 0.5])
        _, _, _, _, info = env.step(T.normalize_action(u, cfg.robot).astype(np.float32))
        odo.advance(u)
    end = info["poses"][1]
    c, s = np.cos(start[2]), np.sin(start[2])
    d = end[:2] - start[:2]
    moved = np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1], end[2] - start[2]])
    assert np.linalg.norm(moved[:2] - odo.pose[:2]) < 0.05 * np.linalg.norm(moved[:2])  # within 5 % of the path
    assert abs(moved[2] - odo.pose[2]) < 0.03


def test_observer_beats_the_tuned_pid_behind_a_moving_leader():
    """The feedforward removes the lag: lower error than the hand-tuned PID on the same episodes
    (tuning seeds are 1000-1004; these are others)."""
    cfg = load_env_config(REPO_ROOT / "configs/env.yaml")
    env = random_motion_env(cfg, 1.0)
    err = {}
    for name in ("pid_observer", "pid_tuned"):
        ctrl = make_controller(name, cfg)
        err[name] = np.mean([rollout(env, ctrl, s).distance_error["follower"].mean() for s in (20, 21)])
    assert err["pid_observer"] < 0.8 * err["pid_tuned"], err


def test_observer_without_feedforward_is_a_pid_on_the_predicted_error():
    cfg = load_env_config(REPO_ROOT / "configs/env.yaml")
    oc = load_observer_config(REPO_ROOT / "configs/pid/observer.yaml")
    off = make_observer(cfg, oc.model_copy(update={"observer": oc.observer.model_copy(update={"feedforward": 0.0})}))
    off.reset()
    # a constant error with no motion: the filter sees a still slot, the command is the PID's
    u = off.command(np.array([0.1, 0.0, 0.0]))
    assert u[0] > 0 and abs(u[1]) < 1e-6 and abs(u[2]) < 1e-6
