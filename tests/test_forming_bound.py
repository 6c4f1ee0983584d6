"""The physical lower bound on forming time (issue 40): closed forms, monotonicity, and no controller beats it."""

import numpy as np
import pytest

from repro.config import EnvConfig, load_formation_config
from repro.experiments.forming_bound import forming_bound, reach, top_speed
from repro.experiments.v_shape import run_v_shape

V = "configs/formations/v_shape.yaml"


def test_reach_is_bang_bang_from_rest():
    # 3 m/s^2 to 2 m/s: 0.5 a t^2 up to t = 2/3 s, then 2 m/s
    assert reach(0.5, 3.0, 2.0) == pytest.approx(0.375)
    assert reach(1.0, 3.0, 2.0) == pytest.approx(0.5 * 2.0 * (2 / 3) + 2.0 * (1 - 2 / 3))
    assert np.all(np.diff(reach(np.linspace(0, 3, 50), 3.0, 2.0)) > 0)


def test_top_speed_is_the_wheel_limit_along_the_best_direction():
    rc = EnvConfig().robot
    wheel = rc.wheel_radius * rc.max_wheel_speed  # 3.04 m/s: |vx| + |vy| <= r w_max, each within +-2 m/s
    assert top_speed(EnvConfig()) == pytest.approx(np.hypot(2.0, wheel - 2.0))


def test_a_follower_in_its_slot_is_formed_at_once_and_a_farther_start_takes_longer():
    f = load_formation_config(V)
    slots = {"R2": (-1.7321, 1.0), "R3": (-1.7321, -1.0), "R4": (-3.4641, 2.0), "R5": (-3.4641, -2.0)}
    placed = f.model_copy(
        update={
            "initial_poses": {
                **f.initial_poses,
                **{
                    r: f.initial_poses[r].model_copy(update={"x": x, "y": y, "theta_deg": 0.0})
                    for r, (x, y) in slots.items()
                },
            }
        }
    )
    assert forming_bound(placed, EnvConfig())["bound_s"] == pytest.approx(0.0, abs=0.011)
    b = forming_bound(f, EnvConfig())
    assert 0.3 < b["bound_s"] < 2.0  # Fig. 7's poor start: well inside the paper's ~2 s
    per = b["per_follower"]
    assert per["R4"]["chained_s"] >= per["R2"]["chained_s"] + EnvConfig().sensing.delay_s - 1e-9
    assert b["bound_control_periods_s"] >= b["bound_s"]


@pytest.mark.parametrize("controller", ["pid_tuned", "pid_observer"])
def test_no_controller_forms_the_v_faster_than_the_bound(controller):
    f = load_formation_config(V)
    _, summary, _ = run_v_shape(controller, EnvConfig(), f.model_copy(update={"duration_s": 6.0}))
    assert summary["time_to_form_s"] is not None
    assert summary["time_to_form_s"] >= forming_bound(f, EnvConfig())["bound_s"]
