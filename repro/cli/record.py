"""``repro record inspect | training | screenshot``: read, make and look at Rerun recordings."""

from __future__ import annotations

import math
from pathlib import Path

import typer
from rich.table import Table

from repro.cli.common import console, fail, guarded

app = typer.Typer(help="Inspect and screenshot Rerun recordings.", no_args_is_help=True)


@app.command("inspect")
@guarded
def record_inspect(
    path: Path = typer.Argument(..., help="A .rrd file."),
    verbose: bool = typer.Option(False, "--verbose", "-v", help="List every robot-model entity too."),
):
    """Print what a recording holds: entities, rows, timelines, duration, summary numbers."""
    import json as _json

    from repro.viz.inspect import inspect_recording, summarize_entities

    info = inspect_recording(path)
    try:
        robots = _json.loads(info["properties"].get("robots", "[]"))
    except (TypeError, ValueError):
        robots = []
    entities, models = (info["entities"], {}) if verbose else summarize_entities(info["entities"], robots)
    t = Table(title=str(path))
    t.add_column("entity")
    t.add_column("rows", justify="right")
    for ent, rows in sorted(entities.items()):
        t.add_row(ent, str(rows))
    console.print(t)
    if models:
        console.print(
            "robot models (URDF geometry, static and wheel transforms; --verbose lists them): "
            + ", ".join(f"{r} {n} entities / {k} rows" for r, (n, k) in models.items())
        )
    console.print(
        f"timelines: {', '.join(info['timelines'])}; steps: {info['steps']}; sim_time: {info['duration_s']:.2f} s"
    )
    for k, v in info["properties"].items():
        console.print(f"  {k}: {v}")
    for k, v in info["errors"].items():
        console.print(f"  {k}: mean {v['mean']:.4f}, max {v['max']:.4f} over {v['n']} samples")


@app.command("training")
@guarded
def record_training(
    log: Path = typer.Argument(..., help="A training log.jsonl."),
    output: Path = typer.Option(Path("training.rrd"), "-o", "--output", help=".rrd to write."),
):
    """Training curves (return, losses, alpha, steps/s, evaluations) from a log.jsonl as a recording."""
    from repro.viz.recording import write_training_recording

    info = write_training_recording(log, output)
    console.print(f"recording {info['path']} ({info['episodes']} episodes, {info['bytes'] / 1e3:.0f} kB)")


@app.command("screenshot")
@guarded
def record_screenshot(
    path: Path = typer.Argument(..., help="A .rrd file."),
    time_s: float | None = typer.Option(None, "--time", help="sim_time to show, in s."),
    output: Path = typer.Option(Path("shot.png"), "-o", "--output", help="PNG to write."),
    size: str = typer.Option("1600x900", help="Window size WxH."),
    settle: float = typer.Option(1.0, min=0.0, max=120.0, help="Seconds to let the viewer draw before the shot."),
):
    """Render a recording with the real Rerun viewer, headless, to a PNG."""
    from repro.viz.inspect import check_recording
    from repro.viz.screenshot import screenshot

    if time_s is not None and not math.isfinite(time_s):
        fail(f"--time: must be a finite number of seconds (got {time_s})")
    if not output.parent.is_dir():
        fail(f"{output}: -o: folder {output.parent} does not exist")
    if output.suffix.lower() != ".png":
        fail(f"{output}: -o: the screenshot is a PNG; name it *.png")
    if not (len(size.split("x")) == 2 and all(p.isdigit() and 0 < int(p) <= 8192 for p in size.split("x"))):
        fail(f"--size: expected WxH in pixels, e.g. 1600x900 (got {size!r})")
    check_recording(path)
    console.print(f"screenshot: {screenshot(path, output, time_s, size, settle_s=settle)}")
