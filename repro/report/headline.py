"""The README's two tables: the paper's claims against our numbers, and one row per controller.

Every number is read from a result file (:mod:`repro.results`); a missing file renders as the command
that makes it.
"""

from __future__ import annotations

import json
import statistics
from pathlib import Path

from repro import registry
from repro import results as R
from repro.report.common import load_json

PAPER_POINT = ("delay_s", 0.1)  # 1.0 m/s, 0.1 s delay, 5 mm noise: the paper's condition (a sweep point)


def _median_rows(results: Path) -> dict:
    """The stationary one-axis rows (the network axes of issue 39 have their own section)."""
    from repro.experiments.robustness import NETWORK_AXES

    rob = R.load("robustness_sweep", results) or {}
    return {
        (r["controller"], r["axis"], json.dumps(float(r["value"]))): r
        for r in rob.get("median_rows", [])
        if not isinstance(r["value"], list) and r["axis"] not in NETWORK_AXES
    }


def _d(results: Path, c: str, v: float = 1.0) -> float | None:
    s = R.load("random_motion_summary", results, controller=c, speed=v)
    return s["distance_error_mean_m"] if s else None


def _speeds(results: Path, c: str) -> list[float]:
    d = R.path("random_motion_dir", results, controller=c)
    return sorted(float(p.name[1:]) for p in d.glob("v*")) if d.is_dir() else []


def _fig8_cell(results: Path, angle: bool = False) -> str:
    key = "angle_error_mean_deg" if angle else "distance_error_mean_m"
    c, others = registry.DEFAULT_CONTROLLER, registry.paper_baselines()
    speeds = _speeds(results, c)
    if not speeds:
        return R.missing("random_motion_summary")
    below = 0
    for v in speeds:
        mine = R.load("random_motion_summary", results, controller=c, speed=v)
        rest = [R.load("random_motion_summary", results, controller=o, speed=v) for o in others]
        if mine and all(rest) and all(r is not None and mine[key] < r[key] for r in rest):
            below += 1
    unit = "°" if angle else " m"
    mine_all = [R.load("random_motion_summary", results, controller=c, speed=v) for v in speeds]
    lo = min(s[key] for s in mine_all if s)
    hi = max(s[key] for s in mine_all if s)
    return (
        f"`rsac` {lo:.{1 if angle else 2}f}-{hi:.{1 if angle else 2}f}{unit}, below PID and SAC-MLP at "
        f"{below}/{len(speeds)} speeds"
    )


def _fig6_cell(checkpoints: Path) -> str:
    finals = {}
    for c in registry.training_curve_algos():
        vals = []
        for d in sorted((checkpoints / c).glob("seed*")):
            log = d / R.LOG
            if log.is_file():
                rows = [json.loads(x) for x in log.read_text().splitlines() if x.strip()]
                vals.append(statistics.mean(r["return"] for r in rows[-20:]))
        if vals:
            finals[c] = statistics.mean(vals)
    if not finals:
        return R.missing("run_log", controller=registry.DEFAULT_CONTROLLER, seed=0)
    best = max(finals, key=lambda a: finals[a])
    return (
        f"highest final return: `{best}` ({finals[best]:.0f}; SAC-MLP "
        f"{finals.get(registry.MEMORYLESS, float('nan')):.0f})"
    )


def _fig7_cell(results: Path) -> str:
    s = R.load("v_shape_summary", results, controller=registry.DEFAULT_CONTROLLER)
    if not s:
        return R.missing("v_shape_summary")
    t = s["time_to_form_s"]
    return f"`rsac` forms the V in {'never' if t is None else f'{t:.1f} s'}, mean {s['distance_error_mean_m']:.2f} m"


def _sweep_cell(results: Path, c: str) -> str:
    med = _median_rows(results)
    rows = [r for (cc, a, v), r in med.items() if cc == c and _in_range(a, float(v))]
    if not rows:
        return R.missing("robustness_sweep")
    lost = sum(r["lost"] > 0 for r in rows)
    worst = max(r["distance_m"] for r in rows)
    return f"`{c}`: {len(rows) - lost}/{len(rows)} in-range points without a lost leader, worst {worst:.3f} m"


def _in_range(axis: str, value: float) -> bool:
    from repro.experiments.robustness import in_training_range

    return in_training_range(axis, value)


def _strings_cell(results: Path) -> str:
    from repro.report.strings import met_controllers

    met = met_controllers(results)
    return ("50-robot column bar met by " + ", ".join(f"`{c}`" for c in met)) if met else R.missing("formations_root")


def _topology_cell(results: Path) -> str:
    from repro.report.topology import bar_rows

    rows = bar_rows(results)
    if not rows:
        return R.missing("formations_root")
    return f"`{registry.STRING_RESIDUAL}` (median of {rows[0]['seeds']} seeds): " + "; ".join(
        f"{r['robots']}: {r['mean']:.3f} m (base {r['ref_mean']:.3f}), last/first {r['ratio']:.2f}, {r['lost']} lost"
        for r in rows
    )


def _forming_cell(results: Path) -> str:
    """The fastest learned registry controller's time to form the V (Fig. 7 and its companion), and the bound."""
    times = {}
    for c in registry.REGISTRY:
        s = load_json(results / R.V_SHAPE / c / R.SUMMARY)
        if s and registry.get(c).learned and s.get("time_to_form_s") is not None:
            times[c] = s["time_to_form_s"]
    if not times:
        return "(run ./reproduce.sh fig7-forms)"
    best = min(times, key=lambda c: times[c])
    b = load_json(results / R.V_SHAPE / "forming_bound.json")
    bound = f" (physical bound {b['bound_s']:.2f} s)" if b and b.get("bound_s") is not None else ""
    return f"fastest learned: `{best}` {times[best]:.1f} s{bound}"


