"""Issue 17's tables: the fair comparison at the conditions that matter, the adaptive RSACs' bar, memory,
smoothness and their training curves (from the committed robustness sweep and the run folders)."""

from __future__ import annotations

import json
from pathlib import Path

from repro import registry
from repro import results as R
from repro.report.common import (
    ADAPTIVE,
    BEYOND,
    HARSH,
    LABEL,
    PAPER_POINT,
    PLANT,
    _best_classical,
    _cell,
    _median,
    _robustness,
    _row,
    _versus_best,
    load_json,
)


def fair_comparison_table(results: Path) -> str:
    """Every controller built from the nominal config, at the harsh, beyond-range and plant points."""
    rob = _robustness(results)
    if not rob or not rob.get("median_rows"):
        return "_no robustness sweep with medians yet: `./reproduce.sh robustness`_\n"
    med = _median(rob)
    shown = [c for c in rob["controllers"] if c not in registry.classical_references()]
    rows = [
        "| condition | best classical (nominal config) | " + " | ".join(LABEL.get(c, c) for c in shown) + " |",
        "|---|---|" + "---|" * len(shown),
    ]
    for axis, value in (PAPER_POINT, *HARSH, *BEYOND, *PLANT):
        best = _best_classical(med, axis, value)
        b = f"{LABEL[best[0]]}: {_cell(best[1])}" if best else "-"
        rows.append(
            f"| {axis} = {value:g} | {b} | " + " | ".join(_cell(_row(med, c, axis, value)) for c in shown) + " |"
        )
    return "\n".join(rows) + "\n"


def adaptive_bar(results: Path) -> str:
    """Issue 17's bar for each adaptive RSAC, from the committed sweep (median over weight seeds)."""
    from repro.experiments.robustness import AXES, in_training_range

    rob = _robustness(results)
    if not rob or not rob.get("median_rows"):
        return "_no robustness sweep with medians yet_"
    med = _median(rob)
    obs_rate = (_row(med, registry.OBSERVER_PID, *PAPER_POINT) or {}).get("command_rate_mean")
    lines = []
    for c in ADAPTIVE:
        if not _row(med, c, *PAPER_POINT):
            continue
        seeds = len(_row(med, c, *PAPER_POINT)["weights_seeds"])
        lost = [
            f"{a}={v:g}"
            for a in AXES
            for v in AXES[a]
            if in_training_range(a, v) and (_row(med, c, a, v) or {}).get("lost", 0) > 0
        ]
        harsh = [(a, v) for a, v in HARSH if in_training_range(a, v)]  # delay >= 0.3, loss >= 0.3, noise >= 0.03 inside
        losing = [
            f"{a}={v:g} ({r['distance_m']:.3f} vs {LABEL[b[0]]} {b[1]['distance_m']:.3f})"
            for a, v, r, b in _versus_best(med, c, harsh)[1]
        ]
        wins = [
            f"{a}={v:g} ({r['distance_m']:.3f} vs {b[1]['distance_m']:.3f})"
            for a, v, r, b in _versus_best(med, c, (*HARSH, *BEYOND, *PLANT))[0]
        ]
        p = _row(med, c, *PAPER_POINT)
        rate = p.get("command_rate_mean")
        ok = (
            seeds >= 3
            and not lost
            and not losing
            and p["distance_m"] <= 0.10
            and rate is not None
            and obs_rate is not None
            and rate <= obs_rate
        )
        n_lost = sum(1 for a in AXES for v in AXES[a] if in_training_range(a, v))
        lines.append(
            f"| {LABEL[c]} | {seeds} | {p['distance_m']:.3f} | {rate:.2f} ({obs_rate:.2f}) | "
            f"{_points_cell(lost, n_lost, ', ')} | {_points_cell(losing, len(harsh), '; ')} | "
            f"{_points_cell(wins, len((*HARSH, *BEYOND, *PLANT)), '; ')} | {'**met**' if ok else '**not met**'} |"
        )
    head = [
        "| form | weight seeds | paper point [m] (bar 0.10) | command rate (observer) | lost leaders inside "
        "the ranges at | "
        "not below the best classical at (harsh, in range) | below it at (harsh, beyond, plant) | issue 17's bar |",
        "|---|---|---|---|---|---|---|---|",
    ]
    return "\n".join(head + lines) if lines else "_no adaptive controller in the sweep yet_"


def _points_cell(points: list[str], of: int, sep: str) -> str:
    """A table cell naming a few sweep points, or counting many (the robustness figure draws them all)."""
    if not points:
        return "none"
    if len(points) <= 2:
        return sep.join(points)
    return f"{len(points)} of {of} points ([figure](results/robustness/robustness_axes.png))"


