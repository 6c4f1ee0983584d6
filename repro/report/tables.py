"""The report's numbers and tables, each read from a file a project command wrote (summary.json, policy.json,
log.jsonl, bench.json, benchmarks.json, robustness.json): nothing here is typed by hand.

This module assembles the two contexts the templates render: ``report_sections`` (``results/report.md``) and
``verdict_values`` (``docs/RESULTS.md.j2``, ``docs/diagnosis.md.j2``), from the topic modules
(:mod:`.paper_figures`, :mod:`.cost`, :mod:`.adaptive`, :mod:`.strings`, :mod:`.diagnosis`) over one loader
(:mod:`.common`)."""

from __future__ import annotations

from pathlib import Path

from repro import registry
from repro import results as R
from repro.config import PAPER
from repro.report.adaptive import (
    adaptive_bar,
    adaptive_curve,
    adaptive_summary,
    fair_comparison_table,
    memory_verdict,
    smoothness_table,
)
from repro.report.common import LABEL, ONNX, load_json
from repro.report.cost import (
    _bench_means_ms,
    benchmark_table,
    cost_table,
    onnx_line,
    profile_table,
    run_cost_minutes,
    throughput_lines,
)
from repro.report.paper_figures import (
    ablation_table,
    checks_table,
    eval_range,
    ff_critic_50k_values,
    formation_cost_table,
    formations_table,
    observer_vs_tuned,
    random_motion_table,
    robustness_section,
    seed_values,
    training_table,
    v_shape_table,
)


def report_sections(results: Path, checkpoints: Path) -> dict[str, str]:
    """The tables of ``results/report.md`` (``repro/report/templates/report.md.j2``)."""
    return {
        "speed_sweep": random_motion_table(results),
        "formation_v": v_shape_table(results),
        "training": training_table(checkpoints),
        "variants": ablation_table(results, checkpoints),
        "pomdp_checks": checks_table(results),
        "throughput": throughput_lines(results),
        "cost": cost_table(results),
        "microbenchmarks": benchmark_table(results),
    }


