"""Probe behind docs/diagnosis.md's "Why the adaptive base is above pid_observer with no delay" (0.22.0): issue 26's bar
(regression/residual-2) is short at delay 0, where rsac_residual (0.037 m) rides its base (0.037 m) and pid_observer is
at 0.033 m. Run from the repository:

    .venv/bin/python docs/probes/delay0_probe.py picks      # what the bank acts on at delay 0 (seeds 1000-1002, 1 m/s)
    .venv/bin/python docs/probes/delay0_probe.py two-rate   # the sigma chosen on slower evidence, and a delay gain
                                                            # schedule, on stage 4's conditions (about 6 min)
    .venv/bin/python docs/probes/delay0_probe.py schedule   # stage 7's choice against stage 6's base, condition by
                                                            # condition (0.25.0; about 2 min)
    .venv/bin/python docs/probes/delay0_probe.py fresh      # stage 6 against stage 7 on the 40 fresh motions (seeds
                                                            # 2000-2039; writes results/diagnostics/adaptive_stage7_fresh.json)
    .venv/bin/python docs/probes/delay0_probe.py grid       # stage 7's tuning grid, run on a copy of the config (the
                                                            # shipped one stays stage 6's; writes
                                                            # results/diagnostics/adaptive_stage7_grid.json; ~7 min)

All on the tuning seeds (1000-), the base built from the nominal figures; the first two on stage 6's base (0.24.0,
before stage 7's two options). Not part of the package, not a test."""

import sys

import numpy as np

from repro.config import EnvConfig, load_adaptive_observer_config
from repro.control.adaptive_observer import AdaptiveObserverPIDController
from repro.control.base import SafeController
from repro.control.factory import make_adaptive_observer
from repro.envs import task as T
from repro.experiments.random_motion import random_motion_env
from repro.experiments.tune_observer import (
    SPEEDS,
    TUNING_SEEDS,
    _score,
    network_condition_names,
    network_conditions,
)
from repro.rollout import rollout
from repro.sim.condition import with_condition

nominal = EnvConfig()
# stage 6's base (0.24.0, shipped again in 0.25.0) and stage 7's choice (0.25.0, not adopted)
cfg = load_adaptive_observer_config("configs/pid/observer_adaptive.yaml")
cfg = cfg.model_copy(update={"bank": cfg.bank.model_copy(update={"noise_forgetting": None, "delay_gain_scale": 1.0})})
stage7 = cfg.model_copy(
    update={"bank": cfg.bank.model_copy(update={"noise_forgetting": 0.95, "delay_gain_scale": 0.7})}
)


def with_bank(**kw):
    return cfg.model_copy(update={"bank": cfg.bank.model_copy(update=kw)})


class TwoRate(AdaptiveObserverPIDController):
    """The sigma hypothesis chosen on the same evidence forgotten at ``noise_forgetting`` (summed over the delays),
    the delay within it on the bank's own (forgetting 0.8)."""

    noise_forgetting = 0.99

    def reset(self):
        super().reset()
        self.logw_noise = np.zeros_like(self.logw)

    def command(self, error, fresh=True):
        self._before = self.logw.copy()
        return super().command(error, fresh)

    def _pick(self):
        score = self.logw - self.forgetting * self._before  # this period's evidence, up to a constant
        self.logw_noise = self.noise_forgetting * self.logw_noise + score
        self.logw_noise -= self.logw_noise.max()
        S = len(self.sigmas)
        self.hold_released |= bool(self.hyp_delay[self.best] > self.hyp_delay[self.nominal])
        holding = self.scored_periods <= self.noise_hold_periods and not self.hold_released
        slow = self.logw_noise.reshape(-1, S)
        j = self.nominal % S if holding else int(np.argmax(np.exp(slow - slow.max()).sum(0)))
        lead = j + S * int(np.argmax(self.logw[j::S]))
        if self.best % S != j or self.logw[lead] - self.logw[self.best] > self.switch_margin:
            return lead
        return self.best


class DelayGain(AdaptiveObserverPIDController):
    """The shipped bank, its PID's kp and ki also times ``scale ** (d / longest d)`` under the acted-on delay d."""

    scale = 0.7

    def track(self, x, send=True):
        g = self.scale ** (
            (self.hyp_delay[self.best] - self.delays.min()) / max(self.delays.max() - self.delays.min(), 1)
        )
        kp, ki = self.pid.kp, self.pid.ki
        self.pid.kp, self.pid.ki = kp * g, ki * g
        try:
            return super().track(x, send=send)
        finally:
            self.pid.kp, self.pid.ki = kp, ki


def delay_gain(scale):
    def make():
        c = make_adaptive_observer(nominal, cfg)
        c.__class__ = DelayGain
        c.scale = scale
        return c

    return make


def two_rate(nf):
    def make():
        c = make_adaptive_observer(nominal, cfg)
        c.__class__ = TwoRate
        c.noise_forgetting = nf
        c.reset()
        return c

    return make


