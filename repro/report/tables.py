"""The report's numbers and tables, each read from a file a project command wrote (summary.json,
policy.json, log.jsonl, bench.json, benchmarks.json, robustness.json): nothing here is typed by hand.

Controllers, labels and which seeds to compare come from :mod:`repro.registry`; the paper's own
figures from :data:`repro.config.PAPER`. :mod:`repro.report.render` puts them into the Jinja2
templates (``docs/RESULTS.md.j2``, ``repro/report/templates/*.j2``).
"""
from __future__ import annotations

import json
from pathlib import Path


from repro import registry
from repro.config import PAPER
from repro.io import REPO_ROOT

LABEL = {name: spec.label for name, spec in registry.REGISTRY.items()}
ONNX = registry.DEFAULT_CONTROLLER  # the controller `repro bench` also runs exported to ONNX


def load_json(p: Path) -> dict | None:
    """A result file's JSON, or None when it is missing or unreadable (the page then names the command)."""
    try:
        return json.loads(Path(p).read_text())
    except (OSError, ValueError):
        return None


def random_motion_table(results: Path, speeds=None) -> str:
    base = results / "random_motion"
    ctrls = [c for c in registry.sweep_controllers() if (base / c).is_dir()]
    if not ctrls:
        return "_no random-motion runs yet: `./reproduce.sh fig8`_\n"
    all_speeds = sorted({float(d.name[1:]) for c in ctrls for d in (base / c).iterdir() if d.is_dir()})
    rows = ["| max speed [m/s] | " + " | ".join(f"{LABEL[c]} dist [m]" for c in ctrls) + " | "
            + " | ".join(f"{LABEL[c]} angle [deg]" for c in ctrls) + " | lost leader (of episodes) |",
            "|" + "---|" * (2 * len(ctrls) + 2)]
    for v in speeds or all_speeds:
        s = {c: load_json(base / c / f"v{v:.1f}" / "summary.json") for c in ctrls}
        if any(x is None for x in s.values()):
            continue
        d = " | ".join(f"{s[c]['distance_error_mean_m']:.3f} ± {s[c]['distance_error_std_m']:.3f}" for c in ctrls)
        a = " | ".join(f"{s[c]['angle_error_mean_deg']:.1f} ± {s[c]['angle_error_std_deg']:.1f}" for c in ctrls)
        lost = ", ".join(f"{LABEL[c]} {s[c]['lost_leader_episodes']}/{s[c]['episodes']}" for c in ctrls)
        rows.append(f"| {v:.1f} | {d} | {a} | {lost} |")
    return "\n".join(rows) + "\n"


def v_shape_table(results: Path) -> str:
    rows = ["| controller | mean dist [m] | mean angle [deg] | final dist per follower [m] | formed (< 0.1 m) | settled (< 0.05 m, < 2°) |",
            "|---|---|---|---|---|---|"]
    for c in registry.v_shape_controllers():
        s = load_json(results / "v_shape" / c / "summary.json")
        if s is None:
            continue
        fin = ", ".join(f"{f} {v['distance_error_final_m']:.2f}" for f, v in s["per_follower"].items())
        when = lambda t: "never" if t is None else f"{t:.1f} s"  # noqa: E731
        rows.append(f"| {LABEL[c]} | {s['distance_error_mean_m']:.3f} | {s['angle_error_mean_deg']:.1f} | {fin} | "
                    f"{when(s['time_to_form_s'])} | {when(s['time_to_settle_s'])} |")
    return "\n".join(rows) + "\n"


def training_table(checkpoints: Path) -> str:
    rows = ["| algorithm | seed | env steps | wall time [min] | best eval dist [m] | best eval angle [deg] | final eval dist [m] | final eval angle [deg] |",
            "|---|---|---|---|---|---|---|---|"]
    for algo in registry.trainable():
        for d in sorted((checkpoints / algo).glob("seed*")):
            m = load_json(d / "policy.json")
            if not m:
                continue
            b, f = m.get("best", {}), m.get("final", {})
            fmt = lambda x, k, p: f"{x[k]:.{p}f}" if k in x else "-"  # noqa: E731
            rows.append(f"| {LABEL.get(algo, algo)} | {m.get('seed')} | {m.get('env_steps')} | {m.get('wall_time_s', 0) / 60:.1f} | "
                        f"{fmt(b, 'eval_distance_error_m', 3)} | {fmt(b, 'eval_angle_error_deg', 1)} | "
                        f"{fmt(f, 'eval_distance_error_m', 3)} | {fmt(f, 'eval_angle_error_deg', 1)} |")
    return "\n".join(rows) + "\n"


def ablation_table(results: Path, checkpoints: Path | None = None) -> str:
    from repro.experiments.ablations import variants
    root = (checkpoints or REPO_ROOT / "checkpoints").parent
    rows = ["| variant | what | seed | env steps | max speed [m/s] | dist [m] | angle [deg] | lost leader | first 2 s → last 2 s |",
            "|---|---|---|---|---|---|---|---|---|"]
    for v in variants():
        s = load_json(results / "ablations" / v.name / "summary.json")
        if not s:
            continue
        m = load_json(root / v.checkpoint / "policy.json") if v.checkpoint else None
        seed, steps = (m.get("seed", "-"), m.get("env_steps", "-")) if m else ("-", "-")
        rows.append(f"| {v.name} | {v.what} | {seed} | {steps} | {v.max_speed} | {s['distance_error_mean_m']:.3f} ± {s['distance_error_std_m']:.3f} | "
                    f"{s['angle_error_mean_deg']:.1f} ± {s['angle_error_std_deg']:.1f} | {s['lost_leader_episodes']}/{s['episodes']} | "
                    f"{_phases(s)} |")
    return "\n".join(rows) + "\n"


