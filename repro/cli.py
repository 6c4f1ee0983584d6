"""The ``repro`` command line. Thin: parse, check, call a library function, print.

Heavy libraries (torch, SAPIEN, Rerun, matplotlib) load inside the commands, so ``--help`` and
bad-input errors answer at once. Every error a user can cause is a ``ReproError`` (or a bad
option value): one line on stderr, exit code 2, nothing half-written.
"""
from __future__ import annotations

import math
import shlex
import sys
import time
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.table import Table

from repro import registry
from repro.config import CONFIG_DIR, REPO_ROOT, load_env_config, load_train_config
from repro.io import ReproError

app = typer.Typer(help="Reproduce Li et al. 2024 (recurrent SAC leader-follower formation) in SAPIEN + Rerun.",
                  no_args_is_help=True, add_completion=False, pretty_exceptions_enable=False)
world_app = typer.Typer(help="Inspect the SAPIEN world.", no_args_is_help=True)
eval_app = typer.Typer(help="Evaluate controllers (Fig. 7, 8, 9; your own leader paths).", no_args_is_help=True)
record_app = typer.Typer(help="Inspect and screenshot Rerun recordings.", no_args_is_help=True)
app.add_typer(world_app, name="world")
app.add_typer(eval_app, name="eval")
app.add_typer(record_app, name="record")
sweep_app = typer.Typer(help="Sweeps as independent jobs on Ray (local by default, --address for a cluster); "
                             "finished jobs are skipped, interrupted sweeps resume.", no_args_is_help=True)
app.add_typer(sweep_app, name="sweep")
console = Console()
err_console = Console(stderr=True)
EVALUABLE = " | ".join(registry.evaluable()) + " | onnx:FILE (an exported actor, repro export)"
TRAINABLE = " | ".join(registry.trainable())
SPEED_RANGE = (0.05, 3.0)  # m/s: leader max speeds an evaluation accepts


def fail(msg: str, code: int = 2) -> None:
    err_console.print(f"[red]error:[/red] {msg}", highlight=False, soft_wrap=True)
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
        fail(f"--controller: unknown controller {name!r}; choose one of {', '.join(registry.evaluable())}, "
             f"or onnx:FILE")


def check_speed(v: float, option: str = "--max-speed") -> float:
    lo, hi = SPEED_RANGE
    if not math.isfinite(v) or not lo <= v <= hi:
        fail(f"{option}: leader max speed must be a number in [{lo}, {hi}] m/s (got {v})")
    return v


def _pin_threads() -> None:
    import torch
    torch.set_num_threads(1)


@world_app.command("info")
@guarded
def world_info(config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config (YAML)."),
               steps: int = typer.Option(200, help="Control steps to time.")):
    """Load the world from config; print robots, joints, limits and a few steps' timing."""
    import numpy as np

    from repro.sim.world import World
    cfg = load_env_config(config)
    world = World(cfg, ["leader", "follower"])
    t = Table(title=f"SAPIEN world from {config}")
    for col in ("robot", "mass kg", "yaw inertia kg m2", "joints"):
        t.add_column(col)
    for r in world.robots:
        t.add_row(r.name, f"{r.mass:.2f}", f"{r.yaw_inertia:.3f}", ", ".join(j.get_name() for j in r.articulation.get_active_joints()))
    console.print(t)
    rc, wc = cfg.robot, cfg.world
    console.print(f"wheel radius {rc.wheel_radius} m, lx {rc.half_length} m, ly {rc.half_width} m, wheel limit {rc.max_wheel_speed} rad/s")
    console.print(f"command limits vx [{rc.vx.low}, {rc.vx.high}] m/s, vy [{rc.vy.low}, {rc.vy.high}] m/s, wz [{rc.wz.low}, {rc.wz.high}] rad/s")
    console.print(f"accel limits {rc.max_linear_accel} m/s^2, {rc.max_angular_accel} rad/s^2; control {wc.control_hz} Hz x {wc.substeps} substeps; floor {2*wc.floor_half_size:.0f} m square")
    world.reset(np.array([[0, 0, 0], [-2, 0, 0]]))
    world.set_command(0, [1.0, 0, 0.2])
    world.set_command(1, [1.0, 0.2, 0])
    t0 = time.perf_counter()
    for _ in range(steps):
        world.step()
    dt = time.perf_counter() - t0
    console.print(f"{steps} control steps in {dt*1e3:.1f} ms: {steps/dt:.0f} control steps/s (2 robots)")