if __name__ == "__main__":  # the grid runs its conditions in spawned workers, which import this file
    if sys.argv[1] == "picks":
        env = random_motion_env(with_condition(nominal, delay_s=0.0), 1.0)
        for f in (0.8, 0.99):
            inner = make_adaptive_observer(nominal, with_bank(forgetting=f))
            picks = []
            orig = inner.command

            def command(e, fresh=True, _o=orig, _i=inner):
                u = _o(e, fresh)
                picks.append((int(_i.hyp_delay[_i.best]), int(np.argmin(np.abs(_i.sigmas - _i.hyp_sigma[_i.best])))))
                return u

            inner.command = command
            ctrl = SafeController(inner, T.normalize_action([0.0, 0.0, 0.0], nominal.robot))
            for s in TUNING_SEEDS[:3]:
                picks.clear()
                tr = rollout(env, ctrl, s)
                p = np.array(picks)
                print(
                    f"forgetting {f} seed {s}: {tr.distance_error['follower'].mean():.4f} m; acted-on delay 0 / 0.1 s "
                    f"{np.mean(p[:, 0] == 0):.2f} / {np.mean(p[:, 0] == 1):.2f} of periods, {int(np.sum(p[1:, 0] != p[:-1, 0]))}"
                    f" delay switches; sigma levels (low..high) {np.bincount(p[:, 1], minlength=3) / len(p)}"
                )
    elif sys.argv[1] == "two-rate":
        names = ["delay 0", "delay 0.5", "step up", "all 15 (score)"]
        conds = network_conditions(nominal)
        pick = [conds[0], conds[5], conds[11]]
        for label, make in (
            [("shipped (one rate 0.8)", lambda: make_adaptive_observer(nominal, cfg))]
            + [(f"two rates, sigma at {nf}", two_rate(nf)) for nf in (0.9, 0.95, 0.99)]
            + [("delay gain schedule 0.7", delay_gain(0.7))]
        ):
            parts = [_score(nominal, make, [c], TUNING_SEEDS, SPEEDS)[1] for c in pick]
            total = np.mean([_score(nominal, make, [c], TUNING_SEEDS, SPEEDS)[0] for c in conds])
            print(f"{label:26s}: " + ", ".join(f"{n} {v:.4f} m" for n, v in zip(names, parts)) + f", score {total:.5f}")
    elif sys.argv[1] == "schedule":
        names = network_condition_names(nominal)
        conds = network_conditions(nominal)
        for label, c in [("stage 6 (both off)", cfg), ("stage 7", stage7)]:
            parts = [
                _score(nominal, lambda: make_adaptive_observer(nominal, c), [x], TUNING_SEEDS, SPEEDS)[1] for x in conds
            ]
            print(f"{label}: " + ", ".join(f"{n} {v:.4f}" for n, v in zip(names, parts)))
    elif sys.argv[1] == "fresh":
        import json

        from repro.sim.condition import with_link

        conds = {
            "delay_s 0": with_condition(nominal, delay_s=0.0),
            "paper": nominal,
            "delay_s 0.5": with_condition(nominal, delay_s=0.5),
            "jitter 0.1": with_link(nominal, jitter_s=0.1),
            "burst 10": with_link(with_condition(nominal, packet_loss=0.3), burst_len=10.0),
            "step up 0.4": with_link(nominal, delay_step=(10.0, 0.4)),
        }
        rows = {}
        for name, c in conds.items():
            env = random_motion_env(c, 1.0)
            for label, bank in (("stage6", cfg), ("stage7", stage7)):
                d, lost = [], 0
                for seed in range(2000, 2040):
                    ctrl = SafeController(
                        make_adaptive_observer(nominal, bank), T.normalize_action([0, 0, 0], nominal.robot)
                    )
                    e = rollout(env, ctrl, seed).distance_error["follower"]
                    d.append(float(e.mean()))
                    lost += int(e.max() > 1.5)
                rows[f"{name} {label}"] = {"distance_m": float(np.mean(d)), "lost": lost}
            print(name, rows[f"{name} stage6"], rows[f"{name} stage7"], flush=True)
        what = (
            "pid_observer_adaptive, stage 6 (0.24.0, shipped) against stage 7 (not adopted), 40 fresh motions (seeds "
            "2000-2039), 1.0 m/s, mean distance [m] and episodes with a lost leader (error above 1.5 m)"
        )
        with open("results/diagnostics/adaptive_stage7_fresh.json", "w") as f:
            json.dump({"what": what, "rows": rows}, f, indent=1)
    elif sys.argv[1] == "grid":
        import json
        from pathlib import Path

        from repro.experiments.tune_observer import run_schedule_stage, stage_on_copy

        grid = stage_on_copy(nominal, "configs/pid/observer_adaptive.yaml", run_schedule_stage, 7)
        grid["note"] = (
            "repro tune observer-adaptive --schedule-only on a copy of the 0.24.0 config; not adopted (docs/diagnosis.md)"
        )
        Path("results/diagnostics/adaptive_stage7_grid.json").write_text(json.dumps(grid, indent=1))
