"""Training across conditions, fair references and smooth commands (issue 17)."""

import json

import numpy as np
import pytest
import torch
from test_sac import _batch  # the same synthetic replay batches as the SAC update tests

from repro.config import CONFIG_DIR, EnvConfig, load_env_config
from repro.envs.formation import VecLeaderFollowerEnv
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.experiments.summary import command_stats
from repro.learn.sac import SACAgent
from repro.learn.train import choose_threads
from repro.sim import condition as C
from repro.sim.world import World

RANDOMIZED = CONFIG_DIR / "env_randomized.yaml"


@pytest.fixture(scope="module")
def rcfg() -> EnvConfig:
    return load_env_config(RANDOMIZED)


def test_randomized_episode_conditions_are_seeded_in_range_and_in_info(rcfg):
    env = LeaderFollowerEnv(rcfg)
    rz, dt = rcfg.randomize, rcfg.world.control_dt
    seen = []
    for seed in range(12):
        _, info = env.reset(seed=seed)
        cond = C.drawn(info["condition"])
        assert C.drawn(env.reset(seed=seed)[1]["condition"]) == cond  # the seed fixes the draw
        assert info["condition"]["packet_age_s"] == [pytest.approx(cond["delay_s"])]  # the first packet's true age
        assert rz.delay_s.low <= cond["delay_s"] <= rz.delay_s.high
        assert abs(cond["delay_s"] / dt - round(cond["delay_s"] / dt)) < 1e-9  # whole control periods
        assert env.core.sensors[0].delay_steps == round(cond["delay_s"] / dt)  # and the sensor runs it
        assert env.core.sensors[0].cfg.packet_loss == cond["packet_loss"] <= rz.packet_loss.high
        assert cond["position_noise_std"] == cond["angle_noise_std"] <= rz.noise_m.high
        assert rz.mass_scale.low <= cond["mass_scale"] <= rz.mass_scale.high
        assert env.world.robots[1].plant == (cond["mass_scale"], cond["accel_limit_scale"])  # the follower's plant
        assert env.world.robots[0].plant == (1.0, 1.0)  # the leader is driven by its path
        assert np.hypot(*env.desired[:2]) == pytest.approx(cond["distance_m"])
        _, _, _, _, info = env.step(np.zeros(3))
        assert C.drawn(info["condition"]) == cond
        seen.append(cond["delay_s"])
    assert len(set(seen)) > 2  # different seeds, different conditions
    assert env.privileged_dim == env.core.PRIVILEGED_DIM + C.FEATURE_DIM
    assert np.allclose(env.privileged_state()[9:], C.features(info["condition"]))


def test_vector_pairs_draw_the_conditions_of_the_same_seeds(rcfg):
    vec = VecLeaderFollowerEnv(rcfg, 3)
    vec.reset_pairs([0, 1, 2], [7, 8, 9])
    single = LeaderFollowerEnv(rcfg)
    for k, s in enumerate((7, 8, 9)):
        assert vec.core.conditions[k] == C.drawn(single.reset(seed=s)[1]["condition"])
    assert vec.privileged_state().shape == (3, 15)


def test_without_randomize_the_condition_is_the_configs():
    cfg = load_env_config()
    _, info = LeaderFollowerEnv(cfg).reset(seed=3)
    assert {k: info["condition"][k] for k in C.sensing_of(cfg)} == C.sensing_of(cfg)
    assert (
        "randomize" not in cfg.model_dump() and "mass_scale" not in cfg.model_dump()["robot"]
    )  # old configs read as before


def _accel_phase(mass: float, accel: float) -> float:
    w = World(load_env_config(), ["r"])
    w.set_plant(0, mass, accel)
    w.reset(np.zeros((1, 3)))
    w.set_command(0, [1.5, 0.0, 0.0])
    w.step()
    return float(w.body_twists()[0, 0]) / w.world_cfg.control_dt  # m/s^2 over the first period (still limited)


def test_plant_change_scales_the_acceleration_limit_as_force_over_mass():
    base = _accel_phase(1.0, 1.0)
    assert base == pytest.approx(load_env_config().robot.max_linear_accel, rel=0.05)
    assert _accel_phase(1.3, 1.0) == pytest.approx(base / 1.3, rel=0.04)  # same motors, heavier robot
    assert _accel_phase(1.0, 0.7) == pytest.approx(base * 0.7, rel=0.04)  # weaker motors
    assert _accel_phase(1.0, 1.0) == base  # back to nominal: identical