def memory_verdict(results: Path) -> str:
    """Does memory adapt? The adaptive RSACs against the memory-less adaptive SAC-MLP, point by point."""
    rob = _robustness(results)
    mlp = next((c for c in ADAPTIVE if registry.get(c).algo == registry.get(registry.MEMORYLESS).algo), None)
    if not rob or not rob.get("median_rows") or mlp is None:
        return "_no adaptive sweep yet_"
    med = _median(rob)
    pts = [PAPER_POINT, *HARSH, *BEYOND, *PLANT]
    out = []
    for c in ADAPTIVE:
        if c == mlp:
            continue
        pairs = [(_row(med, c, a, v), _row(med, mlp, a, v)) for a, v in pts]
        pairs = [(x, y) for x, y in pairs if x and y]
        if pairs:
            wins = sum(x["distance_m"] < y["distance_m"] for x, y in pairs)
            out.append(f"{LABEL[c]} is below {LABEL[mlp]} at {wins} of {len(pairs)} points")
    return "; ".join(out) + "." if out else "_no adaptive sweep yet_"


def smoothness_table(results: Path, speed: float = 1.0) -> str:
    """Command rate and CAPS smoothness of every Fig. 8 controller at one speed (its summary.json)."""
    rows = [
        "| controller | command rate (mean \\|dvx\\|+\\|dvy\\|+\\|dwz\\| per step) | \\|dvx\\| | \\|dvy\\| | "
        "\\|dwz\\| | "
        "CAPS smoothness Sm (lower is smoother) | mean distance [m] |",
        "|---|---|---|---|---|---|---|",
    ]
    for c in registry.sweep_controllers():
        s = load_json(results / R.RANDOM_MOTION / c / f"v{speed:.1f}" / R.SUMMARY)
        if s and "command_rate_mean" in s:
            rows.append(
                f"| {LABEL[c]} | {s['command_rate_mean']:.3f} | {s['command_rate_vx']:.3f} | "
                f"{s['command_rate_vy']:.3f} | "
                f"{s['command_rate_wz']:.3f} | {s['command_smoothness_caps']:.4f} | {s['distance_error_mean_m']:.3f} |"
            )
    return (
        "\n".join(rows) + "\n" if len(rows) > 2 else "_no Fig. 8 runs with command rates yet: `./reproduce.sh fig8`_\n"
    )


def adaptive_curve(checkpoints: Path) -> str:
    """First and last training evaluation (return, distance) of each adaptive controller's seeds, and where the best
    fell."""
    rows = []
    for c in ADAPTIVE:
        for d in sorted((checkpoints / c).glob("seed*")):
            evals = (
                [json.loads(x) for x in (d / R.LOG).read_text().splitlines() if '"eval_return"' in x]
                if (d / R.LOG).is_file()
                else []
            )
            if len(evals) >= 2:
                best = max(evals, key=lambda r: r["eval_return"])
                rows.append((c, d.name, evals[0], evals[-1], best))
    if not rows:
        return "no adaptive training logs"
    late = sum(1 for *_, b in rows if b["env_steps"] >= 240_000)
    out = [
        f"{late} of {len(rows)} runs had their best evaluation in the last 60k of 300k env steps:",
        "",
        "| run | first eval return | last eval return | best at |",
        "|---|---|---|---|",
    ]
    out += [
        f"| {c} {s} | {a['eval_return']:.0f} at {a['env_steps'] // 1000}k | {z['eval_return']:.0f} at "
        f"{z['env_steps'] // 1000}k | "
        f"{b['env_steps'] // 1000}k |"
        for c, s, a, z, b in rows
    ]
    return "\n".join(out)


def adaptive_summary(results: Path) -> str:
    """One sentence: the adaptive form with the lowest median error over the harsh in-range points, its
    range there, where it beats the best classical controller and where not, and the bar."""
    from repro.experiments.robustness import in_training_range

    rob = _robustness(results)
    if not rob or not rob.get("median_rows"):
        return "(run ./reproduce.sh robustness)"
    med = _median(rob)
    harsh = [(a, v) for a, v in HARSH if in_training_range(a, v)]
    scored = []
    for c in ADAPTIVE:
        rows = [_row(med, c, a, v) for a, v in harsh]
        if all(rows):
            scored.append((sum(r["distance_m"] for r in rows) / len(rows), c, rows))
    if not scored:
        return "(run ./reproduce.sh robustness)"
    _, c, rows = min(scored)
    short = lambda a, v: f"{a.replace('_s', '').replace('_m', '')} {v:g}"
    wins, losses = ([short(a, v) for a, v, _, _ in side] for side in _versus_best(med, c, (*HARSH, *BEYOND)))
    p = _row(med, c, *PAPER_POINT)
    d = [r["distance_m"] for r in rows]
    return (
        f"the best adaptive form, {LABEL[c]} (median of {len(p['weights_seeds'])} seeds), holds "
        f"{min(d):.2f}-{max(d):.2f} m "
        f"at every harsh point inside its training ranges and {p['distance_m']:.3f} m at the paper's point; it "
        "is below "
        f"the best classical controller (built from the nominal figures) at {', '.join(wins) or 'no point'} and above "
        f"it at {', '.join(losses) or 'no point'}; issue 17's bar is "
        f"{'met' if '**met**' in adaptive_bar(results) else 'not met'}"
    )
