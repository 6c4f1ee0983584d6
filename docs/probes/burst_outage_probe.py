"""Probe behind docs/diagnosis.md's "Bursts: the straight line through an outage" (issue 39, 0.21.0): episode 8 (seed
8) at 30 % loss in bursts of factor 3, 1.0 m/s, for the adaptive base on 0.20.0's straight line (its config read from
git, commit ca1708d4) and on the repository's coordinated turn, and for pid_tuned. Prints the longest outage and each
controller's error at its start and end, and the episode's largest error. Run from the repository:

    .venv/bin/python docs/probes/burst_outage_probe.py

Not part of the package, not a test."""

import subprocess
import tempfile

import numpy as np

from repro import registry
from repro.config import EnvConfig, load_adaptive_observer_config
from repro.control.factory import make_adaptive_observer, make_controller
from repro.control.base import SafeController
from repro.envs import task as T
from repro.experiments.random_motion import condition_configs, random_motion_env
from repro.rollout import rollout

SEED = 8
run, built = condition_configs(EnvConfig(), loss=0.3, link={"burst_len": 3.0})
env = random_motion_env(run, 1.0)
old_yaml = subprocess.run(
    ["git", "show", "ca1708d4:configs/pid/observer_adaptive.yaml"], capture_output=True, text=True, check=True
).stdout
with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as fh:
    fh.write(old_yaml)
controllers = {
    "straight line (0.20.0)": SafeController(
        make_adaptive_observer(built, load_adaptive_observer_config(fh.name)), T.normalize_action([0, 0, 0], built.robot), None
    ),
    "coordinated turn (0.21.0)": make_controller(registry.ADAPTIVE_CLASSICAL, built, None, true_cfg=run),
    "pid_tuned": make_controller("pid_tuned", built, None, true_cfg=run),
}
for name, ctrl in controllers.items():
    tr = rollout(env, ctrl, SEED)
    age, d, t = tr.link["follower"]["packet_age_s"], tr.distance_error["follower"], tr.times
    end = int(np.argmax(age))  # the step the longest outage peaks (the last before a packet arrives)
    start = int(np.searchsorted(t, t[end] - age[end] + 0.1 + 1e-9))
    print(
        f"{name}: outage {age[end]:.1f} s to t = {t[end]:.1f} s; error {d[start]:.2f} m at its start, {d[end]:.2f} m at "
        f"its end; episode max {d.max():.2f} m, mean {d.mean():.3f} m"
    )
