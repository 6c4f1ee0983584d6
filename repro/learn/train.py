"""Training loop for RSAC and SAC-MLP (``repro train rsac|sac``), CleanRL style, in the spirit of SB3's
collect / train split: the loop only collects rounds, stores them and hands each episode to a
:class:`RunLog` (log line, evaluation, checkpoint, metadata).

The loop, at a glance (``train``)::

    run = open_run(cfg, env_cfg, seed, out_dir, ...)            # envs, state (fresh or resume.pt), metadata
    while run.state.env_steps < total_steps:
        for episode in collect(run):                            # acts, steps, and updates as it goes
            run.state.buffer.add(episode)
            run.log.episode(episode, last=...)                  # log line; evaluate + checkpoint when due
    run.log.finish()                                            # final policy.json

With ``collect_workers`` (``repro.learn.collector_pool``) a round is collected by worker processes while this one
takes the gradient steps the earlier rounds owe; the loop above is unchanged.

Every episode is motion-augmented (random leader mode and speeds, random desired bearing,
random start offset; under ``randomize:`` a random condition too). Acting carries (h, c) across
the episode and zeroes it at each reset. Writes, under ``out_dir``:

- ``log.jsonl``      one line per episode (return, losses, alpha, grad norms, steps/s, wall time,
                     threads; the drawn condition under ``randomize:``) plus ``eval_*`` fields every
                     ``eval_every_steps`` env steps;
- ``policy_best.pt`` / ``policy_final.pt`` actor weights (best on the fixed eval seeds, last; with ``select_on:
                     tuning_seeds`` the best of every evaluation's actor on the held-out tuning seeds, chosen after
                     the last: :meth:`RunLog.select`);
- ``policy.json``    architecture, configs, seed, commit, wall time, final metrics, command;
- ``resume.pt``      full state (networks, optimisers, buffer, RNGs) for ``--resume``, saved at each evaluation.

An output folder that already holds a run is refused unless ``resume`` finds its
``resume.pt`` or ``force`` is given (:func:`~repro.learn.run_folder.check_out_dir`); a log is never deleted.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from repro.config import EnvConfig, TrainConfig, episode_seed, eval_env_config
from repro.io import OutputError, clean_stale_temp, folder_lock, read_json, write_json
from repro.learn.collect import (
    UpdateSchedule,
    accrue_updates,
    collect_episode,
    collect_round,
    evaluate,
    pay_owed_updates,
)
from repro.learn.collector_pool import CollectorPool, collection_scene
from repro.learn.run_folder import RUN_FILES, check_out_dir, keep_log_before, last_eval, policy_metadata, save_tensors
from repro.learn.state import TrainState
from repro.rollout import EVAL_ROLLOUTS, save_eval_rollouts

EVAL_SEEDS_BASE = 900_000  # training-time evaluation seeds; experiments use their own seed lists
CANDIDATE = "policy_step{steps}.pt"  # select_on: tuning_seeds: each evaluation's actor, kept until the selection


@dataclass
class TrainResult:
    out_dir: Path
    episodes: int
    env_steps: int
    wall_time_s: float
    best_eval_return: float
    final_eval: dict


def free_cores(sample_s: float = 0.3) -> float:
    """Cores of this process's CPU set not busy right now: the sum over them of (1 - busy fraction),
    measured over ``sample_s`` seconds."""
    import os

    import psutil

    mine = sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else list(range(os.cpu_count() or 1))
    busy = psutil.cpu_percent(interval=sample_s, percpu=True)
    return float(sum(1.0 - busy[i] / 100.0 for i in mine if i < len(busy)))


def choose_threads(requested: int, free: float) -> int:
    """Gradient threads for a training that asks for ``requested`` when ``free`` cores are idle.

    More threads than idle cores make every thread wait for a busy one at each op (a two-thread
    gradient step beside another busy process ran about 20x slower than alone), so a run takes
    the idle cores it finds, at least one, at most what it asks for."""
    return max(1, min(int(requested), int(np.floor(free + 0.25))))


# ----------------------------------------------------------------------------- a run
@dataclass
class Run:
    """One training run's live parts: config, envs, learner state, schedule, and its log/checkpoint writer."""

    cfg: TrainConfig
    seed: int
    out_dir: Path
    env: object
    vec: Any  # CollectorPool | VecLeaderFollowerEnv | VecChainEnv | a wrapped one | None
    state: TrainState
    sched: UpdateSchedule
    log: RunLog


