"""Learner checks on a standard POMDP (``repro check pendulum-p|pendulum-v``).

Gymnasium's Pendulum-v1 behind an observation mask, the classic recurrent-RL benchmark
(Heess et al. 2015; Ni et al. 2022, "pomdp-baselines"):

- ``pendulum-p``: only (cos th, sin th) is observed; the angular velocity must be inferred
  from consecutive observations;
- ``pendulum-v``: only th_dot is observed; the angle must be integrated.

The check trains with the *same* code as the formation training (:class:`SACAgent`,
:class:`EpisodeReplayBuffer`, :func:`collect_episode`, :func:`run_updates`), on a per-task
config (``configs/checks/pendulum.yaml``: pomdp-baselines tunes gamma per task too). Returns:
random policy about -1,200, fully observed SAC about -150; the bar is >= -300.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch

from repro import registry
from repro.config import TrainConfig, episode_seed, load_train_config
from repro.io import write_json
from repro.learn.collect import UpdateSchedule, collect_episode
from repro.learn.state import TrainState

TASKS = {"pendulum-p": (0, 1), "pendulum-v": (2,)}  # kept observation indices of Pendulum-v1's (cos, sin, th_dot)
# the registry's trained controllers (their inputs: what the actor and the critic read), plus one check-only form
CHECK_ONLY = {"rsac_critic_prev_action": {"algo": "rsac", "critic_prev_action": True}}
ALGOS = tuple(n for n in registry.trainable() if registry.get(n).learned) + tuple(CHECK_ONLY)
EVAL_SEED_BASE = 10_000
FULL_STATE_DIM = 3  # (cos th, sin th, th_dot): what an asymmetric critic reads (MaskedObservation.privileged_state)


class MaskedObservation(gym.ObservationWrapper):
    """Keep only ``keep`` of the observation's components."""

    def __init__(self, env: gym.Env, keep: tuple[int, ...]):
        super().__init__(env)
        self.keep = np.array(keep)
        box = env.observation_space
        assert isinstance(box, gym.spaces.Box)
        self.observation_space = gym.spaces.Box(box.low[self.keep], box.high[self.keep], dtype=np.float32)

    def observation(self, obs):
        return np.asarray(obs, np.float32)[self.keep]

    def privileged_state(self) -> np.ndarray:
        """The full (cos th, sin th, th_dot) of the current state: what an asymmetric critic reads."""
        th, thdot = self.env.unwrapped.state  # type: ignore[attr-defined]  # gymnasium's PendulumEnv keeps it there
        return np.array([np.cos(th), np.sin(th), thdot], np.float32)


def make_task(task: str) -> gym.Env:
    return MaskedObservation(gym.make("Pendulum-v1"), TASKS[task])


def algo_config(base: TrainConfig, algo: str) -> TrainConfig:
    """The check's config for ``algo``: the check's hyperparameters with ``algo``'s inputs and network kind."""
    if algo in CHECK_ONLY:
        return base.model_copy(update=CHECK_ONLY[algo])
    tc = load_train_config(registry.get(algo).train_path)
    upd: dict[str, Any] = {
        "algo": tc.algo,
        "prev_action": tc.prev_action,
        "critic_prev_action": tc.critic_prev_action,
        "privileged_critic": tc.privileged_critic,
        "critic_memory": tc.critic_memory,
    }
    if tc.algo == "sac":
        upd["batch_size"] = max(base.batch_size, 64)  # single transitions: the paper's batch 64
    return base.model_copy(update=upd)


def evaluate_agent(agent, env: gym.Env, episodes: int, max_torque: float) -> float:
    """Mean deterministic return over ``episodes`` fixed seeds."""
    rets = []
    for k in range(episodes):
        o, _ = env.reset(seed=EVAL_SEED_BASE + k)
        agent.reset_state()
        total, done = 0.0, False
        while not done:
            o, r, term, trunc, _ = env.step(max_torque * agent.act(o, deterministic=True))
            total += float(r)
            done = term or trunc
        rets.append(total)
    agent.actor.train()
    return float(np.mean(rets))


def run_check(
    task: str,
    algo: str,
    cfg: TrainConfig,
    seed: int,
    out: Path,
    steps: int | None = None,
    eval_every: int = 5000,
    eval_episodes: int = 10,
    progress: bool = True,
) -> dict:
    torch.set_num_threads(cfg.torch_threads)
    cfg = algo_config(cfg, algo)
    total = int(steps or cfg.total_steps)
    env, eval_env = make_task(task), make_task(task)
    obs_space, act_space = env.observation_space, env.action_space
    assert isinstance(obs_space, gym.spaces.Box) and isinstance(act_space, gym.spaces.Box)
    max_torque = float(act_space.high[0])
    state = TrainState.fresh(
        cfg,
        seed,
        obs_space.shape[0],
        act_space.shape[0],
        privileged_dim=FULL_STATE_DIM if cfg.privileged_critic else 0,
    )
    sched = UpdateSchedule.of(cfg, state.agent.recurrent)
    evals: list[dict] = []
    t0 = time.perf_counter()
    next_eval = eval_every
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    with Progress(
        TextColumn(f"[bold]{task} {algo} seed {seed}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("eval {task.fields[ret]:7.0f}"),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
        disable=not progress,
    ) as bar:
        bt = bar.add_task("check", total=total, ret=float("nan"))
        while state.env_steps < total:
            ep = collect_episode(
                env, state, sched, reset_seed=episode_seed(seed, state.episode), transform=lambda a: max_torque * a
            )
            state.buffer.add(ep.obs, ep.act, ep.rew, ep.terminated)
            state.episode += 1
            if state.env_steps >= next_eval or state.env_steps >= total:
                next_eval += eval_every
                ret = evaluate_agent(state.agent, eval_env, eval_episodes, max_torque)
                evals.append(
                    {
                        "env_steps": state.env_steps,
                        "return": ret,
                        "wall_time_s": time.perf_counter() - t0,
                        "alpha": state.last_update.get("alpha"),
                        "entropy": state.last_update.get("entropy"),
                    }
                )
                bar.update(bt, ret=ret)
            bar.update(bt, completed=state.env_steps)
    summary = {
        "task": task,
        "algo": algo,
        "seed": seed,
        "env_steps": state.env_steps,
        "final_eval_return": evals[-1]["return"],
        "eval_returns": evals,
        "eval_episodes": eval_episodes,
        "updates": state.agent.updates,
        "config": cfg.model_dump(),
    }
    out = Path(out)
    write_json(summary, out / "summary.json")
    timing = {"wall_time_s": time.perf_counter() - t0}
    write_json(timing, out / "timing.json")
    return summary
