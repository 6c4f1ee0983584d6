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
            short.append(f"{tag}: `{res}` {p[res]['distance_m']:.3f} m, not below `{best[1]}` {best[0]:.3f}")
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


def stage4(results: Path) -> tuple[str, str]:
    """(stage 4's choice, what it cost the base at the stationary points): from ``configs/pid/observer_adaptive.yaml``
    (its ``tuning.stage4``) and ``results/diagnostics/adaptive_stage4.json`` (the rows before and after)."""

    rows = _tuning().get("stage4") or []
    if not rows:
        return "(not tuned yet: repro tune observer-adaptive --network-only)", "-"
    best = min(rows, key=lambda r: r["score"])
    old = next((r for r in rows if r["forgetting"] == 0.99 and r["outage"] is None), None)
    choice = (
        f"forgetting {best['forgetting']:g}, no outage ramp"
        if best["outage"] is None
        else (f"forgetting {best['forgetting']:g}, outage ramp {best['outage']}")
    )
    if old is not None:
        choice += f" (score {best['score']:.4f} against 0.18.0's {old['score']:.4f}; its bank flickers more)"
    return choice, _cost(results, "adaptive_stage4.json", "0.18.0's")


def _cost(results: Path, name: str, before: str) -> str:
    """What a retuning changed at the base's committed one-axis points (``results/diagnostics/<name>``: its rows
    before and after, written by ``docs/probes/adaptive_stage_rows.py``)."""
    import json

    path = Path(results) / "diagnostics" / name
    if not path.is_file():
        return "-"
    # the one-axis points (the delay x loss grid's values are pairs; the network axes have their own table)
    pts = [
        p
        for p in json.loads(path.read_text())["points"]
        if p["axis"] not in NETWORK and not isinstance(p["value"], list)
    ]
    worst = max(pts, key=lambda p: p["ratio"])
    ratios = sorted(p["ratio"] for p in pts)
    new_losses = [p for p in pts if p["lost_after"] > p["lost_before"]]
    return (
        f"{ratios[len(ratios) // 2]:.2f}x {before} error at the median one-axis point, up to {worst['ratio']:.2f}x at "
        f"{worst['axis']} {worst['value']:g}, "
        + (
            "no leader lost that was not before"
            if not new_losses
            else "leaders lost that were not before at " + ", ".join(f"{p['axis']} {p['value']:g}" for p in new_losses)
        )
        + f" (`results/diagnostics/{name}`)"
    )


STAGE5_POINTS = (("burst_len", 3.0), ("burst_len", 10.0), ("delay_step_up", 0.4))  # where the outages showed


def stage5_table(results: Path) -> str:
    """The base before and after stage 5 at the points where the straight line failed, beside `pid_tuned`: distance
    [m] / lost leaders, from ``results/diagnostics/adaptive_stage5.json`` and the committed sweep."""
    import json

    path = Path(results) / "diagnostics" / "adaptive_stage5.json"
    if not path.is_file():
        return R.missing("robustness_sweep") + "\n"
    before_after = {(p["axis"], p["value"]): p for p in json.loads(path.read_text())["points"] if p["axis"] in NETWORK}
    pts = _points(results)
    rows = ["| point | straight line | coordinated turn | `" + registry.TUNED_PID + "` |", "|---|---|---|---|"]
    for key in STAGE5_POINTS:
        p, tuned = before_after.get(key), pts.get(key, {}).get(registry.TUNED_PID)
        if p is None or tuned is None:
            continue
        rows.append(
            f"| `{key[0]}` {key[1]:g} | {p['before_m']:.3f} / {p['lost_before']:g} | {p['after_m']:.3f} / "
            f"{p['lost_after']:g} | {tuned['distance_m']:.3f} / {tuned['lost']:g} |"
        )
    return "\n".join(rows) + "\n"


def _tuning() -> dict:
    """The ``tuning`` record of ``configs/pid/observer_adaptive.yaml`` (every stage's grid)."""
    import yaml

    cfg = yaml.safe_load(registry.get(registry.ADAPTIVE_CLASSICAL).pid_path.read_text())
    return cfg.get("tuning") or {}