def test_command_stats_closed_form():
    from repro.rollout import Trace

    class T:  # the two fields command_stats reads
        followers = ("f",)

        def __init__(self, cmd):
            self.commands = {"f": np.asarray(cmd, float)}

    steady = command_stats([T(np.tile([0.5, 0.0, 0.1], (40, 1)))], 10.0)
    assert steady["command_rate_mean"] == 0.0 and steady["command_smoothness_caps"] == pytest.approx(0.0, abs=1e-12)
    alt = np.zeros((40, 3))
    alt[:, 0] = np.where(np.arange(40) % 2, 1.0, -1.0)  # bang-bang vx at the Nyquist frequency
    s = command_stats([T(alt)], 10.0)
    assert s["command_rate_mean"] == pytest.approx(2.0) and s["command_rate_vx"] == pytest.approx(2.0)
    n_f = 40 // 2 + 1  # rfft bins; the Nyquist bin holds amplitude 1 at 5 Hz; the other axes are flat
    assert s["command_smoothness_caps"] == pytest.approx((2.0 / (n_f * 10.0) * 1.0 * 5.0) / 3)
    assert Trace  # the real trace type has the same fields


def test_caps_temporal_term_is_the_mean_change_of_deterministic_actions():
    batch = _batch()
    a = SACAgent(3, 3, recurrent=True, hidden=16, seed=0, caps_temporal=1.0)
    with torch.no_grad():
        _, _, _ = a.actor(torch.from_numpy(batch.obs))
        mean = torch.tanh(a.actor.head.last_mean)
        want = ((mean[:, 1:] - mean[:, :-1]).abs().sum(-1) * torch.from_numpy(batch.mask)).sum() / batch.mask.sum()
    out = a.update(batch)
    assert out["caps_temporal"] == pytest.approx(float(want), rel=1e-5)
    assert "caps_temporal" not in SACAgent(3, 3, recurrent=True, hidden=16, seed=0).update(batch)  # off: no term


def test_caps_makes_the_actor_smoother_on_the_same_data():
    def change_after(weight):
        a = SACAgent(3, 3, recurrent=True, hidden=16, seed=0, caps_temporal=weight, caps_spatial=weight)
        for k in range(60):
            a.update(_batch(k % 4))
        with torch.no_grad():
            a.actor(torch.from_numpy(_batch(9).obs))
            m = torch.tanh(a.actor.head.last_mean)
        return float((m[:, 1:] - m[:, :-1]).abs().mean())

    assert change_after(20.0) < 0.7 * change_after(0.0)


def test_thread_choice_takes_the_idle_cores():
    assert choose_threads(2, 2.0) == 2
    assert choose_threads(2, 1.1) == 1  # another process holds a core
    assert choose_threads(2, 0.1) == 1  # never fewer than one
    assert choose_threads(4, 2.8) == 3
    assert choose_threads(1, 8.0) == 1  # never more than asked


def test_fair_reference_runs_the_condition_but_builds_from_the_nominal():
    from repro.experiments.random_motion import run_random_motion

    nominal = load_env_config()
    harsh = C.with_condition(nominal, delay_s=0.3)
    _, fair, _ = run_random_motion("pid_observer", 1.0, 1, 0, harsh, controller_cfg=nominal)
    _, oracle, _ = run_random_motion("pid_observer_oracle", 1.0, 1, 0, harsh, controller_cfg=nominal)
    assert fair["condition"]["delay_s"] == oracle["condition"]["delay_s"] == 0.3
    assert fair["controller_assumes"]["delay_s"] == 0.1  # told only the nominal figures
    assert oracle["controller_assumes"]["delay_s"] == 0.3  # the labelled oracle knows the truth
    assert oracle["distance_error_mean_m"] < fair["distance_error_mean_m"]
    json.dumps(fair)  # the summary stays plain JSON


