"""Issue 26's section: the adaptive observer-PID, the residual RSAC on it, and who is best where.

Read from the committed sweep (``robustness``: median over weight seeds) and the residual's run folders; a
missing file renders as the command that makes it.
"""

from __future__ import annotations

from pathlib import Path

from repro import registry
from repro import results as R
from repro.report.residual_runs import (
    HOLD,
    SELECT20,
    VALIDATION_240K,
    VALIDATION_BASE035,
    VALIDATION_BASE_BASE035,
    VALIDATION_BASE_HOLD,
    VALIDATION_BASE_HOLD_UNRELEASED,
    VALIDATION_BASE_PREDICTION,
    VALIDATION_EVAL20,
    VALIDATION_HOLD,
    VALIDATION_HOLD_UNRELEASED,
    VALIDATION_NOISE_INPUT,
    VALIDATION_PENALTY1,
    VALIDATION_PREDICTION,
    VALIDATION_SELECT,
    VALIDATION_SELECT5,
    _num,
    _residual_train_config,
    _trained_at,
    attempts_table,
    design,
    fast_update_verdict,
    validation_table,
)

RES, ADAPT = registry.RESIDUAL, registry.ADAPTIVE_CLASSICAL
ORACLE = next(n for n, e in registry.REGISTRY.items() if e.oracle)
HARSH = lambda a, v: (
    (a == "delay_s" and v >= 0.3) or (a == "packet_loss" and v >= 0.3) or (a == "noise_m" and v >= 0.03)
)
LEARNED = tuple(n for n, e in registry.REGISTRY.items() if e.learned and n != RES)


def _points(results: Path, kept: str | None = None) -> tuple[dict, list]:
    """The committed sweep's in-range one-axis median rows by point (``kept``: a tag of the rows kept from an earlier
    sweep, ``residual_sweep``), and all its rows."""
    from repro.experiments.robustness import in_training_range

    rob = (R.load("residual_sweep", results, tag=kept) if kept else R.load("robustness_sweep", results)) or {}
    med: dict = {}
    for r in rob.get("median_rows", []):
        if isinstance(r["value"], list) or not in_training_range(r["axis"], r["value"]):
            continue
        med.setdefault((r["axis"], float(r["value"])), {})[r["controller"]] = r
    return med, rob.get("rows", [])


def _fmt(r: dict | None) -> str:
    if not r:
        return "-"
    lost = f" / {r['lost']:.0f} lost" if r["lost"] else ""
    return f"{r['distance_m']:.3f}{lost}"


def _best(p: dict, names) -> tuple[str, dict] | None:
    rows = [(c, p[c]) for c in names if c in p]
    return min(rows, key=lambda cr: cr[1]["distance_m"]) if rows else None


def _lowest(p: dict, names) -> tuple[str, dict]:
    """``_best`` where a row must exist (every sweep point has the classical references' rows)."""
    best = _best(p, names)
    if best is None:
        raise ValueError(f"no row of {', '.join(names)} at this point")
    return best


