"""The ``repro`` command line. Thin: parse, call a library function, print."""
from __future__ import annotations

import shlex
import sys
import time
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.table import Table

from repro.config import CONFIG_DIR, ConfigError, load_env_config, load_train_config

app = typer.Typer(help="Reproduce Li et al. 2024 (recurrent SAC leader-follower formation) in SAPIEN + Rerun.",
                  no_args_is_help=True, add_completion=False)
world_app = typer.Typer(help="Inspect the SAPIEN world.", no_args_is_help=True)
eval_app = typer.Typer(help="Evaluate controllers (Fig. 7, 8, 9).", no_args_is_help=True)
record_app = typer.Typer(help="Inspect and screenshot Rerun recordings.", no_args_is_help=True)
app.add_typer(world_app, name="world")
app.add_typer(eval_app, name="eval")
app.add_typer(record_app, name="record")
console = Console()
ALGOS = ("rsac", "sac", "td3", "ddpg", "sb3_sac")


def fail(msg: str, code: int = 2) -> None:
    console.print(f"[red]error:[/red] {msg}", highlight=False, soft_wrap=True)
    raise typer.Exit(code)


def guarded(fn):
    """Turn our own error types into one line and exit code 2."""
    import functools

    from repro.learn.checkpoint import CheckpointError

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except (ConfigError, CheckpointError) as exc:
            fail(str(exc))
    return wrapper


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
def train_cmd(algo: str = typer.Argument(..., help="rsac | sac | td3 | ddpg | sb3_sac"),
              config: Optional[Path] = typer.Option(None, help="Training config; default configs/train/ALGO.yaml."),
              env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
              seed: int = typer.Option(0, help="Seed."),
              out: Optional[Path] = typer.Option(None, help="Output folder; default runs/ALGO/seedN."),
              resume: bool = typer.Option(False, help="Continue a killed run from out/resume.pt."),
              steps: Optional[int] = typer.Option(None, help="Override the env-step budget (smoke runs)."),
              progress: bool = typer.Option(True, help="Show a progress bar."),
              record: Optional[Path] = typer.Option(None, help="Also write the training curves to this .rrd.")):
    """Train a controller with motion-augmented episodes; writes weights, log and provenance."""
    if algo not in ALGOS:
        fail(f"unknown algorithm {algo!r}; choose one of {', '.join(ALGOS)}")
    cfg = load_train_config(config or CONFIG_DIR / "train" / f"{algo}.yaml")
    if cfg.algo != algo:
        fail(f"{config}: algo: is {cfg.algo!r} but the command asked for {algo!r}")
    if steps is not None:
        cfg = cfg.model_copy(update={"total_steps": steps, "eval_every_steps": min(cfg.eval_every_steps, steps)})
    env_cfg = load_env_config(env_config)
    out = out or Path("runs") / algo / f"seed{seed}"
    command = "repro " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    if algo in ("rsac", "sac"):
        from repro.learn.train import train
        res = train(cfg, env_cfg, seed, out, resume=resume, progress=progress, command=command)
    else:
        from repro.learn.sb3_baselines import train_sb3
        res = train_sb3(cfg, env_cfg, seed, out, progress=progress, command=command)
    if record:
        from repro.viz.recording import write_training_recording
        write_training_recording(out / "log.jsonl", record)
    console.print(f"trained {algo} seed {seed}: {res.env_steps} env steps in {res.wall_time_s/60:.1f} min; "
                  f"final eval {res.final_eval}; outputs in {out}")


def _print_summary(summary: dict, title: str) -> None:
    t = Table(title=title)
    t.add_column("metric")
    t.add_column("value", justify="right")
    for k, v in summary.items():
        if k in ("config", "per_follower", "seeds", "leader_modes"):
            continue
        t.add_row(k, f"{v:.4g}" if isinstance(v, float) else str(v))
    console.print(t)


