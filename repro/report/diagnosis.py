"""RESULTS.md's one-change diagnosis of the adaptive RSAC (issue 17): the budget, the CAPS terms.

Each diagnosis run is a shipped seed of ``registry.DIAGNOSED_ADAPTIVE`` with one thing changed, evaluated at the
bar's points with ``repro eval random-motion --checkpoint DIR[/policy_final.pt] --max-speed 1.0 --episodes 10 --delay S
--loss P --noise M --out results/diagnostics/<run>/<point>`` (the sweep's protocol and seeds). The
shipped seed 0's numbers at the same points come from the committed sweep (``robustness.json``).
"""

from __future__ import annotations

import json
from pathlib import Path

from repro import registry
from repro import results as R
from repro.report.common import load_json
from repro.runs import section

BASE = registry.DIAGNOSED_ADAPTIVE
# the run lists, as data (what changed, the seed compared with): the diagnosis: section of configs/runs.yaml
RUNS = section("diagnosis")


def _runs(part: str) -> dict[str, tuple[str, int]]:
    return {k: (v["what"], int(v["seed"])) for k, v in (RUNS.get(part) or {}).items()}


_P = RUNS["points"]
# point name -> (sweep axis, sweep value, delay s, loss, noise m): the bar's points and the paper's
POINTS = {
    k: (v["axis"], float(v["value"]), float(v["delay_s"]), float(v["loss"]), float(v["noise_m"])) for k, v in _P.items()
}
BUDGET_RUNS, SPLIT_RUNS, NEXT_RUNS, INPUT_RUNS = _runs("budget"), _runs("split"), _runs("next"), _runs("inputs")


def _cell(s: dict | None) -> str:
    if not s:
        return "-"
    lost = s.get("lost_leader_episodes", s.get("lost", 0))
    d = s.get("distance_error_mean_m", s.get("distance_m"))
    rate = s.get("command_rate_mean")
    return f"{d:.3f}" + (f" ({lost} lost)" if lost else "") + (f", rate {rate:.2f}" if rate is not None else "")


def _shipped(rob: dict, seed: int, base: str = BASE) -> dict:
    return {
        (r["axis"], json.dumps(r["value"])): r
        for r in rob.get("rows", [])
        if r["controller"] == base and r["weights_seed"] == seed
    }


def table(results: Path, runs: dict = BUDGET_RUNS, nominal: str | None = None, base: str = BASE) -> str:
    """Point by point: each diagnosis run of ``runs`` against the shipped weights of its seed of ``base`` (300k for
    the adaptive RSAC), the best classical, and (``nominal``) the sweep's seed 0 of that nominal-trained controller
    as a reference column."""
    results = Path(results)
    rob = load_json(results / R.ROBUSTNESS / R.ROBUSTNESS_JSON) or {}
    med = {(r["controller"], r["axis"], json.dumps(r["value"])): r for r in rob.get("median_rows", [])}
    done = [r for r in runs if (results / R.DIAGNOSTICS / r).is_dir()]
    if not done:
        return "_no diagnosis runs evaluated yet_\n"
    ref = {
        (r["axis"], json.dumps(r["value"])): r
        for r in rob.get("rows", [])
        if nominal and r["controller"] == nominal and r["weights_seed"] == 0
    }
    budget = " (300k)" if base == BASE else ""
    head = (
        "| point | "
        + " | ".join(f"{runs[r][0]}, seed {runs[r][1]}: shipped{budget} → run" for r in done)
        + (f" | {registry.label(nominal)} (nominal-trained, seed 0) |" if ref and nominal else " |")
        + " best classical (nominal-built) |"
    )
    rows = [head, "|---|" + "---|" * (len(done) + bool(ref)) + "---|"]
    for name, (axis, value, *_rest) in POINTS.items():
        key = (axis, json.dumps(value))
        classical = [(c, r) for c in registry.classical_references() if (r := med.get((c, *key)))]
        best = min(classical, key=lambda x: x[1]["distance_m"]) if classical else None
        cells = [
            f"{_cell(_shipped(rob, runs[r][1], base).get(key))} → "
            f"{_cell(load_json(results / R.DIAGNOSTICS / r / name / R.SUMMARY))}"
            for r in done
        ] + ([_cell(ref.get(key))] if ref else [])
        rows.append(
            f"| {name} | "
            + " | ".join(cells)
            + " | "
            + (f"{best[1]['distance_m']:.3f} ({registry.label(best[0])})" if best else "-")
            + " |"
        )
    return "\n".join(rows) + "\n"