def verdict_values(results: Path, checkpoints: Path) -> dict[str, str]:
    # what a missing file leaves in its place: the command that makes it
    vals: dict = {
        "FIG6_VERDICT": "(run repro figure fig6)",
        "COST_VERDICT": "(run repro bench)",
        "SB3_CHECK": "(train checkpoints/ablations/sac_50k and sb3_sac: ./reproduce.sh --retrain)",
    }
    from repro.experiments.ablations import variant_with

    vals["ablation_1_0"] = {}  # each controller's ablation run at 1.0 m/s (the hand-tuned PID's is the reference)
    for c in registry.REGISTRY:
        try:
            s = load_json(results / R.ABLATIONS / variant_with(controller=c, max_speed=1.0) / R.SUMMARY)
        except (KeyError, ValueError, StopIteration):
            s = None
        vals["ablation_1_0"][c] = f"{s['distance_error_mean_m']:.3f}" if s else "(run ./reproduce.sh ablations)"
    s = load_json(results / R.ABLATIONS / "rsac_paper_slices" / R.SUMMARY)
    vals["PAPER_SLICES"] = (
        (
            f"{s['distance_error_mean_m']:.3f} m / {s['angle_error_mean_deg']:.1f}° at 1.0 m/s "
            f"(lost leader in {s['lost_leader_episodes']}/{s['episodes']})"
        )
        if s
        else "(run ./reproduce.sh ablations)"
    )
    vals["d10"] = {}  # each Fig. 8 controller's mean distance error at 1.0 m/s
    for c in registry.sweep_controllers():
        s = load_json(results / R.RANDOM_MOTION / c / "v1.0" / R.SUMMARY)
        vals["d10"][c] = f"{s['distance_error_mean_m']:.3f}" if s else "(run ./reproduce.sh fig8)"
    rows = []
    csv = results / R.FIG6_TABLE_CSV
    if csv.is_file():
        import csv as csvlib

        table = list(csvlib.DictReader(csv.read_text().splitlines()))
        final_col = next((k for k in (table[0] if table else {}) if k.startswith("final")), None)
        finals = {r["algorithm"]: float(r[final_col]) for r in table if final_col and r.get(final_col)}
        best = max(finals, key=lambda a: finals[a]) if finals else None
        rows = [f"{LABEL.get(a, a)} {v:.1f}" for a, v in finals.items()]
        vals["FIG6_VERDICT"] = (
            "final return (last 20 episodes, mean over seeds): "
            + ", ".join(rows)
            + f"; highest: {LABEL.get(best, best) if best else best}"
        )
    v7 = []
    for c in registry.v_shape_controllers():
        s = load_json(results / R.V_SHAPE / c / R.SUMMARY)
        if s:
            f = "never" if s["time_to_form_s"] is None else f"{s['time_to_form_s']:.1f} s"
            v7.append(
                f"{LABEL[c]}: formed {f}, mean {s['distance_error_mean_m']:.2f} m / {s['angle_error_mean_deg']:.0f}°"
            )
    vals["FIG7_VERDICT"] = "; ".join(v7)
    # the paper's controllers only, over the speeds; every controller is in the figure and the table it points to
    fig8_table = "[the table](#fig-8--fig-9--random-motion-two-robots)"
    vals["FIG8_VERDICT"] = (
        _paper_ranges(results, "distance_error_mean_m", ".2f", " m")
        + f" mean distance error over 0.4-1.5 m/s; every controller: [Fig. 8](results/fig8.png), {fig8_table}"
    )
    vals["FIG9_VERDICT"] = (
        _paper_ranges(results, "angle_error_mean_deg", ".1f", "°")
        + f" mean angle error over 0.4-1.5 m/s; every controller: [Fig. 9](results/fig9.png), {fig8_table}"
    )
    b = load_json(results / R.BENCH_JSON)
    if b:
        r = b["controllers"]
        shown = [c for c in registry.BENCH_CONTROLLERS if c in r and c in LABEL and c != registry.OBSERVER_PID]
        vals["COST_VERDICT"] = (
            "controller p50 "
            + ", ".join(f"{LABEL[c]} {r[c]['latency_p50_us']:.0f} µs" for c in shown)
            + f"; process peak RSS ≈ {r[ONNX]['peak_rss_mb']:.0f} MB"
        )
    # SB3's SAC kept the 50k, batch-64, one-pair budget: it checks our SAC update in that same form
    ours_dir, sb3_name = registry.SB3_CHECK
    ours, sb3 = (
        load_json(checkpoints.parent / ours_dir / R.POLICY),
        load_json(checkpoints / sb3_name / "seed0" / R.POLICY),
    )
    if ours and sb3:
        vals["SB3_CHECK"] = (
            f"final evaluation of our SAC-MLP {ours['final']['eval_distance_error_m']:.3f} m / "
            f"{ours['final']['eval_angle_error_deg']:.1f}°, "
            f"SB3 SAC {sb3['final']['eval_distance_error_m']:.3f} m / {sb3['final']['eval_angle_error_deg']:.1f}° "
            f"(return {ours['final']['eval_return']:.1f} vs {sb3['final']['eval_return']:.1f})."
        )
    fig6 = results / R.FIG6_TABLE_MD
    vals["FIG6_TABLE"] = fig6.read_text() if fig6.is_file() else ""
    vals["FIG8_TABLE"] = random_motion_table(results)
    vals["FIG7_TABLE"] = v_shape_table(results)
    vals["TRAIN_TABLE"] = training_table(checkpoints)
    vals["ABLATION_TABLE"] = ablation_table(results, checkpoints)
    vals["COST_TABLE"] = cost_table(results)
    vals["PAPER_FRAME_MS"] = f"{PAPER['cost']['per_frame_ms']:g}"
    vals["BENCH_TABLE"] = benchmark_table(results)
    rsac_min = run_cost_minutes(results, registry.PAPER_FORM, ONNX)
    vals["RSAC_50K_MIN"] = f"{rsac_min:.0f}" if rsac_min else "(run ./reproduce.sh bench)"
    m = _bench_means_ms(results)
    ratio = m.get(f"test_gradient_step[{ONNX}_whole_episodes]", 0) / m.get(
        f"test_gradient_step[{registry.PAPER_FORM}]", float("inf")
    )
    vals["WHOLE_EPISODE_COST_RATIO"] = f"{ratio:.1f}" if ratio else "(run ./reproduce.sh bench)"
    vals["grad_ms"] = {
        c: f"{m[f'test_gradient_step[{c}]']:.1f}" if f"test_gradient_step[{c}]" in m else "(run ./reproduce.sh bench)"
        for c in registry.REGISTRY
    }
    from repro.experiments.ablations import long_runs

    vals["CHECKS_TABLE"] = checks_table(results)
    vals["THROUGHPUT"] = throughput_lines(results)
    from repro.experiments.ladder import ladder_table

    vals["LADDER_TABLE"] = ladder_table(results)
    vals["ROBUSTNESS"] = robustness_section(results)
    from repro.report import strings as string_section

    vals.update(string_section.values(results))
    vals["FORMATIONS_TABLE"] = formations_table(results, only=("grid_3x5", "diamond_4"))
    vals["FORMATION_COST_TABLE"] = formation_cost_table(results)
    vals["ONNX_LINE"] = onnx_line(results)
    vals["OBSERVER_VS_TUNED"] = observer_vs_tuned(results)
    vals.update(ff_critic_50k_values(results))
    vals["seeds"] = {c: seed_values(results, c) for c in registry.sweep_controllers() if registry.get(c).learned}
    vals["classical_names"] = ", ".join(f"`{c}`" for c in registry.classical_references())
    vals["speed_range"], vals["v_form"] = {}, {}
    for c in registry.sweep_controllers():  # the min-max of a Fig. 8 controller's mean distance over its speeds
        d = [
            x["distance_error_mean_m"]
            for x in (load_json(p) for p in (results / R.RANDOM_MOTION / c).glob(f"v*/{R.SUMMARY}"))
            if x
        ]
        vals["speed_range"][c] = f"{min(d):.2f}-{max(d):.2f}" if d else "(run ./reproduce.sh fig8)"
    for c in registry.v_shape_controllers():
        v = load_json(results / R.V_SHAPE / c / R.SUMMARY)
        t = v.get("time_to_form_s") if v else None
        vals["v_form"][c] = "never" if v and t is None else (f"{t:.1f} s" if v else "(run ./reproduce.sh fig7)")
    vals["FAIR_TABLE"] = fair_comparison_table(results)
    vals["ADAPTIVE_BAR"] = adaptive_bar(results)
    vals["MEMORY_VERDICT"] = memory_verdict(results)
    vals["SMOOTHNESS_TABLE"] = smoothness_table(results)
    vals["PROFILE_TABLE"] = profile_table(results)
    vals["ADAPTIVE_CURVE"] = adaptive_curve(checkpoints)
    vals["ADAPTIVE_SUMMARY"] = adaptive_summary(results)
    from repro.report import diagnosis

    vals["ADAPTIVE_DIAGNOSIS"] = diagnosis.table(results)
    vals["ADAPTIVE_DIAGNOSIS_VERDICT"] = diagnosis.budget_verdict(results)
    vals["ADAPTIVE_SPLIT"] = diagnosis.table(results, diagnosis.SPLIT_RUNS, nominal=registry.NOMINAL_OF_DIAGNOSED)
    vals["ADAPTIVE_SPLIT_VERDICT"] = diagnosis.budget_verdict(results, diagnosis.SPLIT_RUNS)
    vals["ADAPTIVE_NEXT"] = diagnosis.table(results, diagnosis.NEXT_RUNS)
    vals["NEXT_CAPS_VS_NOSLOT"] = diagnosis.versus(results, "adaptive_noslot_caps01", "adaptive_noslot")
    vals["NEXT_WALL"] = {r: diagnosis.wall_minutes(checkpoints, r) for r in ("hidden128", "noslot_caps01")}
    vals["ADAPTIVE_NEXT_VERDICT"] = diagnosis.budget_verdict(
        results, {k: v for k, v in diagnosis.NEXT_RUNS.items() if k != "adaptive_noslot"}
    )
    vals["ADAPTIVE_INPUTS"] = diagnosis.table(results, diagnosis.INPUT_RUNS)
    vals["ADAPTIVE_INPUTS_VERDICT"] = diagnosis.budget_verdict(results, diagnosis.INPUT_RUNS)
    vals["INPUTS_VELOCITY_VS_SLOT"] = diagnosis.versus(results, "adaptive_slot_velocity", "adaptive_slot")
    vals["INPUTS_WALL"] = {r: diagnosis.wall_minutes(checkpoints, r) for r in ("slot", "slot_velocity")}
    vals["EVAL_RANGE_100K"] = eval_range(checkpoints.parent, long_runs(checkpoints.parent, min_steps=100_000))
    return vals


def _paper_ranges(results: Path, key: str, fmt: str, unit: str) -> str:
    """``RSAC lo-hi, SAC-MLP lo-hi, PID lo-hi``: the paper's compared controllers' range of ``key`` over the speeds."""
    parts = []
    for c in (registry.DEFAULT_CONTROLLER, *registry.paper_baselines()):
        vals = [
            s[key]
            for v in PAPER["speeds"]
            if (s := load_json(R.path("random_motion_summary", results, controller=c, speed=v)))
        ]
        if vals:
            parts.append(f"{LABEL[c]} {min(vals):{fmt}}-{max(vals):{fmt}}{unit}")
    return ", ".join(parts) or "(run ./reproduce.sh fig8)"
