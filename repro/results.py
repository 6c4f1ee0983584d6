"""The results tree as a named interface: every result artefact, its path template and the command that makes it.

Writers (the CLI defaults, ``repro.paper``, the experiments, ``reproduce.sh`` where it can) and readers
(``repro.report``) take paths from here instead of spelling them, so the layout is written down once::

    from repro import results as R
    R.path("random_motion_summary", controller="rsac", speed=1.0)   # results/random_motion/rsac/v1.0/summary.json
    R.load("robustness_sweep")                                       # the JSON, or None when it was never made
    R.missing("robustness_sweep")                                    # "_not made yet: run `./reproduce.sh robustness`_"

A template's fields are ``str.format`` fields; ``{speed:.1f}`` speeds are written with one decimal.
Paths are relative to a results root (default ``results/``) or a checkpoints root (``checkpoints/``).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from repro.io import REPO_ROOT

RESULTS_ROOT = REPO_ROOT / "results"
CHECKPOINTS_ROOT = REPO_ROOT / "checkpoints"


@dataclass(frozen=True)
class Artefact:
    template: str  # relative to its root, with str.format fields
    command: str  # what writes it
    root: str = "results"  # "results" | "checkpoints"


ARTEFACTS: dict[str, Artefact] = {
    # the paper's figures (./reproduce.sh fig6 ... fig9)
    "random_motion_summary": Artefact("random_motion/{controller}/v{speed:.1f}/summary.json", "./reproduce.sh fig8"),
    "random_motion_dir": Artefact("random_motion/{controller}", "./reproduce.sh fig8"),
    "random_motion_root": Artefact("random_motion", "./reproduce.sh fig8"),
    "random_motion_compare": Artefact("random_motion/compare_v{speed:.1f}.rrd", "./reproduce.sh fig8"),
    "v_shape_summary": Artefact("v_shape/{controller}/summary.json", "./reproduce.sh fig7"),
    "figure": Artefact("{name}.png", "./reproduce.sh all"),
    "figure_table": Artefact("{name}_table.{ext}", "./reproduce.sh all"),
    "report": Artefact("report.md", "repro report"),
    # cost
    "bench": Artefact("bench.json", "repro bench"),
    "profile": Artefact("profile.json", "repro bench --profile"),
    "throughput": Artefact("throughput.json", "repro bench --train-steps 20000"),
    "benchmarks": Artefact("benchmarks/benchmarks.json", "./reproduce.sh bench"),
    # beyond the paper
    "ablation_summary": Artefact("ablations/{name}/summary.json", "./reproduce.sh ablations"),
    "robustness_sweep": Artefact("robustness/robustness.json", "./reproduce.sh robustness"),
    "robustness_md": Artefact("robustness/robustness.md", "./reproduce.sh robustness"),
    # one job of the committed sweep (its key: a row's ``job``), with its per-episode lists
    "robustness_job_summary": Artefact("robustness/jobs/{job}/summary.json", "./reproduce.sh robustness"),
    "diagnosis_summary": Artefact(
        "diagnostics/{name}/{point}/summary.json", "repro sweep robustness (a diagnosis run)"
    ),
    "diagnostics_root": Artefact("diagnostics", "repro sweep robustness (a diagnosis run)"),
    "formations_root": Artefact("formations", "./reproduce.sh formations"),
    "formation_summary": Artefact("formations/{formation}/{controller}/summary.json", "./reproduce.sh formations"),
    "formation_cost_md": Artefact("formations/cost/cost.md", "repro eval formation-cost"),
    "ladder_summary": Artefact("ladder/{rung}/{controller}/summary.json", "./reproduce.sh ladder"),
    "ladder_root": Artefact("ladder", "./reproduce.sh ladder"),
    "checks_root": Artefact("checks", "./reproduce.sh checks"),
    # `repro eval validate` of the residual's candidates on the tuning seeds, one file per recipe (tag "" = the first)
    "residual_validation": Artefact(
        "diagnostics/residual_validation{tag}.json",
        "repro eval validate --controller rsac_residual --checkpoints DIR,... --out "
        "results/diagnostics/residual_validation{tag}.json",
    ),
    # `repro eval validate --against` of the residual's weights on 40 fresh leader motions (seeds 2000-2039), each
    # episode paired with its base alone's on the same motion (tag: the recipe, as residual_validation's)
    "residual_fresh": Artefact(
        "diagnostics/residual_fresh{tag}.json",
        "repro eval validate --controller rsac_residual --checkpoints DIR,... --against "
        "pid_observer_adaptive --episodes 40 --first-seed 2000 --out results/diagnostics/residual_fresh{tag}.json",
    ),
    # the classical rivals on the same 40 fresh motions (one `repro eval validate --controller C --episodes 40
    # --first-seed 2000` row each): the bar's comparison on motions no sweep uses
    "classical_fresh": Artefact(
        "diagnostics/classical_fresh.json",
        "repro eval validate --controller C --episodes 40 --first-seed 2000 --out F.json (C: pid, pid_tuned, "
        "pid_observer)",
    ),
    # the base and its bank's parts on the 20 selection motions (seeds 1000-1019), one `repro eval validate` row each:
    # pid_observer_adaptive as shipped, built from configs/ablations/observer_adaptive_{known_delay,nominal_sigma}.yaml
    # (--classical-config), and pid_tuned
    "base_parts": Artefact(
        "diagnostics/base_parts.json",
        "repro eval validate --controller C [--classical-config F] --episodes 20 --out F.json (one row each)",
    ),
    # the base with and without its blend toward the raw PID (0.18.0) on the 20 selection motions, one `repro eval
    # validate` row each: configs/ablations/observer_adaptive_no_blend.yaml (--classical-config), as shipped, pid_tuned
    "base_blend": Artefact(
        "diagnostics/base_blend.json",
        "repro eval validate --controller C [--classical-config F] --episodes 20 --out F.json (one row each)",
    ),
    # a committed sweep's residual and classical rows, kept when the residual's weights change (tag: the recipe)
    "residual_sweep": Artefact(
        "diagnostics/residual_sweep{tag}.json", "./reproduce.sh robustness (then the rows kept)"
    ),
    # pid_observer_adaptive's committed sweep rows before and after tuning stage {stage} (issue 39)
    "adaptive_stage_rows": Artefact(
        "diagnostics/adaptive_stage{stage}.json", "python docs/probes/adaptive_stage_rows.py BEFORE OUT.json WHAT"
    ),
    # 0.24.0's shipping rule for the residual retrained on the stage-6 base, applied to the committed sweep
    "residual_startup_choice": Artefact(
        "diagnostics/residual_startup_choice.json", "python docs/probes/startup_choice.py BEFORE OUT.json"
    ),
    # 0.25.0's, the same rule for the residual retrained on the stage-7 base
    "residual_schedule_choice": Artefact(
        "diagnostics/residual_schedule_choice.json", "python docs/probes/startup_choice.py BEFORE OUT.json"
    ),
    # 0.25.0's stage 7, not adopted: its grid as the tuning wrote it, and the base of both stages on 40 fresh motions
    "adaptive_stage_grid": Artefact(
        "diagnostics/adaptive_stage{stage}_grid.json",
        "python docs/probes/delay0_probe.py grid",
    ),
    "adaptive_stage_fresh": Artefact(
        "diagnostics/adaptive_stage{stage}_fresh.json", "python docs/probes/delay0_probe.py fresh"
    ),
    # 0.26.0's stage 8 (the delay dwell, not adopted), condition by condition on the tuning seeds
    "adaptive_stage8_conditions": Artefact(
        "diagnostics/adaptive_stage8_conditions.json", "python docs/probes/residual_delay0_probe.py dwell-conditions"
    ),
    # 0.26.0: two more ways past a manoeuvre's wrong delay (a slew limit, capture-time evidence), not adopted
    "adaptive_evidence_variants": Artefact(
        "diagnostics/adaptive_evidence_variants.json", "python docs/probes/residual_delay0_probe.py evidence-variants"
    ),
    # 0.26.0: the residual with no delay, three interventions on 40 fresh motions (what: pin_<axis>_<value>,
    # scale_<axis>_<value>, trained)
    "residual_delay0_probe": Artefact(
        "diagnostics/residual_delay0_{what}.json", "python docs/probes/residual_delay0_probe.py WHAT ..."
    ),
    "critic_probe": Artefact(
        "diagnostics/critic_probe_{name}_seed{seed}.json", "python -m repro.experiments.critic_probe"
    ),
    # trained weights
    "run_metadata": Artefact(
        "{controller}/seed{seed}/policy.json", "repro train {controller} --seed {seed}", root="checkpoints"
    ),
    "run_log": Artefact(
        "{controller}/seed{seed}/log.jsonl", "repro train {controller} --seed {seed}", root="checkpoints"
    ),
    "run_dir": Artefact("{controller}/seed{seed}", "repro train {controller} --seed {seed}", root="checkpoints"),
}


def _root(a: Artefact, root: Path | None) -> Path:
    if root is not None:
        return Path(root)
    return CHECKPOINTS_ROOT if a.root == "checkpoints" else RESULTS_ROOT


def artefact(name: str, /) -> Artefact:
    if name not in ARTEFACTS:
        raise KeyError(f"unknown result artefact {name!r}; known: {', '.join(ARTEFACTS)}")
    return ARTEFACTS[name]


def path(name: str, root: Path | None = None, /, **fields: object) -> Path:
    """Where artefact ``name`` lies (under ``root``: default ``results/`` or ``checkpoints/``)."""
    a = artefact(name)
    return _root(a, root) / a.template.format(**fields)


def command(name: str, /, **fields: object) -> str:
    """The command that writes artefact ``name``."""
    a = artefact(name)
    try:
        return a.command.format(**fields)
    except KeyError:
        return a.command


def load(name: str, root: Path | None = None, /, **fields: object) -> dict | None:
    """The artefact's JSON, or None when it is missing or unreadable (a page then names :func:`command`)."""
    try:
        return json.loads(path(name, root, **fields).read_text())
    except (OSError, ValueError):
        return None


