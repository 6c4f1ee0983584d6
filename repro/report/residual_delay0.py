"""The residual with no delay (issue 39, 0.26.0) on the pages: three interventions on the 40 fresh motions
(``docs/probes/residual_delay0_probe.py``, R "residual_delay0_probe"), each a ratio of the residual's mean distance
error to its base alone's on the same motions, with the paired 95 % interval of the per-episode difference."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from repro import registry
from repro import results as R

ART = "residual_delay0_probe"
SCALES = ("0.5", "1", "1.5", "2")


def _cell(x: dict) -> str:
    """``0.985`` or ``1.075 (above)`` / ``0.964 (below)`` when the paired interval excludes zero."""
    d, h = x["paired_diff_m"], x["paired_95_half_width_m"]
    tag = " (above)" if d - h > 0 else " (below)" if d + h < 0 else ""
    return f"{x['ratio_to_base']:.3f}{tag}"


def pin_table(results: Path) -> str:
    """The actor's delay input set to the true delay, against the shipped weights as they run (R ``pin_*``)."""
    rows = [
        "| condition | base alone [m] | seed | as shipped / base | delay input pinned / base |",
        "|---|---|---|---|---|",
    ]
    for what in ("pin_delay_s_0", "pin_delay_s_0.1"):
        doc = R.load(ART, results, what=what)
        if not doc:
            return R.missing(ART, what=what) + "\n"
        r = doc["rows"]
        cond = doc["what"].split(":")[0]
        for k in (0, 1, 2):
            s = r[f"seed{k}"]
            rows.append(f"| {cond} | {r['base_m']:.4f} | {k} | {_cell(s['shipped'])} | {_cell(s['pinned'])} |")
    return "\n".join(rows) + "\n"


def scale_table(results: Path) -> str:
    """The residual's reach scaled by c, per weight seed (R ``scale_*``)."""
    head = "| condition | base alone [m] | seed | " + " | ".join(f"x {c}" for c in SCALES) + " |"
    rows = [head, "|---|---|---|" + "---|" * len(SCALES)]
    for what in ("scale_delay_s_0", "scale_jitter_s_0.1"):
        doc = R.load(ART, results, what=what)
        if not doc:
            return R.missing(ART, what=what) + "\n"
        r = doc["rows"]
        for k in (0, 1, 2):
            cells = " | ".join(_cell(r[f"seed{k} x{c}"]) for c in SCALES)
            rows.append(f"| {doc['what'].split(':')[0]} | {r['base_m']:.4f} | {k} | {cells} |")
    return "\n".join(rows) + "\n"


def trained_table(results: Path) -> str:
    """The runs trained with no delay, at delay 0 and at the paper's point (R ``trained``)."""
    doc = R.load(ART, results, what="trained")
    if not doc:
        return R.missing(ART, what="trained") + "\n"
    conds = list(doc["rows"])
    names = [k for k in doc["rows"][conds[0]] if k != "base_m"]
    rows = ["| weights | " + " | ".join(f"{c} / base" for c in conds) + " |", "|---|" + "---|" * len(conds)]
    rows.append("| base alone [m] | " + " | ".join(f"{doc['rows'][c]['base_m']:.4f}" for c in conds) + " |")
    for n in names:
        run, which = n.split(" ")
        rows.append(
            f"| `checkpoints/ablations/{run}` {which} | " + " | ".join(_cell(doc["rows"][c][n]) for c in conds) + " |"
        )
    return "\n".join(rows) + "\n"


def _summary(results: Path, controller: str, seed: int | None = None) -> dict | None:
    """The job summary of one row of the committed sweep's delay_s 0 point (its per-episode lists)."""
    doc = R.load("robustness_sweep", results)
    rows = doc["rows"] if doc else []
    match = (
        r
        for r in rows
        if (r["controller"], r["axis"], r["value"], r.get("weights_seed")) == (controller, "delay_s", 0.0, seed)
    )
    row = next(match, None)
    return R.load("robustness_job_summary", results, job=row["job"]) if row else None


