"""Recordings hold what they should, read back without the viewer, and never change a rollout."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from repro.config import EnvConfig, FormationConfig, TaskConfig, load_formation_config
from repro.experiments.random_motion import run_random_motion
from repro.experiments.v_shape import run_v_shape
from repro.viz.inspect import inspect_recording, read_chunks, scalar_series
from repro.viz.recording import write_recording

RERUN = str(Path(sys.executable).with_name("rerun"))
SHORT = EnvConfig(task=TaskConfig(episode_s=3.0))


@pytest.fixture(scope="module")
def v_trace():
    f = load_formation_config("configs/formations/v_shape.yaml")
    f = FormationConfig(**{**f.model_dump(), "duration_s": 3.0})
    return run_v_shape("pid", SHORT, f)[:2]


def test_random_motion_recording_contents(tmp_path):
    traces, summary, _ = run_random_motion("pid", 1.0, 1, 0, SHORT)
    t = traces[0]
    path = write_recording(t, tmp_path / "rm.rrd", SHORT)["path"]
    info = inspect_recording(path)
    n = len(t.times)
    assert n == 31  # 30 control steps + the initial state
    for robot in ("leader", "follower"):
        assert info["entities"][f"/tf/{robot}"] == n
        assert info["entities"][f"/tf/{robot}/wheel_fl_joint"] == n
        assert any(e.startswith(f"/{robot}/") for e in info["entities"])  # URDF visuals
    assert info["steps"] == n and info["timelines"] == ["sim_time", "step"]
    assert info["duration_s"] == pytest.approx(3.0)
    assert info["blueprints"] == 1
    assert info["properties"]["controller"].strip('"') == "pid"
    steps, d = scalar_series(read_chunks(path), "/metrics/distance_error/follower")
    assert np.array_equal(steps, np.arange(n))
    assert np.allclose(d, t.distance_error["follower"])
    assert d.mean() == pytest.approx(summary["distance_error_mean_m"])
    _, lat = scalar_series(read_chunks(path), "/metrics/latency_us/follower")
    assert len(lat) == n - 1  # one controller call per control step


def test_v_shape_recording_contents_and_verify(tmp_path, v_trace):
    trace, summary = v_trace
    path = write_recording(trace, tmp_path / "v.rrd", SHORT)["path"]
    info = inspect_recording(path)
    for r in trace.names:
        assert info["entities"][f"/tf/{r}"] == len(trace.times)
    chunks = read_chunks(path)
    for f in trace.followers:
        _, d = scalar_series(chunks, f"/metrics/distance_error/{f}")
        assert np.allclose(d, trace.distance_error[f])
        assert info["entities"][f"/world/slots/{f}"] >= len(trace.times)
    all_d = np.concatenate([scalar_series(chunks, f"/metrics/distance_error/{f}")[1] for f in trace.followers])
    assert all_d.mean() == pytest.approx(summary["distance_error_mean_m"])
    r = subprocess.run([RERUN, "rrd", "verify", path], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr


def test_same_seed_recordings_compare_equal(tmp_path, v_trace):
    trace, _ = v_trace
    a = write_recording(trace, tmp_path / "a.rrd", SHORT)["path"]
    f = load_formation_config("configs/formations/v_shape.yaml")
    again, _, _ = run_v_shape("pid", SHORT, FormationConfig(**{**f.model_dump(), "duration_s": 3.0}))
    again.latency_ns = trace.latency_ns  # wall-clock latency is the one thing a seed cannot fix
    b = write_recording(again, tmp_path / "b.rrd", SHORT)["path"]
    r = subprocess.run([RERUN, "rrd", "compare", "--unordered", a, b], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]


def test_recording_does_not_change_the_rollout(tmp_path):
    (t1,), _, _ = run_random_motion("pid", 1.2, 1, 3, SHORT)
    write_recording(t1, tmp_path / "x.rrd", SHORT)
    (t2,), _, _ = run_random_motion("pid", 1.2, 1, 3, SHORT)
    assert np.array_equal(t1.poses, t2.poses) and np.array_equal(
        t1.distance_error["follower"], t2.distance_error["follower"]
    )


def test_inspect_rejects_garbage(tmp_path):
    from repro.io import RecordingError

    p = tmp_path / "bad.rrd"
    p.write_bytes(b"not a recording")
    with pytest.raises(RecordingError):
        inspect_recording(p)


@pytest.mark.viewer
def test_headless_viewer_shows_the_robots(tmp_path, v_trace):
    from repro.viz.screenshot import screenshot, vulkan_available

    if not vulkan_available():
        pytest.skip("no Vulkan driver (install mesa-vulkan-drivers) for the headless Rerun viewer")
    trace, _ = v_trace
    path = write_recording(trace, tmp_path / "v.rrd", SHORT)["path"]
    png = screenshot(path, tmp_path / "shot.png", time_s=2.0, size="800x450")
    from PIL import Image

    img = np.asarray(Image.open(png).convert("RGB")).astype(int)
    assert img.shape[0] >= 450
    # the chassis colour (orange, from the URDF) must be on screen in the 3D view
    orange = (img[..., 0] > 180) & (img[..., 1] > 80) & (img[..., 1] < 170) & (img[..., 2] < 90)
    assert orange.sum() > 50


def test_training_curves_recording(tmp_path):
    import json

    from repro.viz.recording import write_training_recording

    log = tmp_path / "log.jsonl"
    log.write_text(
        "".join(
            json.dumps(
                {
                    "episode": i,
                    "env_steps": 10 * i,
                    "return": float(i),
                    "alpha": 0.5,
                    **({"eval_return": 2.0 * i} if i % 5 == 4 else {}),
                }
            )
            + "\n"
            for i in range(20)
        )
    )
    path = write_training_recording(log, tmp_path / "train.rrd")["path"]
    chunks = read_chunks(path)
    ret = []
    for c in chunks:
        if c.entity_path == "/training/return":
            rb = c.to_record_batch()
            ret += [v[0] for v in rb.column(rb.schema.names.index("Scalars:scalars")).to_pylist()]
    assert ret == [float(i) for i in range(20)]
    assert inspect_recording(path)["entities"]["/training/eval/return"] == 4


def test_trajectory_at_time_t_has_no_point_from_after_t(tmp_path, v_trace):
    """Time-true paths: the strip logged at step k ends at the robot's pose at step k."""
    trace = v_trace[0]
    path = write_recording(trace, tmp_path / "v.rrd", SHORT)["path"]
    for i, name in enumerate(trace.names):
        rows = {}
        for c in read_chunks(path):
            if c.entity_path == f"/world/trajectories/{name}" and not c.is_static:
                rb = c.to_record_batch()
                steps, strips = (
                    rb.column(rb.schema.names.index("step")).to_pylist(),
                    rb.column(rb.schema.names.index("LineStrips3D:strips")),
                )
                rows.update({k: np.array(strips[j].as_py()[0]) for j, k in enumerate(steps)})
        assert sorted(rows) == list(range(len(trace.times)))
        for k, strip in rows.items():
            assert np.allclose(strip[-1, :2], trace.poses[k, i, :2], atol=1e-5)  # ends where the robot is at t_k
            assert np.allclose(strip[0, :2], trace.poses[0, i, :2], atol=1e-5)  # starts at the start
            future = trace.poses[k + 1 :, i, :2]
            if len(future):  # no point of the strip is a pose from after step k (unless the robot revisits it)
                past = trace.poses[: k + 1, i, :2]
                for q in strip[:, :2]:
                    assert np.min(np.linalg.norm(past - q, axis=1)) < 1e-5


