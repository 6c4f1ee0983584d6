"""``repro eval validate`` and ``repro eval ablations`` (registered on ``repro eval`` by ``repro.cli.main``): candidates
on the held-out tuning seeds, and the measured variants of RESULTS.md."""

from __future__ import annotations

from pathlib import Path

import typer

from repro.cli.common import EVALUABLE, check_controller, console, fail, guarded
from repro.config import CONFIG_DIR


@guarded
def eval_validate(
    controller: str = typer.Option(..., help=EVALUABLE),
    checkpoints: str = typer.Option("", help="Comma-separated run folders or weights files (trained controllers)."),
    env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="The nominal environment config."),
    out: Path | None = typer.Option(None, help="Also write the rows as JSON here."),
    workers: int = typer.Option(2, min=1, max=64, help="Worker processes."),
    episodes: int = typer.Option(
        5,
        min=1,
        max=100,
        help="Episodes per condition: seeds FIRST-SEED, "
        "FIRST-SEED + 1, ... (the same leader motions at every condition).",
    ),
    first_seed: int = typer.Option(
        1000,
        min=0,
        help="The first episode's seed: 1000 (the tuning seeds); "
        "2000 and up are fresh motions that no tuning, selection or evaluation uses "
        "(the sweep's are 0-9).",
    ),
    against: str | None = typer.Option(
        None,
        help="Also run this classical entry on the same motions and "
        "compare every candidate with it episode by episode (paired 95 % "
        "intervals; e.g. a residual against its base alone).",
    ),
    classical_config: Path | None = typer.Option(
        None,
        help="Build the classical --controller from this "
        "config file instead of its registry config (a variant "
        "of its gains or its bank; its rows name the file).",
    ),
):
    """Candidates on held-out seeds (the tuning seeds 1000-1004 by default): choose recipes or weights before any
    evaluation does; with --against, each one's error over a reference's, paired, per condition."""
    from rich.progress import Progress

    from repro.experiments.validate import CONDITIONS, paired_against, validate
    from repro.io import write_json

    check_controller(controller)
    if against is not None:
        check_controller(against)
        from repro import registry

        if registry.get(against).learned:
            fail(f"--against: {against} is a trained controller; name a classical entry (it runs without weights)")
        if episodes < 2:
            fail("--against: pairs need --episodes >= 2")
    candidate = controller if classical_config is None else _classical_variant(controller, classical_config, env_config)
    cks: list[str | None] = [c.strip() for c in checkpoints.split(",") if c.strip()] or [None]
    for ck in cks:
        if ck is not None and not Path(ck).exists():
            fail(f"--checkpoints: {ck} does not exist")
    ref = [(against, None)] if against else []
    with Progress(console=console) as bar:
        task = bar.add_task("validating", total=(len(cks) + len(ref)) * len(CONDITIONS))
        rows = validate(
            ref + [(candidate, ck) for ck in cks],
            str(env_config),
            workers,
            progress=lambda: bar.advance(task),
            episodes=episodes,
            first_seed=first_seed,
        )
    base = rows[0] if ref else None
    for r in rows:
        console.print(
            f"{r['checkpoint'] or r.get('classical_config') or r['controller']}: mean "
            f"{r['mean_distance_m']:.4f} m over {len(CONDITIONS)} "
            f"conditions, {r['lost']} lost"
        )
        if base is not None and r is not base:
            r["paired"] = paired_against(r, base)
            mark = {"above": " ABOVE", "below": " below"}
            cells = [f"{c} {p['ratio']:.3f}{mark.get(p['verdict'], '')}" for c, p in r["paired"].items()]
            console.print(f"  over {against} (x, paired 95 %): " + "; ".join(cells))
    if out:
        write_json(rows, out)


def _classical_variant(controller: str, path: Path, env_config: Path = CONFIG_DIR / "env.yaml"):
    """``--classical-config``: the registry entry ``controller`` (a classical one) built from ``path``. The factory
    builds
    it once here, so a file that does not load as that entry's config fails in one line naming it and the field."""
    import dataclasses

    from repro import registry
    from repro.config import load_env_config
    from repro.control.factory import make_controller

    def variable(e: registry.ControllerSpec) -> bool:  # built from a classical config of its own, told nothing
        return bool(e.pid_config) and not e.learned and not e.oracle and e.topology == "predecessor"

    spec = registry.get(controller)
    if not variable(spec):
        fail(
            f"--classical-config: {controller} is not built from a classical config; choose one of "
            f"{', '.join(n for n, e in registry.REGISTRY.items() if variable(e))}"
        )
    if not path.is_file():
        fail(f"--classical-config: {path} does not exist")
    from repro.io import REPO_ROOT

    where = path.resolve()
    if where.is_relative_to(REPO_ROOT):  # rows name a repository file relative to the repository
        where = where.relative_to(REPO_ROOT)
    variant = dataclasses.replace(spec, pid_config=str(where))
    make_controller(variant, load_env_config(env_config))
    return variant


@guarded
def eval_ablations(
    only: str | None = typer.Option(None, help="Comma-separated variant names (default: all with weights)."),
    out: Path = typer.Option(Path("results/ablations"), help="Folder; one sub-folder per variant."),
    episodes: int = typer.Option(10, min=1, help="Episodes per variant, on seeds 0, 1, ..."),
):
    """The measured variants of RESULTS.md on the Fig. 8 protocol (configs/runs.yaml variants)."""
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
        console.print(
            f"{v.name}: {s['distance_error_mean_m']:.3f} m, {s['angle_error_mean_deg']:.1f} deg, "
            f"lost leader {s['lost_leader_episodes']}/{s['episodes']}"
        )
