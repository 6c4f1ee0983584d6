"""``repro eval ...``: evaluate controllers (Fig. 7, 8, 9, formations, your own leader paths, under a condition)."""

from __future__ import annotations

from pathlib import Path

import typer

from repro import registry
from repro.cli.common import (
    EVALUABLE,
    check_controller,
    console,
    eval_progress,
    fail,
    formation_controllers,
    guarded,
    pin_threads,
    print_summary,
    record_trace,
    write_eval,
)
from repro.config import CONFIG_DIR, load_env_config

# --delay --loss --noise --mass-scale --accel-limit-scale (None: the config's figure)
Condition = tuple[float | None, float | None, float | None, float | None, float | None]

app = typer.Typer(help="Evaluate controllers (Fig. 7, 8, 9; your own leader paths).", no_args_is_help=True)


@app.command("v-shape")
@guarded
def eval_v_shape(
    controller: str = typer.Option(registry.DEFAULT_CONTROLLER, help=EVALUABLE),
    record: Path | None = typer.Option(None, help="Write a Rerun recording (.rrd) here."),
    seed: int = typer.Option(0, min=0, help="Seed (sensor noise, >= 0)."),
    out: Path = typer.Option(Path("out/v_shape"), help="Folder for summary.json and steps.csv."),
    formation: Path = typer.Option(CONFIG_DIR / "formations" / "v_shape.yaml", help="Formation config."),
    leader: Path | None = typer.Option(None, help="Leader path CSV (t,x,y[,yaw]) instead of the formation's."),
    env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
    checkpoint: Path | None = typer.Option(None, help="Policy folder (default checkpoints/CONTROLLER/seed0)."),
    spawn: bool = typer.Option(False, help="Also open the Rerun viewer (needs a display)."),
):
    """Fig. 7: five robots form a V; each follower sees only its own leader."""
    from repro.config import load_formation_config
    from repro.experiments.v_shape import run_v_shape
    from repro.io import folder_lock

    check_controller(controller)
    env_cfg = load_env_config(env_config)
    form = load_formation_config(formation)
    motion = None
    if leader is not None:
        from repro.sim.leader import load_waypoints_csv

        motion = load_waypoints_csv(leader)
    with folder_lock(out, "evaluation"):
        trace, summary, timing = run_v_shape(
            controller, env_cfg, form, seed, checkpoint, source=str(formation), leader_motion=motion
        )
        write_eval(out, summary, [trace], timing)
        if record:
            record_trace(trace, record, env_cfg, spawn)
    print_summary({**summary, **timing}, f"V shape - {controller}")
    console.print(f"outputs in {out}")


@app.command("formation")
@guarded
def eval_formation(
    formation: Path = typer.Option(..., help="Formation config: any tree of up to 100 robots (YAML)."),
    controller: str = typer.Option(registry.DEFAULT_FORMATION_CONTROLLER, help=EVALUABLE),
    controllers: str | None = typer.Option(
        None,
        help="Comma-separated controllers (overrides --controller); outputs per controller under OUT/<controller>/.",
    ),
    seed: int = typer.Option(0, min=0, help="Seed of the first episode (sensor noise, >= 0)."),
    episodes: int = typer.Option(1, min=1, max=100, help="Episodes, seeds SEED, SEED+1, ... (1-100)."),
    record: Path | None = typer.Option(None, help="Recording of the (first) controller's first episode (.rrd)."),
    out: Path = typer.Option(Path("out/formation"), help="Folder for summary.json, steps.csv, formation.png."),
    env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
    checkpoint: Path | None = typer.Option(None, help="Policy folder (one controller only)."),
):
    """Any formation: per-follower errors, error vs depth and the last-over-first ratio (string stability)."""
    from repro.config import load_formation_config
    from repro.experiments.formation import folder_summaries, run_formation
    from repro.io import folder_lock
    from repro.viz.figures import formation_figure

    names = [c.strip() for c in controllers.split(",") if c.strip()] if controllers else [controller]
    for c in names:
        check_controller(c)
    if checkpoint is not None and len(names) > 1:
        fail("--checkpoint: give one controller with --controller")
    env_cfg = load_env_config(env_config)
    form = load_formation_config(formation)
    nested = len(names) > 1  # outputs per controller under OUT/<controller>/, as asked, even if some are skipped
    names = formation_controllers(names, form, formation) if nested else names
    traces, summaries = {}, {}
    with folder_lock(out, "evaluation"):
        with eval_progress(len(names), "formation runs") as bar:
            task = bar.add_task("controllers", total=len(names))
            for c in names:
                runs, summary, timing = run_formation(
                    c, env_cfg, form, seed, checkpoint, source=str(formation), episodes=episodes
                )
                write_eval(out / c if nested else out, summary, runs, timing)
                traces[c], summaries[c] = runs[0], summary
                bar.advance(task)
        drawn = folder_summaries(out, summaries) if nested else summaries  # (c) also the folder's earlier controllers
        formation_figure(traces, drawn, out / "formation.png", f"{form.name}: {len(form.robots)} robots")
        if record:
            record_trace(traces[names[0]], record, form.world_of(env_cfg), False)
    for c in names:
        ss = summaries[c]["string_stability"]
        lost = sum(len(x) for x in summaries[c]["lost_followers"])
        console.print(
            f"{form.name} {c}: mean {summaries[c]['distance_error_mean_m']:.3f} m; depth 1 -> {ss['max_depth']}: "
            f"last/first mean {ss['last_over_first_mean']:.2f}, peak {ss['last_over_first_peak']:.2f}; "
            f"lost followers {lost} over {episodes} episode(s)"
        )
    console.print(f"outputs in {out}")


@app.command("formation-cost")
@guarded
def eval_formation_cost(
    controller: str = typer.Option(registry.DEFAULT_FORMATION_CONTROLLER, help=EVALUABLE),
    sizes: str = typer.Option("2,5,10,20,35,50,75,100", help="Robot counts (2-100)."),
    out: Path = typer.Option(Path("results/formations/cost"), help="Folder for cost.json/.md/.png."),
):
    """Cost per control step against the number of robots (1 core, 1 thread): a table and a plot."""
    from repro.experiments.formation import MAX_ROBOTS, cost_table_md, cost_vs_robots
    from repro.io import atomic_write_text, write_json
    from repro.viz.figures import cost_figure

    check_controller(controller)
    try:
        ns = [int(x) for x in sizes.split(",")]
    except ValueError:
        fail(f"--sizes: comma-separated integers, e.g. 2,5,10 (got {sizes!r})")
    if not ns or any(not 2 <= n <= MAX_ROBOTS for n in ns):
        fail(f"--sizes: each robot count must be in [2, {MAX_ROBOTS}] (got {sizes})")
    pin_threads()
    rows = cost_vs_robots(controller, load_env_config(), tuple(ns))
    write_json(
        {"controller": controller, "rows": rows, "note": "one process, one thread; wall time per 100 ms control step"},
        out / "cost.json",
    )
    md = cost_table_md(rows)
    atomic_write_text(out / "cost.md", md)
    cost_figure(rows, out / "cost.png", controller)
    console.print(md)
    console.print(f"outputs in {out}")
