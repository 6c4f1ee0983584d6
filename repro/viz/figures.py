"""Matplotlib figures laid out like the paper's panels (Fig. 6-9), plus their tables.

Every figure is a function of logs or traces the project produced; nothing here invents data.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Polygon

from repro import registry
from repro.io import atomic_write_bytes
from repro.rollout import Trace

COLORS = {name: spec.color for name, spec in registry.REGISTRY.items()}
LABELS = {name: spec.label for name, spec in registry.REGISTRY.items()}


def _save(fig, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(path, lambda tmp: fig.savefig(tmp, dpi=130, bbox_inches="tight", format="png"))
    plt.close(fig)
    return path


def _write_text(path: Path, text: str) -> None:
    atomic_write_bytes(path, lambda tmp: Path(tmp).write_text(text))


# ----------------------------------------------------------------------------- Fig. 6
def read_log(path: Path) -> list[dict]:
    return [json.loads(line) for line in Path(path).read_text().splitlines() if line.strip()]


def curve_on_grid(rows: list[dict], grid: np.ndarray, window: int = 20) -> np.ndarray:
    """Episode return vs env steps, moving-averaged over ``window`` episodes, sampled on ``grid``."""
    steps = np.array([r["env_steps"] for r in rows], float)
    ret = np.array([r["return"] for r in rows], float)
    k = min(window, len(ret))
    smooth = np.convolve(ret, np.ones(k) / k, mode="valid")
    return np.interp(grid, steps[k - 1 :], smooth, left=np.nan, right=np.nan)


def figure6(logs: dict[str, list[Path]], out: Path) -> tuple[Path, str]:
    """Training curves: return per episode (moving average), mean and min-max over seeds."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    rows_md = [
        "| algorithm | seeds | env steps | final return (last 20 episodes, mean over seeds) | spread (min-max "
        "over seeds) |",
        "|---|---|---|---|---|",
    ]
    csv = ["algorithm,seeds,env_steps,final_return_mean,final_return_min,final_return_max"]
    for algo, paths in logs.items():
        runs = [read_log(p) for p in paths if Path(p).is_file()]
        runs = [r for r in runs if r]
        if not runs:
            continue
        top = min(r[-1]["env_steps"] for r in runs)
        grid = np.linspace(0, top, 200)
        curves = np.stack([curve_on_grid(r, grid) for r in runs])
        seen = np.isfinite(curves).any(0)  # grid points no seed's moving average reaches yet stay empty (NaN)
        mean, lo, hi = (np.full(len(grid), np.nan) for _ in range(3))
        mean[seen], lo[seen], hi[seen] = (f(curves[:, seen], 0) for f in (np.nanmean, np.nanmin, np.nanmax))
        ax.plot(
            grid,
            mean,
            color=COLORS.get(algo),
            label=f"{LABELS.get(algo, algo)} ({len(runs)} seed{'s' if len(runs) > 1 else ''})",
        )
        if len(runs) > 1:
            ax.fill_between(grid, lo, hi, color=COLORS.get(algo), alpha=0.2)
        finals = [np.mean([x["return"] for x in r[-20:]]) for r in runs]
        rows_md.append(
            f"| {LABELS.get(algo, algo)} | {len(runs)} | {top} | {np.mean(finals):.1f} | {min(finals):.1f} to "
            f"{max(finals):.1f} |"
        )
        csv.append(f"{algo},{len(runs)},{top},{np.mean(finals):.3f},{min(finals):.3f},{max(finals):.3f}")
    ax.set_xlabel("environment steps")
    ax.set_ylabel("episode return (20-episode moving average)")
    ax.set_title("Fig. 6 - training reward (episodes end early when the follower leaves its bounds)")
    ax.grid(alpha=0.3)
    ax.legend()
    png = _save(fig, out / "fig6.png")
    _write_text(out / "fig6_table.csv", "\n".join(csv) + "\n")
    md = "\n".join(rows_md) + "\n"
    _write_text(out / "fig6_table.md", md)
    return png, md