def _phases(s: dict) -> str:
    if "distance_error_first_2s_m" not in s:
        return "-"
    return (f"{s['distance_error_first_2s_m']:.2f} m / {s['angle_error_first_2s_deg']:.0f}° → "
            f"{s['distance_error_last_2s_m']:.2f} m / {s['angle_error_last_2s_deg']:.0f}°")


def cost_table(results: Path) -> str:
    b = load_json(results / "bench.json")
    if not b:
        return "_no cost measurement yet: `repro bench`_\n"
    rows = ["| controller | per-frame p50 [µs] | p99 [µs] | process peak RSS [MB] | process CPU [% of one core] |", "|---|---|---|---|---|"]
    for c, r in b["controllers"].items():
        name = f"{LABEL[ONNX]} exported to ONNX (onnxruntime)" if c == "onnx_" + ONNX else LABEL.get(c, c)
        rows.append(f"| {name} | {r['latency_p50_us']:.0f} | {r['latency_p99_us']:.0f} | {r['peak_rss_mb']:.0f} | {r['cpu_percent']:.0f} |")
    p = PAPER["cost"]
    rows.append(f"| paper (ROS, i9-14900K, RTX 4090) | {p['per_frame_ms'] * 1000:.0f} | - | ~{p['memory_gb'] * 1000:.0f} | "
                f"{p['cpu_percent']} |")
    r = b.get("recording_60s_v_shape")
    if r:
        rows.append(f"\nRecording cost, 60 s five-robot V shape ({r['steps']} steps): rollout {r['rollout_s']:.1f} s, "
                    f"recording {r['recording_s']:.2f} s ({r['overhead_percent']:.1f} % of the rollout), file {r['file_mb']:.1f} MB.")
    return "\n".join(rows) + "\n"


def benchmark_table(results: Path) -> str:
    b = load_json(results / "benchmarks" / "benchmarks.json")
    if not b:
        return "_no benchmark run yet: `./reproduce.sh bench`_\n"
    rows = ["| benchmark | mean | median | ops/s |", "|---|---|---|---|"]
    for x in b["benchmarks"]:
        st = x["stats"]
        rows.append(f"| {x['name']} | {st['mean'] * 1e3:.3f} ms | {st['median'] * 1e3:.3f} ms | {st['ops']:.0f} |")
    return "\n".join(rows) + "\n"


def robustness_section(results: Path) -> str:
    md = results / "robustness" / "robustness.md"
    return md.read_text() if md.is_file() else "_no robustness sweep yet: `./reproduce.sh robustness`_\n"


