"""``pid_leader_predecessor``: a string-stable classical reference for the ``leader_predecessor`` topology.

Predecessor following with constant spacing amplifies disturbances down a chain whenever the loop
has an integrator or feeds the predecessor's motion forward (Seiler, Pant & Hedrick 2004). With the
root leader's pose and twist broadcast (``FormationCore``, columns 3-8 of the observation), the
textbook remedy (Swaroop & Hedrick 1996) is, per axis,

    u = ff * v_root + kp * e_pred + kl * e_root + ki * integral(e_root),

where ``e_pred`` is the Eq. (9) error against the robot's own leader, ``e_root`` the error against
its slot in the root's frame, and ``v_root`` the root's twist in the follower frame. On the 1-D
kinematic model (velocity commands, no lag) the error against the root obeys
E_i(s) = kp / (s + kp + kl + ki/s) * E_{i-1}(s): its gain from one robot to the next is below 1 at
every frequency once kl > 0 -- errors shrink down the chain instead of growing. The feedforward is
the *root's* twist, which every robot of a rigid, non-turning formation shares, so no error is fed
forward from one robot to the next. Far down the chain the root's heading noise moves the slot by
the lever arm (5 mrad at 70 m is 0.35 m), so ``kl`` must stay small: a trade-off the tuning makes.

Gains: ``configs/pid/leader_predecessor.yaml``, tuned once by ``repro tune string`` on tuning
seeds and a formation no evaluation uses (the file records the procedure and the grid).
"""

from __future__ import annotations

import numpy as np

from repro.config import EnvConfig, LeaderPredecessorConfig
from repro.envs import task as T

OBS_DIM = 9  # Eq. (9) of the own leader, the root-slot error, the root's twist


def _axes(v) -> np.ndarray:
    return np.array([v.x, v.y, v.z], float)


class LeaderPredecessorPID:
    name = "leader-predecessor PID"  # the factory names it after its registry entry
    topology = "leader_predecessor"

    def __init__(self, env_cfg: EnvConfig, cfg: LeaderPredecessorConfig):
        self.task, self.robot, self.dt = env_cfg.task, env_cfg.robot, env_cfg.world.control_dt
        self.kp, self.kl, self.ki = _axes(cfg.predecessor_kp), _axes(cfg.leader_kp), _axes(cfg.leader_ki)
        self.ff = cfg.feedforward
        self.lo, self.hi = T.action_limits(env_cfg.robot)
        self.half = (self.hi - self.lo) / 2.0
        self.reset()

    def reset(self) -> None:
        self.integral = np.zeros(3)

    def act(self, obs: np.ndarray) -> np.ndarray:
        obs = np.asarray(obs, float)
        if obs.shape[-1] != OBS_DIM:
            raise ValueError(
                f"{self.name} reads the leader_predecessor observation ({OBS_DIM} columns), got {obs.shape[-1]}"
            )
        e_pred = T.error_from_state(obs[:3], self.task)
        e_root = T.error_from_state(obs[3:6], self.task)
        v_root = obs[6:9] * self.half
        trial = self.integral + e_root * self.dt
        u = self.ff * v_root + self.kp * e_pred + self.kl * e_root + self.ki * trial
        sat = np.clip(u, self.lo, self.hi)
        pushing = ((u > self.hi) & (e_root > 0)) | ((u < self.lo) & (e_root < 0))  # conditional integration
        self.integral = np.where(pushing, self.integral, trial)
        return T.normalize_action(sat, self.robot).astype(np.float32)
