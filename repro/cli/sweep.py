"""``repro sweep eval | train | robustness``: independent jobs on Ray (local by default)."""

from __future__ import annotations

from pathlib import Path

import typer

from repro import registry
from repro.cli.common import (
    ADDRESS,
    SERIAL,
    TRAINABLE,
    WORKERS,
    check_controller,
    check_speed,
    console,
    csv_list,
    fail,
    guarded,
    run_sweep,
    runner_opts,
)
from repro.config import CONFIG_DIR, load_env_config, load_train_config

app = typer.Typer(
    help="Sweeps as independent jobs on Ray (local by default, --address for a cluster); "
    "finished jobs are skipped, interrupted sweeps resume.",
    no_args_is_help=True,
)


@app.command("eval")
@guarded
def sweep_eval(
    controllers: str = typer.Option(registry.DEFAULT_SWEEP_CONTROLLER, help="Comma-separated controllers."),
    speeds: str = typer.Option("1.0", help="Comma-separated leader max speeds in m/s."),
    episodes: int = typer.Option(10, min=1, help="Episodes per job (seeds seed, seed+1, ...)."),
    seed: int = typer.Option(0, min=0, help="First seed."),
    env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
    out: Path = typer.Option(Path("out/sweep_eval"), help="Sweep folder (jobs/<key>/summary.json)."),
    serial: bool = SERIAL,
    workers: int = WORKERS,
    address: str | None = ADDRESS,
):
    """Evaluate controllers x speeds (the Fig. 8 protocol), one job each."""
    from repro.experiments.sweep import eval_job, job_dir

    names = csv_list(controllers, "--controllers")
    for c in names:
        check_controller(c)
    try:
        vs = [check_speed(float(v), "--speeds") for v in csv_list(speeds, "--speeds")]
    except ValueError:
        fail(f"--speeds: comma-separated numbers (got {speeds!r})")
    env_cfg = load_env_config(env_config)
    jobs = [eval_job(c, env_cfg, v, episodes, seed) for c in names for v in vs]
    res = run_sweep(jobs, out, runner_opts(serial, workers, address), "eval jobs")
    for j, s in zip(jobs, res, strict=True):
        console.print(
            f"{j['controller']} @ {j['max_speed']} m/s: {s['distance_error_mean_m']:.4f} m, "
            f"{s['angle_error_mean_deg']:.2f} deg ({job_dir(out, j)})"
        )


@app.command("train")
@guarded
def sweep_train(
    names: str = typer.Option(registry.DEFAULT_CONTROLLER, help=f"Comma-separated: {TRAINABLE}."),
    seeds: str = typer.Option("0,1,2", help="Comma-separated seeds."),
    config: Path | None = typer.Option(None, help="Training config for every name (default: each registry config)."),
    steps: int | None = typer.Option(None, min=1, help="Override the env-step budget."),
    env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
    out: Path = typer.Option(Path("out/sweep_train"), help="Sweep folder: runs in OUT/runs/<name>/seed<k>."),
    serial: bool = SERIAL,
    workers: int = WORKERS,
    address: str | None = ADDRESS,
):
    """Train names x seeds, one job each (RSAC and SAC-MLP; a killed sweep resumes every run)."""
    from repro.config import parse_model
    from repro.experiments.sweep import train_job

    env_cfg = load_env_config(env_config)
    jobs = []
    try:
        seed_list = [int(x) for x in csv_list(seeds, "--seeds")]
    except ValueError:
        fail(f"--seeds: comma-separated integers (got {seeds!r})")
    if any(x < 0 for x in seed_list):
        fail(f"--seeds: seeds must be >= 0 (got {seeds})")
    for n in csv_list(names, "--names"):
        if n not in registry.trainable() or not registry.get(n).learned:
            fail(
                f"--names: {n!r} is not one of {', '.join(x for x in registry.trainable() if registry.get(x).learned)}"
            )
        path = config or (registry.get(n).train_path)
        cfg = load_train_config(path)
        if steps:
            cfg = parse_model(
                type(cfg),
                {**cfg.model_dump(), "total_steps": steps, "eval_every_steps": min(cfg.eval_every_steps, steps)},
                path,
            )
        jobs += [train_job(n, cfg, env_cfg, s, str(Path(out) / "runs" / n / f"seed{s}")) for s in seed_list]
    res = run_sweep(jobs, out, runner_opts(serial, workers, address), "training jobs")
    for s in res:
        console.print(
            f"{s['name']} seed {s['seed']}: {s['env_steps']} steps, final eval {s['final_eval']} ({s['out_dir']})"
        )