@eval_app.command("v-shape")
@guarded
def eval_v_shape(controller: str = typer.Option("rsac", help="rsac | sac | pid"),
                 record: Optional[Path] = typer.Option(None, help="Write a Rerun recording (.rrd) here."),
                 seed: int = typer.Option(0, help="Seed (sensor noise)."),
                 out: Path = typer.Option(Path("out/v_shape"), help="Folder for summary.json and steps.csv."),
                 formation: Path = typer.Option(CONFIG_DIR / "formations" / "v_shape.yaml", help="Formation config."),
                 env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
                 checkpoint: Optional[Path] = typer.Option(None, help="Policy folder (default checkpoints/CONTROLLER/seed0)."),
                 spawn: bool = typer.Option(False, help="Also open the Rerun viewer (needs a display).")):
    """Fig. 7: five robots form a V; each follower sees only its own leader."""
    from repro.config import load_formation_config
    from repro.experiments.summary import write_outputs
    from repro.experiments.v_shape import run_v_shape
    _check_controller(controller)
    env_cfg = load_env_config(env_config)
    trace, summary = run_v_shape(controller, env_cfg, load_formation_config(formation), seed, checkpoint, source=str(formation))
    write_outputs(out, summary, [trace])
    _print_summary(summary, f"V shape - {controller}")
    if record:
        _record(trace, record, env_cfg, spawn)
    console.print(f"outputs in {out}")


@eval_app.command("random-motion")
@guarded
def eval_random_motion(controller: str = typer.Option("rsac", help="rsac | sac | pid"),
                       max_speed: float = typer.Option(1.0, min=0.05, max=3.0, help="Leader max speed [m/s] (Fig. 8: 0.4 ... 1.5)."),
                       episodes: int = typer.Option(10, min=1, help="Episodes, on seeds seed, seed+1, ..."),
                       seed: int = typer.Option(0, help="First seed."),
                       record: Optional[Path] = typer.Option(None, help="Recording of the first episode (.rrd)."),
                       record_dir: Optional[Path] = typer.Option(None, help="One recording per episode in this folder."),
                       out: Path = typer.Option(Path("out/random_motion"), help="Folder for summary.json and steps.csv."),
                       env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
                       checkpoint: Optional[Path] = typer.Option(None, help="Policy folder (default checkpoints/CONTROLLER/seed0)."),
                       spawn: bool = typer.Option(False, help="Also open the Rerun viewer (needs a display).")):
    """Fig. 8/9: two robots, the leader in random motion at a given max speed."""
    from repro.experiments.random_motion import run_random_motion
    from repro.experiments.summary import write_outputs
    _check_controller(controller)
    env_cfg = load_env_config(env_config)
    traces, summary = run_random_motion(controller, max_speed, episodes, seed, env_cfg, checkpoint)
    write_outputs(out, summary, traces)
    _print_summary(summary, f"random motion - {controller} at {max_speed} m/s")
    if record:
        _record(traces[0], record, env_cfg, spawn, {"max_speed": max_speed})
    if record_dir:
        for tr in traces:
            _record(tr, Path(record_dir) / f"{controller}_v{max_speed:.1f}_seed{tr.seed}.rrd", env_cfg, False, {"max_speed": max_speed})
    console.print(f"outputs in {out}")


@eval_app.command("ablations")
@guarded
def eval_ablations(only: Optional[str] = typer.Option(None, help="Comma-separated variant names (default: all with weights)."),
                   out: Path = typer.Option(Path("results/ablations"), help="Folder; one sub-folder per variant."),
                   episodes: int = typer.Option(10, min=1, help="Episodes per variant, on seeds 0, 1, ...")):
    """The measured variants of RESULTS.md on the Fig. 8 protocol (repro/experiments/ablations.py)."""
    from repro.experiments.ablations import VARIANTS, available, run_variant
    names = {v.name for v in VARIANTS}
    wanted = [n.strip() for n in only.split(",")] if only else None
    for n in wanted or []:
        if n not in names:
            fail(f"--only: unknown variant {n!r}; choose from {', '.join(sorted(names))}")
    selected = [v for v in VARIANTS if wanted is None or v.name in wanted]
    todo = available(selected)
    skipped = [v.name for v in selected if v not in todo]
    if skipped:
        console.print(f"[yellow]no weights for {', '.join(skipped)}: skipped[/yellow]")
    for v in todo:
        s = run_variant(v, out, episodes)
        console.print(f"{v.name}: {s['distance_error_mean_m']:.3f} m, {s['angle_error_mean_deg']:.1f} deg, "
                      f"lost leader {s['lost_leader_episodes']}/{s['episodes']}")


