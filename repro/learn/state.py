"""The learner's state: the agent a config builds, and everything a run needs to continue bit-identically."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from repro.config import TrainConfig
from repro.io import CheckpointError, ConfigError
from repro.learn.buffer import EpisodeReplayBuffer
from repro.learn.run_folder import load_tensors, save_tensors
from repro.learn.sac import SACAgent

RESIDUAL_BASE_COLS = (
    6,
    9,
)  # the base's command in the residual actor's input (repro.learn.residual.ResidualComposer.features)


def make_agent(
    cfg: TrainConfig, seed: int, obs_dim: int, act_dim: int, privileged_dim: int = 0, acting_only: bool = False
) -> SACAgent:
    """The SAC agent of ``cfg`` for the given space sizes (RSAC when ``cfg.algo == 'rsac'``);
    ``privileged_dim``: size of the env's training-only state, read by the critic if ``cfg.privileged_critic``."""
    if cfg.privileged_critic and not privileged_dim:
        raise ConfigError("privileged_critic: this environment has no privileged state (formation training only)")
    return SACAgent(
        obs_dim,
        act_dim,
        recurrent=cfg.algo == "rsac",
        hidden=cfg.hidden,
        lr=cfg.lr,
        gamma=cfg.gamma,
        tau=cfg.tau,
        reward_scale=cfg.reward_scale,
        grad_clip=cfg.grad_clip,
        prev_action=cfg.prev_action,
        critic_prev_action=cfg.critic_prev_action,
        obs_scale=cfg.obs_scale,
        target_entropy=cfg.target_entropy,
        privileged_dim=privileged_dim if cfg.privileged_critic else 0,
        critic_memory=cfg.critic_memory,
        caps_temporal=cfg.caps_temporal,
        caps_spatial=cfg.caps_spatial,
        caps_sigma=cfg.caps_sigma,
        residual_bound=cfg.residual.bound if cfg.residual else 0.0,
        base_cols=RESIDUAL_BASE_COLS if cfg.residual else None,
        residual_penalty=cfg.residual.penalty if cfg.residual else 0.0,
        seed=seed,
        acting_only=acting_only,
    )


def collector_rng(seed: int, worker: int) -> dict:
    """The initial random streams of collection worker ``worker``: numpy's (warm-up actions) and torch's (the
    actor's exploration noise), as states a checkpoint stores. A worker installs them as its process' own
    generators for a round (it draws from nothing else) and sends them back advanced."""
    return {
        "np": np.random.default_rng([seed, 1, worker]).bit_generator.state,
        "torch": torch.Generator().manual_seed(seed * 1009 + 1_000_003 + worker).get_state(),
    }


@dataclass
class TrainState:
    """Everything a run needs to continue bit-identically: agent, buffer, RNG and counters."""

    agent: SACAgent
    buffer: EpisodeReplayBuffer
    rng: np.random.Generator
    episode: int = 0
    env_steps: int = 0
    wall_time_s: float = 0.0
    best: float = -np.inf
    update_debt: float = 0.0
    best_meta: dict | None = None
    last_update: dict = field(default_factory=dict)
    # collection in worker processes (``collect_workers``): each worker's random streams (warm-up actions, exploration
    # noise), kept here so that a checkpoint holds them
    collector_rngs: list[dict] | None = None

    @classmethod
    def fresh(cls, cfg: TrainConfig, seed: int, obs_dim: int, act_dim: int, privileged_dim: int = 0) -> TrainState:
        agent = make_agent(cfg, seed, obs_dim, act_dim, privileged_dim)
        buffer = EpisodeReplayBuffer(cfg.buffer_transitions, agent.stored_obs_dim, act_dim)
        rngs = [collector_rng(seed, w) for w in range(cfg.collect_workers)] if cfg.collect_workers else None
        return cls(agent, buffer, np.random.default_rng(seed), collector_rngs=rngs)

    def save(self, path: Path) -> None:
        eps = list(self.buffer.episodes)
        save_tensors(
            {
                "best_meta": json.dumps(self.best_meta),
                "agent": self.agent.state_dict(),
                "episode": self.episode,
                "env_steps": self.env_steps,
                "wall_time_s": self.wall_time_s,
                "best": self.best,
                "update_debt": self.update_debt,
                "np_rng": json.dumps(self.rng.bit_generator.state),
                "torch_rng": torch.get_rng_state(),
                **(
                    {"collector_rngs": [{"np": json.dumps(r["np"]), "torch": r["torch"]} for r in self.collector_rngs]}
                    if self.collector_rngs is not None
                    else {}
                ),
                "buffer": {
                    "obs": [torch.from_numpy(e.obs) for e in eps],
                    "act": [torch.from_numpy(e.act) for e in eps],
                    "rew": [torch.from_numpy(e.rew) for e in eps],
                    "terminal": torch.tensor([e.terminal for e in eps]),
                },
            },
            path,
        )

    def load(self, path: Path) -> None:
        st = load_tensors(path, required=("agent", "episode", "buffer"))
        try:
            self.agent.load_state_dict(st["agent"])
        except (RuntimeError, KeyError, ValueError) as e:
            detail = (str(e).splitlines()[1:] or [str(e)])[0].strip()  # line 0 only names the module
            raise CheckpointError(f"{path}: does not match this config's networks ({detail[:120]})") from None
        b = st["buffer"]
        for o, a, r, term in zip(b["obs"], b["act"], b["rew"], b["terminal"].tolist(), strict=True):
            self.buffer.add(o.numpy(), a.numpy(), r.numpy(), bool(term))
        self.episode, self.env_steps, self.wall_time_s = (
            int(st["episode"]),
            int(st["env_steps"]),
            float(st["wall_time_s"]),
        )
        self.best, self.update_debt = float(st["best"]), float(st["update_debt"])
        self.best_meta = json.loads(st["best_meta"])
        self.rng.bit_generator.state = json.loads(st["np_rng"])
        torch.set_rng_state(st["torch_rng"])
        if self.collector_rngs is not None:
            saved = st.get("collector_rngs")
            if saved is None or len(saved) != len(self.collector_rngs):
                raise CheckpointError(
                    f"{path}: written with other collect_workers; resume it with the config it was trained with"
                )
            self.collector_rngs = [{"np": json.loads(r["np"]), "torch": r["torch"]} for r in saved]
