"""RESULTS.md's and docs/diagnosis.md's topology section (issue 40): the learned residual on the string-damped
observer on the 50- and 100-robot columns, the attempts behind it, and the V formed against its physical bound."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from repro import registry
from repro import results as R
from repro import runs as catalogue
from repro.experiments import strings as S
from repro.report.common import load_json
from repro.report.strings import column_mean as _mean
from repro.report.strings import last_over_first as _ratio
from repro.report.strings import seed_summaries

STRING_LEARNED = registry.STRING_RESIDUAL
FORMING_LEARNED = registry.FORMING_RESIDUAL
BAR_SIZES = (50, 100)  # the bar's columns
ATTEMPTS_DIR = "residual_string"  # results/diagnostics/<this>/<run id>/<column>/summary.json (seed 0 of each attempt)
ATTEMPT_COLUMNS = ("column_20", "column_50", "column_100")  # column_20 on the tuning seeds 1000-1001, the others seed 0
FORMING_DIR = "residual_forming"  # results/diagnostics/<this>/<run id>/summary.json (the V, seed 0 of each attempt)
ATTEMPT_TAG, FORMING_TAG = "residual-string-attempt", "residual-forming-attempt"


def bar_rows(results: Path) -> list[dict]:
    """Per bar column: the learned residual's median over weight seeds (3 episodes each) against pid_observer_string's
    3 episodes, and whether each bar item holds."""
    out = []
    for n in BAR_SIZES:
        seeds = list(seed_summaries(results, S.column_name(n), STRING_LEARNED).values())
        ref = S.column_summaries(results, S.column_name(n)).get(registry.STRING_REFERENCES[1])
        if not seeds or ref is None:
            continue
        mean, ratio = float(np.median([_mean(s) for s in seeds])), float(np.median([_ratio(s) for s in seeds]))
        lost = sum(S.lost_total(s) for s in seeds)
        peak = float(np.median([s["string_stability"].get("successive_peak_ratio_max", np.nan) for s in seeds]))
        out.append(
            {
                "robots": n,
                "seeds": len(seeds),
                "mean": mean,
                "ratio": ratio,
                "lost": lost,
                "peak_ratio": peak,
                "per_seed": [(_mean(s), _ratio(s), S.lost_total(s)) for s in seeds],
                "ref_mean": _mean(ref),
                "ref_ratio": _ratio(ref),
                "ref_lost": S.lost_total(ref),
                "ref_peak_ratio": ref["string_stability"].get("successive_peak_ratio_max", float("nan")),
                "met": lost == 0 and ratio <= 1.0 and mean < _mean(ref),
            }
        )
    return out


def bar_table(results: Path) -> str:
    rows = bar_rows(results)
    if not rows:
        return "_no column runs yet: `./reproduce.sh formations`_\n"
    lines = [
        f"| robots | `{STRING_LEARNED}` per seed: mean [m], last/first, lost | median: mean, last/first, "
        "successive peak ratio | `pid_observer_string`: mean, last/first, lost, peak ratio | bar |",
        "|---|---|---|---|---|",
    ]
    for r in rows:
        per = " / ".join(f"{m:.3f}, {q:.2f}, {lo}" for m, q, lo in r["per_seed"])
        checks = (("lost", r["lost"] > 0), ("last/first", r["ratio"] > 1.0), ("mean", r["mean"] >= r["ref_mean"]))
        why = [k for k, bad in checks if bad]
        lines.append(
            f"| {r['robots']} | {per} | {r['mean']:.3f}, {r['ratio']:.2f}, {r['peak_ratio']:.2f} | "
            f"{r['ref_mean']:.3f}, {r['ref_ratio']:.2f}, {r['ref_lost']}, {r['ref_peak_ratio']:.2f} | "
            f"{'**met**' if r['met'] else 'no: ' + ', '.join(why)} |"
        )
    return "\n".join(lines) + "\n"


def bar_verdict(results: Path) -> str:
    rows = bar_rows(results)
    if not rows:
        return "(not run yet)"
    met = [r["robots"] for r in rows if r["met"]]
    goal = next((r for r in rows if r["robots"] == 100), None)
    goal_txt = (
        f"; the goal at 100 robots (mean <= 0.10 m, last/first <= 1.0) is "
        f"{'met' if goal['mean'] <= 0.10 and goal['ratio'] <= 1.0 else 'not met'} ({goal['mean']:.3f} m)"
        if goal
        else ""
    )
    sizes = [r["robots"] for r in rows]
    where = (
        "on every column (" + " and ".join(map(str, sizes)) + " robots)"
        if met == sizes
        else ("on the " + " and ".join(map(str, met)) + "-robot column only" if met else "on no column")
    )
    return f"the bar holds {where}{goal_txt}"


def _attempt_runs(tag: str) -> list:
    return catalogue.runs(tag=tag)


def attempts_table(results: Path) -> str:
    """Seed 0 of every catalogued attempt at rsac_residual_string, on the tuning column (column_20, tuning seeds
    1000-1001: the choice) and on the held-out 50- and 100-robot columns (seed 0), beside pid_observer_string."""
    root = Path(results) / R.DIAGNOSTICS / ATTEMPTS_DIR
    rows = [(registry.STRING_REFERENCES[1], "the base alone", root / registry.STRING_REFERENCES[1])]
    rows += [(r.id, r.label, root / r.id.removeprefix("ablations/")) for r in _attempt_runs(ATTEMPT_TAG)]
    shipped = f"{STRING_LEARNED}/seed0"
    rows.append((shipped, "**shipped**: vx only, chains of 5, 10 and 15 followers", root / shipped))
    lines = [
        "| run | what changes | column_20 (tuning): score, mean, last/first, lost | column_50: mean, last/first, "
        "lost | column_100: mean, last/first, lost |",
        "|---|---|---|---|---|",
    ]
    for rid, label, d in rows:
        cells = []
        for col in ATTEMPT_COLUMNS:
            s = load_json(d / col / R.SUMMARY)
            if s is None:
                cells.append("-")
                continue
            head = f"{S.score(s):.3f}, " if col == ATTEMPT_COLUMNS[0] else ""
            cells.append(f"{head}{_mean(s):.3f}, {_ratio(s):.2f}, {S.lost_total(s)}")
        lines.append(f"| `{rid}` | {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _chosen_row(folder: Path) -> dict | None:
    """The chosen weights' row of a `select_on: v_shape_starts` run (its policy.json), or None for a run that chose
    none."""
    best = (load_json(Path(folder) / "policy.json") or {}).get("best") or {}
    row = (best.get("candidate_rows") or {}).get(str(best.get("env_steps")))
    return row if best.get("selected_on") == "v_shape_starts" else None


def _validation(folder: Path) -> str:
    """The mean time to form over the perturbed V starts that run chose its weights on, or "-"."""
    row = _chosen_row(folder)
    return "-" if row is None else f"{row['score']:.2f}"


HELDOUT = "heldout_starts.json"  # docs/probes/forming_validation.py --test --out: 30 further perturbed starts (0.23.0)


def _heldout_file(results: Path) -> dict[str, dict]:
    """Catalogue id -> the run's row on the held-out perturbed starts (empty before the probe has run)."""
    return (load_json(Path(results) / R.DIAGNOSTICS / FORMING_DIR / HELDOUT) or {}).get("runs", {})


