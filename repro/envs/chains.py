"""K leader->follower chains in one SAPIEN scene: the collection scene for string training (issue 18).

Chain k is a root leader on the paper's random motion (the same draw as a pair's) followed by
``depths[k]`` followers in a line, each following the one ahead. Every follower is one stream of
experience, so a policy trained here also meets leaders that are themselves imperfect followers driven
by the policy being trained -- what it must not amplify in a column. Each edge draws its own slot and
start offset from the config's distributions (under ``randomize:``, the bearing and distance ranges);
the chain's condition (sensing, plant) is its first edge's draw and applies to all its followers.
Robots never collide here (each its own collision group): a random slot per edge may fold a chain
onto itself, and contacts are not what this scene teaches.

The interface is :class:`~repro.envs.formation.VecLeaderFollowerEnv`'s, with one row per follower
(``num_pairs`` streams in chain order), so the trainer's ``collect_round`` serves both; chains are
reset whole (every stream of a chain, with the seed of its first follower's stream).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np

from repro.config import EnvConfig
from repro.envs.core import FormationCore
from repro.envs.formation import VecStreams
from repro.envs.leader_follower import draw_pair_episode, follower_start
from repro.io import ConfigError


def chain_names(depths: list[int]) -> tuple[list[str], dict[str, str]]:
    """Robot names (``chain{k}_{j}``, j = 0 the root) and the follower -> leader map of chains of ``depths``."""
    names, leader_of = [], {}
    for k, d in enumerate(depths):
        names.append(f"chain{k}_0")
        for j in range(1, d + 1):
            names.append(f"chain{k}_{j}")
            leader_of[f"chain{k}_{j}"] = f"chain{k}_{j - 1}"
    return names, leader_of


def draw_chain_episode(rng: np.random.Generator, cfg: EnvConfig, depth: int) -> dict:
    """One random episode of a chain: the first edge is a pair's episode (motion, condition, root start);
    every further edge draws a slot and offset the same way, from the same stream, in order."""
    first = draw_pair_episode(rng, cfg)
    edges = [first] + [draw_pair_episode(rng, cfg) for _ in range(depth - 1)]
    poses = [first["leader"]]
    for ep in edges:
        poses.append(follower_start(poses[-1], ep["desired"], ep["offset"]))
    return {
        "motion": first["motion"],
        "condition": first["condition"],
        "poses": np.array(poses),
        "desired": np.array([ep["desired"] for ep in edges]),
    }


class VecChainEnv(VecStreams):
    """Chains of ``depths`` followers stepping together; (F, obs) in and out, F = sum(depths)."""

    def __init__(
        self,
        env_cfg: EnvConfig,
        depths: list[int],
        topology: str = "predecessor",
        string_penalty: float = 0.0,
        follower_share: float = 0.0,
    ):
        self.cfg, self.depths, self.topology = env_cfg, [int(d) for d in depths], topology
        self.string_penalty, self.follower_share = float(string_penalty), float(follower_share)
        names, leader_of = chain_names(self.depths)
        self.num_pairs = sum(self.depths)  # streams (the name the trainer's collector reads)
        self.core = FormationCore(
            env_cfg,
            names,
            leader_of,
            separate_robots=True,
            broadcast=[topology == "leader_predecessor"] * self.num_pairs,
        )
        self.first_stream = np.concatenate([[0], np.cumsum(self.depths)[:-1]]).astype(int)
        self.chain_of = np.repeat(np.arange(len(self.depths)), self.depths)  # stream -> its chain
        # stream -> the stream of its leader (-1: its leader is the chain's root, which has no error)
        self.leader_stream = np.arange(self.num_pairs) - 1
        self.leader_stream[self.first_stream] = -1
        # stream -> the stream of the follower behind it (-1: the last of its chain)
        self.follower_stream = np.full(self.num_pairs, -1)
        behind = self.leader_stream >= 0
        self.follower_stream[self.leader_stream[behind]] = np.flatnonzero(behind)
        self.max_steps = int(round(env_cfg.task.episode_s * env_cfg.world.control_hz))
        self.steps = np.zeros(self.num_pairs, dtype=np.int64)
        self.single_observation_space = gym.spaces.Box(-1.0, 1.0, (self.core.obs_dim,), np.float32)
        self.single_action_space = gym.spaces.Box(-1.0, 1.0, (3,), np.float32)

    def streams_of(self, chain: int) -> range:
        return range(int(self.first_stream[chain]), int(self.first_stream[chain]) + self.depths[chain])

    def reset_pairs(self, streams: list[int], seeds: list[int]) -> np.ndarray:
        """Start new episodes for the chains ``streams`` cover (whole chains only); chain k draws its
        episode from the seed given for its first stream. Returns the (F, obs) observations."""
        seed_of = dict(zip(streams, seeds, strict=True))
        chains = sorted({int(self.chain_of[s]) for s in seed_of})
        if sorted(seed_of) != [s for k in chains for s in self.streams_of(k)]:
            raise ConfigError(
                f"VecChainEnv.reset_pairs: chains reset whole; streams {sorted(seed_of)} split a chain "
                f"(chains start at streams {self.first_stream.tolist()})"
            )
        poses, desired, motions, rngs, conditions = [], [], [], [], []
        for k in chains:
            rng = np.random.default_rng(seed_of[int(self.first_stream[k])])
            ep = draw_chain_episode(rng, self.cfg, self.depths[k])
            poses.append(ep["poses"])
            desired.append(ep["desired"])
            motions.append(ep["motion"])
            rngs.append(rng)
            conditions.append(ep["condition"])
            self.steps[list(self.streams_of(k))] = 0
        return self.core.reset(
            np.concatenate(poses), np.concatenate(desired), motions, rngs, trees=chains, conditions=conditions
        )

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict]:
        """As every collection scene's; with ``string_penalty``, a follower behind a follower also pays for having a
        larger distance error than its leader; with ``follower_share``, a follower with a follower behind it is paid
        that share of its follower's reward in place of its own (:class:`~repro.config.ChainsConfig`)."""
        obs, reward, terminated, truncated, info = super().step(actions)
        if self.follower_share:
            ahead = self.follower_stream >= 0
            reward = reward.copy()
            reward[ahead] = (1.0 - self.follower_share) * reward[ahead] + self.follower_share * reward[
                self.follower_stream[ahead]
            ]
        if self.string_penalty:
            d = info["distance_error"]
            behind = self.leader_stream >= 0
            excess = np.zeros_like(d)
            excess[behind] = np.maximum(0.0, d[behind] - d[self.leader_stream[behind]])
            reward = reward - self.string_penalty * excess
        return obs, reward, terminated, truncated, info
