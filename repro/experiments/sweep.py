"""Sweeps as independent jobs, run serially or on Ray (``repro sweep train|eval|robustness``).

A job is a plain dict of everything that determines its result (what to run, the full env or
train config, seeds, the weights' SHA-1). Its key is the SHA-1 of that dict's canonical JSON,
and its result lives in ``OUT/jobs/<key>/`` (``job.json`` + ``summary.json``, written atomically
when the job ends). So a rerun skips every finished job, an interrupted sweep resumes where it
stopped, and two sweeps that share a job share its result.

Runners: ``serial`` (in this process) or Ray -- by default a local Ray started on this machine
with ``workers`` CPUs, or an existing cluster with ``address`` (``ray start --head`` on one
machine, ``ray start --address HEAD:6379`` on the others, then ``repro sweep ... --address
HEAD:6379`` on any of them; every node needs this package and the same checkout). Each Ray task runs exactly the serial
code (:func:`run_job`) with one
torch thread, so results are identical to the serial path.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable
from pathlib import Path

from repro.extras import require
from repro.io import read_json, write_json


def job_key(job: dict) -> str:
    """SHA-1 of what determines the result; ``tag`` (where a sweep shows the job) is not part of it,
    so the same condition reached from two axes is one job."""
    inputs = {k: v for k, v in job.items() if k != "tag"}
    return hashlib.sha1(json.dumps(inputs, sort_keys=True, default=str).encode()).hexdigest()[:16]


def job_dir(out: Path, job: dict) -> Path:
    return Path(out) / "jobs" / job_key(job)


# what an evaluation job's summary holds today: a finished job whose summary predates a key is run again
EVAL_SUMMARY_KEYS = (
    "distance_error_mean_m",
    "lost_leader_episodes",
    "command_rate_mean",
    "condition",
    "controller_assumes",
)


def is_done(out: Path, job: dict) -> bool:
    f = job_dir(out, job) / "summary.json"
    if not f.is_file():
        return False
    if job.get("kind") != "eval":
        return True
    try:
        return all(k in read_json(f) for k in EVAL_SUMMARY_KEYS)
    except Exception:  # an unreadable summary is not a result
        return False


# ----------------------------------------------------------------------------- the jobs
def eval_job(
    controller: str,
    env_cfg,
    max_speed: float,
    episodes: int,
    seed: int,
    tag: dict | None = None,
    checkpoint: str | None = None,
    controller_env=None,
) -> dict:
    """A random-motion evaluation (Fig. 8 protocol) under ``env_cfg``; ``tag`` labels it (not its result).

    ``controller_env``: the config the controller is built from (the nominal figures; default ``env_cfg``)."""
    from repro.config import resolve_repo_path
    from repro.control.factory import checkpoint_sha1

    job = {
        "kind": "eval",
        "controller": controller,
        "checkpoint": checkpoint,
        "weights_sha1": checkpoint_sha1(controller, resolve_repo_path(checkpoint) if checkpoint else None),
        "env": env_cfg.model_dump(),
        "max_speed": float(max_speed),
        "episodes": int(episodes),
        "seed": int(seed),
        "tag": tag or {},
    }
    from repro.control.factory import config_sha1

    if (cfg_sha1 := config_sha1(controller)) is not None:  # a retuned classical config is a new job
        job["config_sha1"] = cfg_sha1
    if controller_env is not None and controller_env != env_cfg:
        job["controller_env"] = controller_env.model_dump()
    from repro.control.onnx_policy import is_onnx

    if job["weights_sha1"] and not is_onnx(controller):  # a torch policy: what it computes in is part of its result
        from repro.learn.policy import INFERENCE_DTYPE

        job["inference"] = str(INFERENCE_DTYPE).removeprefix("torch.")
    return job


def train_job(name: str, train_cfg, env_cfg, seed: int, out_dir: str) -> dict:
    return {
        "kind": "train",
        "name": name,
        "train": train_cfg.model_dump(),
        "env": env_cfg.model_dump(),
        "seed": int(seed),
        "out_dir": str(out_dir),
    }


def run_job(job: dict) -> dict:
    """Run one job in this process; returns its summary (deterministic: no timings)."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    from repro.config import EnvConfig

    env_cfg = EnvConfig.model_validate(job["env"])
    if job["kind"] == "eval":
        from repro.control.onnx_policy import is_onnx

        if not is_onnx(job["controller"]):
            import torch

            torch.set_num_threads(1)
        from repro.config import resolve_repo_path
        from repro.experiments.random_motion import run_random_motion

        ck = resolve_repo_path(job["checkpoint"]) if job["checkpoint"] else None
        ctrl_cfg = EnvConfig.model_validate(job["controller_env"]) if job.get("controller_env") else None
        _, summary, _ = run_random_motion(
            job["controller"], job["max_speed"], job["episodes"], job["seed"], env_cfg, ck, controller_cfg=ctrl_cfg
        )
        return summary
    if job["kind"] == "train":
        from repro.config import TrainConfig
        from repro.control.factory import composer_factory
        from repro.experiments.validate import selection_for
        from repro.learn.train import train

        cfg = TrainConfig.model_validate(job["train"])
        res = train(
            cfg,
            env_cfg,
            job["seed"],
            Path(job["out_dir"]),
            resume=(Path(job["out_dir"]) / "resume.pt").is_file(),
            progress=False,
            command=f"repro sweep train ({job['name']}, seed {job['seed']})",
            composer=composer_factory(cfg, env_cfg),
            select=selection_for(cfg, job["name"]),
        )
        return {
            "name": job["name"],
            "seed": job["seed"],
            "out_dir": job["out_dir"],
            "final_eval": res.final_eval,
            "env_steps": res.env_steps,
        }
    raise ValueError(f"unknown job kind {job['kind']!r}")


