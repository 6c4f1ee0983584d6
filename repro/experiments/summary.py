"""Summaries of traces: ``summary.json``, ``timing.json`` and the per-step CSV of every evaluation.

Keep the key names: scripts and the figure code read them.

Two kinds of numbers, kept apart:
- ``summary.json`` (:func:`summarize`): errors, counts, seeds, config -- what the same code,
  seeds and weights reproduce bit for bit. Committed under ``results/``.
- ``timing.json`` (:func:`timing`): per-frame latency (one pinned torch thread, warm-up
  excluded), peak RSS, CPU share, the commit -- machine- and load-specific, git-ignored.
  ``repro eval`` also copies them into its own ``summary.json`` (a user's output folder) so
  one file answers; ``repro figure`` never does, so re-running it leaves ``git status`` clean.
"""

from __future__ import annotations

import csv
import io
import resource
from pathlib import Path

import numpy as np

from repro.io import git_commit, write_json
from repro.rollout import Trace


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


WARMUP_STEPS = 5  # per episode: the first controller calls (allocation, caches) are not per-frame cost


def error_stats(traces: list[Trace]) -> dict:
    d = np.concatenate([t.distance_error[f] for t in traces for f in t.followers])
    a = np.rad2deg(np.concatenate([t.angle_error[f] for t in traces for f in t.followers]))
    return {
        "distance_error_mean_m": float(d.mean()),
        "distance_error_std_m": float(d.std()),
        "angle_error_mean_deg": float(a.mean()),
        "angle_error_std_deg": float(a.std()),
        "distance_error_max_m": float(d.max()),
    }


def command_stats(traces: list[Trace], control_hz: float) -> dict:
    """How smooth the commands are (issue 17), over every follower and episode.

    - ``command_rate_mean``: mean over steps of |dvx| + |dvy| + |dwz| between consecutive 0.1 s
      commands (m/s, m/s, rad/s; the per-axis means beside it);
    - ``command_smoothness_caps``: CAPS' FFT smoothness (Mysore et al., ICRA 2021),
      Sm = 2 / (n f_s) sum_i M_i f_i over the amplitude spectrum M of each command axis of each
      episode (mean removed), averaged over axes and episodes: the frequency-weighted mean amplitude;
      high-frequency chatter raises it, a steady or slowly varying command keeps it low."""
    rates, sm = [], []
    for t in traces:
        for f in t.followers:
            cmd = np.asarray(t.commands[f], float)
            if len(cmd) < 2:
                continue
            rates.append(np.abs(np.diff(cmd, axis=0)))
            spec = np.abs(np.fft.rfft(cmd - cmd.mean(0), axis=0)) / len(cmd)
            freqs = np.fft.rfftfreq(len(cmd), 1.0 / control_hz)
            sm.append(2.0 / (len(freqs) * control_hz) * (spec * freqs[:, None]).sum(0))
    if not rates:
        return {}
    r = np.concatenate(rates)
    return {
        "command_rate_mean": float(r.sum(1).mean()),
        "command_rate_vx": float(r[:, 0].mean()),
        "command_rate_vy": float(r[:, 1].mean()),
        "command_rate_wz": float(r[:, 2].mean()),
        "command_smoothness_caps": float(np.mean(sm)),
    }


def latency_stats(traces: list[Trace]) -> dict:
    """Per-frame controller latency, p50 / p99 in microseconds, warm-up steps excluded."""
    lat = (
        np.concatenate(
            [
                t.latency_ns[f][WARMUP_STEPS:] if len(t.latency_ns[f]) > 2 * WARMUP_STEPS else t.latency_ns[f]
                for t in traces
                for f in t.followers
            ]
        )
        / 1e3
    )
    return {"latency_p50_us": float(np.percentile(lat, 50)), "latency_p99_us": float(np.percentile(lat, 99))}


def summarize(traces: list[Trace], experiment: str, controller: str, config: dict, extra: dict | None = None) -> dict:
    """The deterministic summary: nothing here depends on the machine or its load."""
    out = {
        "controller": controller,
        "experiment": experiment,
        "episodes": len(traces),
        "seeds": [t.seed for t in traces],
        **error_stats(traces),
    }
    out.update(extra or {})
    out["config"] = config
    return out


def timing(traces: list[Trace], cpu_percent: float | None = None) -> dict:
    """The machine-specific numbers of a run (see the module docstring). Torch's thread count is
    reported only where torch is loaded: an ONNX-only evaluation never imports it."""
    import sys

    torch = sys.modules.get("torch")
    return {
        **latency_stats(traces),
        "peak_rss_mb": peak_rss_mb(),
        "cpu_percent": cpu_percent,
        "torch_threads": torch.get_num_threads() if torch else None,
        "torch_loaded": torch is not None,
        "commit": git_commit(),
    }


def steps_csv(traces: list[Trace]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(
        [
            "episode",
            "seed",
            "follower",
            "step",
            "time_s",
            "leader_x",
            "leader_y",
            "leader_theta",
            "follower_x",
            "follower_y",
            "follower_theta",
            "rel_x",
            "rel_y",
            "rel_theta",
            "distance_error_m",
            "angle_error_rad",
            "cmd_vx",
            "cmd_vy",
            "cmd_wz",
            "latency_us",
            "leader_mode",
        ]
    )
    for e, t in enumerate(traces):
        for f in t.followers:
            li, fi = t.names.index(t.leader_of[f]), t.names.index(f)
            n = len(t.times)
            for k in range(n):
                cmd = t.commands[f][k] if k < n - 1 else (np.nan,) * 3
                lat = t.latency_ns[f][k] / 1e3 if k < n - 1 else np.nan
                w.writerow(
                    [
                        e,
                        t.seed,
                        f,
                        k,
                        f"{t.times[k]:.3f}",
                        *(f"{v:.5f}" for v in t.poses[k, li]),
                        *(f"{v:.5f}" for v in t.poses[k, fi]),
                        *(f"{v:.5f}" for v in t.relative[f][k]),
                        f"{t.distance_error[f][k]:.5f}",
                        f"{t.angle_error[f][k]:.5f}",
                        *(f"{v:.4f}" for v in cmd),
                        f"{lat:.1f}",
                        t.leader_modes[k] if k < len(t.leader_modes) else "",
                    ]
                )
    return buf.getvalue()


def write_outputs(
    out_dir: Path,
    summary: dict,
    traces: list[Trace],
    timing_info: dict | None = None,
    timing_in_summary: bool = False,
    extra_files: dict | None = None,
) -> None:
    """Write summary.json, steps.csv (and timing.json, and ``extra_files``: name -> writer(path))
    as one set: into a temporary folder first, then moved into ``out_dir``; a failure leaves none."""
    from repro.io import staged_dir

    text = steps_csv(traces)
    with staged_dir(Path(out_dir)) as tmp:
        write_json({**summary, **timing_info} if (timing_in_summary and timing_info) else summary, tmp / "summary.json")
        (tmp / "steps.csv").write_text(text)
        if timing_info is not None:
            write_json(timing_info, tmp / "timing.json")
        for name, writer in (extra_files or {}).items():
            writer(tmp / name)
