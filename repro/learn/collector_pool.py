"""Collection in worker processes while the main process learns (``TrainConfig.collect_workers``).

One round, with ``W`` workers and ``K`` pairs (the actor-learner split of Horgan et al. 2018, on one machine)::

    main:    send each worker the actor's weights, the env-step count, its K/W reset seeds, its random streams
    workers: play their K/W pairs for one round with that actor (one batched actor call per step, as
             collect_round) -- each in its own process, on its own core
    main:    meanwhile, take the gradient steps that the earlier rounds' transitions owe
    main:    receive the episodes and the workers' advanced random streams; the buffer gains the round

Learning in the main process while it also stepped the envs (a learner *thread*) was measured first: the GIL
serialised the two (110 % CPU, no faster than the in-process loop), hence processes.

The learner never trains on the round in flight (one round of policy lag), and every random draw of a worker comes
from streams the main process holds and checkpoints (:attr:`TrainState.collector_rngs`), so a run is bit-identical
whatever the processes' timing, and a resumed run equals one that was never stopped. A round's own updates are paid
during the next round, so the last round's share is never taken (1 round in ``total_steps / (K x episode length)``).
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from repro.config import EnvConfig, TrainConfig
from repro.io import ConfigError
from repro.learn.buffer import EpisodeReplayBuffer
from repro.learn.collect import UpdateSchedule, collect_round
from repro.learn.state import TrainState, make_agent


def collection_scene(cfg: TrainConfig, env_cfg: EnvConfig, num_pairs: int, composer=None):
    """The vectorised scene a config collects in -- ``num_pairs`` leader-follower pairs, or the config's chains --
    wrapped for a residual or for extra actor inputs; and the observation size the actor reads there (None: the
    single-pair env's)."""
    from repro.envs.chains import VecChainEnv
    from repro.envs.formation import VecLeaderFollowerEnv

    topology = cfg.chains.topology if cfg.chains else "predecessor"
    vec: Any
    if cfg.chains:
        vec = VecChainEnv(env_cfg, cfg.chains.depths, topology, cfg.chains.string_penalty, cfg.chains.follower_share)
    else:
        vec = VecLeaderFollowerEnv(env_cfg, num_pairs) if num_pairs > 1 or cfg.collect_workers else None
    if cfg.residual:  # the actor learns a residual on a classical base: it acts on (and reads) the composed scene
        from repro.learn.residual import ResidualVecEnv

        if vec is None:
            raise ConfigError("residual: a residual policy trains on num_envs > 1 leader-follower pairs, or in chains")
        if composer is None:
            raise ConfigError(
                f"residual: training a residual on {cfg.residual.base} needs its base: "
                "pass composer= (repro train builds it with repro.control.factory.make_composer)"
            )
        vec = ResidualVecEnv(vec, [composer() for _ in range(vec.num_pairs)])
        return vec, vec.obs_dim
    if cfg.actor_inputs:  # the actor reads more than Eq. (9): each pair's inputs are built beside it
        from repro.learn.actor_inputs import AugmentedVecEnv

        if vec is None or cfg.chains or composer is None:
            raise ConfigError(
                "actor_inputs: trains on num_envs > 1 leader-follower pairs (no chains), with composer= "
                "(repro train builds it with repro.control.factory.composer_factory)"
            )
        vec = AugmentedVecEnv(vec, [composer() for _ in range(vec.num_pairs)])
        return vec, vec.obs_dim
    return vec, None


@dataclass(frozen=True)
class WorkerSpec:
    """What a worker builds its scene and its acting agent from (all of it picklable: the process is spawned)."""

    cfg: TrainConfig
    env_cfg: EnvConfig
    seed: int
    pairs: int
    act_dim: int
    privileged_dim: int
    composer: object = None  # a picklable factory (repro.control.factory.composer_factory), or None


def _worker(conn, spec: WorkerSpec) -> None:
    """A worker's life: build the scene, report its observation size, then collect one round per request."""
    torch.set_num_threads(1)
    try:
        vec, obs_dim = collection_scene(spec.cfg, spec.env_cfg, spec.pairs, spec.composer)
        obs_dim = obs_dim or vec.single_observation_space.shape[0]
        # an agent to act with: the learner's actor, its weights sent with every round; the state's rng (warm-up
        # actions)
        # and torch's global generator (exploration noise) are set from the round's streams, and nothing else draws
        agent = make_agent(spec.cfg, spec.seed, obs_dim, spec.act_dim, spec.privileged_dim, acting_only=True)
        state = TrainState(agent, EpisodeReplayBuffer(1, agent.stored_obs_dim, spec.act_dim), np.random.default_rng(0))
        sched = UpdateSchedule.of(spec.cfg, state.agent.recurrent)
        conn.send(("ready", obs_dim))
        while True:
            msg = conn.recv()
            if msg is None:
                return
            weights, env_steps, seeds, rngs = msg
            state.agent.actor.load_state_dict(weights)
            state.env_steps = env_steps
            state.rng.bit_generator.state = rngs["np"]
            torch.set_rng_state(rngs["torch"])
            episodes = collect_round(vec, state, sched, seeds, inline_updates=False)
            conn.send(
                (
                    "round",
                    episodes,
                    state.env_steps - env_steps,
                    {"np": state.rng.bit_generator.state, "torch": torch.get_rng_state()},
                )
            )
    except KeyboardInterrupt:
        return
    except BaseException as e:  # reported to the main process, which raises it there
        conn.send(("error", f"{type(e).__name__}: {e}"))


class CollectorPool:
    """``W`` worker processes sharing the config's ``num_envs`` pairs; :meth:`start_round` / :meth:`finish_round`
    bracket the learner's work of a round."""

    def __init__(
        self, cfg: TrainConfig, env_cfg: EnvConfig, seed: int, act_dim: int, privileged_dim: int, composer=None
    ):
        w = cfg.collect_workers
        self.num_pairs, self.per_worker = cfg.num_envs, cfg.num_envs // w
        ctx = mp.get_context("spawn")
        self.conns, self.procs = [], []
        spec = WorkerSpec(cfg, env_cfg, seed, self.per_worker, act_dim, privileged_dim, composer)
        for i in range(w):
            here, there = ctx.Pipe()
            p = ctx.Process(target=_worker, args=(there, spec), name=f"collector-{i}", daemon=True)
            p.start()
            self.conns.append(here)
            self.procs.append(p)

    def wait_ready(self) -> int:
        """Block until every worker has built its scene; the actor's observation size."""
        dims = {self._recv(c)[1] for c in self.conns}
        if len(dims) != 1:
            raise RuntimeError(f"collection workers disagree on the observation size: {sorted(dims)}")
        return dims.pop()

    def _recv(self, conn):
        try:
            msg = conn.recv()
        except EOFError:  # the worker died without a word (killed, out of memory, or a script without a main guard)
            codes = [p.exitcode for p in self.procs]
            self.close()
            raise RuntimeError(
                f"a collection worker exited unexpectedly (exit codes {codes}); a script that calls "
                "repro.learn.train.train with collect_workers must guard it with if __name__ == '__main__'"
            ) from None
        if msg[0] == "error":
            self.close()
            raise RuntimeError(f"a collection worker failed: {msg[1]}")
        return msg

    def start_round(self, state: TrainState, seeds: list[int]) -> None:
        weights = {k: v.detach().clone() for k, v in state.agent.actor.state_dict().items()}
        n = self.per_worker
        assert state.collector_rngs is not None  # set by the pool's first round
        for i, conn in enumerate(self.conns):
            conn.send((weights, state.env_steps, seeds[i * n : (i + 1) * n], state.collector_rngs[i]))

    def finish_round(self, state: TrainState) -> list:
        """The round's episodes in pair order; advances the state's env-step count and the workers' streams."""
        episodes, steps = [], 0
        assert state.collector_rngs is not None
        for i, conn in enumerate(self.conns):
            _, eps, n, rngs = self._recv(conn)
            episodes += eps
            steps += n
            state.collector_rngs[i] = rngs
        state.env_steps += steps
        return episodes

    def close(self) -> None:
        for conn in self.conns:
            with contextlib.suppress(BrokenPipeError, OSError):
                conn.send(None)
        for p in self.procs:  # a worker holds nothing to flush: it need not wait for its interpreter's teardown
            p.join(timeout=0.2)
            if p.is_alive():
                p.terminate()
                p.join(timeout=5)
        self.conns, self.procs = [], []
