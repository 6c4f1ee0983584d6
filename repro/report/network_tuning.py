"""The adaptive base's tuning stages for the network axes (issue 39) on the pages: what each stage chose, what it
changed at the committed sweep's one-axis points, and the shipping rule of the residual retrained on the last one."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from repro import registry
from repro import results as R
from repro.report.network import NETWORK, _points


def _shown(name: str, **fields: object) -> str:
    """An artefact's path as the pages cite it (from the repository root)."""
    a = R.artefact(name)
    return f"{a.root}/{a.template.format(**fields)}"


def stage4(results: Path) -> tuple[str, str]:
    """(stage 4's choice, what it cost the base at the stationary points): from ``configs/pid/observer_adaptive.yaml``
    (its ``tuning.stage4``) and R "adaptive_stage_rows" (stage 4's rows before and after)."""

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
    return choice, _cost(results, 4, "0.18.0's")


def _cost(results: Path, stage: int, before: str) -> str:
    """What a retuning stage changed at the base's committed one-axis points (R "adaptive_stage_rows": its rows
    before and after, written by ``docs/probes/adaptive_stage_rows.py``)."""
    import json

    path = R.path("adaptive_stage_rows", Path(results), stage=stage)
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
        + f" (`{_shown('adaptive_stage_rows', stage=stage)}`)"
    )


STAGE5_POINTS = (("burst_len", 3.0), ("burst_len", 10.0), ("delay_step_up", 0.4))  # where the outages showed


def stage5_table(results: Path) -> str:
    """The base before and after stage 5 at the points where the straight line failed, beside `pid_tuned`: distance
    [m] / lost leaders, from R "adaptive_stage_rows" (stage 5) and the committed sweep."""
    import json

    path = R.path("adaptive_stage_rows", Path(results), stage=5)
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
    return choice, _cost(results, 5, "0.20.0's")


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


def _stage7_rows(results: Path) -> list[dict]:
    """Stage 7's grid as 0.25.0's tuning wrote it (kept beside the config, which went back to stage 6)."""
    return (R.load("adaptive_stage_grid", Path(results), stage=7) or {}).get("stage7") or []


def stage7(results: Path) -> str:
    """Stage 7's scores (0.25.0): the sigma's forgetting x the delay gain schedule."""
    rows = _stage7_rows(results)
    if not rows:
        return "(not tuned yet: repro tune observer-adaptive --schedule-only)"
    scales = sorted({r["delay_gain_scale"] for r in rows}, reverse=True)
    forgets = list(dict.fromkeys(r["noise_forgetting"] for r in rows))
    score = {(r["noise_forgetting"], r["delay_gain_scale"]): r["score"] for r in rows}
    best = min(rows, key=lambda r: r["score"])
    cell = lambda f, g: (
        f"**{score[f, g]:.5f}**"
        if (f, g) == (best["noise_forgetting"], best["delay_gain_scale"])
        else f"{score[f, g]:.5f}"
    )
    out = [
        "| sigma's forgetting | " + " | ".join(f"delay gain {g:g}" for g in scales) + " |",
        "|---|" + "---|" * len(scales),
    ]
    for f in forgets:
        out.append(
            "| "
            + ("the bank's (off)" if f is None else f"{f:g}")
            + " | "
            + " | ".join(cell(f, g) if (f, g) in score else "-" for g in scales)
            + " |"
        )
    return "\n".join(out) + "\n"


def stage7_fresh(results: Path) -> str:
    """Stage 6's base against stage 7's on 40 fresh motions (R "adaptive_stage_fresh"): distance [m] / lost leaders."""
    doc = R.load("adaptive_stage_fresh", Path(results), stage=7)
    if not doc:
        return R.missing("adaptive_stage_fresh", stage=7) + "\n"
    rows = ["| condition | stage 6 (shipped) | stage 7 | ratio |", "|---|---|---|---|"]
    for cond in dict.fromkeys(k.rsplit(" ", 1)[0] for k in doc["rows"]):
        a, b = doc["rows"][f"{cond} stage6"], doc["rows"][f"{cond} stage7"]
        rows.append(
            f"| {cond} | {a['distance_m']:.4f} / {a['lost']} | {b['distance_m']:.4f} / {b['lost']} | "
            f"{b['distance_m'] / a['distance_m']:.3f} |"
        )
    return "\n".join(rows) + "\n"


def stage7_fresh_ratio(results: Path, condition: str) -> str:
    """Stage 7's distance over stage 6's at one condition of R "adaptive_stage_fresh" ("1.002x")."""
    doc = R.load("adaptive_stage_fresh", Path(results), stage=7)
    if not doc:
        return R.missing("adaptive_stage_fresh", stage=7)
    a, b = (doc["rows"][f"{condition} {k}"]["distance_m"] for k in ("stage6", "stage7"))
    return f"{b / a:.3f}x"