def episodes_table(results: Path) -> str:
    """The committed sweep's delay_s 0 point episode by episode: pid_observer, the base and the residual's seeds."""
    cols = [(registry.OBSERVER_PID, None), (registry.ADAPTIVE_CLASSICAL, None)] + [
        (registry.RESIDUAL, k) for k in (0, 1, 2)
    ]
    found = [_summary(results, c, k) for c, k in cols]
    summaries = [s for s in found if s is not None]
    if len(summaries) < len(found):
        return R.missing("robustness_sweep") + "\n"
    data = [s["per_episode_distance_error_mean_m"] for s in summaries]
    modes = summaries[1]["leader_modes"]
    names = [f"`{c}`" + ("" if k is None else f" seed {k}") for c, k in cols]
    rows = [
        "| episode (seed): leader | " + " | ".join(names) + " | base / `pid_observer` |",
        "|---|" + "---|" * (len(cols) + 1),
    ]
    for i in range(len(data[0])):
        cells = " | ".join(f"{d[i]:.4f}" for d in data)
        rows.append(f"| {i}: {modes[i]} | {cells} | {data[1][i] / data[0][i]:.2f} |")
    means = " | ".join(f"**{sum(d) / len(d):.4f}**" for d in data)
    rows.append(f"| mean | {means} | {sum(data[1]) / sum(data[0]):.2f} |")
    return "\n".join(rows) + "\n"


def base_ratio_without_worst(results: Path, n: int = 2) -> str:
    """The base over pid_observer at the sweep's delay_s 0 point without its ``n`` worst episodes (by that ratio)."""
    obs, base = (_summary(results, c) for c in (registry.OBSERVER_PID, registry.ADAPTIVE_CLASSICAL))
    if obs is None or base is None:
        return R.missing("robustness_sweep")
    o, b = obs["per_episode_distance_error_mean_m"], base["per_episode_distance_error_mean_m"]
    keep = sorted(range(len(o)), key=lambda i: b[i] / o[i])[: len(o) - n]
    return f"{sum(b[i] for i in keep) / sum(o[i] for i in keep):.2f}x"


def trace_summary(results: Path) -> str:
    """Episode 7's seconds 14-19 (R ``trace``): per half second, each controller's mean error and the delays the
    base acted on."""
    doc = R.load(ART, results, what="trace")
    if not doc:
        return R.missing(ART, what="trace") + "\n"
    dt = doc["control_dt_s"]
    base, obs = doc[registry.ADAPTIVE_CLASSICAL], doc[registry.OBSERVER_PID]
    n = int(round(0.5 / dt))
    rows = ["| t [s] | `pid_observer` [m] | base [m] | delays the base acted on [s] |", "|---|---|---|---|"]
    for k in range(int(14 / dt), int(19 / dt), n):
        sl = slice(k, k + n)
        acted = sorted(set(base["delay_estimate_s"][sl]))
        rows.append(
            f"| {k * dt:.1f}-{(k + n) * dt:.1f} | {sum(obs['distance_m'][sl]) / n:.3f} | "
            f"{sum(base['distance_m'][sl]) / n:.3f} | {', '.join(f'{a:g}' for a in acted)} |"
        )
    return "\n".join(rows) + "\n"


def stage8(results: Path) -> str:
    """Stage 8's grid as recorded (R "adaptive_stage_grid", stage 8): each dwell's score, the lowest in bold."""
    doc = R.load("adaptive_stage_grid", results, stage=8)
    if not doc:
        return R.missing("adaptive_stage_grid", stage=8)
    rows = doc["stage8"]
    best = min(r["score"] for r in rows)
    cell = lambda r: (
        f"{r['delay_dwell_periods']}: " + (f"**{r['score']:.5f}**" if r["score"] == best else f"{r['score']:.5f}")
    )
    return "score by dwell (periods; 0: off): " + ", ".join(cell(r) for r in rows)


def stage8_conditions(results: Path) -> str:
    """Dwell 2 against none per tuning condition (R "adaptive_stage8_conditions"): distance [m], delay switches."""
    doc = R.load("adaptive_stage8_conditions", results)
    if not doc:
        return R.missing("adaptive_stage8_conditions") + "\n"
    r = doc["rows"]
    names = dict.fromkeys(k.rsplit(" dwell ", 1)[0] for k in r)
    out = ["| condition | no dwell [m] / delay switches an episode | dwell 2 | ratio |", "|---|---|---|---|"]
    for n in names:
        a, b = r[f"{n} dwell 0"], r[f"{n} dwell 2"]
        out.append(
            f"| {n} | {a['distance_m']:.4f} / {a['delay_switches']:.0f} | {b['distance_m']:.4f} / "
            f"{b['delay_switches']:.0f} | {b['distance_m'] / a['distance_m']:.3f} |"
        )
    return "\n".join(out) + "\n"