def stage5(results: Path) -> tuple[str, str]:
    """(stage 5's choice of motion model and forgetting, what it changed at the base's one-axis points)."""
    tuning = _tuning()
    rows = tuning.get("stage5") or []
    if not rows:
        return "(not tuned yet: repro tune observer-adaptive --motion-only)", "-"
    best = min(rows, key=lambda r: r["score"])
    before = tuning.get("best_stage4") or {}  # the straight line at stage 4's forgetting: stage 4's winner again
    line = next(
        (r for r in rows if r["motion_model"] == "constant_velocity" and r["forgetting"] == before.get("forgetting")),
        None,
    )
    choice = f"{best['motion_model'].replace('_', ' ')}, forgetting {best['forgetting']:g}"
    if line is not None:
        choice += (
            f" (score {best['score']:.4f} against the straight line's {line['score']:.4f}, which is stage 4's winner's "
            f"{before.get('score', float('nan')):.4f} again)"
        )
    return choice, _cost(results, "adaptive_stage5.json", "0.20.0's")


def stage6() -> str:
    """Stage 6's scores of the start-up hold, as recorded in the config (0.24.0)."""
    rows = _tuning().get("stage6") or []
    if not rows:
        return "(not tuned yet: repro tune observer-adaptive --startup-only)"
    return "; ".join(
        f"{'off' if r['hold_slot_until_packets'] == 0 else 'up to ' + str(r['hold_slot_until_packets'])} "
        f"{r['score']:.5f}"
        for r in rows
    )


STARTUP_CHOICE = "residual_startup_choice.json"  # results/diagnostics/: docs/probes/startup_choice.py (0.24.0)


def startup_retrain(results: Path) -> str:
    """The outcome of 0.24.0's shipping rule for the residual retrained on the stage-6 base."""
    import json

    path = Path(results) / "diagnostics" / STARTUP_CHOICE
    if not path.is_file():
        return "(not applied yet: `docs/probes/startup_choice.py`)"
    doc = json.loads(path.read_text())
    parts = []
    for name, c in doc["candidates"].items():
        net, r2 = c["network_shortfalls"], c["residual2_shortfalls"]
        parts.append(
            f"{name}: {len(net)} network shortfalls ({'; '.join(net) or 'none'}) and {len(r2)} `residual-2` "
            f"shortfalls ({'; '.join(r2) or 'none'})"
        )
    ships = "the retrained seeds ship" if doc["ships"] == "retrained" else "the earlier seeds stay"
    return (
        f"Applied (`docs/probes/startup_choice.py`, `results/diagnostics/{STARTUP_CHOICE}`): "
        + ". ".join(parts)
        + f". So {ships}."
    )


def startup_ships(results: Path) -> str:
    """One line: which seeds the 0.24.0 rule ships, with each candidate's shortfall counts."""
    import json

    path = Path(results) / "diagnostics" / STARTUP_CHOICE
    if not path.is_file():
        return "not applied yet"
    doc = json.loads(path.read_text())
    counts = ", ".join(
        f"{name} {len(c['network_shortfalls'])} network and {len(c['residual2_shortfalls'])} `residual-2` shortfalls"
        for name, c in doc["candidates"].items()
    )
    return ("the retrained seeds ship" if doc["ships"] == "retrained" else "the earlier seeds stay") + f": {counts}"


def values(results: Path) -> dict[str, Any]:
    b = bar(results)
    choice, cost = stage4(results)
    choice5, cost5 = stage5(results)
    return {
        "ADAPTIVE_STAGE6": stage6(),
        "ADAPTIVE_STAGE6_COST": _cost(results, "adaptive_stage6.json", "0.23.0's"),
        "STARTUP_SHIPS": startup_ships(results),
        "STARTUP_RETRAIN": startup_retrain(results),
        "ADAPTIVE_STAGE5": choice5,
        "ADAPTIVE_STAGE5_COST": cost5,
        "ADAPTIVE_STAGE5_TABLE": stage5_table(results).strip(),
        "ADAPTIVE_STAGE4": choice,
        "ADAPTIVE_STATIONARY_COST": cost,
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
