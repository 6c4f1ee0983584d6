"""``repro runs ...``: the run catalogue (``configs/runs.yaml``, :mod:`repro.runs`)."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from repro.cli.common import console, guarded

app = typer.Typer(
    help="The run catalogue: every folder of weights under checkpoints/, its role and provenance.", no_args_is_help=True
)


@app.command("list")
@guarded
def runs_list(
    role: str | None = typer.Option(None, help="Only this role: shipped | ablation | snapshot."),
    tag: str | None = typer.Option(None, help="Only the runs carrying this tag."),
    as_json: bool = typer.Option(False, "--json", help="Print JSON (a list of runs) instead of a table."),
) -> None:
    """Every catalogued run: id, role, folder, config, commit, tags and label."""
    from rich.table import Table

    from repro import runs
    from repro.cli.common import fail

    if role is not None and role not in ("shipped", "ablation", "snapshot"):
        fail(f"--role: choose shipped, ablation or snapshot (got {role!r})")
    rows = runs.runs(role=role, tag=tag)  # type: ignore[arg-type]  # checked above
    if as_json:
        print(json.dumps([{**r.model_dump(), "path": r.path} for r in rows], indent=1))
        return
    table = Table("id", "role", "config", "commit", "tags", "label")
    for r in rows:
        table.add_row(r.id, r.role, r.config or "-", (r.commit or "-")[:12], ", ".join(r.tags), r.label[:60])
    console.print(table)
    console.print(f"{len(rows)} runs (configs/runs.yaml)")


@app.command("pin-base")
@guarded
def runs_pin_base(
    folders: list[Path] = typer.Argument(..., help="Residual run folders (with policy.json) that pin no base yet."),
) -> None:
    """Pin, in a residual run that predates 0.19.0, the base of the repository's configs/pid/ as they are now.

    A residual run records the base it was trained with (policy.json's residual_base) and loading it builds that
    base. A run trained before 0.19.0 recorded only its base's name, and its committed results were evaluated on the
    configs of their time: pin the base those results came from (the commit of the results), then evaluate again."""
    from repro.control.factory import base_pin
    from repro.io import CheckpointError, git_commit, read_json, write_json

    for folder in folders:
        meta_path = folder / "policy.json"
        meta = read_json(meta_path)
        residual = (meta.get("train_config") or {}).get("residual")
        if not residual:
            raise CheckpointError(f"{meta_path}: not a residual run (its train_config has no residual: section)")
        if meta.get("residual_base"):
            console.print(
                f"{folder}: already pins {meta['residual_base']['controller']} ({meta['residual_base']['sha1'][:12]})"
            )
            continue
        pin = base_pin(residual["base"])
        pin["pinned_after_training"] = (
            f"pinned at {git_commit()} to configs/pid/ as then; trained at {meta.get('git_commit')}: the base its "
            "results were evaluated on, which may differ from the one it was trained with"
        )
        write_json({**meta, "residual_base": pin}, meta_path)
        console.print(f"{folder}: pinned {pin['controller']} ({pin['sha1'][:12]})")