def open_run(
    cfg: TrainConfig,
    env_cfg: EnvConfig,
    seed: int,
    out_dir: Path,
    resuming: bool,
    command: str,
    threads: int,
    composer=None,
) -> Run:
    """Build the envs and the learner state (fresh, or from ``resume.pt``); prepare the log. ``composer``: for a
    ``residual:`` config, a callable returning a new :class:`~repro.learn.residual.ResidualComposer` (one per pair,
    and one for the evaluations)."""
    from repro.envs.leader_follower import LeaderFollowerEnv

    topology = cfg.chains.topology if cfg.chains else "predecessor"
    env = LeaderFollowerEnv(env_cfg, topology=topology)
    obs_dim, act_dim = env.observation_space.shape[0], env.action_space.shape[0]
    if cfg.collect_workers:  # the workers build the scene (in parallel with the rest of this set-up)
        vec = CollectorPool(cfg, env_cfg, seed, act_dim, env.privileged_dim, composer)
    else:
        vec, wrapped_dim = collection_scene(cfg, env_cfg, cfg.num_envs, composer)
        obs_dim = wrapped_dim or obs_dim
    try:
        # evaluated (and the best checkpoint chosen) on one pair at eval_max_speed, whatever the collection scene
        eval_env = LeaderFollowerEnv(eval_env_config(env_cfg), max_speed=cfg.eval_max_speed, topology=topology)
        if cfg.collect_workers:
            obs_dim = vec.wait_ready()
        state = TrainState.fresh(cfg, seed, obs_dim, act_dim, privileged_dim=env.privileged_dim)
        meta = policy_metadata(cfg, env_cfg, seed, state.agent, command)
        if cfg.residual and composer is not None:  # the run pins its base: the full text of its config files
            meta["residual_base"] = composer().base_pin
        log = RunLog(cfg, out_dir, state, meta, eval_env, threads, composer)
        if resuming:
            log.resume()
        else:  # a fresh start: an empty folder, --force, or a run killed before its first checkpoint
            for f in [*RUN_FILES, *(p.name for p in out_dir.glob(CANDIDATE.format(steps="*")))]:
                (out_dir / f).unlink(missing_ok=True)
    except BaseException:
        if isinstance(vec, CollectorPool):
            vec.close()
        raise
    return Run(cfg, seed, out_dir, env, vec, state, UpdateSchedule.of(cfg, state.agent.recurrent), log)


def collect(run: Run) -> list:
    """One round: an episode per stream of the collection scene (K pairs or the chains' followers), or one
    episode; seeds follow the episode count. With ``collect_workers`` the workers collect the round
    (:class:`~repro.learn.collector_pool.CollectorPool`) while this process takes the gradient steps the earlier
    rounds' transitions owe."""
    streams = run.vec.num_pairs if run.vec is not None else 1
    seeds = [episode_seed(run.seed, run.state.episode + j) for j in range(streams)]
    if run.vec is None:
        return [collect_episode(run.env, run.state, run.sched, reset_seed=seeds[0])]
    if not isinstance(run.vec, CollectorPool):
        return collect_round(run.vec, run.state, run.sched, seeds)
    st, before = run.state, run.state.env_steps
    run.vec.start_round(st, seeds)  # the workers act with the actor as the earlier rounds' updates left it
    pay_owed_updates(st, run.sched)  # meanwhile, learn
    batch = run.vec.finish_round(st)
    # what this round's transitions owe is paid during the next round: the last round's share is never taken (one
    # round in total_steps / (num_envs x episode length)), so that a run resumed at a checkpoint equals one that was not
    accrue_updates(st, run.sched, before)
    return batch


