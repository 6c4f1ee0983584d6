"""Run one episode of ``LeaderFollowerEnv`` with a controller and return plain arrays.

Recording, figures and summaries are functions of these arrays; the rollout itself never
records anything, so recording cannot change what is measured. Latency is the controller's
own time (observation in -> action out), measured with ``perf_counter_ns`` around ``act``.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from repro.envs.leader_follower import LeaderFollowerEnv


@dataclass
class Rollout:
    controller: str
    seed: int
    leader_mode: str
    desired: np.ndarray  # (3,) desired relative pose
    times: np.ndarray  # (T+1,)
    poses: np.ndarray  # (T+1, n_robots, 3) world poses; robot 0 leads
    relative: np.ndarray  # (T+1, 3) true relative pose
    distance_error: np.ndarray  # (T+1,) m
    angle_error: np.ndarray  # (T+1,) rad
    actions: np.ndarray  # (T, 3) normalised
    commands: np.ndarray  # (T, 3) follower twist after saturation
    achieved: np.ndarray  # (T+1, 3) follower achieved body twist
    wheel_angles: np.ndarray  # (T+1, n_robots, 4)
    rewards: np.ndarray  # (T,)
    latency_ns: np.ndarray  # (T,)
    modes: list[str] = field(default_factory=list)  # leader mode per step (T+1)
    terminated: bool = False
    obs_clipped_steps: int = 0

    @property
    def episode_return(self) -> float:
        return float(self.rewards.sum())


def run_episode(env: LeaderFollowerEnv, controller, seed: int) -> Rollout:
    obs, info = env.reset(seed=seed)
    controller.reset()
    world = env.world
    times, poses, rel, dist, ang, ach, wheels, modes = [0.0], [world.poses()], [info["relative_pose"]], \
        [info["distance_error"]], [info["angle_error"]], [world.body_twists()[1]], [world.wheel_angles()], [info["leader_mode"]]
    actions, commands, rewards, lat = [], [], [], []
    terminated, clipped = False, 0
    while True:
        t0 = time.perf_counter_ns()
        action = controller.act(obs)
        lat.append(time.perf_counter_ns() - t0)
        clipped += int(getattr(controller, "flags", {}).get("obs_clipped", False))
        obs, r, terminated, truncated, info = env.step(action)
        actions.append(np.asarray(action, float))
        commands.append(info["follower_command"])
        rewards.append(r)
        times.append(info["time"])
        poses.append(world.poses())
        rel.append(info["relative_pose"])
        dist.append(info["distance_error"])
        ang.append(info["angle_error"])
        ach.append(world.body_twists()[1])
        wheels.append(world.wheel_angles())
        modes.append(info["leader_mode"])
        if terminated or truncated:
            break
    return Rollout(controller.name, seed, env.motion.mode, env.desired.copy(), np.array(times), np.array(poses),
                   np.array(rel), np.array(dist), np.array(ang), np.array(actions), np.array(commands), np.array(ach),
                   np.array(wheels), np.array(rewards), np.array(lat, dtype=np.int64), modes, bool(terminated), clipped)