@app.command("train")
@guarded
def train_cmd(name: str = typer.Argument(..., help=f"What to train: {TRAINABLE}."),
              config: Optional[Path] = typer.Option(None, help="Training config; default: the registry's config of NAME."),
              env_config: Optional[Path] = typer.Option(None, help="Environment config; default: the training config's "
                                                        "env: (configs/env.yaml if none)."),
              seed: int = typer.Option(0, min=0, help="Seed (>= 0)."),
              out: Optional[Path] = typer.Option(None, help="Output folder; default runs/NAME/seedN."),
              resume: bool = typer.Option(False, help="Continue a killed run from out/resume.pt."),
              force: bool = typer.Option(False, help="Overwrite a run already in --out."),
              steps: Optional[int] = typer.Option(None, min=1, help="Override the env-step budget (>= 1; smoke runs)."),
              threads: Optional[int] = typer.Option(None, min=1, max=64,
                                                    help="Override the config's torch_threads (1 when two trainings share 2 cores)."),
              progress: bool = typer.Option(True, help="Show a progress bar."),
              record: Optional[Path] = typer.Option(None, help="Also write the training curves to this .rrd.")):
    """Train a controller with motion-augmented episodes; writes weights, log and provenance."""
    from repro.config import parse_model
    if name not in registry.trainable():
        fail(f"unknown algorithm {name!r}; choose one of {', '.join(registry.trainable())}")
    spec = registry.get(name)
    path = config or (CONFIG_DIR.parent / spec.train_config)
    cfg = load_train_config(path)
    if cfg.algo != spec.algo:
        fail(f"{path}: algo: is {cfg.algo!r} but {name} trains with {spec.algo!r}")
    if steps is not None:
        cfg = parse_model(type(cfg), {**cfg.model_dump(), "total_steps": steps,
                                      "eval_every_steps": min(cfg.eval_every_steps, steps)}, f"{path} (with --steps)")
    if threads is not None:
        cfg = cfg.model_copy(update={"torch_threads": threads})
    env_cfg = load_env_config(env_config or (CONFIG_DIR.parent / cfg.env if cfg.env else CONFIG_DIR / "env.yaml"))
    out = out or Path("runs") / name / f"seed{seed}"
    command = "repro " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    if spec.kind == "policy":
        from repro.learn.train import train
        res = train(cfg, env_cfg, seed, out, resume=resume, progress=progress, command=command, force=force)
    else:
        from repro.learn.sb3_baselines import train_sb3
        from repro.learn.train import check_out_dir
        check_out_dir(out, resume=False, force=force)
        res = train_sb3(cfg, env_cfg, seed, out, progress=progress, command=command)
    if record:
        from repro.viz.recording import write_training_recording
        write_training_recording(out / "log.jsonl", record)
    console.print(f"trained {name} seed {seed}: {res.env_steps} env steps in {res.wall_time_s/60:.1f} min; "
                  f"final eval {res.final_eval}; outputs in {out}")


@app.command("check")
@guarded
def check_cmd(task: str = typer.Argument(..., help="pendulum-p (only cos, sin observed) | pendulum-v (only the velocity)."),
              algo: str = typer.Option("rsac", help="rsac | rsac_critic_prev_action | sac, or a registry RSAC variant."),
              seed: int = typer.Option(0, min=0, help="Seed (>= 0)."),
              steps: Optional[int] = typer.Option(None, min=1, help="Env steps (default: the config's, 50k)."),
              config: Path = typer.Option(CONFIG_DIR / "checks" / "pendulum.yaml", help="The check's learner config."),
              eval_every: int = typer.Option(5000, min=1, help="Evaluate every N env steps."),
              eval_episodes: int = typer.Option(10, min=1, help="Deterministic evaluation episodes."),
              out: Path = typer.Option(Path("out/check"), help="Folder for summary.json and learning_curve.png."),
              progress: bool = typer.Option(True, help="Show a progress bar.")):
    """Learner check: the formation learner's code on Pendulum-v1 behind an observation mask (a standard POMDP)."""
    from repro.learn.pomdp_check import ALGOS, TASKS, run_check
    if task not in TASKS:
        fail(f"unknown task {task!r}; choose one of {', '.join(TASKS)}")
    if algo not in ALGOS:
        fail(f"--algo: unknown {algo!r}; choose one of {', '.join(ALGOS)}")
    s = run_check(task, algo, load_train_config(config), seed, out, steps, eval_every, eval_episodes, progress)
    from repro.viz.figures import learning_curve
    learning_curve(s, Path(out) / "learning_curve.png")
    console.print(f"{task} {algo} seed {seed}: final eval return {s['final_eval_return']:.0f} after {s['env_steps']} steps "
                  f"(bar >= -300; random ~ -1,200); {out}/summary.json, learning_curve.png")


def _runner_opts(serial: bool, workers: int, address: Optional[str]) -> dict:
    if workers < 1:
        fail(f"--workers: at least 1 (got {workers})")
    return {"runner": "serial" if serial else "ray", "workers": workers, "address": address}


def _run_sweep(jobs, out: Path, opts: dict, title: str):
    from repro.experiments.sweep import run_jobs, unique_jobs
    from repro.io import folder_lock
    n = len(unique_jobs(jobs))
    with folder_lock(out, "sweep"):
        with _eval_progress(n, title) as bar:
            task = bar.add_task("jobs", total=n)
            return run_jobs(jobs, out, progress=lambda: bar.advance(task), **opts)


def _csv(text: str, option: str) -> list[str]:
    items = [x.strip() for x in text.split(",") if x.strip()]
    if not items:
        fail(f"{option}: give a comma-separated list")
    return items


SERIAL = typer.Option(False, help="Run the jobs in this process instead of on Ray.")
WORKERS = typer.Option(2, help="Local Ray: CPUs (parallel jobs) to use.")
ADDRESS = typer.Option(None, help="An existing Ray cluster (HOST:PORT from `ray start --head`); default: local Ray.")


@sweep_app.command("eval")
@guarded
def sweep_eval(controllers: str = typer.Option("pid", help="Comma-separated controllers."),
               speeds: str = typer.Option("1.0", help="Comma-separated leader max speeds [m/s]."),
               episodes: int = typer.Option(10, min=1, help="Episodes per job (seeds seed, seed+1, ...)."),
               seed: int = typer.Option(0, min=0, help="First seed."),
               env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
               out: Path = typer.Option(Path("out/sweep_eval"), help="Sweep folder (jobs/<key>/summary.json)."),
               serial: bool = SERIAL, workers: int = WORKERS, address: Optional[str] = ADDRESS):
    """Evaluate controllers x speeds (the Fig. 8 protocol), one job each."""
    from repro.experiments.sweep import eval_job, job_dir
    names = _csv(controllers, "--controllers")
    for c in names:
        check_controller(c)
    try:
        vs = [check_speed(float(v), "--speeds") for v in _csv(speeds, "--speeds")]
    except ValueError:
        fail(f"--speeds: comma-separated numbers (got {speeds!r})")
    env_cfg = load_env_config(env_config)
    jobs = [eval_job(c, env_cfg, v, episodes, seed) for c in names for v in vs]
    res = _run_sweep(jobs, out, _runner_opts(serial, workers, address), "eval jobs")
    for j, s in zip(jobs, res):
        console.print(f"{j['controller']} @ {j['max_speed']} m/s: {s['distance_error_mean_m']:.4f} m, "
                      f"{s['angle_error_mean_deg']:.2f} deg ({job_dir(out, j)})")


