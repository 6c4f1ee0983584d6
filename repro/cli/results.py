"""``repro figure | bench | report | world``: the paper's figures, the cost tables, the results pages, the world."""

from __future__ import annotations

import time
from pathlib import Path

import typer
from rich.table import Table

from repro import registry
from repro.cli.common import check_speed, console, fail, guarded
from repro.config import CONFIG_DIR, PAPER, load_env_config

world_app = typer.Typer(help="Inspect the SAPIEN world.", no_args_is_help=True)


@world_app.command("info")
@guarded
def world_info(
    config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config (YAML)."),
    steps: int = typer.Option(200, help="Control steps to time."),
):
    """Load the world from config; print robots, joints, limits and a few steps' timing."""
    import numpy as np

    from repro.sim.world import World

    cfg = load_env_config(config)
    world = World(cfg, ["leader", "follower"])
    t = Table(title=f"SAPIEN world from {config}")
    for col in ("robot", "mass kg", "yaw inertia kg m2", "joints"):
        t.add_column(col)
    for r in world.robots:
        t.add_row(
            r.name,
            f"{r.mass:.2f}",
            f"{r.yaw_inertia:.3f}",
            ", ".join(j.get_name() for j in r.articulation.get_active_joints()),
        )
    console.print(t)
    rc, wc = cfg.robot, cfg.world
    console.print(
        f"wheel radius {rc.wheel_radius} m, lx {rc.half_length} m, ly {rc.half_width} m, wheel limit "
        f"{rc.max_wheel_speed} rad/s"
    )
    console.print(
        f"command limits vx [{rc.vx.low}, {rc.vx.high}] m/s, vy [{rc.vy.low}, {rc.vy.high}] m/s, wz "
        f"[{rc.wz.low}, {rc.wz.high}] rad/s"
    )
    console.print(
        f"accel limits {rc.max_linear_accel} m/s^2, {rc.max_angular_accel} rad/s^2; control {wc.control_hz} Hz "
        f"x {wc.substeps} substeps; floor {2 * wc.floor_half_size:.0f} m square"
    )
    world.reset(np.array([[0, 0, 0], [-2, 0, 0]]))
    world.set_command(0, [1.0, 0, 0.2])
    world.set_command(1, [1.0, 0.2, 0])
    t0 = time.perf_counter()
    for _ in range(steps):
        world.step()
    dt = time.perf_counter() - t0
    console.print(f"{steps} control steps in {dt * 1e3:.1f} ms: {steps / dt:.0f} control steps/s (2 robots)")


@guarded
def figure_cmd(
    which: str = typer.Argument(
        ...,
        help="fig6 | fig7 | fig7-forms (the V by the newer entries) | fig8 | fig9 | fig8-forms (the other learned "
        "forms) | strings (the long columns, issue 18)",
    ),
    out: Path = typer.Option(Path("results"), help="Output folder."),
    episodes: int = typer.Option(10, min=1, help="Episodes per speed and controller (fig8/fig9)."),
    seed: int = typer.Option(0, min=0, help="First seed (same for every controller, >= 0)."),
    speeds: str | None = typer.Option(None, help="Comma-separated speeds (default 0.4,0.5,...,1.5)."),
    workers: int | None = typer.Option(None, min=1, help="Parallel worker processes (default: CPU count)."),
    record: bool = typer.Option(True, help="Save Rerun recordings next to the figures."),
    force: bool = typer.Option(False, help="Re-run cached random-motion runs."),
    env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
):
    """Regenerate one of the paper's figures (PNG + table) from the shipped controllers."""
    from repro import paper

    t0 = time.perf_counter()
    if which == "fig6":
        png = paper.figure6(out)
    elif which == "fig7":
        png = paper.figure7(out, seed=seed, env_path=env_config, workers=workers, record=record)[0]
    elif which == "fig7-forms":
        png = paper.figure7_forms(out, seed=seed, env_path=env_config, workers=workers, record=record)
    elif which in ("fig8", "fig9", "fig8-forms"):
        try:
            sp = tuple(float(x) for x in speeds.split(",")) if speeds else paper.FIG8_SPEEDS
        except ValueError:
            fail(f"--speeds: expected comma-separated numbers, got {speeds!r}")
        for v in sp:
            check_speed(v, "--speeds")
        fn = {"fig8": paper.figure8, "fig9": paper.figure9, "fig8-forms": paper.figure8_forms}[which]
        png = fn(
            out,
            episodes=episodes,
            seed=seed,
            speeds=sp,
            env_path=env_config,
            workers=workers,
            record=record,
            force=force,
        )
    elif which == "strings":
        from repro.experiments import strings

        png = strings.figure(out, load_env_config(env_config))
        if png is None:
            fail(f"no column results under {out}/formations: run ./reproduce.sh formations")
    else:
        fail(f"unknown figure {which!r}; choose one of fig6, fig7, fig7-forms, fig8, fig9, fig8-forms, strings")
    console.print(f"{which}: {png} (and its table) in {time.perf_counter() - t0:.0f} s; recordings under {out}")


