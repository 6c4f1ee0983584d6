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
              progress: bool = typer.Option(True, help="Show a progress bar.")):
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
    console.print(f"trained {algo} seed {seed}: {res.env_steps} env steps in {res.wall_time_s/60:.1f} min; "
                  f"final eval {res.final_eval}; outputs in {out}")


def main() -> None:  # pragma: no cover
    app()


if __name__ == "__main__":  # pragma: no cover
    app()
