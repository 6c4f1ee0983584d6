"""A wireless link for the follower's measurements (issue 39): each measurement is a packet stamped with its capture
time, with its own latency, lost in bursts, delivered at the first control tick after it arrives.

- **Capture.** The sender captures at every control tick plus ``clock_phase_s`` (its clock's phase): the pose then
  lies between two ticks and is interpolated between them. Noise as today (``position_noise_std``,
  ``angle_noise_std``), plus, for a share ``outlier_share`` of packets, an outlier: an extra N(0, ``outlier_m``) on
  the position.
- **Latency.** ``delay_s + jitter_s * z``, z ~ N(0, 1), clipped at 0: continuous, not a whole number of periods.
- **Delivery.** At the first control tick at or after a packet's arrival. When packets overtake each other the newest
  stamp wins: an older packet arriving after a newer one is dropped. Between deliveries the follower holds the last
  packet it used (hold-last-value, as today).
- **Loss.** A Gilbert-Elliott channel of two states (a packet is lost exactly in the bad one) set by its average loss
  p (``packet_loss``) and burst factor L (``burst_len``): P(good -> bad) = p / L, P(bad -> bad) = 1 - (1 - p) / L.
  Its stationary loss is p and a burst lasts L / (1 - p) packets on average; L = 1 is i.i.d. loss.
- **Scheduled changes** (``events``): from time t on, a key (``delay_s``, ``jitter_s``, ``packet_loss``,
  ``burst_len``) takes a value, over ``ramp_s`` when that is > 0. A packet's latency uses the delay at its capture.

With every key of :data:`repro.config.LINK_OFF` off, :func:`make_sensor` builds today's sensor
(:class:`repro.sim.sensing.RelativePoseSensor`): every committed result reproduces bit for bit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from repro.config import SensingConfig
from repro.sim.kinematics import wrap_scalar
from repro.sim.sensing import RelativePoseSensor


@dataclass
class Packet:
    stamp_s: float  # capture time, on the sender's clock (synchronised: the follower's time base)
    arrival_s: float
    pose: np.ndarray  # the measured relative pose (noise included)


class LinkSchedule:
    """The value of each link key at a time: the config's, changed by its events."""

    def __init__(self, cfg: SensingConfig):
        self.base = {k: float(getattr(cfg, k)) for k in ("delay_s", "jitter_s", "packet_loss", "burst_len")}
        self.events = list(cfg.events)

    def value(self, key: str, t: float) -> float:
        v = self.base[key]
        for e in self.events:
            if e.key != key or t < e.t_s:
                continue
            ramping = e.ramp_s > 0 and t < e.t_s + e.ramp_s
            v = v + (e.value - v) * (t - e.t_s) / e.ramp_s if ramping else e.value
        return v


class PacketLinkSensor:
    """The relative pose (x_lf, y_lf, theta_lf) over the packet link (module docstring). Same interface as
    :class:`~repro.sim.sensing.RelativePoseSensor`, plus the packet in use's ``age_s`` and the channel's state."""

    def __init__(self, cfg: SensingConfig, control_dt: float):
        self.cfg, self.dt = cfg, float(control_dt)
        self.schedule = LinkSchedule(cfg)
        self.phase = float(cfg.clock_phase_s)

    # ------------------------------------------------------------------ state
    def reset(self, true_rel: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        self.k = 0  # control ticks since the reset
        self.bad = False  # the Gilbert-Elliott channel's state (False: good)
        self.in_flight: list[Packet] = []
        self._prev = np.array(true_rel, float)
        # the first measurement always arrives: as if it had travelled with the delay at t = 0 (the robots start still)
        self._held = Packet(-self.schedule.value("delay_s", 0.0), 0.0, self._measure(self._prev, rng))
        return self._held.pose.copy()

    @property
    def now(self) -> float:
        return self.k * self.dt

    @property
    def age_s(self) -> float:
        """The true age of the packet in use: now minus its capture time."""
        return self.now - self._held.stamp_s

    def push(self, true_rel: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Advance one control period: capture, send, deliver; returns the measurement in use."""
        self.k += 1
        true_rel = np.array(true_rel, float)
        if self.phase > 0:  # captured between the last tick and this one
            w = self.phase / self.dt
            pose = self._prev + w * (true_rel - self._prev)
            pose[2] = wrap_scalar(self._prev[2] + w * wrap_scalar(true_rel[2] - self._prev[2]))
            stamp = self.now - self.dt + self.phase
        else:
            pose, stamp = true_rel, self.now
        self._prev = true_rel
        measured = self._measure(pose, rng)
        # the channel: its state for this packet, then the packet's latency (every draw is made whatever happens)
        p, burst = self.schedule.value("packet_loss", stamp), self.schedule.value("burst_len", stamp)
        u, z = rng.random(), rng.standard_normal()
        stay_bad, go_bad = 1.0 - (1.0 - p) / burst, p / burst
        self.bad = bool(u < (stay_bad if self.bad else go_bad))
        if not self.bad:
            latency = max(0.0, self.schedule.value("delay_s", stamp) + self.schedule.value("jitter_s", stamp) * z)
            self.in_flight.append(Packet(stamp, stamp + latency, measured))
        # delivery at this tick: whatever has arrived; the newest stamp wins
        arrived = [q for q in self.in_flight if q.arrival_s <= self.now + 1e-9]
        if arrived:
            self.in_flight = [q for q in self.in_flight if q.arrival_s > self.now + 1e-9]
            newest = max(arrived, key=lambda q: q.stamp_s)
            if newest.stamp_s > self._held.stamp_s:
                self._held = newest
        return self._held.pose.copy()

    def _measure(self, rel: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        out = np.array(rel, float)
        c = self.cfg
        if c.position_noise_std > 0:
            out[:2] += rng.normal(0.0, c.position_noise_std, 2)
        if c.angle_noise_std > 0:
            out[2] = wrap_scalar(out[2] + rng.normal(0.0, c.angle_noise_std))
        if c.outlier_share > 0 and rng.random() < c.outlier_share:
            out[:2] += rng.normal(0.0, c.outlier_m, 2)
        return out

    def delay_now(self) -> float:
        """The scheduled base delay now (what the run's condition is at this instant)."""
        return self.schedule.value("delay_s", self.now)


def make_sensor(cfg: SensingConfig, control_dt: float) -> RelativePoseSensor | PacketLinkSensor:
    """Today's sensor when every link key is off (bit for bit), else the packet link."""
    return PacketLinkSensor(cfg, control_dt) if cfg.link_active else RelativePoseSensor(cfg, control_dt)


def mean_burst_packets(packet_loss: float, burst_len: float) -> float:
    """The channel's mean loss burst [packets]: L / (1 - p)."""
    return burst_len / (1.0 - packet_loss) if packet_loss < 1 else math.inf
