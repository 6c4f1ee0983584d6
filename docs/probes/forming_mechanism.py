"""Probe behind docs/diagnosis.md's "A reward that counts the follower behind" (issue 40, 0.23.0): did
``chains.follower_share`` make the V's first rank turn sooner, as it was meant to? For each run's deployed weights, on
Fig. 7's V (seed 0, as `repro eval v-shape` runs it): when R2 and R3 first come within 0.1 rad of their headings, and
R4's and R5's largest distance error over the first 2 s. Run from the repository, with catalogue ids:

    .venv/bin/python docs/probes/forming_mechanism.py ablations/rsac_residual_forming_vselect_480k rsac_residual_forming

(each id without its /seedK: seeds 0, 1, 2). Not part of the package, not a test."""

import sys
from pathlib import Path

import numpy as np

from repro import registry
from repro.config import CONFIG_DIR, load_env_config, load_formation_config
from repro.experiments.v_shape import run_v_shape
from repro.learn.policy import deployed_weights, weights_path

name = registry.FORMING_RESIDUAL
spec = registry.get(name)
env_cfg = load_env_config(CONFIG_DIR / "env.yaml")
v_shape = load_formation_config(CONFIG_DIR / "formations" / "v_shape.yaml")
for prefix in sys.argv[1:]:
    for k in range(3):
        folder = Path("checkpoints") / prefix / f"seed{k}"
        trace, summary, _ = run_v_shape(
            name, env_cfg, v_shape, 0, weights_path(folder, deployed_weights(folder, spec.weights))
        )
        t = trace.times
        turned = {f: float(t[np.argmax(np.abs(trace.angle_error[f]) < 0.1)]) for f in ("R2", "R3")}
        early = t <= 2.0 + 1e-9
        peak = {f: float(trace.distance_error[f][early].max()) for f in ("R4", "R5")}
        print(
            f"{prefix}/seed{k}: formed {summary['time_to_form_s']:.1f} s; within 0.1 rad of its heading R2 "
            f"{turned['R2']:.1f} s, R3 {turned['R3']:.1f} s; largest error over 0-2 s R4 {peak['R4']:.2f} m, "
            f"R5 {peak['R5']:.2f} m",
            flush=True,
        )
