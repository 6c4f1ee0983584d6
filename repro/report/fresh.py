"""The residual against its base beyond the sweep's 10 episodes (issue 26, 0.16.0-0.18.0): its weights on fresh leader
motions
paired with the base alone (``repro eval validate --against``), the bar measured on those motions, the candidates'
ratio to the base on the selection motions, and the residual's rows of an earlier sweep beside the committed one."""

from __future__ import annotations

from pathlib import Path

from repro import results as R
from repro import runs
from repro.report.residual import ADAPT, HARSH, RES, _above, _fmt, _points

# 0.16.0's runs scored with select_score: ratio_to_base, one change each from 0.15.0's recipe (seed 0 unless shipped),
# and 0.17.0's ablation, the penalty 0.5 with select_not_above_base: the catalogue's runs tagged residual-ratio and
# residual-penalty05 (configs/runs.yaml)
# the tags of results/diagnostics/residual_fresh{tag}.json: the weights on 40 fresh motions, paired with their base
FRESH_HOLD, FRESH_PENALTY1, FRESH_PENALTY05, FRESH_BLEND = "_hold", "_penalty1", "_penalty05", "_blend"
FRESH_TURN = "_turn"  # 0.21.0's weights on the coordinated-turn base (measured in 0.22.0)
FRESH_STARTUP = "_startup"  # 0.24.0's weights on the base with the start-up hold
# results/diagnostics/residual_sweep{tag}.json: earlier sweeps' rows (residual_sweep): 0.15.0's, and 0.16.0's weights on
# 0.17.0's base (the committed sweep since 0.18.0 has the weights retrained on the blended base)
SWEEP_HOLD, SWEEP_PENALTY1 = "_hold", "_penalty1"
SWEEP_TURN = "_turn"  # 0.23.0's sweep: the 0.21.0 weights on their coordinated-turn base (kept in 0.24.0)
SWEEP_STARTUP = "_startup"  # 0.24.0's sweep: its weights on their start-up-hold base (kept in 0.25.0)


def _fresh_rows(results: Path, tag: str) -> list[dict] | None:
    from repro.report.common import load_json

    return load_json(R.path("residual_fresh", Path(results), tag=tag))


def _above_base(rows: list[dict]) -> dict[str, list[dict]]:
    """Per condition, the seeds' rows whose paired interval puts them above the base (row 0)."""
    return {
        c: hits
        for c in rows[0]["conditions"]
        if (hits := [r for r in rows[1:] if r["paired"][c]["verdict"] == "above"])
    }


def _seed(r: dict) -> str:
    return r["checkpoint"].rsplit("seed", 1)[-1]


def fresh_table(results: Path, tag: str) -> str:
    """The residual's weights against their base alone on fresh leader motions (``repro eval validate --against``):
    per condition the base's error and each seed's ratio to it, marked where the paired 95 % interval of the
    per-episode difference excludes zero."""
    import statistics

    rows = _fresh_rows(results, tag)
    if not rows:
        return R.missing("residual_fresh", tag=tag) + "\n"
    base, mine = rows[0], rows[1:]
    mark = {"above": " (above)", "below": " (below)", "level": ""}
    head = [
        "| condition | base alone [m] | "
        + " | ".join(f"`{r['checkpoint']}`" for r in mine)
        + " | median of the seeds |",
        "|---|---|" + "---|" * len(mine) + "---|",
    ]
    for c, (err, _) in base["conditions"].items():
        cells = [f"{r['paired'][c]['ratio']:.3f}{mark[r['paired'][c]['verdict']]}" for r in mine]
        med = statistics.median(r["paired"][c]["ratio"] for r in mine)
        head.append(f"| {c} | {err:.4f} | " + " | ".join(cells) + f" | {med:.3f} |")
    lost = sum(r["lost"] for r in mine)
    note = (
        f"{base['episodes']} motions (seeds {base['first_seed']}-{base['first_seed'] + base['episodes'] - 1}), "
        "the same for "
        f"every controller; ratios are residual / base; (above) and (below): the paired 95 % interval of the "
        f"per-episode difference excludes zero. Lost leaders over the seeds: {lost}. Above its base: "
        + (
            "; ".join(f"{c} (seed {', '.join(_seed(r) for r in hits)})" for c, hits in _above_base(rows).items())
            or "nowhere"
        )
        + "."
    )
    return "\n".join(head) + "\n\n" + note + "\n"