EVIDENCE_COLUMNS = ("delay 0", "delay 0.1", "delay 0.5", "noise 0", "step down 0.35 -> 0.1 s", "jitter 0.07 s")


def evidence_variants(results: Path) -> str:
    """The slew limit and the capture-time evidence against the base as shipped (R "adaptive_evidence_variants"):
    the tuning's score over stage 4's conditions and the distance [m] at the conditions where they differ most."""
    doc = R.load("adaptive_evidence_variants", results)
    if not doc:
        return R.missing("adaptive_evidence_variants") + "\n"
    out = [
        "| base | score (all 15) | " + " | ".join(EVIDENCE_COLUMNS) + " |",
        "|---" * (len(EVIDENCE_COLUMNS) + 2) + "|",
    ]
    for name, r in doc["rows"].items():
        kind, _, arg = name.partition(" ")
        label = {
            "shipped": "as shipped",
            "slew": f"acted-on delay moves <= {arg} period(s) a period",
            "slewup": f"the same, toward a longer delay only, <= {arg}",
            "aligned": f"capture-time evidence, forgetting {arg}",
        }[kind]
        cells = " | ".join(f"{r['distance_m'][c]:.4f}" for c in EVIDENCE_COLUMNS)
        out.append(f"| {label} | {r['score']:.5f} | {cells} |")
    return "\n".join(out) + "\n"


def _range(results: Path, what: str, scale: str) -> str:
    doc = R.load(ART, results, what=what)
    if not doc:
        return R.missing(ART, what=what)
    v = [doc["rows"][f"seed{k} x{scale}"]["ratio_to_base"] for k in (0, 1, 2)]
    return f"{min(v):.3f}-{max(v):.3f}"


def _trained_range(results: Path, run: str, which: str = "best", cond: str = "delay_s 0") -> str:
    """The ratios to the base of a run's seeds' ``policy_<which>`` weights at ``cond`` (R ``trained``)."""
    doc = R.load(ART, results, what="trained")
    if not doc:
        return R.missing(ART, what="trained")
    rows = doc["rows"][cond].items()
    v = [x for k, x in rows if k.startswith(f"{run}/") and k.split(" ")[1].startswith(f"policy_{which}")]
    return " and ".join(_cell(x) for x in v)


def values(results: Path) -> dict[str, Any]:
    return {
        "RESIDUAL_DELAY0_EPISODES": episodes_table(results).strip(),
        "RESIDUAL_DELAY0_TRACE": trace_summary(results).strip(),
        "RESIDUAL_DELAY0_BASE_REST": base_ratio_without_worst(results),
        "ADAPTIVE_STAGE8": stage8(results),
        "ADAPTIVE_STAGE8_CONDITIONS": stage8_conditions(results).strip(),
        "ADAPTIVE_EVIDENCE_VARIANTS": evidence_variants(results).strip(),
        "RESIDUAL_DELAY0_PIN": pin_table(results).strip(),
        "RESIDUAL_DELAY0_SCALE": scale_table(results).strip(),
        "RESIDUAL_DELAY0_TRAINED": trained_table(results).strip(),
        # the short forms RESULTS names: the seeds' range at half and at twice the reach, with no delay
        "RESIDUAL_DELAY0_HALF": _range(results, "scale_delay_s_0", "0.5"),
        "RESIDUAL_DELAY0_DOUBLE": _range(results, "scale_delay_s_0", "2"),
        "RESIDUAL_DELAY0_ONLY": _trained_range(results, "rsac_residual_delay0"),
        "RESIDUAL_DELAY0_ONLY_FINAL_NOPEN": _trained_range(results, "rsac_residual_delay0_nopenalty", "final"),
        "RESIDUAL_DELAY0_ONLY_FINAL_NOCAPS": _trained_range(results, "rsac_residual_delay0_nocaps", "final"),
    }
