import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import repro.envs  # noqa: F401  (registers the env)
from repro.config import EnvConfig, TaskConfig
from repro.envs import task as T
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.sim.kinematics import relative_pose

TASK = TaskConfig()


def test_check_env_and_registration():
    env = gym.make("repro/LeaderFollower-v0")
    check_env(env.unwrapped)
    assert env.observation_space.shape == (3,) and env.action_space.shape == (3,)


def test_state_formula_hand_case():
    desired = np.array([2.0, 0.0, 0.0])
    rel = np.array([2.3, -0.6, 0.5])
    # Eq. (9), order [theta, x, y], ranges 2 * bound
    expected = [0.5 / (2 * TASK.bound_theta), 0.3 / 3.0, -0.6 / 3.0]
    assert np.allclose(T.normalized_state(rel, desired, TASK), expected, atol=1e-6)
    assert np.allclose(T.error_from_state(T.normalized_state(rel, desired, TASK), TASK), [0.3, -0.6, 0.5], atol=1e-5)


def test_reward_formula_hand_case():
    desired = np.array([2.0, 0.0, 0.0])
    assert T.formation_reward(desired, desired, TASK) == pytest.approx(TASK.reward_offset)
    rel = np.array([2.3, -0.6, 0.5])
    expected = 1.0 - (0.5 / TASK.bound_theta + 0.3 / 1.5 + 0.6 / 1.5) / 3
    assert T.formation_reward(rel, desired, TASK) == pytest.approx(expected)
    # at the bounds the original reward term is exactly 1
    edge = desired + np.array([1.5, 1.5, TASK.bound_theta])
    assert T.formation_reward(edge, desired, TASK) == pytest.approx(0.0, abs=1e-6)


def test_action_normalisation_round_trip():
    rc = EnvConfig().robot
    assert np.allclose(T.denormalize_action([-1, 0, 1], rc), [rc.vx.low, 0.0, rc.wz.high])
    tw = np.array([0.7, -1.1, 0.3])
    assert np.allclose(T.denormalize_action(T.normalize_action(tw, rc), rc), tw)
    assert np.allclose(T.denormalize_action([np.nan, 5.0, -5.0], rc), [0.0, rc.vy.high, rc.wz.low])


def test_observations_and_rewards_stay_in_bounds():
    env = LeaderFollowerEnv()
    obs, _ = env.reset(seed=0)
    rng = np.random.default_rng(0)
    for _ in range(300):
        obs, r, term, trunc, _info = env.step(rng.uniform(-1, 1, 3))
        assert env.observation_space.contains(obs)
        assert -2.0 <= r <= TASK.reward_offset
        if not term:
            assert np.all(np.abs(obs) <= 0.5 + 0.05)  # noise and delay may push it slightly
        if term or trunc:
            obs, _ = env.reset()


def test_info_errors_match_true_relative_pose(ideal_cfg):
    env = LeaderFollowerEnv(ideal_cfg)
    env.reset(seed=1)
    _, _, _, _, info = env.step(np.zeros(3))
    poses = env.world.poses()
    rel = relative_pose(poses[0], poses[1])
    assert np.allclose(info["relative_pose"], rel)
    assert info["distance_error"] == pytest.approx(np.hypot(*(rel[:2] - env.desired[:2])))


def test_seeded_reset_is_reproducible():
    def run(seed):
        env = LeaderFollowerEnv()
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for _k in range(30):
            obs, *_ = env.step(np.array([0.2, -0.1, 0.05]))
            out.append(obs)
        return np.array(out)

    assert np.array_equal(run(5), run(5))
    assert not np.array_equal(run(5), run(6))


def test_termination_and_truncation():
    env = LeaderFollowerEnv(EnvConfig(task=TaskConfig(episode_s=3.0)))
    env.reset(seed=2)
    for _ in range(30):
        _, _, term, trunc, _ = env.step(np.array([-1.0, 1.0, 1.0]))  # drive away from the leader
        if term:
            break
    assert term and not trunc
    env = LeaderFollowerEnv(EnvConfig(task=TaskConfig(episode_s=3.0, terminate_on_bounds=False)))
    env.reset(seed=2)
    steps = 0
    for steps in range(1, 31):  # noqa: B007 -- the count is the assertion
        _, _, term, trunc, _ = env.step(np.array([-1.0, 1.0, 1.0]))
    assert trunc and not term and steps == 30


def test_delay_shifts_observation():
    from repro.config import SensingConfig

    cfg = EnvConfig(sensing=SensingConfig(position_noise_std=0, angle_noise_std=0, delay_s=0.2))
    env = LeaderFollowerEnv(cfg)
    env.reset(seed=3)
    true_states = []
    obs_seen = []
    for _ in range(6):
        obs, _, _, _, info = env.step(np.zeros(3))
        true_states.append(T.normalized_state(info["relative_pose"], env.desired, cfg.task))
        obs_seen.append(obs)
    assert np.allclose(obs_seen[4], true_states[2], atol=1e-6)  # two control periods late
