"""What a follower measures of its leader: pose noise and a communication delay.

Paper 4.4 assumes positioning error <= 0.01 m and delay <= 0.1 s; the defaults (sigma 5 mm,
5 mrad, one 0.1 s control period) sit inside those. Both are off when set to zero.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from repro.config import SensingConfig
from repro.sim.kinematics import wrap_scalar


class RelativePoseSensor:
    """Delays and corrupts the true relative pose (x_lf, y_lf, theta_lf)."""

    bad = False  # no burst state: losses are i.i.d. (repro.sim.link has the Gilbert-Elliott channel)

    def __init__(self, cfg: SensingConfig, control_dt: float):
        self.cfg = cfg
        self.dt = float(control_dt)
        self.delay_steps = int(round(cfg.delay_s / control_dt))
        self._queue: deque[np.ndarray] = deque(maxlen=self.delay_steps + 1)
        self._age_steps = self.delay_steps

    def reset(self, true_rel: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        self._queue.clear()
        for _ in range(self.delay_steps + 1):
            self._queue.append(np.array(true_rel, float))
        self._held = self.measure(rng)  # the first measurement always arrives
        self._age_steps = self.delay_steps
        return self._held.copy()

    @property
    def age_s(self) -> float:
        """The true age of the measurement in use: the delay, plus one period per packet lost since it arrived."""
        return self._age_steps * self.dt

    def delay_now(self) -> float:
        return self.delay_steps * self.dt

    def push(self, true_rel: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Advance one period. With ``packet_loss`` p the new measurement is lost with probability p
        and the last received one is returned again (hold-last-value); the noise of a lost
        measurement is still drawn, so the noise stream does not depend on which packets are lost."""
        self._queue.append(np.array(true_rel, float))
        m = self.measure(rng)
        if self.cfg.packet_loss > 0 and rng.random() < self.cfg.packet_loss:
            self._age_steps += 1
            return self._held.copy()
        self._held = m
        self._age_steps = self.delay_steps
        return m

    def measure(self, rng: np.random.Generator) -> np.ndarray:
        rel = self._queue[0].copy()
        if self.cfg.position_noise_std > 0:
            rel[:2] += rng.normal(0.0, self.cfg.position_noise_std, 2)
        if self.cfg.angle_noise_std > 0:
            rel[2] = wrap_scalar(rel[2] + rng.normal(0.0, self.cfg.angle_noise_std))
        return rel
