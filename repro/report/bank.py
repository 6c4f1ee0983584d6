"""The adaptive observer's bank as tuned (``configs/pid/observer_adaptive.yaml``, written by ``repro tune
observer-adaptive``): its settings, and the rows of its tuning grid that chose them."""

from __future__ import annotations

from pathlib import Path

from repro import registry


def _adaptive_config(config: Path | None = None) -> dict:
    """The adaptive observer's config file as written by ``repro tune observer-adaptive`` (bank and tuning grid)."""
    import yaml

    return yaml.safe_load(Path(config or registry.get(registry.ADAPTIVE_CLASSICAL).pid_path).read_text())


def adaptive_bank(config: Path | None = None) -> dict:
    """What the pages say of the shipped bank: its tuned settings, and whether its gain scale lies inside the grid."""
    doc = _adaptive_config(config)
    scales = [g["noise_gain_scale"] for g in (doc.get("tuning") or {}).get("grid") or []] or [
        doc["bank"]["noise_gain_scale"]
    ]
    return {**doc["bank"], "smallest_scale": min(scales), "scale_inside": doc["bank"]["noise_gain_scale"] > min(scales)}


def evidence_tuning(config: Path | None = None) -> str:
    """The adaptive observer's tuning grid (``configs/pid/observer_adaptive.yaml``, written by ``repro tune
    observer-adaptive``), best row per evidence: what chose the prediction score over the likelihoods (0.13.0)."""
    grid = (_adaptive_config(config).get("tuning") or {}).get("grid") or []
    if not grid or "evidence" not in grid[0]:
        return "_not tuned over the evidence yet: `repro tune observer-adaptive`_\n"
    best: dict[str, dict] = {}
    for g in grid:
        key = "likelihood" if g["evidence"] == "likelihood" else f"prediction, {g['evidence_horizon']} periods ahead"
        if key not in best or g["score"] < best[key]["score"]:
            best[key] = g
    rows = [
        "| evidence | best score | distance [m] | heading [deg] | noise gain scale | switch margin | prior |",
        "|---|---|---|---|---|---|---|",
    ]
    for k, g in sorted(best.items(), key=lambda kv: kv[1]["score"]):
        rows.append(
            f"| {k} | {g['score']:.4f} | {g['distance_m']:.4f} | {g['angle_deg']:.2f} | {g['noise_gain_scale']} | "
            f"{g['switch_margin']} | {g['prior_nats']} |"
        )
    return "\n".join(rows) + "\n"


def noise_hold_tuning(config: Path | None = None) -> str:
    """The tuning's second stage (0.15.0): the first stage's winner with the nominal sigma held for 0-20 scored periods
    at each episode start."""
    tuning = _adaptive_config(config).get("tuning") or {}
    grid, stage2 = tuning.get("grid") or [], tuning.get("stage2") or []
    if not stage2:
        return "_no second tuning stage yet: `repro tune observer-adaptive`_\n"
    first = min(grid, key=lambda g: g["score"])
    rows = ["| nominal sigma held [periods] | score | distance [m] | heading [deg] |", "|---|---|---|---|"]
    for g in sorted([first, *stage2], key=lambda g: g.get("noise_hold_periods", 0)):
        mark = " (chosen)" if g["score"] == tuning["best"]["score"] else ""
        rows.append(
            f"| {g.get('noise_hold_periods', 0)}{mark} | {g['score']:.5f} | {g['distance_m']:.4f} | "
            f"{g['angle_deg']:.3f} |"
        )
    return "\n".join(rows) + "\n"


def _versus(rows: list[dict], ref: dict, label, hidden=lambda r, c: False) -> list[str]:
    """A table of ``repro eval validate`` rows on the same motions: one column per row (headed ``label(row)``), one line
    per condition, each error with its ratio to ``ref``'s in brackets; "-" where ``hidden(row, condition)``."""
    out = ["| condition | " + " | ".join(label(r) for r in rows) + " |", "|---|" + "---|" * len(rows)]
    for c, (err, _) in ref["conditions"].items():
        cells = []
        for r in rows:
            e = r["conditions"][c][0]
            cells.append("-" if hidden(r, c) else (f"{e:.4f}" if r is ref else f"{e:.4f} ({e / err:.2f})"))
        out.append(f"| {c} | " + " | ".join(cells) + " |")
    return out


