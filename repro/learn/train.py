"""Training loop for RSAC and SAC-MLP (``repro train rsac|sac``), CleanRL style.

The loop, at a glance (``train``)::

    state = TrainState.fresh(...) or TrainState.load(out/resume.pt)
    while state.env_steps < total_steps:
        episode = collect_episode(env, state, cfg)        # acts, steps, and updates as it goes
        state.buffer.add(episode)
        if evaluation is due: evaluate, save policy_*.pt, state.save(resume.pt), policy.json
        log one line

Every episode is motion-augmented (random leader mode and speeds, random desired bearing,
random start offset). Acting carries (h, c) across the episode and zeroes it at each reset.
Gradient updates interleave with environment steps at ``updates_per_step`` after
``warmup_steps`` of uniform random actions (:class:`UpdateSchedule`). Writes, under ``out_dir``:

- ``log.jsonl``      one line per episode (return, losses, alpha, grad norms, steps/s, wall time)
                     plus ``eval_*`` fields every ``eval_every_steps`` env steps;
- ``policy_best.pt`` / ``policy_final.pt`` actor weights (best on the fixed eval seeds, last);
- ``policy.json``    architecture, configs, seed, commit, wall time, final metrics, command;
- ``resume.pt``      full state (networks, optimisers, buffer, RNGs) for ``--resume``, saved at each evaluation.

An output folder that already holds a run is refused unless ``resume`` finds its
``resume.pt`` or ``force`` is given (:func:`check_out_dir`); a log is never deleted.
"""
from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import torch

from repro.config import EnvConfig, TrainConfig, eval_env_config  # noqa: F401 (re-exported)
from repro.io import (CheckpointError, ConfigError, OutputError, clean_stale_temp, folder_lock, git_commit, read_json,
                      write_json)
from repro.learn.buffer import EpisodeReplayBuffer
from repro.learn.checkpoint import load_tensors, save_tensors
from repro.learn.sac import SACAgent

EVAL_SEEDS_BASE = 900_000  # training-time evaluation seeds; experiments use their own seed lists
RUN_FILES = ("log.jsonl", "policy.json", "policy_best.pt", "policy_final.pt", "resume.pt", "eval_rollouts.npz")


@dataclass
class TrainResult:
    out_dir: Path
    episodes: int
    env_steps: int
    wall_time_s: float
    best_eval_return: float
    final_eval: dict


# ----------------------------------------------------------------------------- agent
def make_agent(cfg: TrainConfig, seed: int, obs_dim: int, act_dim: int, privileged_dim: int = 0) -> SACAgent:
    """The SAC agent of ``cfg`` for the given space sizes (RSAC when ``cfg.algo == 'rsac'``);
    ``privileged_dim``: size of the env's training-only state, read by the critic if ``cfg.privileged_critic``."""
    if cfg.privileged_critic and not privileged_dim:
        raise ConfigError("privileged_critic: this environment has no privileged state (formation training only)")
    return SACAgent(obs_dim, act_dim, recurrent=cfg.algo == "rsac", hidden=cfg.hidden, lr=cfg.lr, gamma=cfg.gamma,
                    tau=cfg.tau, reward_scale=cfg.reward_scale, grad_clip=cfg.grad_clip, prev_action=cfg.prev_action,
                    critic_prev_action=cfg.critic_prev_action, obs_scale=cfg.obs_scale, target_entropy=cfg.target_entropy,
                    privileged_dim=privileged_dim if cfg.privileged_critic else 0, critic_memory=cfg.critic_memory,
                    caps_temporal=cfg.caps_temporal, caps_spatial=cfg.caps_spatial, caps_sigma=cfg.caps_sigma, seed=seed)


