"""Probe behind docs/diagnosis.md's "Does the string base gain from the adaptive identification?" (issue 40 item 1,
0.23.0). pid_observer_string is the observer-PID built for the nominal 0.1 s delay, re-tuned for long columns (kp 0.5,
no integral, feedforward 0.8). Its adaptive twin here: the same gains and feedforward on pid_observer_adaptive's bank
(the delay and sigma hypotheses, forgetting, evidence and start-up hold of configs/pid/observer_adaptive.yaml), without
the blend toward the raw PID (an integral, which a string must not have); with the bank's gain schedule on the noise
hypothesis (kp x 0.35 under the noisiest sigma), and without it (the string gains were tuned without one). Run from
the repository:

    .venv/bin/python docs/probes/string_adaptive_probe.py pair     # one pair, 1.0 m/s, delays 0-0.5 s, tuning seeds
    .venv/bin/python docs/probes/string_adaptive_probe.py column   # column-20, the string tuning's seeds 1000-1001

Tuning seeds only (1000-), both built from the nominal figures. Not part of the package, not a test."""

import sys

import numpy as np

from repro.config import EnvConfig, load_adaptive_observer_config, load_observer_config
from repro.control.base import SafeController
from repro.control.factory import make_adaptive_observer, make_observer
from repro.envs import task as T
from repro.experiments.formation import run_formation
from repro.experiments.random_motion import random_motion_env
from repro.experiments.strings import TUNING_SEEDS as COLUMN_SEEDS
from repro.experiments.strings import lost_total, string_column
from repro.rollout import rollout
from repro.sim.condition import with_condition

nominal = EnvConfig()
string = load_observer_config("configs/pid/observer_string.yaml")
adaptive = load_adaptive_observer_config("configs/pid/observer_adaptive.yaml")


def twin(noise_gain_scale: float):
    bank = adaptive.bank.model_copy(update={"blend": None, "noise_gain_scale": noise_gain_scale})
    return adaptive.model_copy(
        update={"x": string.x, "y": string.y, "z": string.z, "observer": string.observer, "bank": bank}
    )


STOP = T.normalize_action([0.0, 0.0, 0.0], nominal.robot)
BASES = {
    "pid_observer_string": lambda: make_observer(nominal, string),
    "on the bank, its gain schedule 0.35": lambda: make_adaptive_observer(nominal, twin(0.35)),
    "on the bank, no gain schedule": lambda: make_adaptive_observer(nominal, twin(1.0)),
}

if sys.argv[1] == "pair":
    seeds = range(1000, 1010)
    for delay in (0.0, 0.1, 0.3, 0.5):
        env = random_motion_env(with_condition(nominal, delay_s=delay), 1.0)
        tk = nominal.task
        for label, make in BASES.items():
            ctrl = SafeController(make(), STOP)
            err, lost = [], 0
            for s in seeds:
                tr = rollout(env, ctrl, s)
                err.append(tr.distance_error["follower"].mean())
                rel = tr.relative["follower"][:, :2] - tr.desired["follower"][:2]
                lost += int(np.any(np.abs(rel) > [tk.bound_x, tk.bound_y]))
            print(f"delay {delay:.1f} s, {label:36s}: {np.mean(err):.4f} m, lost {lost}/{len(seeds)}", flush=True)
elif sys.argv[1] == "column":
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    column = string_column(n)
    for label, make in BASES.items():
        s = run_formation(
            "pid_observer_string",
            nominal,
            column,
            COLUMN_SEEDS[0],
            source="probe",
            episodes=len(COLUMN_SEEDS),
            make=lambda _topology, make=make: SafeController(make(), STOP),
        )[1]
        ss = s["string_stability"]
        print(
            f"column-{n}, {label:36s}: mean {s['distance_error_mean_m']:.4f} m, last/first "
            f"{ss['last_over_first_mean']:.3f}, lost {lost_total(s)}",
            flush=True,
        )
