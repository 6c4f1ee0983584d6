"""Long columns (issue 18): the leader_predecessor observation, the string references, the theory,
the shipped column files, and the multi-agent faces (PettingZoo, Gymnasium vector env)."""

import json
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest

from repro.config import EnvConfig, FormationConfig, SensingConfig, load_formation_config
from repro.envs import task as T
from repro.envs.formation import FormationEnv
from repro.experiments import strings as S
from repro.experiments.formation import column, run_formation
from repro.io import REPO_ROOT

IDEAL = EnvConfig(sensing=SensingConfig(position_noise_std=0, angle_noise_std=0, delay_s=0))


def _with(f: FormationConfig, **kw) -> FormationConfig:
    return FormationConfig.model_validate({**f.model_dump(exclude_none=True), **kw})


def test_the_root_slot_of_a_straight_column_is_depth_times_spacing_ahead():
    f = column(5, spacing=1.5)
    want = T.root_desired_poses(
        {e.follower: e.leader for e in f.edges},
        {e.follower: T.desired_relative_pose(e.distance, e.bearing_deg) for e in f.edges},
    )
    for k in range(2, 6):
        np.testing.assert_allclose(want[f"R{k}"], [1.5 * (k - 1), 0.0, 0.0], atol=1e-12)


def test_root_error_is_eq9s_error_for_the_direct_leader_and_exact_for_a_far_rotated_root():
    rng = np.random.default_rng(0)
    for _ in range(20):  # the direct leader, heading errors up to 0.3 rad: the two agree where Eq. (9) is exact
        rel, want = np.r_[rng.uniform(1, 3, 2), 0.0], np.r_[rng.uniform(1, 3, 2), 0.0]
        np.testing.assert_allclose(T.root_error(rel, want), T.pose_error(rel, want), atol=1e-12)
    # a follower exactly in its slot 30 m behind the root but rotated by 0.1 rad: no position error at all
    from repro.sim.kinematics import relative_pose

    follower = np.array([-30.0, 0.0, 0.1])
    rel = relative_pose(np.zeros(3), follower)
    e = T.root_error(rel, np.array([30.0, 0.0, 0.0]))
    np.testing.assert_allclose(e[:2], 0.0, atol=1e-9)
    assert e[2] == pytest.approx(-0.1)


def test_leader_predecessor_observation_adds_the_root_and_keeps_eq9():
    f = column(4, duration_s=2.0)
    pre, lp = FormationEnv(IDEAL, f), FormationEnv(IDEAL, _with(f, topology="leader_predecessor"))
    o_pre, _ = pre.reset(seed=0)
    o_lp, _ = lp.reset(seed=0)
    assert o_pre.shape == (3, 3) and o_lp.shape == (3, 9) and lp.observation_space.shape == (3, 9)
    act = np.tile([0.3, 0.0, 0.0], (3, 1))
    for _ in range(5):
        o_pre, *_ = pre.step(act)
        o_lp, *_ = lp.step(act)
    np.testing.assert_allclose(o_lp[:, :3], o_pre, atol=1e-6)  # Eq. (9) unchanged
    rel = lp.core.relative(lp.world.poses())  # ideal sensing: the measurement is the truth
    for e in range(3):
        want = T.normalized_error(
            T.root_error(
                rel[e] if e == 0 else lp.core._root_truth(lp.world.poses(), np.zeros((4, 3)))[0][e],
                lp.core.root_desired[e],
            ),
            IDEAL.task,
        )
        np.testing.assert_allclose(o_lp[e, 3:6], want, atol=1e-6)
    assert o_lp[0, 3] == pytest.approx(o_lp[0, 0], abs=1e-6)  # depth 1: the root is the leader (same heading error)
    # the root's twist in the follower frame, over the command half-range
    half = (T.action_limits(IDEAL.robot)[1] - T.action_limits(IDEAL.robot)[0]) / 2
    assert abs(o_lp[2, 6] * half[0] - lp.world.body_twists()[0][0]) < 0.05


def test_the_broadcast_leaves_the_eq9_channel_bit_for_bit_unchanged_under_noise_and_loss():
    f = column(4, duration_s=3.0)
    cfg = EnvConfig(sensing=SensingConfig(position_noise_std=0.02, angle_noise_std=0.02, delay_s=0.2, packet_loss=0.3))
    pre, lp = FormationEnv(cfg, f), FormationEnv(cfg, _with(f, topology="leader_predecessor"))
    o_pre, _ = pre.reset(seed=3)
    o_lp, _ = lp.reset(seed=3)
    rng = np.random.default_rng(0)
    for _ in range(30):
        np.testing.assert_array_equal(o_lp[:, :3], o_pre)
        a = rng.uniform(-0.5, 0.5, (3, 3))
        o_pre, *_ = pre.step(a)
        o_lp, *_ = lp.step(a)


