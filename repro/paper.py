"""The paper's figures end to end: runs, recordings, figures and tables (``repro figure``).

An orchestrator at the top of the package (above ``experiments`` and ``viz``): it runs the
experiments and hands their traces to the recording and figure code.

Layout under ``out`` (default ``results/``):
  random_motion/<controller>/v<speed>/summary.json, errors.npz, steps.csv, episode0.rrd
  v_shape/<controller>/summary.json, steps.csv, v_shape.rrd
  fig6.png fig7.png fig8.png fig9.png and fig*_table.{md,csv}
Fig. 8 and 9 share the random-motion runs: a run whose summary matches (episodes, seed,
checkpoints) is reused unless ``force``.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from repro import registry
from repro.config import CONFIG_DIR, PAPER, load_env_config, load_formation_config
from repro.experiments.sweep import map_tasks
from repro.io import REPO_ROOT, read_json

FIG8_SPEEDS = PAPER["speeds"]
CONTROLLERS = registry.fig8_controllers()  # Fig. 8 / 9
FORM_CONTROLLERS = registry.fig8_form_controllers()  # the companion figure (fig8_forms.png)


def _run_dir(out: Path, controller: str, speed: float) -> Path:
    return out / "random_motion" / controller / f"v{speed:.1f}"


def random_motion_job(args: tuple) -> dict:
    """One (controller, speed) cell: K episodes, outputs on disk; runs in a worker process."""
    controller, speed, episodes, seed, out, env_path, record = args
    import torch

    torch.set_num_threads(1)
    from repro.experiments.random_motion import run_random_motion
    from repro.experiments.summary import write_outputs

    env_cfg = load_env_config(env_path)
    traces, summary, tm = run_random_motion(controller, speed, episodes, seed, env_cfg)
    d = _run_dir(Path(out), controller, speed)
    t = traces[0]
    errors = lambda p: np.savez_compressed(
        p,
        times=t.times,
        distance=np.stack([tr.distance_error["follower"] for tr in traces]),
        angle=np.rad2deg(np.stack([tr.angle_error["follower"] for tr in traces])),
    )
    write_outputs(d, summary, traces, tm, extra_files={"errors.npz": errors})
    if record:
        from repro.viz.recording import write_recording

        write_recording(t, d / "episode0.rrd", env_cfg, {"max_speed": speed})
    return {"controller": controller, "speed": speed, "dir": str(d), "trace": t}  # episode 0: the comparison recordings


def _cached(d: Path, controller: str, episodes: int, seed: int) -> bool:
    """A run can be reused if it has the same episodes, seed, weights and classical config."""
    from repro.control.factory import checkpoint_sha1, config_sha1

    try:
        s = json.loads((d / "summary.json").read_text())
        return (
            s["episodes"] == episodes
            and s["seeds"][0] == seed
            and (d / "errors.npz").is_file()
            and s.get("checkpoint_sha1") == checkpoint_sha1(controller)
            and s.get("config_sha1") == config_sha1(controller)
        )
    except (OSError, ValueError, KeyError, IndexError):
        return False


def speed_sweep(
    out: Path,
    episodes: int = 10,
    seed: int = 0,
    speeds=FIG8_SPEEDS,
    controllers=CONTROLLERS,
    env_path: Path | None = None,
    workers: int | None = None,
    record: bool = True,
    force: bool = False,
    progress: bool = True,
) -> dict[str, dict[float, dict]]:
    env_path = env_path or CONFIG_DIR / "env.yaml"
    load_env_config(env_path)  # fail early with a clear error
    jobs = [
        (c, v, episodes, seed, str(out), str(env_path), record)
        for c in controllers
        for v in speeds
        if force or not _cached(_run_dir(out, c, v), c, episodes, seed)
    ]
    first: dict[
        tuple[str, float], object
    ] = {}  # (controller, speed) -> the trace of episode 0, for the comparison recordings
    if jobs:
        workers = workers or min(len(jobs), os.cpu_count() or 1)
        for r in _run_parallel(random_motion_job, jobs, workers, progress, "random-motion runs"):
            first[(r["controller"], r["speed"])] = r["trace"]
    runs: dict[str, dict[float, dict]] = {}
    for c in controllers:
        runs[c] = {}
        for v in speeds:
            d = _run_dir(out, c, v)
            e = np.load(d / "errors.npz")
            s = read_json(d / "summary.json")
            runs[c][v] = {
                "times": e["times"],
                "distance": e["distance"],
                "angle": e["angle"],
                "summary": s,
                "trace": first.get((c, v)),
            }
    return runs


def _run_parallel(fn, jobs, workers, progress, label) -> list:
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    cols = (
        TextColumn(f"[bold]{label}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
    )
    with Progress(*cols, disable=not progress) as bar:
        task = bar.add_task(label, total=len(jobs))
        return map_tasks(fn, jobs, workers, progress=lambda: bar.advance(task))  # Ray tasks, as `repro sweep`


def comparison_recordings(
    out: Path, speeds, seed: int, env_path: Path, controllers=CONTROLLERS, runs: dict | None = None
) -> list[Path]:
    """One side-by-side recording per speed: every controller on the sweep's first episode (Fig. 8 panel a,
    interactive).
    ``runs`` (from :func:`speed_sweep`) hands over the episode-0 traces its jobs just made; a cached run's is re-run
    (the same seed gives the same trace)."""
    import torch

    torch.set_num_threads(1)
    from repro.experiments.random_motion import run_random_motion
    from repro.viz.recording import write_comparison_recording

    env_cfg = load_env_config(env_path)
    paths = []
    for v in speeds:
        traces = {
            c: ((runs or {}).get(c, {}).get(v, {}).get("trace") or run_random_motion(c, v, 1, seed, env_cfg)[0][0])
            for c in controllers
        }
        p = Path(out) / "random_motion" / f"compare_v{v:.1f}.rrd"
        write_comparison_recording(traces, p, env_cfg, {"max_speed": v})
        paths.append(p)
    return paths


def sweep_panels(runs, quantity: str) -> dict[str, dict[float, dict]]:
    """The figure's view of :func:`speed_sweep`'s runs (episode 0's curve, mean and std over all steps)."""
    key = "distance" if quantity == "distance" else "angle"
    return {
        c: {
            v: {
                "times": r["times"],
                "curve": r[key][0],
                "mean": float(r[key].mean()),
                "std": float(r[key].std()),
                "command_rate": r["summary"].get("command_rate_mean"),
            }
            for v, r in by.items()
        }
        for c, by in runs.items()
    }


def figure8(out: Path, **kw) -> Path:
    from repro.viz.figures import figure_speed_sweep

    runs = speed_sweep(out, **kw)
    png = figure_speed_sweep(sweep_panels(runs, "distance"), out, "distance")[0]
    if kw.get("record", True):
        comparison_recordings(
            out,
            kw.get("speeds", FIG8_SPEEDS),
            kw.get("seed", 0),
            kw.get("env_path") or CONFIG_DIR / "env.yaml",
            kw.get("controllers", CONTROLLERS),
            runs,
        )
    return png


def figure8_forms(out: Path, **kw) -> Path:
    """The companion of Fig. 8 / 9: the other learned forms and the adaptive observer, same protocol (no comparison
    recordings; each run still writes its own)."""
    from repro.viz.figures import figure_speed_sweep

    kw.setdefault("controllers", FORM_CONTROLLERS)
    runs = speed_sweep(out, **kw)
    png = figure_speed_sweep(
        sweep_panels(runs, "distance"),
        out,
        "distance",
        stem="fig8_forms",
        title="Companion of Fig. 8 - the other learned forms, same protocol (distance error)",
    )[0]
    figure_speed_sweep(
        sweep_panels(runs, "angle"),
        out,
        "angle",
        stem="fig9_forms",
        title="Companion of Fig. 9 - the other learned forms, same protocol (angle error)",
    )
    return png


def figure9(out: Path, **kw) -> Path:
    from repro.viz.figures import figure_speed_sweep

    return figure_speed_sweep(sweep_panels(speed_sweep(out, **kw), "angle"), out, "angle")[0]


def v_shape_job(args: tuple) -> dict:
    controller, seed, out, env_path, formation_path, record = args
    import torch

    torch.set_num_threads(1)
    from repro.experiments.summary import write_outputs
    from repro.experiments.v_shape import run_v_shape

    env_cfg = load_env_config(env_path)
    trace, summary, tm = run_v_shape(
        controller, env_cfg, load_formation_config(formation_path), seed, source=str(formation_path)
    )
    d = Path(out) / "v_shape" / controller
    write_outputs(d, summary, [trace], tm)
    if record:
        from repro.viz.recording import write_recording

        write_recording(trace, d / "v_shape.rrd", env_cfg)
    return {"controller": controller, "dir": str(d), "trace": trace}


def figure7(
    out: Path,
    seed: int = 0,
    controllers=registry.v_shape_controllers(),
    env_path: Path | None = None,
    formation_path: Path | None = None,
    workers: int | None = None,
    record: bool = True,
    progress: bool = True,
) -> list[Path]:
    from repro.viz.figures import figure7 as draw

    env_path = env_path or CONFIG_DIR / "env.yaml"
    formation_path = formation_path or CONFIG_DIR / "formations" / "v_shape.yaml"
    load_env_config(env_path)
    load_formation_config(formation_path)
    jobs = [(c, seed, str(out), str(env_path), str(formation_path), record) for c in controllers]
    runs = _run_parallel(v_shape_job, jobs, workers or min(len(jobs), os.cpu_count() or 1), progress, "V-shape runs")
    return [
        draw(r["trace"], Path(out), stem="fig7" if r["controller"] == controllers[0] else f"fig7_{r['controller']}")
        for r in runs
    ]


def figure6(out: Path, checkpoints: Path | None = None) -> Path:
    from repro.viz.figures import figure6 as draw

    ck = checkpoints or REPO_ROOT / "checkpoints"
    logs = {a: sorted((ck / a).glob("seed*/log.jsonl")) for a in registry.training_curve_algos()}
    return draw({a: p for a, p in logs.items() if p}, Path(out))[0]


def figure7_forms(
    out: Path,
    seed: int = 0,
    env_path: Path | None = None,
    formation_path: Path | None = None,
    workers: int | None = None,
    record: bool = True,
    progress: bool = True,
) -> Path:
    """Fig. 7's companion (issue 40): the V formed by the shipped rsac and the newer entries, with their forming and
    settling times and the physical bound on forming (``results/fig7_forms.png``, ``fig7_forms_table.md``,
    ``v_shape/forming_bound.json``)."""
    from repro.experiments.forming_bound import forming_bound
    from repro.io import write_json
    from repro.viz.forming import figure7_forms as draw
    from repro.viz.forming import write_forms_table

    env_path = env_path or CONFIG_DIR / "env.yaml"
    formation_path = formation_path or CONFIG_DIR / "formations" / "v_shape.yaml"
    env_cfg, formation = load_env_config(env_path), load_formation_config(formation_path)
    controllers = registry.fig7_form_controllers()
    jobs = [(c, seed, str(out), str(env_path), str(formation_path), record) for c in controllers]
    done = _run_parallel(v_shape_job, jobs, workers or min(len(jobs), os.cpu_count() or 1), progress, "V-shape runs")
    by_name = {r["controller"]: r for r in done}
    runs = {c: (by_name[c]["trace"], read_json(Path(by_name[c]["dir"]) / "summary.json")) for c in controllers}
    bound = forming_bound(formation, env_cfg)
    write_json(bound, Path(out) / "v_shape" / "forming_bound.json")
    write_forms_table(runs, bound, Path(out))
    return draw(runs, bound, Path(out))
