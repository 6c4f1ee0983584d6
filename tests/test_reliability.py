"""Nothing lost, nothing misleading: refusals, one-line errors, atomic outputs, kill-and-resume."""

import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from repro.config import load_env_config, load_train_config
from repro.io import TMP_PREFIX, ConfigError, atomic_write_text, clean_stale_temp, staged_dir

ROOT = Path(__file__).resolve().parent.parent
REPRO = [sys.executable, "-c", "from repro.cli import main; main()"]


def run_cli(*args, timeout=300, **kw):
    return subprocess.run([*REPRO, *map(str, args)], capture_output=True, text=True, timeout=timeout, cwd=ROOT, **kw)


class _Result:
    def __init__(self, returncode: int, stdout: str, stderr: str):
        self.returncode, self.stdout, self.stderr = returncode, stdout, stderr


def run_cli_here(*args) -> _Result:
    """The console script (``repro.cli.main``) run in this process, as a user's shell would run it: its argv, its
    exit code, its stdout and stderr. For the error paths, which stop before any work: no interpreter start-up."""
    import contextlib
    import io

    from repro.cli import main

    out, err, argv = io.StringIO(), io.StringIO(), sys.argv
    sys.argv = ["repro", *map(str, args)]
    code = 0
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            main()
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
    finally:
        sys.argv = argv
    return _Result(code, out.getvalue(), err.getvalue())


def one_line_error(r) -> None:
    out = (r.stdout + r.stderr).strip()
    assert r.returncode == 2, out[-800:]
    assert "Traceback" not in out, out[-800:]
    assert len([ln for ln in out.splitlines() if ln.strip()]) <= 3, out


def tree_hash(d: Path) -> dict:
    return {
        str(p.relative_to(d)): hashlib.sha1(p.read_bytes()).hexdigest() for p in sorted(d.rglob("*")) if p.is_file()
    }


# ----------------------------------------------------------------------------- 1. no silent overwrite
@pytest.mark.parametrize("flag", [[], ["--resume"]])
def test_train_into_an_existing_run_refuses_and_keeps_it(tmp_path, flag):
    run = tmp_path / "run"
    shutil.copytree(ROOT / "checkpoints" / "sac" / "seed0", run)
    before = tree_hash(run)
    r = run_cli_here("train", "sac", "--steps", "30", "--out", run, "--no-progress", *flag)
    one_line_error(r)
    assert "--force" in r.stderr + r.stdout
    assert tree_hash(run) == before


@pytest.mark.slow
def test_resuming_a_finished_run_refuses_and_keeps_it(tmp_path):
    """A complete run with its resume state: --resume within the same budget has nothing to do and must not
    rewrite anything (it once re-wrote policy.json with empty final metrics)."""
    import yaml

    cfg = tmp_path / "tiny.yaml"
    base = load_train_config(ROOT / "configs" / "train" / "sac.yaml").model_dump()
    base.update(total_steps=300, warmup_steps=100, eval_every_steps=150, eval_episodes=1, batch_size=16, num_envs=1)
    cfg.write_text(yaml.safe_dump(base))
    run = tmp_path / "run"
    assert run_cli("train", "sac", "--config", cfg, "--out", run, "--no-progress").returncode == 0
    assert (run / "resume.pt").is_file()
    before = tree_hash(run)
    r = run_cli_here("train", "sac", "--config", cfg, "--out", run, "--no-progress", "--resume")
    one_line_error(r)
    assert "the run is complete" in r.stderr and tree_hash(run) == before


