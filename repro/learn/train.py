"""Training loop for RSAC and SAC-MLP (``repro train rsac|sac``), CleanRL style.

Every episode is motion-augmented (random leader mode and speeds, random desired bearing,
random start offset). Acting carries (h, c) across the episode and zeroes it at each reset.
Gradient updates interleave with environment steps at ``updates_per_step`` after
``warmup_steps`` of uniform random actions, until ``total_steps`` environment steps. Writes, under ``out_dir``:

- ``log.jsonl``      one line per episode (return, losses, alpha, grad norms, steps/s, wall time)
                     plus ``eval_*`` fields every ``eval_every_steps`` env steps;
- ``policy_best.pt`` / ``policy_final.pt`` actor weights (best on the fixed eval seeds, last);
- ``policy.json``    architecture, configs, seed, commit, wall time, final metrics, command;
- ``resume.pt``      full state (networks, optimisers, buffer, RNGs) for ``--resume``, saved at each evaluation.
"""
from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from repro.config import EnvConfig, TrainConfig
from repro.control.policy import PolicyController
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.experiments.rollout import run_episode
from repro.learn.buffer import EpisodeReplayBuffer
from repro.learn.checkpoint import CheckpointError, git_commit, load_tensors, save_tensors, write_json
from repro.learn.sac import SACAgent

EVAL_SEEDS_BASE = 900_000  # training-time evaluation seeds; experiments use their own seed lists


@dataclass
class TrainResult:
    out_dir: Path
    episodes: int
    env_steps: int
    wall_time_s: float
    best_eval_return: float
    final_eval: dict


def eval_env_config(env_cfg: EnvConfig) -> EnvConfig:
    """Evaluation runs whole episodes: no termination when the follower leaves the bounds."""
    return env_cfg.model_copy(update={"task": env_cfg.task.model_copy(update={"terminate_on_bounds": False})})


def evaluate(controller, env: LeaderFollowerEnv, seeds: list[int]) -> dict:
    traces = [run_episode(env, controller, s) for s in seeds]
    return {
        "eval_return": float(np.mean([t.meta["episode_return"] for t in traces])),
        "eval_distance_error_m": float(np.mean([t.distance_error["follower"].mean() for t in traces])),
        "eval_angle_error_deg": float(np.rad2deg(np.mean([t.angle_error["follower"].mean() for t in traces]))),
    }


def make_agent(cfg: TrainConfig, seed: int) -> SACAgent:
    return SACAgent(3, 3, recurrent=cfg.algo == "rsac", hidden=cfg.hidden, lr=cfg.lr, gamma=cfg.gamma, tau=cfg.tau,
                    reward_scale=cfg.reward_scale, grad_clip=cfg.grad_clip, prev_action=cfg.prev_action,
                    critic_prev_action=cfg.critic_prev_action, obs_scale=cfg.obs_scale, seed=seed)


def policy_metadata(cfg: TrainConfig, env_cfg: EnvConfig, seed: int, agent: SACAgent, command: str) -> dict:
    return {
        "algo": cfg.algo,
        "architecture": {"recurrent": agent.recurrent, "hidden": agent.hidden, "obs_dim": agent.obs_dim,
                         "act_dim": agent.act_dim, "prev_action": agent.prev_action,
                         "critic_prev_action": agent.critic_prev_action, "obs_scale": agent.obs_scale},
        "seed": seed, "git_commit": git_commit(), "command": command,
        "train_config": cfg.model_dump(), "env_config": env_cfg.model_dump(),
    }


