"""RESULTS.md's string-stability section (issue 18), from ``results/formations/column_*/<controller>/summary.json``.

The bar table (the 50-robot columns under both topologies), the sizes table (last/first ratio against
the column length), and the linear theory's per-hop prediction beside the measured gains.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from repro import registry
from repro import results as R
from repro.config import EnvConfig
from repro.experiments import strings as S
from repro.report.common import load_json

AGAIN = "_no column runs yet: `./reproduce.sh formations`_"


def _runs(results: Path, n: int) -> list[tuple[str, str, dict]]:
    """(formation, controller, summary) of the n-robot columns: every controller on ``column_n``; on ``column_n_lp``
    only those that read the broadcast (the others' rows there equal their predecessor rows bit for bit)."""
    out = [(f"column_{n}", c, s) for c, s in S.column_summaries(results, f"column_{n}").items()]
    return out + [
        (f"column_{n}_lp", c, s)
        for c, s in S.column_summaries(results, f"column_{n}_lp").items()
        if registry.get(c).topology == "leader_predecessor"
    ]


def _lost(s: dict) -> str:
    return " / ".join(str(len(x)) for x in s.get("lost_followers", []))


def bar_table(results: Path, n: int = S.LONGEST) -> str:
    rows = [
        "| topology | controller | column mean [m] | first follower [m] | deepest [m] | last/first mean | "
        "last/first peak | "
        "max l2 gain | lost followers per episode | bar |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for _f, c, s in _runs(results, n):
        ss, ev = s["string_stability"], s["string_stability"]["error_vs_depth"]
        rows.append(
            f"| {s.get('topology', 'predecessor')} | {registry.label(c)} | {s['distance_error_mean_m']:.3f} | "
            f"{ev[0]['distance_error_mean_m']:.3f} | {ev[-1]['distance_error_mean_m']:.3f} | "
            f"{ss['last_over_first_mean']:.2f} | {ss['last_over_first_peak']:.2f} | {ss['l2_gain_max']:.2f} | "
            f"{_lost(s)} | {'**met**' if S.meets_bar(s) else 'no'} |"
        )
    return "\n".join(rows) + "\n" if len(rows) > 2 else AGAIN + "\n"


def sizes_table(results: Path) -> str:
    """Column mean and last/first mean ratio per controller against the column length, under its own topology."""
    runs = {n: {c: s for _f, c, s in _runs(results, n)} for n in S.SIZES}
    ctrls = [c for c in registry.REGISTRY if any(c in r for r in runs.values())]
    if not ctrls:
        return AGAIN + "\n"
    rows = [
        "| controller | topology | " + " | ".join(f"{n} robots" for n in S.SIZES) + " |",
        "|---|---|" + "---|" * len(S.SIZES),
    ]
    for c in ctrls:
        cells = []
        for n in S.SIZES:
            s = runs[n].get(c)
            cells.append(
                "-"
                if s is None
                else f"{s['distance_error_mean_m']:.2f} m, {s['string_stability']['last_over_first_mean']:.1f}x"
                + (f", {S.lost_total(s)} lost" if any(s["lost_followers"]) else "")
            )
        rows.append(f"| {registry.label(c)} | {registry.get(c).topology} | " + " | ".join(cells) + " |")
    return "\n".join(rows) + "\n"


def theory_table(results: Path, env_cfg: EnvConfig | None = None, n: int = S.LONGEST) -> str:
    cfg = env_cfg or EnvConfig()
    th = S.theory(cfg)
    rows = [
        "| controller | law (lateral axis) | predicted per-hop peak gain | at ω [rad/s] | predicted bound at "
        f"depth {n - 1} | "
        f"measured max l2 gain, {n} robots (predecessor / leader-predecessor) |",
        "|---|---|---|---|---|---|",
    ]
    meas = {f: S.column_summaries(results, f) for f in (f"column_{n}", f"column_{n}_lp")}
    for c, r in th.items():
        m = [meas[f][c]["string_stability"]["l2_gain_max"] if c in meas[f] else None for f in meas]
        bound = f"{r['peak'] ** (n - 2):.3g}x" if r["peak"] > 1 else "none (< 1: a disturbance shrinks at every hop)"
        rows.append(
            f"| {registry.label(c)} | {r['form']} | {r['peak']:.3f} | {r['w_rad_s']:.2f} | "
            f"{bound} | {' / '.join('-' if x is None else f'{x:.2f}' for x in m)} |"
        )
    return "\n".join(rows) + "\n"


def vector_line(results: Path) -> str:
    """The vector env's benchmark against 8 separate envs, and the physics floor under it."""
    b = load_json(Path(results) / R.BENCHMARKS / R.BENCHMARKS_JSON)
    if b is None:
        return "_no benchmark yet: `./reproduce.sh bench`_"
    med = {x["name"]: x["stats"]["median"] for x in b.get(R.BENCH_ROWS, [])}
    keys = (
        "test_vector_env_transitions[vector_entry_point]",
        "test_vector_env_transitions[separate]",
        "test_world_step[1]",
        "test_world_step[8]",
    )
    if not all(k in med for k in keys):
        return "_no vector-env benchmark yet: `./reproduce.sh bench`_"
    vec, sep, w1, w8 = (med[k] * 1e3 for k in keys)
    return (
        f"8 pairs through the vector env: {8 / vec * 1e3:,.0f} transitions/s; 8 separate envs stepped in turn: "
        f"{8 / sep * 1e3:,.0f} transitions/s: **{sep / vec:.2f}x** (bar ≥ 3x, **not met**). The physics alone "
        f"(`World.step`, drive targets + 5 PhysX substeps, moving robots) costs {w8 / 8:.3f} ms per pair per "
        "control step "
        f"in the 8-pair scene against {w1:.3f} ms in a one-pair scene, so even with no Python at all the "
        "vector env could "
        f"reach at most {sep / 8 / (w8 / 8):.2f}x: PhysX's CPU cost grows with the bodies, and one scene "
        "shares little of it "
        "(`test_world_step`, `test_vector_env_transitions`, quiet machine, one thread)"
    )


def lever_arm_line(results: Path) -> str:
    """The leader-predecessor reference on the 50-robot column with and without angle noise (the one change)."""
    off = load_json(Path(results) / R.DIAGNOSTICS / "strings_no_angle_noise" / R.SUMMARY)
    if off is None:
        return "(not measured: see the command above)"
    on = S.column_summaries(results, f"column_{S.LONGEST}_lp").get(registry.STRING_REFERENCES[0])
    fmt = lambda s: (
        f"column mean {s['distance_error_mean_m']:.3f} m, deepest "
        f"{s['string_stability']['error_vs_depth'][-1]['distance_error_mean_m']:.3f} m, "
        f"last/first {s['string_stability']['last_over_first_mean']:.2f}"
    )
    return f"without angle noise {fmt(off)}" + (f"; with it (the table) {fmt(on)}" if on else "")


def observer_string_law() -> str:
    """The tuned law of ``pid_observer_string``, from its config (``repro tune string`` wrote it)."""
    from repro.config import load_observer_config

    c = load_observer_config(registry.get(registry.STRING_REFERENCES[1]).pid_path)
    return (
        f"integral gain {c.y.ki:g}, {c.observer.feedforward:g} of the estimated leader velocity fed forward, "
        f"proportional gain {c.y.kp:g} s⁻¹"
    )


SEEDS_DIR = "seeds"  # results/formations/seeds/<column>/<controller>/seed<k>/summary.json


def seed_summaries(results: Path, column: str, controller: str) -> dict[int, dict]:
    root = Path(results) / R.FORMATIONS / SEEDS_DIR / column / controller
    found = {int(d.name[4:]): load_json(d / R.SUMMARY) for d in sorted(root.glob("seed*")) if d.name[4:].isdigit()}
    return {k: v for k, v in found.items() if v}


def column_mean(s: dict) -> float:
    return s["distance_error_mean_m"]


def last_over_first(s: dict) -> float:
    return s["string_stability"]["last_over_first_mean"]


def _own_column(n: int, controller: str) -> str:
    return S.column_name(n, registry.get(controller).topology)


def seeds_table(results: Path) -> str:
    """The string-trained controllers and their pair-trained base, every weight seed, every column length,
    each under its own topology: column mean, last/first mean, followers lost (summed over the episodes)."""
    rows = [
        "| controller | topology | robots | column mean [m] per seed (median) | last/first mean per seed (median) | "
        "lost per seed | seeds meeting the bar |",
        "|---|---|---|---|---|---|---|",
    ]
    for c, topo in registry.string_seed_runs():
        for n in S.SIZES:
            ss = list(seed_summaries(results, S.column_name(n, topo), c).values())
            if not ss:
                continue
            mean, ratio = [column_mean(s) for s in ss], [last_over_first(s) for s in ss]
            rows.append(
                f"| {registry.label(c)} | {topo} | {n} | {' / '.join(f'{x:.3f}' for x in mean)} "
                f"({np.median(mean):.3f}) | "
                f"{' / '.join(f'{x:.2f}' for x in ratio)} ({np.median(ratio):.2f}) | "
                f"{' / '.join(str(S.lost_total(s)) for s in ss)} | {sum(map(S.meets_bar, ss))} of {len(ss)} |"
            )
    return (
        "\n".join(rows) + "\n" if len(rows) > 2 else "_no weight-seed column runs yet: `./reproduce.sh formations`_\n"
    )


def trained_verdict(results: Path, n: int = S.LONGEST) -> str:
    """One sentence per string-trained controller: its seeds' median on the n-robot column against its pair-trained
    base's (the one change: the collection scene), and how many seeds meet the bar."""
    out = []
    for c, base in registry.STRING_TRAINED.items():
        mine = list(seed_summaries(results, _own_column(n, c), c).values())
        ref = list(seed_summaries(results, _own_column(n, base), base).values())
        if not mine or not ref:
            continue
        med = lambda ss, key: float(np.median([key(s) for s in ss]))
        out.append(
            f"{registry.label(c)} ({registry.get(c).topology}): median column mean {med(mine, column_mean):.3f} m, "
            f"last/first {med(mine, last_over_first):.2f}, {med(mine, S.lost_total):.0f} followers lost over 3 "
            "episodes, "
            f"{sum(map(S.meets_bar, mine))} of {len(mine)} seeds meeting the bar, against the pair-trained "
            f"{registry.label(base)}'s {med(ref, column_mean):.3f} m, {med(ref, last_over_first):.2f} and "
            f"{med(ref, S.lost_total):.0f} lost "
            f"({sum(map(S.meets_bar, ref))} of {len(ref)} seeds)"
        )
    return "; ".join(out) + "." if out else "(no weight-seed column runs yet: `./reproduce.sh formations`)"


# results/diagnostics/<this>/<column>/<controller>/summary.json: seed 0's best-evaluated weights
BEST_DIR = "strings_best_seed0"


def best_checkpoint_line(results: Path) -> str:
    """Seed 0 of each string-trained controller with the best-evaluated weights of its run instead of its last
    (the one change), against the shipped last weights on the same column."""
    out = []
    fmt = lambda s: f"{column_mean(s):.3f} m, last/first {last_over_first(s):.2f}, {S.lost_total(s)} lost"
    for c in registry.STRING_TRAINED:
        for n in S.SIZES:
            col = _own_column(n, c)
            best = load_json(Path(results) / R.DIAGNOSTICS / BEST_DIR / col / c / R.SUMMARY)
            last = S.column_summaries(results, col).get(c)
            if best and last:
                out.append(
                    f"{registry.label(c)}, {n} robots: best-evaluated weights {fmt(best)}; last weights {fmt(last)}"
                )
    return "; ".join(out) if out else "(not measured)"


def met_controllers(results: Path) -> list[str]:
    """The controllers whose longest column meets issue 18's bar (either topology)."""
    return sorted({c for _, c, s in _runs(results, S.LONGEST) if S.meets_bar(s)})


def values(results: Path) -> dict[str, str]:
    """What the template's string section names."""
    met = [(f, c) for f, c, s in _runs(results, S.LONGEST) if S.meets_bar(s)]
    learned = [x for x in met if registry.get(x[1]).learned]
    say = lambda xs: ", ".join(
        f"{registry.label(c)} ({'leader_predecessor' if f.endswith('_lp') else 'predecessor'})" for f, c in xs
    )
    return {
        "STRING_BAR_TABLE": bar_table(results),
        "STRING_SIZES_TABLE": sizes_table(results),
        "STRING_THEORY_TABLE": theory_table(results),
        "VECTOR_LINE": vector_line(results),
        "STRING_LEVER_ARM": lever_arm_line(results),
        "STRING_OBSERVER_LAW": observer_string_law(),
        "STRING_SEEDS_TABLE": seeds_table(results),
        "STRING_TRAINED_VERDICT": trained_verdict(results),
        "STRING_BEST_LINE": best_checkpoint_line(results),
        "STRING_MET": say(met) if met else "none",
        "STRING_LEARNED_MET": say(learned) if learned else "none",
    }
