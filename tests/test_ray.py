"""Ray only where asked: local runs ignore clusters they were not pointed at; a dead address fails in one line."""

import json
import os
import secrets
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.xdist_group("ray")  # one worker runs every test that starts Ray or a head

ROOT = Path(__file__).resolve().parents[1]
REPRO = [sys.executable, "-c", "from repro.cli import main; main()"]
ADDRESS_FILE = Path("/tmp/ray/ray_current_cluster")  # where `ray start --head` leaves the cluster's address
SWEEP = ["sweep", "eval", "--controllers", "pid", "--speeds", "1.0", "--episodes", "1", "--workers", "1"]


def run_cli(*args, timeout=240, env=None):
    e = {k: v for k, v in os.environ.items() if k != "RAY_ADDRESS"}  # only what the test asks for
    e.update({"RAY_USAGE_STATS_ENABLED": "0", **(env or {})})
    return subprocess.run([*REPRO, *map(str, args)], capture_output=True, text=True, timeout=timeout, cwd=ROOT, env=e)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def ray_head(tmp_path):
    """A real `ray start --head` on its own port, stopped by PID; the address file is put back as it was.

    Ray >= 2.61 starts every cluster with token authentication (``RAY_AUTH_MODE=token`` by default), and a
    head needs its token before it starts: the head and every client of this test share one through
    ``RAY_AUTH_TOKEN`` (what a user exports, or ``ray get-auth-token --generate`` writes to ~/.ray);
    older Rays ignore it."""
    had = ADDRESS_FILE.read_bytes() if ADDRESS_FILE.exists() else None
    port = _free_port()
    token = {"RAY_AUTH_TOKEN": secrets.token_hex(16)}
    log = (tmp_path / "ray.log").open("w")
    ray_bin = Path(sys.executable).with_name("ray")
    p = subprocess.Popen(
        [str(ray_bin), "start", "--head", f"--port={port}", "--num-cpus=1", "--include-dashboard=false", "--block"],
        stdout=log,
        stderr=subprocess.STDOUT,
        env={**os.environ, "RAY_USAGE_STATS_ENABLED": "0", **token},
        start_new_session=True,
    )
    deadline = time.monotonic() + 90
    while time.monotonic() < deadline and "Ray runtime started" not in (tmp_path / "ray.log").read_text():
        assert p.poll() is None, (tmp_path / "ray.log").read_text()[-500:]
        time.sleep(0.5)
    head = {"address": f"127.0.0.1:{port}", "proc": p, "env": token}
    try:
        yield head
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGTERM)
            try:
                p.wait(30)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
        if had is None:
            ADDRESS_FILE.unlink(missing_ok=True)
        else:
            ADDRESS_FILE.write_bytes(had)


def test_address_with_no_cluster_fails_in_one_line(tmp_path):
    r = run_cli(*SWEEP, "--address", "127.0.0.1:1", "--out", tmp_path / "o", timeout=60)
    assert r.returncode == 2
    assert len([x for x in (r.stdout + r.stderr).splitlines() if x.strip()]) == 1, r.stdout + r.stderr
    assert "127.0.0.1:1" in r.stderr and "ray start --head" in r.stderr
    assert not (tmp_path / "o" / "jobs").exists()  # nothing ran
    r = run_cli(*SWEEP, "--out", tmp_path / "o", timeout=60, env={"RAY_ADDRESS": "127.0.0.1:1"})
    assert r.returncode == 2 and "127.0.0.1:1" in r.stderr  # RAY_ADDRESS is asked for, just as --address


@pytest.mark.slow
def test_local_runs_ignore_a_live_head_and_its_stale_address_file(ray_head, tmp_path):
    # workers 2: the local path starts Ray (one worker would run in this process)
    local = [*SWEEP[:-1], "2"]
    r = run_cli(*local, "--out", tmp_path / "live", env=ray_head["env"])
    assert r.returncode == 0, r.stderr[-800:]
    assert "ray" not in r.stderr.lower()  # Ray's own log lines stay out of the terminal
    r = run_cli(*SWEEP, "--address", ray_head["address"], "--out", tmp_path / "cluster", env=ray_head["env"])
    assert r.returncode == 0, r.stderr[-800:]  # asked for: it runs on that cluster
    a = json.loads(next((tmp_path / "live" / "jobs").glob("*/summary.json")).read_text())
    b = json.loads(next((tmp_path / "cluster" / "jobs").glob("*/summary.json")).read_text())
    assert a["distance_error_mean_m"] == b["distance_error_mean_m"]  # the same job, wherever it ran
    os.killpg(ray_head["proc"].pid, signal.SIGTERM)
    ray_head["proc"].wait(60)
    r = run_cli(*local, "--out", tmp_path / "stale", env=ray_head["env"])
    assert r.returncode == 0, r.stderr[-800:]  # a stopped cluster's address file is not joined either
