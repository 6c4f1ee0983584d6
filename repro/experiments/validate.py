"""``repro eval validate``: compare candidate weights on held-out seeds before any evaluation sees them.

Choosing between training recipes (or checkpoints) on the sweep's own seeds would tune the evaluation. This runs
each candidate (a trained controller with a checkpoint folder or weights file, or a classical entry) on the
**tuning seeds** 1000-1004 -- the ones ``repro tune`` uses, no evaluation does -- at one-axis conditions inside the
training ranges, 5 episodes each, and reports the mean distance error per condition and over them. A recipe is
compared by the median over its seeds of that mean.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from repro.registry import ControllerSpec

import os
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from repro.experiments.tune_observer import TUNING_SEEDS

# (axis, value): the sweep's one-axis points inside the training ranges that its bar names, the paper's point first
CONDITIONS = (
    ("delay_s", 0.1),
    ("delay_s", 0.0),
    ("delay_s", 0.2),
    ("delay_s", 0.3),
    ("delay_s", 0.5),
    ("packet_loss", 0.3),
    ("packet_loss", 0.5),
    ("noise_m", 0.0),
    ("noise_m", 0.03),
    ("noise_m", 0.05),
    ("max_speed", 0.4),
    ("max_speed", 1.2),
    ("max_speed", 1.5),
    ("mass_scale", 1.3),
    ("accel_limit_scale", 0.7),
)


def _one(args) -> tuple[float, int, list[float]]:
    controller, checkpoint, axis, value, env_path, episodes, first_seed = args
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    from repro.config import load_env_config
    from repro.experiments.random_motion import run_random_motion
    from repro.sim.condition import point_setting

    nominal = load_env_config(env_path)
    cfg, speed = point_setting(nominal, {"axis": axis, "value": value})
    _, s, _ = run_random_motion(
        controller, speed, episodes, first_seed, cfg, Path(checkpoint) if checkpoint else None, controller_cfg=nominal
    )
    return float(s["distance_error_mean_m"]), int(s["lost_leader_episodes"]), s["per_episode_distance_error_mean_m"]


def validate(
    candidates: list[tuple[str | ControllerSpec, str | None]],
    env_path: str,
    workers: int = 2,
    progress=None,
    episodes: int = len(TUNING_SEEDS),
    first_seed: int = TUNING_SEEDS[0],
) -> list[dict]:
    """One row per candidate (controller -- a registry name or a spec -- and checkpoint or None): per-condition (error
    m, lost), the mean error, and
    each condition's per-episode errors (``per_episode``: the same leader motions for every candidate, so two rows
    pair episode by episode). ``episodes``: per condition, seeds ``first_seed``, ``first_seed + 1``, ... (by default
    the tuning seeds 1000-1004; seeds from 2000 are fresh motions no tuning or evaluation uses)."""
    jobs = [(c, ck, a, v, env_path, episodes, first_seed) for c, ck in candidates for a, v in CONDITIONS]
    out = []
    with ProcessPoolExecutor(max(1, workers)) as pool:
        for r in pool.map(_one, jobs):
            out.append(r)
            if progress:
                progress()
    from repro.control.factory import config_sha1
    from repro.registry import ControllerSpec

    n = len(CONDITIONS)
    rows = []
    for i, (c, ck) in enumerate(candidates):
        res = out[i * n : (i + 1) * n]
        keys = [f"{a} {v:g}" for a, v in CONDITIONS]
        # a spec (``--classical-config``): a registry entry built from another config file, which the row names
        rows.append(
            {
                "controller": c.name if isinstance(c, ControllerSpec) else c,
                **({"classical_config": c.pid_config} if isinstance(c, ControllerSpec) else {}),
                "checkpoint": ck,
                "config_sha1": config_sha1(c),
                "episodes": episodes,
                "first_seed": first_seed,
                "conditions": {k: (r[0], r[1]) for k, r in zip(keys, res, strict=True)},
                "mean_distance_m": float(np.mean([r[0] for r in res])),
                "lost": int(sum(r[1] for r in res)),
                "per_episode": {k: r[2] for k, r in zip(keys, res, strict=True)},
            }
        )
    return rows


def t975(df: int) -> float:
    """Student t's 97.5 % quantile (Cornish-Fisher expansion about the normal's 1.95996; within 0.3 % from 4 degrees
    of freedom, 0.01 % from 20)."""
    z = 1.959964
    return (
        z
        + (z**3 + z) / (4 * df)
        + (5 * z**5 + 16 * z**3 + 3 * z) / (96 * df**2)
        + (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / (384 * df**3)
    )


def paired_against(row: dict, ref: dict) -> dict[str, dict]:
    """Per condition: ``row``'s mean error over ``ref``'s (the same motions, so paired episode by episode), and the
    95 % interval of the mean per-episode difference [m] (Student t); ``above`` / ``below``: the interval excludes 0."""
    out = {}
    for c, eps in row["per_episode"].items():
        d = np.asarray(eps) - np.asarray(ref["per_episode"][c])
        half = float(t975(len(d) - 1) * d.std(ddof=1) / np.sqrt(len(d))) if len(d) > 1 else float("inf")
        m = float(d.mean())
        out[c] = {
            "ratio": float(np.mean(eps) / np.mean(ref["per_episode"][c])),
            "diff_m": m,
            "ci95_m": [m - half, m + half],
            "verdict": "above" if m - half > 0 else ("below" if m + half < 0 else "level"),
        }
    return out


def tuning_seed_selection(
    controller: str,
    progress: bool = False,
    episodes: int = len(TUNING_SEEDS),
    score: str = "mean_distance",
    base: str | None = None,
):
    """``select_on: tuning_seeds`` (``repro.learn.train.RunLog.select``): weights files -> one row each, ``score``
    (lower
    is better) and the per-condition errors, on ``episodes`` seeds from 1000 (``select_episodes``) at
    :data:`CONDITIONS`,
    each loaded as the entry ``controller``. ``score`` (``select_score``): "mean_distance", the mean over the
    conditions of the mean distance error [m]; "ratio_to_base", the geometric mean over the conditions of the
    candidate's error over that of ``base`` (the classical entry, run once on the same motions)."""
    if score == "ratio_to_base" and not base:
        raise ValueError("select_score: ratio_to_base needs the base controller's name")

    def select(files: list[Path]) -> list[dict]:
        from repro.config import CONFIG_DIR

        ref: list[tuple[str | ControllerSpec, str | None]] = [(base, None)] if base and score == "ratio_to_base" else []
        print(
            f"[train] choosing policy_best.pt: {len(files)} evaluated actors on {episodes} tuning seeds"
            + (f", each against {base} alone" if ref else ""),
            flush=True,
        )
        bar = None
        if progress:
            from rich.progress import Progress

            bar = Progress()
            task = bar.add_task("selecting", total=(len(files) + len(ref)) * len(CONDITIONS))
            bar.start()
        try:
            rows = validate(
                ref + [(controller, str(f)) for f in files],
                str(CONFIG_DIR / "env.yaml"),
                workers=2,
                progress=(lambda: bar.advance(task)) if bar else None,
                episodes=episodes,
            )
        finally:
            if bar:
                bar.stop()
        base_row = rows.pop(0) if ref else None
        out = []
        for r in rows:
            errors = {c: v[0] for c, v in r["conditions"].items()}
            if base_row is None:
                s = r["mean_distance_m"]
            else:
                s = float(np.exp(np.mean([np.log(errors[c] / base_row["conditions"][c][0]) for c in errors])))
            out.append(
                {
                    "score": float(s),
                    "mean_distance_m": r["mean_distance_m"],
                    "conditions": errors,
                    "lost": r["lost"],
                    **({"base_conditions": {c: v[0] for c, v in base_row["conditions"].items()}} if base_row else {}),
                }
            )
        return out

    return select


