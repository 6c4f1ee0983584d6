"""The run catalogue (``configs/runs.yaml``): one row per run folder under ``checkpoints/``.

A row says what a folder of weights is and where it came from: its ``id`` (the folder under ``checkpoints/``), its
``role`` (``shipped``: a registry entry's weights; ``ablation``: a measured variant or diagnosis run; ``snapshot``: an
earlier release's shipped weights, kept to compare with), the config and commit that made it, its tags and its label
in the pages. A report table takes its runs by role and tag (:func:`runs`, :func:`labelled`), not by a list in code.
``repro runs list [--json]`` prints it; a test fails on a weights folder that is not catalogued, or a row without one.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field

from repro.io import REPO_ROOT, ConfigError

CATALOGUE = REPO_ROOT / "configs" / "runs.yaml"
CHECKPOINTS = REPO_ROOT / "checkpoints"
Role = Literal["shipped", "ablation", "snapshot"]


class Run(BaseModel):
    """One run folder: ``checkpoints/<id>``."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    id: str = Field(min_length=1)
    role: Role
    config: str | None = None  # the training config, relative to the repository (None: policy.json is the record)
    commit: str | None = None
    seed: int | None = None
    tags: tuple[str, ...] = ()
    label: str = ""
    labels: dict[str, str] = {}  # a tag's table names it otherwise than ``label``

    def label_for(self, tag: str) -> str:
        return self.labels.get(tag, self.label)

    @property
    def path(self) -> str:
        """The folder, relative to the repository root."""
        return f"checkpoints/{self.id}"

    @property
    def folder(self) -> Path:
        return REPO_ROOT / self.path

    @property
    def run(self) -> str:
        """The run without its seed folder (``ablations/rsac_fast`` of ``ablations/rsac_fast/seed0``)."""
        return self.id.rsplit("/", 1)[0] if self.id.rsplit("/", 1)[-1].startswith("seed") else self.id


class Catalogue(BaseModel):
    model_config = ConfigDict(extra="forbid")

    runs: list[Run]
    # the evaluations of runs the pages report, as data (each read by its own module through :func:`section`):
    # the measured variants (repro.experiments.ablations), the adaptive RSAC diagnosis runs (repro.report.diagnosis)
    variants: list[dict[str, Any]] = []
    diagnosis: dict[str, Any] = {}


@cache
def _load(path: Path = CATALOGUE) -> Catalogue:
    try:
        doc = yaml.safe_load(Path(path).read_text())
        cat = Catalogue.model_validate(doc)
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(f"{path}: cannot be read ({exc})") from None
    except ValueError as exc:
        first = str(exc).splitlines()
        raise ConfigError(f"{path}: {' '.join(first[1:3]) if len(first) > 2 else exc}") from None
    ids = [r.id for r in cat.runs]
    if dup := sorted({i for i in ids if ids.count(i) > 1}):
        raise ConfigError(f"{path}: runs listed twice: {', '.join(dup)}")
    return cat


def catalogue(path: Path = CATALOGUE) -> tuple[Run, ...]:
    """Every catalogued run, in the file's order (one-line :class:`~repro.io.ConfigError` on a bad file)."""
    return tuple(_load(path).runs)


def section(name: Literal["variants", "diagnosis"], path: Path = CATALOGUE) -> Any:
    """A section of the catalogue file other than its runs, as plain data (its reader validates it)."""
    return getattr(_load(path), name)


def runs(role: Role | None = None, tag: str | None = None) -> list[Run]:
    """The catalogued runs of a role and/or carrying a tag, in the catalogue's order."""
    return [r for r in catalogue() if (role is None or r.role == role) and (tag is None or tag in r.tags)]


def labelled(tag: str) -> tuple[tuple[str, str], ...]:
    """``(run, label)`` of each run (seed folders merged, first seed's label) tagged ``tag``, in catalogue order:
    what a report table iterates over."""
    out: dict[str, str] = {}
    for r in runs(tag=tag):
        out.setdefault(r.run, r.label_for(tag))
    return tuple(out.items())


def weight_folders(root: Path = CHECKPOINTS) -> list[str]:
    """Every folder under ``root`` that holds weights (``*.pt``), relative to the repository."""
    return sorted({str(p.parent.relative_to(REPO_ROOT)) for p in Path(root).rglob("*.pt")})
