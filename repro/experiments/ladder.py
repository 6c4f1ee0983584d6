"""The difficulty ladder (``repro ladder``, ``./reproduce.sh ladder``): where does learning break?

Each rung adds one difficulty to the one before (configs in ``configs/ladder/``):

  (a) straight leader at a constant speed, no delay, no noise, no acceleration limit
  (b) + the robot's acceleration limits
  (c) + the 0.1 s communication delay
  (d) + pose noise
  (e) + all five leader modes and random speeds: the paper's setting (``configs/env.yaml``);
      its runs are the former shipped ``checkpoints/{rsac,sac}/seed0`` (same config, seed and env), copied

On every rung RSAC and SAC-MLP are trained from scratch with the budget the project had when the
ladder was run (``LADDER_CONFIGS``: the paper's two-LSTM RSAC, SAC-MLP at batch 64, one pair, one
gradient step per env step, 50k env steps; the same seed) and evaluated with the hand-tuned PID on the Fig. 8 protocol
at 1.0 m/s
(10 episodes, seeds 0-9), on the rung's own environment. The table says whether the task,
the learner or the budget is the limit.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from repro import registry
from repro.config import load_env_config, load_train_config, parse_model
from repro.io import REPO_ROOT, read_json


@dataclass(frozen=True)
class Rung:
    name: str
    env_config: str  # relative to the repository root
    adds: str


RUNGS = (
    Rung(
        "a",
        "configs/ladder/a_straight_ideal.yaml",
        "straight leader, constant speed, ideal sensing, no acceleration limit",
    ),
    Rung("b", "configs/ladder/b_accel_limits.yaml", "+ acceleration limits"),
    Rung("c", "configs/ladder/c_delay.yaml", "+ 0.1 s delay"),
    Rung("d", "configs/ladder/d_noise.yaml", "+ pose noise"),
    Rung("e", "configs/env.yaml", "+ five leader modes, random speeds (the paper's setting)"),
)
LADDER_CONFIGS = registry.LADDER_LEARNERS  # pinned to the configs the ladder was run with
LEARNERS = tuple(LADDER_CONFIGS)
REFERENCE = registry.LADDER_REFERENCE
EVAL_SPEED, EVAL_EPISODES = 1.0, 10


def checkpoint_dir(root: Path, rung: str, algo: str, seed: int) -> Path:
    return Path(root) / "checkpoints" / "ladder" / rung / algo / f"seed{seed}"


def train_rung(
    rung: Rung, algo: str, seed: int, steps: int | None, root: Path = REPO_ROOT, progress: bool = True
) -> Path:
    """Train ``algo`` on ``rung`` unless its weights already exist (complete); returns the folder."""
    from repro.learn.train import train

    out = checkpoint_dir(root, rung.name, algo, seed)
    meta = out / "policy.json"
    if meta.is_file():
        m = read_json(meta)
        if m.get("complete") or m.get("env_steps", 0) >= m.get("train_config", {}).get("total_steps", float("inf")):
            return out
    config = LADDER_CONFIGS[algo]
    cfg = load_train_config(REPO_ROOT / config)
    if steps is not None:
        cfg = parse_model(
            type(cfg),
            {**cfg.model_dump(), "total_steps": steps, "eval_every_steps": min(cfg.eval_every_steps, steps)},
            config,
        )
    cmd = f"repro ladder --rungs {rung.name} --seed {seed}" + (f" --steps {steps}" if steps else "")
    train(cfg, load_env_config(REPO_ROOT / rung.env_config), seed, out, resume=True, progress=progress, command=cmd)
    return out


def evaluate_rung(rung: Rung, seed: int, results: Path, root: Path = REPO_ROOT) -> dict[str, dict]:
    from repro.experiments.random_motion import run_random_motion
    from repro.experiments.summary import write_outputs

    env_cfg = load_env_config(REPO_ROOT / rung.env_config)
    out = {}
    for c in (*LEARNERS, REFERENCE):
        ck = checkpoint_dir(root, rung.name, c, seed) if registry.get(c).learned else None
        if ck is not None and not (ck / "policy.json").is_file():
            continue
        traces, summary, tm = run_random_motion(c, EVAL_SPEED, EVAL_EPISODES, 0, env_cfg, ck)
        summary["rung"] = rung.name
        if ck is not None:
            m = read_json(ck / "policy.json")
            summary["train"] = {
                "env_steps": m.get("env_steps"),
                "updates": m.get("updates"),
                "seed": m.get("seed"),
                "wall_time_s": m.get("wall_time_s"),
            }
        write_outputs(Path(results) / "ladder" / rung.name / c, summary, traces, tm)
        out[c] = summary
    return out


def ladder_table(results: Path) -> str:
    """Markdown: one row per rung, distance / angle error and lost leaders per controller, and the budget."""
    ctrls = (*LEARNERS, REFERENCE)
    head = (
        "| rung | adds | "
        + " | ".join(f"{registry.label(c)} dist [m] / angle [°] / lost" for c in ctrls)
        + " | budget (env steps, updates, wall min) |"
    )
    rows = [head, "|" + "---|" * (len(ctrls) + 3)]
    for r in RUNGS:
        cells, budget = [], "-"
        for c in ctrls:
            p = Path(results) / "ladder" / r.name / c / "summary.json"
            if not p.is_file():
                cells.append("-")
                continue
            s = read_json(p)
            cells.append(
                f"{s['distance_error_mean_m']:.3f} / {s['angle_error_mean_deg']:.1f} / "
                f"{s['lost_leader_episodes']}/{s['episodes']}"
            )
            if "train" in s and budget == "-":
                t = s["train"]
                budget = f"{t['env_steps']}, {t['updates']}, {(t.get('wall_time_s') or 0) / 60:.1f}"
        if any(x != "-" for x in cells):
            rows.append(f"| ({r.name}) | {r.adds} | " + " | ".join(cells) + f" | {budget} |")
    return "\n".join(rows) + "\n"
