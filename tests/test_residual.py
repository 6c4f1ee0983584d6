"""The adaptive observer-PID (MMAE over delay and noise hypotheses) and the residual RSAC on top of it."""

from pathlib import Path

import numpy as np
import pytest

from repro.config import load_env_config, load_train_config, parse_model
from repro.control.factory import make_composer, make_controller
from repro.experiments.random_motion import random_motion_env
from repro.learn.residual import FEATURES, ResidualController
from repro.rollout import rollout


@pytest.fixture(scope="module")
def nominal():
    return load_env_config("configs/env.yaml")


# the smoke-size residual run: the shipped config's networks, threads and collection worker, 2 pairs, 3 rounds of
# 2 x 50 steps (the learner takes a round's updates during the next round: round 3 learns from rounds 1-2)
TINY = {
    "total_steps": 300,
    "warmup_steps": 100,
    "batch_size": 8,
    "updates_per_step": 0.1,
    "eval_every_steps": 300,
    "eval_episodes": 1,
    "num_envs": 2,
}


def _tiny_env():
    cfg = load_env_config("configs/env_randomized.yaml")
    return cfg.model_copy(update={"task": cfg.task.model_copy(update={"episode_s": 5.0})})


def _memory_0180():
    """The shipped config at 0.18.0's evidence memory (forgetting 0.99): the mechanisms below (the delay
    identification, the gain schedule, the start-up hold, the manoeuvre) were built and are tested at it; 0.19.0's
    stage 4 shortened the memory to track delay steps (``test_the_stage_4_base_holds_a_delay_step``), and 0.25.0's
    stage 7 gave the sigma its own memory and the delay a gain schedule (both off here)."""
    from repro.config import load_adaptive_observer_config

    cfg = load_adaptive_observer_config("configs/pid/observer_adaptive.yaml")
    off = {"forgetting": 0.99, "noise_forgetting": None, "delay_gain_scale": 1.0}
    return cfg.model_copy(update={"bank": cfg.bank.model_copy(update=off)})


def _adaptive_0180(env_cfg):
    from repro.control.base import SafeController
    from repro.control.factory import make_adaptive_observer
    from repro.envs import task as T

    return SafeController(make_adaptive_observer(env_cfg, _memory_0180()), T.normalize_action([0, 0, 0], env_cfg.robot))


def _with_delay(cfg, delay_s):
    return cfg.model_copy(update={"sensing": cfg.sensing.model_copy(update={"delay_s": delay_s})})