# ----------------------------------------------------------------------------- state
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

    @classmethod
    def fresh(cls, cfg: TrainConfig, seed: int, obs_dim: int, act_dim: int, privileged_dim: int = 0) -> "TrainState":
        agent = make_agent(cfg, seed, obs_dim, act_dim, privileged_dim)
        return cls(agent, EpisodeReplayBuffer(cfg.buffer_transitions, agent.stored_obs_dim, act_dim), np.random.default_rng(seed))

    def save(self, path: Path) -> None:
        eps = list(self.buffer.episodes)
        save_tensors({
            "best_meta": json.dumps(self.best_meta), "agent": self.agent.state_dict(), "episode": self.episode,
            "env_steps": self.env_steps, "wall_time_s": self.wall_time_s, "best": self.best,
            "update_debt": self.update_debt, "np_rng": json.dumps(self.rng.bit_generator.state),
            "torch_rng": torch.get_rng_state(),
            "buffer": {"obs": [torch.from_numpy(e.obs) for e in eps], "act": [torch.from_numpy(e.act) for e in eps],
                       "rew": [torch.from_numpy(e.rew) for e in eps], "terminal": torch.tensor([e.terminal for e in eps])},
        }, path)

    def load(self, path: Path) -> None:
        st = load_tensors(path, required=("agent", "episode", "buffer"))
        try:
            self.agent.load_state_dict(st["agent"])
        except (RuntimeError, KeyError, ValueError) as e:
            detail = (str(e).splitlines()[1:] or [str(e)])[0].strip()  # line 0 only names the module
            raise CheckpointError(f"{path}: does not match this config's networks ({detail[:120]})") from None
        b = st["buffer"]
        for o, a, r, term in zip(b["obs"], b["act"], b["rew"], b["terminal"].tolist()):
            self.buffer.add(o.numpy(), a.numpy(), r.numpy(), bool(term))
        self.episode, self.env_steps, self.wall_time_s = int(st["episode"]), int(st["env_steps"]), float(st["wall_time_s"])
        self.best, self.update_debt = float(st["best"]), float(st["update_debt"])
        self.best_meta = json.loads(st["best_meta"])
        self.rng.bit_generator.state = json.loads(st["np_rng"])
        torch.set_rng_state(st["torch_rng"])


# ----------------------------------------------------------------------------- collection + updates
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
    def of(cls, cfg: TrainConfig, recurrent: bool) -> "UpdateSchedule":
        seq_len, burn_in = (cfg.seq_len, cfg.burn_in) if recurrent else (1, 0)
        return cls(cfg.warmup_steps, cfg.updates_per_step, cfg.batch_size, seq_len, burn_in, cfg.whole_episodes and recurrent)


def choose_action(state: TrainState, obs: np.ndarray, warmup_steps: int) -> np.ndarray:
    """Uniform random during warm-up (the agent still tracks (h, c) and the previous action), else a policy sample."""
    if state.env_steps < warmup_steps:
        action = state.rng.uniform(-1, 1, state.agent.act_dim).astype(np.float32)
        state.agent.act(obs, deterministic=False)  # keep (h, c) and the previous action consistent
        state.agent.override_last_action(action)
        return action
    return state.agent.act(obs, deterministic=False)


def run_updates(state: TrainState, sched: UpdateSchedule) -> None:
    """Pay the update debt accrued by one env step: ``updates_per_step`` gradient steps on average."""
    if state.env_steps < sched.warmup_steps or len(state.buffer) == 0:
        return
    state.update_debt += sched.updates_per_step
    while state.update_debt >= 1.0:
        batch = state.buffer.sample(sched.batch_size, sched.seq_len, sched.burn_in, state.rng, from_start=sched.from_start)
        state.last_update = state.agent.update(batch)
        state.update_debt -= 1.0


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


def collect_episode(env, state: TrainState, sched: UpdateSchedule, reset_seed: int,
                    transform: Callable[[np.ndarray], np.ndarray] | None = None) -> CollectedEpisode:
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
    return CollectedEpisode(np.array(ep_obs), np.array(ep_act), np.array(ep_rew, dtype=np.float64), bool(terminated),
                            time.perf_counter() - t0, _randomized(env, info.get("condition")))


def _randomized(env, condition: dict | None) -> dict | None:
    """The episode's condition, when the env draws one (``randomize:``); None otherwise (nothing to log)."""
    cfg = getattr(env, "cfg", None)
    return dict(condition) if condition is not None and getattr(cfg, "randomize", None) is not None else None