def retrain_outcome(results: Path, name: str) -> str:
    """The outcome of a retrained residual's shipping rule (R ``name``: the 0.24.0 or 0.25.0 choice)."""
    doc = R.load(name, Path(results))
    if doc is None:
        return "(not applied yet: `docs/probes/startup_choice.py`)"
    parts = []
    for cand, c in doc["candidates"].items():
        net, r2 = c["network_shortfalls"], c["residual2_shortfalls"]
        parts.append(
            f"{cand}: {len(net)} network shortfalls ({'; '.join(net) or 'none'}) and {len(r2)} `residual-2` "
            f"shortfalls ({'; '.join(r2) or 'none'})"
        )
    ships = (
        "the rule prefers the retrained seeds" if doc["ships"] == "retrained" else "the rule keeps the earlier seeds"
    )
    return f"Applied (`docs/probes/startup_choice.py`, `{_shown(name)}`): " + ". ".join(parts) + f". So {ships}."


def retrain_ships(results: Path, name: str) -> str:
    """One line: which seeds a retrained residual's rule ships, with each candidate's shortfall counts."""
    doc = R.load(name, Path(results))
    if doc is None:
        return "not applied yet"
    counts = ", ".join(
        f"{cand} {len(c['network_shortfalls'])} network and {len(c['residual2_shortfalls'])} `residual-2` shortfalls"
        for cand, c in doc["candidates"].items()
    )
    return ("the retrained seeds ship" if doc["ships"] == "retrained" else "the earlier seeds stay") + f": {counts}"


STARTUP_POINTS = (
    ("burst_len", 3.0),
    ("delay_step_up", 0.3),
    ("delay_step_down", 0.3),
    ("jitter_s", 0.1),
    ("delay_s", 0.0),
)


def startup_margins(results: Path) -> str:
    """At the points the 0.24.0 retraining was about: the base before and after it (the kept 0.23.0 and 0.24.0
    sweeps), the residual's median, its seeds' range, and its ratio to the base: distance [m] / lost leaders."""
    now, then = (R.load("residual_sweep", Path(results), tag=t) for t in ("_startup", "_turn"))
    if not now or not then:
        return R.missing("robustness_sweep") + "\n"
    base, res = registry.ADAPTIVE_CLASSICAL, registry.RESIDUAL
    med = lambda doc, c, k: next(r for r in doc["median_rows"] if r["controller"] == c and (r["axis"], r["value"]) == k)
    rows = [
        "| point | base, 0.23.0 | base, 0.24.0 | residual, 0.24.0 (seeds) | residual / base |",
        "|---|---|---|---|---|",
    ]
    for k in STARTUP_POINTS:
        b0, b, r = med(then, base, k), med(now, base, k), med(now, res, k)
        seeds = [x["distance_m"] for x in now["rows"] if x["controller"] == res and (x["axis"], x["value"]) == k]
        rows.append(
            f"| `{k[0]}` {k[1]:g} | {b0['distance_m']:.4f} / {b0['lost']:g} | {b['distance_m']:.4f} / {b['lost']:g} | "
            f"{r['distance_m']:.4f} / {r['lost']:g} ({min(seeds):.4f}-{max(seeds):.4f}) | "
            f"{r['distance_m'] / b['distance_m']:.3f} |"
        )
    return "\n".join(rows) + "\n"


def values(results: Path) -> dict[str, Any]:
    choice, cost = stage4(results)
    choice5, cost5 = stage5(results)
    return {
        "ADAPTIVE_STAGE6": stage6(),
        "ADAPTIVE_STAGE6_COST": _cost(results, 6, "0.23.0's"),
        "STARTUP_SHIPS": retrain_ships(results, "residual_startup_choice"),
        "STARTUP_RETRAIN": retrain_outcome(results, "residual_startup_choice"),
        "ADAPTIVE_STAGE7": stage7(results).strip(),
        "ADAPTIVE_STAGE7_FRESH": stage7_fresh(results).strip(),
        "ADAPTIVE_STAGE7_FRESH_DELAY0": stage7_fresh_ratio(results, "delay_s 0"),
        "ADAPTIVE_STAGE7_COST": _cost(results, 7, "0.24.0's"),
        "SCHEDULE_SHIPS": retrain_ships(results, "residual_schedule_choice"),
        "SCHEDULE_RETRAIN": retrain_outcome(results, "residual_schedule_choice"),
        "STARTUP_MARGINS": startup_margins(results).strip(),
        "ADAPTIVE_STAGE5": choice5,
        "ADAPTIVE_STAGE5_COST": cost5,
        "ADAPTIVE_STAGE5_TABLE": stage5_table(results).strip(),
        "ADAPTIVE_STAGE4": choice,
        "ADAPTIVE_STATIONARY_COST": cost,
    }
