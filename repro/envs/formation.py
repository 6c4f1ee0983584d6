"""N robots on a leader->follower tree (Fig. 7): each follower observes only its own leader.

The runner owns one SAPIEN world with every robot; per edge it keeps the desired relative
pose and a sensor, and computes the same Eq. (9) observation as ``LeaderFollowerEnv``.
The graph is validated up front: unknown robots, a follower with two leaders, a cycle, or
anything other than exactly one root are rejected with a clear ``ConfigError``.
"""
from __future__ import annotations

import numpy as np

from repro.config import ConfigError, EnvConfig, FormationConfig
from repro.envs import task as T
from repro.sim.kinematics import relative_pose
from repro.sim.leader import scripted_leader_motion
from repro.sim.sensing import RelativePoseSensor
from repro.sim.world import World


def validate_tree(cfg: FormationConfig, source: str = "formation") -> str:
    """Check the leader->follower graph is a tree over ``cfg.robots``; return the root's name."""
    names = set(cfg.robots)
    if len(names) != len(cfg.robots):
        raise ConfigError(f"{source}: robots: names must be unique")
    leader_of: dict[str, str] = {}
    for k, e in enumerate(cfg.edges):
        for role, n in (("leader", e.leader), ("follower", e.follower)):
            if n not in names:
                raise ConfigError(f"{source}: edges.{k}.{role}: unknown robot {n!r} (robots: {', '.join(cfg.robots)})")
        if e.follower in leader_of:
            raise ConfigError(f"{source}: edges.{k}.follower: {e.follower!r} has two leaders "
                              f"({leader_of[e.follower]!r} and {e.leader!r}); each follower needs exactly one")
        leader_of[e.follower] = e.leader
    for start in cfg.robots:
        seen, n = {start}, start
        while n in leader_of:
            n = leader_of[n]
            if n in seen:
                raise ConfigError(f"{source}: edges: the leader graph has a cycle through {n!r}")
            seen.add(n)
    roots = [n for n in cfg.robots if n not in leader_of]
    if len(roots) != 1:
        raise ConfigError(f"{source}: edges: need exactly one root leader, found {roots}")
    missing = [n for n in cfg.robots if n not in cfg.initial_poses]
    if missing:
        raise ConfigError(f"{source}: initial_poses: missing {missing}")
    return roots[0]


class FormationRunner:
    """Steps a whole formation; controllers are supplied per follower by the caller."""

    def __init__(self, env_cfg: EnvConfig, formation: FormationConfig, source: str = "formation"):
        self.cfg, self.formation = env_cfg, formation
        self.root = validate_tree(formation, source)
        self.names = list(formation.robots)
        self.index = {n: i for i, n in enumerate(self.names)}
        self.edges = list(formation.edges)
        self.followers = [e.follower for e in self.edges]
        self.desired = {e.follower: T.desired_relative_pose(e.distance, e.bearing_deg, e.heading_deg) for e in self.edges}
        self.world = World(env_cfg, self.names)
        self.sensors = {e.follower: RelativePoseSensor(env_cfg.sensing, env_cfg.world.control_dt) for e in self.edges}
        self.motion = scripted_leader_motion(formation.leader_path)
        self.max_steps = int(round(formation.duration_s * env_cfg.world.control_hz))
        self.rng = np.random.default_rng(0)

    def relative(self, poses: np.ndarray) -> dict[str, np.ndarray]:
        return {e.follower: relative_pose(poses[self.index[e.leader]], poses[self.index[e.follower]]) for e in self.edges}

    def reset(self, seed: int = 0) -> dict[str, np.ndarray]:
        self.rng = np.random.default_rng(seed)
        poses = np.array([[p.x, p.y, np.deg2rad(p.theta_deg)] for p in (self.formation.initial_poses[n] for n in self.names)])
        self.world.reset(poses)
        rel = self.relative(poses)
        return {f: T.normalized_state(self.sensors[f].reset(rel[f], self.rng), self.desired[f], self.cfg.task) for f in self.followers}

    def step(self, actions: dict[str, np.ndarray]) -> tuple[dict[str, np.ndarray], dict]:
        commands = {}
        for f in self.followers:
            commands[f] = self.world.set_command(self.index[f], T.denormalize_action(actions[f], self.cfg.robot))
        self.world.set_command(self.index[self.root], self.motion.twist(self.world.time))
        self.world.step()
        poses = self.world.poses()
        rel = self.relative(poses)
        obs = {f: T.normalized_state(self.sensors[f].push(rel[f], self.rng), self.desired[f], self.cfg.task) for f in self.followers}
        info = {
            "poses": poses,
            "relative_pose": rel,
            "distance_error": {f: T.distance_error(rel[f], self.desired[f]) for f in self.followers},
            "angle_error": {f: T.angle_error(rel[f], self.desired[f]) for f in self.followers},
            "follower_command": commands,
            "time": self.world.time,
        }
        return obs, info