def collect_round(vec, state: TrainState, sched: UpdateSchedule, reset_seeds: list[int]) -> list[CollectedEpisode]:
    """K episodes at once on a :class:`~repro.envs.formation.VecLeaderFollowerEnv`, updating as it goes.

    All K pairs start together; one batched actor call per step serves every pair (K hidden
    states). A pair whose episode has ended idles (its actions are ignored, its steps not counted)
    until the round ends, so a round -- and a checkpoint between rounds -- is exactly reproducible.
    Updates are paid per collected transition, as in :func:`collect_episode`."""
    t0 = time.perf_counter()
    k = len(reset_seeds)
    obs = vec.reset_pairs(list(range(k)), reset_seeds)
    state.agent.reset_state(k)
    stored = _stored_obs(vec, state.agent)
    active = np.ones(k, dtype=bool)
    ep_obs, ep_act, ep_rew = [[o] for o in stored(obs)], [[] for _ in range(k)], [[] for _ in range(k)]
    terminal = np.zeros(k, dtype=bool)
    while active.any():
        if state.env_steps < sched.warmup_steps:
            action = state.rng.uniform(-1, 1, (k, state.agent.act_dim)).astype(np.float32)
            state.agent.act(obs, deterministic=False)
            state.agent.override_last_action(action)
        else:
            action = state.agent.act(obs, deterministic=False)
        obs, reward, term, trunc, _ = vec.step(action)
        kept = stored(obs)
        for j in np.flatnonzero(active):
            ep_obs[j].append(kept[j])
            ep_act[j].append(action[j])
            ep_rew[j].append(reward[j])
            state.env_steps += 1
            run_updates(state, sched)
            if term[j] or trunc[j]:
                active[j] = False
                terminal[j] = bool(term[j])
    dt = time.perf_counter() - t0
    conds = vec.core.conditions
    return [CollectedEpisode(np.array(ep_obs[j]), np.array(ep_act[j]), np.array(ep_rew[j], dtype=np.float64), bool(terminal[j]),
                             dt / k, _randomized(vec, conds[j])) for j in range(k)]


# ----------------------------------------------------------------------------- evaluation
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


EVAL_ROLLOUTS = "eval_rollouts.npz"  # the evaluation episodes' poses and errors, for `repro train --record`
ROLLOUTS_KEPT = 2  # evaluation episodes kept per evaluation


def save_eval_rollouts(path: Path, env_steps: int, traces: list) -> None:
    """Append this evaluation's first episodes (poses, times, distance errors) to ``path`` (atomic rewrite)."""
    from repro.io import atomic_write_bytes
    old = load_eval_rollouts(path, below=env_steps)
    new = old + [{"env_steps": env_steps, "episode": k, "times": t.times, "poses": t.poses,
                  "distance_error": t.distance_error["follower"], "desired": t.desired["follower"]}
                 for k, t in enumerate(traces[:ROLLOUTS_KEPT])]
    arrays = {}
    for i, r in enumerate(new):
        for key in ("times", "poses", "distance_error", "desired"):
            arrays[f"{i}_{key}"] = np.asarray(r[key])
        arrays[f"{i}_meta"] = np.array([r["env_steps"], r["episode"]])
    atomic_write_bytes(path, lambda tmp: np.savez_compressed(open(tmp, "wb"), **arrays))


def load_eval_rollouts(path: Path, below: int | None = None) -> list[dict]:
    """The saved evaluation episodes (only those from before env step ``below``, e.g. after a resume)."""
    path = Path(path)
    if not path.is_file():
        return []
    z = np.load(path)
    out = []
    for i in range(len([k for k in z.files if k.endswith("_meta")])):
        steps, ep = (int(v) for v in z[f"{i}_meta"])
        if below is None or steps < below:
            out.append({"env_steps": steps, "episode": ep, "times": z[f"{i}_times"], "poses": z[f"{i}_poses"],
                        "distance_error": z[f"{i}_distance_error"], "desired": z[f"{i}_desired"]})
    return out


# ----------------------------------------------------------------------------- output folder
def check_out_dir(out_dir: Path, resume: bool, force: bool) -> bool:
    """Refuse to overwrite a run. Returns True when the run should resume from ``resume.pt``.

    With ``resume`` and no ``resume.pt`` the run starts from step 0 only if the folder holds no
    weights: a log alone belongs to a run killed before its first checkpoint, whose episodes the
    restart reproduces exactly (same seed), so its lines are replaced, not lost."""
    out_dir = Path(out_dir)
    held = [f for f in RUN_FILES if (out_dir / f).exists()]
    weights = [f for f in held if f.startswith("policy")]
    if resume:
        if (out_dir / "resume.pt").is_file():
            return True
        if weights and not force:
            raise OutputError(f"{out_dir}: --resume: no resume.pt here (the run's state is saved only at evaluations); "
                              f"the folder holds {', '.join(held)}: choose another --out, or --force to overwrite it")
        return False
    if held and not force:
        raise OutputError(f"{out_dir}: already holds a training run ({', '.join(held)}); "
                          "use --resume to continue it, --force to overwrite it, or choose another --out")
    return False


