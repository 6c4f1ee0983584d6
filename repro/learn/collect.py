"""Collection: acting in the env (one or K pairs at once), the update schedule, and evaluation episodes.

Gradient updates interleave with environment steps at ``updates_per_step`` after
``warmup_steps`` of uniform random actions (:class:`UpdateSchedule`); both collectors pay the
update debt per collected transition, so one pair and K pairs follow the same schedule.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from repro.config import TrainConfig
from repro.io import ConfigError
from repro.learn.sac import SACAgent
from repro.learn.state import TrainState


@dataclass(frozen=True)
class UpdateSchedule:
    """When and how the agent learns: warm-up, update ratio and the sequence sampling."""

    warmup_steps: int
    updates_per_step: float
    batch_size: int
    seq_len: int
    burn_in: int
    from_start: bool

    @classmethod
    def of(cls, cfg: TrainConfig, recurrent: bool) -> UpdateSchedule:
        seq_len, burn_in = (cfg.seq_len, cfg.burn_in) if recurrent else (1, 0)
        return cls(
            cfg.warmup_steps, cfg.updates_per_step, cfg.batch_size, seq_len, burn_in, cfg.whole_episodes and recurrent
        )


def choose_action(state: TrainState, obs: np.ndarray, warmup_steps: int) -> np.ndarray:
    """Actions for a batch (K, obs) of parallel episodes (or one observation): uniform random during
    warm-up (the agent still steps, so (h, c) and the previous action stay consistent), else policy samples."""
    if state.env_steps < warmup_steps:
        obs = np.asarray(obs)
        shape = (state.agent.act_dim,) if obs.ndim == 1 else (len(obs), state.agent.act_dim)
        action = state.rng.uniform(-1, 1, shape).astype(np.float32)
        state.agent.act(obs, deterministic=False)
        state.agent.override_last_action(action)
        return action
    return state.agent.act(obs, deterministic=False)


def run_updates(state: TrainState, sched: UpdateSchedule) -> None:
    """Pay the update debt accrued by one env step: ``updates_per_step`` gradient steps on average."""
    if state.env_steps < sched.warmup_steps or len(state.buffer) == 0:
        return
    state.update_debt += sched.updates_per_step
    while state.update_debt >= 1.0:
        _update_once(state, sched)
        state.update_debt -= 1.0


def _update_once(state: TrainState, sched: UpdateSchedule) -> None:
    batch = state.buffer.sample(sched.batch_size, sched.seq_len, sched.burn_in, state.rng, from_start=sched.from_start)
    state.last_update = state.agent.update(batch)


def accrue_updates(state: TrainState, sched: UpdateSchedule, steps_before: int) -> None:
    """Collection in workers: add the debt that the transitions collected since ``steps_before`` owe -- what
    :func:`run_updates` would have added per transition (none before the warm-up ends or while the buffer is empty)."""
    if len(state.buffer) == 0:
        return
    state.update_debt += sched.updates_per_step * max(0, state.env_steps - max(steps_before, sched.warmup_steps - 1))


def pay_owed_updates(state: TrainState, sched: UpdateSchedule) -> None:
    """Collection in workers, the round's learning: the whole gradient steps of the accrued debt (the fraction
    stays for the next round)."""
    n = int(state.update_debt)
    state.update_debt -= n
    for _ in range(n):
        _update_once(state, sched)


@dataclass
class CollectedEpisode:
    obs: np.ndarray
    act: np.ndarray
    rew: np.ndarray
    terminated: bool
    seconds: float
    condition: dict | None = None  # the episode's drawn condition (randomised training), logged with it


def _stored_obs(env, agent: SACAgent) -> Callable[[np.ndarray], np.ndarray]:
    """What the buffer keeps of an observation: itself, plus the env's privileged state when the
    agent's critic reads it (an asymmetric actor-critic)."""
    if not agent.privileged_dim:
        return lambda obs: obs
    if not hasattr(env, "privileged_state"):
        raise ConfigError(f"privileged_critic: {type(env).__name__} has no privileged state (formation envs only)")
    return lambda obs: np.concatenate([np.asarray(obs, np.float32), env.privileged_state()], -1)


