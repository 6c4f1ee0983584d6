"""The measured variants of RESULTS.md: one list (the ``variants:`` of ``configs/runs.yaml``), evaluated on the Fig. 8
protocol.

Each variant is a trained checkpoint (``repro train`` with the config named in its
``policy.json``) plus the environment config it was trained on (the observation normalisation
of Eq. 9 depends on the bounds). All of them run the same evaluation as Fig. 8 at one speed:
10 episodes, seeds 0-9, leader max speed 1.0 m/s unless stated. ``repro eval ablations`` runs
them; ``repro report`` tabulates them.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from pydantic import Field

from repro.config import _Model, load_env_config, parse_model
from repro.io import REPO_ROOT, read_json
from repro.runs import CATALOGUE, section

VARIANTS_FILE = CATALOGUE  # its variants: section


class Variant(_Model):
    name: str  # results/ablations/<name>/
    controller: str  # controller kind of repro/registry.py
    checkpoint: str | None  # policy folder, relative to the repository root (None: not trained)
    what: str  # one line for the results table
    env_config: str = "configs/env.yaml"  # the config it was trained on, relative to the repository root
    max_speed: float = Field(1.0, ge=0.05, le=3.0)
    actor_window: int | None = Field(None, ge=1, le=2000)  # re-run the actor from zero over the last N steps


class VariantList(_Model):
    variants: list[Variant]


@lru_cache(maxsize=1)
def variants() -> tuple[Variant, ...]:
    return tuple(parse_model(VariantList, {"variants": section("variants")}, VARIANTS_FILE).variants)


def variant_with(controller: str, max_speed: float) -> str:
    """Name of the first variant of ``controller`` at ``max_speed`` (e.g. the tuned-PID reference)."""
    return next((v.name for v in variants() if v.controller == controller and v.max_speed == max_speed), "")


def long_runs(root: Path, min_steps: int) -> list[str]:
    """Checkpoint folders (relative to ``root``) of variants trained for at least ``min_steps`` env steps."""
    out: list[str] = []
    for v in variants():
        meta = root / v.checkpoint / "policy.json" if v.checkpoint else None
        if v.checkpoint and meta and meta.is_file() and read_json(meta).get("env_steps", 0) >= min_steps:
            out.append(v.checkpoint)
    return out


def available(selected=None) -> list[Variant]:
    """Variants whose weights are in this checkout (a variant without weights is skipped, not faked)."""
    return [
        v
        for v in (selected or variants())
        if v.checkpoint is None or (REPO_ROOT / v.checkpoint / "policy.json").is_file()
    ]


def run_variant(v: Variant, out_root: Path, episodes: int = 10, seed: int = 0) -> dict:
    from repro.experiments.random_motion import run_random_motion
    from repro.experiments.summary import write_outputs

    env_cfg = load_env_config(REPO_ROOT / v.env_config)
    ck = REPO_ROOT / v.checkpoint if v.checkpoint else None
    # a catalogued variant is checked on its actor's form: several are critic ablations (repro.learn.form)
    traces, summary, tm = run_random_motion(
        v.controller, v.max_speed, episodes, seed, env_cfg, ck, actor_window=v.actor_window, check_critic=False
    )
    summary["variant"] = v.name
    write_outputs(Path(out_root) / v.name, summary, traces, tm)
    return summary