# ----------------------------------------------------------------------------- 3. one-line errors
@pytest.mark.slow
def test_bad_inputs_are_one_line_exit_2(tmp_path):
    ck = tmp_path / "empty_ck"
    ck.mkdir()
    shutil.copy(ROOT / "checkpoints" / "sac" / "seed0" / "policy.json", ck)
    (ck / "policy_best.pt").write_bytes(b"")
    latin = tmp_path / "latin1.yaml"
    latin.write_bytes(b"task:\n  bound_x: \xff\xfe\n")
    empty = tmp_path / "empty.yaml"
    empty.write_text("")
    bad_rrd = tmp_path / "bad.rrd"
    bad_rrd.write_text("not an rrd file\n")
    notjsonl = tmp_path / "log.jsonl"
    notjsonl.write_text("hello\nworld\n")
    rm = ["eval", "random-motion", "--controller"]
    cases = [
        [*rm, "sac", "--checkpoint", ck, "--episodes", "1", "--out", tmp_path / "o1"],
        ["world", "info", "--config", latin],
        ["world", "info", "--config", empty],
        [*rm, "pid", "--episodes", "1", "--seed", "-1", "--out", tmp_path / "o2"],
        ["train", "sac", "--steps", "0", "--out", tmp_path / "t0", "--no-progress"],
        ["train", "sac", "--steps", "-5", "--out", tmp_path / "t1", "--no-progress"],
        ["train", "sac", "--seed", "-1", "--out", tmp_path / "t2", "--no-progress"],
        [*rm, "pid", "--episodes", "1", "--out", "/proc/nope/out"],
        ["record", "screenshot", bad_rrd, "--time", "1", "-o", tmp_path / "s.png"],
        ["record", "screenshot", bad_rrd, "--time", "nan", "-o", tmp_path / "s.png"],
        ["record", "screenshot", bad_rrd, "-o", tmp_path / "missing" / "s.png"],
        ["record", "training", notjsonl, "-o", tmp_path / "t.rrd"],
        ["figure", "fig8", "--speeds", "nan", "--out", tmp_path / "f", "--no-record"],
        ["figure", "fig8", "--speeds", "0", "--out", tmp_path / "f", "--no-record"],
        ["figure", "fig8", "--speeds", "100", "--out", tmp_path / "f", "--no-record"],
        [*rm, "pid", "--checkpoint", "/nonexistent", "--episodes", "1", "--out", tmp_path / "o3"],
        ["eval", "path", "--leader", notjsonl, "--controller", "pid", "--out", tmp_path / "o4"],
        ["eval", "validate", "--controller", "rsac_residual", "--checkpoints", tmp_path / "nope"],
        ["eval", "validate", "--controller", "rsac", "--classical-config", ROOT / "configs/pid/observer_adaptive.yaml"],
        [
            "eval",
            "validate",
            "--controller",
            "pid_tuned",
            "--classical-config",
            ROOT / "configs/pid/observer_adaptive.yaml",
        ],
        ["eval", "validate", "--controller", "pid_observer_adaptive", "--classical-config", tmp_path / "nope.yaml"],
    ]
    for c in cases:
        one_line_error(run_cli_here(*c))
    one_line_error(run_cli(*cases[0]))  # and once through a real interpreter, as the shell runs it
    assert not (tmp_path / "t0").exists() and not (tmp_path / "t1").exists() and not (tmp_path / "o2").exists()


def test_resume_survives_a_partly_written_last_log_line(tmp_path):
    from repro.learn.run_folder import keep_log_before

    log = tmp_path / "log.jsonl"
    log.write_text(
        json.dumps({"episode": 0, "env_steps": 10}) + "\n" + json.dumps({"episode": 1, "env_steps": 20}) + '\n{"episo'
    )
    keep_log_before(log, 2)
    assert [json.loads(x)["episode"] for x in log.read_text().splitlines()] == [0, 1]


# ----------------------------------------------------------------------------- 4. atomic outputs
def test_staged_output_set_lands_whole_or_not_at_all(tmp_path):
    out = tmp_path / "out"
    with pytest.raises(RuntimeError), staged_dir(out) as tmp:
        (tmp / "summary.json").write_text("{}")
        raise RuntimeError("disk full while writing steps.csv")
    assert not (out / "summary.json").exists()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(TMP_PREFIX)]
    with staged_dir(out) as tmp:
        (tmp / "summary.json").write_text("{}")
        (tmp / "steps.csv").write_text("a\n")
    assert sorted(p.name for p in out.iterdir()) == ["steps.csv", "summary.json"]


def test_outputs_are_world_readable(tmp_path):
    p = tmp_path / "x.json"
    atomic_write_text(p, "{}")
    old = os.umask(0o022)
    os.umask(old)
    assert (p.stat().st_mode & 0o777) == (0o666 & ~old)


