"""Run one episode of ``LeaderFollowerEnv`` with a controller and return a :class:`Trace`.

Recording, figures and summaries are functions of the trace; the rollout itself never
records anything, so recording cannot change what is measured. Latency is the controller's
own time (observation in -> action out), measured with ``perf_counter_ns`` around ``act``.
"""
from __future__ import annotations

import time

import numpy as np

from repro.envs.leader_follower import LeaderFollowerEnv
from repro.experiments.trace import Trace


def run_episode(env: LeaderFollowerEnv, controller, seed: int, experiment: str = "random-motion") -> Trace:
    obs, info = env.reset(seed=seed)
    controller.reset()
    world = env.world
    times, poses, rel, dist, ang = [0.0], [world.poses()], [info["relative_pose"]], [info["distance_error"]], [info["angle_error"]]
    ach, wheels, modes = [world.body_twists()[1]], [world.wheel_angles()], [info["leader_mode"]]
    commands, rewards, lat = [], [], []
    clipped = 0
    while True:
        t0 = time.perf_counter_ns()
        action = controller.act(obs)
        lat.append(time.perf_counter_ns() - t0)
        clipped += int(getattr(controller, "flags", {}).get("obs_clipped", False))
        obs, r, terminated, truncated, info = env.step(action)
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
    f = "follower"
    return Trace(experiment, controller.name, seed, ["leader", f], {f: "leader"}, {f: env.desired.copy()},
                 np.array(times), np.array(poses), np.array(wheels), {f: np.array(rel)}, {f: np.array(dist)},
                 {f: np.array(ang)}, {f: np.array(commands)}, {f: np.array(ach)}, {f: np.array(lat, dtype=np.int64)},
                 modes, {"episode_return": float(np.sum(rewards)), "terminated": bool(terminated),
                         "obs_clipped_steps": clipped, "leader_mode": env.motion.mode,
                         "leader_speed_limit": env.motion.speed_limit})
