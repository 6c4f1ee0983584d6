"""``repro runs ...``: the run catalogue (``configs/runs.yaml``, :mod:`repro.runs`)."""

from __future__ import annotations

import json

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