def _last_eval(log_path: Path) -> dict:
    """The evaluation metrics of the last evaluated episode in the log (empty if none)."""
    rows = [json.loads(x) for x in log_path.read_text().splitlines() if '"eval_return"' in x] if log_path.is_file() else []
    return {k: v for k, v in rows[-1].items() if k.startswith("eval_")} if rows else {}


def _keep_log_before(log_path: Path, episode: int) -> None:
    """Keep the log lines of episodes before ``episode``; a partly written last line is dropped."""
    if not log_path.exists():
        return
    keep = []
    for line in log_path.read_text(errors="replace").splitlines():
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            continue  # a line cut by a kill: the episode is re-run
        if isinstance(row, dict) and row.get("episode", episode) < episode:
            keep.append(line + "\n")
    from repro.io import atomic_write_text
    atomic_write_text(log_path, "".join(keep))


def policy_metadata(cfg: TrainConfig, env_cfg: EnvConfig, seed: int, agent: SACAgent, command: str) -> dict:
    return {
        "algo": cfg.algo,
        "architecture": {"recurrent": agent.recurrent, "hidden": agent.hidden, "obs_dim": agent.obs_dim,
                         "act_dim": agent.act_dim, "prev_action": agent.prev_action,
                         "critic_prev_action": agent.critic_prev_action, "obs_scale": agent.obs_scale},
        "seed": seed, "git_commit": git_commit(), "command": command,
        "train_config": cfg.model_dump(), "env_config": env_cfg.model_dump(),
    }


# ----------------------------------------------------------------------------- threads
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


