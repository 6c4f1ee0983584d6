"""Render the results pages with Jinja2: ``results/report.md``, ``RESULTS.md`` and the README's results block.

The templates hold prose and Jinja2 expressions only; every value comes from
:mod:`repro.report.tables` (read from result files). Undefined names fail loudly
(``StrictUndefined``), and every page is written atomically (a temporary file, then a rename).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import jinja2

from repro import results as R
from repro.io import REPO_ROOT, atomic_write_text
from repro.report import common, paper_figures, prose, tables

TEMPLATES = Path(__file__).parent / "templates"
RESULTS_TEMPLATE = REPO_ROOT / "docs" / "RESULTS.md.j2"
DIAGNOSIS_TEMPLATE = REPO_ROOT / "docs" / "diagnosis.md.j2"  # rendered to docs/diagnosis.md with the same context
README_START, README_END = "<!-- results:start -->", "<!-- results:end -->"


def environment(folder: Path) -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(folder)),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        autoescape=False,
    )


def render(template: Path, context: dict) -> str:
    return environment(template.parent).get_template(template.name).render(**context)


def results_context(results: Path, checkpoints: Path) -> dict:
    """Everything ``docs/RESULTS.md.j2`` may name: the values and the per-variant helpers."""
    values = tables.verdict_values(results, checkpoints)
    ctx: dict[str, Any] = {k: v.strip() if isinstance(v, str) else v for k, v in values.items()}
    ctx["prose"] = prose.values(results, checkpoints)
    from repro.report import fresh, headline, residual

    ctx.update(residual.values(results, checkpoints))
    ctx.update(fresh.values(results, checkpoints))
    from repro.report import network

    ctx.update(network.values(results))
    from repro.report import network_tuning

    ctx.update(network_tuning.values(results))
    from repro.report import residual_delay0

    ctx.update(residual_delay0.values(results))
    from repro.report import topology

    ctx.update(topology.values(results))
    from repro.report import column_cost

    ctx.update(column_cost.values(results))
    ctx["FIG8_COMPACT"] = headline.fig8_compact(results).strip()
    ctx["variant"] = lambda name: paper_figures._variant_phrase(results, name)
    ctx["phases"] = lambda name: common._phases(
        common.load_json(R.path("random_motion_summary", results, controller=name, speed=1.0)) or {}
    )
    return ctx


def write_report(results: Path, checkpoints: Path) -> Path:
    out = Path(results) / R.REPORT_MD
    atomic_write_text(out, render(TEMPLATES / "report.md.j2", tables.report_sections(results, checkpoints)))
    return out


def write_results_page(template: Path, out: Path, results: Path, checkpoints: Path) -> Path:
    atomic_write_text(out, wrap_prose(render(template, results_context(results, checkpoints))))
    return out


def wrap_prose(text: str, width: int = 110, longest: int = 300) -> str:
    """Fold a generated prose line longer than ``longest`` characters at ``width`` (Markdown joins the lines of a
    paragraph again); tables, headings and fenced code are left as they are."""
    import textwrap

    out, fenced = [], False
    for line in text.split("\n"):
        if line.lstrip().startswith("```"):
            fenced = not fenced
        if fenced or len(line) <= longest or line.lstrip().startswith(("|", "#")):
            out.append(line)
            continue
        lead = line[: len(line) - len(line.lstrip())]
        bullet = lead + ("  " if line.lstrip().startswith(("- ", "* ")) else "")
        out.append(
            textwrap.fill(
                line, width, initial_indent="", subsequent_indent=bullet, break_long_words=False, break_on_hyphens=False
            )
        )
    return "\n".join(out)


def _between(text: str, start: str, end: str, block: str) -> str:
    if start not in text or end not in text:
        return text
    head, rest = text.split(start, 1)
    _, tail = rest.split(end, 1)
    return f"{head}{start}\n{block}\n{end}{tail}"


def update_readme(readme: Path, results: Path, checkpoints: Path) -> None:
    """Replace what lies between the README's results markers (numbers from files: ``repro.report.headline``)."""
    text = readme.read_text()
    from repro.report import headline

    block = {
        "headline": headline.headline_table(results, checkpoints).strip(),
        "controllers": headline.controller_table(results).strip(),
    }
    text = _between(text, README_START, README_END, render(TEMPLATES / "readme_block.md.j2", block))
    atomic_write_text(readme, text)
