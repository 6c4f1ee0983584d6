"""Render the results pages with Jinja2: ``results/report.md``, ``RESULTS.md`` and the README's results block.

The templates hold prose and Jinja2 expressions only; every value comes from
:mod:`repro.report.tables` (read from result files). Undefined names fail loudly
(``StrictUndefined``), and every page is written atomically (a temporary file, then a rename).
"""
from __future__ import annotations

from pathlib import Path

import jinja2

from repro.io import REPO_ROOT, atomic_write_text
from repro.report import prose, tables

TEMPLATES = Path(__file__).parent / "templates"
RESULTS_TEMPLATE = REPO_ROOT / "docs" / "RESULTS.md.j2"
README_START, README_END = "<!-- results:start -->", "<!-- results:end -->"
INTRO_START, INTRO_END = "<!-- intro:start -->", "<!-- intro:end -->"


def environment(folder: Path) -> jinja2.Environment:
    return jinja2.Environment(loader=jinja2.FileSystemLoader(str(folder)), undefined=jinja2.StrictUndefined,
                              keep_trailing_newline=True, autoescape=False)


def render(template: Path, context: dict) -> str:
    return environment(template.parent).get_template(template.name).render(**context)


def results_context(results: Path, checkpoints: Path) -> dict:
    """Everything ``docs/RESULTS.md.j2`` may name: the values and the per-variant helpers."""
    ctx = {k: v.strip() if isinstance(v, str) else v for k, v in tables.verdict_values(results, checkpoints).items()}
    ctx["prose"] = prose.values(results, checkpoints)
    ctx["variant"] = lambda name: tables._variant_phrase(results, name)
    ctx["phases"] = lambda name: tables._phases(tables.load_json(results / "random_motion" / name / "v1.0" / "summary.json") or {})
    return ctx


def write_report(results: Path, checkpoints: Path) -> Path:
    out = Path(results) / "report.md"
    atomic_write_text(out, render(TEMPLATES / "report.md.j2", tables.report_sections(results, checkpoints)))
    return out


def write_results_page(template: Path, out: Path, results: Path, checkpoints: Path) -> Path:
    atomic_write_text(out, render(template, results_context(results, checkpoints)))
    return out


def _between(text: str, start: str, end: str, block: str) -> str:
    if start not in text or end not in text:
        return text
    head, rest = text.split(start, 1)
    _, tail = rest.split(end, 1)
    return f"{head}{start}\n{block}\n{end}{tail}"


def update_readme(readme: Path, results: Path, checkpoints: Path) -> None:
    """Replace what lies between the README's intro markers and its results markers (numbers from files)."""
    text = readme.read_text()
    text = _between(text, INTRO_START, INTRO_END, render(TEMPLATES / "readme_intro.md.j2", results_context(results, checkpoints)))
    text = _between(text, README_START, README_END,
                    render(TEMPLATES / "readme_block.md.j2", tables.readme_sections(results, checkpoints)))
    atomic_write_text(readme, text)