@dataclass
class RunLog:
    """Per-episode log lines, evaluations, checkpoints and the run's metadata (``policy.json``)."""

    cfg: TrainConfig
    out_dir: Path
    state: TrainState
    meta: dict
    eval_env: object
    threads: int
    composer: Any = None  # a residual's composer factory (its base built from the nominal figures), or the
    # actor inputs' factory of an ``actor_inputs`` config
    final_eval: dict = field(default_factory=dict)
    t_start: float = field(default_factory=time.perf_counter)
    wall_before: float = 0.0
    evaluated_at: int = 0  # env steps of the last evaluation (or of the start): the next is due a period later

    @property
    def path(self) -> Path:
        return self.out_dir / "log.jsonl"

    @property
    def eval_seeds(self) -> list[int]:
        return [EVAL_SEEDS_BASE + i for i in range(self.cfg.eval_episodes)]

    def resume(self) -> None:
        st, cfg = self.state, self.cfg
        st.load(self.out_dir / "resume.pt")
        if st.env_steps >= cfg.total_steps:
            done = (
                read_json(self.out_dir / "policy.json", OutputError) if (self.out_dir / "policy.json").is_file() else {}
            )
            # a run stopped in its selection (select_on: every evaluated actor still kept) resumes into it
            pending = cfg.select_on != "training_eval" and any(self.out_dir.glob(CANDIDATE.format(steps="*")))
            if done.get("complete") and done.get("env_steps") == st.env_steps and not pending:  # leave a finished run
                raise OutputError(
                    f"{self.out_dir}: --resume: the run is complete ({st.env_steps} env steps >= total_steps "
                    f"{cfg.total_steps}); nothing to resume: pass a larger --steps, or --force"
                )
            # killed after the last checkpoint but before the final metadata (or in the selection): the loop has
            # nothing left to run
            self.final_eval = last_eval(self.path)
        if st.best_meta is not None:
            self.meta["best"] = st.best_meta
        keep_log_before(self.path, st.episode)
        self.wall_before, self.t_start, self.evaluated_at = st.wall_time_s, time.perf_counter(), st.env_steps

    def _wall(self) -> float:
        return self.wall_before + time.perf_counter() - self.t_start

    def _eval_due(self) -> bool:
        every, steps = self.cfg.eval_every_steps, self.state.env_steps
        return steps // every > self.evaluated_at // every or steps >= self.cfg.total_steps

    def episode(self, ep, last_of_round: bool) -> dict:
        """Log one stored episode; between rounds, evaluate and checkpoint when due. Returns the log row."""
        st = self.state
        st.wall_time_s = self._wall()
        row = {
            "episode": st.episode,
            "env_steps": st.env_steps,
            "return": float(np.sum(ep.rew)),
            "length": len(ep.rew),
            "terminated": ep.terminated,
            "updates": st.agent.updates,
            "steps_per_s": len(ep.rew) / ep.seconds,
            "wall_time_s": st.wall_time_s,
            "torch_threads": self.threads,
            **st.last_update,
        }
        if ep.condition is not None:
            row["condition"] = ep.condition
        evaluated = last_of_round and self._eval_due()
        if evaluated:
            row.update(self._evaluate())
        with self.path.open("a") as f:
            f.write(json.dumps(row) + "\n")
        st.episode += 1
        if evaluated:
            st.save(self.out_dir / "resume.pt")
            self._write_meta(complete=st.env_steps >= self.cfg.total_steps)  # partial runs are loadable too
        return row

    def _evaluate(self) -> dict:
        """The deployed controller class, on the live actor: evaluation sees what a user will load."""
        from repro.learn.policy import PolicyController

        st, agent = self.state, self.state.agent
        self.evaluated_at = st.env_steps
        kept: list = []
        controller: Any = PolicyController(agent.actor, self.cfg.algo, agent.act_dim, agent.prev_action)
        if self.cfg.residual:  # the deployed composition: base + bounded residual of the live actor
            from repro.learn.residual import ResidualController

            controller = ResidualController(self.composer(), controller)
        elif self.cfg.actor_inputs:  # the deployed actor with its extra inputs
            from repro.learn.actor_inputs import AugmentedController

            controller = AugmentedController(self.composer(), controller)
        self.final_eval = evaluate(controller, self.eval_env, self.eval_seeds, keep=kept)
        agent.actor.train()
        save_eval_rollouts(self.out_dir / EVAL_ROLLOUTS, st.env_steps, kept)
        save_tensors({"actor": agent.actor.state_dict()}, self.out_dir / "policy_final.pt")
        if self.cfg.select_on != "training_eval":  # kept for the selection after the last evaluation
            save_tensors({"actor": agent.actor.state_dict()}, self.out_dir / CANDIDATE.format(steps=st.env_steps))
        if self.final_eval["eval_return"] > st.best:
            st.best = self.final_eval["eval_return"]
            save_tensors({"actor": agent.actor.state_dict()}, self.out_dir / "policy_best.pt")
            st.best_meta = self.meta["best"] = {"episode": st.episode, **self.final_eval}
        return self.final_eval

    def select(self, score) -> None:
        """``select_on: tuning_seeds``: score every kept evaluation's actor (``score``: a list of weights files -> their
        mean distance errors [m] on the tuning seeds, ``repro.experiments.validate``), copy the lowest to
        ``policy_best.pt`` (the earliest on a tie) and delete the candidates. A run that evaluated once keeps that
        actor unscored."""
        found = {int(f.stem.removeprefix("policy_step")): f for f in self.out_dir.glob(CANDIDATE.format(steps="*"))}
        if not found:
            raise OutputError(
                f"{self.out_dir}: select_on: {self.cfg.select_on}, but no evaluated actor "
                f"({CANDIDATE.format(steps='N')}) was kept: the run evaluated nothing"
            )
        steps, files = zip(*sorted(found.items()), strict=True)
        # one evaluation (a smoke run's budget): nothing to choose between, so nothing is scored
        rows = list(score(list(files))) if len(files) > 1 else []
        errors = [float(r["score"]) if isinstance(r, dict) else float(r) for r in rows]
        k = choose_candidate(rows, self.cfg.select_not_above_base)
        save_tensors(torch.load(files[k], map_location="cpu", weights_only=True), self.out_dir / "policy_best.pt")
        self.state.best_meta = self.meta["best"] = {
            "env_steps": steps[k],
            "selected_on": self.cfg.select_on,
            "validation_distance_m": errors[k] if errors else None,
            # no errors when one actor was kept unscored: then no candidates
            "candidates": dict(zip(steps, errors, strict=True)) if errors else {},
        }
        if rows and isinstance(rows[0], dict):  # the scorer's detail: what each candidate scored per condition
            self.meta["best"].update(
                {
                    "score": self.cfg.select_score if self.cfg.select_on == "tuning_seeds" else "mean_time_to_form_s",
                    "validation_distance_m": rows[k]["mean_distance_m"],
                    "candidate_rows": dict(zip(steps, rows, strict=True)),
                }
            )
            if self.cfg.select_not_above_base:
                self.meta["best"]["not_above_base"] = [
                    s for s, r in zip(steps, rows, strict=True) if worst_ratio_to_base(r) <= 1.0
                ]
        for f in files:
            f.unlink()

    def _write_meta(self, complete: bool, final: bool = False) -> None:
        st = self.state
        self.meta.update(
            {
                "wall_time_s": st.wall_time_s,
                "episodes": st.episode,
                "env_steps": st.env_steps,
                "updates": st.agent.updates,
                "final": self.final_eval,
                "complete": complete,
            }
        )
        if final:
            self.meta.update({"eval_seeds": self.eval_seeds, "eval_max_speed": self.cfg.eval_max_speed})
        write_json(self.meta, self.out_dir / "policy.json")

    def finish(self) -> TrainResult:
        self.state.wall_time_s = self._wall()
        self._write_meta(complete=True, final=True)
        st = self.state
        return TrainResult(self.out_dir, st.episode, st.env_steps, st.wall_time_s, st.best, self.final_eval)