def text(name: str, root: Path | None = None, /, **fields: object) -> str | None:
    p = path(name, root, **fields)
    return p.read_text() if p.is_file() else None


def missing(name: str, /, **fields: object) -> str:
    """What a page shows in place of an artefact that was never made."""
    return f"_not made yet: run `{command(name, **fields)}`_"


# The layout's names, for readers that walk a folder (a table over every ablation, every ladder rung) rather
# than name one artefact. Pages take these instead of spelling them.
RANDOM_MOTION, V_SHAPE, ABLATIONS, ROBUSTNESS = "random_motion", "v_shape", "ablations", "robustness"
DIAGNOSTICS, FORMATIONS, LADDER, CHECKS, BENCHMARKS = "diagnostics", "formations", "ladder", "checks", "benchmarks"
SUMMARY, POLICY, LOG = (
    "summary.json",
    "policy.json",
    "log.jsonl",
)  # a run folder's summary, a training run's metadata and log
BENCH_JSON, PROFILE_JSON, THROUGHPUT_JSON = "bench.json", "profile.json", "throughput.json"
BENCHMARKS_JSON, ROBUSTNESS_JSON, ROBUSTNESS_MD = "benchmarks.json", "robustness.json", "robustness.md"
REPORT_MD, COST_MD, COST = "report.md", "cost.md", "cost"
FIG6_TABLE_CSV, FIG6_TABLE_MD = "fig6_table.csv", "fig6_table.md"
BENCH_ROWS = "benchmarks"  # pytest-benchmark's key for its list of rows


def speed_dir(speed: float) -> str:
    """A random-motion run's folder name for a leader top speed (``v1.0``)."""
    return f"v{speed:.1f}"
