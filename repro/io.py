"""Generic I/O below everything else: errors, atomic writes, JSON, the git commit.

Nothing here imports torch, SAPIEN or any other part of ``repro``, so every module (and the
CLI's error handling) can use it without pulling in heavy dependencies.

Errors: :class:`ReproError` is the base of every error a user can cause (a bad config, a bad
checkpoint, a bad recording, a bad CLI value). The CLI turns it into one line and exit 2.
"""

from __future__ import annotations

import json
import os
import subprocess
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager, suppress
from pathlib import Path
from typing import Any


def find_repo_root() -> Path:
    """The repository whose configs, URDF and weights the package reads: the source tree it runs from (an editable
    install, ``./reproduce.sh``); for a package installed into site-packages (``pip install .``), ``$REPRO_ROOT``, or
    else the repository the command runs in (the working directory or one above it)."""
    here = Path(__file__).resolve().parent.parent
    if (here / "configs" / "env.yaml").is_file():
        return here
    if env := os.environ.get("REPRO_ROOT"):
        return Path(env).resolve()
    cwd = Path.cwd().resolve()
    for p in (cwd, *cwd.parents):
        if (p / "configs" / "env.yaml").is_file() and (p / "repro").is_dir():
            return p
    return here


REPO_ROOT = find_repo_root()
TMP_PREFIX = ".tmp-repro-"  # every temporary file or folder we write starts with this


class ReproError(ValueError):
    """An error caused by the user's input: printed as one line, exit code 2."""


class ConfigError(ReproError):
    """A configuration file or value is missing, unreadable or invalid."""


class CheckpointError(ReproError):
    """A checkpoint file is missing, truncated or not one of ours."""


class RecordingError(ReproError):
    """A Rerun recording is missing, truncated or not a recording."""


class OutputError(ReproError):
    """An output location cannot be written (permissions, full disk, another writer)."""


def _umask_mode(mode: int = 0o666) -> int:
    cur = os.umask(0)
    os.umask(cur)
    return mode & ~cur


def atomic_write_bytes(path: Path, write: Callable[[str], object]) -> None:
    """Call ``write(tmp_path)`` then rename over ``path``: readers never see half a file.

    The file gets the usual permissions (0644 under the common umask), not mkstemp's 0600.
    On any failure (full disk, Ctrl-C) the temporary file is removed and ``path`` is untouched.
    """
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f"{TMP_PREFIX}{path.name}.", dir=path.parent)
    except OSError as exc:
        raise OutputError(f"{path}: cannot write here ({exc.strerror or exc})") from None
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, _umask_mode())
        os.replace(tmp, path)
    except OSError as exc:
        _unlink(tmp)
        raise OutputError(f"{path}: could not be written ({exc.strerror or exc})") from None
    except BaseException:
        _unlink(tmp)
        raise


def atomic_write_text(path: Path, text: str) -> None:
    atomic_write_bytes(path, lambda tmp: Path(tmp).write_text(text))


def write_json(obj: Any, path: Path) -> None:
    atomic_write_text(path, json.dumps(obj, indent=2, sort_keys=False, default=str) + "\n")


def read_json(path: Path, error: type[ReproError] = CheckpointError) -> dict:
    path = Path(path)
    if not path.is_file():
        raise error(f"{path}: file not found")
    try:
        data = json.loads(path.read_bytes().decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise error(f"{path}: not valid JSON ({getattr(exc, 'msg', exc)})") from None
    if not isinstance(data, dict):
        raise error(f"{path}: expected a JSON object")
    return data


def _unlink(p: str | Path) -> None:
    with suppress(OSError):
        os.unlink(p)


@contextmanager
def staged_dir(final: Path) -> Iterator[Path]:
    """Write an output *set* into a temporary sibling folder, then move each file into ``final``.

    Either every file of the set lands, or none does (the temp folder is removed on failure).
    Files already in ``final`` that the set does not write are left alone.
    """
    final = Path(final)
    try:
        final.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f"{TMP_PREFIX}{final.name}.", dir=final.parent))
    except OSError as exc:
        raise OutputError(f"{final}: cannot write here ({exc.strerror or exc})") from None
    try:
        yield tmp
        final.mkdir(parents=True, exist_ok=True)
        for f in sorted(tmp.iterdir()):
            os.chmod(f, _umask_mode(0o777 if f.is_dir() else 0o666))
            os.replace(f, final / f.name)
    except OSError as exc:
        raise OutputError(f"{final}: could not be written ({exc.strerror or exc})") from None
    finally:
        _rmtree(tmp)


def _rmtree(p: Path) -> None:
    import shutil

    shutil.rmtree(p, ignore_errors=True)


def clean_stale_temp(folder: Path) -> int:
    """Remove temporary files and folders a killed writer left in ``folder``; returns how many."""
    folder = Path(folder)
    n = 0
    if not folder.is_dir():
        return 0
    for p in folder.iterdir():
        if p.name.startswith(TMP_PREFIX) or (p.name.startswith(".") and ".pt." in p.name):  # .pt.: pre-0.2 temp names
            _rmtree(p) if p.is_dir() else _unlink(p)
            n += 1
    return n


@contextmanager
def folder_lock(folder: Path, what: str) -> Iterator[None]:
    """An exclusive lock on an output folder: a second writer is refused, not raced."""
    import fcntl

    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fh = open(folder / ".lock", "w")  # noqa: SIM115 -- held open for the lock's whole life, closed in `finally`
    except OSError as exc:
        raise OutputError(f"{folder}: cannot write here ({exc.strerror or exc})") from None
    try:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            raise OutputError(
                f"{folder}: another {what} is writing into this folder; wait for it or choose another --out"
            ) from None
        yield
    finally:
        fh.close()
        _unlink(folder / ".lock")


def git_commit() -> str:
    """HEAD of the repository, with ``-dirty`` if tracked code or configs differ from it."""
    try:
        sha = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True, timeout=5
        ).stdout.strip()
        # code and configs only: weights, logs and results being written do not make the code dirty
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no", "--", ".", ":!checkpoints", ":!results"],
            cwd=REPO_ROOT,
            capture_output=True,
            text=True,
            timeout=5,
        ).stdout.strip()
        return (sha or "unknown") + ("-dirty" if dirty else "")
    except Exception:
        return "unknown"