@sweep_app.command("train")
@guarded
def sweep_train(names: str = typer.Option("rsac", help=f"Comma-separated: {TRAINABLE}."),
                seeds: str = typer.Option("0,1,2", help="Comma-separated seeds."),
                config: Optional[Path] = typer.Option(None, help="Training config for every name (default: each registry config)."),
                steps: Optional[int] = typer.Option(None, min=1, help="Override the env-step budget."),
                env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
                out: Path = typer.Option(Path("out/sweep_train"), help="Sweep folder: runs in OUT/runs/<name>/seed<k>."),
                serial: bool = SERIAL, workers: int = WORKERS, address: Optional[str] = ADDRESS):
    """Train names x seeds, one job each (RSAC and SAC-MLP; a killed sweep resumes every run)."""
    from repro.config import parse_model
    from repro.experiments.sweep import train_job
    env_cfg = load_env_config(env_config)
    jobs = []
    try:
        seed_list = [int(x) for x in _csv(seeds, "--seeds")]
    except ValueError:
        fail(f"--seeds: comma-separated integers (got {seeds!r})")
    if any(x < 0 for x in seed_list):
        fail(f"--seeds: seeds must be >= 0 (got {seeds})")
    for n in _csv(names, "--names"):
        if n not in registry.trainable() or registry.get(n).kind != "policy":
            fail(f"--names: {n!r} is not one of {', '.join(x for x in registry.trainable() if registry.get(x).kind == 'policy')}")
        path = config or (REPO_ROOT / registry.get(n).train_config)
        cfg = load_train_config(path)
        if steps:
            cfg = parse_model(type(cfg), {**cfg.model_dump(), "total_steps": steps,
                                          "eval_every_steps": min(cfg.eval_every_steps, steps)}, path)
        jobs += [train_job(n, cfg, env_cfg, s, str(Path(out) / "runs" / n / f"seed{s}")) for s in seed_list]
    res = _run_sweep(jobs, out, _runner_opts(serial, workers, address), "training jobs")
    for s in res:
        console.print(f"{s['name']} seed {s['seed']}: {s['env_steps']} steps, final eval {s['final_eval']} ({s['out_dir']})")


