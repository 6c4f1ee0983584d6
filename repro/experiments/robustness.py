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

from pathlib import Path

import numpy as np

from repro import registry
from repro.config import EnvConfig

BASE_SPEED = 1.0
DELAYS = (0.0, 0.1, 0.2, 0.3, 0.5)
LOSSES = (0.0, 0.1, 0.3, 0.5)
NOISES = (0.0, 0.01, 0.03, 0.05)
SPEEDS = (0.4, 0.6, 0.8, 1.0, 1.2, 1.5)
AXES = {"delay_s": DELAYS, "packet_loss": LOSSES, "noise_m": NOISES, "max_speed": SPEEDS}
AXIS_LABEL = {"delay_s": "communication delay [s]", "packet_loss": "packet loss [fraction]",
              "noise_m": "pose noise sigma [m] (angle alike, rad)", "max_speed": "leader max speed [m/s]"}


def controllers() -> list[str]:
    """Every shipped controller in the sweep set plus the references (hand-tuned PID, observer)."""
    names = list(registry.sweep_controllers())
    for extra in ("pid_tuned", "pid_observer"):
        if extra not in names:
            names.append(extra)
    return names


def condition(env_cfg: EnvConfig, delay_s=None, packet_loss=None, noise_m=None) -> EnvConfig:
    s = env_cfg.sensing
    upd = {}
    if delay_s is not None:
        upd["delay_s"] = float(delay_s)
    if packet_loss is not None:
        upd["packet_loss"] = float(packet_loss)
    if noise_m is not None:
        upd["position_noise_std"] = float(noise_m)
        upd["angle_noise_std"] = float(noise_m)
    return env_cfg.model_copy(update={"sensing": s.model_copy(update=upd)})


def points(quick: bool = False) -> list[dict]:
    """Every sweep point: the one-axis points and the joint delay x loss grid (duplicates merge by job key)."""
    axes = {k: (v[:1] + v[-1:] if quick else v) for k, v in AXES.items()}
    if quick:
        axes["max_speed"] = (SPEEDS[0], BASE_SPEED, SPEEDS[-1])  # the paper's point is the degradation baseline
    pts = [{"axis": a, "value": float(x)} for a, vs in axes.items() for x in vs]
    grid_d, grid_l = (DELAYS[:1] + DELAYS[-1:], LOSSES[:1] + LOSSES[-1:]) if quick else (DELAYS, LOSSES)
    pts += [{"axis": "delay_x_loss", "value": [float(d), float(p)]} for d in grid_d for p in grid_l]
    return pts


def point_setting(env_cfg: EnvConfig, pt: dict) -> tuple[EnvConfig, float]:
    a, v = pt["axis"], pt["value"]
    if a == "delay_s":
        return condition(env_cfg, delay_s=v), BASE_SPEED
    if a == "packet_loss":
        return condition(env_cfg, packet_loss=v), BASE_SPEED
    if a == "noise_m":
        return condition(env_cfg, noise_m=v), BASE_SPEED
    if a == "max_speed":
        return env_cfg, float(v)
    if a == "delay_x_loss":
        return condition(env_cfg, delay_s=v[0], packet_loss=v[1]), BASE_SPEED
    raise ValueError(a)


def build_jobs(env_cfg: EnvConfig, ctrls: list[str], episodes: int, seed: int, quick: bool = False) -> list[dict]:
    from repro.experiments.sweep import eval_job
    jobs = []
    for pt in points(quick):
        cfg, speed = point_setting(env_cfg, pt)
        for c in ctrls:
            jobs.append(eval_job(c, cfg, speed, episodes, seed, tag={"axis": pt["axis"], "value": pt["value"]}))
    return jobs


