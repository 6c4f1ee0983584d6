"""``repro eval random-motion`` and ``repro eval path``: two robots, the leader in random motion or on your path,
under a condition and over a link (registered on ``repro eval`` by ``repro.cli.main``)."""

from __future__ import annotations

from pathlib import Path

import typer

from repro import registry
from repro.cli.common import (
    BURST,
    DELAY,
    DELAY_STEP,
    DRIVE,
    EVALUABLE,
    JITTER,
    LOSS,
    MASS,
    NOISE,
    OUTLIERS,
    SPEED_RANGE,
    check_controller,
    check_speed,
    console,
    eval_progress,
    fail,
    guarded,
    link_options,
    print_summary,
    record_trace,
    write_eval,
)
from repro.config import CONFIG_DIR, load_env_config

# --delay --loss --noise --mass-scale --accel-limit-scale (None: the config's figure)
Condition = tuple[float | None, float | None, float | None, float | None, float | None]


def _compare(
    controllers: str,
    max_speed,
    episodes,
    seed,
    record,
    out,
    env_config,
    leader_motion=None,
    cond: Condition = (None,) * 5,
    link: dict | None = None,
):
    """Each controller on the same seeds; outputs per controller under out/<controller>/; one comparison recording."""
    from repro.experiments.random_motion import condition_configs, run_random_motion
    from repro.io import folder_lock

    names = [c.strip() for c in controllers.split(",") if c.strip()]
    for c in names:
        check_controller(c)
    if len(set(names)) < 2:
        fail(f"--controllers: name at least two different controllers (got {controllers!r})")
    check_speed(max_speed)
    env_cfg, nominal = condition_configs(load_env_config(env_config), leader_motion, *cond, link=link)
    firsts = {}
    with folder_lock(out, "evaluation"):
        for c in names:
            traces, summary, timing = run_random_motion(
                c, max_speed, episodes, seed, env_cfg, None, leader_motion=leader_motion, controller_cfg=nominal
            )
            write_eval(Path(out) / c, summary, traces, timing)
            firsts[c] = traces[0]
            console.print(
                f"{c}: {summary['distance_error_mean_m']:.3f} m, {summary['angle_error_mean_deg']:.1f} deg, "
                f"lost leader {summary['lost_leader_episodes']}/{summary['episodes']}"
            )
    if record:
        from repro.viz.recording import write_comparison_recording

        info = write_comparison_recording(firsts, record, env_cfg, {"max_speed": max_speed})
        console.print(
            f"comparison recording {info['path']} ({info['bytes'] / 1e6:.2f} MB); open it with: rerun {info['path']}"
        )


def _random_motion(
    controller,
    max_speed,
    episodes,
    seed,
    record,
    record_dir,
    out,
    env_config,
    checkpoint,
    spawn,
    leader_motion=None,
    title="random motion",
    cond: Condition = (None,) * 5,
    link: dict | None = None,
):
    check_controller(controller)
    check_speed(max_speed)
    from repro.experiments.random_motion import condition_configs, run_random_motion
    from repro.io import folder_lock

    env_cfg, nominal = condition_configs(load_env_config(env_config), leader_motion, *cond, link=link)
    with folder_lock(out, "evaluation"):
        with eval_progress(episodes, f"{controller} episodes") as bar:
            task = bar.add_task("episodes", total=episodes)
            traces, summary, timing = run_random_motion(
                controller,
                max_speed,
                episodes,
                seed,
                env_cfg,
                checkpoint,
                progress=lambda: bar.advance(task),
                leader_motion=leader_motion,
                controller_cfg=nominal,
            )
        write_eval(out, summary, traces, timing)
        extra = {"max_speed": max_speed}
        if record:
            record_trace(traces[0], record, env_cfg, spawn, extra)
        if record_dir:
            from repro.control.onnx_policy import is_onnx, onnx_path

            stem = onnx_path(controller).stem if is_onnx(controller) else controller
            for tr in traces:
                record_trace(tr, Path(record_dir) / f"{stem}_v{max_speed:.1f}_seed{tr.seed}.rrd", env_cfg, False, extra)
    print_summary({**summary, **timing}, f"{title} - {controller}")
    console.print(f"outputs in {out}")


