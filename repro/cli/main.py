"""The ``repro`` command line: one typer app; each file of this package is one group of commands.

Each command file parses, calls a library function and prints; heavy libraries (torch, SAPIEN,
Rerun, matplotlib) load inside the commands, so ``--help`` and bad-input errors answer at once.
Every error a user can cause is a ``ReproError`` (or a bad option value): one line on stderr,
exit code 2, nothing half-written.
"""

from __future__ import annotations

import sys

import typer

from repro.cli import eval as eval_cli
from repro.cli import eval_motion, eval_studies
from repro.cli import record as record_cli
from repro.cli import results as results_cli
from repro.cli import runs as runs_cli
from repro.cli import sweep as sweep_cli
from repro.cli import train as train_cli
from repro.cli import tune as tune_cli
from repro.cli.common import console, err_console

app = typer.Typer(
    help="Reproduce Li et al. 2024 (recurrent SAC leader-follower formation) in SAPIEN + Rerun.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
for _name, _fn in (
    ("train", train_cli.train_cmd),
    ("check", train_cli.check_cmd),
    ("export", train_cli.export_cmd),
    ("tune", tune_cli.tune_cmd),
    ("ladder", train_cli.ladder_cmd),
    ("figure", results_cli.figure_cmd),
    ("bench", results_cli.bench_cmd),
    ("report", results_cli.report_cmd),
):
    app.command(_name)(_fn)
app.add_typer(results_cli.world_app, name="world")
eval_cli.app.command("random-motion")(eval_motion.eval_random_motion)
eval_cli.app.command("path")(eval_motion.eval_path)
eval_cli.app.command("validate")(eval_studies.eval_validate)
eval_cli.app.command("ablations")(eval_studies.eval_ablations)
app.add_typer(eval_cli.app, name="eval")
app.add_typer(record_cli.app, name="record")
app.add_typer(sweep_cli.app, name="sweep")
app.add_typer(runs_cli.app, name="runs")


def main() -> None:
    """The console script: typer's app, with usage errors as one line (exit 2) instead of a panel."""
    import importlib

    from rich.markup import escape

    try:  # typer >= 0.2x vendors its own click; a separately installed click (ray needs one) is not typer's
        click = importlib.import_module("typer._click")
    except ImportError:
        click = importlib.import_module("click")
    NoArgsIsHelpError = click.exceptions.NoArgsIsHelpError  # click >= 8.2
    try:
        rv = app(standalone_mode=False)
    except (typer.Exit, getattr(click.exceptions, "Exit", typer.Exit)) as exc:
        sys.exit(exc.exit_code)
    except NoArgsIsHelpError as exc:
        console.print(exc.ctx.get_help() if exc.ctx else "see repro --help")
        sys.exit(0)
    except (typer.Abort, getattr(click.exceptions, "Abort", typer.Abort)):
        err_console.print("aborted")
        sys.exit(130)
    except click.exceptions.UsageError as exc:
        ctx = (
            f" (see 'repro {' '.join(exc.ctx.command_path.split()[1:])} --help')".replace("  ", " ") if exc.ctx else ""
        )
        err_console.print(f"[red]error:[/red] {escape(exc.format_message() + ctx)}", highlight=False, soft_wrap=True)
        sys.exit(2)
    except click.exceptions.ClickException as exc:
        err_console.print(f"[red]error:[/red] {escape(exc.format_message())}", highlight=False, soft_wrap=True)
        sys.exit(exc.exit_code)
    except KeyboardInterrupt:
        err_console.print("interrupted")
        sys.exit(130)
    sys.exit(rv if isinstance(rv, int) else 0)


if __name__ == "__main__":  # pragma: no cover
    main()
