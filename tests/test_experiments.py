"""End-to-end smoke tests on tiny settings: eval, figure and recording paths for every controller."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from repro import registry
from repro.config import EnvConfig, FormationConfig, TaskConfig, load_formation_config
from repro.control.factory import make_controller
from repro.experiments.random_motion import run_random_motion
from repro.experiments.v_shape import first_time, run_v_shape

SHORT = EnvConfig(task=TaskConfig(episode_s=2.0))
SUMMARY_KEYS = {
    "controller",
    "experiment",
    "episodes",
    "seeds",
    "distance_error_mean_m",
    "distance_error_std_m",
    "angle_error_mean_deg",
    "angle_error_std_deg",
    "config",
}
TIMING_KEYS = {"latency_p50_us", "latency_p99_us", "peak_rss_mb", "cpu_percent", "commit", "torch_threads"}


@pytest.mark.parametrize("controller", ["rsac", "sac", "pid"])
def test_random_motion_every_controller(controller):
    traces, s, tm = run_random_motion(controller, 0.8, 2, 0, SHORT)
    assert SUMMARY_KEYS | {"max_speed"} <= set(s)
    assert not (TIMING_KEYS & set(s)) and set(tm) >= TIMING_KEYS  # machine-specific numbers live apart
    assert s["seeds"] == [0, 1] and s["episodes"] == 2 and s["max_speed"] == 0.8
    assert all(len(t.times) == 21 for t in traces)  # whole episodes, no early termination
    assert np.isfinite(s["distance_error_mean_m"]) and tm["latency_p50_us"] > 0


def test_every_controller_sees_the_same_episodes():
    a, _, _ = run_random_motion("pid", 1.0, 2, 5, SHORT)
    b, _, _ = run_random_motion("rsac", 1.0, 2, 5, SHORT)
    for x, y in zip(a, b, strict=True):
        assert x.meta["leader_mode"] == y.meta["leader_mode"]
        assert np.array_equal(x.poses[0], y.poses[0])  # same start poses
        assert np.allclose(x.poses[:, 0], y.poses[:, 0])  # same leader path


def test_v_shape_every_follower_tracks_its_own_leader():
    f = load_formation_config("configs/formations/v_shape.yaml")
    trace, s, _ = run_v_shape("pid", SHORT, FormationConfig(**{**f.model_dump(), "duration_s": 2.0}))
    assert trace.leader_of == {"R2": "R1", "R3": "R1", "R4": "R2", "R5": "R3"}
    assert set(s["per_follower"]) == {"R2", "R3", "R4", "R5"} and set(s) >= SUMMARY_KEYS
    assert trace.poses.shape == (21, 5, 3)


def test_form_and_settle_times():
    t = np.arange(6) * 1.0
    assert first_time(t, np.array([0, 1, 0, 1, 1, 1], bool), hold=False) == 1.0
    assert first_time(t, np.array([0, 1, 0, 1, 1, 1], bool), hold=True) == 3.0
    assert first_time(t, np.array([0, 0, 0, 0, 0, 0], bool), hold=True) is None


def test_safe_controller_guards():
    c = make_controller("rsac", SHORT)
    c.reset()
    assert np.allclose(c.act(np.array([np.nan, 0.0, 0.1])), 0.0)
    assert c.flags["nonfinite_obs"]
    c.act(np.array([0.9, 0.0, 0.0], np.float32))
    assert c.flags["obs_clipped"]


def _repro(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "repro.cli", *args], capture_output=True, text=True, timeout=timeout)


def test_cli_eval_and_record(tmp_path):
    r = _repro(
        "eval",
        "random-motion",
        "--controller",
        "pid",
        "--max-speed",
        "0.6",
        "--episodes",
        "1",
        "--out",
        str(tmp_path / "rm"),
        "--record",
        str(tmp_path / "rm.rrd"),
    )
    assert r.returncode == 0, r.stdout + r.stderr
    s = json.loads((tmp_path / "rm" / "summary.json").read_text())
    assert (
        s["controller"] == "pid"
        and (tmp_path / "rm" / "steps.csv").is_file()
        and (tmp_path / "rm.rrd").stat().st_size > 0
    )
    r = _repro("record", "inspect", str(tmp_path / "rm.rrd"))
    assert r.returncode == 0 and "/tf/follower" in r.stdout


def test_cli_errors_are_one_line_exit_2(tmp_path):
    r = _repro("eval", "random-motion", "--controller", "lqr")
    assert r.returncode == 2 and "unknown controller" in r.stderr and "Traceback" not in r.stderr
    bad = tmp_path / "policy"
    bad.mkdir()
    (bad / "policy.json").write_text(
        '{"algo": "rsac", "architecture": {"recurrent": true, "hidden": 64, "obs_dim": 3, "act_dim": 3, '
        '"prev_action": false}}'
    )
    (bad / "policy_best.pt").write_bytes(b"PK\x03\x04 truncated")
    r = _repro("eval", "random-motion", "--controller", "rsac", "--episodes", "1", "--checkpoint", str(bad))
    assert r.returncode == 2 and "not a readable repro checkpoint" in r.stderr and "Traceback" not in r.stderr
    r = _repro("figure", "fig10")
    assert r.returncode == 2


def test_cli_help_lists_command_groups():
    r = _repro("--help")
    assert r.returncode == 0
    for group in ("train", "eval", "figure", "bench", "world", "record"):
        assert group in r.stdout


def test_figures_from_tiny_runs(tmp_path):
    from repro import paper

    png = paper.figure8(
        tmp_path, episodes=1, speeds=(0.5, 1.5), workers=1, record=True, progress=False, env_path=_short_env(tmp_path)
    )
    assert png.is_file() and (tmp_path / "fig8_table.md").is_file()
    assert (tmp_path / "random_motion" / "rsac" / "v1.5" / "episode0.rrd").is_file()
    png9 = paper.figure9(
        tmp_path, episodes=1, speeds=(0.5, 1.5), workers=1, record=False, progress=False, env_path=_short_env(tmp_path)
    )  # reuses the cached runs
    assert png9.is_file()
    table = (tmp_path / "fig9_table.md").read_text()
    assert "| 1.5 |" in table and "RSAC" in table
    from repro.report import write_report

    report = write_report(tmp_path, Path("checkpoints")).read_text()
    assert "| 0.5 |" in report and "| 1.5 |" in report and "RSAC" in report


def test_figure6_from_shipped_logs(tmp_path):
    from repro import paper

    png = paper.figure6(tmp_path)
    assert png.is_file() and "RSAC" in (tmp_path / "fig6_table.md").read_text()


def _short_env(tmp_path: Path) -> Path:
    p = tmp_path / "env_short.yaml"
    src = Path("configs/env.yaml").read_text().replace("episode_s: 20.0", "episode_s: 2.0")
    src = src.replace("robot: robot.yaml", f"robot: {Path('configs/robot.yaml').resolve()}")
    src = src.replace("world: world.yaml", f"world: {Path('configs/world.yaml').resolve()}")
    p.write_text(src)
    return p


@pytest.mark.slow
def test_figure7_every_controller(tmp_path):
    from repro import paper

    pngs = paper.figure7(tmp_path, workers=1, record=False, progress=False)
    assert [p.name for p in pngs] == ["fig7.png"] + [f"fig7_{c}.png" for c in registry.v_shape_controllers()[1:]]
    s = json.loads((tmp_path / "v_shape" / "pid_tuned" / "summary.json").read_text())
    assert s["time_to_form_s"] is not None  # the re-tuned PID reference forms the V


def test_ablation_registry_points_at_real_configs_and_runs(tmp_path):
    from repro.experiments.ablations import available, variants
    from repro.io import REPO_ROOT

    VARIANTS = variants()
    assert len({v.name for v in VARIANTS}) == len(VARIANTS)
    for v in VARIANTS:
        assert (REPO_ROOT / v.env_config).is_file(), v.env_config
    assert {v.name for v in available()} >= {v.name for v in VARIANTS if v.checkpoint is None}
    r = _repro("eval", "ablations", "--only", "pid_tuned_v1.0", "--episodes", "1", "--out", str(tmp_path))
    assert r.returncode == 0, r.stdout + r.stderr
    s = json.loads((tmp_path / "pid_tuned_v1.0" / "summary.json").read_text())
    assert s["variant"] == "pid_tuned_v1.0" and s["max_speed"] == 1.0 and s["episodes"] == 1
    assert s["distance_error_last_2s_m"] < s["distance_error_first_2s_m"]  # the PID closes its start offset
    r = _repro("eval", "ablations", "--only", "nope")
    assert r.returncode == 2 and "unknown variant" in r.stderr and "Traceback" not in r.stderr


def test_ladder_rungs_add_one_difficulty_each_and_tabulate(tmp_path):
    from repro.config import load_env_config
    from repro.experiments.ladder import RUNGS, evaluate_rung, ladder_table
    from repro.io import REPO_ROOT

    cfgs = [load_env_config(REPO_ROOT / r.env_config) for r in RUNGS]
    a, b, c, d, e = cfgs
    assert a.robot.max_linear_accel > 10 * b.robot.max_linear_accel and a.leader.modes == ["straight"]
    assert b.sensing.delay_s == 0 and c.sensing.delay_s == 0.1 and c.sensing.position_noise_std == 0
    assert d.sensing.position_noise_std > 0 and d.leader.modes == ["straight"] and len(e.leader.modes) == 5
    out = evaluate_rung(RUNGS[0], 0, tmp_path, root=tmp_path)  # no trained runs under tmp_path: the PID reference only
    assert set(out) == {"pid_tuned"} and out["pid_tuned"]["episodes"] == 10
    table = ladder_table(tmp_path)
    assert "| (a) |" in table and f"{out['pid_tuned']['distance_error_mean_m']:.3f}" in table


@pytest.mark.slow
def test_rerunning_a_figure_rewrites_identical_result_files(tmp_path):
    """Committed result files hold only reproducible numbers: a second run (caches removed) is byte-identical."""
    import hashlib
    import shutil

    def run_and_hash(d):
        r = _repro(
            "figure", "fig8", "--speeds", "1.0", "--episodes", "2", "--out", str(d), "--no-record", "--workers", "1"
        )
        assert r.returncode == 0, r.stderr[-500:]
        keep = [
            p
            for p in sorted(d.rglob("*"))
            if p.is_file()
            and p.suffix in (".json", ".csv", ".md", ".png")
            and p.name != "timing.json"
            and p.name != "steps.csv"
        ]
        return {str(p.relative_to(d)): hashlib.sha1(p.read_bytes()).hexdigest() for p in keep}

    first = run_and_hash(tmp_path / "a")
    second = run_and_hash(tmp_path / "b")
    assert first == second and any(k.endswith("summary.json") for k in first)
    assert all("latency" not in (tmp_path / "a" / k).read_text() for k in first if k.endswith("summary.json"))
    shutil.rmtree(tmp_path / "b")


@pytest.mark.slow
def test_training_throughput_timing_runs_the_shipped_config(tmp_path):
    """`repro bench --train-steps N` times a real `repro train rsac` end to end and extrapolates to 1M steps."""
    out = tmp_path / "throughput.json"
    r = _repro("bench", "--train-steps", "300", "--train-out", str(out))
    assert r.returncode == 0, r.stderr[-500:]
    t = json.loads(out.read_text())
    assert t["name"] == "rsac" and t["steps"] == 300 and t["wall_s"] > 0
    assert t["min_per_1m_steps"] == pytest.approx(t["wall_s"] * 1e6 / 300 / 60)