def headline_table(results: Path, checkpoints: Path) -> str:
    rows = [
        "| item | the paper claims | we measure | section |",
        "|---|---|---|---|",
        f"| Fig. 6 training curves | RSAC converges highest | {_fig6_cell(checkpoints)} | [Fig. "
        "6](RESULTS.md#fig-6--training-curves) |",
        f"| Fig. 7 V shape | formed in about 2 s | {_fig7_cell(results)} | [Fig. "
        "7](RESULTS.md#fig-7--v-shape-five-robots) |",
        f"| Fig. 8 distance error | RSAC far below PID and SAC-MLP | {_fig8_cell(results)} | [Fig. "
        "8](RESULTS.md#fig-8--fig-9--random-motion-two-robots) |",
        f"| Fig. 9 angle error | RSAC below both at 0.8 m/s and up | {_fig8_cell(results, angle=True)} | [Fig. "
        "9](RESULTS.md#fig-8--fig-9--random-motion-two-robots) |",
        f"| adaptive sweep (ours) | - | {_sweep_cell(results, registry.RESIDUAL)} | "
        "[sweep](RESULTS.md#robustness-sweeps) |",
        f"| 50-robot column (ours) | - | {_strings_cell(results)} | "
        "[strings](RESULTS.md#string-stability-long-columns-issues-18-40) |",
        f"| network sweep (ours) | - | {_network_cell(results)} | "
        "[network](RESULTS.md#networks-as-they-are-issue-39) |",
        f"| 50/100-robot columns, paper's topology (ours) | - | {_topology_cell(results)} | "
        "[strings](RESULTS.md#string-stability-long-columns-issues-18-40) |",
        f"| Fig. 7, learned and fast (ours) | formed in about 2 s | {_forming_cell(results)} | "
        "[Fig. 7](RESULTS.md#fig-7--v-shape-five-robots) |",
    ]
    return "\n".join(rows) + "\n"


def _best_at(med: dict, c: str) -> list[str]:
    """The sweep points where ``c``'s median is the lowest of every nominal-built controller's."""
    fair = [n for n in registry.REGISTRY if not registry.get(n).oracle]
    out = []
    for (cc, a, v), r in med.items():
        if cc != c:
            continue
        others = [med[(o, a, v)]["distance_m"] for o in fair if o != c and (o, a, v) in med]
        if others and r["distance_m"] < min(others) and r["lost"] == 0:
            out.append(f"{AXIS_SHORT.get(a, a)} {json.loads(v):g}")
    return out


AXIS_SHORT = {
    "delay_s": "delay",
    "packet_loss": "loss",
    "noise_m": "noise",
    "max_speed": "speed",
    "mass_scale": "mass",
    "accel_limit_scale": "drive",
}


def controller_table(results: Path) -> str:
    med = _median_rows(results)
    rows = [
        "| controller | what it is | trained / tuned | error at the paper's point [m] | best of all at |",
        "|---|---|---|---|---|",
    ]
    for name in registry.evaluable():
        spec = registry.get(name)
        r = med.get((name, PAPER_POINT[0], json.dumps(PAPER_POINT[1])))
        err = f"{r['distance_m']:.3f}" if r else "-"
        how = f"`{spec.train_config}`" if spec.train_config else f"`{spec.pid_config}`"
        pts = _best_at(med, name)
        best = (
            (
                f"{len(pts)} point{'' if len(pts) == 1 else 's'}: "
                + ", ".join(pts[:4])
                + (", ..." if len(pts) > 4 else "")
            )
            if pts
            else "-"
        )
        what = spec.label
        rows.append(f"| `{name}` | {what} | {how} | {err} | {'(told the truth) ' if spec.oracle else ''}{best} |")
    return "\n".join(rows) + "\n"


def fig8_compact(results: Path) -> str:
    """Fig. 8's numbers for the figure's controllers: mean distance error per speed (lost-leader episodes)."""
    ctrls = [c for c in registry.sweep_controllers() if _speeds(results, c)]
    if not ctrls:
        return R.missing("random_motion_summary")
    speeds = sorted({v for c in ctrls for v in _speeds(results, c)})
    rows = ["| max speed [m/s] | " + " | ".join(f"`{c}`" for c in ctrls) + " |", "|---|" + "---|" * len(ctrls)]
    for v in speeds:
        cells = []
        for c in ctrls:
            s = R.load("random_motion_summary", results, controller=c, speed=v)
            cells.append(
                "-"
                if not s
                else f"{s['distance_error_mean_m']:.3f}"
                + (f" ({s['lost_leader_episodes']})" if s["lost_leader_episodes"] else "")
            )
        rows.append(f"| {v:.1f} | " + " | ".join(cells) + " |")
    return "\n".join(rows) + "\n"


def _network_cell(results: Path) -> str:
    """Issue 39's network axes in one cell: the residual against the best fair classical controller, and the points
    where the residual or the adaptive base lose a leader."""
    from repro.report.network import bar

    b = bar(results)
    if not b["n"]:
        return R.missing("robustness_sweep")
    lost = [s.split(":")[0] for s in b["short"] if " lost " in s]  # "axis value: `controller` lost N (allowed M)"
    where = f" ({', '.join(dict.fromkeys(lost))})" if lost else ""
    return (
        f"`{registry.RESIDUAL}` below the best fair classical at {b['below_fair']}/{b['n']} points; "
        f"{len(lost)} lost-leader shortfall{'' if len(lost) == 1 else 's'}{where}"
    )