# ----------------------------------------------------------------------------- Fig. 7
def _robot_polygon(pose, length=0.5, width=0.4):
    x, y, th = pose
    c, s = np.cos(th), np.sin(th)
    pts = np.array(
        [[length / 2, width / 2], [length / 2, -width / 2], [-length / 2, -width / 2], [-length / 2, width / 2]]
    )
    return pts @ np.array([[c, s], [-s, c]]) + [x, y]


def _draw_robots(ax, trace: Trace, k: int):
    for i, n in enumerate(trace.names):
        color = f"C{i}"
        ax.add_patch(Polygon(_robot_polygon(trace.poses[k, i]), closed=True, fc=color, ec="k", alpha=0.8))
        x, y, th = trace.poses[k, i]
        ax.arrow(x, y, 0.45 * np.cos(th), 0.45 * np.sin(th), head_width=0.12, color="k", length_includes_head=True)
        ax.annotate(n, (x, y), xytext=(4, 6), textcoords="offset points", fontsize=7)
    for f in trace.followers:
        s = trace.slots(f)[k]
        ax.plot(s[0], s[1], "x", color="grey", ms=6)


def figure7(trace: Trace, out: Path, stem: str = "fig7") -> Path:
    fig = plt.figure(figsize=(13, 8))
    gs = fig.add_gridspec(2, 4)
    ax = fig.add_subplot(gs[0, :2])
    for i, n in enumerate(trace.names):
        ax.plot(trace.poses[:, i, 0], trace.poses[:, i, 1], color=f"C{i}", label=n)
    _draw_robots(ax, trace, len(trace.times) - 1)
    ax.set_aspect("equal")
    ax.set_title(f"(a) trajectories - {LABELS.get(trace.controller, trace.controller)}")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=7)
    axd = fig.add_subplot(gs[0, 2])
    axa = fig.add_subplot(gs[0, 3])
    for f in trace.followers:
        c = f"C{trace.names.index(f)}"
        axd.plot(trace.times, trace.distance_error[f], color=c, label=f"{trace.leader_of[f]}->{f}")
        axa.plot(trace.times, np.rad2deg(trace.angle_error[f]), color=c, label=f"{trace.leader_of[f]}->{f}")
    axd.set_title("(b) distance error")
    axd.set_xlabel("t [s]")
    axd.set_ylabel("|r_lf - r*_lf| [m]")
    axa.set_title("(c) angle error")
    axa.set_xlabel("t [s]")
    axa.set_ylabel("|theta_lf - theta*| [deg]")
    for a in (axd, axa):
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    for j, (t, letter) in enumerate(zip((0, 2, 4, 6), "defg", strict=True)):
        axs = fig.add_subplot(gs[1, j])
        k = int(np.argmin(np.abs(trace.times - t)))
        _draw_robots(axs, trace, k)
        p = trace.poses[k, :, :2]
        c = p.mean(0)
        axs.set_xlim(c[0] - 4, c[0] + 4)
        axs.set_ylim(c[1] - 4, c[1] + 4)
        axs.set_aspect("equal")
        axs.grid(alpha=0.3)
        axs.set_title(f"({letter}) t = {trace.times[k]:.0f} s")
    form, settle = trace.meta.get("time_to_form_s"), trace.meta.get("time_to_settle_s")
    when = lambda t: "never" if t is None else f"at {t:.1f} s"
    fig.suptitle(
        f"Fig. 7 - V shape, 5 robots, {LABELS.get(trace.controller, trace.controller)}: "
        f"formed (all < 0.1 m) {when(form)}, settled (< 0.05 m and < 2 deg to the end) {when(settle)}"
    )
    fig.tight_layout()
    return _save(fig, out / f"{stem}.png")