@app.command("robustness")
@guarded
def sweep_robustness(
    controllers: str | None = typer.Option(
        None, help="Comma-separated (default: every shipped controller + pid_tuned + pid_observer)."
    ),
    episodes: int = typer.Option(10, min=1, help="Episodes per point (seeds seed, seed+1, ...)."),
    seed: int = typer.Option(0, min=0, help="First seed."),
    quick: bool = typer.Option(False, help="Only the end points of each axis (a smoke run)."),
    weight_seeds: str = typer.Option(
        "0",
        help="Comma-separated weight seeds of each trained controller "
        "(checkpoints/NAME/seedN), or 'shipped' for the seeds each one "
        "ships; the tables show the median over them.",
    ),
    record: bool = typer.Option(True, help="One comparison recording per extreme point."),
    env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config (the paper's setting)."),
    out: Path = typer.Option(Path("results/robustness"), help="Output folder."),
    serial: bool = SERIAL,
    workers: int = WORKERS,
    address: str | None = ADDRESS,
):
    """Delay, packet loss, pose noise, leader speed (one at a time) and delay x loss: figures, tables, recordings."""
    from repro.experiments import robustness as R
    from repro.io import atomic_write_text, write_json

    names = csv_list(controllers, "--controllers") if controllers else R.controllers()
    for c in names:
        check_controller(c)
    env_cfg = load_env_config(env_config)
    items = csv_list(weight_seeds, "--weight-seeds")
    if items != ["shipped"] and not all(x.isdigit() for x in items):
        fail(f"--weight-seeds: seeds are whole numbers >= 0, comma-separated, or 'shipped' (got {weight_seeds!r})")
    seeds = None if items == ["shipped"] else sorted({int(x) for x in items})
    jobs = R.build_jobs(env_cfg, names, episodes, seed, quick, seeds, network_extra=controllers is None)
    res = run_sweep(jobs, out, runner_opts(serial, workers, address), "robustness jobs")
    rows = R.collect(jobs, res)
    med = R.median_rows(rows)
    from repro.experiments.sweep import prune

    prune(out, jobs)  # results of older weights or settings no longer shown
    write_json(
        {
            "controllers": names,
            "episodes": episodes,
            "seed": seed,
            "quick": quick,
            "weight_seeds": seeds if seeds is not None else "shipped",
            "controller_assumes": "the nominal config ("
            + str(env_config)
            + "); only pid_observer_oracle is built from "
            "each point's true condition",
            "rows": rows,
            "median_rows": med,
            "network_controllers": [c for c in R.network_controllers() if any(r["controller"] == c for r in rows)],
            "degradation": R.degradation(med, names),
        },
        out / "robustness.json",
    )
    md = R.tables_md(R.stationary(med), names) + "\n\n## Network axes (issue 39)\n\n" + R.network_tables_md(med)
    atomic_write_text(out / "robustness.md", md)
    R.figures(med, names, out)
    if record:
        R.record_extremes(env_cfg, names, out, seed)
    console.print(md.split("**degradation**")[-1])
    console.print(f"outputs in {out}: robustness_axes.png, robustness_delay_loss.png, robustness.md, robustness.json")
