import numpy as np
import pytest

from repro.sim import kinematics as K

LX, LY, R = 0.20, 0.23, 0.076


def test_wrap_angle_range():
    a = np.linspace(-20, 20, 4001)
    w = K.wrap_angle(a)
    assert np.all(w > -np.pi) and np.all(w <= np.pi)
    assert np.allclose(np.sin(w), np.sin(a)) and np.allclose(np.cos(w), np.cos(a))
    assert K.wrap_scalar(-np.pi) == pytest.approx(np.pi) and K.wrap_angle(-np.pi) == pytest.approx(np.pi)
    assert K.wrap_scalar(3 * np.pi) == pytest.approx(np.pi)


def test_mecanum_round_trip():
    rng = np.random.default_rng(0)
    for twist in rng.uniform(-2, 2, (100, 3)):
        wheels = K.mecanum_inverse(twist, LX, LY, R)
        assert np.allclose(K.mecanum_forward(wheels, LX, LY, R), twist)


def test_mecanum_closed_form_cases():
    # pure forward: all wheels at v / r; pure lateral left: FL and RR backwards
    assert np.allclose(K.mecanum_inverse([1.0, 0, 0], LX, LY, R), np.full(4, 1 / R))
    assert np.allclose(K.mecanum_inverse([0, 1.0, 0], LX, LY, R), np.array([-1, 1, 1, -1]) / R)
    assert np.allclose(K.mecanum_inverse([0, 0, 1.0], LX, LY, R), np.array([-1, 1, -1, 1]) * (LX + LY) / R)


def test_saturation_scales_whole_twist():
    twist = np.array([2.0, 2.0, 1.5])
    sat, wheels = K.saturate_twist(twist, LX, LY, R, 40.0)
    assert np.max(np.abs(wheels)) == pytest.approx(40.0)
    assert np.allclose(np.cross(sat, twist), 0, atol=1e-12)  # same direction
    assert np.all(np.abs(sat) < np.abs(twist))
    small = np.array([0.3, -0.2, 0.1])
    assert np.allclose(K.saturate_twist(small, LX, LY, R, 40.0)[0], small)


def test_relative_pose_hand_case():
    # follower at origin facing +y; leader at (0, 2): leader is 2 m straight ahead
    rel = K.relative_pose([0.0, 2.0, np.pi / 2 + 0.1], [0.0, 0.0, np.pi / 2])
    assert np.allclose(rel, [2.0, 0.0, 0.1])
    # follower facing +x, leader to its left
    assert np.allclose(K.relative_pose([1.0, 3.0, 0.0], [1.0, 1.0, 0.0]), [0.0, 2.0, 0.0])


def test_relative_pose_rate_matches_finite_difference():
    rng = np.random.default_rng(1)
    dt = 1e-6
    for _ in range(50):
        pl, pf = rng.uniform(-3, 3, 3), rng.uniform(-3, 3, 3)
        tl, tf = rng.uniform(-1.5, 1.5, 3), rng.uniform(-1.5, 1.5, 3)
        rel0 = K.relative_pose(pl, pf)
        rel1 = K.relative_pose(K.integrate_pose(pl, tl, dt), K.integrate_pose(pf, tf, dt))
        fd = (rel1 - rel0) / dt
        fd[2] = K.wrap_scalar(rel1[2] - rel0[2]) / dt
        assert np.allclose(K.relative_pose_rate(rel0, tl, tf), fd, atol=1e-4)


def test_integrate_pose_matches_fine_euler():
    pose, twist = np.array([1.0, -2.0, 0.3]), np.array([0.8, -0.4, 0.9])
    p = pose.copy()
    n = 100000
    for _ in range(n):
        p = p + K.body_to_world_velocity(p, twist) * (2.0 / n)
    assert np.allclose(K.integrate_pose(pose, twist, 2.0), p, atol=1e-4)


def test_slot_pose_inverts_relative_pose():
    rng = np.random.default_rng(2)
    for _ in range(20):
        leader = rng.uniform(-5, 5, 3)
        desired = np.array([2 * np.cos(0.4), 2 * np.sin(0.4), 0.2])
        assert np.allclose(K.relative_pose(leader, K.slot_pose(leader, desired)), desired)
