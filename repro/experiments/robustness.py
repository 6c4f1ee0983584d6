"""Robustness sweeps (``repro sweep robustness``, ``./reproduce.sh robustness``): beyond the paper's conditions.

One axis at a time around the paper's setting (leader max speed 1.0 m/s, 0.1 s delay, sigma 5 mm /
5 mrad, no loss), plus a joint delay x loss grid:

- communication delay 0, 0.1, 0.2, 0.3, 0.5 s (the measurement is that old when it arrives);
- packet loss 0, 10, 30, 50 %: each period's measurement is lost with that probability,
  independently, and the follower holds the last one it received (``SensingConfig.packet_loss``);
- pose noise sigma 0, 0.01, 0.03, 0.05 m, the angle noise scaled alike (sigma rad = sigma m, the
  default's 5 mrad per 5 mm);
- leader max speed 0.4 ... 1.5 m/s (the Fig. 8 range).

Every controller runs the same 10 episodes (seeds 0-9) at every point (Fig. 8 protocol). Outputs
in ``results/robustness/``: one figure per axis family (``robustness_axes.png``: error vs each axis,
mean with the spread over episodes), the joint-grid heatmaps (``robustness_delay_loss.png``),
``robustness.md`` (tables, lost-leader counts) and ``robustness.json``, and one comparison
recording per extreme point (``recordings/``).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from repro import registry
from repro.config import EnvConfig
from repro.sim.condition import BASE_SPEED, point_setting

DELAYS = (0.0, 0.1, 0.2, 0.3, 0.5, 0.7)  # 0.7: beyond the adaptive training range (0-0.5 s)
LOSSES = (0.0, 0.1, 0.3, 0.5, 0.7)  # 0.7: beyond the adaptive training range (0-0.5)
NOISES = (0.0, 0.01, 0.03, 0.05)
SPEEDS = (0.4, 0.6, 0.8, 1.0, 1.2, 1.5)
MASSES = (0.7, 1.0, 1.3)  # follower mass factor
DRIVE_LIMITS = (0.7, 1.0, 1.3)  # follower drive acceleration-limit factor
GRID_DELAYS, GRID_LOSSES = DELAYS[:5], LOSSES[:4]  # the joint grid stays inside the training range
AXES = {
    "delay_s": DELAYS,
    "packet_loss": LOSSES,
    "noise_m": NOISES,
    "max_speed": SPEEDS,
    "mass_scale": MASSES,
    "accel_limit_scale": DRIVE_LIMITS,
}
AXIS_LABEL = {
    "delay_s": "communication delay [s]",
    "packet_loss": "packet loss [fraction]",
    "noise_m": "pose noise sigma [m] (angle alike, rad)",
    "max_speed": "leader max speed [m/s]",
    "mass_scale": "follower mass [x nominal]",
    "accel_limit_scale": "drive acceleration limit [x nominal]",
}
# the adaptive forms' training ranges (configs/env_randomized.yaml): points outside show where adaptation ends
TRAINING_RANGE = {
    "delay_s": (0.0, 0.5),
    "packet_loss": (0.0, 0.5),
    "noise_m": (0.0, 0.05),
    "max_speed": (0.2, 1.5),
    "mass_scale": (0.7, 1.3),
    "accel_limit_scale": (0.7, 1.3),
}
CLASSICAL = registry.CLASSICAL_REFERENCES  # the fair classical references (nominal config)
# the network axes of issue 39 (repro.sim.link), at the paper's point but for the link: jitter [s] (the std of each
# packet's latency around the 0.1 s base), loss bursts (the burst factor, at an average loss of 0.3), and a step of
# the delay at t = 10 s, up from 0.1 s to the value or down from the value to 0.1 s
NETWORK_AXES = {
    "jitter_s": (0.02, 0.05, 0.1),
    "burst_len": (1.0, 3.0, 10.0),
    "delay_step_up": (0.3, 0.4, 0.5),
    "delay_step_down": (0.3, 0.4, 0.5),
}
NETWORK_AXIS_LABEL = {
    "jitter_s": "latency jitter (std) around 0.1 s [s]",
    "burst_len": "loss burst factor at 30 % loss (1 = i.i.d.)",
    "delay_step_up": "delay after the step up from 0.1 s [s]",
    "delay_step_down": "delay before the step down to 0.1 s [s]",
}
STEP_AXES = ("delay_step_up", "delay_step_down")


def controllers() -> list[str]:
    """Every shipped controller in the sweep set plus the references (hand-tuned PID, observer, oracle observer)."""
    names = list(registry.sweep_controllers())
    for extra in (*registry.classical_references(), *(e.name for e in registry.REGISTRY.values() if e.oracle)):
        if extra not in names:
            names.append(extra)
    return names


def network_controllers() -> list[str]:
    """Who runs the network axes: the fair hidden-delay classical controllers, the stamped observer (its own
    category: it reads each packet's age) and the residual, all from the nominal figures."""
    stamped = [n for n, e in registry.REGISTRY.items() if e.reads_stamp]
    return [*registry.classical_references(), *stamped, registry.RESIDUAL]


def network_points(quick: bool = False) -> list[dict]:
    return [{"axis": a, "value": float(x)} for a, vs in NETWORK_AXES.items() for x in (vs[-1:] if quick else vs)]


def stationary(rows: list[dict]) -> list[dict]:
    """The rows of the stationary axes and the joint grid (the network axes are reported on their own)."""
    return [r for r in rows if r["axis"] not in NETWORK_AXES]


def in_training_range(axis: str, value) -> bool:
    lo, hi = TRAINING_RANGE.get(axis, (-np.inf, np.inf))
    return lo - 1e-9 <= float(value) <= hi + 1e-9 if axis in TRAINING_RANGE else False


def points(quick: bool = False) -> list[dict]:
    """Every sweep point: the one-axis points and the joint delay x loss grid (duplicates merge by job key)."""
    axes = {k: (v[:1] + v[-1:] if quick else v) for k, v in AXES.items()}
    if quick:
        axes["max_speed"] = (SPEEDS[0], BASE_SPEED, SPEEDS[-1])  # the paper's point is the degradation baseline
    pts = [{"axis": a, "value": float(x)} for a, vs in axes.items() for x in vs]
    grid_d, grid_l = (
        (GRID_DELAYS[:1] + GRID_DELAYS[-1:], GRID_LOSSES[:1] + GRID_LOSSES[-1:])
        if quick
        else (GRID_DELAYS, GRID_LOSSES)
    )
    pts += [{"axis": "delay_x_loss", "value": [float(d), float(p)]} for d in grid_d for p in grid_l]
    return pts


def available_seeds(name: str) -> list[int]:
    """The weight seeds a trained controller ships (``checkpoints/NAME/seedN/policy_best.pt``)."""
    root = registry.CHECKPOINTS / name
    return sorted(
        int(d.name[4:]) for d in root.glob("seed*") if d.name[4:].isdigit() and (d / "policy_best.pt").is_file()
    )


def weight_checkpoints(
    ctrls: list[str], weight_seeds: Sequence[int] | None
) -> dict[str, list[tuple[int | None, str | None]]]:
    """Per controller, the (weights seed, checkpoint folder) pairs to evaluate: every listed seed of a
    trained controller (a missing one is an error naming it; ``None``: the seeds each one ships), one
    (None, None) for a classical one."""
    from repro.control.onnx_policy import is_onnx
    from repro.io import ReproError

    out: dict[str, list[tuple[int | None, str | None]]] = {}
    for c in ctrls:
        spec = None if is_onnx(c) else registry.get(c)
        if spec is None or not spec.learned:
            out[c] = [(None, None)]
            continue
        pairs: list[tuple[int | None, str | None]] = []
        for s in available_seeds(c) if weight_seeds is None else weight_seeds:
            ck = spec.checkpoint(s)
            assert ck is not None  # a learned entry has weight folders
            if not (ck / "policy_best.pt").is_file():
                raise ReproError(
                    f"--weight-seeds: {c} has no seed {s} weights ({ck.relative_to(registry.CHECKPOINTS.parent)}"
                    f"/policy_best.pt); train it with `repro train {c} --seed {s} --out {ck}` or drop the seed"
                )
            pairs.append((s, str(ck.relative_to(registry.CHECKPOINTS.parent))))
        out[c] = pairs
    return out


def build_jobs(
    env_cfg: EnvConfig,
    ctrls: list[str],
    episodes: int,
    seed: int,
    quick: bool = False,
    weight_seeds: Sequence[int] | None = (0,),
    network: bool = True,
    network_extra: bool = False,
) -> list[dict]:
    """One job per point, controller and weights seed. Every controller is built from ``env_cfg``
    (the nominal figures); only the env runs the point's condition. ``network``: also the network axes, for those of
    ``ctrls`` among :func:`network_controllers`; ``network_extra``: for all of those (the default sweep, whose
    ``ctrls`` lack the stamped observer: it runs the network axes only)."""
    from repro.experiments.sweep import eval_job

    net = network_controllers()
    extra = [c for c in net if c not in ctrls and network and network_extra]
    cks = weight_checkpoints([*ctrls, *extra], None if weight_seeds is None else list(weight_seeds))
    jobs = []
    pts = [(p, ctrls) for p in points(quick)] + (
        [(p, [c for c in [*ctrls, *extra] if c in net]) for p in network_points(quick)] if network else []
    )
    for pt, who in pts:
        cfg, speed = point_setting(env_cfg, pt)
        for c in who:
            for ws, ck in cks[c]:
                jobs.append(
                    eval_job(
                        c,
                        cfg,
                        speed,
                        episodes,
                        seed,
                        checkpoint=ck,
                        controller_env=env_cfg,
                        tag={"axis": pt["axis"], "value": pt["value"], "weights_seed": ws},
                    )
                )
    return jobs


# ----------------------------------------------------------------------------- outputs
def collect(jobs: list[dict], summaries: list[dict]) -> list[dict]:
    from repro.experiments.sweep import job_key

    rows = []
    for j, s in zip(jobs, summaries, strict=True):
        per_ep = np.array(s.get("per_episode_distance_error_mean_m") or [s["distance_error_mean_m"]])
        rows.append(
            {
                "controller": j["controller"],
                "weights_seed": j["tag"].get("weights_seed"),
                "axis": j["tag"]["axis"],
                "value": j["tag"]["value"],
                "job": job_key(j),
                "distance_m": s["distance_error_mean_m"],
                "angle_deg": s["angle_error_mean_deg"],
                "distance_episode_std_m": float(per_ep.std()),
                "lost": s["lost_leader_episodes"],
                "episodes": j["episodes"],
                "command_rate_mean": s.get("command_rate_mean"),
                "command_smoothness_caps": s.get("command_smoothness_caps"),
                **({k: s.get(k) for k in STEP_KEYS} if j["tag"]["axis"] in STEP_AXES else {}),
            }
        )
    return rows


STEP_KEYS = ("peak_after_step_m", "recovery_s")  # a step row's (median over episodes: docs/robustness.md)


MEDIAN_KEYS = (
    "distance_m",
    "angle_deg",
    "distance_episode_std_m",
    "lost",
    "command_rate_mean",
    "command_smoothness_caps",
)


def median_rows(rows: list[dict]) -> list[dict]:
    """One row per controller and point: the median over weight seeds of each number (a classical
    controller has one row), with the seeds' range of the distance error beside it."""
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        groups.setdefault((r["controller"], r["axis"], json.dumps(r["value"])), []).append(r)
    out = []
    for (c, a, _), rs in groups.items():
        m = {
            "controller": c,
            "axis": a,
            "value": rs[0]["value"],
            "job": rs[0]["job"],
            "episodes": rs[0]["episodes"],
            "weights_seeds": sorted(r["weights_seed"] for r in rs if r["weights_seed"] is not None),
        }
        for k in MEDIAN_KEYS:
            vals = [r[k] for r in rs if r.get(k) is not None]
            m[k] = float(np.median(vals)) if vals else None
        if a in STEP_AXES:  # an unrecovered seed counts as never (infinite) in the median
            m["peak_after_step_m"] = float(np.median([r["peak_after_step_m"] for r in rs]))
            rec = float(np.median([np.inf if r["recovery_s"] is None else r["recovery_s"] for r in rs]))
            m["recovery_s"] = rec if np.isfinite(rec) else None
        m["distance_seed_min_m"] = min(r["distance_m"] for r in rs)
        m["distance_seed_max_m"] = max(r["distance_m"] for r in rs)
        out.append(m)
    return out


def degradation(rows: list[dict], ctrls: list[str]) -> dict[str, dict]:
    """Per controller: error at the paper's point, the worst one-axis point, and the worst/paper ratio."""
    out = {}
    rows = stationary(rows)
    for c in ctrls:
        mine = [r for r in rows if r["controller"] == c and r["axis"] != "delay_x_loss"]
        base = next(r for r in mine if r["axis"] == "max_speed" and r["value"] == BASE_SPEED)
        worst = max(mine, key=lambda r: r["distance_m"])
        joint = [r for r in rows if r["controller"] == c and r["axis"] == "delay_x_loss"]
        out[c] = {
            "paper_point_m": base["distance_m"],
            "worst_m": worst["distance_m"],
            "worst_at": f"{worst['axis']}={worst['value']}",
            "ratio": worst["distance_m"] / max(base["distance_m"], 1e-9),
            "joint_worst_m": max(r["distance_m"] for r in joint) if joint else float("nan"),
            **_lost(rows, c),
        }
    return out


def _lost(rows: list[dict], c: str) -> dict:
    """Lost-leader episodes over the distinct conditions (the paper's point appears on several axes)."""
    uniq = {r["job"]: r for r in rows if r["controller"] == c}
    return {
        "lost_total": sum(r["lost"] for r in uniq.values()),
        "episodes_total": sum(r["episodes"] for r in uniq.values()),
        "conditions": len(uniq),
    }


def tables_md(rows: list[dict], ctrls: list[str]) -> str:
    lab = registry.label
    lines = []
    for a, _vs in AXES.items():
        vals = sorted({r["value"] for r in rows if r["axis"] == a})
        lines.append(f"**{AXIS_LABEL[a]}** (mean distance error [m] / lost leader of episodes)\n")
        lines.append("| " + a + " | " + " | ".join(lab(c) for c in ctrls) + " |")
        lines.append("|---|" + "---|" * len(ctrls))
        for v in vals:
            cells = []
            for c in ctrls:
                r = next(r for r in rows if r["axis"] == a and r["value"] == v and r["controller"] == c)
                cells.append(f"{r['distance_m']:.3f} / {r['lost']:g}")
            lines.append(f"| {v:g} | " + " | ".join(cells) + " |")
        lines.append("")
    joint = [r for r in rows if r["axis"] == "delay_x_loss"]
    if joint:
        ds = sorted({r["value"][0] for r in joint})
        ls = sorted({r["value"][1] for r in joint})
        lines.append("**joint grid: delay x packet loss** (mean distance error [m]; rows: delay [s], columns: loss)\n")
        for c in ctrls:
            lines.append(f"{lab(c)}:\n")
            lines.append("| delay \\ loss | " + " | ".join(f"{p:g}" for p in ls) + " |")
            lines.append("|---|" + "---|" * len(ls))
            for d in ds:
                cells = [
                    next(r for r in joint if r["controller"] == c and r["value"] == [d, p])["distance_m"] for p in ls
                ]
                lines.append(f"| {d:g} | " + " | ".join(f"{x:.3f}" for x in cells) + " |")
            lines.append("")
    deg = degradation(rows, ctrls)
    lines.append("**degradation** (one-axis points; joint grid separately)\n")
    lines.append(
        "| controller | at the paper's point [m] | worst one-axis point [m] | where | worst / paper | worst "
        "joint point [m] | lost leader (episodes, all distinct conditions) |"
    )
    lines.append("|---|---|---|---|---|---|---|")
    for c in sorted(ctrls, key=lambda c: deg[c]["worst_m"]):
        d = deg[c]
        lines.append(
            f"| {lab(c)} | {d['paper_point_m']:.3f} | {d['worst_m']:.3f} | {d['worst_at']} | {d['ratio']:.1f}x | "
            f"{d['joint_worst_m']:.3f} | {d['lost_total']:g}/{d['episodes_total']} |"
        )
    return "\n".join(lines) + "\n"


def figures(rows: list[dict], ctrls: list[str], out: Path) -> list[Path]:
    """The sweep's figures (``repro.viz.figures.robustness_figures``) for this sweep's axes."""
    from repro.viz.figures import network_figure, robustness_figures

    paths = robustness_figures(stationary(rows), ctrls, out, AXES, AXIS_LABEL, TRAINING_RANGE)
    if any(r["axis"] in NETWORK_AXES for r in rows):
        net = [c for c in network_controllers() if any(r["controller"] == c for r in rows)]
        paths.append(network_figure(rows, net, out, NETWORK_AXES, NETWORK_AXIS_LABEL))
    return paths


def network_tables_md(rows: list[dict]) -> str:
    """The network axes: mean distance error / lost leaders per point (and on the step axes the peak after the step
    and the recovery time), the controllers of :func:`network_controllers`."""
    lab = registry.label
    ctrls = [c for c in network_controllers() if any(r["controller"] == c for r in rows)]
    lines = []
    for a, vs in NETWORK_AXES.items():
        step = a in STEP_AXES
        what = "distance [m] / lost / peak after the step [m] / recovery [s]" if step else "distance [m] / lost"
        lines += [
            f"**{NETWORK_AXIS_LABEL[a]}** ({what})\n",
            "| " + a + " | " + " | ".join(lab(c) for c in ctrls) + " |",
        ]
        lines.append("|---|" + "---|" * len(ctrls))
        for v in vs:
            cells = []
            for c in ctrls:
                r = next((r for r in rows if r["axis"] == a and r["value"] == v and r["controller"] == c), None)
                if r is None:
                    cells.append("-")
                    continue
                cell = f"{r['distance_m']:.3f} / {r['lost']:g}"
                if step:
                    rec = "never" if r.get("recovery_s") is None else f"{r['recovery_s']:.1f}"
                    cell += f" / {r['peak_after_step_m']:.2f} / {rec}"
                cells.append(cell)
            lines.append(f"| {v:g} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def extreme_points(quick: bool = False) -> list[dict]:
    pts: list[dict] = [
        {"axis": "delay_s", "value": DELAYS[-1]},
        {"axis": "packet_loss", "value": LOSSES[-1]},
        {"axis": "noise_m", "value": NOISES[-1]},
        {"axis": "max_speed", "value": SPEEDS[-1]},
        {"axis": "delay_x_loss", "value": [GRID_DELAYS[-1], GRID_LOSSES[-1]]},
    ]
    return pts


def record_extremes(env_cfg: EnvConfig, ctrls: list[str], out: Path, seed: int) -> list[Path]:
    """One side-by-side recording (every controller, episode ``seed``) per extreme point."""
    from repro.experiments.random_motion import run_random_motion
    from repro.viz.recording import write_comparison_recording

    paths = []
    for pt in extreme_points():
        cfg, speed = point_setting(env_cfg, pt)
        traces = {c: run_random_motion(c, speed, 1, seed, cfg, controller_cfg=env_cfg)[0][0] for c in ctrls}
        v = pt["value"]
        name = f"{pt['axis']}_{'x'.join(f'{x:g}' for x in v) if isinstance(v, list) else f'{v:g}'}.rrd"
        write_comparison_recording(traces, out / "recordings" / name, cfg)
        paths.append(out / "recordings" / name)
    return paths
