"""The packet link of issue 39 (repro.sim.link): today's sensor when its keys are off (bit for bit), the
Gilbert-Elliott channel's statistics, latency and delivery, the schedule, and who may read a packet's stamp."""

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

from repro import registry
from repro.config import EnvConfig, LinkEvent, SensingConfig
from repro.control.factory import make_controller
from repro.rollout import _method_of
from repro.sim.condition import with_link
from repro.sim.link import LinkSchedule, PacketLinkSensor, make_sensor, mean_burst_packets
from repro.sim.sensing import RelativePoseSensor

ROOT = Path(__file__).resolve().parent.parent
DT = 0.1


def test_with_the_link_keys_off_the_sensor_and_the_config_are_today_s():
    cfg = EnvConfig()
    assert isinstance(make_sensor(cfg.sensing, DT), RelativePoseSensor)
    assert set(cfg.model_dump()["sensing"]) == {"position_noise_std", "angle_noise_std", "delay_s", "packet_loss"}
    on = with_link(cfg, jitter_s=0.02)
    assert isinstance(make_sensor(on.sensing, DT), PacketLinkSensor) and on.model_dump()["sensing"]["jitter_s"] == 0.02


@pytest.mark.slow
@pytest.mark.parametrize("controller", ["pid", "rsac_residual"])  # the residual: on its pinned 0.18.0 base
def test_committed_random_motion_results_reproduce_bit_for_bit(tmp_path, controller):
    """With the link keys off, `repro eval random-motion` gives the committed Fig. 8 episodes to the last bit."""
    import subprocess
    import sys

    committed = json.loads((ROOT / f"results/random_motion/{controller}/v1.0/summary.json").read_text())
    args = ["eval", "random-motion", "--controller", controller, "--episodes", "2", "--out", str(tmp_path)]
    r = subprocess.run(
        [sys.executable, "-c", "from repro.cli import main; main()", *args], capture_output=True, text=True, cwd=ROOT
    )
    assert r.returncode == 0, r.stderr[-800:]
    s = json.loads((tmp_path / "summary.json").read_text())
    assert s["per_episode_distance_error_mean_m"] == committed["per_episode_distance_error_mean_m"][:2]
    assert s["condition"] == {**committed["condition"]} and "jitter_s" not in s["condition"]


def _run(sensing: SensingConfig, n: int, seed: int = 0) -> tuple[PacketLinkSensor, list[bool], list[float]]:
    s = PacketLinkSensor(sensing, DT)
    rng = np.random.default_rng(seed)
    s.reset(np.zeros(3), rng)
    bad, ages = [], []
    for k in range(n):
        s.push(np.array([k * 0.01, 0.0, 0.0]), rng)
        bad.append(s.bad)
        ages.append(s.age_s)
    return s, bad, ages


def _bursts(lost: list[bool]) -> list[int]:
    runs, n = [], 0
    for x in lost:
        if x:
            n += 1
        elif n:
            runs.append(n)
            n = 0
    return runs


@pytest.mark.parametrize("p,burst", [(0.3, 1.0), (0.3, 3.0), (0.3, 10.0), (0.5, 2.0)])
def test_the_gilbert_elliott_channel_has_its_average_loss_and_mean_burst(p, burst):
    _, bad, _ = _run(SensingConfig(packet_loss=p, burst_len=burst, jitter_s=1e-9), 60000)
    loss, runs = float(np.mean(bad)), _bursts(bad)
    assert abs(loss - p) < 0.02
    assert abs(np.mean(runs) - mean_burst_packets(p, burst)) < 0.1 * mean_burst_packets(p, burst)
    if burst == 1.0:  # i.i.d.: a loss after a loss is as likely as after a delivery
        after_loss = [b for a, b in itertools.pairwise(bad) if a]
        assert abs(np.mean(after_loss) - p) < 0.02


def test_a_packet_is_delivered_at_the_first_tick_after_it_arrives():
    # 0.15 s of latency: a packet captured at tick k arrives between ticks k+1 and k+2 and is used from k+2 on
    _, _, ages = _run(SensingConfig(delay_s=0.15, jitter_s=1e-12, position_noise_std=0, angle_noise_std=0), 50)
    assert np.allclose(ages[5:], 0.2)
    # the sender's clock 0.03 s after the tick: captured 0.07 s before tick k, it arrives 0.08 s after it and is used
    # from tick k + 1 on, 0.17 s old
    _, _, ages = _run(SensingConfig(delay_s=0.15, clock_phase_s=0.03, position_noise_std=0, angle_noise_std=0), 50)
    assert np.allclose(ages[5:], 0.17)


