"""``repro train | check | export | tune | ladder``: make controllers."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

import typer

from repro import registry
from repro.cli.common import TRAINABLE, check_controller, console, fail, guarded, pin_threads
from repro.config import CONFIG_DIR, load_env_config, load_train_config


@guarded
def train_cmd(
    name: str = typer.Argument(..., help=f"What to train: {TRAINABLE}."),
    config: Path | None = typer.Option(None, help="Training config; default: the registry's config of NAME."),
    env_config: Path | None = typer.Option(
        None, help="Environment config; default: the training config's env: (configs/env.yaml if none)."
    ),
    seed: int = typer.Option(0, min=0, help="Seed (>= 0)."),
    out: Path | None = typer.Option(None, help="Output folder; default runs/NAME/seedN."),
    resume: bool = typer.Option(False, help="Continue a killed run from out/resume.pt."),
    force: bool = typer.Option(False, help="Overwrite a run already in --out."),
    steps: int | None = typer.Option(None, min=1, help="Override the env-step budget (>= 1; smoke runs)."),
    threads: int | None = typer.Option(
        None, min=1, max=64, help="Override the config's torch_threads (1 when two trainings share 2 cores)."
    ),
    progress: bool = typer.Option(True, help="Show a progress bar."),
    record: Path | None = typer.Option(None, help="Also write the training curves to this .rrd."),
):
    """Train a controller with motion-augmented episodes; writes weights, log and provenance."""
    from repro.config import parse_model

    if name not in registry.trainable():
        fail(f"unknown algorithm {name!r}; choose one of {', '.join(registry.trainable())}")
    spec = registry.get(name)
    path = config or (spec.train_path)
    cfg = load_train_config(path)
    if cfg.algo != spec.algo:
        fail(f"{path}: algo: is {cfg.algo!r} but {name} trains with {spec.algo!r}")
    if steps is not None:
        cfg = parse_model(
            type(cfg),
            {**cfg.model_dump(), "total_steps": steps, "eval_every_steps": min(cfg.eval_every_steps, steps)},
            f"{path} (with --steps)",
        )
    if threads is not None:
        cfg = cfg.model_copy(update={"torch_threads": threads})
    env_cfg = load_env_config(env_config or (CONFIG_DIR.parent / cfg.env if cfg.env else CONFIG_DIR / "env.yaml"))
    out = out or Path("runs") / name / f"seed{seed}"
    command = "repro " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    if spec.learned:
        from repro.control.factory import composer_factory
        from repro.experiments.validate import selection_for
        from repro.learn.train import train

        res = train(
            cfg,
            env_cfg,
            seed,
            out,
            resume=resume,
            progress=progress,
            command=command,
            force=force,
            composer=composer_factory(cfg, env_cfg),
            select=selection_for(cfg, name, progress),
        )
    else:
        from repro.extras import require
        from repro.learn.run_folder import check_out_dir

        require("stable_baselines3", f"repro train {name}")
        from repro.learn.sb3_baselines import train_sb3

        check_out_dir(out, resume=False, force=force)
        res = train_sb3(cfg, env_cfg, seed, out, progress=progress, command=command)
    if record:
        from repro.viz.recording import write_training_recording

        write_training_recording(out / "log.jsonl", record)
    console.print(
        f"trained {name} seed {seed}: {res.env_steps} env steps in {res.wall_time_s / 60:.1f} min; "
        f"final eval {res.final_eval}; outputs in {out}"
    )


@guarded
def check_cmd(
    task: str = typer.Argument(..., help="pendulum-p (only cos, sin observed) | pendulum-v (only the velocity)."),
    algo: str = typer.Option(
        registry.DEFAULT_CONTROLLER, help="rsac | rsac_critic_prev_action | sac, or a registry RSAC variant."
    ),
    seed: int = typer.Option(0, min=0, help="Seed (>= 0)."),
    steps: int | None = typer.Option(None, min=1, help="Env steps (default: the config's, 50k)."),
    config: Path = typer.Option(CONFIG_DIR / "checks" / "pendulum.yaml", help="The check's learner config."),
    eval_every: int = typer.Option(5000, min=1, help="Evaluate every N env steps."),
    eval_episodes: int = typer.Option(10, min=1, help="Deterministic evaluation episodes."),
    out: Path = typer.Option(Path("out/check"), help="Folder for summary.json and learning_curve.png."),
    progress: bool = typer.Option(True, help="Show a progress bar."),
):
    """Learner check: the formation learner's code on Pendulum-v1 behind an observation mask (a standard POMDP)."""
    from repro.learn.pomdp_check import ALGOS, TASKS, run_check

    if task not in TASKS:
        fail(f"unknown task {task!r}; choose one of {', '.join(TASKS)}")
    if algo not in ALGOS:
        fail(f"--algo: unknown {algo!r}; choose one of {', '.join(ALGOS)}")
    s = run_check(task, algo, load_train_config(config), seed, out, steps, eval_every, eval_episodes, progress)
    from repro.viz.figures import learning_curve

    learning_curve(s, Path(out) / "learning_curve.png")
    console.print(
        f"{task} {algo} seed {seed}: final eval return {s['final_eval_return']:.0f} after {s['env_steps']} steps "
        f"(bar >= -300; random ~ -1,200); {out}/summary.json, learning_curve.png"
    )


