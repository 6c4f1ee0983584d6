"""ONNX export: the deployable actor gives the torch actor's actions, without torch."""

import subprocess
import sys

import numpy as np
import pytest

from repro import registry
from repro.config import EnvConfig
from repro.control.factory import make_controller
from repro.control.onnx_policy import OnnxPolicyController
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.io import CheckpointError
from repro.learn.export import export_policy
from repro.learn.policy import load_policy


@pytest.mark.parametrize("name", ["rsac", "rsac_prev_action", "sac"])
def test_onnx_actor_matches_torch_over_a_whole_episode(tmp_path, name):
    """Closed loop on the torch actor; the ONNX actor gets the same inputs: |a_onnx - a_torch| <= 1e-5 at every step.

    For ``rsac_prev_action`` the inputs include the previous action, so the ONNX actor is fed
    torch's: left to feed back its own, float32 rounding differences (~1e-7 per step) grow to
    ~3e-4 after ~80 steps -- that actor amplifies its own input noise through its previous action
    (measured), a property of the policy, not of the export."""
    path = tmp_path / f"{name}.onnx"
    meta = export_policy(registry.get(name).checkpoint(), path)
    assert meta["max_abs_diff"] <= 1e-5 and meta["recurrent"] == (name != "sac")
    torch_ctrl, onnx_ctrl = load_policy(registry.get(name).checkpoint()), OnnxPolicyController(path)
    env = LeaderFollowerEnv(EnvConfig(), max_speed=1.0)
    obs, _ = env.reset(seed=3)
    torch_ctrl.reset()
    onnx_ctrl.reset()
    worst, steps = 0.0, 0
    while True:
        a = torch_ctrl.act(obs)
        worst = max(worst, float(np.max(np.abs(onnx_ctrl.act(obs) - a))))
        onnx_ctrl.set_previous_action(a)
        obs, _, term, trunc, _ = env.step(a)
        steps += 1
        if term or trunc:
            break
    assert steps >= 20 and worst <= 1e-5, (steps, worst)


def test_onnx_evaluation_never_imports_torch(tmp_path):
    path = tmp_path / "rsac.onnx"
    export_policy(registry.get("rsac").checkpoint(), path)
    code = (
        "import sys\nfrom repro.config import EnvConfig\nfrom repro.experiments.random_motion import "
        "run_random_motion\n"
        f"tr, s, t = run_random_motion('onnx:{path}', 1.0, 1, 0, EnvConfig())\n"
        "assert 'torch' not in sys.modules, 'torch was imported'\nassert not t['torch_loaded']\n"
        "print(s['distance_error_mean_m'])"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]


def test_a_file_that_is_not_an_exported_policy_is_refused(tmp_path):
    bad = tmp_path / "x.onnx"
    bad.write_bytes(b"not onnx")
    with pytest.raises(CheckpointError, match="not a repro ONNX policy"):
        make_controller(f"onnx:{bad}", EnvConfig())
    with pytest.raises(CheckpointError, match="not found"):
        make_controller(f"onnx:{tmp_path / 'missing.onnx'}", EnvConfig())
