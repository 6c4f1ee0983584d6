"""The paper's figures and their companions as tables: Fig. 7-9 runs, training runs, the measured variants, the
learner checks, formations (each read from the files its command wrote)."""

from __future__ import annotations

import json
from pathlib import Path

from repro import registry
from repro import results as R
from repro.report.common import LABEL, RECURRENT_ALGO, _phases, load_json


def random_motion_table(results: Path, speeds=None) -> str:
    base = results / R.RANDOM_MOTION
    ctrls = [c for c in registry.sweep_controllers() if (base / c).is_dir()]
    if not ctrls:
        return "_no random-motion runs yet: `./reproduce.sh fig8`_\n"
    all_speeds = sorted({float(d.name[1:]) for c in ctrls for d in (base / c).iterdir() if d.is_dir()})
    rows = [
        "| max speed [m/s] | "
        + " | ".join(f"{LABEL[c]} dist [m]" for c in ctrls)
        + " | "
        + " | ".join(f"{LABEL[c]} angle [deg]" for c in ctrls)
        + " | lost leader (of episodes) |",
        "|" + "---|" * (2 * len(ctrls) + 2),
    ]
    for v in speeds or all_speeds:
        s = {c: load_json(base / c / f"v{v:.1f}" / R.SUMMARY) for c in ctrls}
        if any(x is None for x in s.values()):
            continue
        d = " | ".join(f"{s[c]['distance_error_mean_m']:.3f} ± {s[c]['distance_error_std_m']:.3f}" for c in ctrls)
        a = " | ".join(f"{s[c]['angle_error_mean_deg']:.1f} ± {s[c]['angle_error_std_deg']:.1f}" for c in ctrls)
        lost = ", ".join(f"{LABEL[c]} {s[c]['lost_leader_episodes']}/{s[c]['episodes']}" for c in ctrls)
        rows.append(f"| {v:.1f} | {d} | {a} | {lost} |")
    return "\n".join(rows) + "\n"


def v_shape_table(results: Path) -> str:
    rows = [
        "| controller | mean dist [m] | mean angle [deg] | final dist per follower [m] | formed (< 0.1 m) | "
        "settled (< 0.05 m, < 2°) |",
        "|---|---|---|---|---|---|",
    ]
    for c in registry.v_shape_controllers():
        s = load_json(results / R.V_SHAPE / c / R.SUMMARY)
        if s is None:
            continue
        fin = ", ".join(f"{f} {v['distance_error_final_m']:.2f}" for f, v in s["per_follower"].items())
        when = lambda t: "never" if t is None else f"{t:.1f} s"
        rows.append(
            f"| {LABEL[c]} | {s['distance_error_mean_m']:.3f} | {s['angle_error_mean_deg']:.1f} | {fin} | "
            f"{when(s['time_to_form_s'])} | {when(s['time_to_settle_s'])} |"
        )
    return "\n".join(rows) + "\n"


