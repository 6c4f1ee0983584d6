"""Checkpoints that load without executing code, written atomically.

A shipped policy is two files: ``policy.pt`` (tensors only, read with
``torch.load(..., weights_only=True)``) and ``policy.json`` (architecture, configs and
provenance). A missing, truncated or foreign file raises :class:`CheckpointError` with one
clear line; the CLI turns it into exit code 2.
"""
from __future__ import annotations

import json
import os
import subprocess
import tempfile
from pathlib import Path
from typing import Any

import torch

from repro.config import REPO_ROOT


class CheckpointError(ValueError):
    """A checkpoint file is missing, truncated or not one of ours."""


def atomic_write_bytes(path: Path, write) -> None:
    """Call ``write(tmp_path)`` then rename over ``path``: readers never see half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    os.close(fd)
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def save_tensors(obj: dict, path: Path) -> None:
    atomic_write_bytes(path, lambda tmp: torch.save(obj, tmp))


def write_json(obj: Any, path: Path) -> None:
    def w(tmp):
        Path(tmp).write_text(json.dumps(obj, indent=2, sort_keys=False, default=str) + "\n")
    atomic_write_bytes(path, w)


def load_tensors(path: Path, required: tuple[str, ...] = ()) -> dict:
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: checkpoint not found")
    try:
        obj = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # truncated zip, pickle with code, wrong format ...
        raise CheckpointError(f"{path}: not a readable repro checkpoint ({type(exc).__name__}: {str(exc).splitlines()[0][:120]})") from None
    if not isinstance(obj, dict) or any(k not in obj for k in required):
        raise CheckpointError(f"{path}: not a repro checkpoint (expected keys {list(required)})")
    return obj


def read_json(path: Path) -> dict:
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: metadata file not found")
    try:
        data = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise CheckpointError(f"{path}: not valid JSON ({exc.msg} at line {exc.lineno})") from None
    if not isinstance(data, dict):
        raise CheckpointError(f"{path}: expected a JSON object")
    return data


def git_commit() -> str:
    try:
        sha = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True, timeout=5).stdout.strip()
        # code and configs only: weights, logs and results being written do not make the code dirty
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", ".", ":!checkpoints", ":!results"],
                               cwd=REPO_ROOT, capture_output=True, text=True, timeout=5).stdout.strip()
        return (sha or "unknown") + ("-dirty" if dirty else "")
    except Exception:
        return "unknown"
