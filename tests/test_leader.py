import numpy as np
import pytest

from repro.config import LeaderConfig, LeaderSegment
from repro.sim.leader import draw_leader_motion, scripted_leader_motion

CFG = LeaderConfig()


@pytest.mark.parametrize("mode", ["straight", "lateral", "diagonal", "rotational"])
def test_primitive_modes_move_as_named(mode):
    rng = np.random.default_rng(0)
    for _ in range(50):
        m = draw_leader_motion(rng, CFG, 20.0, mode=mode)
        vx, vy, wz = m.twist(3.0)
        speed = np.hypot(vx, vy) if mode != "rotational" else abs(wz) / CFG.yaw_rate_per_speed
        assert CFG.speed_min - 1e-9 <= speed <= CFG.speed_max + 1e-9
        if mode == "straight":
            assert vx > 0 and vy == 0 and wz == 0
        elif mode == "lateral":
            assert vx == 0 and vy != 0 and wz == 0
        elif mode == "diagonal":
            ang = np.rad2deg(np.arctan2(abs(vy), vx))
            assert 30 - 1e-9 <= ang <= 60 + 1e-9 and wz == 0
        else:
            assert vx == 0 and vy == 0 and wz != 0


def test_mixed_switches_every_segment():
    m = draw_leader_motion(np.random.default_rng(1), CFG, 20.0, mode="mixed")
    assert len(m.starts) == 4 and np.allclose(np.diff(m.starts), CFG.mixed_segment_s)
    assert all(mm in ("straight", "lateral", "diagonal", "rotational") for mm in m.modes)
    assert np.array_equal(m.twist(4.9), m.twists[0]) and np.array_equal(m.twist(5.0), m.twists[1])


def test_two_stage_draw_covers_all_modes_and_is_seeded():
    rng = np.random.default_rng(2)
    modes = {draw_leader_motion(rng, CFG, 20.0).mode for _ in range(200)}
    assert modes == {"straight", "lateral", "diagonal", "rotational", "mixed"}
    a = draw_leader_motion(np.random.default_rng(7), CFG, 20.0)
    b = draw_leader_motion(np.random.default_rng(7), CFG, 20.0)
    assert a.mode == b.mode and np.array_equal(a.twists, b.twists)


def test_max_speed_override():
    rng = np.random.default_rng(3)
    for _ in range(100):
        m = draw_leader_motion(rng, CFG, 20.0, max_speed=0.8, mode="straight")
        assert 0.4 - 1e-9 <= m.twist(0)[0] <= 0.8 + 1e-9


def test_scripted_path():
    m = scripted_leader_motion([LeaderSegment(duration_s=8, vx=0.5), LeaderSegment(duration_s=7, vx=0.5, wz=0.1)])
    assert np.allclose(m.twist(7.9), [0.5, 0, 0]) and np.allclose(m.twist(8.1), [0.5, 0, 0.1])