@guarded
def export_cmd(
    name: str = typer.Argument(
        ...,
        help="A trained controller of the registry: "
        + " | ".join(n for n in registry.evaluable() if registry.get(n).learned),
    ),
    checkpoint: Path | None = typer.Option(None, help="Policy folder (default checkpoints/NAME/seed0)."),
    which: str | None = typer.Option(None, help="best | final weights (default: the ones the registry entry loads)."),
    out: Path = typer.Option(..., "-o", "--out", help="The .onnx file to write."),
):
    """Export a trained actor to ONNX (LSTM state as explicit inputs/outputs); run it with --controller onnx:FILE."""
    check_controller(name)
    spec = registry.get(name)
    if not spec.learned:
        fail(
            f"export: {name} is not a trained policy; choose one of "
            f"{', '.join(n for n in registry.evaluable() if registry.get(n).learned)}"
        )
    if which not in (None, "best", "final"):
        fail(f"--which: choose best or final (got {which!r})")
    from repro.learn.export import export_policy
    from repro.learn.policy import deployed_weights

    folder = checkpoint or spec.checkpoint()
    if folder is None:
        fail(f"{name} has no weights to export")
    which = which or deployed_weights(folder, spec.weights)
    meta = export_policy(folder, out, which)
    console.print(
        f"wrote {out}: {meta['algo']} ({'LSTM' if meta['recurrent'] else 'MLP'} {meta['hidden']}), "
        f"max |torch - onnxruntime| {meta['max_abs_diff']:.1e} over 200 steps"
    )


@guarded
def ladder_cmd(
    rungs: str = typer.Option("a,b,c,d,e", help="Comma-separated rungs (a: easiest ... e: the paper's)."),
    seed: int = typer.Option(0, min=0, help="Training seed (>= 0)."),
    steps: int | None = typer.Option(None, min=1, help="Env-step budget per run (default: the registry configs')."),
    train: bool = typer.Option(True, help="Train missing runs (--no-train: evaluate what exists)."),
    results: Path = typer.Option(Path("results"), help="Results folder (ladder/<rung>/<controller>/)."),
    progress: bool = typer.Option(True, help="Show progress bars."),
):
    """The difficulty ladder: train RSAC and SAC-MLP on rungs that each add one difficulty, evaluate with the tuned
    PID."""
    from repro.experiments.ladder import LEARNERS, RUNGS, evaluate_rung, ladder_table, train_rung
    from repro.io import atomic_write_text

    names = [r.strip() for r in rungs.split(",") if r.strip()]
    known = {r.name: r for r in RUNGS}
    for n in names:
        if n not in known:
            fail(f"--rungs: unknown rung {n!r}; choose from {', '.join(known)}")
    pin_threads()
    for n in names:
        if train:
            for learner in LEARNERS:
                train_rung(known[n], learner, seed, steps, progress=progress)
        for c, s in evaluate_rung(known[n], seed, results).items():
            console.print(
                f"rung ({n}) {c}: {s['distance_error_mean_m']:.3f} m, {s['angle_error_mean_deg']:.1f} deg, "
                f"lost {s['lost_leader_episodes']}/{s['episodes']}"
            )
    table = ladder_table(results)
    atomic_write_text(Path(results) / "ladder_table.md", table)
    console.print(table, markup=False, highlight=False)