def training_table(checkpoints: Path) -> str:
    rows = [
        "| algorithm | seed | env steps | wall time [min] | best eval dist [m] | best eval angle [deg] | final "
        "eval dist [m] | final eval angle [deg] |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for algo in registry.trainable():
        for d in sorted((checkpoints / algo).glob("seed*")):
            m = load_json(d / R.POLICY)
            if not m:
                continue
            b, f = m.get("best", {}), m.get("final", {})
            fmt = lambda x, k, p: f"{x[k]:.{p}f}" if k in x else "-"
            rows.append(
                f"| {LABEL.get(algo, algo)} | {m.get('seed')} | {m.get('env_steps')} | "
                f"{m.get('wall_time_s', 0) / 60:.1f} | "
                f"{fmt(b, 'eval_distance_error_m', 3)} | {fmt(b, 'eval_angle_error_deg', 1)} | "
                f"{fmt(f, 'eval_distance_error_m', 3)} | {fmt(f, 'eval_angle_error_deg', 1)} |"
            )
    return "\n".join(rows) + "\n"


def ablation_table(results: Path, checkpoints: Path | None = None) -> str:
    from repro.experiments.ablations import variants

    root = (checkpoints or R.CHECKPOINTS_ROOT).parent
    rows = [
        "| variant | what | seed | env steps | max speed [m/s] | dist [m] | angle [deg] | lost leader | first "
        "2 s → last 2 s |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for v in variants():
        s = load_json(results / R.ABLATIONS / v.name / R.SUMMARY)
        if not s:
            continue
        m = load_json(root / v.checkpoint / R.POLICY) if v.checkpoint else None
        seed, steps = (m.get("seed", "-"), m.get("env_steps", "-")) if m else ("-", "-")
        rows.append(
            f"| {v.name} | {v.what} | {seed} | {steps} | {v.max_speed} | {s['distance_error_mean_m']:.3f} ± "
            f"{s['distance_error_std_m']:.3f} | "
            f"{s['angle_error_mean_deg']:.1f} ± {s['angle_error_std_deg']:.1f} | "
            f"{s['lost_leader_episodes']}/{s['episodes']} | "
            f"{_phases(s)} |"
        )
    return "\n".join(rows) + "\n"


def robustness_section(results: Path) -> str:
    md = results / R.ROBUSTNESS / R.ROBUSTNESS_MD
    return md.read_text() if md.is_file() else "_no robustness sweep yet: `./reproduce.sh robustness`_\n"


def formations_table(results: Path, only: tuple[str, ...] | None = None) -> str:
    """One row per formation and controller: errors, string-stability ratios and gains, lost followers."""
    base = results / R.FORMATIONS
    rows = [
        "| formation | robots | topology | controller | episodes | mean dist [m] | first follower mean [m] | "
        "deepest mean [m] | "
        "last/first mean | last/first peak | max l2 gain | max l∞ gain | lost followers |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for d in sorted(p for p in base.glob("*") if p.is_dir() and p.name != "cost" and (only is None or p.name in only)):
        for c in [c for c in registry.REGISTRY if (d / c / R.SUMMARY).is_file()]:
            s = load_json(d / c / R.SUMMARY)
            ss = s["string_stability"]
            ev = ss["error_vs_depth"]
            lost = s.get("lost_followers", [])
            rows.append(
                f"| {d.name} | {s['robots']} | {s.get('topology', 'predecessor')} | {LABEL[c]} | {s['episodes']} | "
                f"{s['distance_error_mean_m']:.3f} | {ev[0]['distance_error_mean_m']:.3f} | "
                f"{ev[-1]['distance_error_mean_m']:.3f} | "
                f"{ss['last_over_first_mean']:.2f} | {ss['last_over_first_peak']:.2f} | {ss['l2_gain_max']:.2f} | "
                f"{ss['linf_gain_max']:.2f} | {' / '.join(str(len(x)) for x in lost)} |"
            )
    if len(rows) == 2:
        return "_no formation runs yet: `./reproduce.sh formations`_\n"
    return "\n".join(rows) + "\n"


def formation_cost_table(results: Path) -> str:
    md = results / R.FORMATIONS / R.COST / R.COST_MD
    return md.read_text() if md.is_file() else "_no cost sweep yet: `repro eval formation-cost`_\n"


def observer_vs_tuned(results: Path) -> str:
    """pid_observer (Fig. 8 runs) against the hand-tuned PID (the ablation runs at 0.4/0.8/1.0/1.5 m/s)."""
    from repro.experiments.ablations import variant_with

    parts = []
    for v in (0.4, 0.8, 1.0, 1.5):
        o = load_json(results / R.RANDOM_MOTION / registry.OBSERVER_PID / f"v{v:.1f}" / R.SUMMARY)
        t = load_json(results / R.ABLATIONS / variant_with(controller=registry.TUNED_PID, max_speed=v) / R.SUMMARY)
        if o and t:
            parts.append(
                f"{v} m/s: {o['distance_error_mean_m']:.3f} m / {o['angle_error_mean_deg']:.1f}° against "
                f"{t['distance_error_mean_m']:.3f} m / {t['angle_error_mean_deg']:.1f}°"
            )
    return "; ".join(parts) if parts else "(run ./reproduce.sh fig8 and ./reproduce.sh ablations)"


def seed_values(results: Path, controller: str) -> dict[str, str]:
    """The quality bar of issue #11 for one trained controller: seed 0 (its Fig. 8 run) and seeds 1, 2
    (the ablation runs ``<controller>_seed1``, ``_seed2``) at 1.0 m/s, and seed 0 against the paper-gain PID
    and SAC-MLP at every Fig. 8 speed. Keys ``SEEDS``, ``BAR``, ``MEDIAN``, ``BEST``, ``WORST``."""
    import statistics

    out = {}
    base = results / R.RANDOM_MOTION
    seeds = [load_json(base / controller / "v1.0" / R.SUMMARY)] + [
        load_json(results / R.ABLATIONS / f"{controller}_seed{k}" / R.SUMMARY) for k in (1, 2)
    ]
    if all(seeds):
        d = [x["distance_error_mean_m"] for x in seeds]
        lost = [x["lost_leader_episodes"] for x in seeds]
        med = statistics.median(d)
        out["SEEDS"] = (
            ", ".join(f"{x:.3f}" for x in d) + f" m (seeds 0, 1, 2; median {med:.3f} m; "
            f"lost leader in {', '.join(map(str, lost))} of 10 episodes)"
        )
        out["MEDIAN"] = f"{med:.3f} m"
        best, worst = min(range(3), key=d.__getitem__), max(range(3), key=d.__getitem__)
        out["BEST"], out["WORST"] = f"seed {best}, {d[best]:.3f} m", f"seed {worst}, {d[worst]:.3f} m"
        speeds = sorted(float(p.name[1:]) for p in (base / controller).glob("v*"))
        below = [
            v
            for v in speeds
            if all(
                load_json(base / controller / f"v{v:.1f}" / R.SUMMARY)["distance_error_mean_m"]
                < load_json(base / c / f"v{v:.1f}" / R.SUMMARY)["distance_error_mean_m"]
                for c in registry.paper_baselines()
            )
        ]
        ok = med <= 0.15 and sum(lost) == 0 and len(below) == len(speeds)
        out["BAR"] = (
            f"median {med:.3f} m {'<=' if med <= 0.15 else '>'} 0.15 m, {sum(lost)} lost-leader episodes, "
            f"seed 0 below the paper-gain PID and SAC-MLP at {len(below)} of {len(speeds)} speeds "
            f"(0.4-1.5 m/s): the quality bar is {'**met**' if ok else '**not met**'}"
        )
    else:
        for k in ("SEEDS", "BAR", "MEDIAN", "BEST", "WORST"):
            out[f"{k}"] = "(run ./reproduce.sh fig8 and ./reproduce.sh ablations)"
    return out


def ff_critic_50k_values(results: Path) -> dict[str, str]:
    """The feed-forward privileged critic at the old default budget (one pair, 1 update per step, 50k), 3 seeds."""
    import statistics

    s50 = [
        load_json(results / R.ABLATIONS / n / R.SUMMARY)
        for n in ("rsac_asym_50k", "rsac_asym_50k_seed1", "rsac_asym_50k_seed2")
    ]
    if not all(s50):
        return {"FF_CRITIC_50K_SEEDS": "(run ./reproduce.sh ablations)"}
    d = [x["distance_error_mean_m"] for x in s50]
    return {"FF_CRITIC_50K_SEEDS": ", ".join(f"{x:.3f}" for x in d) + f" m (median {statistics.median(d):.3f} m)"}


def eval_range(checkpoints: Path, runs: list[str], from_steps: int = 30_000) -> str:
    """Min-max of the training-time evaluation distance over ``runs`` (checkpoint folders) from ``from_steps`` on."""
    vals = []
    for r in runs:
        log = checkpoints / r / R.LOG
        if log.is_file():
            vals += [
                row["eval_distance_error_m"]
                for row in map(json.loads, log.read_text().splitlines())
                if "eval_distance_error_m" in row and row["env_steps"] >= from_steps
            ]
    return f"{min(vals):.2f} and {max(vals):.2f} m" if vals else "(no training logs)"


def checks_table(results: Path) -> str:
    """Learner checks (repro check): final deterministic return per task, algorithm and seed."""
    base = results / R.CHECKS
    rows = [
        "| task | learner (what the actor / critic read) | gamma | seeds | final eval return per seed | passes "
        "(>= -300 within 50k) |",
        "|---|---|---|---|---|---|",
    ]

    def reads(c: dict) -> str:  # what the actor / the critic read, from the run's own config
        pa = " + prev. action" if c.get("prev_action") else ""
        cpa = " + prev. action" if c.get("prev_action") or c.get("critic_prev_action") else ""
        full = " + full state" if c.get("privileged_critic") else ""
        actor = "LSTM" if c["algo"] == RECURRENT_ALGO else "MLP"
        critic = "LSTM" if c["algo"] == RECURRENT_ALGO and c.get("critic_memory", True) else "MLP"
        return f"{actor} on obs{pa} / {critic} on obs{cpa}{full}"

    for task_dir in sorted(p for p in base.glob("*") if p.is_dir()):
        for algo_dir in sorted(p for p in task_dir.glob("*") if p.is_dir()):
            groups: dict[tuple, list[dict]] = {}
            for d in sorted(algo_dir.glob("seed*")):
                sm = load_json(d / R.SUMMARY)
                if sm:
                    groups.setdefault((reads(sm["config"]), sm["config"]["gamma"]), []).append(sm)
            for (what, gamma), sms in sorted(groups.items()):
                finals = [x["final_eval_return"] for x in sms]
                ok = sum(f >= -300 and x["env_steps"] <= 50_000 for f, x in zip(finals, sms, strict=True))
                rows.append(
                    f"| {task_dir.name} | {algo_dir.name.split('__')[0]}: {what} | {gamma} | "
                    f"{', '.join(str(x['seed']) for x in sms)} | {', '.join(f'{f:.0f}' for f in finals)} | "
                    f"{ok}/{len(sms)} |"
                )
    return "\n".join(rows) + "\n" if len(rows) > 2 else "_no learner checks yet: `./reproduce.sh checks`_\n"


# ------------------------------------------------------------------ RESULTS.md from its template
def _variant_phrase(results: Path, name: str) -> str:
    s = load_json(results / R.ABLATIONS / name / R.SUMMARY)
    if not s:
        return f"(no result for {name}: run ./reproduce.sh ablations)"
    return (
        f"{s['distance_error_mean_m']:.3f} m / {s['angle_error_mean_deg']:.1f}° at {s['max_speed']} m/s "
        f"(lost leader in {s['lost_leader_episodes']}/{s['episodes']})"
    )