# select_on: v_shape_starts: each follower's start pose in Fig. 7's V moved by up to this much per axis (uniform), on
# draws of the tuning seeds; the root and the leader path as in configs/formations/v_shape.yaml
V_START_OFFSET_M = 0.3
V_START_OFFSET_DEG = 15.0
V_START_MIN_GAP_M = 0.6  # between any two robots' start centres (a robot's footprint is 0.46 m)


def perturbed_v_starts(formation, k: int, min_gap_m: float = V_START_MIN_GAP_M):
    """Fig. 7's formation with every follower's start pose moved by the draw of seed ``1000 + k`` (uniform, up to
    :data:`V_START_OFFSET_M` per axis and :data:`V_START_OFFSET_DEG`); the root's pose and the path unchanged. A draw
    that puts two robots closer than ``min_gap_m`` is drawn again from the same generator."""
    from repro.config import Pose2D
    from repro.envs.formation import check_no_overlap
    from repro.io import ConfigError

    rng = np.random.default_rng(TUNING_SEEDS[0] + k)
    followers = {e.follower for e in formation.edges}
    while True:
        poses = {}
        for name in formation.robots:
            p = formation.initial_poses[name]
            if name in followers:
                dx, dy = rng.uniform(-V_START_OFFSET_M, V_START_OFFSET_M, 2)
                dth = rng.uniform(-V_START_OFFSET_DEG, V_START_OFFSET_DEG)
                p = Pose2D(x=p.x + float(dx), y=p.y + float(dy), theta_deg=p.theta_deg + float(dth))
            poses[name] = p
        drawn = formation.model_copy(update={"initial_poses": poses})
        try:
            check_no_overlap(drawn, min_gap_m)
        except ConfigError:
            continue
        return drawn