def collect_episode(
    env,
    state: TrainState,
    sched: UpdateSchedule,
    reset_seed: int,
    transform: Callable[[np.ndarray], np.ndarray] | None = None,
) -> CollectedEpisode:
    """One training episode on a Gymnasium env, updating the agent as it goes.

    ``transform`` maps the policy's action in [-1, 1] to the env's action (identity here;
    the Pendulum check scales it to the torque range).
    """
    t0 = time.perf_counter()
    obs, info = env.reset(seed=reset_seed)
    state.agent.reset_state()
    stored = _stored_obs(env, state.agent)
    ep_obs, ep_act, ep_rew = [stored(obs)], [], []
    while True:
        action = choose_action(state, obs, sched.warmup_steps)
        obs, reward, terminated, truncated, _ = env.step(transform(action) if transform else action)
        ep_obs.append(stored(obs))
        ep_act.append(action)
        ep_rew.append(reward)
        state.env_steps += 1
        run_updates(state, sched)
        if terminated or truncated:
            break
    return CollectedEpisode(
        np.array(ep_obs),
        np.array(ep_act),
        np.array(ep_rew, dtype=np.float64),
        bool(terminated),
        time.perf_counter() - t0,
        _randomized(env, info.get("condition")),
    )


def _randomized(env, condition: dict | None) -> dict | None:
    """The episode's condition, when the env draws one (``randomize:``); None otherwise (nothing to log)."""
    cfg = getattr(env, "cfg", None)
    return dict(condition) if condition is not None and getattr(cfg, "randomize", None) is not None else None


def collect_round(
    vec, state: TrainState, sched: UpdateSchedule, reset_seeds: list[int], inline_updates: bool = True
) -> list[CollectedEpisode]:
    """K episodes at once on a :class:`~repro.envs.formation.VecLeaderFollowerEnv` (K pairs) or a
    :class:`~repro.envs.chains.VecChainEnv` (K followers in chains), updating as it goes.

    All K streams start together; one batched actor call per step serves every pair (K hidden
    states). A pair whose episode has ended idles (its actions are ignored, its steps not counted)
    until the round ends, so a round -- and a checkpoint between rounds -- is exactly reproducible.
    Updates are paid per collected transition, as in :func:`collect_episode` (``inline_updates=False``: not here;
    a collection worker's learner pays them, ``repro.learn.collector_pool``)."""
    t0 = time.perf_counter()
    k = len(reset_seeds)
    obs = vec.reset_pairs(list(range(k)), reset_seeds)
    state.agent.reset_state(k)
    stored = _stored_obs(vec, state.agent)
    active = np.ones(k, dtype=bool)
    ep_obs = [[o] for o in stored(obs)]
    ep_act: list[list[np.ndarray]] = [[] for _ in range(k)]
    ep_rew: list[list[float]] = [[] for _ in range(k)]
    terminal = np.zeros(k, dtype=bool)
    while active.any():
        action = choose_action(state, obs, sched.warmup_steps)
        obs, reward, term, trunc, _ = vec.step(action)
        kept = stored(obs)
        for j in np.flatnonzero(active):
            ep_obs[j].append(kept[j])
            ep_act[j].append(action[j])
            ep_rew[j].append(reward[j])
            state.env_steps += 1
            if inline_updates:
                run_updates(state, sched)
            if term[j] or trunc[j]:
                active[j] = False
                terminal[j] = bool(term[j])
    dt = time.perf_counter() - t0
    core = vec.core  # stream j is the core's follower j; its condition is its tree's
    conds = [core.conditions[core.tree_of[fi]] for fi in core.followers]
    return [
        CollectedEpisode(
            np.array(ep_obs[j]),
            np.array(ep_act[j]),
            np.array(ep_rew[j], dtype=np.float64),
            bool(terminal[j]),
            dt / k,
            _randomized(vec, conds[j]),
        )
        for j in range(k)
    ]


def evaluate(controller, env, seeds: list[int], keep: list | None = None) -> dict:
    """Deterministic episodes of ``controller`` on ``env``: mean return and errors (``keep`` receives the traces)."""
    from repro.rollout import rollout

    traces = [rollout(env, controller, s) for s in seeds]
    if keep is not None:
        keep.extend(traces)
    return {
        "eval_return": float(np.mean([t.meta["episode_return"] for t in traces])),
        "eval_distance_error_m": float(np.mean([t.distance_error["follower"].mean() for t in traces])),
        "eval_angle_error_deg": float(np.rad2deg(np.mean([t.angle_error["follower"].mean() for t in traces]))),
    }
