"""The public structure: one simulation core (pairs, formations, K pairs), pluggable leader paths,
one registry, `import repro` registers the env."""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from repro import registry
from repro.config import EnvConfig, LeaderSegment, TaskConfig
from repro.envs.formation import VecLeaderFollowerEnv
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.io import ConfigError
from repro.rollout import rollout
from repro.sim.leader import CallableMotion, load_waypoints_csv, scripted_leader_motion, waypoint_path

SHORT = EnvConfig(task=TaskConfig(episode_s=3.0, terminate_on_bounds=False))
ROOT = Path(__file__).resolve().parent.parent


def test_import_repro_registers_the_env():
    code = "import gymnasium as gym, repro; e = gym.make('repro/LeaderFollower-v0'); print(e.observation_space.shape)"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-500:]
    assert "(3,)" in r.stdout


# ----------------------------------------------------------------------------- leader motion kinds
class Hold:
    name = "hold"

    def reset(self):
        pass

    def act(self, obs):
        return np.zeros(3, np.float32)  # Eq. (10): 0 is the middle of the range = zero twist here


def test_segment_list_drives_the_leader_as_commanded():
    env = LeaderFollowerEnv(SHORT, leader_motion=scripted_leader_motion([LeaderSegment(duration_s=5, vx=0.5)]))
    tr = rollout(env, Hold(), 0, options={"leader_start": (1.0, 2.0, 0.0)})
    assert tr.poses[0, 0] == pytest.approx([1.0, 2.0, 0.0], abs=1e-5)
    # 3 s at 0.5 m/s along x, minus the drive lag (first-order, 0.05 s; accel limit 3 m/s^2)
    assert tr.poses[-1, 0, 0] == pytest.approx(1.0 + 1.5 - 0.5 * 0.05 - 0.5**2 / (2 * 3.0), abs=0.03)
    assert abs(tr.poses[-1, 0, 1] - 2.0) < 1e-3


def test_callable_leader_motion_from_python():
    env = LeaderFollowerEnv(SHORT)
    tr = rollout(env, Hold(), 0, options={"leader_motion": lambda t: (0.0, 0.0, 0.4), "leader_start": (0, 0, 0)})
    assert tr.poses[-1, 0, 2] == pytest.approx(0.4 * 3.0, abs=0.05)  # turned in place
    assert np.hypot(*tr.poses[-1, 0, :2]) < 1e-3
    assert isinstance(env.motion, CallableMotion)


def test_waypoint_path_is_tracked_on_a_circle(tmp_path):
    t = np.linspace(0, 10, 101)
    a = 2 * np.pi * t / 20.0
    csv = tmp_path / "arc.csv"
    csv.write_text(
        "t,x,y\n"
        + "".join(f"{ti:.2f},{3 * math.sin(ai):.5f},{3 - 3 * math.cos(ai):.5f}\n" for ti, ai in zip(t, a, strict=True))
    )
    path = load_waypoints_csv(csv)
    env = LeaderFollowerEnv(EnvConfig(task=TaskConfig(episode_s=10.0, terminate_on_bounds=False)), leader_motion=path)
    tr = rollout(env, Hold(), 0)
    r = np.hypot(tr.poses[:, 0, 0], tr.poses[:, 0, 1] - 3.0)
    assert np.max(np.abs(r - 3.0)) < 0.05  # on the circle
    assert np.hypot(tr.poses[-1, 0, 0] - 0.0, tr.poses[-1, 0, 1] - 6.0) < 0.1  # half way round at t = 10 s


@pytest.mark.parametrize(
    "text, msg",
    [
        ("a,b\n1,2\n", "header"),
        ("t,x,y\n0,0,0\n0,1,1\n", "increase"),
        ("t,x,y\n0,0,0\n1,x,1\n", "number"),
        ("t,x,y\n0,0,0\n", "at least 2"),
    ],
)
def test_bad_waypoint_files_are_one_line_errors(tmp_path, text, msg):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(ConfigError, match=msg):
        load_waypoints_csv(p)


def test_waypoint_yaw_defaults_to_direction_of_travel():
    p = waypoint_path([0, 1, 2], [0, 0, 0], [0, 1, 2])
    assert p.start_pose[2] == pytest.approx(np.pi / 2)


# ----------------------------------------------------------------------------- the core with K pairs
def test_k_pairs_in_one_scene_equal_k_separate_envs():
    """Pair k of the vectorised env runs exactly the episode LeaderFollowerEnv runs for the same seed."""
    cfg = EnvConfig(task=TaskConfig(episode_s=2.0))
    k, seeds = 3, [11, 12, 13]
    vec = VecLeaderFollowerEnv(cfg, k)
    obs = vec.reset_pairs(list(range(k)), seeds)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (20, k, 3))
    vec_obs = [obs]
    for a in actions:
        o, _r, _term, trunc, _info = vec.step(a)
        vec_obs.append(o)
    assert trunc.all()
    for j, s in enumerate(seeds):
        env = LeaderFollowerEnv(cfg)
        o, _ = env.reset(seed=s)
        single = [o]
        for a in actions:
            o, *_ = env.step(a[j])
            single.append(o)
        np.testing.assert_allclose(np.array(vec_obs)[:, j], np.array(single), atol=1e-5)


def test_k_pairs_reset_one_pair_leaves_the_others():
    vec = VecLeaderFollowerEnv(SHORT, 2)
    vec.reset_pairs([0, 1], [1, 2])
    for _ in range(5):
        vec.step(np.zeros((2, 3)))
    before = vec.core.world.poses()[2:]
    vec.reset_pairs([0], [7])
    assert np.allclose(vec.core.world.poses()[2:], before, atol=1e-6)
    assert vec.steps.tolist() == [0, 5]


# ----------------------------------------------------------------------------- registry
def test_registry_is_complete():
    for name, spec in registry.REGISTRY.items():
        assert spec.label and spec.color.startswith("#")
        if spec.train_config:
            assert (ROOT / spec.train_config).is_file(), spec.train_config
            assert spec.algo in ("rsac", "sac", "td3", "ddpg", "sb3_sac")
        if spec.kind == "pid":
            assert (ROOT / spec.pid_config).is_file()
        if spec.kind == "policy" and (spec.in_sweep or spec.in_v_shape):
            assert (spec.checkpoint() / "policy.json").is_file(), f"{name}: no shipped weights"
    assert set(registry.sweep_controllers()) <= set(registry.evaluable())


def test_every_evaluable_controller_builds():
    from repro.control.factory import make_controller

    for name in registry.evaluable():
        topology = registry.get(name).topology  # a string reference reads the leader_predecessor observation
        c = make_controller(name, SHORT, topology=topology)
        assert c.name == name
        assert np.all(np.abs(c.act(np.zeros(9 if topology == "leader_predecessor" else 3, np.float32))) <= 1)


def test_controller_names_live_in_the_registry_only():
    """The previous-action variant's name is spelled in at most 2 package files (registry + config)."""
    hits = [p for p in (ROOT / "repro").rglob("*.py") if "rsac_prev_action" in p.read_text()]
    assert len(hits) <= 2, hits
