"""The jitter point beyond the sweep's 10 episodes (issue 39, 0.25.0): the shipped rsac_residual's weight seeds and
their base at 0.1 s of jitter (the sweep's `jitter_s` 0.1 condition, 1.0 m/s) on the 40 fresh motions of the 0.18.0
shipping rule (seeds 2000-2039), paired per episode. Writes results/diagnostics/residual_fresh_jitter.json. Run from the
repository (about 4 min):

    .venv/bin/python docs/probes/jitter_fresh.py

Not part of the package, not a test."""

import json
from pathlib import Path

import numpy as np
import torch

from repro.config import EnvConfig
from repro.control.factory import make_controller
from repro.experiments.random_motion import random_motion_env
from repro.rollout import rollout
from repro.sim.condition import with_link

torch.set_num_threads(1)
nominal = EnvConfig()
env = random_motion_env(with_link(nominal, jitter_s=0.1), 1.0)
SEEDS = range(2000, 2040)


def run(ctrl) -> np.ndarray:
    return np.array([rollout(env, ctrl, s).distance_error["follower"].mean() for s in SEEDS])


base = run(make_controller("pid_observer_adaptive", nominal))
rows = {"base": {"distance_m": float(base.mean())}}
for k in (0, 1, 2):
    r = run(make_controller("rsac_residual", nominal, checkpoint=Path(f"checkpoints/rsac_residual/seed{k}")))
    d = r - base
    half = 1.96 * d.std(ddof=1) / np.sqrt(len(d))
    rows[f"seed{k}"] = {
        "distance_m": float(r.mean()),
        "ratio_to_base": float(r.mean() / base.mean()),
        "paired_diff_m": float(d.mean()),
        "paired_95_half_width_m": float(half),
    }
    print(f"seed{k}: {r.mean():.4f} m, {r.mean() / base.mean():.3f} x base, paired {d.mean():+.5f} +- {half:.5f} m", flush=True)
doc = {"what": "jitter_s 0.1 at 1.0 m/s, 40 fresh motions (seeds 2000-2039), mean distance [m]", "rows": rows}
Path("results/diagnostics/residual_fresh_jitter.json").write_text(json.dumps(doc, indent=1))
