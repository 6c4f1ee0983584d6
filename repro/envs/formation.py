"""N robots on a leader->follower tree (Fig. 7), and K independent pairs for vectorised training.

Both are faces over :class:`~repro.envs.core.FormationCore`, the same core as
``LeaderFollowerEnv``: each follower observes only its own leader, through the same Eq. (9).

- :class:`FormationEnv` -- a tree from a formation config. Observations are (F, 3) arrays (F, 9
  under the ``leader_predecessor`` topology: see ``FormationCore``), actions (F, 3), one row per
  follower in ``follower_names`` order. The graph is validated up
  front: unknown robots, a follower with two leaders, a cycle, or anything other than exactly
  one root are rejected with a clear ``ConfigError``.
- :class:`VecLeaderFollowerEnv` -- K leader-follower pairs in one scene, each its own collision
  group, each with its own random episode (the paper's augmentation), reset on its own when it ends.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from repro.sim.world import World

import gymnasium as gym
import numpy as np

from repro.config import EnvConfig, FormationConfig
from repro.envs import task as T
from repro.envs.core import FormationCore
from repro.envs.leader_follower import as_leader_path, draw_pair_episode, follower_start
from repro.io import ConfigError
from repro.sim.leader import scripted_leader_motion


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
            raise ConfigError(
                f"{source}: edges.{k}.follower: {e.follower!r} has two leaders "
                f"({leader_of[e.follower]!r} and {e.leader!r}); each follower needs exactly one"
            )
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


def check_no_overlap(cfg: FormationConfig, footprint_m: float, source: str = "formation") -> None:
    """Refuse robots whose start centres lie closer than ``footprint_m`` (a robot's length): they would
    start inside each other, and PhysX would push them apart before the first step."""
    names = list(cfg.robots)
    xy = np.array([[cfg.initial_poses[n].x, cfg.initial_poses[n].y] for n in names])
    for i in range(len(names)):
        d = np.hypot(*(xy[i + 1 :] - xy[i]).T) if i + 1 < len(names) else np.array([])
        close = np.flatnonzero(d < footprint_m)
        if close.size:
            j = i + 1 + int(close[0])
            raise ConfigError(
                f"{source}: initial_poses: robots {names[i]!r} and {names[j]!r} start {d[close[0]]:.2f} m apart, "
                f"closer than a robot's footprint ({footprint_m:.2f} m); move one of them"
            )


class FormationEnv(gym.Env):
    """A whole formation: (F, 3) observations in, (F, 3) actions out, one row per follower."""

    metadata = {"render_modes": []}  # noqa: RUF012 -- gymnasium declares it an instance attribute

    def __init__(
        self, env_cfg: EnvConfig, formation: FormationConfig, source: str = "formation", leader_motion: Any = None
    ) -> None:
        self.cfg, self.formation = env_cfg, formation
        self.root = validate_tree(formation, source)
        check_no_overlap(formation, 2.0 * max(env_cfg.robot.half_length, env_cfg.robot.half_width), source)
        self.robot_names = list(formation.robots)
        self.leader_of = {e.follower: e.leader for e in formation.edges}
        followers = [n for n in self.robot_names if n in self.leader_of]
        self.topology = {f: formation.edge_topology(f) for f in followers}
        self.core = FormationCore(
            env_cfg,
            self.robot_names,
            self.leader_of,
            broadcast=[self.topology[f] == "leader_predecessor" for f in followers],
        )
        self.follower_names = self.core.follower_names
        by_follower = {e.follower: e for e in formation.edges}
        self.edge_desired = np.array(
            [
                T.desired_relative_pose(by_follower[f].distance, by_follower[f].bearing_deg, by_follower[f].heading_deg)
                for f in self.follower_names
            ]
        )
        self.fixed_motion = (
            as_leader_path(leader_motion)
            if leader_motion is not None
            else scripted_leader_motion(formation.leader_path)
        )
        n = len(self.follower_names)
        self.observation_space = gym.spaces.Box(-1.0, 1.0, (n, self.core.obs_dim), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (n, 3), np.float32)
        self.max_steps = int(round(formation.duration_s * env_cfg.world.control_hz))
        self.steps = 0

    @property
    def world(self) -> World:
        return self.core.world

    @property
    def desired(self) -> dict[str, np.ndarray]:
        return {f: self.core.desired[e].copy() for e, f in enumerate(self.follower_names)}

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        opts = options or {}
        motion = as_leader_path(opts["leader_motion"]) if "leader_motion" in opts else self.fixed_motion
        poses = np.array(
            [[p.x, p.y, np.deg2rad(p.theta_deg)] for p in (self.formation.initial_poses[n] for n in self.robot_names)]
        )
        obs = self.core.reset(poses, self.edge_desired, [motion], self.np_random)
        self.steps = 0
        return obs, self._info(self.core.info())

    def step(self, actions: Any) -> tuple[np.ndarray, float, bool, bool, dict]:
        obs, reward, oob, info = self.core.step(actions)
        self.steps += 1
        terminated = bool(self.cfg.task.terminate_on_bounds and oob.any())
        return obs, float(reward.mean()), terminated, self.steps >= self.max_steps, self._info(info, reward, oob)

    @staticmethod
    def _info(info: dict, reward: np.ndarray | None = None, oob: np.ndarray | None = None) -> dict:
        info = dict(info)
        info["time"] = float(info["time"][0])
        info["leader_mode"] = info["leader_mode"][0]
        if reward is not None:
            info["follower_reward"], info["follower_out_of_bounds"] = reward, oob
        return info


class VecStreams:
    """What the collection scenes share (K pairs here, chains in ``repro.envs.chains``): one row per
    follower stream, ``step`` with per-stream ends, and the privileged state the critic may read.
    Subclasses set ``cfg``, ``core``, ``steps`` (per stream) and ``max_steps``."""

    cfg: EnvConfig
    core: FormationCore
    steps: np.ndarray
    max_steps: int
    render_mode: str | None = None  # the collection scenes draw nothing (Rerun records traces instead)

    @property
    def privileged_dim(self) -> int:
        return self.core.privileged_dim

    def privileged_state(self) -> np.ndarray:
        """(K, privileged_dim) training-only simulator state of every stream (see
        ``FormationCore.privileged_state``)."""
        return self.core.privileged_state()

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict]:
        obs, reward, oob, info = self.core.step(actions)
        self.steps += 1
        terminated = oob & self.cfg.task.terminate_on_bounds
        truncated = self.steps >= self.max_steps
        return obs, reward, terminated, truncated, info


class VecLeaderFollowerEnv(VecStreams):
    """K leader-follower pairs stepping together in one SAPIEN scene (vectorised collection).

    Pair k's episodes are the same random episodes a ``LeaderFollowerEnv`` draws for the same
    seed; pairs never collide with each other. ``step`` takes (K, 3) actions and returns
    (K, 3) observations, (K,) rewards, terminated and truncated flags. A pair that ends is *not*
    reset automatically: call ``reset_pairs`` with its seed (so the caller decides the seeds).
    """

    def __init__(self, env_cfg: EnvConfig, num_pairs: int, max_speed: float | None = None):
        self.cfg, self.num_pairs, self.max_speed = env_cfg, int(num_pairs), max_speed
        names = [n for k in range(self.num_pairs) for n in (f"leader{k}", f"follower{k}")]
        self.core = FormationCore(
            env_cfg, names, {f"follower{k}": f"leader{k}" for k in range(self.num_pairs)}, separate_trees=True
        )
        self.max_steps = int(round(env_cfg.task.episode_s * env_cfg.world.control_hz))
        self.steps = np.zeros(self.num_pairs, dtype=np.int64)
        self.rngs = [np.random.default_rng(0) for _ in range(self.num_pairs)]
        self.single_observation_space = gym.spaces.Box(-1.0, 1.0, (3,), np.float32)
        self.single_action_space = gym.spaces.Box(-1.0, 1.0, (3,), np.float32)

    def reset_pairs(self, pairs: list[int], seeds: list[int]) -> np.ndarray:
        """Start new episodes for ``pairs`` (drawn exactly as LeaderFollowerEnv.reset(seed=...) draws them)."""
        poses, desired, motions, conditions = [], [], [], []
        for k, s in zip(pairs, seeds, strict=True):
            rng = self.rngs[k] = np.random.default_rng(s)
            ep = draw_pair_episode(rng, self.cfg, self.max_speed)
            poses += [ep["leader"], follower_start(ep["leader"], ep["desired"], ep["offset"])]
            desired.append(ep["desired"])
            motions.append(ep["motion"])
            conditions.append(ep["condition"])
            self.steps[k] = 0
        order = np.argsort(pairs)
        start = np.array(poses).reshape(-1, 2, 3)[order].reshape(-1, 3)
        return self.core.reset(
            start,
            np.array(desired)[order],
            [motions[i] for i in order],
            [self.rngs[pairs[i]] for i in order],
            trees=sorted(pairs),
            conditions=[conditions[i] for i in order],
        )