# ----------------------------------------------------------------------------- Fig. 8 / 9
def figure_speed_sweep(
    runs: dict[str, dict[float, dict]], out: Path, quantity: str, stem: str | None = None, title: str | None = None
) -> tuple[Path, str]:
    """``runs[controller][speed] = {"times", "curve" (episode 0), "mean", "std"}``; quantity 'distance' | 'angle'.
    ``stem``: the file name (default fig8 / fig9); ``title``: the figure's title (default the paper's)."""
    fig_no, unit, name = ("8", "m", "distance") if quantity == "distance" else ("9", "deg", "angle")
    stem = stem or f"fig{fig_no}"
    speeds = sorted({s for r in runs.values() for s in r})
    fig = plt.figure(figsize=(16, 12))
    gs = fig.add_gridspec(4, 4)
    letters = "abcdefghijkl"
    for j, v in enumerate(speeds[:12]):
        ax = fig.add_subplot(gs[j // 4, j % 4])
        for c, by_speed in runs.items():
            if v in by_speed:
                ax.plot(by_speed[v]["times"], by_speed[v]["curve"], color=COLORS.get(c), label=LABELS.get(c, c), lw=1)
        ax.set_title(f"({letters[j]}) leader max speed {v:.1f} m/s", fontsize=9)
        ax.set_xlabel("t [s]", fontsize=8)
        ax.set_ylabel(f"{name} error [{unit}]", fontsize=8)
        ax.grid(alpha=0.3)
        if j == 0:
            ax.legend(fontsize=7)
    ax = fig.add_subplot(gs[3, :])
    width = 0.8 / max(len(runs), 1)
    for i, (c, by_speed) in enumerate(runs.items()):
        xs = np.arange(len(speeds)) + (i - (len(runs) - 1) / 2) * width
        ax.bar(
            xs,
            [by_speed[v]["mean"] for v in speeds],
            width,
            yerr=[by_speed[v]["std"] for v in speeds],
            color=COLORS.get(c),
            label=LABELS.get(c, c),
            capsize=2,
        )
    ax.set_xticks(np.arange(len(speeds)), [f"{v:.1f}" for v in speeds])
    ax.set_xlabel("leader max speed [m/s]")
    ax.set_ylabel(f"mean +- std {name} error [{unit}]")
    ax.set_title(f"(m) mean and std of the {name} error over all steps of all episodes")
    ax.grid(alpha=0.3, axis="y")
    ax.legend(ncol=min(len(runs), 5), fontsize=7, loc="upper left")  # above the low bars, clear of the tall ones
    ax.set_ylim(top=ax.get_ylim()[1] * 1.25)
    fig.suptitle(
        title
        or f"Fig. {fig_no} - relative {name}, leader in random motion (panels a-l: first episode; m: all episodes)"
    )
    fig.tight_layout()
    png = _save(fig, out / f"{stem}.png")
    ctrl = list(runs)
    header = "| max speed [m/s] | " + " | ".join(f"{LABELS.get(c, c)} mean +- std [{unit}]" for c in ctrl) + " |"
    lines = [header, "|" + "---|" * (len(ctrl) + 1)]
    csv = ["max_speed," + ",".join(f"{c}_mean,{c}_std" for c in ctrl)]
    for v in speeds:
        lines.append(
            f"| {v:.1f} | " + " | ".join(f"{runs[c][v]['mean']:.3f} +- {runs[c][v]['std']:.3f}" for c in ctrl) + " |"
        )
        csv.append(f"{v}," + ",".join(f"{runs[c][v]['mean']:.5f},{runs[c][v]['std']:.5f}" for c in ctrl))
    if quantity == "distance" and all(runs[c][v].get("command_rate") is not None for c in ctrl for v in speeds):
        lines += [
            "",
            "command rate: mean |dvx| + |dvy| + |dwz| between consecutive 0.1 s commands [m/s, m/s, rad/s per step]",
            "",
            "| max speed [m/s] | " + " | ".join(LABELS.get(c, c) for c in ctrl) + " |",
            "|" + "---|" * (len(ctrl) + 1),
        ]
        for v in speeds:
            lines.append(f"| {v:.1f} | " + " | ".join(f"{runs[c][v]['command_rate']:.3f}" for c in ctrl) + " |")
        csv[0] += "," + ",".join(f"{c}_command_rate" for c in ctrl)
        for i, v in enumerate(speeds):
            csv[i + 1] += "," + ",".join(f"{runs[c][v]['command_rate']:.5f}" for c in ctrl)
    md = "\n".join(lines) + "\n"
    tstem = f"fig{fig_no}" if stem == f"fig{fig_no}" else f"{stem}_{name}"
    _write_text(out / f"{tstem}_table.md", md)
    _write_text(out / f"{tstem}_table.csv", "\n".join(csv) + "\n")
    return png, md


# ----------------------------------------------------------------------------- learner checks
def learning_curve(summaries: list[dict] | dict, path: Path, bar: float = -300.0) -> Path:
    """Deterministic eval return vs env steps for one or more ``repro check`` summaries."""
    summaries = [summaries] if isinstance(summaries, dict) else summaries
    fig, ax = plt.subplots(figsize=(6, 3.6))
    for s in summaries:
        ev = s["eval_returns"]
        ax.plot(
            [e["env_steps"] for e in ev],
            [e["return"] for e in ev],
            marker="o",
            ms=3,
            label=f"{s['algo']} seed {s['seed']}",
        )
    ax.axhline(bar, color="k", ls="--", lw=0.8, label=f"bar {bar:.0f}")
    ax.set_xlabel("env steps")
    ax.set_ylabel("eval return (deterministic)")
    ax.set_title(f"{summaries[0]['task']}: learner check")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    return _save(fig, Path(path))


def formation_figure(traces: dict[str, Trace], summaries: dict[str, dict], out: Path, title: str) -> Path:
    """Formations at scale: (a) paths of the first controller's robots, (b) distance error over time per
    follower coloured by depth, (c) mean and peak distance error vs depth (string stability), per controller."""
    first = next(iter(traces))
    tr = traces[first]
    fig = plt.figure(figsize=(14, 9))
    gs = fig.add_gridspec(2, 2, height_ratios=[1, 1.1])
    axes = [fig.add_subplot(gs[0, :]), fig.add_subplot(gs[1, 0]), fig.add_subplot(gs[1, 1])]
    ax = axes[0]
    for i, _n in enumerate(tr.names):
        ax.plot(
            tr.poses[:, i, 0], tr.poses[:, i, 1], lw=0.8, color="k" if i == 0 else plt.cm.viridis(i / len(tr.names))
        )
    _draw_robots(ax, tr, len(tr.times) - 1)
    ax.set_aspect("equal")
    ax.set(title=f"(a) paths, {registry.label(first)}", xlabel="x [m]", ylabel="y [m]")
    ax = axes[1]
    dep = summaries[first]["string_stability"]["depth_of"]
    dmax = max(dep.values())
    for f in tr.followers:
        ax.plot(tr.times, tr.distance_error[f], lw=0.8, color=plt.cm.viridis(dep[f] / max(dmax, 1)))
    sm = plt.cm.ScalarMappable(cmap="viridis", norm=plt.Normalize(1, max(dmax, 1)))
    fig.colorbar(sm, ax=ax, label="depth in the tree")
    ax.set(
        title=f"(b) distance error per follower, {registry.label(first)}", xlabel="t [s]", ylabel="distance error [m]"
    )
    ax = axes[2]
    for name, s in summaries.items():
        rows = s["string_stability"]["error_vs_depth"]
        d = [r["depth"] for r in rows]
        col = registry.color(name)
        ax.plot(
            d, [r["distance_error_mean_m"] for r in rows], "-o", ms=3, color=col, label=f"{registry.label(name)} mean"
        )
        ax.plot(
            d, [r["distance_error_peak_m"] for r in rows], "--", color=col, lw=0.8, label=f"{registry.label(name)} peak"
        )
    return _finish_log(
        fig,
        ax,
        out,
        title,
        fontsize=7,
        title_ax="(c) error vs depth (string stability)",
        xlabel="depth (1 = follows the root)",
        ylabel="distance error [m]",
    )


def _finish_log(fig, ax, out: Path, title: str, fontsize: int, **labels) -> Path:
    """A log-y last panel with its legend, the figure's title, saved."""
    ax.set_yscale("log")
    ax.set(title=labels.pop("title_ax"), **labels)
    ax.legend(fontsize=fontsize)
    fig.suptitle(title)
    fig.tight_layout()
    return _save(fig, out)


def cost_figure(rows: list[dict], out: Path, controller: str) -> Path:
    fig, ax = plt.subplots(figsize=(6, 4))
    n = [r["robots"] for r in rows]
    ax.plot(
        n, [r["wall_per_control_step_ms"] for r in rows], "-o", label="whole control step (physics + all controllers)"
    )
    ax.plot(
        n,
        [r["controller_per_follower_us"] * r["followers"] / 1e3 for r in rows],
        "-s",
        label=f"controllers only ({registry.label(controller)})",
    )
    ax.axhline(100.0, color="r", ls=":", lw=1, label="control period (100 ms)")
    ax.set(
        xlabel="robots in the scene", ylabel="time per control step [ms]", title="cost vs number of robots (one core)"
    )
    ax.legend(fontsize=8)
    fig.tight_layout()
    return _save(fig, out)


def robustness_figures(
    rows: list[dict], ctrls: list[str], out: Path, axes_values: dict, axis_label: dict, training_range: dict
) -> list[Path]:
    """Robustness sweep figures: error vs each one-axis condition (median over weight seeds, band = spread
    over episodes, grey = beyond the adaptive forms' training range), and the delay x loss heatmaps."""
    fig, axes = plt.subplots(2, 3, figsize=(17, 8.6))
    for ax, (a, _) in zip(axes.flat, axes_values.items(), strict=False):
        for c in ctrls:
            rs = sorted((r for r in rows if r["axis"] == a and r["controller"] == c), key=lambda r: r["value"])
            x = np.array([r["value"] for r in rs])
            y = np.array([r["distance_m"] for r in rs])
            s = np.array([r["distance_episode_std_m"] for r in rs])
            ax.plot(x, y, "-o", ms=3, color=registry.color(c), label=registry.label(c))
            ax.fill_between(x, np.maximum(y - s, 1e-3), y + s, color=registry.color(c), alpha=0.12)
        ax.set_yscale("log")
        ax.set(xlabel=axis_label[a], ylabel="mean distance error [m]")
        hi = training_range[a][1]
        if max(axes_values[a]) > hi:  # beyond the adaptive forms' training range
            ax.axvspan(hi, max(axes_values[a]), color="0.85", alpha=0.5, lw=0)
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=7)
    fig.suptitle(
        "Robustness: one axis at a time around the paper's setting (1.0 m/s, 0.1 s, 5 mm), every controller built "
        "from the nominal config;\nmedian over weight seeds; band = spread over episodes; grey = beyond the adaptive "
        "forms' training range"
    )
    fig.tight_layout()
    paths = [_save(fig, out / "robustness_axes.png")]
    joint = [r for r in rows if r["axis"] == "delay_x_loss"]
    if joint:
        ds = sorted({r["value"][0] for r in joint})
        ls = sorted({r["value"][1] for r in joint})
        n = len(ctrls)
        cols = min(n, 3)
        fig, axes = plt.subplots(
            int(np.ceil(n / cols)),
            cols,
            figsize=(5 * cols, 4.2 * int(np.ceil(n / cols))),
            squeeze=False,
            constrained_layout=True,
        )
        vmax = max(r["distance_m"] for r in joint)
        vmin = max(min(r["distance_m"] for r in joint), 1e-3)
        from matplotlib.colors import LogNorm

        for k, c in enumerate(ctrls):
            ax = axes.flat[k]
            m = np.array(
                [
                    [next(r for r in joint if r["controller"] == c and r["value"] == [d, p])["distance_m"] for p in ls]
                    for d in ds
                ]
            )
            im = ax.imshow(m, origin="lower", cmap="magma_r", norm=LogNorm(vmin, vmax), aspect="auto")
            for i in range(len(ds)):
                for jj in range(len(ls)):
                    ax.text(
                        jj,
                        i,
                        f"{m[i, jj]:.2f}",
                        ha="center",
                        va="center",
                        fontsize=7,
                        color="white" if m[i, jj] > np.sqrt(vmin * vmax) else "black",
                    )
            ax.set_xticks(range(len(ls)), [f"{p:g}" for p in ls])
            ax.set_yticks(range(len(ds)), [f"{d:g}" for d in ds])
            ax.set(title=registry.label(c), xlabel="packet loss", ylabel="delay [s]")
        for k in range(n, axes.size):
            axes.flat[k].axis("off")
        fig.colorbar(im, ax=axes.ravel().tolist(), label="mean distance error [m]")
        fig.suptitle("Robustness: delay x packet loss (leader max speed 1.0 m/s)")
        paths.append(_save(fig, out / "robustness_delay_loss.png"))
    if registry.RESIDUAL in ctrls:
        paths.append(residual_figure(rows, out, axes_values, axis_label, training_range))
    return paths


def residual_figure(rows: list[dict], out: Path, axes_values: dict, axis_label: dict, training_range: dict) -> Path:
    """Issue 26 in one picture: the residual (median over weight seeds, band = their range) against its base alone,
    the best other nominal-built classical controller at each point, and the oracle that is told the true condition,
    along every axis inside the training ranges."""
    res, base = registry.RESIDUAL, registry.ADAPTIVE_CLASSICAL
    oracle = next(n for n, e in registry.REGISTRY.items() if e.oracle)
    others = [c for c in registry.classical_references() if c != base]
    fig, axes = plt.subplots(2, 3, figsize=(17, 8.6))
    for ax, a in zip(axes.flat, axes_values, strict=False):
        lo, hi = training_range[a]
        pts = [r for r in rows if r["axis"] == a and lo - 1e-9 <= r["value"] <= hi + 1e-9]
        get = lambda c, pts=pts: sorted((r for r in pts if r["controller"] == c), key=lambda r: r["value"])
        xs = sorted({r["value"] for r in pts})
        best = [
            min((r["distance_m"] for r in pts if r["value"] == x and r["controller"] in others), default=np.nan)
            for x in xs
        ]
        ax.plot(xs, best, ":", color="0.3", label="best other classical (pid, pid_tuned, pid_observer)")
        for c, style in ((oracle, "--"), (base, "-"), (res, "-")):
            rs = get(c)
            if rs:
                ax.plot(
                    [r["value"] for r in rs],
                    [r["distance_m"] for r in rs],
                    style,
                    marker="o",
                    ms=3,
                    color=registry.color(c),
                    label=registry.label(c),
                )
        rs = get(res)
        if rs and "distance_seed_min_m" in rs[0]:
            ax.fill_between(
                [r["value"] for r in rs],
                [r["distance_seed_min_m"] for r in rs],
                [r["distance_seed_max_m"] for r in rs],
                color=registry.color(res),
                alpha=0.2,
            )
        ax.set(xlabel=axis_label[a], ylabel="mean distance error [m]")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=7)
    fig.suptitle(
        "The residual RSAC against its base, the best other classical controller and the oracle, inside the "
        "training ranges\n(median over weight seeds; band = their range; 1.0 m/s, 10 episodes a point)"
    )
    fig.tight_layout()
    return _save(fig, out / "residual.png")


