"""Sweeps: content-hash job keys, skip/resume, Ray == serial, and the robustness outputs."""

import json

import pytest

from repro.config import EnvConfig
from repro.experiments import sweep as S
from repro.sim.condition import with_condition


def test_job_keys_change_with_every_input_and_nothing_else():
    a = S.eval_job("pid", EnvConfig(), 1.0, 2, 0)
    assert S.job_key(a) == S.job_key(S.eval_job("pid", EnvConfig(), 1.0, 2, 0))
    for other in (
        S.eval_job("pid_tuned", EnvConfig(), 1.0, 2, 0),
        S.eval_job("pid", EnvConfig(), 1.1, 2, 0),
        S.eval_job("pid", EnvConfig(), 1.0, 3, 0),
        S.eval_job("pid", EnvConfig(), 1.0, 2, 1),
        S.eval_job("pid", with_condition(EnvConfig(), packet_loss=0.1), 1.0, 2, 0),
    ):
        assert S.job_key(other) != S.job_key(a)


def test_a_rerun_skips_finished_jobs_and_an_interrupted_sweep_resumes(tmp_path, monkeypatch):
    jobs = [S.eval_job(c, EnvConfig(), 1.0, 1, 0) for c in ("pid", "pid_tuned", "pid_observer")]
    calls = []
    real = S.run_job
    monkeypatch.setattr(S, "run_job", lambda j: calls.append(j["controller"]) or real(j))
    first = S.run_jobs(jobs, tmp_path, runner="serial")
    assert calls == ["pid", "pid_tuned", "pid_observer"]
    (S.job_dir(tmp_path, jobs[1]) / "summary.json").unlink()  # as if killed before that job finished
    again = S.run_jobs(jobs, tmp_path, runner="serial")
    assert calls[3:] == ["pid_tuned"] and again == first
    tagged = dict(jobs[0], tag={"axis": "elsewhere"})  # a tag says where a sweep shows a job: not an input
    assert S.job_key(tagged) == S.job_key(jobs[0])
    assert json.loads((S.job_dir(tmp_path, jobs[0]) / "job.json").read_text()) == json.loads(json.dumps(jobs[0]))


@pytest.mark.slow
@pytest.mark.xdist_group("ray")
def test_local_ray_with_two_workers_gives_the_serial_results(tmp_path):
    jobs = [
        S.eval_job(c, with_condition(EnvConfig(), packet_loss=0.3), 1.0, 2, 0)
        for c in ("pid", "pid_tuned", "pid_observer")
    ]
    serial = S.run_jobs(jobs, tmp_path / "serial", runner="serial")
    ray = S.run_jobs(jobs, tmp_path / "ray", runner="ray", workers=2)
    assert ray == serial


def test_packet_loss_holds_the_last_measurement_and_zero_loss_changes_nothing():
    import numpy as np

    from repro.config import SensingConfig
    from repro.sim.sensing import RelativePoseSensor

    truth = [np.array([2.0 + 0.1 * k, 0.0, 0.0]) for k in range(400)]

    def run(loss, seed=0):
        s = RelativePoseSensor(SensingConfig(delay_s=0.0, packet_loss=loss), 0.1)
        rng = np.random.default_rng(seed)
        return np.array([s.reset(truth[0], rng)] + [s.push(t, rng) for t in truth[1:]])

    none, lossy = run(0.0), run(0.3)
    repeats = np.mean(np.all(lossy[1:] == lossy[:-1], axis=1))
    assert 0.25 < repeats < 0.35  # ~30 % of the periods repeat the previous measurement exactly
    assert not np.any(np.all(none[1:] == none[:-1], axis=1))
    base = RelativePoseSensor(SensingConfig(delay_s=0.0), 0.1)  # packet_loss absent = 0: the old noise stream
    rng = np.random.default_rng(0)
    assert np.array_equal(np.array([base.reset(truth[0], rng)] + [base.push(t, rng) for t in truth[1:]]), none)


@pytest.mark.slow
def test_robustness_quick_sweep_writes_tables_figures_and_recordings(tmp_path):
    from typer.testing import CliRunner

    from repro.cli import app

    r = CliRunner().invoke(
        app,
        [
            "sweep",
            "robustness",
            "--controllers",
            "pid,pid_observer",
            "--episodes",
            "1",
            "--quick",
            "--serial",
            "--out",
            str(tmp_path),
        ],
    )
    assert r.exit_code == 0, r.output
    data = json.loads((tmp_path / "robustness.json").read_text())
    axes = {row["axis"] for row in data["rows"]}
    stationary = {"delay_s", "packet_loss", "noise_m", "max_speed", "mass_scale", "accel_limit_scale", "delay_x_loss"}
    assert axes == stationary | {"jitter_s", "burst_len", "delay_step_up", "delay_step_down"}  # + issue 39's network
    steps = [r for r in data["median_rows"] if r["axis"] == "delay_step_up"]
    assert steps and all("peak_after_step_m" in r and "recovery_s" in r for r in steps)
    assert set(data["degradation"]) == {"pid", "pid_observer"}
    assert {r["controller"] for r in data["median_rows"]} == {"pid", "pid_observer"}
    assert all(r["weights_seed"] is None for r in data["rows"])  # classical: no weights
    job = json.loads(next((tmp_path / "jobs").glob("*/job.json")).read_text())
    summ = json.loads((next((tmp_path / "jobs").glob("*/job.json")).parent / "summary.json").read_text())
    assert summ["controller_assumes"]["delay_s"] == 0.1  # every controller is built from the nominal config
    assert job["env"]["sensing"]["delay_s"] == summ["condition"]["delay_s"]
    for f in ("robustness_axes.png", "robustness_delay_loss.png", "robustness.md"):
        assert (tmp_path / f).stat().st_size > 1000
    recs = sorted(p.name for p in (tmp_path / "recordings").glob("*.rrd"))
    assert len(recs) == 5 and "delay_x_loss_0.5x0.5.rrd" in recs and "delay_s_0.7.rrd" in recs


def test_sweep_train_runs_each_name_and_seed_once(tmp_path):
    from typer.testing import CliRunner

    from repro.cli import app

    args = ["sweep", "train", "--names", "sac", "--seeds", "0,1", "--steps", "300", "--serial", "--out", str(tmp_path)]
    r = CliRunner().invoke(app, args)
    assert r.exit_code == 0, r.output
    for s in (0, 1):
        meta = json.loads((tmp_path / "runs" / "sac" / f"seed{s}" / "policy.json").read_text())
        assert meta["seed"] == s and meta["env_steps"] >= 300
    before = sorted(p.stat().st_mtime_ns for p in (tmp_path / "runs").rglob("policy.json"))
    assert CliRunner().invoke(app, args).exit_code == 0  # both jobs are done: nothing retrains
    assert sorted(p.stat().st_mtime_ns for p in (tmp_path / "runs").rglob("policy.json")) == before


def test_a_job_whose_summary_predates_the_current_keys_runs_again(tmp_path):
    from repro.experiments.sweep import EVAL_SUMMARY_KEYS, is_done, job_dir
    from repro.io import write_json

    job = {"kind": "eval", "controller": "pid", "tag": {}}
    d = job_dir(tmp_path, job)
    write_json({"distance_error_mean_m": 0.1}, d / "summary.json")  # an old summary: no command rate, no condition
    assert not is_done(tmp_path, job)
    write_json({k: 0 for k in EVAL_SUMMARY_KEYS}, d / "summary.json")
    assert is_done(tmp_path, job)