def formations_table(results: Path, only: tuple[str, ...] | None = None) -> str:
    """One row per formation and controller: errors, string-stability ratios and gains, lost followers."""
    base = results / "formations"
    rows = ["| formation | robots | topology | controller | episodes | mean dist [m] | first follower mean [m] | deepest mean [m] | "
            "last/first mean | last/first peak | max l2 gain | max l∞ gain | lost followers |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for d in sorted(p for p in base.glob("*") if p.is_dir() and p.name != "cost" and (only is None or p.name in only)):
        for c in [c for c in registry.REGISTRY if (d / c / "summary.json").is_file()]:
            s = load_json(d / c / "summary.json")
            ss = s["string_stability"]
            ev = ss["error_vs_depth"]
            lost = s.get("lost_followers", [])
            rows.append(f"| {d.name} | {s['robots']} | {s.get('topology', 'predecessor')} | {LABEL[c]} | {s['episodes']} | "
                        f"{s['distance_error_mean_m']:.3f} | {ev[0]['distance_error_mean_m']:.3f} | {ev[-1]['distance_error_mean_m']:.3f} | "
                        f"{ss['last_over_first_mean']:.2f} | {ss['last_over_first_peak']:.2f} | {ss['l2_gain_max']:.2f} | "
                        f"{ss['linf_gain_max']:.2f} | {' / '.join(str(len(x)) for x in lost)} |")
    if len(rows) == 2:
        return "_no formation runs yet: `./reproduce.sh formations`_\n"
    return "\n".join(rows) + "\n"


def formation_cost_table(results: Path) -> str:
    md = results / "formations" / "cost" / "cost.md"
    return md.read_text() if md.is_file() else "_no cost sweep yet: `repro eval formation-cost`_\n"


def observer_vs_tuned(results: Path) -> str:
    """pid_observer (Fig. 8 runs) against the hand-tuned PID (the ablation runs at 0.4/0.8/1.0/1.5 m/s)."""
    from repro.experiments.ablations import variant_with
    parts = []
    for v in (0.4, 0.8, 1.0, 1.5):
        o = load_json(results / "random_motion" / registry.OBSERVER_PID / f"v{v:.1f}" / "summary.json")
        t = load_json(results / "ablations" / variant_with(controller=registry.TUNED_PID, max_speed=v) / "summary.json")
        if o and t:
            parts.append(f"{v} m/s: {o['distance_error_mean_m']:.3f} m / {o['angle_error_mean_deg']:.1f}° against "
                         f"{t['distance_error_mean_m']:.3f} m / {t['angle_error_mean_deg']:.1f}°")
    return "; ".join(parts) if parts else "(run ./reproduce.sh fig8 and ./reproduce.sh ablations)"


def seed_values(results: Path, controller: str) -> dict[str, str]:
    """The quality bar of issue #11 for one trained controller: seed 0 (its Fig. 8 run) and seeds 1, 2
    (the ablation runs ``<controller>_seed1``, ``_seed2``) at 1.0 m/s, and seed 0 against the paper-gain PID
    and SAC-MLP at every Fig. 8 speed. Keys ``SEEDS``, ``BAR``, ``MEDIAN``, ``BEST``, ``WORST``."""
    import statistics
    out = {}
    base = results / "random_motion"
    seeds = [load_json(base / controller / "v1.0" / "summary.json")] + [
        load_json(results / "ablations" / f"{controller}_seed{k}" / "summary.json") for k in (1, 2)]
    if all(seeds):
        d = [x["distance_error_mean_m"] for x in seeds]
        lost = [x["lost_leader_episodes"] for x in seeds]
        med = statistics.median(d)
        out["SEEDS"] = (", ".join(f"{x:.3f}" for x in d) + f" m (seeds 0, 1, 2; median {med:.3f} m; "
                                  f"lost leader in {', '.join(map(str, lost))} of 10 episodes)")
        out["MEDIAN"] = f"{med:.3f} m"
        best, worst = min(range(3), key=d.__getitem__), max(range(3), key=d.__getitem__)
        out["BEST"], out["WORST"] = f"seed {best}, {d[best]:.3f} m", f"seed {worst}, {d[worst]:.3f} m"
        speeds = sorted(float(p.name[1:]) for p in (base / controller).glob("v*"))
        below = [v for v in speeds if all(
            load_json(base / controller / f"v{v:.1f}" / "summary.json")["distance_error_mean_m"]
            < load_json(base / c / f"v{v:.1f}" / "summary.json")["distance_error_mean_m"] for c in registry.paper_baselines())]
        ok = med <= 0.15 and sum(lost) == 0 and len(below) == len(speeds)
        out["BAR"] = (f"median {med:.3f} m {'<=' if med <= 0.15 else '>'} 0.15 m, {sum(lost)} lost-leader episodes, "
                                f"seed 0 below the paper-gain PID and SAC-MLP at {len(below)} of {len(speeds)} speeds "
                                f"(0.4-1.5 m/s): the quality bar is {'**met**' if ok else '**not met**'}")
    else:
        for k in ("SEEDS", "BAR", "MEDIAN", "BEST", "WORST"):
            out[f"{k}"] = "(run ./reproduce.sh fig8 and ./reproduce.sh ablations)"
    return out


def ff_critic_50k_values(results: Path) -> dict[str, str]:
    """The feed-forward privileged critic at the old default budget (one pair, 1 update per step, 50k), 3 seeds."""
    import statistics
    s50 = [load_json(results / "ablations" / n / "summary.json") for n in ("rsac_asym_50k", "rsac_asym_50k_seed1", "rsac_asym_50k_seed2")]
    if not all(s50):
        return {"FF_CRITIC_50K_SEEDS": "(run ./reproduce.sh ablations)"}
    d = [x["distance_error_mean_m"] for x in s50]
    return {"FF_CRITIC_50K_SEEDS": ", ".join(f"{x:.3f}" for x in d) + f" m (median {statistics.median(d):.3f} m)"}


def onnx_line(results: Path) -> str:
    b = load_json(results / "bench.json")
    c = (b or {}).get("controllers", {})
    if "onnx_" + ONNX not in c or ONNX not in c:
        return "_no ONNX measurement yet: `repro bench`_"
    o, t = c["onnx_" + ONNX], c[ONNX]
    line = (f"in the rollout loop (`repro bench`: each call right after a physics step) per-frame p50 "
            f"{o['latency_p50_us']:.0f} µs on ONNX Runtime against {t['latency_p50_us']:.0f} µs on torch, "
            f"{o['latency_p50_us'] / t['latency_p50_us']:.2f}x; process peak RSS {o['peak_rss_mb']:.0f} MB against "
            f"{t['peak_rss_mb']:.0f} MB (one thread; torch is never imported on the ONNX path)")
    m = {}
    bj = load_json(results / "benchmarks" / "benchmarks.json")
    for x in (bj or {}).get("benchmarks", []):
        m[x["name"]] = x["stats"]["median"] * 1e6
    on, to = m.get(f"test_controller_step[onnx_{ONNX}]"), m.get(f"test_controller_step[{ONNX}]")
    if on and to:
        line += (f"; called back to back (pytest-benchmark `test_controller_step`) {on:.0f} µs against {to:.0f} µs, "
                 f"{on / to:.2f}x")
    return line


def _bench_means_ms(results: Path) -> dict[str, float]:
    b = load_json(results / "benchmarks" / "benchmarks.json") or {"benchmarks": []}
    return {x["name"]: x["stats"]["mean"] * 1e3 for x in b["benchmarks"]}


def run_cost_minutes(results: Path, algo: str, controller: str, steps: int = 50_000) -> float | None:
    """Estimated wall time of a training run alone on one core: steps x (env step + act + gradient step)."""
    m = _bench_means_ms(results)
    keys = ("test_env_step", f"test_controller_step[{controller}]", f"test_gradient_step[{algo}]")
    return steps * sum(m[k] for k in keys) / 60e3 if all(k in m for k in keys) else None


def training_cost_lines(results: Path) -> str:
    """The earlier one-pair, one-update-per-env-step form (rsac_two_lstm's budget), from the benchmarks."""
    rows = []
    for algo, ctrl, label in ((registry.PAPER_FORM, ONNX, f"{LABEL[registry.PAPER_FORM]}"),
                              (f"{ONNX}_whole_episodes", ONNX, "the same on whole episodes")):
        t = run_cost_minutes(results, algo, ctrl)
        if t is not None:
            rows.append(f"{label} ≈ {t:.0f} min")
    return ("Estimated 50k-step run with one pair and one gradient step per env step, alone on one core "
            "(50k × (env step + controller step + gradient step), from the benchmarks above): " + ", ".join(rows) + ".\n") if rows else ""


def eval_range(checkpoints: Path, runs: list[str], from_steps: int = 30_000) -> str:
    """Min-max of the training-time evaluation distance over ``runs`` (checkpoint folders) from ``from_steps`` on."""
    vals = []
    for r in runs:
        log = checkpoints / r / "log.jsonl"
        if log.is_file():
            vals += [row["eval_distance_error_m"] for row in map(json.loads, log.read_text().splitlines())
                     if "eval_distance_error_m" in row and row["env_steps"] >= from_steps]
    return f"{min(vals):.2f} and {max(vals):.2f} m" if vals else "(no training logs)"


def throughput_sentence(results: Path) -> str:
    """'1M env steps of RSAC training take N min here', from the end-to-end timing (repro bench --train-steps)."""
    t = load_json(results / "throughput.json")
    if not t:
        return "_no end-to-end training timing yet: `repro bench --train-steps 20000`_"
    return (f"1M env steps of RSAC training (`repro train rsac`, the shipped config) take about **{t['min_per_1m_steps']:.0f} min** "
            f"here: `repro train rsac --steps {t['steps']}` ran {t['wall_s']:.0f} s end to end (start-up, warm-up, learning and its "
            f"evaluation; load average {t['load_average_before']:.2f} before it, {t['cpus']} CPUs{_on(t.get('cpu'))}; `repro bench --train-steps {t['steps']}`).")


def _on(cpu: str | None) -> str:
    return f" ({cpu})" if cpu else ""


def _bench_cpu(results: Path) -> str | None:
    b = load_json(results / "benchmarks" / "benchmarks.json") or {}
    return (b.get("machine_info", {}).get("cpu") or {}).get("brand_raw")


def throughput_lines(results: Path) -> str:
    """The end-to-end figure, then its parts from the collector and gradient-step benchmarks."""
    m = _bench_means_ms(results)
    coll8, coll1 = m.get("test_collector_transitions[8]"), m.get("test_collector_transitions[1]")
    grad = m.get("test_gradient_samples[32]")
    parts = throughput_sentence(results)
    if not (coll8 and coll1 and grad):
        return parts + " _no throughput benchmark yet: `./reproduce.sh bench`_"
    per_tr8, per_tr1 = coll8 / 8, coll1  # ms per collected transition
    est = 1e6 * (per_tr8 + 0.2 * grad) / 60e3
    cpu = _bench_cpu(results)
    return (parts + f" Its parts (pytest-benchmark, one thread{', ' + cpu if cpu else ''}): collection {1e3 / per_tr1:.0f} transitions/s with one pair, "
            f"{1e3 / per_tr8:.0f} transitions/s with 8 pairs in one scene (one batched actor call); one gradient step of the "
            f"shipped RSAC (32 windows of 16 + 32 steps, feed-forward critic): {grad:.1f} ms ({32 * 32 / grad * 1e3:.0f} loss "
            f"samples/s); at 0.2 gradient steps per env step these parts alone add up to about {est:.0f} min per 1M env steps "
            f"on one thread (no replay sampling, evaluations or start-up; the end-to-end run uses 2 gradient threads).")


def checks_table(results: Path) -> str:
    """Learner checks (repro check): final deterministic return per task, algorithm and seed."""
    base = results / "checks"
    rows = ["| task | learner (what the actor / critic read) | gamma | seeds | final eval return per seed | passes (>= -300 within 50k) |",
            "|---|---|---|---|---|---|"]
    def reads(c: dict) -> str:  # what the actor / the critic read, from the run's own config
        pa = " + prev. action" if c.get("prev_action") else ""
        cpa = " + prev. action" if c.get("prev_action") or c.get("critic_prev_action") else ""
        full = " + full state" if c.get("privileged_critic") else ""
        actor = "LSTM" if c["algo"] == "rsac" else "MLP"
        critic = "LSTM" if c["algo"] == "rsac" and c.get("critic_memory", True) else "MLP"
        return f"{actor} on obs{pa} / {critic} on obs{cpa}{full}"
    for task_dir in sorted(p for p in base.glob("*") if p.is_dir()):
        for algo_dir in sorted(p for p in task_dir.glob("*") if p.is_dir()):
            groups: dict[tuple, list[dict]] = {}
            for d in sorted(algo_dir.glob("seed*")):
                sm = load_json(d / "summary.json")
                if sm:
                    groups.setdefault((reads(sm["config"]), sm["config"]["gamma"]), []).append(sm)
            for (what, gamma), sms in sorted(groups.items()):
                finals = [x["final_eval_return"] for x in sms]
                ok = sum(f >= -300 and x["env_steps"] <= 50_000 for f, x in zip(finals, sms))
                rows.append(f"| {task_dir.name} | {algo_dir.name.split('__')[0]}: {what} | {gamma} | "
                            f"{', '.join(str(x['seed']) for x in sms)} | {', '.join(f'{f:.0f}' for f in finals)} | {ok}/{len(sms)} |")
    return "\n".join(rows) + "\n" if len(rows) > 2 else "_no learner checks yet: `./reproduce.sh checks`_\n"


def report_sections(results: Path, checkpoints: Path) -> dict[str, str]:
    """The tables of ``results/report.md`` (``repro/report/templates/report.md.j2``)."""
    return {"random_motion": random_motion_table(results), "v_shape": v_shape_table(results),
            "training": training_table(checkpoints), "ablations": ablation_table(results, checkpoints),
            "checks": checks_table(results), "throughput": throughput_lines(results), "cost": cost_table(results),
            "benchmarks": benchmark_table(results)}


# ------------------------------------------------------------------ RESULTS.md from its template
def _fmt_speed_row(results: Path, v: float, key: str, unit_fmt: str) -> str:
    parts = []
    for c in registry.sweep_controllers():
        s = load_json(results / "random_motion" / c / f"v{v:.1f}" / "summary.json")
        if s:
            parts.append(f"{LABEL[c]} {s[key]:{unit_fmt}}")
    return f"{v:.1f} m/s: " + ", ".join(parts)


def verdict_values(results: Path, checkpoints: Path) -> dict[str, str]:
    # what a missing file leaves in its place: the command that makes it
    vals: dict = {"FIG6_VERDICT": "(run repro figure fig6)", "COST_VERDICT": "(run repro bench)",
                  "SB3_CHECK": "(train checkpoints/ablations/sac_50k and sb3_sac: ./reproduce.sh --retrain)"}
    from repro.experiments.ablations import variant_with
    vals["ablation_1_0"] = {}  # each controller's ablation run at 1.0 m/s (the hand-tuned PID's is the reference)
    for c in registry.REGISTRY:
        try:
            s = load_json(results / "ablations" / variant_with(controller=c, max_speed=1.0) / "summary.json")
        except (KeyError, ValueError, StopIteration):
            s = None
        vals["ablation_1_0"][c] = f"{s['distance_error_mean_m']:.3f}" if s else "(run ./reproduce.sh ablations)"
    s = load_json(results / "ablations" / "rsac_paper_slices" / "summary.json")
    vals["PAPER_SLICES"] = (f"{s['distance_error_mean_m']:.3f} m / {s['angle_error_mean_deg']:.1f}° at 1.0 m/s "
                            f"(lost leader in {s['lost_leader_episodes']}/{s['episodes']})") if s else "(run ./reproduce.sh ablations)"
    vals["d10"] = {}  # each Fig. 8 controller's mean distance error at 1.0 m/s
    for c in registry.sweep_controllers():
        s = load_json(results / "random_motion" / c / "v1.0" / "summary.json")
        vals["d10"][c] = f"{s['distance_error_mean_m']:.3f}" if s else "(run ./reproduce.sh fig8)"
    rows = []
    csv = results / "fig6_table.csv"
    if csv.is_file():
        import csv as csvlib
        table = list(csvlib.DictReader(csv.read_text().splitlines()))
        final_col = next((k for k in (table[0] if table else {}) if k.startswith("final")), None)
        finals = {r["algorithm"]: float(r[final_col]) for r in table if final_col and r.get(final_col)}
        best = max(finals, key=finals.get) if finals else None
        rows = [f"{LABEL.get(a, a)} {v:.1f}" for a, v in finals.items()]
        vals["FIG6_VERDICT"] = "final return (last 20 episodes, mean over seeds): " + ", ".join(rows) + f"; highest: {LABEL.get(best, best)}"
    v7 = []
    for c in registry.v_shape_controllers():
        s = load_json(results / "v_shape" / c / "summary.json")
        if s:
            f = "never" if s["time_to_form_s"] is None else f"{s['time_to_form_s']:.1f} s"
            v7.append(f"{LABEL[c]}: formed {f}, mean {s['distance_error_mean_m']:.2f} m / {s['angle_error_mean_deg']:.0f}°")
    vals["FIG7_VERDICT"] = "; ".join(v7)
    vals["FIG8_VERDICT"] = "; ".join(_fmt_speed_row(results, v, "distance_error_mean_m", ".2f") for v in (0.4, 0.8, 1.0, 1.5)) + " (mean distance error, m)"
    vals["FIG9_VERDICT"] = "; ".join(_fmt_speed_row(results, v, "angle_error_mean_deg", ".1f") for v in (0.4, 0.8, 1.0, 1.5)) + " (mean angle error, deg)"
    b = load_json(results / "bench.json")
    if b:
        r = b["controllers"]
        shown = [c for c in registry.BENCH_CONTROLLERS if c in r and c in LABEL and c != registry.OBSERVER_PID]
        vals["COST_VERDICT"] = ("controller p50 " + ", ".join(f"{LABEL[c]} {r[c]['latency_p50_us']:.0f} µs" for c in shown)
                                + f"; process peak RSS ≈ {r[ONNX]['peak_rss_mb']:.0f} MB")
    # SB3's SAC kept the 50k, batch-64, one-pair budget: it checks our SAC update in that same form
    ours_dir, sb3_name = registry.SB3_CHECK
    ours, sb3 = (load_json(checkpoints.parent / ours_dir / "policy.json"), load_json(checkpoints / sb3_name / "seed0" / "policy.json"))
    if ours and sb3:
        vals["SB3_CHECK"] = (f"final evaluation of our SAC-MLP {ours['final']['eval_distance_error_m']:.3f} m / {ours['final']['eval_angle_error_deg']:.1f}°, "
                             f"SB3 SAC {sb3['final']['eval_distance_error_m']:.3f} m / {sb3['final']['eval_angle_error_deg']:.1f}° "
                             f"(return {ours['final']['eval_return']:.1f} vs {sb3['final']['eval_return']:.1f}).")
    fig6 = results / "fig6_table.md"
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
    ratio = (m.get(f"test_gradient_step[{ONNX}_whole_episodes]", 0)
             / m.get(f"test_gradient_step[{registry.PAPER_FORM}]", float("inf")))
    vals["WHOLE_EPISODE_COST_RATIO"] = f"{ratio:.1f}" if ratio else "(run ./reproduce.sh bench)"
    vals["grad_ms"] = {c: f"{m[f'test_gradient_step[{c}]']:.1f}" if f"test_gradient_step[{c}]" in m else "(run ./reproduce.sh bench)"
                       for c in registry.REGISTRY}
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
        d = [x["distance_error_mean_m"] for x in (load_json(p) for p in (results / "random_motion" / c).glob("v*/summary.json")) if x]
        vals["speed_range"][c] = f"{min(d):.2f}-{max(d):.2f}" if d else "(run ./reproduce.sh fig8)"
    for c in registry.v_shape_controllers():
        v = load_json(results / "v_shape" / c / "summary.json")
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
    vals["ADAPTIVE_NEXT_VERDICT"] = diagnosis.budget_verdict(results, {k: v for k, v in diagnosis.NEXT_RUNS.items()
                                                                          if k != "adaptive_noslot"})
    vals["EVAL_RANGE_100K"] = eval_range(checkpoints.parent, long_runs(checkpoints.parent, min_steps=100_000))
    return vals


def _variant_phrase(results: Path, name: str) -> str:
    s = load_json(results / "ablations" / name / "summary.json")
    if not s:
        return f"(no result for {name}: run ./reproduce.sh ablations)"
    return (f"{s['distance_error_mean_m']:.3f} m / {s['angle_error_mean_deg']:.1f}° at {s['max_speed']} m/s "
            f"(lost leader in {s['lost_leader_episodes']}/{s['episodes']})")


# ------------------------------------------------------------------ issue 17: fair references, adaptation, smoothness
ADAPTIVE = registry.adaptive_controllers()
HARSH = (("delay_s", 0.3), ("delay_s", 0.5), ("packet_loss", 0.3), ("packet_loss", 0.5), ("noise_m", 0.03), ("noise_m", 0.05))
BEYOND = (("delay_s", 0.7), ("packet_loss", 0.7))
PLANT = (("mass_scale", 0.7), ("mass_scale", 1.3), ("accel_limit_scale", 0.7), ("accel_limit_scale", 1.3))
PAPER_POINT = ("delay_s", 0.1)  # 1.0 m/s, 0.1 s, 5 mm: the paper's condition


def _robustness(results: Path) -> dict | None:
    return load_json(results / "robustness" / "robustness.json")


def _median(rob: dict) -> dict:
    return {(r["controller"], r["axis"], json.dumps(r["value"])): r for r in rob.get("median_rows", [])}


def _row(med: dict, c: str, axis: str, value) -> dict | None:
    return med.get((c, axis, json.dumps(float(value))))


def _best_classical(med: dict, axis: str, value) -> tuple[str, dict] | None:
    rows = [(c, _row(med, c, axis, value)) for c in registry.classical_references()]
    rows = [(c, r) for c, r in rows if r]
    return min(rows, key=lambda cr: cr[1]["distance_m"]) if rows else None


def _versus_best(med: dict, c: str, points) -> tuple[list, list]:
    """(below, not below): the points where ``c``'s median is below the best classical controller's, and the
    rest; each entry (axis, value, c's row, (best name, best row))."""
    below, above = [], []
    for a, v in points:
        r, best = _row(med, c, a, v), _best_classical(med, a, v)
        if r and best:
            (below if r["distance_m"] < best[1]["distance_m"] else above).append((a, v, r, best))
    return below, above


def _cell(r: dict | None) -> str:
    if not r:
        return "-"
    spread = (f" [{r['distance_seed_min_m']:.3f}-{r['distance_seed_max_m']:.3f}]"
              if len(r.get("weights_seeds") or []) > 1 else "")
    return f"{r['distance_m']:.3f}{spread} / {r['lost']:g}"


def fair_comparison_table(results: Path) -> str:
    """Every controller built from the nominal config, at the harsh, beyond-range and plant points."""
    rob = _robustness(results)
    if not rob or not rob.get("median_rows"):
        return "_no robustness sweep with medians yet: `./reproduce.sh robustness`_\n"
    med = _median(rob)
    shown = [c for c in rob["controllers"] if c not in registry.classical_references()]
    rows = ["| condition | best classical (nominal config) | " + " | ".join(LABEL.get(c, c) for c in shown) + " |",
            "|---|---|" + "---|" * len(shown)]
    for axis, value in (PAPER_POINT, *HARSH, *BEYOND, *PLANT):
        best = _best_classical(med, axis, value)
        b = f"{LABEL[best[0]]}: {_cell(best[1])}" if best else "-"
        rows.append(f"| {axis} = {value:g} | {b} | " + " | ".join(_cell(_row(med, c, axis, value)) for c in shown) + " |")
    return "\n".join(rows) + "\n"


def adaptive_bar(results: Path) -> str:
    """Issue 17's bar for each adaptive RSAC, from the committed sweep (median over weight seeds)."""
    from repro.experiments.robustness import AXES, in_training_range
    rob = _robustness(results)
    if not rob or not rob.get("median_rows"):
        return "_no robustness sweep with medians yet_"
    med = _median(rob)
    obs_rate = (_row(med, registry.OBSERVER_PID, *PAPER_POINT) or {}).get("command_rate_mean")
    lines = []
    for c in ADAPTIVE:
        if not _row(med, c, *PAPER_POINT):
            continue
        seeds = len(_row(med, c, *PAPER_POINT)["weights_seeds"])
        lost = [f"{a}={v:g}" for a in AXES for v in AXES[a]
                if in_training_range(a, v) and (_row(med, c, a, v) or {}).get("lost", 0) > 0]
        harsh = [(a, v) for a, v in HARSH if in_training_range(a, v)]  # delay >= 0.3, loss >= 0.3, noise >= 0.03 inside
        losing = [f"{a}={v:g} ({r['distance_m']:.3f} vs {LABEL[b[0]]} {b[1]['distance_m']:.3f})"
                  for a, v, r, b in _versus_best(med, c, harsh)[1]]
        wins = [f"{a}={v:g} ({r['distance_m']:.3f} vs {b[1]['distance_m']:.3f})"
                for a, v, r, b in _versus_best(med, c, (*HARSH, *BEYOND, *PLANT))[0]]
        p = _row(med, c, *PAPER_POINT)
        rate = p.get("command_rate_mean")
        ok = seeds >= 3 and not lost and not losing and p["distance_m"] <= 0.10 and rate is not None and obs_rate is not None \
            and rate <= obs_rate
        lines.append(f"| {LABEL[c]} | {seeds} | {p['distance_m']:.3f} | {rate:.2f} ({obs_rate:.2f}) | {', '.join(lost) or 'none'} | "
                     f"{'; '.join(losing) or 'none'} | {'; '.join(wins) or 'none'} | {'**met**' if ok else '**not met**'} |")
    head = ["| form | weight seeds | paper point [m] (bar 0.10) | command rate (observer) | lost leaders inside the ranges at | "
            "not below the best classical at (harsh, in range) | below it at (harsh, beyond, plant) | issue 17's bar |",
            "|---|---|---|---|---|---|---|---|"]
    return "\n".join(head + lines) if lines else "_no adaptive controller in the sweep yet_"


def memory_verdict(results: Path) -> str:
    """Does memory adapt? The adaptive RSACs against the memory-less adaptive SAC-MLP, point by point."""
    rob = _robustness(results)
    mlp = next((c for c in ADAPTIVE if registry.get(c).algo == "sac"), None)
    if not rob or not rob.get("median_rows") or mlp is None:
        return "_no adaptive sweep yet_"
    med = _median(rob)
    pts = [PAPER_POINT, *HARSH, *BEYOND, *PLANT]
    out = []
    for c in ADAPTIVE:
        if c == mlp:
            continue
        pairs = [(_row(med, c, a, v), _row(med, mlp, a, v)) for a, v in pts]
        pairs = [(x, y) for x, y in pairs if x and y]
        if pairs:
            wins = sum(x["distance_m"] < y["distance_m"] for x, y in pairs)
            out.append(f"{LABEL[c]} is below {LABEL[mlp]} at {wins} of {len(pairs)} points")
    return "; ".join(out) + "." if out else "_no adaptive sweep yet_"


def smoothness_table(results: Path, speed: float = 1.0) -> str:
    """Command rate and CAPS smoothness of every Fig. 8 controller at one speed (its summary.json)."""
    rows = ["| controller | command rate (mean \\|dvx\\|+\\|dvy\\|+\\|dwz\\| per step) | \\|dvx\\| | \\|dvy\\| | \\|dwz\\| | "
            "CAPS smoothness Sm (lower is smoother) | mean distance [m] |", "|---|---|---|---|---|---|---|"]
    for c in registry.sweep_controllers():
        s = load_json(results / "random_motion" / c / f"v{speed:.1f}" / "summary.json")
        if s and "command_rate_mean" in s:
            rows.append(f"| {LABEL[c]} | {s['command_rate_mean']:.3f} | {s['command_rate_vx']:.3f} | {s['command_rate_vy']:.3f} | "
                        f"{s['command_rate_wz']:.3f} | {s['command_smoothness_caps']:.4f} | {s['distance_error_mean_m']:.3f} |")
    return "\n".join(rows) + "\n" if len(rows) > 2 else "_no Fig. 8 runs with command rates yet: `./reproduce.sh fig8`_\n"


BAR_S_PER_20K = 36  # issue 17: <= 30 min per 1M env steps


def profile_table(results: Path) -> str:
    p = load_json(results / "profile.json")
    if not p:
        return "_no profile yet: `repro bench --profile`_\n"
    tot = sum(p["groups_ms"].values())
    rows = ["| where (torch.profiler self-CPU time, one thread) | ms per gradient step | share |", "|---|---|---|"]
    rows += [f"| {k} | {v:.2f} | {100 * v / tot:.0f} % |" for k, v in sorted(p["groups_ms"].items(), key=lambda kv: -kv[1])]
    rows.append(f"| **total self-CPU** | {tot:.2f} | |")
    text = ("\n".join(rows) + f"\n\nProfiled wall time {p['wall_ms_per_update_profiled']:.1f} ms per step, load average "
            f"{p['load_average_before']:.2f} before it (`repro bench --profile`, {p['updates']} steps of "
            f"`{Path(p['config']).name}`{', ' + p['cpu'] if p.get('cpu') else ''}).\n")
    sc = p.get("scaling")
    if not sc:
        return text
    u, whole, halves = sc["update_ms"], sc["passes_whole_batch_one_thread_ms"], sc["passes_two_halves_two_threads_ms"]
    rows = ["| what the second core can buy (same machine, quiet) | ms | speed-up |", "|---|---|---|",
            f"| gradient step, 1 intra-op thread | {u['1']:.2f} | 1.00x |",
            f"| gradient step, 2 intra-op threads | {u['2']:.2f} | {u['1'] / u['2']:.2f}x |",
            f"| the update's actor + critic passes (fwd + bwd), whole batch on 1 thread | {whole:.2f} | 1.00x |",
            f"| the same passes, the batch's two halves at once on 2 threads (a data-parallel update's ceiling) | {halves:.2f} | {whole / halves:.2f}x |",
            f"| collection, per transition (8-pair scene, batched actor) | {sc['collect_ms_per_transition']:.3f} | |"]
    blocks = sc.get("update_ms_blocks", {})
    spread = (f"Each figure is the fastest of {len(blocks['1'])} interleaved blocks; the one-thread blocks ran "
              f"{min(blocks['1']):.1f}-{max(blocks['1']):.1f} ms, the two-thread ones {min(blocks['2']):.1f}-{max(blocks['2']):.1f} ms "
              "(a shared host: the same code, quiet, varies this much from minute to minute).") if blocks else ""
    return (text + "\n" + "\n".join(rows) + f"\n\n{spread} For `repro train rsac --steps {sc['train_steps']}` ({sc['updates']:.0f} gradient "
            f"steps): {sc['cpu_s']:.0f} CPU-seconds of gradient steps (1 thread) and collection, so at least "
            f"**{sc['floor_two_cores_s']:.0f} s on two cores even if both were kept perfectly busy** (`repro bench --profile`, "
            f"`two_core_scaling`; load average {sc['load_average_before']:.2f} before it). "
            + (f"That is above the target's {BAR_S_PER_20K} s for 20k env steps, so no schedule of the same update meets it here."
               if sc["floor_two_cores_s"] * 20_000 / sc["train_steps"] > BAR_S_PER_20K else
               f"That is below the target's {BAR_S_PER_20K} s for 20k env steps: only a schedule that kept both cores "
               "busy almost all the time would meet it.") + "\n" + _compiled_sentence(p.get("compiled"), sc))


def _compiled_sentence(cu: dict | None, sc: dict) -> str:
    """``torch.compile`` against eager (``repro.experiments.cost.compiled_update``), and the floor it would give."""
    if not cu:
        return ""
    gain = 1.0 - cu["compiled_ms"] / cu["eager_ms"]
    text = (f"\n**torch.compile** (inductor; the actor's forward and the critics' Q heads, the LSTM kernel unchanged): "
            f"{cu['compiled_ms']:.2f} ms per gradient step against {cu['eager_ms']:.2f} ms eager, one thread (fastest of "
            f"{len(cu['blocks_ms']['eager'])} interleaved blocks of {cu['updates']} steps; the first compiled step took "
            f"{cu['compile_s']:.0f} s, compiling or reading inductor's on-disk cache; load average "
            f"{cu['load_average_before']:.2f} before it; torch {cu['torch']}). ")
    if gain < 0.05:
        return text + ("It does not pay here, so the shipped training runs eager. (Dynamo does not trace `nn.LSTM`, so "
                       "the LSTM's forward and backward, the largest rows of the profile above, keep their eager kernels "
                       "whatever inductor fuses around them.)\n")
    floor = (sc["updates"] * cu["compiled_ms"] + sc["train_steps"] * sc["collect_ms_per_transition"]) / 2e3
    return text + (f"It saves {100 * gain:.0f} %; with it the two-core floor for {sc['train_steps']} env steps would be "
                   f"{floor:.0f} s (target {BAR_S_PER_20K} s).\n")


def adaptive_curve(checkpoints: Path) -> str:
    """First and last training evaluation (return, distance) of each adaptive controller's seeds, and where the best fell."""
    rows = []
    for c in ADAPTIVE:
        for d in sorted((checkpoints / c).glob("seed*")):
            evals = [json.loads(x) for x in (d / "log.jsonl").read_text().splitlines() if '"eval_return"' in x] \
                if (d / "log.jsonl").is_file() else []
            if len(evals) >= 2:
                best = max(evals, key=lambda r: r["eval_return"])
                rows.append((c, d.name, evals[0], evals[-1], best))
    if not rows:
        return "no adaptive training logs"
    late = sum(1 for *_, b in rows if b["env_steps"] >= 240_000)
    out = [f"{late} of {len(rows)} runs had their best evaluation in the last 60k of 300k env steps:", "",
           "| run | first eval return | last eval return | best at |", "|---|---|---|---|"]
    out += [f"| {c} {s} | {a['eval_return']:.0f} at {a['env_steps'] // 1000}k | {z['eval_return']:.0f} at {z['env_steps'] // 1000}k | "
            f"{b['env_steps'] // 1000}k |" for c, s, a, z, b in rows]
    return "\n".join(out)


def adaptive_summary(results: Path) -> str:
    """One sentence: the adaptive form with the lowest median error over the harsh in-range points, its
    range there, where it beats the best classical controller and where not, and the bar."""
    from repro.experiments.robustness import in_training_range
    rob = _robustness(results)
    if not rob or not rob.get("median_rows"):
        return "(run ./reproduce.sh robustness)"
    med = _median(rob)
    harsh = [(a, v) for a, v in HARSH if in_training_range(a, v)]
    scored = []
    for c in ADAPTIVE:
        rows = [_row(med, c, a, v) for a, v in harsh]
        if all(rows):
            scored.append((sum(r["distance_m"] for r in rows) / len(rows), c, rows))
    if not scored:
        return "(run ./reproduce.sh robustness)"
    _, c, rows = min(scored)
    short = lambda a, v: f"{a.replace('_s', '').replace('_m', '')} {v:g}"  # noqa: E731
    wins, losses = ([short(a, v) for a, v, _, _ in side] for side in _versus_best(med, c, (*HARSH, *BEYOND)))
    p = _row(med, c, *PAPER_POINT)
    d = [r["distance_m"] for r in rows]
    return (f"the best adaptive form, {LABEL[c]} (median of {len(p['weights_seeds'])} seeds), holds {min(d):.2f}-{max(d):.2f} m "
            f"at every harsh point inside its training ranges and {p['distance_m']:.3f} m at the paper's point; it is below "
            f"the best classical controller (built from the nominal figures) at {', '.join(wins) or 'no point'} and above "
            f"it at {', '.join(losses) or 'no point'}; issue 17's bar is "
            f"{'met' if '**met**' in adaptive_bar(results) else 'not met'}")
