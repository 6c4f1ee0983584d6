"""Summaries of traces: the ``summary.json`` every evaluation writes, and the per-step CSV.

Keep the key names: scripts and the figure code read them.
"""
from __future__ import annotations

import csv
import io
import resource
from pathlib import Path

import numpy as np

from repro.experiments.trace import Trace
from repro.learn.checkpoint import atomic_write_bytes, git_commit, write_json


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def error_stats(traces: list[Trace]) -> dict:
    d = np.concatenate([t.distance_error[f] for t in traces for f in t.followers])
    a = np.rad2deg(np.concatenate([t.angle_error[f] for t in traces for f in t.followers]))
    lat = np.concatenate([t.latency_ns[f] for t in traces for f in t.followers]) / 1e3
    return {
        "distance_error_mean_m": float(d.mean()), "distance_error_std_m": float(d.std()),
        "angle_error_mean_deg": float(a.mean()), "angle_error_std_deg": float(a.std()),
        "distance_error_max_m": float(d.max()),
        "latency_p50_us": float(np.percentile(lat, 50)), "latency_p99_us": float(np.percentile(lat, 99)),
    }


def summarize(traces: list[Trace], experiment: str, controller: str, config: dict, extra: dict | None = None) -> dict:
    out = {"controller": controller, "experiment": experiment, "episodes": len(traces),
           "seeds": [t.seed for t in traces], **error_stats(traces), "peak_rss_mb": peak_rss_mb()}
    out.update(extra or {})
    out["config"] = config
    out["commit"] = git_commit()
    return out


def steps_csv(traces: list[Trace]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["episode", "seed", "follower", "step", "time_s", "leader_x", "leader_y", "leader_theta",
                "follower_x", "follower_y", "follower_theta", "rel_x", "rel_y", "rel_theta",
                "distance_error_m", "angle_error_rad", "cmd_vx", "cmd_vy", "cmd_wz", "latency_us", "leader_mode"])
    for e, t in enumerate(traces):
        for f in t.followers:
            li, fi = t.names.index(t.leader_of[f]), t.names.index(f)
            n = len(t.times)
            for k in range(n):
                cmd = t.commands[f][k] if k < n - 1 else (np.nan,) * 3
                lat = t.latency_ns[f][k] / 1e3 if k < n - 1 else np.nan
                w.writerow([e, t.seed, f, k, f"{t.times[k]:.3f}", *(f"{v:.5f}" for v in t.poses[k, li]),
                            *(f"{v:.5f}" for v in t.poses[k, fi]), *(f"{v:.5f}" for v in t.relative[f][k]),
                            f"{t.distance_error[f][k]:.5f}", f"{t.angle_error[f][k]:.5f}", *(f"{v:.4f}" for v in cmd),
                            f"{lat:.1f}", t.leader_modes[k] if k < len(t.leader_modes) else ""])
    return buf.getvalue()


def write_outputs(out_dir: Path, summary: dict, traces: list[Trace]) -> None:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    write_json(summary, out_dir / "summary.json")
    text = steps_csv(traces)
    atomic_write_bytes(out_dir / "steps.csv", lambda tmp: Path(tmp).write_text(text))
