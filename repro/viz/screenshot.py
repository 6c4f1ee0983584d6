"""Screenshots of recordings with the real Rerun viewer, headless (no display needed).

Needs a Vulkan driver (Debian: ``mesa-vulkan-drivers``, software rendering). Starts
``rerun --headless`` on a free loopback port, opens the file, waits until it is loaded, sets
the time, saves a screenshot, and kills the viewer's whole process group.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

from repro.io import ReproError


class ViewerUnavailable(ReproError):
    """The headless viewer cannot start here (no Vulkan driver or no rerun binary)."""


def vulkan_available() -> bool:
    """True when a Vulkan driver manifest is installed (e.g. Mesa's software lavapipe)."""
    icd = Path("/usr/share/vulkan/icd.d")
    return icd.is_dir() and any(icd.glob("*.json"))


def _rerun_exe() -> str:
    exe = Path(sys.executable).with_name("rerun")
    return str(exe) if exe.exists() else (shutil.which("rerun") or "rerun")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def screenshot(
    recording: str | Path,
    out: str | Path,
    time_s: float | None = None,
    size: str = "1600x900",
    timeout_s: float = 60.0,
    settle_s: float = 1.0,
) -> Path:
    from rerun.experimental import ViewerClient

    if not vulkan_available():
        raise ViewerUnavailable("no Vulkan driver found (install Debian's mesa-vulkan-drivers)")
    recording, out = Path(recording).resolve(), Path(out).resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    port = _free_port()
    env = {**os.environ, "CI": "1"}
    proc = subprocess.Popen(
        [
            _rerun_exe(),
            "--headless",
            "--port",
            str(port),
            "--bind",
            "127.0.0.1",
            "--hide-welcome-screen",
            "--window-size",
            size,
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env=env,
        start_new_session=True,
    )
    try:
        deadline = time.monotonic() + timeout_s
        client = None
        while client is None:
            try:
                client = ViewerClient.connect(f"rerun+http://127.0.0.1:{port}/proxy")
            except Exception:
                if time.monotonic() > deadline or proc.poll() is not None:
                    raise ViewerUnavailable("the headless Rerun viewer did not start") from None
                time.sleep(0.3)
        client.open(str(recording))
        while True:
            st = client.get_state()
            if not getattr(st, "loading", None):
                break
            if time.monotonic() > deadline:
                raise TimeoutError(f"{recording}: still loading after {timeout_s:.0f} s")
            time.sleep(0.2)
        time.sleep(0.5)
        if time_s is not None:
            client.set_time("sim_time", duration=float(time_s), play_state="paused")
        time.sleep(settle_s)  # let it draw (a large recording on a busy machine needs longer)
        client.save_screenshot(str(out))
        t_end = time.monotonic() + 10
        while not out.exists() and time.monotonic() < t_end:
            time.sleep(0.1)
        return out
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