def _heldout(row: dict | None) -> str:
    return "-" if row is None else f"{row['score']:.2f}"


def forming_table(results: Path) -> str:
    """Every catalogued attempt at a residual that forms the V fast and the shipped seeds: the V (seed 0), and for a
    run that chose its weights on perturbed V starts, what they scored there and on 30 starts no choice has seen."""
    root = Path(results) / R.DIAGNOSTICS / FORMING_DIR
    heldout = _heldout_file(results)
    lines = [
        "| run | what changes | time to form [s] | time to settle [s] | mean distance error [m] | choice: mean time to "
        "form on 10 perturbed starts [s] | held out: on 30 further starts [s] |",
        "|---|---|---|---|---|---|---|",
    ]
    when = lambda t: "never" if t is None else f"{t:.1f}"
    rows = [(r.id, r.label, r.folder, root / r.id.removeprefix("ablations/")) for r in _attempt_runs(FORMING_TAG)]
    shipped = registry.get(FORMING_LEARNED)
    rows += [
        (f"{FORMING_LEARNED}/seed{k}", "**shipped**", shipped.checkpoint(k), root / FORMING_LEARNED / f"seed{k}")
        for k in range(3)
    ]
    for rid, label, folder, out in rows:
        s = load_json(out / R.SUMMARY)
        if s is None or folder is None:
            continue
        lines.append(
            f"| `{rid}` | {label} | {when(s.get('time_to_form_s'))} | {when(s.get('time_to_settle_s'))} | "
            f"{_mean(s):.3f} | {_validation(folder)} | {_heldout(heldout.get(rid))} |"
        )
    return "\n".join(lines) + "\n"