def test_stale_temp_files_are_cleaned(tmp_path):
    (tmp_path / f"{TMP_PREFIX}policy_best.pt.abc").write_bytes(b"half")
    (tmp_path / ".policy_best.pt.xyz").write_bytes(b"half")  # the name older versions used
    (tmp_path / "policy_best.pt").write_bytes(b"real")
    assert clean_stale_temp(tmp_path) == 2
    assert [p.name for p in tmp_path.iterdir()] == ["policy_best.pt"]


def test_eval_on_a_full_disk_leaves_nothing_half_written(tmp_path, monkeypatch):
    """A failing write (ENOSPC) in the middle of an output set: no summary.json without its steps.csv."""
    import errno

    from repro.experiments import summary as S

    real = Path.write_text

    def full(self, *a, **k):
        if self.name == "steps.csv":
            raise OSError(errno.ENOSPC, "No space left on device", str(self))
        return real(self, *a, **k)

    monkeypatch.setattr(Path, "write_text", full)
    from repro.io import OutputError

    with pytest.raises(OutputError, match="No space"):
        S.write_outputs(tmp_path / "out", {"a": 1}, [], {"latency_p50_us": 1.0})
    assert not (tmp_path / "out" / "summary.json").exists()
    assert not [p for p in tmp_path.rglob(f"{TMP_PREFIX}*")]


def test_two_writers_into_one_folder_are_refused(tmp_path):
    from repro.io import OutputError, folder_lock

    with (
        folder_lock(tmp_path, "evaluation"),
        pytest.raises(OutputError, match="another evaluation"),
        folder_lock(tmp_path, "evaluation"),
    ):
        pass


# ----------------------------------------------------------------------------- 5. silent acceptance
def test_empty_config_is_an_error(tmp_path):
    p = tmp_path / "env.yaml"
    p.write_text("")
    with pytest.raises(ConfigError, match="empty"):
        load_env_config(p)


def test_pid_with_a_checkpoint_is_refused():
    from repro.config import EnvConfig
    from repro.control.factory import make_controller
    from repro.io import ReproError

    with pytest.raises(ReproError, match="PID"):
        make_controller("pid", EnvConfig(), Path("/nonexistent"))


# ----------------------------------------------------------------------------- 6. UX
def test_eval_help_lists_every_evaluable_controller():
    from repro import registry

    r = run_cli("eval", "random-motion", "--help", env={**os.environ, "COLUMNS": "250"})  # no name wrapped
    for name in registry.evaluable():
        assert name in r.stdout


