"""DDPG, TD3 (Fig. 6 training curves) and stable-baselines3's SAC (an outside check of our SAC).

These use stable-baselines3 on the same ``LeaderFollowerEnv``, same reward, budget in env
steps, learning rate, batch, gamma and tau as our own runs, and write the same ``log.jsonl``
(episode returns, periodic evaluations on the same fixed seeds) and ``policy.json``
provenance. Weights are saved as a tensor-only state dict of the SB3 policy
(``policy_final.pt``); SB3's own zip format is not used because loading it unpickles code.
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch

from repro.config import EnvConfig, TrainConfig, episode_seed, eval_env_config
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.extras import require
from repro.io import git_commit, write_json
from repro.learn.collect import evaluate
from repro.learn.run_folder import save_tensors
from repro.learn.train import EVAL_SEEDS_BASE, TrainResult

require("stable_baselines3", "the stable-baselines3 learners and adapter (repro.learn.sb3_baselines)")
from stable_baselines3.common.vec_env import VecEnv  # noqa: E402 -- after the one-line check that it is installed


class ScaledReward(gym.Wrapper):
    """Hands the learner ``scale * reward``; reports the unscaled episode return in ``info["repro_episode"]``."""

    def __init__(self, env, scale: float):
        super().__init__(env)
        self.scale, self._ret, self._len = scale, 0.0, 0

    def reset(self, **kw):
        self._ret, self._len = 0.0, 0
        return self.env.reset(**kw)

    def step(self, action):
        obs, r, term, trunc, info = self.env.step(action)
        self._ret += r
        self._len += 1
        if term or trunc:
            info = {**info, "repro_episode": {"r": self._ret, "l": self._len}}
        return obs, self.scale * r, term, trunc, info


class SB3VectorEnv(VecEnv):
    """The K-pair scene (``gym.make_vec("repro/LeaderFollower-v0", vectorization_mode="vector_entry_point")``)
    as a stable-baselines3 ``VecEnv``. SB3 resets an ended episode in the same step and hands its last
    observation in ``info["terminal_observation"]``; the Gymnasium env resets on the next step, so the
    adapter calls its ``reset_ended`` right away (the same seeds either way)."""

    def __init__(self, venv, seed: int = 0):
        self.venv = venv  # before VecEnv.__init__, which reads the env's render_mode through get_attr
        super().__init__(venv.num_envs, venv.single_observation_space, venv.single_action_space)
        self._reset_seed, self._actions = seed, None

    def reset(self):
        obs, _ = self.venv.reset(seed=self._reset_seed)
        return obs

    def step_async(self, actions):
        self._actions = np.asarray(actions, np.float32)

    def step_wait(self):
        obs, rew, term, trunc, _ = self.venv.step(self._actions)
        done = term | trunc
        infos = [{} for _ in range(self.num_envs)]
        for k in np.flatnonzero(done):
            infos[k] = {"terminal_observation": obs[k].copy(), "TimeLimit.truncated": bool(trunc[k] and not term[k])}
        if done.any():
            obs = self.venv.reset_ended()
        return obs, rew.astype(np.float32), done, infos

    def close(self):
        self.venv.close()

    def get_attr(self, attr_name, indices=None):
        return [getattr(self.venv, attr_name)] * len(self._get_indices(indices))

    def set_attr(self, attr_name, value, indices=None):
        setattr(self.venv, attr_name, value)

    def env_method(self, method_name, *args, indices=None, **kwargs):
        return [getattr(self.venv, method_name)(*args, **kwargs)] * len(self._get_indices(indices))

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False] * len(self._get_indices(indices))


class SB3Controller:
    def __init__(self, model, name: str):
        self.model, self.name = model, name

    def reset(self) -> None:
        pass

    def act(self, obs):
        return self.model.predict(obs, deterministic=True)[0]


SB3_UNSUPPORTED = (
    "seq_len",
    "burn_in",
    "prev_action",
    "critic_prev_action",
    "whole_episodes",
    "obs_scale",
    "grad_clip",
    "target_entropy",
    "privileged_critic",
    "critic_memory",
    "num_envs",
)


def sb3_schedule(updates_per_step: float) -> tuple[int, int] | None:
    """(train_freq, gradient_steps) for SB3: n whole gradient steps after every env step, or one after
    every k-th (updates_per_step = 1/k); None when neither fits."""
    if updates_per_step >= 1 and updates_per_step == int(updates_per_step):
        return 1, int(updates_per_step)
    k = round(1.0 / updates_per_step)
    return (k, 1) if k >= 1 and abs(1.0 / k - updates_per_step) < 1e-9 else None


def check_sb3_options(cfg: TrainConfig, source: str = "train config") -> None:
    """Refuse options stable-baselines3 cannot honour instead of ignoring them silently."""
    from repro.io import ConfigError

    for name in SB3_UNSUPPORTED:
        if name in cfg.model_fields_set and getattr(cfg, name) != TrainConfig.model_fields[name].default:
            raise ConfigError(
                f"{source}: {name}: {cfg.algo} is trained by stable-baselines3, which has no such option; remove it"
            )
    if sb3_schedule(cfg.updates_per_step) is None:
        raise ConfigError(
            f"{source}: updates_per_step: {cfg.algo} (stable-baselines3) needs a whole number n or 1/k "
            f"(one gradient step every k env steps), got {cfg.updates_per_step}"
        )


def build_model(cfg: TrainConfig, env, seed: int):
    from stable_baselines3 import DDPG, SAC, TD3

    check_sb3_options(cfg)
    from stable_baselines3.common.noise import NormalActionNoise

    schedule = sb3_schedule(cfg.updates_per_step)
    assert schedule is not None  # check_sb3_options refused the rest
    train_freq, gradient_steps = schedule
    common: dict[str, Any] = dict(
        learning_rate=cfg.lr,
        batch_size=cfg.batch_size,
        gamma=cfg.gamma,
        tau=cfg.tau,
        buffer_size=cfg.buffer_transitions,
        learning_starts=cfg.warmup_steps,
        seed=seed,
        verbose=0,
        policy_kwargs={"net_arch": [cfg.hidden] * 3},
        device="cpu",
        train_freq=train_freq,
        gradient_steps=gradient_steps,
    )
    if cfg.algo == "sb3_sac":
        return SAC("MlpPolicy", env, **common)
    noise = NormalActionNoise(np.zeros(3), 0.1 * np.ones(3))
    return (TD3 if cfg.algo == "td3" else DDPG)("MlpPolicy", env, action_noise=noise, **common)


def train_sb3(
    cfg: TrainConfig, env_cfg: EnvConfig, seed: int, out_dir: Path, progress: bool = True, command: str = ""
) -> TrainResult:
    from stable_baselines3.common.callbacks import BaseCallback

    torch.set_num_threads(cfg.torch_threads)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    env = ScaledReward(LeaderFollowerEnv(env_cfg), cfg.reward_scale)  # as our own SAC scales it
    env.reset(seed=episode_seed(seed, 0))
    eval_env = LeaderFollowerEnv(eval_env_config(env_cfg), max_speed=cfg.eval_max_speed)
    eval_seeds = [EVAL_SEEDS_BASE + i for i in range(cfg.eval_episodes)]
    model = build_model(cfg, env, seed)
    log_path = out_dir / "log.jsonl"
    t0 = time.perf_counter()
    state: dict[str, Any] = {"episode": 0, "next_eval": cfg.eval_every_steps, "final": {}}

    class Logger(BaseCallback):
        def _on_step(self) -> bool:
            for info in self.locals["infos"]:
                if "repro_episode" not in info:
                    continue
                ep = info["repro_episode"]
                row = {
                    "episode": state["episode"],
                    "env_steps": self.num_timesteps,
                    "return": float(ep["r"]),
                    "length": int(ep["l"]),
                    "wall_time_s": time.perf_counter() - t0,
                }
                if self.num_timesteps >= state["next_eval"]:
                    state["next_eval"] += cfg.eval_every_steps
                    state["final"] = evaluate(SB3Controller(self.model, cfg.algo), eval_env, eval_seeds)
                    row.update(state["final"])
                with log_path.open("a") as f:
                    f.write(json.dumps(row) + "\n")
                state["episode"] += 1
            return True

    if log_path.exists():
        log_path.unlink()
    model.learn(total_timesteps=cfg.total_steps, callback=Logger(), progress_bar=progress)
    final = evaluate(SB3Controller(model, cfg.algo), eval_env, eval_seeds)
    wall = time.perf_counter() - t0
    save_tensors({"policy": model.policy.state_dict()}, out_dir / "policy_final.pt")
    import stable_baselines3

    write_json(
        {
            "algo": cfg.algo,
            "library": f"stable-baselines3 {stable_baselines3.__version__}",
            "seed": seed,
            "git_commit": git_commit(),
            "command": command,
            "train_config": cfg.model_dump(),
            "env_config": env_cfg.model_dump(),
            "wall_time_s": wall,
            "episodes": state["episode"],
            "env_steps": cfg.total_steps,
            "final": final,
            "eval_seeds": eval_seeds,
            "eval_max_speed": cfg.eval_max_speed,
        },
        out_dir / "policy.json",
    )
    return TrainResult(out_dir, state["episode"], cfg.total_steps, wall, final["eval_return"], final)
