"""``repro eval validate`` and ``repro eval ablations`` (registered on ``repro eval`` by ``repro.cli.main``): candidates
on the held-out tuning seeds, and the measured variants of RESULTS.md."""
from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from repro.cli.common import EVALUABLE, check_controller, console, fail, guarded
from repro.config import CONFIG_DIR


@guarded
def eval_validate(controller: str = typer.Option(..., help=EVALUABLE),
                  checkpoints: str = typer.Option("", help="Comma-separated run folders or weights files (trained controllers)."),
                  env_config: Path = typer.Option(CONFIG_DIR / "env.yaml", help="The nominal environment config."),
                  out: Optional[Path] = typer.Option(None, help="Also write the rows as JSON here."),
                  workers: int = typer.Option(2, min=1, max=64, help="Worker processes."),
                  episodes: int = typer.Option(5, min=1, max=100, help="Episodes per condition: seeds 1000, 1001, ... "
                                               "(the same leader motions at every condition).")):
    """Candidates on the held-out tuning seeds (1000-1004): choose recipes or weights before any evaluation does."""
    from rich.progress import Progress

    from repro.experiments.validate import CONDITIONS, validate
    from repro.io import write_json
    check_controller(controller)
    cks = [c.strip() for c in checkpoints.split(",") if c.strip()] or [None]
    for ck in cks:
        if ck is not None and not Path(ck).exists():
            fail(f"--checkpoints: {ck} does not exist")
    with Progress(console=console) as bar:
        task = bar.add_task("validating", total=len(cks) * len(CONDITIONS))
        rows = validate([(controller, ck) for ck in cks], str(env_config), workers, progress=lambda: bar.advance(task),
                        episodes=episodes)
    for r in rows:
        console.print(f"{r['checkpoint'] or controller}: mean {r['mean_distance_m']:.4f} m over {len(CONDITIONS)} "
                      f"conditions, {r['lost']} lost")
    if out:
        write_json(rows, out)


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