def v_shape_selection(controller: str, progress: bool = False, episodes: int = 8, first: int = 0):
    """``select_on: v_shape_starts``: weights files -> one row each, ``score`` the mean time to form the V [s] (a V
    never formed counts as the episode's duration) over ``episodes`` perturbed starts (:func:`perturbed_v_starts`
    ``first``, ``first + 1``, ..., env seeds 1000 + k), each loaded as the entry ``controller``. A training chooses on
    the first ones; ``first`` past them gives starts that no choice has seen (a recipe's test, not its selection)."""

    def select(files: list[Path]) -> list[dict]:
        from repro.config import CONFIG_DIR, load_env_config, load_formation_config
        from repro.experiments.v_shape import run_v_shape

        env_cfg = load_env_config(CONFIG_DIR / "env.yaml")
        v_shape = load_formation_config(CONFIG_DIR / "formations" / "v_shape.yaml")
        starts = {k: perturbed_v_starts(v_shape, k) for k in range(first, first + episodes)}
        print(
            f"[train] choosing policy_best.pt: {len(files)} evaluated actors on {episodes} perturbed V starts",
            flush=True,
        )
        bar = None
        if progress:
            from rich.progress import Progress

            bar = Progress()
            task = bar.add_task("selecting", total=len(files) * episodes)
            bar.start()
        out = []
        try:
            for f in files:
                formed, dist = {}, []
                for k, form in starts.items():
                    _, summary, _ = run_v_shape(controller, env_cfg, form, TUNING_SEEDS[0] + k, Path(f))
                    t = summary["time_to_form_s"]
                    formed[f"v_start_{TUNING_SEEDS[0] + k}"] = float(t) if t is not None else float(form.duration_s)
                    dist.append(float(summary["distance_error_mean_m"]))
                    if bar:
                        bar.advance(task)
                out.append(
                    {
                        "score": float(np.mean(list(formed.values()))),
                        "mean_distance_m": float(np.mean(dist)),
                        "conditions": formed,
                        "lost": 0,
                    }
                )
        finally:
            if bar:
                bar.stop()
        return out

    return select


def selection_for(cfg, controller: str, progress: bool = False):
    """The ``select`` callable a training config with ``select_on: tuning_seeds`` or ``v_shape_starts`` asks for
    (None otherwise)."""
    if cfg.select_on == "v_shape_starts":
        return v_shape_selection(controller, progress, cfg.select_episodes)
    if cfg.select_on != "tuning_seeds":
        return None
    return tuning_seed_selection(
        controller, progress, cfg.select_episodes, cfg.select_score, cfg.residual.base if cfg.residual else None
    )