def worst_ratio_to_base(row: dict) -> float:
    """A scored candidate's largest error over its base alone's, over the selection conditions (``ratio_to_base``
    rows)."""
    return max(v / row["base_conditions"][c] for c, v in row["conditions"].items())


def choose_candidate(rows: list, not_above_base: bool = False) -> int:
    """Which scored candidate becomes ``policy_best.pt``: the lowest score (the earliest on a tie); with
    ``not_above_base`` (``select_not_above_base``), the lowest among those at or below their base alone at every
    condition, or, when none is, the one whose worst condition is the least above it. No rows: the only one, 0."""
    if not rows:
        return 0
    errors = [float(r["score"]) if isinstance(r, dict) else float(r) for r in rows]
    if not not_above_base:
        return int(np.argmin(errors))
    worst = [worst_ratio_to_base(r) for r in rows]
    ok = [i for i, w in enumerate(worst) if w <= 1.0]
    return min(ok, key=lambda i: errors[i]) if ok else int(np.argmin(worst))


# ----------------------------------------------------------------------------- the loop
def train(
    cfg: TrainConfig,
    env_cfg: EnvConfig,
    seed: int,
    out_dir: Path,
    resume: bool = False,
    progress: bool = True,
    command: str = "",
    force: bool = False,
    composer=None,
    select=None,
) -> TrainResult:
    """Train ``cfg`` in ``env_cfg``; ``composer`` (residual configs only): a callable making a
    :class:`~repro.learn.residual.ResidualComposer` over the config's base (``repro.control.factory.composer_factory``);
    ``select`` (``select_on: tuning_seeds`` only): weights files -> mean distance errors, see :meth:`RunLog.select`."""
    if cfg.select_on != "training_eval" and select is None:
        raise ValueError(f"select_on: {cfg.select_on} needs a select callable (repro train passes the validation's)")
    threads = cfg.torch_threads if cfg.torch_threads == 1 else choose_threads(cfg.torch_threads, free_cores())
    torch.set_num_threads(threads)
    if threads != cfg.torch_threads:
        print(
            f"[train] {threads} gradient thread(s), not the config's {cfg.torch_threads}: the other cores are busy",
            flush=True,
        )
    out_dir = Path(out_dir)
    resuming = check_out_dir(out_dir, resume, force)
    with folder_lock(out_dir, "training run"):
        clean_stale_temp(out_dir)
        run = open_run(cfg, env_cfg, seed, out_dir, resuming, command, threads, composer)
        bar = _progress(progress, cfg, seed, run.state.env_steps)
        try:
            while run.state.env_steps < cfg.total_steps:
                batch = collect(run)
                for n, ep in enumerate(batch):
                    run.state.buffer.add(ep.obs, ep.act, ep.rew, ep.terminated)
                    row = run.log.episode(ep, last_of_round=n == len(batch) - 1)  # evaluate only between rounds
                    if bar:
                        bar.update(
                            bar.task_ids[0], completed=run.state.env_steps, ret=row["return"], sps=row["steps_per_s"]
                        )
        finally:
            if bar:
                bar.stop()
            if isinstance(run.vec, CollectorPool):
                run.vec.close()
        if cfg.select_on != "training_eval":  # the collection's processes are gone: the validation has the cores
            run.log.select(select)
        return run.log.finish()


def _progress(enabled: bool, cfg: TrainConfig, seed: int, done: int):
    """A started rich progress bar (ETA, return, steps/s) with one task, or None."""
    if not enabled:
        return None
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    bar = Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("return {task.fields[ret]:7.1f}"),
        TextColumn("{task.fields[sps]:6.0f} steps/s"),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
    )
    bar.add_task(f"{cfg.algo} seed {seed}", total=cfg.total_steps, completed=done, ret=float("nan"), sps=0.0)
    bar.start()
    return bar