def test_a_per_edge_topology_overrides_the_formations():
    f = column(3, duration_s=1.0)
    edges = [e.model_dump(exclude_none=True) for e in f.edges]
    edges[1]["topology"] = "leader_predecessor"
    env = FormationEnv(IDEAL, _with(f, edges=edges))
    obs, _ = env.reset(seed=0)
    assert obs.shape == (2, 9) and np.all(obs[0, 3:] == 0) and np.any(obs[1, 3:] != 0)


def test_the_theory_says_integral_predecessor_following_amplifies_and_leader_feedback_damps():
    cfg = EnvConfig()
    pid_peak, _ = S.predicted_hop_gain(cfg, kp=2.0, ki=1.0)
    p_peak, _ = S.predicted_hop_gain(cfg, kp=0.5)
    lp_peak, _ = S.predicted_hop_gain(cfg, kp=0.5, kl=0.3)
    assert pid_peak > 1.05 and p_peak == pytest.approx(1.0, abs=0.02) and lp_peak < 0.95


@pytest.mark.slow
def test_the_leader_predecessor_reference_holds_a_column_that_the_tuned_pid_amplifies():
    f = _with(S.string_column(10, "leader_predecessor"), duration_s=20.0)
    _, lp, _ = run_formation("pid_leader_predecessor", EnvConfig(), f)
    _, pid, _ = run_formation("pid_tuned", EnvConfig(), f)
    assert lp["lost_followers"] == [[]] and lp["distance_error_mean_m"] < 0.1
    assert lp["string_stability"]["last_over_first_mean"] < 2.0 < pid["string_stability"]["last_over_first_mean"]


def test_the_shipped_columns_are_the_builders_and_start_apart():
    for name, f in S.shipped_files().items():
        shipped = load_formation_config(REPO_ROOT / "configs" / "formations" / f"{name}.yaml")
        assert shipped.model_dump() == f.model_dump(), f"{name}.yaml differs from string_column(): regenerate it"
    from repro.envs.formation import check_no_overlap, validate_tree

    for n, hall in ((50, 40.0), (100, 75.0)):
        f = S.string_column(n)
        validate_tree(f)
        check_no_overlap(f, 0.46)
        assert (f.hall_half_size_m or 40.0) == hall and f.world_of(EnvConfig()).world.floor_half_size == hall
        xy = np.array([[p.x, p.y] for p in f.initial_poses.values()])
        assert np.all(np.abs(xy) < hall - 3.5)  # inside the hall, clear of the racks and pillars
        # the leader's whole path (the arc included) stays clear of the racks (y = hall - 2) and the pillars
        lead = f.initial_poses["R1"]
        x, y, th = lead.x, lead.y, np.deg2rad(lead.theta_deg)
        for seg in f.leader_path:
            for _ in range(int(round(seg.duration_s / 0.05))):
                x += 0.05 * (seg.vx * np.cos(th) - seg.vy * np.sin(th))
                y += 0.05 * (seg.vx * np.sin(th) + seg.vy * np.cos(th))
                th += 0.05 * seg.wz
                assert max(abs(x), abs(y)) < hall - 4.0, (n, x, y)
        assert any(seg.wz != 0.0 for seg in f.leader_path)  # the arc (issue 40)
    assert all(seg.wz == 0.0 for seg in S.string_column(20).leader_path)  # the tuning column is unchanged