def prune(out: Path, keep: list[dict]) -> int:
    """Delete job folders under ``out/jobs`` that no job of ``keep`` maps to; returns how many."""
    import shutil

    wanted = {job_key(j) for j in keep}
    root = Path(out) / "jobs"
    stale = [d for d in root.iterdir() if d.is_dir() and d.name not in wanted] if root.is_dir() else []
    for d in stale:
        shutil.rmtree(d)
    return len(stale)


def _store(out: Path, job: dict, summary: dict) -> None:
    d = job_dir(out, job)
    write_json(job, d / "job.json")
    write_json(summary, d / "summary.json")  # last: its presence marks the job done


# ----------------------------------------------------------------------------- runners
def run_jobs(
    jobs: list[dict],
    out: Path,
    runner: str = "ray",
    workers: int = 2,
    address: str | None = None,
    progress: Callable[[], None] | None = None,
) -> list[dict]:
    """Run every unfinished job; return all summaries in ``jobs`` order (finished ones read back)."""
    out = Path(out)
    todo = [j for j in unique_jobs(jobs) if not is_done(out, j)]
    if progress:
        for _ in range(len(unique_jobs(jobs)) - len(todo)):
            progress()
    if todo and runner == "serial":
        for j in todo:
            _store(out, j, run_job(j))
            if progress:
                progress()
    elif todo:
        _run_on_ray(todo, out, workers, address, progress)
    return [read_json(job_dir(out, j) / "summary.json") for j in jobs]


def unique_jobs(jobs: list[dict]) -> list[dict]:
    """``jobs`` without repeats (same key), in order."""
    seen, out = set(), []
    for j in jobs:
        k = job_key(j)
        if k not in seen:
            seen.add(k)
            out.append(j)
    return out


def map_tasks(
    fn: Callable, items: list, workers: int, address: str | None = None, progress: Callable[[], None] | None = None
) -> list:
    """``[fn(x) for x in items]`` as Ray tasks (serial in this process when ``workers <= 1`` and no
    ``address``); results in ``items`` order. ``repro figure`` runs its cells through this."""
    if workers <= 1 and not ray_address(address):
        out = []
        for x in items:
            out.append(fn(x))
            if progress:
                progress()
        return out
    ray = require("ray", "a Ray run (run it with --serial, or install Ray)")

    with _ray_session(workers, address):
        remote = ray.remote(num_cpus=1, max_retries=1)(fn)
        refs = [remote.remote(x) for x in items]
        pending = list(refs)
        while pending:
            _done, pending = ray.wait(pending, num_returns=1)
            if progress:
                progress()
        return ray.get(refs)


def ray_address(address: str | None) -> str | None:
    """The cluster a run was pointed at: ``--address``, else ``RAY_ADDRESS``; None means a private local Ray."""
    return address or os.environ.get("RAY_ADDRESS") or None


def check_reachable(address: str, timeout_s: float = 5.0) -> None:
    """Fail in one line, fast, when nothing listens at a ``HOST:PORT`` cluster address (Ray itself
    would retry for minutes, printing its internal warnings)."""
    import socket

    from repro.io import ReproError

    if address == "auto" or "://" in address:
        return  # Ray resolves these itself
    host, _, port = address.rpartition(":")
    if not host or not port.isdigit():
        raise ReproError(f"--address: expected HOST:PORT of a Ray head (`ray start --head` prints it), got {address!r}")
    try:
        with socket.create_connection((host, int(port)), timeout=timeout_s):
            pass
    except OSError as exc:
        raise ReproError(
            f"--address {address}: no Ray cluster answers there ({exc.strerror or exc}); "
            "start one with `ray start --head`, or drop --address to run on a local Ray"
        ) from None


class _ray_session:
    """Start a private local Ray (or join the cluster asked for) unless Ray is already up; shut down what we started.

    Without ``address`` (and without ``RAY_ADDRESS``) the run starts its own local Ray whatever
    clusters or stale address files the machine has (``address="local"``): a cluster the user
    started for something else is never joined by accident. Ray's own log lines stay out of the
    terminal (they go to its session folder)."""

    def __init__(self, workers: int, address: str | None):
        self.workers, self.address, self.started = workers, ray_address(address), False

    def __enter__(self):
        import logging

        ray = require("ray", "--address" if self.address else "a Ray run (run it with --serial, or install Ray)")

        if ray.is_initialized():
            return self
        env_vars = {"OMP_NUM_THREADS": "1", "CI": os.environ.get("CI", "1")}
        quiet = {"logging_level": logging.ERROR, "log_to_driver": False}
        if self.address:  # remote nodes get the variables through the runtime environment
            check_reachable(self.address)
            ray.init(address=self.address, runtime_env={"env_vars": env_vars}, **quiet)
        else:  # local workers inherit this process's environment (a runtime_env would add an agent: ~1 min here)
            os.environ.update(env_vars)
            ray.init(address="local", num_cpus=self.workers, include_dashboard=False, **quiet)
        self.started = True
        return self

    def __exit__(self, *exc):
        if self.started:
            import ray

            ray.shutdown()


def _run_on_ray(todo: list[dict], out: Path, workers: int, address: str | None, progress) -> None:
    ray = require("ray", "a Ray sweep (run it with --serial, or install Ray)")

    with _ray_session(workers, address):
        remote = ray.remote(num_cpus=1, max_retries=1)(run_job)
        pending = {remote.remote(j): j for j in todo}
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            for ref in done:
                job = pending.pop(ref)
                _store(out, job, ray.get(ref))  # written as each finishes: an interruption keeps them
                if progress:
                    progress()