def table(results: Path) -> str:
    med, _ = _points(results)
    if not any(RES in p for p in med.values()):
        return R.missing("robustness_sweep")
    rows = [
        "| point | best classical, delay hidden | `pid_observer_adaptive` | delay known: `pid_observer_oracle` "
        "| `rsac_residual` [seed range] | residual / its base | best learned before | best, delay hidden | "
        "best, delay known |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for (a, v), p in sorted(med.items()):
        if RES not in p:
            continue
        bc = _lowest(p, registry.classical_references())
        r, base = p[RES], p.get(ADAPT)
        rng = f" [{r['distance_seed_min_m']:.3f}-{r['distance_seed_max_m']:.3f}]" if "distance_seed_min_m" in r else ""
        bl = _best(p, LEARNED)
        hidden = _lowest(p, (*registry.classical_references(), *LEARNED, RES))
        known = _lowest(p, (*registry.classical_references(), *LEARNED, RES, ORACLE))
        rows.append(
            f"| {a} {v:g}{' (harsh)' if HARSH(a, v) else ''} | {_fmt(bc[1])} `{bc[0]}` | {_fmt(base)} | "
            f"{_fmt(p.get(ORACLE))} | {_fmt(r)}{rng} | {r['distance_m'] / base['distance_m']:.2f} | "
            f"{_fmt(bl[1]) + ' `' + bl[0] + '`' if bl else '-'} | `{hidden[0]}` | `{known[0]}` |"
        )
    return "\n".join(rows) + "\n"


def bar(results: Path) -> dict:
    """Issue 26's bar, measured: what holds and what defeats it."""
    med, rows = _points(results)
    mine = {k: p for k, p in med.items() if RES in p}
    if not mine:
        return {}
    seeds = sorted({r["weights_seed"] for r in rows if r["controller"] == RES and r.get("weights_seed") is not None})
    lost = [k for k, p in mine.items() if p[RES]["lost"] > 0]
    above_base = [k for k, p in mine.items() if ADAPT in p and p[RES]["distance_m"] > p[ADAPT]["distance_m"]]
    harsh_fail, soft_fail, oracle_wins = [], [], 0
    for k, p in mine.items():
        d = p[RES]["distance_m"]
        bc = _lowest(p, registry.classical_references())
        if HARSH(*k) and not d < bc[1]["distance_m"]:
            harsh_fail.append(k)
        if not HARSH(*k) and d > 1.05 * bc[1]["distance_m"]:
            soft_fail.append(k)
        if ORACLE in p and d < p[ORACLE]["distance_m"]:
            oracle_wins += 1
    pp = med.get(("delay_s", 0.1), {})
    rate = (pp.get(RES, {}).get("command_rate_mean"), pp.get(registry.OBSERVER_PID, {}).get("command_rate_mean"))
    adapt = {k: p for k, p in med.items() if ADAPT in p}
    a_lost = [k for k, p in adapt.items() if p[ADAPT]["lost"] > 0]
    a_ratio = {
        k: p[ADAPT]["distance_m"] / p[ORACLE]["distance_m"]
        for k, p in adapt.items()
        if k[0] == "delay_s" and ORACLE in p
    }
    gains = [p[RES]["distance_m"] / p[ADAPT]["distance_m"] for p in mine.values() if ADAPT in p]
    hidden_names = (*registry.classical_references(), *LEARNED, RES)
    best_hidden = sum(1 for p in mine.values() if _lowest(p, hidden_names)[0] == RES)
    return {
        "gains": gains,
        "best_hidden": best_hidden,
        "seeds": seeds,
        "n": len(mine),
        "lost": lost,
        "above_base": above_base,
        "harsh_fail": harsh_fail,
        "soft_fail": soft_fail,
        "oracle_wins": oracle_wins,
        "rate": rate,
        "adapt_lost": a_lost,
        "adapt_ratio": a_ratio,
        "n_harsh": sum(HARSH(*k) for k in mine),
    }


def _above(results: Path, kept: str | None = None) -> str:
    """The in-range points where the residual is above its base alone, each with its excess (or "none"); ``kept``:
    in the rows kept from an earlier sweep."""
    med, _ = _points(results, kept)
    above = [k for k, p in med.items() if RES in p and ADAPT in p and p[RES]["distance_m"] > p[ADAPT]["distance_m"]]
    return (
        ", ".join(
            f"{a} {v:g} (+{100 * (med[(a, v)][RES]['distance_m'] / med[(a, v)][ADAPT]['distance_m'] - 1):.1f} %)"
            for a, v in above
        )
        or "none"
    )


def _pts(ks) -> str:
    return ", ".join(f"{a} {v:g}" for a, v in ks) if ks else "none"


def verdict(results: Path) -> str:
    b = bar(results)
    if not b:
        return f"Not measured yet: {R.missing('robustness_sweep')}"
    worst = max(b["adapt_ratio"].values()) if b["adapt_ratio"] else float("nan")
    rate = b["rate"]
    ok = (
        not (b["lost"] or b["above_base"] or b["harsh_fail"] or b["soft_fail"])
        and rate[0] is not None
        and rate[0] <= rate[1]
    )
    lines = [
        f"**`pid_observer_adaptive`** (nominal figures plus the training ranges, never told the condition) loses "
        f"{'no leader' if not b['adapt_lost'] else 'leaders at ' + _pts(b['adapt_lost'])} inside the ranges "
        "and is within "
        f"{worst:.2f}x of the oracle at every delay up to 0.5 s (bar 1.3x). "
        f"**`rsac_residual`** ({len(b['seeds'])} weight seeds, median) is below its base alone at "
        f"{sum(g < 1 for g in b['gains'])} of {len(b['gains'])} in-range points (residual / base "
        f"{min(b['gains']):.2f}-{max(b['gains']):.2f}), the most precise controller built from the nominal figures at "
        f"{b['best_hidden']} of them, and meets issue 26's bar: **{'yes' if ok else 'no'}**.",
        "",
        "| bar item | measured |",
        "|---|---|",
        f"| no lost leader inside the ranges | lost at: {_pts(b['lost'])} |",
        f"| never above its base alone | above at: {_above(results)} |",
        "| below the best fair classical at every harsh point | "
        f"{b['n_harsh'] - len(b['harsh_fail'])}/{b['n_harsh']}; not at: {_pts(b['harsh_fail'])} |",
        f"| at most 5 % above it elsewhere | more than 5 % above at: {_pts(b['soft_fail'])} |",
        f"| paper-point command rate <= `pid_observer`'s | {_num(rate[0])} vs {_num(rate[1])} |",
        f"| goal: below the oracle everywhere in range | {b['oracle_wins']}/{b['n']} points |",
    ]
    return "\n".join(lines)


def values(results: Path, checkpoints: Path) -> dict:
    from repro.report.bank import adaptive_bank, evidence_tuning, noise_hold_tuning
    from repro.report.selection import selection_table

    return {
        "RESIDUAL_VERDICT": verdict(results),
        "RESIDUAL_TABLE": table(results),
        "RESIDUAL_DESIGN": design(checkpoints),
        "RESIDUAL_ATTEMPTS": attempts_table(checkpoints),
        "RESIDUAL_VALIDATION": validation_table(results),
        "RESIDUAL_VALIDATION_BASE035": validation_table(results, VALIDATION_BASE035, VALIDATION_BASE_BASE035),
        "RESIDUAL_VALIDATION_NOISE_INPUT": validation_table(results, VALIDATION_NOISE_INPUT),
        "RESIDUAL_VALIDATION_PREDICTION": validation_table(results, VALIDATION_PREDICTION, VALIDATION_BASE_PREDICTION),
        "RESIDUAL_VALIDATION_240K": validation_table(results, VALIDATION_240K, VALIDATION_BASE_PREDICTION),
        "RESIDUAL_VALIDATION_EVAL20": validation_table(results, VALIDATION_EVAL20, VALIDATION_BASE_PREDICTION),
        "RESIDUAL_VALIDATION_SELECT": validation_table(results, VALIDATION_SELECT, VALIDATION_BASE_PREDICTION),
        "RESIDUAL_VALIDATION_SELECT5": validation_table(results, VALIDATION_SELECT5, VALIDATION_BASE_PREDICTION),
        "RESIDUAL_VALIDATION_HOLD": validation_table(results, VALIDATION_HOLD, VALIDATION_BASE_HOLD),
        "RESIDUAL_VALIDATION_HOLD_UNRELEASED": validation_table(
            results, VALIDATION_HOLD_UNRELEASED, VALIDATION_BASE_HOLD_UNRELEASED
        ),
        "RESIDUAL_VALIDATION_PENALTY1": validation_table(results, VALIDATION_PENALTY1, VALIDATION_BASE_HOLD),
        "RESIDUAL_SELECTION": selection_table(checkpoints, SELECT20),
        "RESIDUAL_SELECTION_HOLD": selection_table(checkpoints, HOLD),
        "RESIDUAL_COMMIT": _trained_at(checkpoints),
        "RESIDUAL_COMMIT_HOLD": _trained_at(checkpoints, HOLD),
        "RESIDUAL_ABOVE_BASE": _above(results),
        "RESIDUAL_TRAIN": _residual_train_config(),
        "EVIDENCE_TUNING": evidence_tuning(),
        "ADAPTIVE_BANK": adaptive_bank(),
        "NOISE_HOLD_TUNING": noise_hold_tuning(),
        "FAST_UPDATE_VERDICT": fast_update_verdict(results),
    }
