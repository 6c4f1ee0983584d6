"""The network axes of issue 39 on the pages: the sweep's rows at each point, the bar point by point, and where reading
each packet's stamp pays (``pid_observer_stamped`` against the best controller that hides the delay)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from repro import registry
from repro import results as R
from repro.report.common import LABEL

NETWORK = ("jitter_s", "burst_len", "delay_step_up", "delay_step_down")
STEPS = ("delay_step_up", "delay_step_down")
BURSTY = ("burst_len", 10.0)  # outages of seconds: a leader loss may be unavoidable (the bar's exception)


def _points(results: Path) -> dict[tuple[str, float], dict[str, dict]]:
    rob = R.load("robustness_sweep", results) or {}
    pts: dict[tuple[str, float], dict[str, dict]] = {}
    for r in rob.get("median_rows", []):
        if r["axis"] in NETWORK:
            pts.setdefault((r["axis"], float(r["value"])), {})[r["controller"]] = r
    return pts


def _stamped() -> str:
    return next(n for n, e in registry.REGISTRY.items() if e.reads_stamp)


def _cell(r: dict | None, step: bool) -> str:
    if r is None:
        return "-"
    out = f"{r['distance_m']:.3f} / {r['lost']:g}"
    if step:
        rec = "never" if r.get("recovery_s") is None else f"{r['recovery_s']:.1f} s"
        out += f" / {r['peak_after_step_m']:.2f} / {rec}"
    return out


def table(results: Path) -> str:
    """One row per network point: each controller's distance [m] / lost leaders (on the step axes also the peak
    after the step [m] / recovery)."""
    pts = _points(results)
    if not pts:
        return R.missing("robustness_sweep") + "\n"
    ctrls = [*registry.classical_references(), _stamped(), registry.RESIDUAL]
    head = "| point | " + " | ".join(f"`{c}`" for c in ctrls) + " |"
    rows = [head, "|---|" + "---|" * len(ctrls)]
    for (a, v), p in sorted(pts.items(), key=lambda kv: (NETWORK.index(kv[0][0]), kv[0][1])):
        rows.append(f"| {a} {v:g} | " + " | ".join(_cell(p.get(c), a in STEPS) for c in ctrls) + " |")
    return "\n".join(rows) + "\n"


def bar(results: Path) -> dict[str, Any]:
    """Issue 39's bar on the network axes, point by point: lost leaders (the residual, the adaptive base), the residual
    against the best fair hidden-delay classical controller, recovery and peak on the step axes, and the goal (below
    the stamped observer)."""
    pts = _points(results)
    res, base, stamped = registry.RESIDUAL, registry.ADAPTIVE_CLASSICAL, _stamped()
    fair = registry.classical_references()
    short, below_fair, below_stamped, n = [], 0, 0, 0
    for (a, v), p in sorted(pts.items()):
        if res not in p:
            continue
        n += 1
        tag = f"{a} {v:g}"
        allow = min(p[c]["lost"] for c in fair if c in p) if (a, v) == BURSTY else 0
        for c in (res, base):
            if c in p and p[c]["lost"] > allow:
                short.append(f"{tag}: `{c}` lost {p[c]['lost']:g} (allowed {allow:g})")
        best = min((p[c]["distance_m"], c) for c in fair if c in p)
        if p[res]["distance_m"] < best[0]:
            below_fair += 1
        else:
            short.append(f"{tag}: `{res}` {p[res]['distance_m']:.4f} m, not below `{best[1]}` {best[0]:.4f}")
        if a in STEPS:
            rec, peak = p[res].get("recovery_s"), p[res]["peak_after_step_m"]
            if rec is None or rec > 2.0 or peak >= 0.75:
                short.append(
                    f"{tag}: `{res}` recovers {'never' if rec is None else f'in {rec:.1f} s'}, peak {peak:.2f} m"
                )
        if stamped in p and p[res]["distance_m"] < p[stamped]["distance_m"]:
            below_stamped += 1
    return {"short": short, "n": n, "below_fair": below_fair, "below_stamped": below_stamped}


def stamp_pays(results: Path) -> str:
    """Where reading the stamp pays: the stamped observer against the best controller that hides the delay (fair
    classical or the residual), point by point."""
    pts = _points(results)
    stamped = _stamped()
    hidden = (*registry.classical_references(), registry.RESIDUAL)
    pays: list[str] = []
    not_pays: list[str] = []
    for (a, v), p in sorted(pts.items(), key=lambda kv: (NETWORK.index(kv[0][0]), kv[0][1])):
        if stamped not in p:
            continue
        best = min((p[c]["distance_m"], c) for c in hidden if c in p)
        ratio = p[stamped]["distance_m"] / best[0]
        (pays if ratio < 0.97 else not_pays).append(f"{a} {v:g} ({ratio:.2f}x `{best[1]}`)")
    return (
        f"reading the stamp pays (3 % or more below the best hidden-delay controller) at {len(pays)} of "
        f"{len(pays) + len(not_pays)} points: {', '.join(pays) or 'none'}; it does not at "
        f"{', '.join(not_pays) or 'none'}"
    )


def values(results: Path) -> dict[str, Any]:
    b = bar(results)
    return {
        "NETWORK_TABLE": table(results).strip(),
        "NETWORK_RETRAINED": retrained(results).strip(),
        "NETWORK_BAR": b,
        "NETWORK_SHORT": "\n".join(f"- {x}" for x in b["short"]) or "- nowhere",
        "NETWORK_STAMP": stamp_pays(results),
        "NETWORK_LABELS": {c: LABEL.get(c, c) for c in (registry.RESIDUAL, _stamped())},
    }


RETRAINED = "residual_network"  # results/diagnostics/<this>/seed<S>/<point>/summary.json (issue 39 item 5)
RETRAINED_POINTS = (
    "paper",
    "delay_0.5",
    "noise_0.05",
    "loss_0.5",
    "jitter_0.1",
    "burst_3",
    "burst_10",
    "step_up_0.3",
    "step_up_0.4",
    "step_up_0.5",
    "step_down_0.5",
)


def retrained(results: Path) -> str:
    """The residual retrained on per-episode link schedules (``configs/ablations/rsac_residual_network.yaml``), seed by
    seed at a few points: distance [m] / lost leaders, beside the shipped residual's and its base's sweep rows."""
    import json

    root = Path(results) / "diagnostics" / RETRAINED
    seeds = sorted(p for p in root.glob("seed*") if p.is_dir())
    if not seeds:
        return "_not trained yet: `repro train rsac_residual --config configs/ablations/rsac_residual_network.yaml`_"
    head = "| point | " + " | ".join(f"retrained {s.name}" for s in seeds) + " |"
    rows = [head, "|---|" + "---|" * len(seeds)]
    for pt in RETRAINED_POINTS:
        cells = []
        for s in seeds:
            f = s / pt / "summary.json"
            if f.is_file():
                j = json.loads(f.read_text())
                cells.append(f"{j['distance_error_mean_m']:.3f} / {j['lost_leader_episodes']}")
            else:
                cells.append("-")
        rows.append(f"| {pt} | " + " | ".join(cells) + " |")
    return "\n".join(rows) + "\n"
