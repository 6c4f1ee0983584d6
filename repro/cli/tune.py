"""``repro tune ...``: the one documented tuning of each classical reference (tuning seeds only)."""

from __future__ import annotations

import math
from pathlib import Path

import typer

from repro import registry
from repro.cli.common import console, fail, guarded
from repro.config import CONFIG_DIR, load_env_config


@guarded
def tune_cmd(
    what: str = typer.Argument(
        ...,
        help="observer: pid_observer; observer-adaptive: pid_observer_adaptive's "
        "forgetting; string: pid_leader_predecessor and pid_observer_string.",
    ),
    env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="Environment config."),
    out: Path | None = typer.Option(None, help="Config to (re)write (observer only; default: the registry's)."),
    blend_only: bool = typer.Option(
        False,
        "--blend-only",
        help="observer-adaptive: keep the bank settings and "
        "the grids recorded in the config, run only stage 3 (the raw-PID blend).",
    ),
    network_only: bool = typer.Option(
        False,
        "--network-only",
        help="observer-adaptive: keep the three recorded stages, run only stage 4 (issue 39): the bank's forgetting x "
        "the blend's outage ramp, with time-varying links (delay steps, bursts, jitter) among the conditions.",
    ),
    motion_only: bool = typer.Option(
        False,
        "--motion-only",
        help="observer-adaptive: keep the four recorded stages, run only stage 5 (issue 39): the filters' motion model "
        "(straight line or coordinated turn) x the bank's forgetting, on stage 4's conditions.",
    ),
    startup_only: bool = typer.Option(
        False,
        "--startup-only",
        help="observer-adaptive: keep the five recorded stages, run only stage 6 (issue 39): the blend's start-up hold "
        "(the packets until which a lost packet's raw PID holds the last measured slot), on stage 4's conditions.",
    ),
    schedule_only: bool = typer.Option(
        False,
        "--schedule-only",
        help="observer-adaptive: keep the six recorded stages, run only stage 7 (issue 39): the memory of the evidence "
        "that chooses the sigma hypothesis x a gain schedule on the acted-on delay, on stage 4's conditions. Measured "
        "in 0.25.0 and not adopted (docs/diagnosis.md); like every stage it rewrites the config with its winner.",
    ),
    dwell_only: bool = typer.Option(
        False,
        "--dwell-only",
        help="observer-adaptive: keep the six recorded stages, run only stage 8 (issue 39, 0.26.0): the periods "
        "another delay must be the bank's choice in a row before the acted-on delay changes, on stage 4's conditions.",
    ),
):
    """The documented one-time tuning of a classical reference controller (tuning seeds only)."""
    if what not in ("observer", "observer-adaptive", "string"):
        fail(f"unknown tuning target {what!r}; choose observer, observer-adaptive or string")
    from rich.progress import Progress

    from repro.config import load_observer_config
    from repro.experiments import strings as S
    from repro.experiments import tune_observer as TO

    env_cfg = load_env_config(env_config)
    path_of = lambda name: registry.get(name).pid_path
    with Progress(console=console) as bar:
        if what == "observer":
            out = out or path_of(registry.OBSERVER_PID)
            task = bar.add_task("tuning pid_observer", total=len(TO.KP) * len(TO.ACCEL_PSD))
            best = TO.run(env_cfg, out, progress=lambda task=task: bar.advance(task))
            console.print(
                f"pid_observer: best kp {best['kp']}, accel_psd {best['accel_psd']} "
                f"({best['distance_m']:.3f} m, {best['angle_deg']:.2f} deg on the tuning seeds); wrote {out}"
            )
            return
        # the later tuning stages, each alone over the ones recorded (the highest asked for wins)
        late = {4: network_only, 5: motion_only, 6: startup_only, 7: schedule_only, 8: dwell_only}
        if what == "observer-adaptive" and any(late.values()):
            out = out or path_of(registry.ADAPTIVE_CLASSICAL)
            stage = max(k for k, on in late.items() if on)
            size, run = {
                4: (TO.NETWORK_GRID_SIZE, TO.run_network_stage),
                5: (TO.MOTION_GRID_SIZE, TO.run_motion_stage),
                6: (TO.STARTUP_GRID_SIZE, TO.run_startup_stage),
                7: (TO.SCHEDULE_GRID_SIZE, TO.run_schedule_stage),
                8: (TO.DWELL_GRID_SIZE, TO.run_dwell_stage),
            }[stage]
            task = bar.add_task(f"tuning pid_observer_adaptive, stage {stage}", total=size)
            best = run(env_cfg, out, progress=lambda: bar.advance(task))
            chosen = ", ".join(f"{k} {v}" for k, v in best.items() if k not in ("score", "distance_m", "angle_deg"))
            console.print(
                f"pid_observer_adaptive stage {stage}: {chosen} "
                f"({best['distance_m']:.3f} m, {best['angle_deg']:.2f} deg on the tuning seeds); wrote {out}"
            )
            return
        if what == "observer-adaptive":
            out = out or path_of(registry.ADAPTIVE_CLASSICAL)
            task = bar.add_task(
                "tuning pid_observer_adaptive", total=len(TO.BLEND_GRID) if blend_only else TO.ADAPTIVE_GRID_SIZE
            )
            best = TO.run_adaptive(env_cfg, out, progress=lambda: bar.advance(task), blend_only=blend_only)
            console.print(
                f"pid_observer_adaptive: best forgetting {best['forgetting']}, noise gain scale "
                f"{best['noise_gain_scale']}, switch margin {best['switch_margin']}, prior {best['prior_nats']} "
                f"nats, noise hold {best['noise_hold_periods']} periods, blend {best['blend']} "
                f"({best['distance_m']:.3f} m, {best['angle_deg']:.2f} deg on the tuning seeds); wrote {out}"
            )
            return
        base = load_observer_config(path_of(registry.OBSERVER_PID))
        for name, grid in ((registry.STRING_REFERENCES[0], S.LP_GRID), (registry.STRING_REFERENCES[1], S.OBS_GRID)):
            task = bar.add_task(f"tuning {name}", total=math.prod(len(v) for v in grid.values()))
            best = S.run(env_cfg, name, path_of(name), base, progress=lambda task=task: bar.advance(task))
            console.print(f"{name}: best {best} on the tuning seeds; wrote {path_of(name)}")