def _check_controller(name: str) -> None:
    from repro.control.factory import CONTROLLERS
    if name not in CONTROLLERS:
        fail(f"--controller: unknown controller {name!r}; choose one of {', '.join(CONTROLLERS)}")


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
               seed: int = typer.Option(0, help="First seed (same for every controller)."),
               speeds: Optional[str] = typer.Option(None, help="Comma-separated speeds (default 0.4,0.5,...,1.5)."),
               workers: Optional[int] = typer.Option(None, help="Parallel worker processes (default: CPU count)."),
               record: bool = typer.Option(True, help="Save Rerun recordings next to the figures."),
               force: bool = typer.Option(False, help="Re-run cached random-motion runs."),
               env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config.")):
    """Regenerate one of the paper's figures (PNG + table) from the shipped controllers."""
    from repro.experiments import paper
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
        fn = paper.figure8 if which == "fig8" else paper.figure9
        png = fn(out, episodes=episodes, seed=seed, speeds=sp, env_path=env_config, workers=workers, record=record, force=force)
    else:
        fail(f"unknown figure {which!r}; choose one of fig6, fig7, fig8, fig9")
    console.print(f"{which}: {png} (and its table) in {time.perf_counter() - t0:.0f} s; recordings under {out}")


@record_app.command("inspect")
@guarded
def record_inspect(path: Path = typer.Argument(..., help="A .rrd file.")):
    """Print what a recording holds: entities, rows, timelines, duration, summary numbers."""
    from repro.viz.inspect import inspect_recording
    info = inspect_recording(path)
    t = Table(title=str(path))
    t.add_column("entity")
    t.add_column("rows", justify="right")
    for ent, rows in sorted(info["entities"].items()):
        t.add_row(ent, str(rows))
    console.print(t)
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
    if not log.is_file():
        fail(f"{log}: training log not found")
    info = write_training_recording(log, output)
    console.print(f"recording {info['path']} ({info['episodes']} episodes, {info['bytes']/1e3:.0f} kB)")


@record_app.command("screenshot")
@guarded
def record_screenshot(path: Path = typer.Argument(..., help="A .rrd file."),
                      time_s: Optional[float] = typer.Option(None, "--time", help="sim_time to show [s]."),
                      output: Path = typer.Option(Path("shot.png"), "-o", "--output", help="PNG to write."),
                      size: str = typer.Option("1600x900", help="Window size WxH.")):
    """Render a recording with the real Rerun viewer, headless, to a PNG."""
    from repro.viz.screenshot import ViewerUnavailable, screenshot
    if not path.is_file():
        fail(f"{path}: recording not found")
    try:
        console.print(f"screenshot: {screenshot(path, output, time_s, size)}")
    except ViewerUnavailable as exc:
        fail(str(exc))


@app.command("bench")
@guarded
def bench_cmd(out: Path = typer.Option(Path("results/bench.json"), help="Where to write the per-frame cost table."),
              episodes: int = typer.Option(3, min=1, help="Episodes per controller."),
              max_speed: float = typer.Option(1.0, help="Leader max speed [m/s].")):
    """Per-frame cost (paper 4.2): controller latency p50/p99, peak memory, CPU, per controller."""
    from repro.experiments.cost import measure_costs
    from repro.learn.checkpoint import write_json
    res = measure_costs(load_env_config(), episodes, max_speed)
    write_json(res, out)
    t = Table(title="per-frame cost (observation in -> action out)")
    for c in ("controller", "p50 [us]", "p99 [us]", "peak RSS [MB]", "CPU [%]"):
        t.add_column(c)
    for name, r in res["controllers"].items():
        t.add_row(name, f"{r['latency_p50_us']:.0f}", f"{r['latency_p99_us']:.0f}", f"{r['peak_rss_mb']:.0f}", f"{r['cpu_percent']:.0f}")
    console.print(t)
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


def main() -> None:  # pragma: no cover
    app()


if __name__ == "__main__":  # pragma: no cover
    app()
