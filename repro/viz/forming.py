"""Fig. 7's companion (issue 40): how fast each controller forms the V, against the physical bound and the paper."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from repro import registry
from repro.io import atomic_write_text
from repro.rollout import Trace

WINDOW_S = 8.0  # the panels show the first seconds, where the V forms


def _when(t: float | None) -> str:
    return "never" if t is None else f"{t:.1f} s"


def figure7_forms(runs: dict[str, tuple[Trace, dict]], bound: dict, out: Path, stem: str = "fig7_forms") -> Path:
    """One panel per controller (every follower's distance error over the first seconds, the 0.1 m forming line, the
    time it formed, the bound), and a last panel comparing the forming times."""
    names = list(runs)
    cols = 3
    rows = int(np.ceil((len(names) + 1) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.4 * rows), squeeze=False)
    lb, form_m, paper_s = bound["bound_s"], bound["tolerance_m"], bound["paper_form_s"]
    for ax, c in zip(axes.flat, names, strict=False):
        trace, summary = runs[c]
        for f in trace.followers:
            ax.plot(trace.times, trace.distance_error[f], color=f"C{trace.names.index(f)}", lw=1.2, label=f)
        ax.axhline(form_m, color="k", lw=0.8, ls=":")
        t = summary.get("time_to_form_s")
        if t is not None:
            ax.axvline(t, color="k", lw=1.2, label=f"formed {t:.1f} s")
        if lb is not None:
            ax.axvspan(0.0, lb, color="0.85", zorder=0, label=f"bound {lb:.2f} s")
        ax.axvline(paper_s, color="0.4", lw=0.8, ls="--", label=f"paper ~{paper_s:.0f} s")
        ax.set_xlim(0.0, WINDOW_S)
        ax.set_ylim(0.0, 1.6)
        settled = _when(summary.get("time_to_settle_s"))
        ax.set_title(f"{registry.label(c)}\nformed {_when(t)}, settled {settled}", fontsize=9)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("distance error [m]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, loc="upper right")
    ax = axes.flat[len(names)]
    formed = [runs[c][1].get("time_to_form_s") for c in names]
    y = np.arange(len(names))
    ax.barh(y, [WINDOW_S if t is None else t for t in formed], color=[registry.REGISTRY[c].color for c in names])
    for k, t in enumerate(formed):
        ax.text(0.05, k, _when(t), va="center", fontsize=7, color="w")
    if lb is not None:
        ax.axvline(lb, color="k", lw=1.0, label=f"physical bound {lb:.2f} s")
    ax.axvline(paper_s, color="0.4", lw=1.0, ls="--", label=f"paper ~{paper_s:.0f} s")
    ax.set_yticks(y, [registry.label(c) for c in names], fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("time to form [s] (every follower < 0.1 m)")
    ax.set_title("time to form the V")
    ax.legend(fontsize=7)
    for a in list(axes.flat)[len(names) + 1 :]:
        a.axis("off")
    fig.suptitle("Companion of Fig. 7 - forming the V: every follower's distance error (same start, same seed)")
    fig.tight_layout()
    png = Path(out) / f"{stem}.png"
    png.parent.mkdir(parents=True, exist_ok=True)
    tmp = png.with_name(f".tmp-repro-{png.name}")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    tmp.replace(png)
    return png


def forms_table_md(runs: dict[str, tuple[Trace, dict]], bound: dict) -> str:
    """The companion's table: forming and settling times, the run's mean error, the time over the bound."""
    lb, paper_s = bound["bound_s"], bound["paper_form_s"]
    lines = [
        "| controller | time to form [s] | time to settle [s] | mean distance error [m] | formed / bound |",
        "|---|---|---|---|---|",
    ]
    for c, (_trace, s) in runs.items():
        t = s.get("time_to_form_s")
        ratio = "-" if t is None or not lb else f"{t / lb:.1f}x"
        lines.append(
            f"| `{c}` | {_when(t)} | {_when(s.get('time_to_settle_s'))} | {s['distance_error_mean_m']:.3f} | {ratio} |"
        )
    per = ", ".join(
        f"{f} {p['chained_s']:.2f} s" for f, p in bound["per_follower"].items() if p["chained_s"] is not None
    )
    lines.append("")
    lines.append(
        f"Physical bound (repro/experiments/forming_bound.py): {_when(lb)} ({per}); the paper: about {paper_s:.0f} s."
    )
    return "\n".join(lines) + "\n"


def write_forms_table(runs: dict[str, tuple[Trace, dict]], bound: dict, out: Path) -> Path:
    path = Path(out) / "fig7_forms_table.md"
    atomic_write_text(path, forms_table_md(runs, bound))
    return path