def test_help_does_not_import_torch_or_sapien():
    code = (
        "import sys; sys.argv=['repro','--help']\nfrom repro.cli import main\ntry: main()\nexcept SystemExit: pass\n"
        "print('HEAVY', [m for m in ('torch', 'sapien', 'rerun', 'matplotlib') if m in sys.modules])"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert "HEAVY []" in r.stdout, r.stdout[-300:]


# ----------------------------------------------------------------------------- property-based
N_CONFIG_CASES = 60

BAD_VALUES = st.one_of(
    st.just(float("nan")),
    st.just(float("inf")),
    st.just(-1e9),
    st.just(1e12),
    st.text(max_size=5),
    st.lists(st.integers(), max_size=2),
    st.just(None),
)
ENV_FIELDS = [
    ("task", "bound_x"),
    ("task", "episode_s"),
    ("robot", "wheel_radius"),
    ("world", "substeps"),
    ("sensing", "delay_s"),
    ("leader", "speed_max"),
    ("task", "reward_offset"),
    ("robot", "vx"),
]


@settings(max_examples=N_CONFIG_CASES, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(field=st.sampled_from(ENV_FIELDS), value=BAD_VALUES, unknown=st.booleans(), raw=st.binary(max_size=40))
def test_malformed_configs_are_one_line_config_errors(tmp_path, field, value, unknown, raw):
    import yaml

    p = tmp_path / "env.yaml"
    section, key = field
    data = {section: {key: value}}
    if unknown:
        data[section]["no_such_field"] = 1
    if raw and raw[0] % 3 == 0:  # a bad encoding or a truncated file
        p.write_bytes(b"task:\n  bound_x: " + raw)
    else:
        p.write_text(yaml.safe_dump(data))
    before = sorted(tmp_path.iterdir())
    try:
        cfg = load_env_config(p)
    except ConfigError as exc:
        msg = str(exc)
        assert "\n" not in msg and str(p) in msg
    else:  # only a value that is valid after all may pass, and then it must be what was asked
        assert (raw and raw[0] % 3 == 0) or getattr(getattr(cfg, section), key) == value
    assert sorted(tmp_path.iterdir()) == before  # nothing written


@settings(max_examples=20, deadline=None)
@given(steps=st.integers(max_value=0), algo=st.sampled_from(["rsac", "sac"]))
def test_train_config_overrides_are_validated(steps, algo):
    from repro.config import parse_model

    cfg = load_train_config(ROOT / "configs" / "train" / f"{algo}.yaml")
    with pytest.raises(ConfigError, match="total_steps"):
        parse_model(type(cfg), {**cfg.model_dump(), "total_steps": steps}, "x.yaml")


# ----------------------------------------------------------------------------- fault test: kill, resume
FAULT_KILLS = 2


def _train_cmd(out: Path, cfg: Path) -> list[str]:
    return [
        *REPRO,
        "train",
        "rsac",
        "--config",
        str(cfg),
        "--out",
        str(out),
        "--seed",
        "3",
        "--no-progress",
        "--resume",
    ]


@pytest.mark.slow
def test_kill_at_random_moments_then_resume_equals_an_uninterrupted_run(tmp_path):
    import random

    import torch

    cfg = tmp_path / "tiny.yaml"
    base = load_train_config(ROOT / "configs" / "train" / "rsac.yaml").model_dump()
    base.update(
        total_steps=1200,
        warmup_steps=100,
        eval_every_steps=100,
        eval_episodes=1,
        batch_size=4,
        hidden=16,
        torch_threads=1,
        seq_len=8,
        burn_in=4,
    )
    import yaml

    cfg.write_text(yaml.safe_dump(base))
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    ref, killed = tmp_path / "ref", tmp_path / "killed"
    r = subprocess.run(_train_cmd(ref, cfg), capture_output=True, text=True, timeout=600, env=env)
    assert r.returncode == 0, r.stderr[-800:]
    rnd = random.Random(0)
    n_ref = len((ref / "log.jsonl").read_text().splitlines())
    assert n_ref >= 3, f"the reference run logged {n_ref} episodes: lengthen it so kills can land between episodes"
    log = killed / "log.jsonl"

    def logged() -> int:
        return len(log.read_text().splitlines()) if log.is_file() else 0

    interrupted = 0
    for _ in range(FAULT_KILLS):
        # Kill by progress, not by wall clock: a fixed fraction of the reference run's time misses when the first
        # (cold-cache) run is slower than the later ones. Wait for a random episode count short of the end, then a
        # random fraction of a second more, so the kill lands anywhere in collection, update or checkpoint save.
        target = rnd.randint(1, n_ref - 2)
        p = subprocess.Popen(_train_cmd(killed, cfg), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
        deadline = time.monotonic() + 600
        while p.poll() is None and logged() < target and time.monotonic() < deadline:
            time.sleep(0.02)
        time.sleep(rnd.uniform(0.0, 0.5))
        still_running = p.poll() is None
        p.send_signal(signal.SIGKILL)
        p.wait()
        interrupted += int(still_running and logged() < n_ref)
    assert interrupted >= 1, "no kill landed inside a run"
    r = subprocess.run(_train_cmd(killed, cfg), capture_output=True, text=True, timeout=600, env=env)
    assert r.returncode == 0 or "the run is complete" in r.stderr, r.stderr[-800:]  # a last kill may land after the end

    def rows(d):  # wall-clock fields differ by nature
        drop = {"wall_time_s", "steps_per_s", "torch_threads"}
        return [
            {k: v for k, v in json.loads(x).items() if k not in drop}
            for x in (d / "log.jsonl").read_text().splitlines()
        ]

    assert rows(killed) == rows(ref)
    for f in ("policy_final.pt", "policy_best.pt"):
        a, b = (torch.load(d / f, weights_only=True)["actor"] for d in (ref, killed))
        assert all(torch.equal(a[k], b[k]) for k in a), f
    assert not [p.name for p in killed.iterdir() if p.name.startswith((TMP_PREFIX, "."))]