def budget_verdict(results: Path, runs: dict = BUDGET_RUNS) -> str:
    """One sentence per diagnosis run of ``runs``: how it moved its shipped seed, and the bar's harsh points it wins."""
    results = Path(results)
    rob = load_json(results / R.ROBUSTNESS / R.ROBUSTNESS_JSON) or {}
    med = {(r["controller"], r["axis"], json.dumps(r["value"])): r for r in rob.get("median_rows", [])}
    out = []
    for run, (what, seed) in runs.items():
        seed0 = _shipped(rob, seed)
        pts = {n: load_json(results / R.DIAGNOSTICS / run / n / R.SUMMARY) for n in POINTS}
        if not all(pts.values()):
            continue
        better, wins, harsh = 0, 0, 0
        for n, (axis, value, *_r) in POINTS.items():
            key = (axis, json.dumps(value))
            old = seed0.get(key)
            better += bool(old and pts[n]["distance_error_mean_m"] < old["distance_m"])
            if n != "paper":
                harsh += 1
                best = min(
                    (med[(c, *key)]["distance_m"] for c in registry.classical_references() if (c, *key) in med),
                    default=None,
                )
                wins += bool(best is not None and pts[n]["distance_error_mean_m"] < best)
        p = pts["paper"]
        out.append(
            f"{what}, seed {seed}: paper point {p['distance_error_mean_m']:.3f} m (shipped seed {seed}: "
            f"{seed0[('delay_s', '0.1')]['distance_m']:.3f} m), command rate {p['command_rate_mean']:.2f}; "
            "lower than the shipped "
            f"seed {seed} at {better} of {len(POINTS)} points; below the best classical controller at {wins} "
            f"of {harsh} harsh points"
        )
    return "; ".join(out) + "." if out else "(no diagnosis run evaluated yet)"


def versus(results: Path, run: str, base: str) -> str:
    """``run`` against the diagnosis run ``base`` it is one change from, at the bar's points: where it is higher,
    and both at the paper's point (error and command rate)."""
    results = Path(results)
    a = {n: load_json(results / R.DIAGNOSTICS / run / n / R.SUMMARY) for n in POINTS}
    b = {n: load_json(results / R.DIAGNOSTICS / base / n / R.SUMMARY) for n in POINTS}
    if not all(a.values()) or not all(b.values()):
        return "(not evaluated yet)"
    higher = sum(a[n]["distance_error_mean_m"] > b[n]["distance_error_mean_m"] for n in POINTS)
    p, q = a["paper"], b["paper"]
    return (
        f"higher at {higher} of {len(POINTS)} points; at the paper's point {p['distance_error_mean_m']:.3f} m against "
        f"{q['distance_error_mean_m']:.3f} m, command rate {p['command_rate_mean']:.2f} against "
        f"{q['command_rate_mean']:.2f}"
    )


def wall_minutes(checkpoints: Path, run: str, seed: int = 0) -> str:
    """A diagnosis run's training wall time from its ``policy.json`` (``checkpoints/ablations/<BASE>_<run>/seedN``)."""
    meta = load_json(Path(checkpoints) / R.ABLATIONS / f"{BASE}_{run}" / f"seed{seed}" / R.POLICY)
    return f"{meta['wall_time_s'] / 60:.0f} min" if meta and meta.get("wall_time_s") else "(not trained yet)"