def fresh_above(results: Path, tag: str) -> str:
    """Where recipe ``tag``'s seeds are above their base on the fresh motions, with their excess (or "nowhere")."""
    rows = _fresh_rows(results, tag)
    if not rows:
        return "-"
    return (
        "; ".join(
            f"{c} (seed " + ", ".join(f"{_seed(r)} +{100 * (r['paired'][c]['ratio'] - 1):.1f} %" for r in hits) + ")"
            for c, hits in _above_base(rows).items()
        )
        or "nowhere"
    )


def _fresh_bar(results: Path, recipes: tuple[tuple[str, str], ...]) -> tuple[list[str], dict[str, list[str]]] | None:
    """Issue 26's bar on the 40 fresh motions: the table's lines and, per recipe label, the conditions it is short at;
    None when a file is missing. Each recipe is judged against the classical rows and *its own* base (a recipe of
    another version ran on another base). See :func:`fresh_bar_table`."""
    import statistics

    from repro.report.common import load_json

    classical = load_json(R.path("classical_fresh", Path(results))) or []
    runs = [(label, rows) for tag, label in recipes if (rows := _fresh_rows(results, tag))]
    if not classical or not runs:
        return None
    head = [
        "| condition | best of "
        + ", ".join(f"`{r['controller']}`" for r in classical)
        + " [m] | "
        + " | ".join(f"{label}: its base [m] | {label}: median / best fair classical, / base" for label, _ in runs)
        + " |",
        "|---|---|" + "---|---|" * len(runs),
    ]
    short: dict[str, list] = {label: [] for label, _ in runs}
    for c in runs[0][1][0]["conditions"]:
        a, v = c.rsplit(" ", 1)
        others = min((r["conditions"][c][0], r["controller"]) for r in classical)
        cells = []
        for label, rows in runs:
            base, mine = rows[0], rows[1:]
            best = min(others, (base["conditions"][c][0], base["controller"]))
            med = statistics.median(r["conditions"][c][0] for r in mine)
            above = sum(r["paired"][c]["verdict"] == "above" for r in mine) * 2 > len(mine)
            fail = (med >= best[0]) if HARSH(a, float(v)) else (med > 1.05 * best[0])
            if fail or above or sum(r["conditions"][c][1] for r in mine):
                short[label].append(c)
            cells.append(
                f"{base['conditions'][c][0]:.4f} | {med:.4f}: {med / best[0]:.3f}, {med / base['conditions'][c][0]:.3f}"
                f"{' **short**' if fail or above else ''}"
            )
        head.append(
            f"| {c}{' (harsh)' if HARSH(a, float(v)) else ''} | {others[0]:.4f} `{others[1]}` | "
            + " | ".join(cells)
            + " |"
        )
    return head, short


def fresh_bar_table(results: Path, recipes: tuple[tuple[str, str], ...]) -> str:
    """Per condition the best of the classical rows on the fresh motions and, per recipe (tag, label), its base alone
    and
    the median over its seeds with its ratio to the best fair classical controller (those rows and its base) and to its
    base; "short" marks a point where the bar fails (a harsh point not below the best classical, another more
    than 5 % above it, or above its base by the paired interval for most seeds)."""
    bar = _fresh_bar(results, recipes)
    if bar is None:
        return R.missing("classical_fresh") + "\n"
    head, short = bar
    note = "; ".join(f"{label}: short at {', '.join(ks) or 'no point'}" for label, ks in short.items())
    return "\n".join(head) + "\n\n" + note + ".\n"


def fresh_short(results: Path, tag: str) -> str:
    """Where recipe ``tag`` misses the bar on the fresh motions ("no point", or "-" when not measured)."""
    bar = _fresh_bar(results, ((tag, tag),))
    return "-" if bar is None else ", ".join(bar[1][tag]) or "no point"