# ----------------------------------------------------------------------------- outputs
def collect(jobs: list[dict], summaries: list[dict]) -> list[dict]:
    from repro.experiments.sweep import job_key
    rows = []
    for j, s in zip(jobs, summaries):
        per_ep = np.array(s.get("per_episode_distance_error_mean_m") or [s["distance_error_mean_m"]])
        rows.append({"controller": j["controller"], "axis": j["tag"]["axis"], "value": j["tag"]["value"], "job": job_key(j),
                     "distance_m": s["distance_error_mean_m"], "angle_deg": s["angle_error_mean_deg"],
                     "distance_episode_std_m": float(per_ep.std()), "lost": s["lost_leader_episodes"],
                     "episodes": j["episodes"]})
    return rows


def degradation(rows: list[dict], ctrls: list[str]) -> dict[str, dict]:
    """Per controller: error at the paper's point, the worst one-axis point, and the worst/paper ratio."""
    out = {}
    for c in ctrls:
        mine = [r for r in rows if r["controller"] == c and r["axis"] != "delay_x_loss"]
        base = next(r for r in mine if r["axis"] == "max_speed" and r["value"] == BASE_SPEED)
        worst = max(mine, key=lambda r: r["distance_m"])
        joint = [r for r in rows if r["controller"] == c and r["axis"] == "delay_x_loss"]
        out[c] = {"paper_point_m": base["distance_m"], "worst_m": worst["distance_m"],
                  "worst_at": f"{worst['axis']}={worst['value']}", "ratio": worst["distance_m"] / max(base["distance_m"], 1e-9),
                  "joint_worst_m": max(r["distance_m"] for r in joint) if joint else float("nan"),
                  **_lost(rows, c)}
    return out


def _lost(rows: list[dict], c: str) -> dict:
    """Lost-leader episodes over the distinct conditions (the paper's point appears on several axes)."""
    uniq = {r["job"]: r for r in rows if r["controller"] == c}
    return {"lost_total": sum(r["lost"] for r in uniq.values()), "episodes_total": sum(r["episodes"] for r in uniq.values()),
            "conditions": len(uniq)}


def tables_md(rows: list[dict], ctrls: list[str]) -> str:
    lab = registry.label
    lines = []
    for a, vs in AXES.items():
        vals = sorted({r["value"] for r in rows if r["axis"] == a})
        lines.append(f"**{AXIS_LABEL[a]}** (mean distance error [m] / lost leader of episodes)\n")
        lines.append("| " + a + " | " + " | ".join(lab(c) for c in ctrls) + " |")
        lines.append("|---|" + "---|" * len(ctrls))
        for v in vals:
            cells = []
            for c in ctrls:
                r = next(r for r in rows if r["axis"] == a and r["value"] == v and r["controller"] == c)
                cells.append(f"{r['distance_m']:.3f} / {r['lost']}")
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
                cells = [next(r for r in joint if r["controller"] == c and r["value"] == [d, p])["distance_m"] for p in ls]
                lines.append(f"| {d:g} | " + " | ".join(f"{x:.3f}" for x in cells) + " |")
            lines.append("")
    deg = degradation(rows, ctrls)
    lines.append("**degradation** (one-axis points; joint grid separately)\n")
    lines.append("| controller | at the paper's point [m] | worst one-axis point [m] | where | worst / paper | worst joint point [m] | lost leader (episodes, all distinct conditions) |")
    lines.append("|---|---|---|---|---|---|---|")
    for c in sorted(ctrls, key=lambda c: deg[c]["worst_m"]):
        d = deg[c]
        lines.append(f"| {lab(c)} | {d['paper_point_m']:.3f} | {d['worst_m']:.3f} | {d['worst_at']} | {d['ratio']:.1f}x | "
                     f"{d['joint_worst_m']:.3f} | {d['lost_total']}/{d['episodes_total']} |")
    return "\n".join(lines) + "\n"


