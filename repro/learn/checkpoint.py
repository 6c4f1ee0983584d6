"""Checkpoints that load without executing code, written atomically.

A shipped policy is two files: ``policy_best.pt`` (tensors only, read with
``torch.load(..., weights_only=True)``) and ``policy.json`` (architecture, configs and
provenance). A missing, empty, truncated or foreign file raises :class:`CheckpointError` with
one clear line; the CLI turns it into exit code 2.
"""
from __future__ import annotations

from pathlib import Path

import torch

from repro.io import CheckpointError, atomic_write_bytes, read_json

__all__ = ["CheckpointError", "save_tensors", "load_tensors", "read_json"]


def save_tensors(obj: dict, path: Path) -> None:
    atomic_write_bytes(path, lambda tmp: torch.save(obj, tmp))


def load_tensors(path: Path, required: tuple[str, ...] = ()) -> dict:
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: checkpoint not found")
    if path.stat().st_size == 0:
        raise CheckpointError(f"{path}: empty file (0 bytes): not a checkpoint")
    try:
        obj = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # truncated zip, pickle with code, wrong format ...
        first = (str(exc).strip().splitlines() or [""])[0][:120]
        raise CheckpointError(f"{path}: not a readable repro checkpoint ({type(exc).__name__}: {first})") from None
    if not isinstance(obj, dict) or any(k not in obj for k in required):
        raise CheckpointError(f"{path}: not a repro checkpoint (expected keys {list(required)})")
    return obj
