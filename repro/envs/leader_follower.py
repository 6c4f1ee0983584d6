"""``repro/LeaderFollower-v0``: one leader, one follower, one edge of a formation.

Observation: Eq. (9) of the *measured* relative pose (noise + delay, ``repro.sim.sensing``).
Action: Eq. (10), normalised follower body twist in [-1, 1]^3.
Reward: Eq. (11)-(12) of the *true* relative pose. Termination: the true relative pose leaves
its bounds (``task.terminate_on_bounds``); truncation: ``task.episode_s`` elapsed.
"""
from __future__ import annotations

import gymnasium as gym
import numpy as np

from repro.config import EnvConfig
from repro.envs import task as T
from repro.sim.kinematics import relative_pose, slot_pose, wrap_scalar
from repro.sim.leader import LeaderMotion, draw_leader_motion
from repro.sim.sensing import RelativePoseSensor
from repro.sim.world import World


class LeaderFollowerEnv(gym.Env):
    metadata = {"render_modes": []}

    def __init__(self, config: EnvConfig | None = None, max_speed: float | None = None,
                 leader_mode: str | None = None, desired_bearing_deg: float | None = None,
                 render_mode: str | None = None):
        self.cfg = config or EnvConfig()
        self.max_speed = max_speed
        self.leader_mode = leader_mode
        self.fixed_bearing = desired_bearing_deg
        self.world = World(self.cfg, ["leader", "follower"])
        self.sensor = RelativePoseSensor(self.cfg.sensing, self.cfg.world.control_dt)
        self.observation_space = gym.spaces.Box(-1.0, 1.0, (3,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (3,), np.float32)
        self.max_steps = int(round(self.cfg.task.episode_s * self.cfg.world.control_hz))
        self.motion: LeaderMotion | None = None
        self.desired = np.zeros(3)
        self.steps = 0

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        rng, tk = self.np_random, self.cfg.task
        self.motion = draw_leader_motion(rng, self.cfg.leader, tk.episode_s, self.max_speed, self.leader_mode)
        bearing = self.fixed_bearing if self.fixed_bearing is not None else rng.uniform(
            tk.desired_bearing_deg.low, tk.desired_bearing_deg.high)
        self.desired = T.desired_relative_pose(tk.desired_distance, bearing, tk.desired_heading_deg)
        leader = np.array([0.0, 0.0, rng.uniform(-np.pi, np.pi)])
        follower = slot_pose(leader, self.desired)
        follower[:2] += rng.uniform(-tk.init_offset_xy, tk.init_offset_xy, 2)
        follower[2] = wrap_scalar(follower[2] + rng.uniform(-tk.init_offset_theta, tk.init_offset_theta))
        self.world.reset(np.stack([leader, follower]))
        self.steps = 0
        rel = relative_pose(leader, follower)
        measured = self.sensor.reset(rel, rng)
        return T.normalized_state(measured, self.desired, tk), self._info(rel, measured, np.zeros(3))

    def step(self, action):
        tk = self.cfg.task
        twist = self.world.set_command(1, T.denormalize_action(action, self.cfg.robot))
        self.world.set_command(0, self.motion.twist(self.world.time))
        self.world.step()
        self.steps += 1
        poses = self.world.poses()
        rel = relative_pose(poses[0], poses[1])
        measured = self.sensor.push(rel, self.np_random)
        reward = T.formation_reward(rel, self.desired, tk)
        terminated = tk.terminate_on_bounds and T.out_of_bounds(rel, self.desired, tk)
        truncated = self.steps >= self.max_steps
        return T.normalized_state(measured, self.desired, tk), reward, terminated, truncated, self._info(rel, measured, twist)

    def _info(self, rel, measured, twist) -> dict:
        return {
            "relative_pose": rel,
            "measured_relative_pose": measured,
            "desired_relative_pose": self.desired.copy(),
            "distance_error": T.distance_error(rel, self.desired),
            "angle_error": T.angle_error(rel, self.desired),
            "leader_mode": self.motion.mode_at(self.world.time) if self.motion else "",
            "follower_command": np.asarray(twist, float),
            "time": self.world.time,
        }