def test_comparison_recording_holds_each_controller_with_equal_steps(tmp_path):
    from repro.viz.recording import write_comparison_recording

    traces = {c: run_random_motion(c, 1.0, 1, 4, SHORT)[0][0] for c in ("rsac", "pid")}
    path = write_comparison_recording(traces, tmp_path / "cmp.rrd", SHORT)["path"]
    chunks = read_chunks(path)
    ents = {c.entity_path for c in chunks}
    for c in traces:
        assert f"/{c}/metrics/distance_error/follower" in ents and f"/{c}/tf/follower" in ents
        steps, vals = scalar_series(chunks, f"/{c}/metrics/distance_error/follower")
        assert len(steps) == len(traces[c].times)
        assert np.allclose(vals, traces[c].distance_error["follower"])
    assert "/world/floor" in ents  # one shared scene


def test_training_recording_holds_the_evaluation_episodes_on_train_step(tmp_path):
    from repro.config import LeaderConfig, load_train_config
    from repro.learn.train import train
    from repro.viz.recording import write_training_recording

    easy = EnvConfig(
        leader=LeaderConfig(modes=["straight"], speed_min=0.1, speed_max=0.3), task=TaskConfig(episode_s=5.0)
    )
    cfg = load_train_config("configs/train/sac.yaml").model_copy(
        update={
            "total_steps": 300,
            "warmup_steps": 100,
            "eval_every_steps": 100,
            "eval_episodes": 2,
            "batch_size": 16,
            "num_envs": 1,
            "torch_threads": 1,
        }
    )  # one pair: evaluations fall between rounds, and 8 pairs' first round would pass 300 steps
    train(cfg, easy, 0, tmp_path / "run", progress=False)
    info = write_training_recording(tmp_path / "run" / "log.jsonl", tmp_path / "train.rrd")
    evals = [
        json.loads(x)["env_steps"]
        for x in (tmp_path / "run" / "log.jsonl").read_text().splitlines()
        if "eval_return" in x
    ]
    assert len(evals) == 3 and info["rollouts"] == 2 * len(evals)
    chunks = read_chunks(tmp_path / "train.rrd")
    for k in (0, 1):
        rows = [
            c.to_record_batch() for c in chunks if c.entity_path == f"/rollouts/episode{k}/follower" and not c.is_static
        ]
        steps = sorted(s for rb in rows for s in rb.column(rb.schema.names.index("train_step")).to_pylist())
        assert steps == evals  # one evaluation episode per evaluation, placed at its training step


