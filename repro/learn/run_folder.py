"""A training run's folder: its files, the refusal to overwrite one, resume hygiene, metadata, tensor I/O.

A shipped policy is two files: ``policy_best.pt`` (tensors only, read with
``torch.load(..., weights_only=True)``) and ``policy.json`` (architecture, configs and
provenance). A missing, empty, truncated or foreign file raises :class:`CheckpointError` with
one clear line; the CLI turns it into exit code 2. Every file is written atomically.
"""

from __future__ import annotations

import json
from pathlib import Path

import torch

from repro.config import EnvConfig, TrainConfig
from repro.io import CheckpointError, OutputError, atomic_write_bytes, atomic_write_text, git_commit

RUN_FILES = ("log.jsonl", "policy.json", "policy_best.pt", "policy_final.pt", "resume.pt", "eval_rollouts.npz")


def save_tensors(obj: dict, path: Path) -> None:
    atomic_write_bytes(path, lambda tmp: torch.save(obj, tmp))


def load_tensors(path: Path, required: tuple[str, ...] = ()) -> dict:
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: checkpoint not found")
    if path.stat().st_size == 0:
        raise CheckpointError(f"{path}: empty file (0 bytes): not a checkpoint")
    try:
        obj = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # truncated zip, pickle with code, wrong format ...
        first = (str(exc).strip().splitlines() or [""])[0][:120]
        raise CheckpointError(f"{path}: not a readable repro checkpoint ({type(exc).__name__}: {first})") from None
    if not isinstance(obj, dict) or any(k not in obj for k in required):
        raise CheckpointError(f"{path}: not a repro checkpoint (expected keys {list(required)})")
    return obj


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
            raise OutputError(
                f"{out_dir}: --resume: no resume.pt here (the run's state is saved only at evaluations); "
                f"the folder holds {', '.join(held)}: choose another --out, or --force to overwrite it"
            )
        return False
    if held and not force:
        raise OutputError(
            f"{out_dir}: already holds a training run ({', '.join(held)}); "
            "use --resume to continue it, --force to overwrite it, or choose another --out"
        )
    return False


def last_eval(log_path: Path) -> dict:
    """The evaluation metrics of the last evaluated episode in the log (empty if none)."""
    rows = (
        [json.loads(x) for x in log_path.read_text().splitlines() if '"eval_return"' in x] if log_path.is_file() else []
    )
    return {k: v for k, v in rows[-1].items() if k.startswith("eval_")} if rows else {}


def keep_log_before(log_path: Path, episode: int) -> None:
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
    atomic_write_text(log_path, "".join(keep))


def policy_metadata(cfg: TrainConfig, env_cfg: EnvConfig, seed: int, agent, command: str) -> dict:
    return {
        "algo": cfg.algo,
        "architecture": {
            "recurrent": agent.recurrent,
            "hidden": agent.hidden,
            "obs_dim": agent.obs_dim,
            "act_dim": agent.act_dim,
            "prev_action": agent.prev_action,
            "critic_prev_action": agent.critic_prev_action,
            "obs_scale": agent.obs_scale,
        },
        "seed": seed,
        "git_commit": git_commit(),
        "command": command,
        "train_config": cfg.model_dump(),
        "env_config": env_cfg.model_dump(),
    }