def test_sweep_median_over_weight_seeds():
    from repro.experiments.robustness import median_rows

    rows = [
        {
            "controller": "rsac",
            "weights_seed": s,
            "axis": "delay_s",
            "value": 0.3,
            "job": f"j{s}",
            "episodes": 10,
            "distance_m": d,
            "angle_deg": 1.0,
            "distance_episode_std_m": 0.0,
            "lost": lost,
            "command_rate_mean": 0.5,
            "command_smoothness_caps": 0.01,
        }
        for s, d, lost in ((0, 0.1, 0), (1, 0.4, 3), (2, 0.2, 1))
    ]
    rows.append({**rows[0], "controller": "pid", "weights_seed": None, "distance_m": 0.3})
    med = {r["controller"]: r for r in median_rows(rows)}
    assert med["rsac"]["distance_m"] == pytest.approx(0.2) and med["rsac"]["lost"] == 1
    assert med["rsac"]["weights_seeds"] == [0, 1, 2]
    assert (med["rsac"]["distance_seed_min_m"], med["rsac"]["distance_seed_max_m"]) == (0.1, 0.4)
    assert med["pid"]["distance_m"] == 0.3 and med["pid"]["weights_seeds"] == []


def test_condition_flags_out_of_range_are_one_line():
    import subprocess
    import sys

    r = subprocess.run(
        [
            sys.executable,
            "-c",
            "from repro.cli import main; main()",
            "eval",
            "random-motion",
            "--controller",
            "pid",
            "--loss",
            "1.5",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0 and "--loss" in r.stderr


def test_two_core_scaling_measures_the_real_update_and_sums_a_consistent_floor(tmp_path):
    """`repro bench --profile`'s throughput floor (issue 17): measured on the shipped config's own update and
    8-pair scene; the floor is the CPU-seconds of the run's gradient steps and transitions over two cores, and
    RESULTS' profile table renders it."""
    from repro.experiments.cost import two_core_scaling
    from repro.io import write_json
    from repro.report.cost import profile_table

    torch_threads = torch.get_num_threads()
    try:
        sc = two_core_scaling(str(CONFIG_DIR / "train" / "rsac.yaml"), updates=2, train_steps=4000, repeats=1)
    finally:
        torch.set_num_threads(torch_threads)
    assert sc["updates"] == pytest.approx((4000 - 2000) * 0.2)
    assert all(sc["update_ms"][k] > 0 for k in ("1", "2")) and sc["collect_ms_per_transition"] > 0
    cpu_s = (sc["updates"] * sc["update_ms"]["1"] + 4000 * sc["collect_ms_per_transition"]) / 1e3
    assert sc["cpu_s"] == pytest.approx(cpu_s) and sc["floor_two_cores_s"] == pytest.approx(cpu_s / 2)
    write_json(
        {
            "config": "rsac.yaml",
            "updates": 2,
            "wall_ms_per_update_profiled": 1.0,
            "load_average_before": 0.0,
            "groups_ms": {"LSTM backward": 1.0},
            "scaling": sc,
        },
        tmp_path / "profile.json",
    )
    text = profile_table(tmp_path)
    assert "data-parallel" in text and f"{sc['floor_two_cores_s']:.0f} s on two cores" in text


def test_classical_config_builds_the_entry_from_another_file():
    """`repro eval validate --classical-config`: the registry entry built from a variant of its config -- here the
    bank collapsed to the nominal delay, its three sigma hypotheses kept -- and nothing else changed."""
    from pathlib import Path

    from repro.cli.eval_studies import _classical_variant
    from repro.config import load_env_config
    from repro.control.factory import config_sha1, make_controller

    root = Path(__file__).resolve().parents[1]
    env_cfg = load_env_config(root / "configs/env.yaml")
    spec = _classical_variant("pid_observer_adaptive", root / "configs/ablations/observer_adaptive_known_delay.yaml")
    variant, shipped = make_controller(spec, env_cfg).inner, make_controller("pid_observer_adaptive", env_cfg).inner
    assert list(variant.delays) == [1] and list(shipped.delays) == [0, 1, 2, 3, 4, 5]
    assert list(variant.sigmas) == list(shipped.sigmas) and len(variant.sigmas) == 3
    assert spec.name == "pid_observer_adaptive" and config_sha1(spec) != config_sha1("pid_observer_adaptive")
    assert spec.pid_config == "configs/ablations/observer_adaptive_known_delay.yaml"  # rows name it repository-relative
    # the 0.17.0 base is the shipped one without its blend: the blend is all that differs
    old = make_controller(
        _classical_variant("pid_observer_adaptive", root / "configs/ablations/observer_adaptive_no_blend.yaml"), env_cfg
    ).inner
    assert old.blend is None and shipped.blend is not None
    assert list(old.delays) == list(shipped.delays) and list(old.sigmas) == list(shipped.sigmas)