# ----------------------------------------------------------------------------- string stability (issue 18)
def string_figure(panels: dict[str, dict[str, dict]], theory: dict[str, float], out: Path, title: str) -> Path:
    """Long columns: mean distance error vs depth per controller, one panel per formation (``panels``:
    formation -> controller -> summary), and the l2 gain vs depth against the linear theory's bound
    peak^(depth-1) (``theory``: controller -> predicted per-hop peak gain; dashed)."""
    names = list(panels)
    fig, axes = plt.subplots(1, len(names) + 1, figsize=(6 * (len(names) + 1), 4.6))
    for ax, f in zip(axes, names, strict=False):
        for c, s in panels[f].items():
            rows = s["string_stability"]["error_vs_depth"]
            ax.plot(
                [r["depth"] for r in rows],
                [r["distance_error_mean_m"] for r in rows],
                "-",
                lw=1.2,
                color=registry.color(c),
                label=registry.label(c),
            )
        ax.axhline(0.3, color="k", lw=0.6, ls=":", label="bar: column mean 0.3 m")
        ax.set_yscale("log")
        ax.set(
            title=f"{f}: mean distance error vs depth",
            xlabel="depth (1 = follows the root)",
            ylabel="distance error [m]",
        )
        ax.legend(fontsize=6, ncol=2)
    ax = axes[-1]
    for f, ls in zip(names, ("-", "-."), strict=False):
        for c, s in panels[f].items():
            if c not in theory:
                continue
            rows = s["string_stability"]["error_vs_depth"]
            d = np.array([r["depth"] for r in rows])
            ax.plot(
                d, [r["l2_gain"] for r in rows], ls, color=registry.color(c), lw=1.2, label=f"{registry.label(c)}, {f}"
            )
    for c, peak in theory.items():
        d = np.arange(1, 50)
        ax.plot(
            d,
            np.clip(peak ** (d - 1), 1e-2, 1e3),
            "--",
            color=registry.color(c),
            lw=0.8,
            label=f"theory bound {peak:.3f}^(depth-1)",
        )
    ax.set_ylim(1e-2, 1e3)
    return _finish_log(
        fig,
        ax,
        out,
        title,
        fontsize=6,
        title_ax="l2 gain from depth 1, measured (solid) vs linear theory (dashed)",
        xlabel="depth",
        ylabel="||e_k||2 / ||e_1||2",
    )