@sweep_app.command("robustness")
@guarded
def sweep_robustness(controllers: Optional[str] = typer.Option(None, help="Comma-separated (default: every shipped "
                                                              "controller + pid_tuned + pid_observer)."),
                     episodes: int = typer.Option(10, min=1, help="Episodes per point (seeds seed, seed+1, ...)."),
                     seed: int = typer.Option(0, min=0, help="First seed."),
                     quick: bool = typer.Option(False, help="Only the end points of each axis (a smoke run)."),
                     weight_seeds: str = typer.Option("0", help="Comma-separated weight seeds of each trained controller "
                                                      "(checkpoints/NAME/seedN); the tables show the median over them."),
                     record: bool = typer.Option(True, help="One comparison recording per extreme point."),
                     env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config (the paper's setting)."),
                     out: Path = typer.Option(Path("results/robustness"), help="Output folder."),
                     serial: bool = SERIAL, workers: int = WORKERS, address: Optional[str] = ADDRESS):
    """Delay, packet loss, pose noise, leader speed (one at a time) and delay x loss: figures, tables, recordings."""
    from repro.experiments import robustness as R
    from repro.io import atomic_write_text, write_json
    names = _csv(controllers, "--controllers") if controllers else R.controllers()
    for c in names:
        check_controller(c)
    env_cfg = load_env_config(env_config)
    items = _csv(weight_seeds, "--weight-seeds")
    if not all(x.isdigit() for x in items):
        fail(f"--weight-seeds: seeds are whole numbers >= 0, comma-separated (got {weight_seeds!r})")
    seeds = sorted({int(x) for x in items})
    jobs = R.build_jobs(env_cfg, names, episodes, seed, quick, seeds)
    res = _run_sweep(jobs, out, _runner_opts(serial, workers, address), "robustness jobs")
    rows = R.collect(jobs, res)
    med = R.median_rows(rows)
    from repro.experiments.sweep import prune
    prune(out, jobs)  # results of older weights or settings no longer shown
    write_json({"controllers": names, "episodes": episodes, "seed": seed, "quick": quick, "weight_seeds": seeds,
                "controller_assumes": "the nominal config (" + str(env_config) + "); only pid_observer_oracle is built from "
                                      "each point's true condition",
                "rows": rows, "median_rows": med, "degradation": R.degradation(med, names)}, out / "robustness.json")
    md = R.tables_md(med, names)
    atomic_write_text(out / "robustness.md", md)
    R.figures(med, names, out)
    if record:
        R.record_extremes(env_cfg, names, out, seed)
    console.print(md.split("**degradation**")[-1])
    console.print(f"outputs in {out}: robustness_axes.png, robustness_delay_loss.png, robustness.md, robustness.json")


@app.command("export")
@guarded
def export_cmd(name: str = typer.Argument(..., help="A trained controller of the registry: "
                                             + " | ".join(n for n in registry.evaluable() if registry.get(n).kind == "policy")),
               checkpoint: Optional[Path] = typer.Option(None, help="Policy folder (default checkpoints/NAME/seed0)."),
               which: str = typer.Option("best", help="best | final weights."),
               out: Path = typer.Option(..., "-o", "--out", help="The .onnx file to write.")):
    """Export a trained actor to ONNX (LSTM state as explicit inputs/outputs); run it with --controller onnx:FILE."""
    check_controller(name)
    spec = registry.get(name)
    if spec.kind != "policy":
        fail(f"export: {name} is not a trained policy; choose one of "
             f"{', '.join(n for n in registry.evaluable() if registry.get(n).kind == 'policy')}")
    if which not in ("best", "final"):
        fail(f"--which: choose best or final (got {which!r})")
    from repro.learn.export import export_policy
    meta = export_policy(checkpoint or spec.checkpoint(), out, which)
    console.print(f"wrote {out}: {meta['algo']} ({'LSTM' if meta['recurrent'] else 'MLP'} {meta['hidden']}), "
                  f"max |torch - onnxruntime| {meta['max_abs_diff']:.1e} over 200 steps")


@app.command("tune")
@guarded
def tune_cmd(what: str = typer.Argument(..., help="observer: tune pid_observer (configs/pid/observer.yaml)."),
             env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
             out: Path = typer.Option(CONFIG_DIR / "pid" / "observer.yaml", help="Config to (re)write.")):
    """The documented one-time tuning of a classical reference controller (tuning seeds only)."""
    if what != "observer":
        fail(f"unknown tuning target {what!r}; choose observer")
    from rich.progress import Progress

    from repro.experiments import tune_observer as TO
    env_cfg = load_env_config(env_config)
    with Progress(console=console) as bar:
        task = bar.add_task("tuning pid_observer", total=len(TO.KP) * len(TO.ACCEL_PSD))
        best = TO.run(env_cfg, out, progress=lambda: bar.advance(task))
    console.print(f"pid_observer: best kp {best['kp']}, accel_psd {best['accel_psd']} "
                  f"({best['distance_m']:.3f} m, {best['angle_deg']:.2f} deg on the tuning seeds); wrote {out}")


def _print_summary(summary: dict, title: str) -> None:
    t = Table(title=title)
    t.add_column("metric")
    t.add_column("value", justify="right")
    for k, v in summary.items():
        if k in ("config", "per_follower", "seeds", "leader_modes"):
            continue
        t.add_row(k, f"{v:.4g}" if isinstance(v, float) else str(v))
    console.print(t)


def _eval_progress(total: int, label: str):
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn
    return Progress(TextColumn(f"[bold]{label}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                    TextColumn("ETA"), TimeRemainingColumn(), console=err_console, transient=True)


def _write_eval(out: Path, summary: dict, traces, timing: dict) -> None:
    from repro.experiments.summary import write_outputs
    write_outputs(out, summary, traces, timing, timing_in_summary=True)


@app.command("ladder")
@guarded
def ladder_cmd(rungs: str = typer.Option("a,b,c,d,e", help="Comma-separated rungs (a: easiest ... e: the paper's)."),
               seed: int = typer.Option(0, min=0, help="Training seed (>= 0)."),
               steps: Optional[int] = typer.Option(None, min=1, help="Env-step budget per run (default: the registry configs')."),
               train: bool = typer.Option(True, help="Train missing runs (--no-train: evaluate what exists)."),
               results: Path = typer.Option(Path("results"), help="Results folder (ladder/<rung>/<controller>/)."),
               progress: bool = typer.Option(True, help="Show progress bars.")):
    """The difficulty ladder: train RSAC and SAC-MLP on rungs that each add one difficulty, evaluate with the tuned PID."""
    from repro.experiments.ladder import RUNGS, evaluate_rung, ladder_table, train_rung
    from repro.io import atomic_write_text
    names = [r.strip() for r in rungs.split(",") if r.strip()]
    known = {r.name: r for r in RUNGS}
    for n in names:
        if n not in known:
            fail(f"--rungs: unknown rung {n!r}; choose from {', '.join(known)}")
    _pin_threads()
    for n in names:
        if train:
            for algo in ("rsac", "sac"):
                train_rung(known[n], algo, seed, steps, progress=progress)
        for c, s in evaluate_rung(known[n], seed, results).items():
            console.print(f"rung ({n}) {c}: {s['distance_error_mean_m']:.3f} m, {s['angle_error_mean_deg']:.1f} deg, "
                          f"lost {s['lost_leader_episodes']}/{s['episodes']}")
    table = ladder_table(results)
    atomic_write_text(Path(results) / "ladder_table.md", table)
    console.print(table, markup=False, highlight=False)


@eval_app.command("v-shape")
@guarded
def eval_v_shape(controller: str = typer.Option("rsac", help=EVALUABLE),
                 record: Optional[Path] = typer.Option(None, help="Write a Rerun recording (.rrd) here."),
                 seed: int = typer.Option(0, min=0, help="Seed (sensor noise, >= 0)."),
                 out: Path = typer.Option(Path("out/v_shape"), help="Folder for summary.json and steps.csv."),
                 formation: Path = typer.Option(CONFIG_DIR / "formations" / "v_shape.yaml", help="Formation config."),
                 leader: Optional[Path] = typer.Option(None, help="Leader path CSV (t,x,y[,yaw]) instead of the formation's."),
                 env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
                 checkpoint: Optional[Path] = typer.Option(None, help="Policy folder (default checkpoints/CONTROLLER/seed0)."),
                 spawn: bool = typer.Option(False, help="Also open the Rerun viewer (needs a display).")):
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
        trace, summary, timing = run_v_shape(controller, env_cfg, form, seed, checkpoint, source=str(formation), leader_motion=motion)
        _write_eval(out, summary, [trace], timing)
        if record:
            _record(trace, record, env_cfg, spawn)
    _print_summary({**summary, **timing}, f"V shape - {controller}")
    console.print(f"outputs in {out}")


@eval_app.command("formation")
@guarded
def eval_formation(formation: Path = typer.Option(..., help="Formation config: any tree of up to 50 robots (YAML)."),
                   controller: str = typer.Option("pid_tuned", help=EVALUABLE),
                   controllers: Optional[str] = typer.Option(None, help="Comma-separated controllers (overrides --controller); "
                                                             "outputs per controller under OUT/<controller>/."),
                   seed: int = typer.Option(0, min=0, help="Seed (sensor noise, >= 0)."),
                   record: Optional[Path] = typer.Option(None, help="Recording of the (first) controller's run (.rrd)."),
                   out: Path = typer.Option(Path("out/formation"), help="Folder for summary.json, steps.csv, formation.png."),
                   env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
                   checkpoint: Optional[Path] = typer.Option(None, help="Policy folder (one controller only).")):
    """Any formation: per-follower errors, error vs depth and the last-over-first ratio (string stability)."""
    from repro.config import load_formation_config
    from repro.experiments.formation import run_formation
    from repro.io import folder_lock
    from repro.viz.figures import formation_figure
    names = [c.strip() for c in controllers.split(",") if c.strip()] if controllers else [controller]
    for c in names:
        check_controller(c)
    if checkpoint is not None and len(names) > 1:
        fail("--checkpoint: give one controller with --controller")
    env_cfg = load_env_config(env_config)
    form = load_formation_config(formation)
    traces, summaries = {}, {}
    with folder_lock(out, "evaluation"):
        with _eval_progress(len(names), "formation runs") as bar:
            task = bar.add_task("controllers", total=len(names))
            for c in names:
                trace, summary, timing = run_formation(c, env_cfg, form, seed, checkpoint, source=str(formation))
                _write_eval(out if len(names) == 1 else out / c, summary, [trace], timing)
                traces[c], summaries[c] = trace, summary
                bar.advance(task)
        formation_figure(traces, summaries, out / "formation.png", f"{form.name}: {len(form.robots)} robots")
        if record:
            _record(traces[names[0]], record, env_cfg, False)
    for c in names:
        ss = summaries[c]["string_stability"]
        console.print(f"{form.name} {c}: mean {summaries[c]['distance_error_mean_m']:.3f} m; depth 1 -> {ss['max_depth']}: "
                      f"last/first mean {ss['last_over_first_mean_ratio']:.2f}, peak {ss['last_over_first_peak_ratio']:.2f}")
    console.print(f"outputs in {out}")


@eval_app.command("formation-cost")
@guarded
def eval_formation_cost(controller: str = typer.Option("pid_tuned", help=EVALUABLE),
                        sizes: str = typer.Option("2,5,10,20,35,50", help="Robot counts (2-50)."),
                        out: Path = typer.Option(Path("results/formations/cost"), help="Folder for cost.json/.md/.png.")):
    """Cost per control step against the number of robots (1 core, 1 thread): a table and a plot."""
    from repro.experiments.formation import MAX_ROBOTS, cost_vs_robots
    from repro.io import atomic_write_text, write_json
    from repro.viz.figures import cost_figure
    check_controller(controller)
    try:
        ns = [int(x) for x in sizes.split(",")]
    except ValueError:
        fail(f"--sizes: comma-separated integers, e.g. 2,5,10 (got {sizes!r})")
    if not ns or any(not 2 <= n <= MAX_ROBOTS for n in ns):
        fail(f"--sizes: each robot count must be in [2, {MAX_ROBOTS}] (got {sizes})")
    _pin_threads()
    rows = cost_vs_robots(controller, load_env_config(), tuple(ns))
    write_json({"controller": controller, "rows": rows, "note": "one process, one thread; wall time per 100 ms control step"},
               out / "cost.json")
    md = ("| robots | wall per control step [ms] | controller per follower p50 [µs] | real-time factor |\n|---|---|---|---|\n"
          + "".join(f"| {r['robots']} | {r['wall_per_control_step_ms']:.2f} | {r['controller_per_follower_us']:.0f} | "
                    f"{r['realtime_factor']:.1f}x |\n" for r in rows))
    atomic_write_text(out / "cost.md", md)
    cost_figure(rows, out / "cost.png", controller)
    console.print(md)
    console.print(f"outputs in {out}")


DELAY = typer.Option(None, help="Run under this communication delay [s], 0-5 (the controller keeps the config's figures).")
LOSS = typer.Option(None, help="Run under this packet loss, 0-0.99 (the controller keeps the config's figures).")
NOISE = typer.Option(None, help="Run under this pose noise sigma [m] (angle alike [rad]), 0-1 (the controller keeps the "
                     "config's figures).")
MASS = typer.Option(None, help="Run with the follower's mass x this factor, 0.2-5 (the controller keeps the config's figures).")
DRIVE = typer.Option(None, help="Run with the follower's drive acceleration limit x this factor, 0.2-5.")


def _condition_cfgs(env_config: Path, leader_motion, delay, loss, noise, mass, drive):
    """(the env's condition, what the controller assumes): the config file, with the flags applied to the env only."""
    from repro.sim.condition import with_condition
    for opt, v, lo, hi in (("--delay", delay, 0, 5), ("--loss", loss, 0, 0.99), ("--noise", noise, 0, 1),
                           ("--mass-scale", mass, 0.2, 5), ("--accel-limit-scale", drive, 0.2, 5)):
        if v is not None and not (lo <= v <= hi):  # NaN fails too
            fail(f"{opt}: must lie in [{lo:g}, {hi:g}] (got {v})")
    nominal = _path_env(load_env_config(env_config), leader_motion)
    return with_condition(nominal, delay, loss, noise, mass, drive), nominal


def _compare(controllers: str, max_speed, episodes, seed, record, out, env_config, leader_motion=None, cond=(None,) * 5):
    """Each controller on the same seeds; outputs per controller under out/<controller>/; one comparison recording."""
    from repro.experiments.random_motion import run_random_motion
    from repro.io import folder_lock
    names = [c.strip() for c in controllers.split(",") if c.strip()]
    for c in names:
        check_controller(c)
    if len(set(names)) < 2:
        fail(f"--controllers: name at least two different controllers (got {controllers!r})")
    check_speed(max_speed)
    env_cfg, nominal = _condition_cfgs(env_config, leader_motion, *cond)
    firsts = {}
    with folder_lock(out, "evaluation"):
        for c in names:
            traces, summary, timing = run_random_motion(c, max_speed, episodes, seed, env_cfg, None, leader_motion=leader_motion,
                                                        controller_cfg=nominal)
            _write_eval(Path(out) / c, summary, traces, timing)
            firsts[c] = traces[0]
            console.print(f"{c}: {summary['distance_error_mean_m']:.3f} m, {summary['angle_error_mean_deg']:.1f} deg, "
                          f"lost leader {summary['lost_leader_episodes']}/{summary['episodes']}")
    if record:
        from repro.viz.recording import write_comparison_recording
        info = write_comparison_recording(firsts, record, env_cfg, {"max_speed": max_speed})
        console.print(f"comparison recording {info['path']} ({info['bytes']/1e6:.2f} MB); open it with: rerun {info['path']}")


def _path_env(env_cfg, leader_motion):
    """With a waypoint path the episode lasts as long as the path (plus 1 s to settle)."""
    if leader_motion is None:
        return env_cfg
    return env_cfg.model_copy(update={"task": env_cfg.task.model_copy(update={"episode_s": float(leader_motion.t[-1]) + 1.0})})


def _random_motion(controller, max_speed, episodes, seed, record, record_dir, out, env_config, checkpoint, spawn,
                   leader_motion=None, title="random motion", cond=(None,) * 5):
    check_controller(controller)
    check_speed(max_speed)
    from repro.experiments.random_motion import run_random_motion
    from repro.io import folder_lock
    env_cfg, nominal = _condition_cfgs(env_config, leader_motion, *cond)
    with folder_lock(out, "evaluation"):
        with _eval_progress(episodes, f"{controller} episodes") as bar:
            task = bar.add_task("episodes", total=episodes)
            traces, summary, timing = run_random_motion(controller, max_speed, episodes, seed, env_cfg, checkpoint,
                                                        progress=lambda: bar.advance(task), leader_motion=leader_motion,
                                                        controller_cfg=nominal)
        _write_eval(out, summary, traces, timing)
        extra = {"max_speed": max_speed}
        if record:
            _record(traces[0], record, env_cfg, spawn, extra)
        if record_dir:
            from repro.control.onnx_policy import is_onnx, onnx_path
            stem = onnx_path(controller).stem if is_onnx(controller) else controller
            for tr in traces:
                _record(tr, Path(record_dir) / f"{stem}_v{max_speed:.1f}_seed{tr.seed}.rrd", env_cfg, False, extra)
    _print_summary({**summary, **timing}, f"{title} - {controller}")
    console.print(f"outputs in {out}")


@eval_app.command("random-motion")
@guarded
def eval_random_motion(controller: str = typer.Option("rsac", help=EVALUABLE),
                       max_speed: float = typer.Option(1.0, help="Leader max speed [m/s], 0.05-3 (Fig. 8: 0.4 ... 1.5)."),
                       episodes: int = typer.Option(10, min=1, help="Episodes, on seeds seed, seed+1, ..."),
                       seed: int = typer.Option(0, min=0, help="First seed (>= 0)."),
                       record: Optional[Path] = typer.Option(None, help="Recording of the first episode (.rrd)."),
                       record_dir: Optional[Path] = typer.Option(None, help="One recording per episode in this folder."),
                       out: Path = typer.Option(Path("out/random_motion"), help="Folder for summary.json and steps.csv."),
                       env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
                       checkpoint: Optional[Path] = typer.Option(None, help="Policy folder (default checkpoints/CONTROLLER/seed0)."),
                       controllers: Optional[str] = typer.Option(None, help="Compare: comma-separated controllers on the same "
                                                                 "seeds; --record writes one side-by-side recording."),
                       spawn: bool = typer.Option(False, help="Also open the Rerun viewer (needs a display)."),
                       delay: Optional[float] = DELAY, loss: Optional[float] = LOSS, noise: Optional[float] = NOISE,
                       mass_scale: Optional[float] = MASS, accel_limit_scale: Optional[float] = DRIVE):
    """Fig. 8/9: two robots, the leader in random motion at a given max speed (optionally under a condition)."""
    cond = (delay, loss, noise, mass_scale, accel_limit_scale)
    if controllers:
        return _compare(controllers, max_speed, episodes, seed, record, out, env_config, cond=cond)
    _random_motion(controller, max_speed, episodes, seed, record, record_dir, out, env_config, checkpoint, spawn, cond=cond)


@eval_app.command("path")
@guarded
def eval_path(leader: Path = typer.Option(..., help="Leader path: CSV with header t,x,y[,yaw] (s, m, m, rad)."),
              controller: str = typer.Option("rsac", help=EVALUABLE),
              episodes: int = typer.Option(1, min=1, help="Episodes (the seeds change the follower's start and the noise)."),
              seed: int = typer.Option(0, min=0, help="First seed (>= 0)."),
              record: Optional[Path] = typer.Option(None, help="Recording of the first episode (.rrd)."),
              out: Path = typer.Option(Path("out/path"), help="Folder for summary.json and steps.csv."),
              env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
              checkpoint: Optional[Path] = typer.Option(None, help="Policy folder (default checkpoints/CONTROLLER/seed0)."),
              controllers: Optional[str] = typer.Option(None, help="Compare: comma-separated controllers; --record writes "
                                                        "one side-by-side recording."),
              spawn: bool = typer.Option(False, help="Also open the Rerun viewer (needs a display)."),
              delay: Optional[float] = DELAY, loss: Optional[float] = LOSS, noise: Optional[float] = NOISE,
              mass_scale: Optional[float] = MASS, accel_limit_scale: Optional[float] = DRIVE):
    """Two robots, the leader following YOUR path (a path tracker drives it along the waypoints)."""
    from repro.sim.leader import load_waypoints_csv
    motion = load_waypoints_csv(leader)
    speed = min(max(motion.speed_limit, SPEED_RANGE[0]), SPEED_RANGE[1])
    cond = (delay, loss, noise, mass_scale, accel_limit_scale)
    if controllers:
        return _compare(controllers, speed, episodes, seed, record, out, env_config, leader_motion=motion, cond=cond)
    _random_motion(controller, speed, episodes, seed, record, None, out, env_config, checkpoint, spawn,
                   leader_motion=motion, title=f"path {leader.name}", cond=cond)


@eval_app.command("ablations")
@guarded
def eval_ablations(only: Optional[str] = typer.Option(None, help="Comma-separated variant names (default: all with weights)."),
                   out: Path = typer.Option(Path("results/ablations"), help="Folder; one sub-folder per variant."),
                   episodes: int = typer.Option(10, min=1, help="Episodes per variant, on seeds 0, 1, ...")):
    """The measured variants of RESULTS.md on the Fig. 8 protocol (configs/ablations/variants.yaml)."""
    from repro.experiments.ablations import available, run_variant, variants
    names = {v.name for v in variants()}
    wanted = [n.strip() for n in only.split(",")] if only else None
    for n in wanted or []:
        if n not in names:
            fail(f"--only: unknown variant {n!r}; choose from {', '.join(sorted(names))}")
    selected = [v for v in variants() if wanted is None or v.name in wanted]
    todo = available(selected)
    skipped = [v.name for v in selected if v not in todo]
    if skipped:
        console.print(f"[yellow]no weights for {', '.join(skipped)}: skipped[/yellow]")
    for v in todo:
        s = run_variant(v, out, episodes)
        console.print(f"{v.name}: {s['distance_error_mean_m']:.3f} m, {s['angle_error_mean_deg']:.1f} deg, "
                      f"lost leader {s['lost_leader_episodes']}/{s['episodes']}")


def _record(trace, path: Path, env_cfg, spawn: bool, extra: dict | None = None) -> None:
    from repro.viz.recording import write_recording
    info = write_recording(trace, path, env_cfg, extra)
    console.print(f"recording {info['path']} ({info['bytes']/1e6:.2f} MB, {info['seconds']:.2f} s); open it with: rerun {info['path']}")
    if spawn:
        import subprocess
        subprocess.Popen(["rerun", str(path)])


@app.command("figure")
@guarded
def figure_cmd(which: str = typer.Argument(..., help="fig6 | fig7 | fig8 | fig9"),
               out: Path = typer.Option(Path("results"), help="Output folder."),
               episodes: int = typer.Option(10, min=1, help="Episodes per speed and controller (fig8/fig9)."),
               seed: int = typer.Option(0, min=0, help="First seed (same for every controller, >= 0)."),
               speeds: Optional[str] = typer.Option(None, help="Comma-separated speeds (default 0.4,0.5,...,1.5)."),
               workers: Optional[int] = typer.Option(None, min=1, help="Parallel worker processes (default: CPU count)."),
               record: bool = typer.Option(True, help="Save Rerun recordings next to the figures."),
               force: bool = typer.Option(False, help="Re-run cached random-motion runs."),
               env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config.")):
    """Regenerate one of the paper's figures (PNG + table) from the shipped controllers."""
    from repro import paper
    t0 = time.perf_counter()
    if which == "fig6":
        png = paper.figure6(out)
    elif which == "fig7":
        png = paper.figure7(out, seed=seed, env_path=env_config, workers=workers, record=record)[0]
    elif which in ("fig8", "fig9"):
        try:
            sp = tuple(float(x) for x in speeds.split(",")) if speeds else paper.FIG8_SPEEDS
        except ValueError:
            fail(f"--speeds: expected comma-separated numbers, got {speeds!r}")
        for v in sp:
            check_speed(v, "--speeds")
        fn = paper.figure8 if which == "fig8" else paper.figure9
        png = fn(out, episodes=episodes, seed=seed, speeds=sp, env_path=env_config, workers=workers, record=record, force=force)
    else:
        fail(f"unknown figure {which!r}; choose one of fig6, fig7, fig8, fig9")
    console.print(f"{which}: {png} (and its table) in {time.perf_counter() - t0:.0f} s; recordings under {out}")


@record_app.command("inspect")
@guarded
def record_inspect(path: Path = typer.Argument(..., help="A .rrd file."),
                   verbose: bool = typer.Option(False, "--verbose", "-v", help="List every robot-model entity too.")):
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
        console.print("robot models (URDF geometry, static and wheel transforms; --verbose lists them): "
                      + ", ".join(f"{r} {n} entities / {k} rows" for r, (n, k) in models.items()))
    console.print(f"timelines: {', '.join(info['timelines'])}; steps: {info['steps']}; sim_time: {info['duration_s']:.2f} s")
    for k, v in info["properties"].items():
        console.print(f"  {k}: {v}")
    for k, v in info["errors"].items():
        console.print(f"  {k}: mean {v['mean']:.4f}, max {v['max']:.4f} over {v['n']} samples")


@record_app.command("training")
@guarded
def record_training(log: Path = typer.Argument(..., help="A training log.jsonl."),
                    output: Path = typer.Option(Path("training.rrd"), "-o", "--output", help=".rrd to write.")):
    """Training curves (return, losses, alpha, steps/s, evaluations) from a log.jsonl as a recording."""
    from repro.viz.recording import write_training_recording
    info = write_training_recording(log, output)
    console.print(f"recording {info['path']} ({info['episodes']} episodes, {info['bytes']/1e3:.0f} kB)")


@record_app.command("screenshot")
@guarded
def record_screenshot(path: Path = typer.Argument(..., help="A .rrd file."),
                      time_s: Optional[float] = typer.Option(None, "--time", help="sim_time to show [s]."),
                      output: Path = typer.Option(Path("shot.png"), "-o", "--output", help="PNG to write."),
                      size: str = typer.Option("1600x900", help="Window size WxH.")):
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
    console.print(f"screenshot: {screenshot(path, output, time_s, size)}")


@app.command("bench")
@guarded
def bench_cmd(out: Path = typer.Option(Path("results/bench.json"), help="Where to write the per-frame cost table."),
              episodes: int = typer.Option(3, min=1, help="Episodes per controller."),
              max_speed: float = typer.Option(1.0, help="Leader max speed [m/s], 0.05-3."),
              train_steps: int = typer.Option(0, min=0, help="Instead: time `repro train rsac --steps N` end to end "
                                                             "(e.g. 20000) and write --train-out."),
              train_out: Path = typer.Option(Path("results/throughput.json"), help="Where --train-steps writes its timing.")):
    """Per-frame cost (paper 4.2): controller latency p50/p99, peak memory, CPU, per controller."""
    from repro.experiments.cost import measure_costs, time_training
    from repro.io import write_json
    check_speed(max_speed)
    if train_steps:
        res = time_training("rsac", train_steps)
        write_json(res, train_out)
        console.print(f"repro train rsac --steps {train_steps}: {res['wall_s']:.0f} s -> 1M env steps in "
                      f"~{res['min_per_1m_steps']:.0f} min (load average before: {res['load_average_before']:.2f}); "
                      f"written {train_out}")
        return
    res = measure_costs(load_env_config(), episodes, max_speed)
    write_json(res, out)
    t = Table(title="per-frame cost (observation in -> action out)")
    for c in ("controller", "p50 [us]", "p99 [us]", "peak RSS [MB]", "CPU [%]"):
        t.add_column(c)
    for name, r in res["controllers"].items():
        t.add_row(name, f"{r['latency_p50_us']:.0f}", f"{r['latency_p99_us']:.0f}", f"{r['peak_rss_mb']:.0f}", f"{r['cpu_percent']:.0f}")
    console.print(t)
    ctl = res["controllers"]
    if "onnx_rsac" in ctl and "rsac" in ctl:
        console.print(f"ONNX RSAC / torch RSAC p50: {ctl['onnx_rsac']['latency_p50_us'] / ctl['rsac']['latency_p50_us']:.2f} "
                      "(bar <= 0.25)")
    console.print(f"paper (ROS, i9-14900K, RTX 4090): 3.2 ms per frame, ~2.7 GB, 41.6 % CPU; written {out}")


@app.command("report")
@guarded
def report_cmd(results: Path = typer.Option(Path("results"), help="Results folder."),
               checkpoints: Path = typer.Option(Path("checkpoints"), help="Checkpoints folder.")):
    """Collect every number into results/report.md and fill RESULTS.md from docs/RESULTS.template.md."""
    from repro.config import REPO_ROOT
    from repro.experiments.report import update_readme, write_report, write_results_page
    console.print(f"report: {write_report(results, checkpoints)}")
    page = write_results_page(REPO_ROOT / "docs" / "RESULTS.template.md", REPO_ROOT / "RESULTS.md", results, checkpoints)
    update_readme(REPO_ROOT / "README.md", results, checkpoints)
    console.print(f"results page: {page}; README results block updated")


def main() -> None:
    """The console script: typer's app, with usage errors as one line (exit 2) instead of a panel."""
    try:  # typer >= 0.2x vendors its own click; a separately installed click (ray needs one) is not typer's
        from typer import _click as click
        from typer._click.exceptions import NoArgsIsHelpError
    except ImportError:
        import click
        from click.exceptions import NoArgsIsHelpError  # click >= 8.2
    try:
        rv = app(standalone_mode=False)
    except (typer.Exit, getattr(click.exceptions, "Exit", typer.Exit)) as exc:
        sys.exit(exc.exit_code)
    except NoArgsIsHelpError as exc:
        console.print(exc.ctx.get_help() if exc.ctx else "see repro --help")
        sys.exit(0)
    except (typer.Abort, getattr(click.exceptions, "Abort", typer.Abort)):
        err_console.print("aborted")
        sys.exit(130)
    except click.exceptions.UsageError as exc:
        ctx = f" (see 'repro {' '.join(exc.ctx.command_path.split()[1:])} --help')".replace("  ", " ") if exc.ctx else ""
        err_console.print(f"[red]error:[/red] {exc.format_message()}{ctx}", highlight=False, soft_wrap=True)
        sys.exit(2)
    except click.exceptions.ClickException as exc:
        err_console.print(f"[red]error:[/red] {exc.format_message()}", highlight=False, soft_wrap=True)
        sys.exit(exc.exit_code)
    except KeyboardInterrupt:
        err_console.print("interrupted")
        sys.exit(130)
    sys.exit(rv if isinstance(rv, int) else 0)


if __name__ == "__main__":  # pragma: no cover
    main()
