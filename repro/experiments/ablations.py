"""The measured variants of RESULTS.md: one registry, evaluated on the Fig. 8 protocol.

Each variant is a trained checkpoint (``repro train`` with the config named in its
``policy.json``) plus the environment config it was trained on (the observation normalisation
of Eq. 9 depends on the bounds). All of them run the same evaluation as Fig. 8 at one speed:
10 episodes, seeds 0-9, leader max speed 1.0 m/s unless stated. ``repro eval ablations`` runs
them; ``repro report`` tabulates them.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from repro.config import REPO_ROOT, load_env_config


@dataclass(frozen=True)
class Variant:
    name: str  # results/ablations/<name>/
    controller: str  # controller kind for make_controller
    checkpoint: str | None  # policy folder, relative to the repository root (None: not trained)
    what: str  # one line for the results table
    env_config: str = "configs/env.yaml"  # the config it was trained on, relative to the repository root
    max_speed: float = 1.0


ABL, THETA30, TIGHT = "checkpoints/ablations", "configs/ablations/env_theta30.yaml", "configs/ablations/env_tight.yaml"

VARIANTS: tuple[Variant, ...] = (
    Variant("rsac_paper_slices", "rsac", f"{ABL}/rsac_paper_slices",
            "RSAC, the paper's slice scheme (48-step windows from a zero state, no burn-in)"),
    Variant("rsac_critic_prev", "rsac", f"{ABL}/rsac_critic_prev/seed0",
            "RSAC whose critic also reads the previous action (the actor reads the observation only), 50k steps"),
    Variant("rsac_critic_prev_100k", "rsac", f"{ABL}/rsac_critic_prev_100k/seed1", "as rsac_critic_prev, 100k steps"),
    Variant("rsac_prev_action_100k", "rsac_prev_action", "checkpoints/rsac_prev_action_100k/seed1",
            "RSAC + previous action (actor and critic), seed 1 continued from 50k to 100k steps"),
    Variant("rsac_prev_action_seed1", "rsac_prev_action", "checkpoints/rsac_prev_action/seed1",
            "RSAC + previous action, seed 1 (the figures use seed 0)"),
    Variant("rsac_whole_episodes", "rsac", f"{ABL}/rsac_whole_episodes/seed0",
            "RSAC (paper inputs) trained on whole episodes from step 0, batch 8 episodes"),
    Variant("rsac_critic_prev_whole_episodes", "rsac", f"{ABL}/rsac_critic_prev_whole_episodes/seed0",
            "as rsac_whole_episodes, the critic also reads the previous action"),
    Variant("rsac_critic_prev_obs10", "rsac", f"{ABL}/rsac_critic_prev_obs10/seed0",
            "as rsac_critic_prev, input gain 10 on the observation"),
    Variant("rsac_prev_action_obs10", "rsac_prev_action", f"{ABL}/rsac_prev_action_obs10/seed0",
            "RSAC + previous action, input gain 10 on the observation"),
    Variant("sac_obs_scale10", "sac", f"{ABL}/sac_obs_scale10", "SAC-MLP with a fixed input gain of 10 on the Eq. (9) observation"),
    Variant("sac_theta30", "sac", f"{ABL}/sac_theta30", "SAC-MLP, heading bound 30° instead of 90°", THETA30),
    Variant("sac_obs_scale10_theta30", "sac", f"{ABL}/sac_obs_scale10_theta30", "SAC-MLP, input gain 10 and heading bound 30°",
            THETA30),
    Variant("sac_tight", "sac", f"{ABL}/sac_tight",
            "SAC-MLP, bounds 0.5 m / 30° and smaller start offsets (its own, easier start offsets)", TIGHT),
) + tuple(
    # a (nearly) static leader: what each shipped controller converges to, and whether it drifts
    Variant(f"{c}_static_leader", c, ck, f"{label}, leader max speed 0.05 m/s", max_speed=0.05)
    for c, ck, label in (("rsac", "checkpoints/rsac/seed0", "shipped RSAC"),
                         ("rsac_prev_action", "checkpoints/rsac_prev_action/seed0", "shipped RSAC + previous action"),
                         ("sac", "checkpoints/sac/seed0", "shipped SAC-MLP"), ("pid", None, "PID, paper gains"))
) + tuple(
    Variant(f"pid_tuned_v{v}", "pid_tuned", None, f"reference: PID re-tuned by hand (kp 2, ki 1), {v} m/s", max_speed=v)
    for v in (0.4, 0.8, 1.0, 1.5)
)


def available(variants=VARIANTS) -> list[Variant]:
    """Variants whose weights are in this checkout (a variant without weights is skipped, not faked)."""
    return [v for v in variants if v.checkpoint is None or (REPO_ROOT / v.checkpoint / "policy.json").is_file()]


def run_variant(v: Variant, out_root: Path, episodes: int = 10, seed: int = 0) -> dict:
    from repro.experiments.random_motion import run_random_motion
    from repro.experiments.summary import write_outputs
    env_cfg = load_env_config(REPO_ROOT / v.env_config)
    ck = REPO_ROOT / v.checkpoint if v.checkpoint else None
    traces, summary = run_random_motion(v.controller, v.max_speed, episodes, seed, env_cfg, ck)
    summary["variant"] = v.name
    write_outputs(Path(out_root) / v.name, summary, traces)
    return summary