def test_when_packets_overtake_each_other_the_newest_stamp_wins():
    s = PacketLinkSensor(SensingConfig(delay_s=0.3, jitter_s=0.2), DT)
    rng = np.random.default_rng(3)
    s.reset(np.zeros(3), rng)
    stamps = []
    for k in range(3000):
        s.push(np.array([k * 0.01, 0.0, 0.0]), rng)
        stamps.append(s.now - s.age_s)
    assert np.all(np.diff(stamps) >= -1e-9)  # never an older packet after a newer one
    assert len(np.unique(np.round(stamps, 6))) < 0.95 * len(stamps)  # some arrived late and were dropped


def test_the_schedule_steps_and_ramps():
    cfg = SensingConfig(
        delay_s=0.1,
        events=[
            LinkEvent(t_s=5.0, key="delay_s", value=0.4),
            LinkEvent(t_s=10.0, key="delay_s", value=0.2, ramp_s=2.0),
            LinkEvent(t_s=12.0, key="packet_loss", value=0.5),
        ],
    )
    sch = LinkSchedule(cfg)
    assert sch.value("delay_s", 4.99) == 0.1 and sch.value("delay_s", 5.0) == 0.4
    assert sch.value("delay_s", 11.0) == pytest.approx(0.3) and sch.value("delay_s", 13.0) == pytest.approx(0.2)
    assert sch.value("packet_loss", 11.9) == 0.0 and sch.value("packet_loss", 12.0) == 0.5


def test_a_delay_step_moves_the_age_of_what_the_follower_holds():
    _, _, ages = _run(SensingConfig(events=[LinkEvent(t_s=2.0, key="delay_s", value=0.4)], jitter_s=1e-12), 60)
    assert np.allclose(ages[5:15], 0.1) and np.allclose(ages[30:], 0.4)


def test_only_an_entry_with_reads_stamp_is_handed_the_stamp():
    cfg = EnvConfig()
    for name in registry.evaluable():
        spec = registry.get(name)
        if spec.learned or spec.kind == "onnx":
            continue
        topology = spec.topology  # a broadcast reader is built for its own topology
        reads = _method_of(make_controller(name, cfg, topology=topology), "read_stamp") is not None
        assert reads == spec.reads_stamp, name
    assert registry.get("pid_observer_stamped").reads_stamp


@pytest.mark.slow
def test_the_stamped_observer_holds_through_a_delay_step_on_its_read_ages():
    from repro.experiments.random_motion import condition_configs, run_random_motion

    nominal = EnvConfig()
    _, plain, _ = run_random_motion("pid_observer_stamped", 1.0, 3, 0, nominal)
    _, ref, _ = run_random_motion("pid_observer", 1.0, 3, 0, nominal)
    assert plain["distance_error_mean_m"] < 1.05 * ref["distance_error_mean_m"]  # the same on the paper's link
    run, built = condition_configs(nominal, link={"delay_step": (10.0, 0.4)})
    _, s, _ = run_random_motion("pid_observer_stamped", 1.0, 3, 0, run, controller_cfg=built)
    assert s["lost_leader_episodes"] == 0 and s["distance_error_mean_m"] < 0.12
    assert s["condition"]["events"] == [{"t_s": 10.0, "key": "delay_s", "value": 0.4, "ramp_s": 0.0}]


def test_a_randomised_link_schedule_is_drawn_per_episode_and_leaves_other_configs_draws_alone():
    """``randomize.link`` (issue 39 item 5): per episode a jitter, a burst factor and one delay step, all in range and
    run by the sensor; the draws come after every other key's, so configs without a link schedule draw as before."""
    from repro.config import load_env_config, load_train_config
    from repro.envs.leader_follower import LeaderFollowerEnv
    from repro.sim.condition import draw_condition, drawn

    net = load_env_config(ROOT / "configs/env_randomized_network.yaml")
    old = load_env_config(ROOT / "configs/env_randomized.yaml")
    assert "link" not in old.model_dump()["randomize"]
    env = LeaderFollowerEnv(net)
    for seed in range(6):
        a = draw_condition(np.random.default_rng(seed), net)
        b = draw_condition(np.random.default_rng(seed), old)
        assert {k: a[k] for k in b} == b  # the link's draws come last
        assert 0 <= a["jitter_s"] <= 0.1 and 1 <= a["burst_len"] <= 10
        assert 0 <= a["delay_step_to_s"] <= 0.5 and 2 <= a["delay_step_at_s"] <= 18
        _, info = env.reset(seed=seed)
        sensor = env.core.sensors[0]
        assert (
            isinstance(sensor, PacketLinkSensor)
            and sensor.cfg.events[-1].t_s == drawn(info["condition"])["delay_step_at_s"]
        )
    cfg = load_train_config(ROOT / "configs/ablations/rsac_residual_network.yaml")
    assert cfg.env == "configs/env_randomized_network.yaml" and cfg.residual is not None