def test_adaptive_base_recording_draws_its_estimates_against_the_truth(tmp_path):
    """``pid_observer_adaptive``'s recording: its delay and sigma estimates beside the run's true figures, and its
    blend's
    lost-packet share (against the true rate) and observer weight, each the trace's per-step telemetry."""
    from repro.sim.condition import with_condition

    cfg = with_condition(SHORT, noise_m=0.05, packet_loss=0.3)
    t = run_random_motion("pid_observer_adaptive", 1.0, 1, 0, cfg, controller_cfg=SHORT)[0][0]
    chunks = read_chunks(write_recording(t, tmp_path / "oa.rrd", cfg)["path"])
    tel = t.telemetry["follower"]
    for group, key, truth in (
        ("delay_s", "delay_estimate_s", 0.1),
        ("noise_m", "sigma_estimate_m", 0.05),
        ("blend", "loss_estimate", 0.3),
        ("blend", "observer_weight", 0.3),
    ):
        _, vals = scalar_series(chunks, f"/controller/follower/{group}/{key}")
        assert np.allclose(vals, tel[key]) and len(vals) == len(t.times) - 1
        _, true = scalar_series(chunks, f"/controller/follower/{group}/true")
        if group == "delay_s":  # against the true age of each measurement in use: the delay, plus a period per loss
            assert np.allclose(true, t.link["follower"]["packet_age_s"][:-1]) and true.min() == pytest.approx(truth)
        else:
            assert np.allclose(true, truth)
    assert tel["observer_weight"][-1] < 1.0  # a 5 cm sensor: the blend moved the command toward the raw PID


def test_a_delay_step_recording_draws_the_packet_age_the_burst_state_and_the_event(tmp_path):
    """The link (issue 39): the true age of each measurement in use, the loss channel's state and the scheduled
    delay step as a marker; a stamped observer's read age beside the true one."""
    from repro.experiments.random_motion import condition_configs, run_random_motion

    run, built = condition_configs(EnvConfig(), link={"delay_step": (10.0, 0.4), "burst_len": 3.0}, loss=0.2)
    traces, _, _ = run_random_motion("pid_observer_stamped", 1.0, 1, 0, run, controller_cfg=built)
    path = tmp_path / "step.rrd"
    write_recording(traces[0], path, run)
    chunks = read_chunks(path)
    steps, age = scalar_series(chunks, "/link/follower/packet_age_s")
    assert age[steps < 95].min() == pytest.approx(0.1) and age[steps > 120].min() >= 0.4 - 1e-9
    _, bad = scalar_series(chunks, "/link/follower/burst_bad")
    assert 0 < bad.mean() < 0.5  # some packets lost in bursts, most delivered
    _, read = scalar_series(chunks, "/controller/follower/delay_s/stamp_age_s")
    assert np.allclose(read, age[: len(read)] + run.sensing.clock_sync_s)  # its reading: the truth + the sync error
    events = [c for c in chunks if c.entity_path == "/link/events" and not c.is_static]
    assert events and "t = 10 s: delay_s -> 0.4" in str(events[0].to_record_batch())


def test_a_long_column_recording_shows_the_string_as_a_heat_strip_and_a_bar_chart(tmp_path):
    """Issue 40: a formation of 10 followers or more gets a heat strip (follower by depth x step: every distance
    error, static) and the errors by follower per step; its per-follower panels show the first ones and the last."""
    from repro.experiments.formation import column, run_formation
    from repro.viz.recording import panel_followers, string_order

    (trace,), _, _ = run_formation("pid_tuned", SHORT, column(12, duration_s=1.0))
    path = tmp_path / "col.rrd"
    write_recording(trace, path, SHORT)
    chunks = read_chunks(path)
    order = string_order(trace)
    assert order == [f"R{i}" for i in range(2, 13)]  # depth order: R2 follows the root
    heat = [c for c in chunks if c.entity_path == "/metrics/string/heat_strip"]
    assert heat and all(c.is_static for c in heat)
    bars = [c for c in chunks if c.entity_path == "/metrics/string/by_follower"]
    assert sum(c.num_rows for c in bars) == len(trace.times)
    assert len(panel_followers(trace)) == 4 and panel_followers(trace)[-1] == "R12"
    (short,), _, _ = run_formation("pid_tuned", SHORT, column(4, duration_s=0.5))
    assert panel_followers(short) == short.followers  # a short formation keeps every panel and no string views