# ----------------------------------------------------------------------------- the network axes (issue 39)
def network_figure(rows: list[dict], ctrls: list[str], out: Path, axes_values: dict, axis_label: dict) -> Path:
    """The network sweep in one picture: the mean distance error along each network axis (median over weight seeds,
    band = their range), and on the two delay-step axes the peak error after the step and the recovery time."""
    fig, axes = plt.subplots(2, 3, figsize=(17, 8.6))
    panels = [(a, "distance_m", "mean distance error [m]") for a in axes_values] + [
        ("delay_step_up", "peak_after_step_m", "peak error after the step [m]"),
        ("delay_step_down", "peak_after_step_m", "peak error after the step [m]"),
    ]
    for ax, (a, key, ylabel) in zip(axes.flat, panels, strict=True):
        for c in ctrls:
            pts = sorted((r for r in rows if r["axis"] == a and r["controller"] == c), key=lambda r: r["value"])
            if not pts:
                continue
            xs = [r["value"] for r in pts]
            ys = [r.get(key) if r.get(key) is not None else np.nan for r in pts]
            ls = "--" if registry.get(c).reads_stamp else "-"
            ax.plot(xs, ys, ls, marker="o", ms=3, lw=1.4, color=registry.color(c), label=registry.label(c))
            if key == "distance_m" and "distance_seed_min_m" in pts[0] and len(pts[0].get("weights_seeds", [])) > 1:
                ax.fill_between(
                    xs,
                    [r["distance_seed_min_m"] for r in pts],
                    [r["distance_seed_max_m"] for r in pts],
                    color=registry.color(c),
                    alpha=0.15,
                    lw=0,
                )
            for r in pts:
                if r.get("lost"):
                    ax.annotate(
                        f"{r['lost']:g} lost", (r["value"], r.get(key) or 0), fontsize=6, color=registry.color(c)
                    )
        if key == "peak_after_step_m":
            ax.axhline(0.75, color="k", lw=0.6, ls=":", label="bar: 0.75 m")
        ax.set_yscale("log")
        ax.set(title=f"{a}: {ylabel.split(' [')[0]}", xlabel=axis_label[a], ylabel=ylabel)
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=7)
    fig.suptitle(
        "Networks as they are (issue 39): jitter, loss bursts, delay steps at t = 10 s; every controller from the "
        "nominal figures\n(dashed: reads each packet's age from its stamp; median over weight seeds, band = their "
        "range; 1.0 m/s, 10 episodes a point)"
    )
    fig.tight_layout()
    return _save(fig, out / "network.png")
