"""A deployed policy: the float32 actor's actions, and the same rollout on every CPU's kernels."""

import os
import subprocess
import sys

import numpy as np
import pytest
import torch

from repro import registry
from repro.config import EnvConfig
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.learn.policy import INFERENCE_DTYPE, load_policy

# one closed-loop episode of a shipped policy; prints the SHA-1 of every action it took
ROLLOUT = """
import hashlib, sys, numpy as np, torch
torch.set_num_threads(1)
from repro import registry
from repro.config import EnvConfig
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.learn.policy import load_policy
ctrl = load_policy(registry.get(sys.argv[1]).checkpoint())
env = LeaderFollowerEnv(EnvConfig(), max_speed=1.0)
obs, _ = env.reset(seed=4)
ctrl.reset()
acts = []
for _ in range(150):
    a = ctrl.act(obs)
    acts.append(a)
    obs, _, term, trunc, _ = env.step(a)
    if term or trunc:
        break
print(len(acts), hashlib.sha1(np.stack(acts).astype(np.float32).tobytes()).hexdigest())
"""


def test_deployed_policies_compute_in_float64_and_act_in_float32():
    ctrl = load_policy(registry.get("rsac_prev_action").checkpoint())
    assert torch.float64 == INFERENCE_DTYPE and all(p.dtype == torch.float64 for p in ctrl.actor.parameters())
    a = ctrl.act(np.zeros(3, np.float32))
    assert a.dtype == np.float32 and a.shape == (3,)


@pytest.mark.parametrize("name", ["rsac", "rsac_prev_action", "sac"])
def test_the_float64_actor_gives_the_float32_actors_actions(name):
    """Same weights, same inputs: the deployed (float64) actor and the float32 one training evaluates agree to
    float32 precision at every step of an episode (the float32 one is fed the deployed one's previous action)."""
    ck = registry.get(name).checkpoint()
    deployed, f32 = load_policy(ck), load_policy(ck, dtype=torch.float32)
    env = LeaderFollowerEnv(EnvConfig(), max_speed=1.0)
    obs, _ = env.reset(seed=2)
    deployed.reset()
    f32.reset()
    worst, steps = 0.0, 0
    while steps < 200:
        a = deployed.act(obs)
        worst = max(worst, float(np.max(np.abs(f32.act(obs) - a))))
        f32._last = a.copy()
        obs, _, term, trunc, _ = env.step(a)
        steps += 1
        if term or trunc:
            break
    assert steps >= 20 and worst <= 1e-5, (steps, worst)


@pytest.mark.slow
def test_a_rollout_is_the_same_whichever_kernels_the_cpu_picks():
    """The committed numbers must come back on any x86 CPU. A CPU's instruction set picks oneDNN's LSTM
    kernels and MKL's matrix-product code path; here each is forced to another path (what another CPU would
    pick) and the shipped bang-bang policy -- the one that amplifies a rounding fastest -- must take exactly the
    same actions (in float32 it does not: its Fig. 8 error moved from 0.1035 to 0.1020 m under SSE4.1)."""
    base = {k: v for k, v in os.environ.items() if k not in ("ONEDNN_MAX_CPU_ISA", "MKL_CBWR", "ATEN_CPU_CAPABILITY")}
    runs = {}
    for label, extra in {
        "default": {},
        "oneDNN SSE4.1": {"ONEDNN_MAX_CPU_ISA": "SSE41"},
        "MKL compatible": {"MKL_CBWR": "COMPATIBLE"},
        "ATen scalar": {"ATEN_CPU_CAPABILITY": "default"},
    }.items():
        out = subprocess.run(
            [sys.executable, "-c", ROLLOUT, "rsac_prev_action"],
            env={**base, **extra},
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert out.returncode == 0, out.stderr[-800:]
        runs[label] = out.stdout.split()
    assert int(runs["default"][0]) >= 20
    assert len({tuple(v) for v in runs.values()}) == 1, runs