def base_parts(results: Path) -> str:
    """The base against the parts of its bank (``results/diagnostics/base_parts.json``): per condition the shipped
    ``pid_observer_adaptive``, the same with its bank collapsed to the nominal delay or to the nominal sigma
    (``--classical-config``), and ``pid_tuned``, on the same motions; a variant is not read at a true delay its bank
    does not cover (the known delay is read at the nominal delay only)."""
    from repro import results as R
    from repro.report.common import load_json

    rows = load_json(R.path("base_parts", Path(results)))
    if not rows:
        return R.missing("base_parts") + "\n"

    def label(r: dict) -> str:
        return (
            Path(r["classical_config"]).stem.removeprefix("observer_adaptive_").replace("_", " ")
            if r.get("classical_config")
            else f"`{r['controller']}`"
        )

    from repro.config import REPO_ROOT, load_adaptive_observer_config

    delays = {
        id(r): load_adaptive_observer_config(REPO_ROOT / r["classical_config"]).bank.delay_s
        for r in rows
        if r.get("classical_config")
    }  # the delays each variant's bank may meet

    def told(r: dict, condition: str) -> bool:  # a true delay outside them
        axis, value = condition.rsplit(" ", 1)
        d = delays.get(id(r))
        return axis == "delay_s" and d is not None and not d.low - 1e-9 <= float(value) <= d.high + 1e-9

    shipped = next(r for r in rows if r["controller"] == registry.ADAPTIVE_CLASSICAL and not r.get("classical_config"))
    out = _versus(rows, shipped, label, told)
    return (
        "\n".join(out) + f"\n\nMean distance error [m] on {shipped['episodes']} motions (seeds {shipped['first_seed']}-"
        f"{shipped['first_seed'] + shipped['episodes'] - 1}), the same for every column; in brackets, over the base as "
        "shipped; the known delay is not read where the true delay is not the nominal one.\n"
    )


def blend_tuning(config: Path | None = None) -> str:
    """The tuning's third stage (0.18.0): the second stage's winner with no blend or each blend of the grid, scored on
    the tuning conditions plus two packet-loss rates."""
    tuning = _adaptive_config(config).get("tuning") or {}
    stage3 = tuning.get("stage3") or []
    if not stage3:
        return "_no third tuning stage yet: `repro tune observer-adaptive --blend-only`_\n"
    rows = [
        "| blend | window [periods] | min noise samples | observer weight, high noise | observer weight, high loss | "
        "score | distance [m] | heading [deg] |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for g in sorted(stage3, key=lambda g: g["score"]):
        b = g["blend"]
        mark = " (chosen)" if g == tuning.get("best_stage3") else ""
        cells = (
            ["-"] * 4
            if b is None
            else [b["window"], b["min_noise_samples"], b["weight_at_noise_high"], b["weight_at_loss_high"]]
        )
        rows.append(
            f"| {'none' if b is None else 'yes'}{mark} | "
            + " | ".join(str(c) for c in cells)
            + f" | {g['score']:.5f} | {g['distance_m']:.4f} | {g['angle_deg']:.3f} |"
        )
    return "\n".join(rows) + "\n"


def base_blend(results: Path) -> str:
    """The base with and without its blend, and ``pid_tuned``, per condition on the same motions
    (``results/diagnostics/base_blend.json``): the error over the base without the blend (0.17.0's) in brackets."""
    from repro import results as R
    from repro.report.common import load_json

    rows = load_json(R.path("base_blend", Path(results)))
    if not rows:
        return R.missing("base_blend") + "\n"
    ref = next(r for r in rows if r.get("classical_config"))
    label = lambda r: (
        "without the blend (0.17.0)"
        if r is ref
        else f"`{r['controller']}`" + (" (0.18.0, shipped)" if r["controller"] == registry.ADAPTIVE_CLASSICAL else "")
    )
    out = _versus(rows, ref, label)
    out.append("| mean | " + " | ".join(f"{r['mean_distance_m']:.4f}" for r in rows) + " |")
    return (
        "\n".join(out) + f"\n\nMean distance error [m] on {ref['episodes']} motions (seeds {ref['first_seed']}-"
        f"{ref['first_seed'] + ref['episodes'] - 1}), the same for every column; lost leaders per column, "
        f"all conditions together: {' / '.join(str(r['lost']) for r in rows)}.\n"
    )