@pytest.mark.parametrize("true_delay", [0.0, 0.3, 0.5])
def test_adaptive_observer_identifies_the_delay(nominal, true_delay):
    """Built from the nominal 0.1 s and never told the truth, it settles on the run's delay (whole periods)."""
    ctrl = _adaptive_0180(nominal)
    tr = rollout(random_motion_env(_with_delay(nominal, true_delay), 1.0), ctrl, seed=2)
    est = tr.telemetry["follower"]["delay_estimate_s"]
    assert est[0] == pytest.approx(0.1)  # it starts from the nominal hypothesis
    assert np.mean(np.isclose(est[len(est) // 2 :], true_delay)) > 0.9  # the second half of the episode
    assert tr.distance_error["follower"].max() < 1.0  # and holds the leader


def test_a_nominal_prior_delays_the_switch_to_a_long_delay_but_does_not_prevent_it(nominal):
    """``bank.prior_nats``: the nominal hypothesis starts that many nats ahead, so the bank holds it longer; the lead
    decays with the forgetting like any evidence, and the true 0.3 s is found within the episode's first half."""
    from repro.config import load_adaptive_observer_config
    from repro.control.base import SafeController
    from repro.control.factory import make_adaptive_observer
    from repro.envs import task as T

    cfg = load_adaptive_observer_config("configs/pid/observer_adaptive.yaml")
    first = {}
    for prior in (0.0, 6.0):
        # in nats of the likelihoods (under evidence: prediction a wrong delay's misses are hundreds of units a period)
        c = cfg.model_copy(
            update={
                "bank": cfg.bank.model_copy(
                    update={"prior_nats": prior, "evidence": "likelihood", "switch_margin": 0.0}
                )
            }
        )
        ctrl = SafeController(make_adaptive_observer(nominal, c), T.normalize_action([0.0, 0.0, 0.0], nominal.robot))
        est = rollout(random_motion_env(_with_delay(nominal, 0.3), 1.0), ctrl, seed=2).telemetry["follower"][
            "delay_estimate_s"
        ]
        first[prior] = int(np.argmax(np.isclose(est, 0.3)))
        assert np.isclose(est, 0.3).any() and first[prior] < len(est) // 2
    assert first[6.0] > first[0.0]


def test_adaptive_observer_softens_its_loop_under_its_noisiest_hypothesis(nominal):
    """The gain schedule: under sigma hypothesis j of S it acts with kp, ki times noise_gain_scale ** (j / (S - 1)).
    At a 5 cm sensor it settles on the largest sigma, with the softest gains; at the nominal sensor it never acts on
    the largest in the episode's second half, and its loop is stiffer. (Scored by prediction, the nominal sensor's
    best 2-period predictor is not always the nominal sigma's filter: a smoother one predicts as well.)"""
    from repro.sim.condition import with_condition

    bank = _memory_0180().bank
    sigmas = bank.sigmas()
    assert bank.noise_gain_scale < 1.0
    kp_last = {}
    for noise in (0.05, None):
        ctrl = _adaptive_0180(nominal)
        run_cfg = with_condition(nominal, noise_m=noise) if noise else nominal
        tr = rollout(random_motion_env(run_cfg, 1.0), ctrl, seed=3)
        late = tr.telemetry["follower"]["noise_estimate_m"][100:]
        on_largest = np.mean(np.isclose(late, sigmas[-1]))
        assert on_largest > 0.8 if noise else on_largest == 0.0
        inner = ctrl.inner
        j = sigmas.index(
            min(sigmas, key=lambda x: abs(x - inner.noise_estimate_m))
        )  # the last step's sigma, its gains:
        np.testing.assert_allclose(inner.pid.kp, np.full(3, 3.0) * bank.noise_gain_scale ** (j / (len(sigmas) - 1)))
        kp_last[noise] = inner.pid.kp[0]
    assert kp_last[0.05] == pytest.approx(3.0 * bank.noise_gain_scale) and kp_last[None] > kp_last[0.05]


def test_second_difference_noise_reads_white_noise_and_ignores_a_manoeuvre():
    """The sigma estimate of ``noise_window``: white noise of sigma s reads as s (within 15 %); a slot that moves at
    constant speed and then steps to another speed (a manoeuvre, which the bank's likelihoods read as a noisy sensor)
    does not move it; across lost packets the divided difference keeps the same unit."""
    from repro.control.adaptive_observer import SecondDifferenceNoise

    rng = np.random.default_rng(0)
    for sigma in (0.005, 0.05):
        est = SecondDifferenceNoise(400)
        for k in range(402):
            est.add(np.array([[0.1 * k, 0.02 * k, 0.0]]) + rng.normal(0, sigma, (1, 3)))
        assert est.sigma(0) == pytest.approx(sigma, rel=0.15)
    est = SecondDifferenceNoise(30)
    for k in range(32):
        v = 0.0 if k < 16 else 0.15  # 1.5 m/s from rest in one period
        est.add(np.array([[v * (k - 16) if k >= 16 else 0.0, 0.0, 0.0]]) + rng.normal(0, 0.005, (1, 3)))
    assert est.sigma(0) < 0.0075  # the step's one large difference is outvoted: still the 5 mm sensor
    est = SecondDifferenceNoise(2000)
    for k in range(3000):
        lost = rng.random() < 0.5
        est.add(None if lost else np.array([[0.1 * k, 0.02 * k, 0.0]]) + rng.normal(0, 0.02, (1, 3)))
    assert est.sigma(0) == pytest.approx(0.02, rel=0.15)  # half the packets lost: still the sensor's sigma
    est = SecondDifferenceNoise(30)
    for k, lost in enumerate((False, True, True, False, False)):  # a straight line with a gap: no difference
        est.add(None if lost else np.array([[0.1 * k, 0.0, 0.0]]))
    assert len(est) == 1 and est.sigma(0) == pytest.approx(0.0, abs=1e-12)


def test_a_leader_manoeuvre_no_longer_switches_the_bank_to_its_noisiest_filter(nominal):
    """The mechanism behind ``noise_window`` (0.12.0) and ``evidence: prediction`` (0.13.0; docs/diagnosis.md), on a
    tuning seed whose leader speeds up within the first second: scored by the likelihoods, the bank acts on its 5 cm
    hypothesis (the slowest filter, the softest gains) while the slot speeds up, and trails it; with the robust noise
    estimate it never does, scored by how well each filter predicts 2 periods ahead only in the start's first periods,
    and either way its first 3 s are closer to the slot (all three with 0.12.0's gain schedule and switch margin)."""
    from repro.control.base import SafeController
    from repro.control.factory import make_adaptive_observer
    from repro.envs import task as T

    cfg = _memory_0180()
    noisiest, early = cfg.bank.sigmas()[-1], {}
    variants = {
        "likelihood": {"evidence": "likelihood"},
        "robust": {"evidence": "likelihood", "noise_window": 30},
        "prediction": {"evidence": "prediction", "evidence_horizon": 2},
    }
    at_0120 = {
        "noise_window": 0,
        "noise_min_samples": 5,
        "switch_margin": 0.0,
        "noise_gain_scale": 0.5,  # 0.12.0's tuning
        "noise_hold_periods": 0,
        "blend": None,
    }  # the bank alone, without 0.18.0's blend
    for name, change in variants.items():
        c = cfg.model_copy(update={"bank": cfg.bank.model_copy(update={**at_0120, **change})})
        ctrl = SafeController(make_adaptive_observer(nominal, c), T.normalize_action([0.0, 0.0, 0.0], nominal.robot))
        tr = rollout(random_motion_env(nominal, 1.0), ctrl, seed=1002)
        sigma = tr.telemetry["follower"]["noise_estimate_m"][:30]
        early[name] = (int(np.isclose(sigma, noisiest).sum()), tr.distance_error["follower"][:30].mean())
    assert early["likelihood"][0] >= 10 and early["robust"][0] == 0 and early["prediction"][0] <= 3
    assert early["robust"][1] < early["likelihood"][1] and early["prediction"][1] < early["likelihood"][1]


def test_the_bank_holds_the_nominal_sigma_through_the_start_up_but_still_finds_the_delay(nominal):
    """``bank.noise_hold_periods`` (0.15.0): for that many scored periods at an episode start the bank acts on the
    nominal
    sigma hypothesis -- even behind a 5 cm sensor -- while the delay is still chosen by the evidence; after the hold the
    5 cm sensor's sigma is found. The hold ends early once the bank has acted on a delay longer than the nominal one.
    Without the hold, a tuning seed's start-up correction switches the bank's filter at the nominal sensor, and the
    hold's first 3 s are closer to the slot."""
    from repro.control.base import SafeController
    from repro.control.factory import make_adaptive_observer
    from repro.envs import task as T
    from repro.sim.condition import with_condition

    cfg = _memory_0180()
    hold, sigmas = cfg.bank.noise_hold_periods, cfg.bank.sigmas()
    assert hold > 0
    zero = T.normalize_action([0.0, 0.0, 0.0], nominal.robot)
    ctrl = _adaptive_0180(nominal)
    tel = rollout(random_motion_env(with_condition(nominal, delay_s=0.0, noise_m=0.05), 1.0), ctrl, seed=2).telemetry[
        "follower"
    ]
    # step 0 only initialises the filters; steps 1..hold are the held scored periods
    assert np.allclose(tel["noise_estimate_m"][: hold + 1], sigmas[0])
    assert np.any(np.isclose(tel["delay_estimate_s"][1 : hold + 1], 0.0))  # the delay moves during the hold
    assert np.mean(np.isclose(tel["noise_estimate_m"][100:], sigmas[-1])) > 0.8
    # a long delay releases the hold: acting on more than the nominal 0.1 s, the bank may leave the nominal sigma
    tel = rollout(random_motion_env(with_condition(nominal, delay_s=0.5), 1.0), ctrl, seed=1000).telemetry["follower"]
    longer = int(np.argmax(tel["delay_estimate_s"] > 0.1 + 1e-9))
    assert 0 < longer < hold and not np.allclose(tel["noise_estimate_m"][longer : hold + 1], sigmas[0])
    assert ctrl.inner.hold_released
    early = {}
    for n in (0, hold):
        c = cfg.model_copy(update={"bank": cfg.bank.model_copy(update={"noise_hold_periods": n})})
        tr = rollout(
            random_motion_env(nominal, 1.0), SafeController(make_adaptive_observer(nominal, c), zero), seed=1000
        )
        early[n] = (
            int((~np.isclose(tr.telemetry["follower"]["noise_estimate_m"][:30], sigmas[0])).sum()),
            tr.distance_error["follower"][:30].mean(),
        )
    assert early[0][0] >= 1 and early[hold][0] == 0 and early[hold][1] < early[0][1]


def test_residual_penalty_keeps_the_residual_near_its_base():
    """The squared-residual penalty (residual.penalty) is reported and, on the same data, leaves a smaller residual."""
    import torch

    from repro.learn.buffer import EpisodeReplayBuffer
    from repro.learn.sac import SACAgent
    from repro.learn.state import RESIDUAL_BASE_COLS

    def batch(seed):
        rng = np.random.default_rng(seed)
        b = EpisodeReplayBuffer(10_000, FEATURES, 3)
        for _ in range(4):
            b.add(rng.normal(size=(31, FEATURES)), rng.uniform(-1, 1, (30, 3)), rng.normal(size=30), False)
        return b.sample(8, 10, 0, rng)

    batches, held_out = [batch(k) for k in range(4)], batch(9)

    def residual_after(weight):
        a = SACAgent(
            FEATURES,
            3,
            recurrent=True,
            hidden=16,
            seed=0,
            residual_bound=0.25,
            base_cols=RESIDUAL_BASE_COLS,
            residual_penalty=weight,
        )
        for k in range(25):
            out = a.update(batches[k % 4])
        assert ("residual_l2" in out) == (weight > 0)
        with torch.no_grad():
            a.actor(torch.from_numpy(held_out.obs))
            return float((torch.tanh(a.actor.head.last_mean) ** 2).sum(-1).mean())

    free, penalised = residual_after(0.0), residual_after(20.0)
    assert penalised < 0.5 * free, (penalised, free)


def test_kalman_bank_is_the_textbook_filter_per_hypothesis():
    """The bank's per-axis 2x2 arithmetic equals pid_observer's 6x6 matrix Kalman filter (SlotKalmanFilter) under
    the same sigma, measurements and lost packets."""
    from repro.control.adaptive_observer import KalmanBank
    from repro.control.observer import ObserverParams, SlotKalmanFilter

    params = ObserverParams(0.1, 0.3, 1.0)
    bank = KalmanBank(0.1, params, 1, np.array([0.02]))
    ref = SlotKalmanFilter(0.1, params, 0.02, 0.02)
    ref.reset()
    rng = np.random.default_rng(5)
    for t in range(60):
        z = None if t % 7 == 3 else np.array([0.05 * t, -0.02 * t, 0.01 * t]) + rng.normal(0, 0.02, 3)
        bank.step(None if z is None else z[None, :])
        ref.step(z)
        np.testing.assert_allclose(bank.x[0, 0], ref.x, rtol=1e-9, atol=1e-12)


def test_kalman_bank_scores_each_filter_by_its_prediction_h_periods_ahead():
    """evidence: prediction -- prediction_sq is the squared miss of the constant-velocity prediction made from the
    filter's own posterior h periods earlier (predict-only periods included); a slot at constant velocity, measured
    exactly, is predicted exactly once its velocity is known, and a noisy sensor is predicted better by the filter
    built for it."""
    from repro.control.adaptive_observer import KalmanBank
    from repro.control.observer import ObserverParams

    params, h = ObserverParams(0.1, 0.1, 1.0), 2
    bank = KalmanBank(0.1, params, 1, np.array([0.005, 0.05]), horizon=h)
    posts = []
    for t in range(40):
        z = None if t % 5 == 4 else np.array([[0.5 * 0.1 * t, 0.2 * 0.1 * t, 0.0]])
        before = [p.copy() for p in posts[-h:]]
        bank.step(z)
        if z is not None and t > h:
            then = before[0]
            miss = z[0] - (then[0, :, :3] + h * 0.1 * then[0, :, 3:])
            np.testing.assert_allclose(bank.prediction_sq[0], (miss * miss).sum(-1), rtol=1e-12, atol=1e-15)
        posts.append(bank.x.copy())
    assert bank.prediction_sq.max() < 1e-6
    rng = np.random.default_rng(0)
    bank.reset()
    miss = np.zeros(2)
    for t in range(400):
        bank.step(np.array([[0.05 * t, 0.0, 0.0]]) + rng.normal(0, 0.05, (1, 3)))
        miss += bank.prediction_sq[0] if t > 20 else 0.0
    assert miss[1] < miss[0]  # under 5 cm of noise the 5 cm filter predicts better than the 5 mm one


def test_coordinated_turn_predicts_a_slot_carried_round_by_a_turning_leader():
    """extrapolate(turn=True) is the closed form of a point fixed in a leader frame that moves at a constant body
    twist (the slot 2 m behind a leader turning on the spot, and one behind a leader on an arc), for any horizon; at
    w = 0 it is the constant-velocity line. A bank with turn=True, measuring such a slot exactly, then predicts it
    through an outage of 3 s to a millimetre, where the straight line misses by metres."""
    from repro.control.adaptive_observer import KalmanBank, extrapolate
    from repro.control.observer import ObserverParams

    def slot(t: float, u: float, v: float, w: float, offset=(-2.0, 0.0)) -> np.ndarray:
        # the leader starts at the origin, heading 0, at body twist (u, v, w); the slot is at `offset` in its frame
        th = w * t
        if abs(w) < 1e-12:
            x, y = u * t, v * t
        else:
            x = (u * np.sin(th) - v * (1 - np.cos(th))) / w
            y = (u * (1 - np.cos(th)) + v * np.sin(th)) / w
        c, s = np.cos(th), np.sin(th)
        return np.array([x + c * offset[0] - s * offset[1], y + s * offset[0] + c * offset[1], th])

    def state(t, u, v, w):  # position and heading, and the slot's velocity by a central difference
        h = 1e-6
        p = slot(t, u, v, w)
        vel = (slot(t + h, u, v, w) - slot(t - h, u, v, w)) / (2 * h)
        return np.concatenate([p, vel])

    for u, v, w in ((0.0, 0.0, 0.5), (0.8, 0.0, 0.3), (0.5, 0.4, -0.4), (1.0, 0.2, 0.0)):
        for horizon in (0.1, 0.5, 3.0):
            got = extrapolate(state(1.0, u, v, w), horizon, True)
            np.testing.assert_allclose(got, state(1.0 + horizon, u, v, w), atol=1e-6)
    x = state(0.0, 1.0, 0.2, 0.0)
    np.testing.assert_allclose(extrapolate(x, 2.0, True), extrapolate(x, 2.0, False), atol=1e-12)

    misses = {}
    for turn in (False, True):
        bank = KalmanBank(0.1, ObserverParams(0.1, 0.3, 1.0), 1, np.array([0.005]), turn=turn)
        for k in range(50):  # 5 s measured exactly, then 3 s without a packet
            bank.step(slot(0.1 * k, 0.0, 0.0, 0.5)[None, :])
        for _ in range(30):
            bank.step(None)
        misses[turn] = float(np.hypot(*(bank.x[0, 0, :2] - slot(0.1 * 79, 0.0, 0.0, 0.5)[:2])))
    assert misses[True] < 0.01 < 1.0 < misses[False], misses


def test_adaptive_observer_default_motion_model_is_the_straight_line():
    """A config without ``bank.motion_model`` (every pinned base of 0.20.0 and before) builds the constant-velocity
    bank, so a residual pinned to it runs on the filters it was trained with."""
    from repro.config import HypothesisBank

    bank = HypothesisBank.model_validate(
        {"delay_s": {"low": 0.0, "high": 0.5}, "noise_m": {"low": 0.005, "high": 0.05}}
    )
    assert bank.motion_model == "constant_velocity"


def test_adaptive_observer_bank_matches_the_training_ranges():
    """The ranges it is built for are the randomised training ranges (configs/env_randomized.yaml)."""
    from repro.config import load_adaptive_observer_config

    bank = load_adaptive_observer_config("configs/pid/observer_adaptive.yaml").bank
    rnd = load_env_config("configs/env_randomized.yaml").randomize
    assert (bank.delay_s.low, bank.delay_s.high) == (rnd.delay_s.low, rnd.delay_s.high)
    assert bank.noise_m.high == rnd.noise_m.high
    assert bank.delays_steps(0.1) == [0, 1, 2, 3, 4, 5]
    s = bank.sigmas()
    assert s[0] == pytest.approx(0.005) and s[-1] == pytest.approx(0.05) and len(s) == 3


class _Const:
    """An actor that always answers the same residual (and records what it was fed)."""

    def __init__(self, r):
        self.r, self.seen, self.name = np.asarray(r, np.float32), [], "const"

    def reset(self):
        self.seen.clear()

    def act(self, x):
        self.seen.append(np.array(x))
        return self.r


def test_residual_composition_is_bounded_and_feeds_back_the_total(nominal):
    """total = clip(base + bound * residual); the actor reads Eq. 9, its previous total, the base's command."""
    comp = make_composer("pid_observer_adaptive", 0.25, nominal)
    actor = _Const([1.0, -1.0, 0.5])
    ctrl = ResidualController(comp, actor)
    ctrl.reset()
    rng = np.random.default_rng(0)
    prev = np.zeros(3)
    for _ in range(20):
        obs = rng.uniform(-0.2, 0.2, 3).astype(np.float32)
        total = ctrl.act(obs)
        x = actor.seen[-1]
        assert x.shape == (FEATURES,)
        np.testing.assert_allclose(x[:3], obs, atol=1e-7)
        np.testing.assert_allclose(x[3:6], prev, atol=1e-7)  # the previous total command
        base = x[6:9]
        np.testing.assert_allclose(total, np.clip(base + 0.25 * np.array([1.0, -1.0, 0.5]), -1, 1), atol=1e-6)
        prev = total


def test_noise_input_adds_the_bases_sigma_hypothesis_as_a_14th_column(nominal):
    """``residual.noise_input``: the same 13 columns, then the base's acted-on sigma / 0.05 m; off, the 13 alone."""
    from repro.learn.residual import NOISE_SCALE_M

    obs = np.array([0.1, -0.05, 0.02], np.float32)
    plain, extra = (make_composer("pid_observer_adaptive", 0.25, nominal, noise_input=n) for n in (False, True))
    x, y = plain.features(obs), extra.features(obs)
    assert x.shape == (FEATURES,) and y.shape == (FEATURES + 1,) and extra.n_features == FEATURES + 1
    np.testing.assert_array_equal(y[:FEATURES], x)
    assert y[-1] == pytest.approx(extra.base.noise_estimate_m / NOISE_SCALE_M)


def test_base_dead_reckons_the_total_command_it_did_not_ask_for(nominal):
    """Under a residual the base's odometry integrates what the robot was sent (base + residual), not the base's own
    command: its delay compensation then follows the real motion (docs/diagnosis.md, the residual's odometry)."""
    from repro.control.observer import DriveOdometry
    from repro.envs import task as T

    comp = make_composer("pid_observer_adaptive", 0.25, nominal)
    ctrl = ResidualController(comp, _Const([0.8, -0.6, 0.4]))
    ctrl.reset()
    ref = DriveOdometry(nominal)
    rng = np.random.default_rng(1)
    for _ in range(15):
        total = ctrl.act(rng.uniform(-0.2, 0.2, 3).astype(np.float32))
        ref.advance(T.denormalize_action(total, nominal.robot))
        np.testing.assert_allclose(comp.base.odo.pose, ref.pose, atol=1e-6)
    assert np.abs(comp.base.odo.pose).max() > 0.05  # the residual moved it


def test_untrained_residual_is_exactly_its_base(nominal):
    """The mean layer starts at zero: at the first step of training the controller is the base, bit for bit."""
    from repro.learn.policy import PolicyController
    from repro.learn.state import make_agent

    cfg = load_train_config("configs/train/rsac_residual.yaml")
    agent = make_agent(cfg, 0, FEATURES, 3, privileged_dim=15)
    res = ResidualController(
        make_composer(cfg.residual.base, cfg.residual.bound, nominal), PolicyController(agent.actor, "r", 3, False)
    )
    env = random_motion_env(_with_delay(nominal, 0.3), 1.0)
    a = rollout(env, res, 3)
    b = rollout(env, make_controller(cfg.residual.base, nominal), 3)
    np.testing.assert_array_equal(a.commands["follower"], b.commands["follower"])
    assert set(a.telemetry["follower"]) >= {"base_vx", "residual_vx", "total_vx", "delay_estimate_s"}


def test_residual_base_must_be_classical(nominal):
    from repro.io import ReproError

    with pytest.raises(ReproError, match="not a classical controller"):
        make_composer("rsac", 0.25, nominal)


@pytest.fixture(scope="module")
def tiny_residual(tmp_path_factory):
    """A smoke-size residual run, trained once for this file: the wrapped K-pair scene and the SAC update with
    CAPS on the total command, end to end."""
    from repro.control.factory import composer_factory
    from repro.experiments.validate import tuning_seed_selection
    from repro.learn.train import train

    cfg = load_train_config("configs/train/rsac_residual.yaml")
    cfg = parse_model(type(cfg), {**cfg.model_dump(), **TINY}, "smoke")
    env_cfg = _tiny_env()
    out = tmp_path_factory.mktemp("residual") / "run"
    assert cfg.select_on == "tuning_seeds"  # one evaluation at this size: nothing to choose, nothing scored
    res = train(
        cfg,
        env_cfg,
        0,
        out,
        progress=False,
        composer=composer_factory(cfg, env_cfg),
        select=tuning_seed_selection("rsac_residual"),
    )
    return out, res


def test_residual_trains_end_to_end(tiny_residual, nominal):
    """The run writes a loadable residual: 13 inputs, its base and bound recorded, the deployed composition bounded."""
    import json

    out, res = tiny_residual
    assert res.env_steps >= TINY["total_steps"]
    meta = json.loads((out / "policy.json").read_text())
    assert meta["updates"] > 0
    assert meta["architecture"]["obs_dim"] == FEATURES
    assert {k: meta["train_config"]["residual"][k] for k in ("base", "bound")} == {
        "base": "pid_observer_adaptive",
        "bound": 0.25,
    }
    ctrl = make_controller("rsac_residual", nominal, checkpoint=out)
    tr = rollout(random_motion_env(nominal, 1.0), ctrl, 0)
    assert np.isfinite(tr.commands["follower"]).all()
    tel = tr.telemetry["follower"]
    assert np.abs(tel["residual_vx"]).max() <= 0.25 + 1e-6


def test_learning_beside_collection_workers_is_bit_identical_and_resumes_exactly(tiny_residual, tmp_path):
    """The shipped residual config collects in a worker process while the main process learns (collect_workers):
    whatever the processes' timing, the run is the same -- stopped after two of its three rounds and resumed, it ends
    on the very weights of the uninterrupted fixture run."""
    import torch

    from repro.control.factory import composer_factory
    from repro.learn.run_folder import load_tensors
    from repro.learn.train import train

    out, res = tiny_residual
    cfg = load_train_config("configs/train/rsac_residual.yaml")
    assert cfg.collect_workers == 1 and cfg.torch_threads == 1
    cfg = parse_model(type(cfg), {**cfg.model_dump(), **TINY, "total_steps": 200}, "smoke")
    env_cfg = _tiny_env()
    first = lambda files: [float(i) for i in range(len(files))]
    train(
        cfg, env_cfg, 0, tmp_path, progress=False, composer=composer_factory(cfg, env_cfg), select=first
    )  # 2 of 3 rounds
    longer = cfg.model_copy(update={"total_steps": TINY["total_steps"]})
    again = train(
        longer,
        env_cfg,
        0,
        tmp_path,
        resume=True,
        progress=False,
        composer=composer_factory(longer, env_cfg),
        select=first,
    )
    assert again.env_steps == res.env_steps
    a, b = (load_tensors(d / "policy_final.pt")["actor"] for d in (out, tmp_path))
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    assert not all(torch.equal(a[k], torch.zeros_like(a[k])) for k in a if "head.mean" in k)  # it did learn


def test_exported_residual_runs_composed_with_its_base(tiny_residual, nominal, tmp_path):
    """`repro export` of a residual records its base and bound and its source relative to the repository when it
    lies inside; `onnx:FILE` then runs base + actor and follows the torch controller over a whole episode."""
    import sys

    from repro.learn.export import export_policy

    out, _ = tiny_residual
    path = tmp_path / "r.onnx"
    meta = export_policy(out, path, "final")
    assert meta["residual"] == {"base": "pid_observer_adaptive", "bound": 0.25, "noise_input": False}
    assert meta["source"].endswith("policy_final.pt")
    env = random_motion_env(nominal, 1.0)
    a = rollout(env, make_controller("rsac_residual", nominal, checkpoint=out / "policy_final.pt"), 1)
    b = rollout(env, make_controller(f"onnx:{path}", nominal), 1)
    assert abs(a.distance_error["follower"].mean() - b.distance_error["follower"].mean()) < 1e-3
    assert "delay_estimate_s" in b.telemetry["follower"]  # the base runs beside the ONNX actor
    assert "onnxruntime" in sys.modules


def test_export_names_a_repository_checkpoint_relative_to_the_repository():
    from repro.io import REPO_ROOT
    from repro.learn.export import _relative

    assert (
        _relative(REPO_ROOT / "checkpoints" / "rsac" / "seed0" / "policy_best.pt")
        == "checkpoints/rsac/seed0/policy_best.pt"
    )


def test_actor_inputs_read_the_slot_and_the_observer_told_what_was_sent(nominal):
    """Issue 26 item 2: the actor reads Eq. (9), its slot (from the episode's desired pose, as a formation file gives
    it) and the adaptive observer's slot velocity; the observer never steers and dead-reckons the sent commands."""
    from repro.control.factory import make_actor_inputs
    from repro.control.observer import DriveOdometry
    from repro.envs import task as T
    from repro.learn.actor_inputs import SLOT_SCALE_M, AugmentedController

    inputs = make_actor_inputs(["slot", "slot_velocity"], nominal)
    actor = _Const([0.3, -0.2, 0.1])
    ctrl = AugmentedController(inputs, actor)
    tr = rollout(random_motion_env(nominal, 1.0), ctrl, seed=4)
    seen = np.array(actor.seen)
    assert seen.shape == (len(tr.commands["follower"]), 8)
    np.testing.assert_allclose(
        seen[:, 3:5], np.tile(tr.desired["follower"][:2] / SLOT_SCALE_M, (len(seen), 1)), atol=1e-6
    )
    assert np.abs(seen[20:, 5:8]).max() > 0.05  # the slot-velocity estimate moves with the leader
    ref = DriveOdometry(nominal)
    for _ in range(len(seen)):
        ref.advance(T.denormalize_action(np.array([0.3, -0.2, 0.1], np.float32), nominal.robot))
    np.testing.assert_allclose(inputs.observer.odo.pose, ref.pose, atol=1e-6)


def _selecting_smoke_config():
    """rsac_residual's recipe at smoke size, evaluated every 100 env steps and choosing its weights on the tuning
    seeds."""
    cfg = load_train_config("configs/train/rsac_residual.yaml")
    return parse_model(
        type(cfg),
        {**cfg.model_dump(), **TINY, "eval_every_steps": 100, "collect_workers": 0, "select_on": "tuning_seeds"},
        "smoke",
    )


def test_tuning_seed_selection_makes_the_lowest_scored_evaluation_policy_best(tmp_path):
    """select_on: tuning_seeds keeps every evaluation's actor; after the last, the one its scorer rates lowest is
    policy_best.pt bit for bit, policy.json says which and why, and the candidates are gone."""
    import json

    import torch

    from repro.control.factory import composer_factory
    from repro.learn.run_folder import load_tensors
    from repro.learn.train import train

    cfg = _selecting_smoke_config()
    env_cfg = _tiny_env()
    with pytest.raises(ValueError, match="select callable"):
        train(cfg, env_cfg, 0, tmp_path / "none", progress=False, composer=composer_factory(cfg, env_cfg))
    seen = {}

    def score(files):  # rates the second evaluation best
        for f in files:
            seen[f.name] = load_tensors(f)["actor"]
        return [0.2 if i != 1 else 0.1 for i in range(len(files))]

    train(cfg, env_cfg, 0, tmp_path / "run", progress=False, composer=composer_factory(cfg, env_cfg), select=score)
    names = list(seen)
    assert len(names) >= 3 and names == sorted(names, key=lambda n: int(n[len("policy_step") : -3]))
    best = load_tensors(tmp_path / "run" / "policy_best.pt")["actor"]
    assert all(torch.equal(best[k], seen[names[1]][k]) for k in best)
    assert not all(torch.equal(best[k], seen[names[-1]][k]) for k in best)  # not simply the last
    meta = json.loads((tmp_path / "run" / "policy.json").read_text())["best"]
    assert meta["selected_on"] == "tuning_seeds" and meta["env_steps"] == int(names[1][len("policy_step") : -3])
    assert meta["validation_distance_m"] == 0.1
    assert not list((tmp_path / "run").glob("policy_step*.pt"))
    once = cfg.model_copy(update={"eval_every_steps": TINY["total_steps"]})  # one evaluation: nothing to score
    train(
        once,
        env_cfg,
        0,
        tmp_path / "once",
        progress=False,
        composer=composer_factory(once, env_cfg),
        select=lambda files: pytest.fail("scored a single candidate"),
    )
    meta = json.loads((tmp_path / "once" / "policy.json").read_text())["best"]
    assert meta["validation_distance_m"] is None and not list((tmp_path / "once").glob("policy_step*.pt"))


def test_a_run_stopped_in_its_selection_resumes_into_it(tmp_path):
    """A selection that fails (or is killed) leaves every evaluated actor in the folder; --resume then runs the
    selection alone, with no more env steps, and a finished run still refuses to resume."""
    import json

    from repro.control.factory import composer_factory
    from repro.io import OutputError
    from repro.learn.train import train

    cfg = _selecting_smoke_config()
    env_cfg = _tiny_env()

    def broken(files):
        raise RuntimeError("killed in the selection")

    with pytest.raises(RuntimeError, match="killed"):
        train(cfg, env_cfg, 0, tmp_path, progress=False, composer=composer_factory(cfg, env_cfg), select=broken)
    kept = sorted(tmp_path.glob("policy_step*.pt"), key=lambda f: int(f.stem.removeprefix("policy_step")))
    assert len(kept) >= 2
    steps = json.loads((tmp_path / "policy.json").read_text())["env_steps"]
    seen = []
    res = train(
        cfg,
        env_cfg,
        0,
        tmp_path,
        resume=True,
        progress=False,
        composer=composer_factory(cfg, env_cfg),
        select=lambda files: seen.extend(files) or [0.2 if i else 0.1 for i in range(len(files))],
    )
    assert [f.name for f in seen] == [f.name for f in kept] and res.env_steps == steps
    meta = json.loads((tmp_path / "policy.json").read_text())
    assert meta["complete"] and meta["best"]["env_steps"] == int(kept[0].stem.removeprefix("policy_step"))
    assert not list(tmp_path.glob("policy_step*.pt"))
    with pytest.raises(OutputError, match="complete"):
        train(
            cfg,
            env_cfg,
            0,
            tmp_path,
            resume=True,
            progress=False,
            composer=composer_factory(cfg, env_cfg),
            select=broken,
        )


def test_ratio_to_base_selection_weighs_every_condition_the_same(monkeypatch):
    """select_score: ratio_to_base runs the base once on the same motions and scores each candidate by the geometric
    mean of its per-condition error over the base's, so a candidate 10 % above its base at an easy condition loses to
    one level with it there even when its mean distance (dominated by the hard conditions) is lower."""
    import math

    from repro.config import TrainConfig
    from repro.experiments import validate as V

    conds = {"delay_s 0": 0.03, "delay_s 0.5": 0.13}  # base alone: an easy and a hard condition
    made = {
        "base": conds,
        "a.pt": {"delay_s 0": 0.033, "delay_s 0.5": 0.115},
        "b.pt": {"delay_s 0": 0.030, "delay_s 0.5": 0.12},
    }
    asked = []

    def fake_validate(candidates, env_path, workers=2, progress=None, episodes=5):
        asked.append(candidates)
        return [
            {
                "conditions": {c: (e, 0) for c, e in made["base" if ck is None else ck].items()},
                "mean_distance_m": sum(made["base" if ck is None else ck].values()) / 2,
                "lost": 0,
            }
            for _, ck in candidates
        ]

    monkeypatch.setattr(V, "validate", fake_validate)
    rows = V.tuning_seed_selection("rsac_residual", episodes=20, score="ratio_to_base", base="pid_observer_adaptive")(
        ["a.pt", "b.pt"]
    )
    assert asked == [[("pid_observer_adaptive", None), ("rsac_residual", "a.pt"), ("rsac_residual", "b.pt")]]
    assert rows[0]["mean_distance_m"] < rows[1]["mean_distance_m"]  # the mean distance prefers a ...
    assert rows[0]["score"] == pytest.approx(math.sqrt(1.1 * 0.115 / 0.13))
    assert rows[1]["score"] < rows[0]["score"]  # ... the ratio prefers b, level with its base where the base is good
    assert rows[1]["base_conditions"] == conds
    plain = V.tuning_seed_selection("rsac_residual", score="mean_distance")(["a.pt"])
    assert asked[-1] == [("rsac_residual", "a.pt")] and plain[0]["score"] == pytest.approx(0.074)
    cfg = load_train_config("configs/train/rsac_residual.yaml").model_dump()
    with pytest.raises(ValueError, match="ratio_to_base"):
        TrainConfig.model_validate({**cfg, "residual": None, "select_score": "ratio_to_base"})
    assert load_train_config("configs/ablations/rsac_residual_ratio.yaml").select_score == "ratio_to_base"


def test_not_above_base_selection_treats_the_base_as_a_bound():
    """select_not_above_base: the best-scored candidate loses to one never above its base; when every candidate is above
    it somewhere, the least above it wins; without the flag the plain score decides (the earliest on a tie)."""
    from repro.config import TrainConfig
    from repro.learn.train import choose_candidate, worst_ratio_to_base

    base = {"delay_s 0": 0.030, "noise_m 0.05": 0.120}

    def row(score, d0, n5):
        return {"score": score, "conditions": {"delay_s 0": d0, "noise_m 0.05": n5}, "base_conditions": base}

    rows = [row(0.90, 0.033, 0.095), row(0.93, 0.030, 0.105), row(0.95, 0.029, 0.110)]
    assert worst_ratio_to_base(rows[0]) == pytest.approx(1.1)
    assert choose_candidate(rows) == 0  # the score alone takes the one 10 % above its base with no delay
    assert choose_candidate(rows, not_above_base=True) == 1  # level is not above
    above = [row(0.90, 0.033, 0.095), row(0.92, 0.031, 0.100), row(0.85, 0.036, 0.090)]
    assert choose_candidate(above, not_above_base=True) == 1  # none qualifies: the least above at its worst
    assert choose_candidate([0.2, 0.1, 0.1]) == 1 and choose_candidate([]) == 0
    cfg = load_train_config("configs/train/rsac_residual.yaml").model_dump()
    with pytest.raises(ValueError, match="select_not_above_base"):
        TrainConfig.model_validate({**cfg, "select_score": "mean_distance", "select_not_above_base": True})


def test_paired_comparison_calls_a_condition_above_only_when_its_interval_excludes_zero():
    """`repro eval validate --against`: the same motions pair episode by episode, so a small but steady excess is
    'above' while a larger but erratic one is 'level'; the interval is Student t's (df 4: 2.776)."""
    from repro.experiments.validate import paired_against, t975

    assert t975(4) == pytest.approx(2.7764, rel=3e-3) and t975(39) == pytest.approx(2.0227, rel=1e-4)
    ref = {
        "per_episode": {
            "steady": [0.03, 0.05, 0.02, 0.04, 0.06],
            "erratic": [0.03, 0.05, 0.02, 0.04, 0.06],
            "better": [0.03, 0.05, 0.02, 0.04, 0.06],
        }
    }
    row = {
        "per_episode": {
            "steady": [0.031, 0.0512, 0.0209, 0.041, 0.0611],  # +1 mm each, +-0.1 mm
            "erratic": [0.05, 0.03, 0.05, 0.02, 0.09],  # +6 mm on average, +-2 cm
            "better": [0.02, 0.04, 0.01, 0.03, 0.05],
        }
    }
    p = paired_against(row, ref)
    assert (
        p["steady"]["verdict"] == "above" and p["erratic"]["verdict"] == "level" and p["better"]["verdict"] == "below"
    )
    d = np.array(row["per_episode"]["erratic"]) - np.array(ref["per_episode"]["erratic"])
    half = 2.7764 * d.std(ddof=1) / np.sqrt(5)
    lo, hi = p["erratic"]["ci95_m"]
    assert (lo + hi) / 2 == pytest.approx(d.mean()) and (hi - lo) / 2 == pytest.approx(half, rel=3e-3)
    assert p["steady"]["ratio"] == pytest.approx(np.mean(row["per_episode"]["steady"]) / 0.04)


def _blend(**over):
    from repro.config import RawPIDBlendConfig, load_pid_config
    from repro.control.factory import gains_of, raw_pid_blend
    from repro.control.pid import PIDController

    nominal = load_env_config("configs/env.yaml")
    c = RawPIDBlendConfig(**over)
    raw = PIDController(nominal.robot, nominal.task, nominal.world.control_dt, gains_of(load_pid_config(c.pid_config)))
    return raw_pid_blend(nominal, c), raw, c


def test_raw_pid_blend_weighs_the_observer_by_the_measured_noise_and_loss():
    """``bank.blend`` (0.18.0): the command is w * observer + (1 - w) * pid_tuned's PID on the raw error, with w = 1 on
    a
    clean sensor, ``weight_at_noise_high`` once the robust sigma estimate reaches ``noise_high``, and
    ``weight_at_loss_high`` once the share of lost packets reaches ``loss_high``; the raw PID is the plain PID fed the
    same errors (a lost packet repeats the last one, as a plain PID sees it)."""
    rng = np.random.default_rng(0)
    u_obs = np.array([0.3, -0.1, 0.05])
    cases = {"clean": (0.0, 0.0), "noisy": (0.05, 0.0), "lossy": (0.0, 0.5)}
    for name, (sigma, loss) in cases.items():
        blend, raw, c = _blend()
        error = np.zeros(3)
        for k in range(150):
            fresh = k == 0 or (k % 2 == 1 if loss else True)  # every other packet lost
            if fresh:
                error = np.array([0.2, 0.1, 0.0]) + rng.normal(0, sigma, 3) * (sigma > 0)
            z = np.array([[0.01 * k, 0.0, 0.0]]) + (rng.normal(0, sigma, (1, 3)) if sigma else 0.0)  # a slot at 0.1 m/s
            u = blend.mix(u_obs, error, z, fresh, 0)
            u_raw = raw.velocity(error)
        want = {"clean": 1.0, "noisy": c.weight_at_noise_high, "lossy": c.weight_at_loss_high}[name]
        assert blend.weight == pytest.approx(want), name
        np.testing.assert_allclose(u, want * u_obs + (1 - want) * u_raw, atol=1e-12)
    assert blend.loss_estimate == pytest.approx(0.5, abs=0.02)


def test_shipped_base_blends_toward_the_raw_pid_only_behind_a_noisy_sensor_or_lost_packets(nominal):
    """The shipped base (tuned by ``repro tune observer-adaptive`` stage 3): on the nominal sensor the observer-PID
    steers alone after the first second; behind a 5 cm sensor its sigma estimate reads 5 cm (within 15 %) and the
    observer's weight falls to ``weight_at_noise_high``; with half the packets lost to ``weight_at_loss_high``."""
    from repro.config import load_adaptive_observer_config
    from repro.sim.condition import with_condition

    blend = load_adaptive_observer_config("configs/pid/observer_adaptive.yaml").bank.blend
    assert blend is not None
    tel = {}
    for name, cfg in (
        ("nominal", nominal),
        ("noisy", with_condition(nominal, noise_m=0.05)),
        ("lossy", with_condition(nominal, packet_loss=0.5)),
    ):
        tel[name] = rollout(
            random_motion_env(cfg, 1.0), make_controller("pid_observer_adaptive", nominal), seed=1000
        ).telemetry["follower"]
    assert np.all(tel["nominal"]["observer_weight"][10:] == 1.0)
    assert np.median(tel["noisy"]["sigma_estimate_m"][50:]) == pytest.approx(0.05, rel=0.15)
    assert np.median(tel["noisy"]["observer_weight"][50:]) == pytest.approx(blend.weight_at_noise_high)
    assert np.median(tel["lossy"]["observer_weight"][50:]) == pytest.approx(blend.weight_at_loss_high, abs=0.1)


def test_blend_ramps_out_of_order_are_refused_in_one_line(tmp_path):
    import yaml

    from repro.config import ConfigError, load_adaptive_observer_config

    doc = yaml.safe_load(Path("configs/pid/observer_adaptive.yaml").read_text())
    doc["bank"]["blend"]["noise_low"] = 0.05  # above noise_high
    bad = tmp_path / "oa.yaml"
    bad.write_text(yaml.safe_dump(doc))
    with pytest.raises(ConfigError) as e:
        load_adaptive_observer_config(bad)
    assert "oa.yaml" in str(e.value) and "noise_low < noise_high" in str(e.value) and "\n" not in str(e.value)


def test_blend_only_tuning_needs_the_recorded_stages(tmp_path):
    import yaml

    from repro.experiments.tune_observer import run_adaptive
    from repro.io import ReproError

    doc = yaml.safe_load(Path("configs/pid/observer_adaptive.yaml").read_text())
    doc.pop("tuning")
    p = tmp_path / "oa.yaml"
    p.write_text(yaml.safe_dump(doc))
    with pytest.raises(ReproError, match="--blend-only needs the first two stages"):
        run_adaptive(load_env_config("configs/env.yaml"), p, blend_only=True)


def test_second_difference_noise_median_is_numpys_to_the_bit():
    """The sigma estimate's partial-sort median (it runs every period of every pair) equals ``np.median`` exactly,
    for odd and even counts and once the ring has wrapped, so a recorded run reproduces to the last digit."""
    from repro.control.adaptive_observer import SecondDifferenceNoise

    rng = np.random.default_rng(1)
    for window in (3, 4, 11, 100):
        est = SecondDifferenceNoise(window)
        for _ in range(150):
            est.add(None if rng.random() < 0.3 else rng.normal(0, 0.05, (6, 3)))
            for d in range(6 if len(est) else 0):
                assert est.sigma(d) == float(np.median(est.diffs[: len(est), d])) / 0.6745
        assert len(est) == min(window, est.count) and (window > 50 or len(est) == window)


def test_the_outage_ramp_moves_the_command_toward_the_raw_pid_through_a_burst_of_losses():
    """``blend.outage_*`` (0.19.0): the observer's weight falls from 1 at ``outage_low`` packets lost in a row to
    ``weight_at_outage_high`` at ``outage_high``, and is back to 1 with the next packet; off (``outage_high`` 0) it
    never moves, and a config without it dumps (and pins) as before."""
    from repro.config import EnvConfig, RawPIDBlendConfig
    from repro.control.adaptive_observer import RawPIDBlend
    from repro.control.pid import PIDController, PIDGains

    cfg = EnvConfig()
    g = {ax: PIDGains(2.0, 1.0, 0.01) for ax in "xyz"}
    blend = RawPIDBlend(
        PIDController(cfg.robot, cfg.task, 0.1, g), 100, 2, 1000, 0.01, 0.04, 0.5, 0.2, 0.45, 0.5, 2, 6, 0.2
    )
    z, e = np.zeros((1, 3)), np.array([0.1, 0.0, 0.0])
    weights = []
    for k in range(12):
        blend.mix(np.zeros(3), e, z + 0.001 * k, k == 0 or k > 9, 0)
        weights.append(blend.weight)
    # lost from k = 1: outages 1..9; the ramp: 1 up to 2 lost in a row, 0.2 from 6 on, linear between
    assert weights[:3] == [1.0, 1.0, 1.0] and weights[4] == pytest.approx(1 - 0.8 * 2 / 4)
    assert weights[6:10] == [pytest.approx(0.2)] * 4 and weights[10] == 1.0
    assert "outage_high" not in RawPIDBlendConfig().model_dump()
    assert RawPIDBlendConfig(outage_low=1, outage_high=5).model_dump()["outage_high"] == 5
    with pytest.raises(ValueError, match="outage_low < outage_high"):
        RawPIDBlendConfig(outage_low=5, outage_high=5)


def test_the_stage_4_base_holds_a_delay_step(nominal):
    """0.19.0's stage 4 (``repro tune observer-adaptive --network-only``) shortened the bank's memory: through a step of
    the delay from 0.1 to 0.4 s at t = 10 s the shipped base acts on the new delay (or its neighbour: the short memory
    flickers) from 1 s after the step on, and stays closer to its slot, where 0.18.0's memory is still far from it
    3 s after the step."""
    from repro.experiments.random_motion import condition_configs

    run, built = condition_configs(nominal, link={"delay_step": (10.0, 0.4)})
    env = random_motion_env(run, 1.0)
    after = {}
    for name, ctrl in (("shipped", make_controller("pid_observer_adaptive", built)), ("0.18.0", _adaptive_0180(built))):
        tr = rollout(env, ctrl, seed=2)
        est, t = tr.telemetry["follower"]["delay_estimate_s"], tr.times[:-1]
        near = np.abs(est[(t >= 11.0) & (t < 13.0)] - 0.4) <= 0.1 + 1e-9
        after[name] = (float(np.mean(near)), tr.distance_error["follower"])
    assert after["shipped"][0] > 0.95 and after["0.18.0"][0] < 0.1
    assert after["shipped"][1].max() < after["0.18.0"][1].max()


def test_a_residual_on_some_axes_leaves_the_others_to_its_base():
    """Issue 40: ``residual.axes``: the residual reaches only the channels it names; the config omits the default."""
    from repro.config import ResidualSettings
    from repro.learn.residual import ResidualComposer

    class Base:
        def reset(self):
            pass

        def act(self, obs):
            return np.array([0.1, -0.2, 0.3])

    c = ResidualComposer(Base(), 0.25, np.array([2.0, 2.0, 1.5]), axes=("vx",))
    c.features(np.zeros(3, np.float32))
    np.testing.assert_allclose(c.compose(np.array([1.0, 1.0, -1.0])), [0.35, -0.2, 0.3], atol=1e-6)
    assert "axes" not in ResidualSettings(base="pid").model_dump()
    assert ResidualSettings(base="pid", axes=["vx"]).model_dump()["axes"] == ["vx"]
    with pytest.raises(ValueError, match="residual axes"):
        ResidualComposer(Base(), 0.25, np.array([2.0, 2.0, 1.5]), axes=("vz",))


def test_body_frame_error_is_the_slot_seen_from_the_pose():
    """The start-up hold's error (0.24.0) is the world-fixed slot in the follower's body frame: a slot 1 m ahead of
    a follower turned 90 degrees to the left lies 1 m to its right; at the slot itself the error is zero."""
    from repro.control.observer import body_frame_error

    np.testing.assert_allclose(
        body_frame_error(np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, np.pi / 2])),
        [0.0, -1.0, -np.pi / 2],
        atol=1e-12,
    )
    np.testing.assert_allclose(body_frame_error(np.array([2.0, -1.0, 0.3]), np.array([2.0, -1.0, 0.3])), 0.0)


def test_the_start_up_hold_holds_the_slot_until_a_second_packet_then_repeats_the_error():
    """``blend.hold_slot_until_packets`` (0.24.0): after the first packet and before the second, a lost packet's raw
    PID reads the last measured slot seen from the odometry pose now, so a follower that has reached the slot gets no
    further push; from the second packet on it repeats the last error, as before. Off (0) it never holds, and a config
    without it dumps (and pins) as before."""
    from repro.config import EnvConfig, RawPIDBlendConfig
    from repro.control.adaptive_observer import RawPIDBlend
    from repro.control.pid import PIDController, PIDGains

    cfg = EnvConfig()
    g = {ax: PIDGains(2.0, 0.0, 0.0) for ax in "xyz"}

    def blend(hold: int) -> RawPIDBlend:  # the observer's weight 0 from the first lost packet: the raw PID alone
        return RawPIDBlend(
            PIDController(cfg.robot, cfg.task, 0.1, g),
            100,
            1000,
            1000,
            0.01,
            0.04,
            0.5,
            0.2,
            0.45,
            0.5,
            0,
            1,
            0.0,
            hold,
        )

    slot, e = np.array([[0.8, 0.0, 0.0]]), np.array([0.8, 0.0, 0.0])  # measured from the origin: 0.8 m ahead
    at_slot = np.array([0.8, 0.0, 0.0])  # the follower's odometry pose: it has reached the slot
    held, repeated = blend(2), blend(0)
    for b in (held, repeated):
        b.mix(np.zeros(3), e, slot, True, 0, np.zeros(3))
    u_held = held.mix(np.zeros(3), e, slot, False, 0, at_slot)
    u_repeated = repeated.mix(np.zeros(3), e, slot, False, 0, at_slot)
    np.testing.assert_allclose(u_held, 0.0, atol=1e-12)  # the slot is reached: nothing left to drive
    assert u_repeated[0] > 0.5  # the repeated 0.8 m error still drives it on
    # the second packet: from now on a lost packet repeats the error in both
    for b in (held, repeated):
        b.mix(np.zeros(3), e, slot, True, 0, np.zeros(3))
    np.testing.assert_allclose(
        held.mix(np.zeros(3), e, slot, False, 0, at_slot), repeated.mix(np.zeros(3), e, slot, False, 0, at_slot)
    )
    assert "hold_slot_until_packets" not in RawPIDBlendConfig().model_dump()
    assert RawPIDBlendConfig(hold_slot_until_packets=2).model_dump()["hold_slot_until_packets"] == 2


def _bank_with(**over):
    from repro.config import load_adaptive_observer_config

    cfg = load_adaptive_observer_config("configs/pid/observer_adaptive.yaml")
    return cfg.model_copy(update={"bank": cfg.bank.model_copy(update=over)})


def test_the_delay_gain_schedule_softens_the_loop_geometrically_in_the_acted_on_delay(nominal):
    """kp and ki times delay_gain_scale ** ((d - shortest) / (longest - shortest)) under the acted-on delay d, on top of
    the sigma's schedule; at 1 (off) exactly the sigma's gains."""
    from repro.control.factory import make_adaptive_observer

    for scale in (1.0, 0.5):
        c = make_adaptive_observer(nominal, _bank_with(delay_gain_scale=scale, noise_forgetting=None))
        S, D = len(c.sigmas), len(c.delays)
        for i in (0, S * (D // 2) + 1, len(c.hyp_delay) - 1):  # shortest, a middle, the longest delay hypothesis
            c.reset()
            c.best = i  # one period acted on hypothesis i (a lost packet: the bank only predicts, no new pick)
            c.command(np.array([0.3, -0.2, 0.1]), fresh=False)
            frac = (c.hyp_delay[i] - c.delays.min()) / (c.delays.max() - c.delays.min())
            np.testing.assert_allclose(c.pid.kp, c.kp_of[i % S] * scale**frac)
            np.testing.assert_allclose(c.pid.ki, c.ki_of[i % S] * scale**frac)
            if scale == 1.0:
                assert np.array_equal(c.pid.kp, c.kp_of[i % S])


def test_the_sigma_on_slower_evidence_ignores_one_period_that_favours_the_noisiest_filter(nominal):
    """With noise_forgetting the sigma is the one whose slow evidence, summed over the delays, leads, and the delay
    within it is the bank's own (fast) choice: one period's evidence for the noisiest sigma (a leader's manoeuvre)
    moves the fast weights to it and leaves the slow choice on the sigma that predicted well before."""
    from repro.control.factory import make_adaptive_observer

    c = make_adaptive_observer(nominal, _bank_with(noise_forgetting=0.95))
    S = len(c.sigmas)
    c.reset()
    c.scored_periods, c.hold_released = 10**6, True  # past the start-up hold
    c.logw_noise = np.tile(np.array([0.0, -2.0, -4.0]), len(c.delays))  # ten periods ago: sigma 0 predicted best
    c.logw = np.tile(np.array([-6.0, -3.0, 0.0]), len(c.delays))  # this period: the noisiest sigma leads...
    c.logw[2 * S + 0] = -1.0  # ...and within sigma 0 the delay hypothesis 2 leads
    assert c._pick() == 2 * S + 0
    fast = make_adaptive_observer(nominal, _bank_with(noise_forgetting=None))
    fast.reset()
    fast.scored_periods, fast.hold_released, fast.logw = 10**6, True, c.logw.copy()
    assert fast._pick() % S == S - 1  # one forgetting: the noisiest sigma


def test_the_two_schedule_options_off_dump_and_pin_as_before():
    from repro.config import HypothesisBank

    cfg = _bank_with()
    doc = cfg.bank.model_dump()
    off = HypothesisBank.model_validate({**doc, "noise_forgetting": None, "delay_gain_scale": 1.0}).model_dump()
    assert "noise_forgetting" not in off and "delay_gain_scale" not in off
    on = HypothesisBank.model_validate({**doc, "noise_forgetting": 0.95, "delay_gain_scale": 0.7}).model_dump()
    assert on["noise_forgetting"] == 0.95 and on["delay_gain_scale"] == 0.7


def test_the_delay_dwell_acts_on_a_new_delay_only_after_it_led_that_many_periods_in_a_row(nominal):
    """delay_dwell_periods N: a choice with the acted-on delay is taken at once (a sigma switch); one with another
    delay only on the N-th period in a row that this same delay is the choice; an interruption restarts the count.
    0 (off) is omitted from the dump, so every pinned base reads as before."""
    from repro.config import HypothesisBank
    from repro.control.factory import make_adaptive_observer

    c = make_adaptive_observer(nominal, _bank_with(delay_dwell_periods=3))
    S = len(c.sigmas)
    c.reset()
    c.best = 1 * S  # acting on delay hypothesis 1, sigma 0
    assert c._dwell(1 * S + 2) == 1 * S + 2  # the same delay, another sigma: at once
    c.best = 1 * S
    assert [c._dwell(5 * S) for _ in range(2)] == [1 * S, 1 * S]  # the longest delay leads twice: held
    assert c._dwell(0) == 1 * S  # another delay interrupts...
    assert [c._dwell(5 * S) for _ in range(3)] == [1 * S, 1 * S, 5 * S]  # ...so three in a row from there
    off = make_adaptive_observer(nominal, _bank_with(delay_dwell_periods=0))
    assert off.delay_dwell == 0
    doc = _bank_with().bank.model_dump()
    assert "delay_dwell_periods" not in HypothesisBank.model_validate({**doc, "delay_dwell_periods": 0}).model_dump()
    assert HypothesisBank.model_validate({**doc, "delay_dwell_periods": 3}).model_dump()["delay_dwell_periods"] == 3


@pytest.mark.parametrize(
    "run, needs, flag",
    [
        ("run_startup_stage", "best_stage5", "--startup-only"),
        ("run_schedule_stage", "best_stage6", "--schedule-only"),
        ("run_dwell_stage", "best_stage6", "--dwell-only"),
    ],
)
def test_a_late_tuning_stage_needs_the_recorded_stage_before_it(tmp_path, run, needs, flag):
    import yaml

    from repro.experiments import tune_observer
    from repro.io import ReproError

    doc = yaml.safe_load(Path("configs/pid/observer_adaptive.yaml").read_text())
    doc["tuning"].pop(needs)
    p = tmp_path / "oa.yaml"
    p.write_text(yaml.safe_dump(doc))
    with pytest.raises(ReproError, match=f"{flag} needs the earlier stages"):
        getattr(tune_observer, run)(load_env_config("configs/env.yaml"), p)


def test_the_sigma_on_slower_evidence_keeps_the_nominal_loop_through_manoeuvres_with_no_delay(nominal):
    """Stage 7's mechanism (docs/diagnosis.md, 0.25.0; measured, not adopted): with no delay and the nominal sensor,
    the bank on one half-second memory acts on its noisiest sigma, and so on its softest gains, through a leader's
    manoeuvres; with the sigma on slower evidence it mostly does not, and follows closer (tuning seed 1001, 1 m/s)."""
    from repro.control.base import SafeController
    from repro.control.factory import make_adaptive_observer
    from repro.envs import task as T
    from repro.sim.condition import with_condition

    env = random_motion_env(with_condition(nominal, delay_s=0.0), 1.0)
    noisiest, error = {}, {}
    for nf in (None, 0.95):
        cfg = _bank_with(noise_forgetting=nf)
        tr = rollout(
            env,
            SafeController(make_adaptive_observer(nominal, cfg), T.normalize_action([0, 0, 0], nominal.robot)),
            1001,
        )
        noisiest[nf] = np.mean(np.isclose(tr.telemetry["follower"]["noise_estimate_m"], cfg.bank.sigmas()[-1]))
        error[nf] = tr.distance_error["follower"].mean()
    assert noisiest[None] > 0.3 and noisiest[0.95] < 0.15
    assert error[0.95] < 0.95 * error[None]


def test_a_stage_on_a_copy_leaves_the_config_and_returns_that_stage_only(tmp_path):
    """``stage_on_copy`` (the probes' way to rerun a late stage that was not adopted): the stage rewrites a copy, the
    config on disk is byte for byte as before, and what comes back is that stage's record under ``tuning``."""
    import yaml

    from repro.experiments.tune_observer import stage_on_copy

    path = tmp_path / "observer_adaptive.yaml"
    path.write_text(Path("configs/pid/observer_adaptive.yaml").read_text())
    before = path.read_bytes()

    def fake_stage(env_cfg, copy):
        doc = yaml.safe_load(Path(copy).read_text())
        doc["tuning"].update({"stage9": [{"score": 1.0}], "best_stage9": {"score": 1.0}})
        Path(copy).write_text(yaml.safe_dump(doc))

    got = stage_on_copy(load_env_config("configs/env.yaml"), path, fake_stage, 9)
    assert got == {"stage9": [{"score": 1.0}], "best_stage9": {"score": 1.0}}
    assert path.read_bytes() == before


def test_the_network_conditions_labels_name_each_condition_in_order():
    """``network_condition_names`` (the probes' table labels) has one label per tuning condition of stage 4, and each
    label says what that condition runs: the delay, noise or loss, the step's delays, the burst length, the jitter."""
    from repro.experiments.tune_observer import network_condition_names, network_conditions

    env = load_env_config("configs/env.yaml")
    names, conds = network_condition_names(env), network_conditions(env)
    assert len(names) == len(conds) == 15 and len(set(names)) == 15
    for name, c in zip(names[:6], conds[:6], strict=True):
        assert name == f"delay {c.sensing.delay_s:g}"
    assert names[6:9] == [f"noise {c.sensing.position_noise_std:g}" for c in conds[6:9]]
    assert names[9:11] == [f"loss {c.sensing.packet_loss:g}" for c in conds[9:11]]
    assert names[11:] == ["step up 0.1 -> 0.35 s", "step down 0.35 -> 0.1 s", "bursts of 5", "jitter 0.07 s"]
    assert conds[12].sensing.delay_s == 0.35 and conds[10 + 3].sensing.packet_loss == 0.3
