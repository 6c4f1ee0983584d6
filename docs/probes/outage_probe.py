"""Probe behind docs/diagnosis.md's "A start-up outage at burst_len 3" (0.23.0, issue 39): in the committed sweep's
burst_len 3 point, pid_observer_adaptive loses one leader, in an episode whose link drops every packet for its first
1.1 s. Through the outage the bank's loss ramp hands half the command to the raw PID (the blend), and the raw PID
repeats the last measured error, so it keeps pushing the follower on toward a slot it has already reached. Changes
tried: on a lost packet the raw PID reads the last measured slot seen from where the follower's odometry says it is
now (``HoldSlot``), always or only until a second packet has arrived (``HoldSlotBeforeVelocity``). Run from the
repository:

    .venv/bin/python docs/probes/outage_probe.py score   # stage 4's 15 conditions, tuning seeds (about 4 min)
    .venv/bin/python docs/probes/outage_probe.py lost    # lost leaders under bursts, tuning seeds 1000-1049
    .venv/bin/python docs/probes/outage_probe.py point   # the committed sweep's burst_len 3 point (seeds 0-9):
                                                         # a diagnosis only, no variant is chosen on it

score and lost on the tuning seeds (1000-), the base built from the nominal figures. Not part of the package, not
a test."""

import math
import sys

import numpy as np

from repro.config import EnvConfig, load_adaptive_observer_config
from repro.control.adaptive_observer import RawPIDBlend
from repro.control.base import SafeController
from repro.control.factory import make_adaptive_observer
from repro.envs import task as T
from repro.experiments.random_motion import random_motion_env
from repro.experiments.tune_observer import SPEEDS, TUNING_SEEDS, _score, network_conditions
from repro.rollout import rollout
from repro.sim.condition import with_condition, with_link

nominal = EnvConfig()
shipped = load_adaptive_observer_config("configs/pid/observer_adaptive.yaml")


class HoldSlot(RawPIDBlend):
    """The shipped blend, its raw PID on a lost packet reading the last measured slot (odometry frame, the acted-on
    delay's) seen from the odometry pose now, in place of the last error repeated."""

    def reset(self):
        super().reset()
        self.last_slot = None

    def mix(self, u_observer, error, z, fresh, delay_index):
        if fresh:
            self.last_slot = np.array(z[delay_index], float)
        elif self.last_slot is not None:
            now = self.owner.odo.pose  # where the follower's dead reckoning puts it this period (before this command)
            d = self.last_slot[:2] - now[:2]
            c, s = math.cos(now[2]), math.sin(now[2])
            error = np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1], self.last_slot[2] - now[2]])
        return super().mix(u_observer, error, z, fresh, delay_index)


class HoldSlotBeforeVelocity(HoldSlot):
    """The same, only until two packets have arrived: before that no velocity has been measured, so the repeated
    error carries on no relative motion that was ever seen; afterwards the shipped blend."""

    def reset(self):
        super().reset()
        self.arrivals = 0

    def mix(self, u_observer, error, z, fresh, delay_index):
        self.arrivals += int(bool(fresh))
        if self.arrivals >= 2:
            return RawPIDBlend.mix(self, u_observer, error, z, fresh, delay_index)
        return super().mix(u_observer, error, z, fresh, delay_index)


def shipped_base():
    return make_adaptive_observer(nominal, shipped)


def hold_slot_base():
    c = make_adaptive_observer(nominal, shipped)
    c.blend.__class__ = HoldSlot
    c.blend.owner = c
    c.blend.reset()
    return c


def hold_slot_before_velocity_base():
    c = hold_slot_base()
    c.blend.__class__ = HoldSlotBeforeVelocity
    c.blend.reset()
    return c


VARIANTS = {
    "shipped (last error repeated)": shipped_base,
    "hold_slot": hold_slot_base,
    "hold_slot until 2 packets": hold_slot_before_velocity_base,
}

if sys.argv[1] == "score":
    conds = network_conditions(nominal)
    for label, make in VARIANTS.items():
        parts = [_score(nominal, make, [x], TUNING_SEEDS, SPEEDS) for x in conds]
        print(
            f"{label:30s}: score {np.mean([p[0] for p in parts]):.5f}; per condition [m] "
            + " ".join(f"{p[1]:.4f}" for p in parts),
            flush=True,
        )
elif sys.argv[1] == "lost":
    seeds = range(1000, 1050)
    for burst in (3.0, 10.0):
        run = with_link(with_condition(nominal, packet_loss=0.3), burst_len=burst)
        env = random_motion_env(run, 1.0)
        tk = run.task
        for label, make in VARIANTS.items():
            ctrl = SafeController(make(), T.normalize_action([0.0, 0.0, 0.0], nominal.robot))
            lost, err = 0, []
            for s in seeds:
                tr = rollout(env, ctrl, s)
                rel = tr.relative["follower"][:, :2] - tr.desired["follower"][:2]
                lost += int(np.any(np.abs(rel) > [tk.bound_x, tk.bound_y]))
                err.append(tr.distance_error["follower"].mean())
            print(f"burst {burst:g}, {label:30s}: {np.mean(err):.4f} m, lost {lost}/{len(seeds)}", flush=True)
elif sys.argv[1] == "point":
    run = with_link(with_condition(nominal, packet_loss=0.3), burst_len=3.0)
    env = random_motion_env(run, 1.0)
    tk = run.task
    for label, make in VARIANTS.items():
        ctrl = SafeController(make(), T.normalize_action([0.0, 0.0, 0.0], nominal.robot))
        err, lost, ep7 = [], 0, None
        for s in range(10):
            tr = rollout(env, ctrl, s)
            err.append(tr.distance_error["follower"].mean())
            rel = tr.relative["follower"][:, :2] - tr.desired["follower"][:2]
            lost += int(np.any(np.abs(rel) > [tk.bound_x, tk.bound_y]))
            if s == 7:
                ep7 = (tr.distance_error["follower"].mean(), tr.distance_error["follower"].max())
        print(
            f"burst_len 3, seeds 0-9, {label:30s}: {np.mean(err):.4f} m, lost {lost}/10; episode 7 mean "
            f"{ep7[0]:.3f} m, peak {ep7[1]:.2f} m",
            flush=True,
        )