def train(cfg: TrainConfig, env_cfg: EnvConfig, seed: int, out_dir: Path, resume: bool = False,
          progress: bool = True, command: str = "") -> TrainResult:
    torch.set_num_threads(cfg.torch_threads)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    env = LeaderFollowerEnv(env_cfg)
    eval_env = LeaderFollowerEnv(eval_env_config(env_cfg), max_speed=cfg.eval_max_speed)
    eval_seeds = [EVAL_SEEDS_BASE + i for i in range(cfg.eval_episodes)]
    agent = make_agent(cfg, seed)
    buffer = EpisodeReplayBuffer(cfg.buffer_transitions, 3, 3)
    rng = np.random.default_rng(seed)
    seq_len, burn_in = (cfg.seq_len, cfg.burn_in) if agent.recurrent else (1, 0)
    from_start = cfg.whole_episodes and agent.recurrent
    start_ep, env_steps, wall_before, best, update_debt = 0, 0, 0.0, -np.inf, 0.0
    meta = policy_metadata(cfg, env_cfg, seed, agent, command)
    log_path = out_dir / "log.jsonl"

    if resume and (out_dir / "resume.pt").is_file():
        st = load_tensors(out_dir / "resume.pt", required=("agent", "episode", "buffer"))
        try:
            agent.load_state_dict(st["agent"])
        except RuntimeError as e:
            detail = (str(e).splitlines()[1:] or [str(e)])[0].strip()  # line 0 only names the module
            raise CheckpointError(f"{out_dir / 'resume.pt'}: does not match this config's networks ({detail[:120]})") from None
        for o, a, r, term in zip(st["buffer"]["obs"], st["buffer"]["act"], st["buffer"]["rew"], st["buffer"]["terminal"].tolist()):
            buffer.add(o.numpy(), a.numpy(), r.numpy(), bool(term))
        start_ep, env_steps, wall_before = int(st["episode"]), int(st["env_steps"]), float(st["wall_time_s"])
        best, update_debt = float(st["best"]), float(st["update_debt"])
        if json.loads(st["best_meta"]) is not None:
            meta["best"] = json.loads(st["best_meta"])
        rng.bit_generator.state = json.loads(st["np_rng"])
        torch.set_rng_state(st["torch_rng"])
        lines = log_path.read_text().splitlines() if log_path.exists() else []
        log_path.write_text("".join(l + "\n" for l in lines if json.loads(l)["episode"] < start_ep))
    elif log_path.exists():
        log_path.unlink()

    t_start = time.perf_counter()
    last: dict = {}
    final_eval: dict = {}
    bar = _progress(progress)
    task = bar.add_task(f"{cfg.algo} seed {seed}", total=cfg.total_steps, completed=env_steps, ret=float("nan"), sps=0.0) if bar else None
    if bar:
        bar.start()
    try:
        ep = start_ep
        next_eval = (env_steps // cfg.eval_every_steps + 1) * cfg.eval_every_steps
        while env_steps < cfg.total_steps:
            t_ep = time.perf_counter()
            obs, _ = env.reset(seed=seed * 1_000_003 + ep)
            agent.reset_state()
            ep_obs, ep_act, ep_rew = [obs], [], []
            while True:
                if env_steps < cfg.warmup_steps:
                    action = rng.uniform(-1, 1, 3).astype(np.float32)
                    agent.act(obs, deterministic=False)  # keep (h, c) and the previous action consistent
                    agent.override_last_action(action)
                else:
                    action = agent.act(obs, deterministic=False)
                obs, reward, terminated, truncated, _ = env.step(action)
                ep_obs.append(obs)
                ep_act.append(action)
                ep_rew.append(reward)
                env_steps += 1
                if env_steps >= cfg.warmup_steps and len(buffer) > 0:
                    update_debt += cfg.updates_per_step
                    while update_debt >= 1.0:
                        last = agent.update(buffer.sample(cfg.batch_size, seq_len, burn_in, rng, from_start=from_start))
                        update_debt -= 1.0
                if terminated or truncated:
                    break
            buffer.add(np.array(ep_obs), np.array(ep_act), np.array(ep_rew), terminated)
            wall = wall_before + time.perf_counter() - t_start
            row = {"episode": ep, "env_steps": env_steps, "return": float(np.sum(ep_rew)), "length": len(ep_rew),
                   "terminated": bool(terminated), "updates": agent.updates, "steps_per_s": len(ep_rew) / (time.perf_counter() - t_ep),
                   "wall_time_s": wall, **last}
            evaluated = env_steps >= next_eval or env_steps >= cfg.total_steps
            if evaluated:
                next_eval += cfg.eval_every_steps
                # the deployed controller class, on the live actor: evaluation sees what a user will load
                ev = evaluate(PolicyController(agent.actor, cfg.algo, agent.act_dim, agent.prev_action), eval_env, eval_seeds)
                agent.actor.train()
                row.update(ev)
                final_eval = ev
                save_tensors({"actor": agent.actor.state_dict()}, out_dir / "policy_final.pt")
                if ev["eval_return"] > best:
                    best = ev["eval_return"]
                    save_tensors({"actor": agent.actor.state_dict()}, out_dir / "policy_best.pt")
                    meta["best"] = {"episode": ep, **ev}
            with log_path.open("a") as f:
                f.write(json.dumps(row) + "\n")
            if evaluated:
                _save_resume(out_dir, agent, buffer, ep + 1, env_steps, wall, best, update_debt, rng, meta.get("best"))
                meta.update({"wall_time_s": wall, "episodes": ep + 1, "env_steps": env_steps, "updates": agent.updates,
                             "final": final_eval, "complete": env_steps >= cfg.total_steps})
                write_json(meta, out_dir / "policy.json")  # partial runs are loadable too
            if bar:
                bar.update(task, completed=env_steps, ret=row["return"], sps=row["steps_per_s"])
            ep += 1
    finally:
        if bar:
            bar.stop()
    wall = wall_before + time.perf_counter() - t_start
    meta.update({"wall_time_s": wall, "episodes": ep, "env_steps": env_steps, "updates": agent.updates,
                 "final": final_eval, "eval_seeds": eval_seeds, "eval_max_speed": cfg.eval_max_speed, "complete": True})
    write_json(meta, out_dir / "policy.json")
    return TrainResult(out_dir, ep, env_steps, wall, best, final_eval)


def _save_resume(out_dir, agent, buffer, episode, env_steps, wall, best, update_debt, rng, best_meta) -> None:
    eps = list(buffer.episodes)
    save_tensors({"best_meta": json.dumps(best_meta),
        "agent": agent.state_dict(), "episode": episode, "env_steps": env_steps, "wall_time_s": wall, "best": best,
        "update_debt": update_debt, "np_rng": json.dumps(rng.bit_generator.state), "torch_rng": torch.get_rng_state(),
        "buffer": {"obs": [torch.from_numpy(e.obs) for e in eps], "act": [torch.from_numpy(e.act) for e in eps],
                   "rew": [torch.from_numpy(e.rew) for e in eps], "terminal": torch.tensor([e.terminal for e in eps])},
    }, out_dir / "resume.pt")


def _progress(enabled: bool):
    if not enabled:
        return None
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
    return Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
                    TextColumn("return {task.fields[ret]:7.1f}"), TextColumn("{task.fields[sps]:6.0f} steps/s"),
                    TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn())