NOT_RUN_FORMATIONS = "_not run yet: `./reproduce.sh formations`_"


def _forming_times(results: Path) -> list[str]:
    """The shipped forming residual's time to form Fig. 7's V per weight seed ("2.1", or "never"), from its
    diagnostics (``./reproduce.sh formations``)."""
    root = Path(results) / R.DIAGNOSTICS / FORMING_DIR / FORMING_LEARNED
    return [
        "never" if (t := s.get("time_to_form_s")) is None else f"{t:.1f}"
        for k in range(3)
        if (s := load_json(root / f"seed{k}" / R.SUMMARY)) is not None
    ]


def forming_seeds(results: Path) -> str:
    """Those times as prose ("2.1, 1.9 and 2.2 s")."""
    times = _forming_times(results)
    if not times:
        return NOT_RUN_FORMATIONS
    return (", ".join(times[:-1]) + " and " + times[-1] if len(times) > 1 else times[0]) + " s"


def fig7_forms_table(results: Path) -> str:
    p = Path(results) / "fig7_forms_table.md"
    return p.read_text() if p.is_file() else "_not run yet: `./reproduce.sh fig7-forms`_\n"


def forming_bound_line(results: Path) -> str:
    b = load_json(Path(results) / R.V_SHAPE / "forming_bound.json")
    if b is None or b.get("bound_s") is None:
        return "(not computed yet: `./reproduce.sh fig7-forms`)"
    per = ", ".join(f"{f} {p['chained_s']:.2f} s" for f, p in b["per_follower"].items() if p["chained_s"] is not None)
    return f"{b['bound_s']:.2f} s ({b['bound_control_periods_s']:.1f} s on the 0.1 s control grid; {per})"


def _heldout_runs(results: Path, prefix: str) -> list[dict]:
    """The held-out rows of ``prefix``'s seed 0, 1, 2 (catalogue ids ``prefix/seedK``) that exist."""
    runs = _heldout_file(results)
    return [runs[f"{prefix}/seed{k}"] for k in range(3) if f"{prefix}/seed{k}" in runs]


def _seed_cells(scores: list[float]) -> str:
    """Two table cells: the seeds' scores, and their median ("- | -" for none; one seed has no median)."""
    if not scores:
        return "- | -"
    cells = ", ".join(f"{x:.2f}" for x in scores)
    return f"{cells} (seed 0) | -" if len(scores) == 1 else f"{cells} | {np.median(scores):.2f}"


def forming_choice(prefix: str) -> str:
    """What the chosen weights of ``prefix``'s seeds scored on the 10 perturbed starts they were chosen on (their
    policy.json), and the median: two table cells."""
    rows = (_chosen_row(registry.CHECKPOINTS / prefix / f"seed{k}") for k in range(3))
    return _seed_cells([row["score"] for row in rows if row is not None])


def forming_heldout(results: Path, prefix: str) -> str:
    """The seeds' mean times to form on the 30 held-out perturbed starts, and their median: two table cells."""
    return _seed_cells([r["score"] for r in _heldout_runs(results, prefix)])


def forming_heldout_median(results: Path, prefix: str) -> str:
    rows = _heldout_runs(results, prefix)
    return f"{np.median([r['score'] for r in rows]):.2f}" if rows else "(not run)"


def forming_seeds_list(results: Path) -> str:
    """The same times comma-separated, for a table cell ("2.0, 1.9, 1.9")."""
    return ", ".join(_forming_times(results)) or NOT_RUN_FORMATIONS


def values(results: Path) -> dict[str, Any]:
    return {
        "FORMING_CHOICE": forming_choice,
        "FORMING_HELDOUT": lambda prefix: forming_heldout(results, prefix),
        "FORMING_HELDOUT_MEDIAN": lambda prefix: forming_heldout_median(results, prefix),
        "FORMING_SEEDS_LIST": forming_seeds_list(results),
        "FORMING_BOUND_LINE": forming_bound_line(results),
        "TOPOLOGY_BAR_TABLE": bar_table(results),
        "TOPOLOGY_BAR_VERDICT": bar_verdict(results),
        "TOPOLOGY_ATTEMPTS_TABLE": attempts_table(results),
        "TOPOLOGY_FORMING_TABLE": forming_table(results),
        "FORMING_SEEDS": forming_seeds(results),
        "FIG7_FORMS_TABLE": fig7_forms_table(results),
    }
