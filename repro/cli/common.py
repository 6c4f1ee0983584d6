"""What every command file shares: the consoles, the one-line error path, input guards, options and
small printing helpers. Nothing heavy is imported here (``repro --help`` stays fast)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import NoReturn

import typer
from rich.console import Console
from rich.table import Table

from repro import registry
from repro.io import ReproError

console = Console()
err_console = Console(stderr=True)
EVALUABLE = " | ".join(registry.evaluable()) + " | onnx:FILE (an exported actor, repro export)"
TRAINABLE = " | ".join(registry.trainable())
SPEED_RANGE = (0.05, 3.0)  # m/s: leader max speeds an evaluation accepts


def fail(msg: str, code: int = 2) -> NoReturn:
    from rich.markup import escape

    # escaped: a message's own brackets ("pip install 'repro[ray]'", "[0, 1]") are text, not rich markup
    err_console.print(f"[red]error:[/red] {escape(msg)}", highlight=False, soft_wrap=True)
    raise typer.Exit(code)


def guarded(fn):
    """Turn our own error types (and OS errors such as a full disk) into one line and exit code 2."""
    import functools

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except ReproError as exc:
            fail(str(exc))
        except OSError as exc:
            where = f"{exc.filename}: " if getattr(exc, "filename", None) else ""
            fail(f"{where}{exc.strerror or exc}")

    return wrapper


def check_controller(name: str) -> None:
    from repro.control.onnx_policy import is_onnx, onnx_path  # numpy only: the CLI stays light

    if is_onnx(name):
        if not onnx_path(name).is_file():
            fail(f"--controller: {onnx_path(name)}: ONNX file not found (make one with `repro export`)")
        return
    if name not in registry.evaluable():
        fail(
            f"--controller: unknown controller {name!r}; choose one of {', '.join(registry.evaluable())}, or onnx:FILE"
        )


def check_speed(v: float, option: str = "--max-speed") -> float:
    lo, hi = SPEED_RANGE
    if not math.isfinite(v) or not lo <= v <= hi:
        fail(f"{option}: leader max speed must be a number in [{lo}, {hi}] m/s (got {v})")
    return v


def pin_threads() -> None:
    import torch

    torch.set_num_threads(1)


def csv_list(text: str, option: str) -> list[str]:
    items = [x.strip() for x in text.split(",") if x.strip()]
    if not items:
        fail(f"{option}: give a comma-separated list")
    return items


SERIAL = typer.Option(False, help="Run the jobs in this process instead of on Ray.")
WORKERS = typer.Option(2, help="Local Ray: CPUs (parallel jobs) to use.")
ADDRESS = typer.Option(None, help="An existing Ray cluster (HOST:PORT from `ray start --head`); default: local Ray.")


def runner_opts(serial: bool, workers: int, address: str | None) -> dict:
    if workers < 1:
        fail(f"--workers: at least 1 (got {workers})")
    from repro.experiments.sweep import check_reachable, ray_address

    if not serial:
        from repro.extras import require

        where = ray_address(address)
        require("ray", "--address" if where else "a Ray sweep (give --serial to run it here without Ray)")
        if where:
            check_reachable(where)  # one line within seconds, before any progress bar
    return {"runner": "serial" if serial else "ray", "workers": workers, "address": address}


def run_sweep(jobs, out: Path, opts: dict, title: str):
    from repro.experiments.sweep import run_jobs, unique_jobs
    from repro.io import folder_lock

    n = len(unique_jobs(jobs))
    with folder_lock(out, "sweep"), eval_progress(n, title) as bar:
        task = bar.add_task("jobs", total=n)
        return run_jobs(jobs, out, progress=lambda: bar.advance(task), **opts)


# the condition options of `repro eval random-motion|path`: the env runs them, the controller is not told
DELAY = typer.Option(
    None, help="Run under this communication delay in s, 0-5 (the controller keeps the config's figures)."
)
LOSS = typer.Option(None, help="Run under this packet loss, 0-0.99 (the controller keeps the config's figures).")
NOISE = typer.Option(
    None,
    help="Run under this pose noise sigma in m (the angle alike, in rad), 0-1 (the controller keeps the "
    "config's figures).",
)
MASS = typer.Option(
    None, help="Run with the follower's mass x this factor, 0.2-5 (the controller keeps the config's figures)."
)
DRIVE = typer.Option(None, help="Run with the follower's drive acceleration limit x this factor, 0.2-5.")
JITTER = typer.Option(
    None, help="Run with this std [s] of each packet's latency around the delay, 0-1 (normal, clipped at 0)."
)
BURST = typer.Option(
    None, help="Losses in bursts: the Gilbert-Elliott burst factor, 1-100 (1 = i.i.d.; --loss is the average)."
)
DELAY_STEP = typer.Option(None, help="T:S -- at T seconds the base delay becomes S seconds (network congestion).")
OUTLIERS = typer.Option(None, help="Run with this share of outlier measurements, 0-0.99 (an extra N(0, 0.2 m)).")


def link_options(jitter: float | None, burst: float | None, delay_step: str | None, outliers: float | None) -> dict:
    """Issue 39's link options as ``condition_configs``' ``link`` (``--delay-step T:S`` parsed; one-line errors)."""
    step = None
    if delay_step is not None:
        parts = delay_step.split(":")
        try:
            if len(parts) != 2:
                raise ValueError
            step = (float(parts[0]), float(parts[1]))
        except ValueError:
            fail(
                f"--delay-step: give T:S, seconds into the episode and the new delay in s, e.g. 10:0.4 "
                f"(got {delay_step!r})"
            )
        if not all(math.isfinite(x) for x in step):
            fail(f"--delay-step: T and S must be finite numbers (got {delay_step!r})")
    return {"jitter_s": jitter, "burst_len": burst, "delay_step": step, "outlier_share": outliers}


def print_summary(summary: dict, title: str) -> None:
    t = Table(title=title)
    t.add_column("metric")
    t.add_column("value", justify="right")
    for k, v in summary.items():
        if k in ("config", "per_follower", "seeds", "leader_modes"):
            continue
        t.add_row(k, f"{v:.4g}" if isinstance(v, float) else str(v))
    console.print(t)


def eval_progress(total: int, label: str):
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    return Progress(
        TextColumn(f"[bold]{label}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
        console=err_console,
        transient=True,
    )


def write_eval(out: Path, summary: dict, traces, timing: dict) -> None:
    from repro.experiments.summary import write_outputs

    write_outputs(out, summary, traces, timing, timing_in_summary=True)


def record_trace(trace, path: Path, env_cfg, spawn: bool, extra: dict | None = None) -> None:
    from repro.viz.recording import write_recording

    info = write_recording(trace, path, env_cfg, extra)
    console.print(
        f"recording {info['path']} ({info['bytes'] / 1e6:.2f} MB, {info['seconds']:.2f} s); open it with: "
        f"rerun {info['path']}"
    )
    if spawn:
        import subprocess

        subprocess.Popen(["rerun", str(path)])


def formation_controllers(names: list[str], form, source) -> list[str]:
    """A ``--controllers`` list without those that need the root's broadcast when ``form`` gives none (said once)."""
    from repro.control.onnx_policy import is_onnx

    heard = {form.edge_topology(e.follower) for e in form.edges}
    skipped = [
        c
        for c in names
        if not is_onnx(c) and registry.get(c).topology == "leader_predecessor" and "leader_predecessor" not in heard
    ]
    if skipped:
        console.print(
            f"skipped (need topology leader_predecessor; {source} gives {', '.join(sorted(heard))}): "
            f"{', '.join(skipped)}"
        )
    return [c for c in names if c not in skipped]