@guarded
def bench_cmd(
    out: Path = typer.Option(Path("results/bench.json"), help="Where to write the per-frame cost table."),
    episodes: int = typer.Option(3, min=1, help="Episodes per controller."),
    max_speed: float = typer.Option(1.0, help="Leader max speed in m/s, 0.05-3."),
    train_steps: int = typer.Option(
        0, min=0, help="Instead: time `repro train rsac --steps N` end to end (e.g. 20000) and write --train-out."
    ),
    train_out: Path = typer.Option(Path("results/throughput.json"), help="Where --train-steps writes its timing."),
    controller: str = typer.Option(
        registry.DEFAULT_CONTROLLER,
        help="With --train-steps: the trainable entry to time (" + " | ".join(registry.trainable()) + ").",
    ),
    profile: bool = typer.Option(
        False,
        help="Instead: profile the shipped RSAC's gradient step (torch.profiler, one thread) and write --profile-out.",
    ),
    profile_out: Path = typer.Option(Path("results/profile.json"), help="Where --profile writes its table."),
):
    """Per-frame cost (paper 4.2): controller latency p50/p99, peak memory, CPU, per controller."""
    from repro.experiments.cost import ONNX_PREFIX, measure_costs, time_training
    from repro.io import write_json

    check_speed(max_speed)
    if profile:
        from repro.experiments.cost import compiled_update, profile_gradient_step, two_core_scaling

        config = str(registry.get(registry.DEFAULT_CONTROLLER).train_path)
        res = profile_gradient_step(config)
        res["scaling"] = sc = two_core_scaling(config)
        res["compiled"] = cu = compiled_update(config)
        write_json(res, profile_out)
        for k, v in res["groups_ms"].items():
            console.print(f"{k:55s} {v:6.2f} ms")
        console.print(
            f"gradient step {res['wall_ms_per_update_profiled']:.1f} ms (profiled; load average before "
            f"{res['load_average_before']:.2f}; {res['cpu']}); 1 / 2 threads {sc['update_ms']['1']:.1f} / "
            f"{sc['update_ms']['2']:.1f} ms; floor for {sc['train_steps']} env steps on two cores "
            f"{sc['floor_two_cores_s']:.0f} s; torch.compile {cu['eager_ms']:.1f} -> {cu['compiled_ms']:.1f} ms "
            f"(compiling {cu['compile_s']:.0f} s); written {profile_out}"
        )
        return
    if train_steps:
        if controller not in registry.trainable():
            fail(f"--controller: {controller!r} is not trainable; choose one of {', '.join(registry.trainable())}")
        res = time_training(controller, train_steps)
        write_json(res, train_out)
        console.print(
            f"repro train {controller} --steps {train_steps}: {res['wall_s']:.0f} s -> 1M env steps in "
            f"~{res['min_per_1m_steps']:.0f} min (load average before: {res['load_average_before']:.2f}); "
            f"written {train_out}"
        )
        return
    res = measure_costs(load_env_config(), episodes, max_speed)
    write_json(res, out)
    t = Table(title="per-frame cost (observation in -> action out)")
    for c in ("controller", "p50 [us]", "p99 [us]", "peak RSS [MB]", "CPU [%]"):
        t.add_column(c)
    for name, r in res["controllers"].items():
        t.add_row(
            name,
            f"{r['latency_p50_us']:.0f}",
            f"{r['latency_p99_us']:.0f}",
            f"{r['peak_rss_mb']:.0f}",
            f"{r['cpu_percent']:.0f}",
        )
    console.print(t)
    ctl, onnx, torch_ = res["controllers"], ONNX_PREFIX + registry.DEFAULT_CONTROLLER, registry.DEFAULT_CONTROLLER
    if onnx in ctl and torch_ in ctl:
        console.print(
            f"ONNX / torch {torch_} p50: {ctl[onnx]['latency_p50_us'] / ctl[torch_]['latency_p50_us']:.2f} "
            "(bar <= 0.25)"
        )
    p = PAPER["cost"]
    console.print(
        f"paper ({p['setup']}): {p['per_frame_ms']} ms per frame, ~{p['memory_gb']} GB, {p['cpu_percent']} % CPU; "
        f"written {out}"
    )


@guarded
def report_cmd(
    results: Path = typer.Option(Path("results"), help="Results folder."),
    checkpoints: Path = typer.Option(Path("checkpoints"), help="Checkpoints folder."),
):
    """Collect every number into results/report.md and render RESULTS.md from docs/RESULTS.md.j2 (Jinja2)."""
    from repro.io import REPO_ROOT
    from repro.report import update_readme, write_report, write_results_page
    from repro.report.render import DIAGNOSIS_TEMPLATE, RESULTS_TEMPLATE

    console.print(f"report: {write_report(results, checkpoints)}")
    page = write_results_page(RESULTS_TEMPLATE, REPO_ROOT / "RESULTS.md", results, checkpoints)
    write_results_page(DIAGNOSIS_TEMPLATE, REPO_ROOT / "docs" / "diagnosis.md", results, checkpoints)
    update_readme(REPO_ROOT / "README.md", results, checkpoints)
    console.print(f"results page: {page}; README results block updated")