@pytest.mark.slow
def test_an_incompatible_controller_is_refused_in_one_line_and_skipped_in_a_list(tmp_path):
    out = tmp_path / "c"
    cmd = [sys.executable, "-m", "repro.cli", "eval", "formation", "--formation"]
    diamond = str(REPO_ROOT / "configs/formations/diamond_4.yaml")
    r = subprocess.run(
        [*cmd, diamond, "--controller", "pid_leader_predecessor", "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert (
        r.returncode == 2 and "leader_predecessor" in r.stderr.strip().splitlines()[-1] and "Traceback" not in r.stderr
    )
    r = subprocess.run(
        [*cmd, diamond, "--controllers", "pid,pid_leader_predecessor", "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0 and (out / "pid").is_dir() and not (out / "pid_leader_predecessor").exists(), r.stderr[
        -800:
    ]
    # under leader_predecessor both run: the PID on Eq. (9), the reference on the broadcast too
    from repro.experiments.formation import to_yaml

    lp = tmp_path / "lp.yaml"
    lp.write_text(to_yaml(_with(column(3, duration_s=2.0), topology="leader_predecessor"), "# test\n"))
    r = subprocess.run(
        [
            *cmd,
            str(lp),
            "--controllers",
            "pid,pid_leader_predecessor",
            "--episodes",
            "2",
            "--out",
            str(tmp_path / "lp"),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr[-800:]
    for c in ("pid", "pid_leader_predecessor"):
        s = json.loads((tmp_path / "lp" / c / "summary.json").read_text())
        assert (
            s["episodes"] == 2
            and s["seeds"] == [0, 1]
            and len(s["lost_followers"]) == 2
            and s["topology"] == "leader_predecessor"
        )
        assert len(s["string_stability"]["per_episode"]) == 2


# ----------------------------------------------------------------------------- multi-agent API
def test_formation_parallel_env_passes_pettingzoo_parallel_api_test():
    from pettingzoo.test import parallel_api_test

    from repro.envs import FormationParallelEnv

    env = FormationParallelEnv(REPO_ROOT / "configs/formations/v_shape.yaml")
    parallel_api_test(env, num_cycles=60)
    obs, infos = env.reset(seed=0)
    assert list(obs) == ["R2", "R3", "R4", "R5"] and obs["R2"].shape == (3,) and infos["R4"]["leader"] == "R2"
    _, rew, _term, _trunc, _ = env.step({a: np.zeros(3, np.float32) for a in env.agents})
    assert set(rew) == set(obs) and all(isinstance(r, float) for r in rew.values())
    assert env.state().shape == env.state_space.shape


def test_the_vector_env_steps_pairs_with_next_step_autoreset_and_matches_the_pair_episodes():
    import repro  # noqa: F401

    venv = gym.make_vec("repro/LeaderFollower-v0", num_envs=3, vectorization_mode="vector_entry_point")
    obs, _ = venv.reset(seed=5)
    assert obs.shape == (3, 3) and venv.action_space.shape == (3, 3)
    from repro.envs.leader_follower import LeaderFollowerEnv

    single, _ = LeaderFollowerEnv().reset(seed=6)  # pair 1's first episode is drawn from seed 5 + 1
    np.testing.assert_allclose(obs[1], single, atol=1e-6)
    ends, after = 0, None
    for _ in range(60):
        obs, rew, term, trunc, _ = venv.step(np.ones((3, 3), np.float32))  # full speed ahead: pairs leave their bounds
        if after is not None:
            k = after
            assert rew[k] == 0.0 and not term[k] and not trunc[k]  # the reset step
            break
        done = np.flatnonzero(term | trunc)
        if done.size:
            ends, after = ends + done.size, int(done[0])
    assert ends > 0 and after is not None


@pytest.mark.slow
def test_sb3_sac_learns_on_the_vector_env():
    """Issue 18: a learner trains on the vector env (SB3's SAC through the VecEnv adapter): 4000 transitions from
    4 pairs double the deterministic evaluation return of the untrained policy on held-out seeds."""
    import torch
    from stable_baselines3 import SAC

    import repro  # noqa: F401
    from repro.envs.leader_follower import LeaderFollowerEnv
    from repro.learn.collect import evaluate
    from repro.learn.sb3_baselines import SB3Controller, SB3VectorEnv

    torch.set_num_threads(1)
    venv = gym.make_vec("repro/LeaderFollower-v0", num_envs=4, vectorization_mode="vector_entry_point")
    model = SAC("MlpPolicy", SB3VectorEnv(venv, seed=0), seed=0, learning_starts=500, batch_size=64, verbose=0)
    held_out = [100, 101, 102]
    before = evaluate(SB3Controller(model, "sb3"), LeaderFollowerEnv(), held_out)["eval_return"]
    model.learn(4000)
    after = evaluate(SB3Controller(model, "sb3"), LeaderFollowerEnv(), held_out)["eval_return"]
    assert after > 1.5 * before, (before, after)


def test_a_formation_folder_draws_every_controller_evaluated_into_it(tmp_path):
    from repro import registry
    from repro.experiments.formation import folder_summaries

    roster = registry.string_controllers()
    old, kept, new = roster[-1], roster[-2], roster[0]
    for c, v in ((old, 1.0), (kept, 2.0)):
        (tmp_path / c).mkdir()
        (tmp_path / c / "summary.json").write_text(json.dumps({"v": v}))
    (tmp_path / "not_a_controller").mkdir()
    got = folder_summaries(tmp_path, {new: {"v": 3.0}, old: {"v": 4.0}})
    assert list(got) == [new, kept, old]  # the string roster's order, whatever ran first
    assert got[old] == {"v": 4.0} and got[kept] == {"v": 2.0}  # a fresh summary replaces the folder's
