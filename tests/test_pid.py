import numpy as np

from repro.config import EnvConfig
from repro.control.factory import pid_gains
from repro.control.pid import PIDController
from repro.envs import task as T
from repro.sim import kinematics as K

CFG = EnvConfig()


def test_step_response_on_kinematic_model_settles():
    """Static leader, follower 1 m off its slot: closed-form kinematics under the paper's gains."""
    pid = PIDController(CFG.robot, CFG.task, 0.1, pid_gains("pid"))
    desired = np.array([2.0, 0.0, 0.0])
    leader = np.array([0.0, 0.0, 0.0])
    follower = np.array([-3.0, 0.5, 0.3])
    for _ in range(600):  # 60 s: the integral decays with time constant kp / ki = 10 s
        rel = K.relative_pose(leader, follower)
        action = pid.act(T.normalized_state(rel, desired, CFG.task))
        follower = K.integrate_pose(follower, T.denormalize_action(action, CFG.robot), 0.1)
    rel = K.relative_pose(leader, follower)
    assert T.distance_error(rel, desired) < 0.01 and T.angle_error(rel, desired) < 0.01


def test_output_limits_and_antiwindup():
    pid = PIDController(CFG.robot, CFG.task, 0.1, pid_gains("pid"))
    big = np.array([10.0, -10.0, 3.0])
    for _ in range(100):
        v = pid.velocity(big)
    lo, hi = T.action_limits(CFG.robot)
    assert np.all(v <= hi + 1e-12) and np.all(v >= lo - 1e-12)
    assert np.allclose(pid.integral, 0.0)  # saturated throughout: integrator frozen
    # when the error flips, the output leaves saturation at once (no wound-up integral)
    v = pid.velocity(np.array([-0.1, 0.1, -0.1]))
    assert v[0] < 0 and v[1] > 0 and v[2] < 0


def test_paper_gains_small_error_is_linear():
    pid = PIDController(CFG.robot, CFG.task, 0.1, pid_gains("pid"))
    v = pid.velocity(np.array([0.1, 0.0, 0.0]))
    assert np.isclose(v[0], 0.7 * 0.1 + 0.07 * 0.1 * 0.1)