# ----------------------------------------------------------------------------- the loop
def train(cfg: TrainConfig, env_cfg: EnvConfig, seed: int, out_dir: Path, resume: bool = False,
          progress: bool = True, command: str = "", force: bool = False) -> TrainResult:
    from repro.envs.leader_follower import LeaderFollowerEnv
    from repro.learn.policy import PolicyController
    threads = cfg.torch_threads if cfg.torch_threads == 1 else choose_threads(cfg.torch_threads, free_cores())
    torch.set_num_threads(threads)
    if threads != cfg.torch_threads:
        print(f"[train] {threads} gradient thread(s), not the config's {cfg.torch_threads}: the other cores are busy", flush=True)
    out_dir = Path(out_dir)
    resuming = check_out_dir(out_dir, resume, force)
    with folder_lock(out_dir, "training run"):
        clean_stale_temp(out_dir)
        env = LeaderFollowerEnv(env_cfg)
        vec = None
        if cfg.num_envs > 1:
            from repro.envs.formation import VecLeaderFollowerEnv
            vec = VecLeaderFollowerEnv(env_cfg, cfg.num_envs)
        eval_env = LeaderFollowerEnv(eval_env_config(env_cfg), max_speed=cfg.eval_max_speed)
        obs_dim, act_dim = env.observation_space.shape[0], env.action_space.shape[0]
        eval_seeds = [EVAL_SEEDS_BASE + i for i in range(cfg.eval_episodes)]
        state = TrainState.fresh(cfg, seed, obs_dim, act_dim, privileged_dim=env.privileged_dim)
        sched = UpdateSchedule.of(cfg, state.agent.recurrent)
        meta = policy_metadata(cfg, env_cfg, seed, state.agent, command)
        log_path = out_dir / "log.jsonl"
        if resuming:
            state.load(out_dir / "resume.pt")
            if state.env_steps >= cfg.total_steps:
                done = read_json(out_dir / "policy.json", OutputError) if (out_dir / "policy.json").is_file() else {}
                if done.get("complete") and done.get("env_steps") == state.env_steps:  # leave a finished run as it is
                    raise OutputError(f"{out_dir}: --resume: the run is complete ({state.env_steps} env steps >= total_steps "
                                      f"{cfg.total_steps}); nothing to resume: pass a larger --steps, or --force")
            if state.best_meta is not None:
                meta["best"] = state.best_meta
            _keep_log_before(log_path, state.episode)
        else:  # a fresh start: an empty folder, --force, or a run killed before its first checkpoint
            for f in RUN_FILES:
                (out_dir / f).unlink(missing_ok=True)

        t_start, wall_before = time.perf_counter(), state.wall_time_s
        # killed after the last checkpoint but before the final metadata: the loop has nothing left to run
        final_eval: dict = _last_eval(log_path) if resuming and state.env_steps >= cfg.total_steps else {}
        bar = _progress(progress)
        task = bar.add_task(f"{cfg.algo} seed {seed}", total=cfg.total_steps, completed=state.env_steps,
                            ret=float("nan"), sps=0.0) if bar else None
        if bar:
            bar.start()
        try:
            next_eval = (state.env_steps // cfg.eval_every_steps + 1) * cfg.eval_every_steps
            while state.env_steps < cfg.total_steps:
                seeds = [seed * 1_000_003 + state.episode + j for j in range(cfg.num_envs)]
                if vec is None:
                    batch = [collect_episode(env, state, sched, reset_seed=seeds[0])]
                else:
                    batch = collect_round(vec, state, sched, seeds)
                for n, ep in enumerate(batch):
                    state.buffer.add(ep.obs, ep.act, ep.rew, ep.terminated)
                    state.wall_time_s = wall_before + time.perf_counter() - t_start
                    row = {"episode": state.episode, "env_steps": state.env_steps, "return": float(np.sum(ep.rew)),
                           "length": len(ep.rew), "terminated": ep.terminated, "updates": state.agent.updates,
                           "steps_per_s": len(ep.rew) / ep.seconds, "wall_time_s": state.wall_time_s, "torch_threads": threads,
                           **state.last_update}
                    if ep.condition is not None:
                        row["condition"] = ep.condition
                    last = n == len(batch) - 1  # evaluate and checkpoint only between rounds
                    evaluated = last and (state.env_steps >= next_eval or state.env_steps >= cfg.total_steps)
                    if evaluated:
                        next_eval = (state.env_steps // cfg.eval_every_steps + 1) * cfg.eval_every_steps
                        # the deployed controller class, on the live actor: evaluation sees what a user will load
                        agent = state.agent
                        kept: list = []
                        final_eval = evaluate(PolicyController(agent.actor, cfg.algo, agent.act_dim, agent.prev_action),
                                              eval_env, eval_seeds, keep=kept)
                        agent.actor.train()
                        save_eval_rollouts(out_dir / EVAL_ROLLOUTS, state.env_steps, kept)
                        row.update(final_eval)
                        save_tensors({"actor": agent.actor.state_dict()}, out_dir / "policy_final.pt")
                        if final_eval["eval_return"] > state.best:
                            state.best = final_eval["eval_return"]
                            save_tensors({"actor": agent.actor.state_dict()}, out_dir / "policy_best.pt")
                            state.best_meta = meta["best"] = {"episode": state.episode, **final_eval}
                    with log_path.open("a") as f:
                        f.write(json.dumps(row) + "\n")
                    state.episode += 1
                    if evaluated:
                        state.save(out_dir / "resume.pt")
                        meta.update({"wall_time_s": state.wall_time_s, "episodes": state.episode, "env_steps": state.env_steps,
                                     "updates": state.agent.updates, "final": final_eval,
                                     "complete": state.env_steps >= cfg.total_steps})
                        write_json(meta, out_dir / "policy.json")  # partial runs are loadable too
                    if bar:
                        bar.update(task, completed=state.env_steps, ret=row["return"], sps=row["steps_per_s"])
        finally:
            if bar:
                bar.stop()
        state.wall_time_s = wall_before + time.perf_counter() - t_start
        meta.update({"wall_time_s": state.wall_time_s, "episodes": state.episode, "env_steps": state.env_steps,
                     "updates": state.agent.updates, "final": final_eval, "eval_seeds": eval_seeds,
                     "eval_max_speed": cfg.eval_max_speed, "complete": True})
        write_json(meta, out_dir / "policy.json")
    return TrainResult(out_dir, state.episode, state.env_steps, state.wall_time_s, state.best, final_eval)


def _progress(enabled: bool):
    if not enabled:
        return None
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
    return Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
                    TextColumn("return {task.fields[ret]:7.1f}"), TextColumn("{task.fields[sps]:6.0f} steps/s"),
                    TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn())