@guarded
def eval_random_motion(
    controller: str = typer.Option(registry.DEFAULT_CONTROLLER, help=EVALUABLE),
    max_speed: float = typer.Option(1.0, help="Leader max speed in m/s, 0.05-3 (Fig. 8: 0.4 ... 1.5)."),
    episodes: int = typer.Option(10, min=1, help="Episodes, on seeds seed, seed+1, ..."),
    seed: int = typer.Option(0, min=0, help="First seed (>= 0)."),
    record: Path | None = typer.Option(None, help="Recording of the first episode (.rrd)."),
    record_dir: Path | None = typer.Option(None, help="One recording per episode in this folder."),
    out: Path = typer.Option(Path("out/random_motion"), help="Folder for summary.json and steps.csv."),
    env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
    checkpoint: Path | None = typer.Option(None, help="Policy folder (default checkpoints/CONTROLLER/seed0)."),
    controllers: str | None = typer.Option(
        None, help="Compare: comma-separated controllers on the same seeds; --record writes one side-by-side recording."
    ),
    spawn: bool = typer.Option(False, help="Also open the Rerun viewer (needs a display)."),
    delay: float | None = DELAY,
    loss: float | None = LOSS,
    noise: float | None = NOISE,
    mass_scale: float | None = MASS,
    accel_limit_scale: float | None = DRIVE,
    jitter: float | None = JITTER,
    burst: float | None = BURST,
    delay_step: str | None = DELAY_STEP,
    outliers: float | None = OUTLIERS,
):
    """Fig. 8/9: two robots, the leader in random motion at a given max speed (optionally under a condition, and over
    a link with jitter, bursts of losses, a delay step and outliers)."""
    cond = (delay, loss, noise, mass_scale, accel_limit_scale)
    link = link_options(jitter, burst, delay_step, outliers)
    if controllers:
        return _compare(controllers, max_speed, episodes, seed, record, out, env_config, cond=cond, link=link)
    _random_motion(
        controller,
        max_speed,
        episodes,
        seed,
        record,
        record_dir,
        out,
        env_config,
        checkpoint,
        spawn,
        cond=cond,
        link=link,
    )


@guarded
def eval_path(
    leader: Path = typer.Option(..., help="Leader path: CSV with header t,x,y[,yaw] (s, m, m, rad)."),
    controller: str = typer.Option(registry.DEFAULT_CONTROLLER, help=EVALUABLE),
    episodes: int = typer.Option(1, min=1, help="Episodes (the seeds change the follower's start and the noise)."),
    seed: int = typer.Option(0, min=0, help="First seed (>= 0)."),
    record: Path | None = typer.Option(None, help="Recording of the first episode (.rrd)."),
    out: Path = typer.Option(Path("out/path"), help="Folder for summary.json and steps.csv."),
    env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
    checkpoint: Path | None = typer.Option(None, help="Policy folder (default checkpoints/CONTROLLER/seed0)."),
    controllers: str | None = typer.Option(
        None, help="Compare: comma-separated controllers; --record writes one side-by-side recording."
    ),
    spawn: bool = typer.Option(False, help="Also open the Rerun viewer (needs a display)."),
    delay: float | None = DELAY,
    loss: float | None = LOSS,
    noise: float | None = NOISE,
    mass_scale: float | None = MASS,
    accel_limit_scale: float | None = DRIVE,
    jitter: float | None = JITTER,
    burst: float | None = BURST,
    delay_step: str | None = DELAY_STEP,
    outliers: float | None = OUTLIERS,
):
    """Two robots, the leader following YOUR path (a path tracker drives it along the waypoints)."""
    from repro.sim.leader import load_waypoints_csv

    motion = load_waypoints_csv(leader)
    speed = min(max(motion.speed_limit, SPEED_RANGE[0]), SPEED_RANGE[1])
    cond = (delay, loss, noise, mass_scale, accel_limit_scale)
    link = link_options(jitter, burst, delay_step, outliers)
    if controllers:
        return _compare(
            controllers, speed, episodes, seed, record, out, env_config, leader_motion=motion, cond=cond, link=link
        )
    _random_motion(
        controller,
        speed,
        episodes,
        seed,
        record,
        None,
        out,
        env_config,
        checkpoint,
        spawn,
        leader_motion=motion,
        title=f"path {leader.name}",
        cond=cond,
        link=link,
    )
