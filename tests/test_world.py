"""The SAPIEN world against the closed-form kinematic model."""

import json
import subprocess
import sys

import numpy as np
import pytest

from repro.config import EnvConfig, RobotConfig
from repro.sim import kinematics as K
from repro.sim.world import World


def ideal_world(n=1):
    # near-instant drives: the SAPIEN base should then follow Eq. (1) exactly
    rc = RobotConfig(max_linear_accel=100.0, max_angular_accel=200.0, drive_time_constant=0.002)
    return World(EnvConfig(robot=rc), [f"r{i}" for i in range(n)])


@pytest.mark.parametrize("twist", [(1.0, 0.0, 0.0), (0.0, -0.8, 0.0), (0.6, 0.4, 0.5), (1.2, -0.3, -0.8)])
def test_sapien_tracks_kinematic_model(twist):
    """5 s of constant twist: SAPIEN vs exact arc integration of Eq. (1).

    Tolerance 1 cm / 0.01 rad over ~6 m of travel: the world-frame velocity target is updated
    once per 20 ms physics substep (with the mid-substep heading), so an arc becomes a polygon.
    """
    w = ideal_world()
    start = np.array([1.0, -2.0, 0.4])
    w.reset(start[None])
    w.set_command(0, twist)
    ref = start.copy()
    for _ in range(50):
        w.step()
        ref = K.integrate_pose(ref, twist, w.world_cfg.control_dt)
    p = w.poses()[0]
    assert np.hypot(*(p[:2] - ref[:2])) < 0.01
    assert abs(K.wrap_scalar(p[2] - ref[2])) < 0.01
    assert np.allclose(w.body_twists()[0], twist, atol=0.02)


def test_default_drives_have_finite_acceleration():
    w = World(EnvConfig(), ["r"])
    w.reset(np.zeros((1, 3)))
    w.set_command(0, (1.5, 0.0, 0.0))
    w.step()  # 0.1 s at <= 3 m/s^2 can reach at most 0.3 m/s
    v = w.body_twists()[0, 0]
    assert 0.2 < v <= 0.31
    for _ in range(20):
        w.step()
    assert w.body_twists()[0, 0] == pytest.approx(1.5, abs=0.01)


def test_wheels_turn_at_commanded_speed_and_saturate():
    w = World(EnvConfig(), ["r"])
    w.reset(np.zeros((1, 3)))
    sat = w.set_command(0, (2.0, 2.0, 1.5))  # beyond the wheel limit
    rc = w.robot_cfg
    wheels = K.mecanum_inverse(sat, rc.half_length, rc.half_width, rc.wheel_radius)
    assert np.max(np.abs(wheels)) == pytest.approx(rc.max_wheel_speed)
    for _ in range(15):
        w.step()
    assert np.allclose(w.robots[0].articulation.get_qvel()[3:7], wheels, rtol=0.02, atol=0.2)
    assert np.allclose(w.wheel_twist(0), sat, atol=0.02)


def test_nan_command_stops_the_robot():
    w = World(EnvConfig(), ["r"])
    w.reset(np.zeros((1, 3)))
    assert np.all(w.set_command(0, (np.nan, 1.0, np.inf)) == np.array([0.0, 1.0, 0.0]))


def _trajectory(seed_twists):
    w = World(EnvConfig(), ["a", "b"])
    out = []
    for _episode in range(2):  # reset in place between episodes
        w.reset(np.array([[0.0, 0.0, 0.1], [-2.0, 0.5, 0.0]]))
        for _k, tw in enumerate(seed_twists):
            w.set_command(0, tw)
            w.set_command(1, tw[::-1])
            w.step()
        out.append(w.poses().tolist())
    return out


def test_deterministic_in_process_and_across_processes():
    tw = np.random.default_rng(3).uniform(-1, 1, (40, 3)).tolist()
    a = _trajectory(tw)
    assert a[0] == a[1]  # same episode twice after reset: bit-identical
    code = f"import json; from tests.test_world import _trajectory; print(json.dumps(_trajectory({tw!r})))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout) == a


def test_the_solver_iteration_count_is_part_of_the_physics():
    """Why the vector env keeps SAPIEN's articulation solver iterations (RESULTS, the multi-agent API): fewer
    would be cheaper but move the robots under the same commands, so every committed result would change."""
    cmds = np.random.default_rng(0).uniform([-1.0, -0.5, -1.0], [1.5, 0.5, 1.0], (60, 2, 3))

    def run(iterations: int | None) -> np.ndarray:
        w = World(EnvConfig(), ["a", "b"])
        if iterations is not None:
            for r in w.robots:
                r.articulation.set_solver_position_iterations(iterations)
        w.reset(np.array([[0.0, 0.0, 0.0], [-2.0, 0.0, 0.0]]))
        for c in cmds:
            for i in range(2):
                w.set_command(i, c[i])
            w.step()
        return w.poses()

    assert World(EnvConfig(), ["a"]).robots[0].articulation.get_solver_position_iterations() == 10  # SAPIEN's default
    default = run(None)
    np.testing.assert_array_equal(run(10), default)
    assert np.abs(run(1)[:, :2] - default[:, :2]).max() > 0.005  # metres, after 6 s