def figures(rows: list[dict], ctrls: list[str], out: Path) -> list[Path]:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from repro.viz.figures import _save
    fig, axes = plt.subplots(1, 4, figsize=(18, 4.2))
    for ax, (a, _) in zip(axes, AXES.items()):
        for c in ctrls:
            rs = sorted((r for r in rows if r["axis"] == a and r["controller"] == c), key=lambda r: r["value"])
            x = np.array([r["value"] for r in rs])
            y = np.array([r["distance_m"] for r in rs])
            s = np.array([r["distance_episode_std_m"] for r in rs])
            ax.plot(x, y, "-o", ms=3, color=registry.color(c), label=registry.label(c))
            ax.fill_between(x, np.maximum(y - s, 1e-3), y + s, color=registry.color(c), alpha=0.12)
        ax.set_yscale("log")
        ax.set(xlabel=AXIS_LABEL[a], ylabel="mean distance error [m]")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("Robustness: one axis at a time around the paper's setting (1.0 m/s, 0.1 s, 5 mm); band = spread over episodes")
    fig.tight_layout()
    paths = [_save(fig, out / "robustness_axes.png")]
    joint = [r for r in rows if r["axis"] == "delay_x_loss"]
    if joint:
        ds = sorted({r["value"][0] for r in joint})
        ls = sorted({r["value"][1] for r in joint})
        n = len(ctrls)
        cols = min(n, 3)
        fig, axes = plt.subplots(int(np.ceil(n / cols)), cols, figsize=(5 * cols, 4.2 * int(np.ceil(n / cols))), squeeze=False,
                                 constrained_layout=True)
        vmax = max(r["distance_m"] for r in joint)
        vmin = max(min(r["distance_m"] for r in joint), 1e-3)
        from matplotlib.colors import LogNorm
        for k, c in enumerate(ctrls):
            ax = axes.flat[k]
            m = np.array([[next(r for r in joint if r["controller"] == c and r["value"] == [d, p])["distance_m"] for p in ls] for d in ds])
            im = ax.imshow(m, origin="lower", cmap="magma_r", norm=LogNorm(vmin, vmax), aspect="auto")
            for i in range(len(ds)):
                for jj in range(len(ls)):
                    ax.text(jj, i, f"{m[i, jj]:.2f}", ha="center", va="center", fontsize=7,
                            color="white" if m[i, jj] > np.sqrt(vmin * vmax) else "black")
            ax.set_xticks(range(len(ls)), [f"{p:g}" for p in ls])
            ax.set_yticks(range(len(ds)), [f"{d:g}" for d in ds])
            ax.set(title=registry.label(c), xlabel="packet loss", ylabel="delay [s]")
        for k in range(n, axes.size):
            axes.flat[k].axis("off")
        fig.colorbar(im, ax=axes.ravel().tolist(), label="mean distance error [m]")
        fig.suptitle("Robustness: delay x packet loss (leader max speed 1.0 m/s)")
        paths.append(_save(fig, out / "robustness_delay_loss.png"))
    return paths


def extreme_points(quick: bool = False) -> list[dict]:
    pts = [{"axis": "delay_s", "value": DELAYS[-1]}, {"axis": "packet_loss", "value": LOSSES[-1]},
           {"axis": "noise_m", "value": NOISES[-1]}, {"axis": "max_speed", "value": SPEEDS[-1]},
           {"axis": "delay_x_loss", "value": [DELAYS[-1], LOSSES[-1]]}]
    return pts


def record_extremes(env_cfg: EnvConfig, ctrls: list[str], out: Path, seed: int) -> list[Path]:
    """One side-by-side recording (every controller, episode ``seed``) per extreme point."""
    from repro.experiments.random_motion import run_random_motion
    from repro.viz.recording import write_comparison_recording
    paths = []
    for pt in extreme_points():
        cfg, speed = point_setting(env_cfg, pt)
        traces = {c: run_random_motion(c, speed, 1, seed, cfg)[0][0] for c in ctrls}
        v = pt["value"]
        name = f"{pt['axis']}_{'x'.join(f'{x:g}' for x in v) if isinstance(v, list) else f'{v:g}'}.rrd"
        write_comparison_recording(traces, out / "recordings" / name, cfg)
        paths.append(out / "recordings" / name)
    return paths