def sweep_change(
    results: Path, kept: str, before: str = "before", now: str = "now", kept_now: str | None = None
) -> str:
    """The residual (median over its weight seeds) and its base at every in-range one-axis point: in the sweep kept as
    ``kept`` and in the committed one (or the one kept as ``kept_now``); the base column is the later sweep's."""
    old, _ = _points(results, kept)
    new, _ = _points(results, kept_now)
    if not old or not any(RES in p for p in new.values()):
        return R.missing("residual_sweep", tag=kept) + "\n"
    rows = [f"| point | base alone | residual, {before} | residual, {now} | {now} / base |", "|---|---|---|---|---|"]
    for k in sorted(new, key=lambda k: (k[0], k[1])):
        n, o = new[k], old.get(k, {})
        if RES not in n or ADAPT not in n:
            continue
        rows.append(
            f"| {k[0]} {k[1]:g} | {_fmt(n[ADAPT])} | {_fmt(o.get(RES))} | {_fmt(n[RES])} | "
            f"{n[RES]['distance_m'] / n[ADAPT]['distance_m']:.3f} |"
        )
    return "\n".join(rows) + "\n"


def values(results: Path, checkpoints: Path) -> dict:
    from repro.report.bank import base_blend, base_parts, blend_tuning
    from repro.report.selection import ratio_table

    return {
        "RESIDUAL_RATIO": ratio_table(checkpoints, runs.labelled("residual-ratio")),
        "RESIDUAL_FRESH_HOLD": fresh_table(results, FRESH_HOLD),
        "RESIDUAL_FRESH": fresh_table(results, FRESH_PENALTY1),
        "RESIDUAL_FRESH_BAR": fresh_bar_table(results, ((FRESH_HOLD, "0.15.0"), (FRESH_PENALTY1, "0.16.0"))),
        "RESIDUAL_FRESH_PENALTY05": fresh_table(results, FRESH_PENALTY05),
        "BASE_PARTS": base_parts(results),
        "BASE_BLEND": base_blend(results),
        "BLEND_TUNING": blend_tuning(),
        "RESIDUAL_FRESH_BAR_PENALTY05": fresh_bar_table(
            results, ((FRESH_PENALTY1, "0.16.0, penalty 1.0"), (FRESH_PENALTY05, "penalty 0.5"))
        ),
        "RESIDUAL_FRESH_SHORT_PENALTY05": fresh_short(results, FRESH_PENALTY05),
        "RESIDUAL_RATIO_PENALTY05": "\n".join(
            ratio_table(checkpoints, runs.labelled("residual-penalty05"), c) for c in ("delay_s 0", "noise_m 0.05")
        ),
        "RESIDUAL_FRESH_SHORT": fresh_short(results, FRESH_PENALTY1),
        "RESIDUAL_FRESH_SHORT_HOLD": fresh_short(results, FRESH_HOLD),
        "RESIDUAL_FRESH_ABOVE_HOLD": fresh_above(results, FRESH_HOLD),
        "RESIDUAL_FRESH_ABOVE": fresh_above(results, FRESH_PENALTY1),
        "RESIDUAL_ABOVE_BASE_HOLD": _above(results, SWEEP_HOLD),
        "RESIDUAL_SWEEP_CHANGE": sweep_change(results, SWEEP_HOLD, "0.15.0", "0.16.0", SWEEP_PENALTY1),
        "RESIDUAL_SWEEP_CHANGE_BLEND": sweep_change(results, SWEEP_PENALTY1, "0.16.0 on 0.17.0's base", "0.18.0"),
        "RESIDUAL_SWEEP_CHANGE_STARTUP": sweep_change(
            results, SWEEP_TURN, "0.21.0 (0.23.0's sweep)", "0.24.0", SWEEP_STARTUP
        ),
        "RESIDUAL_FRESH_BLEND": fresh_table(results, FRESH_BLEND),
        "RESIDUAL_FRESH_BAR_BLEND": fresh_bar_table(results, ((FRESH_PENALTY1, "0.16.0"), (FRESH_BLEND, "0.18.0"))),
        "RESIDUAL_FRESH_SHORT_BLEND": fresh_short(results, FRESH_BLEND),
        "RESIDUAL_FRESH_TURN": fresh_table(results, FRESH_TURN),
        "RESIDUAL_FRESH_BAR_TURN": fresh_bar_table(results, ((FRESH_BLEND, "0.18.0"), (FRESH_TURN, "0.21.0"))),
        "RESIDUAL_FRESH_SHORT_TURN": fresh_short(results, FRESH_TURN),
        "RESIDUAL_FRESH_STARTUP": fresh_table(results, FRESH_STARTUP),
        "RESIDUAL_FRESH_BAR_STARTUP": fresh_bar_table(results, ((FRESH_TURN, "0.21.0"), (FRESH_STARTUP, "0.24.0"))),
    }
