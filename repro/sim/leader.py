"""Leader motion augmentation (paper 3.1, SPEC section 2).

Two-stage random draw per episode: a mode among straight, lateral, diagonal, rotational and
mixed, then its speeds. Speeds are translational speed magnitudes in m/s, drawn in
[speed_min, speed_max]; an evaluation passes ``max_speed`` (Fig. 8/9: 0.4 ... 1.5 m/s) and
speeds are then drawn in [eval_speed_min_fraction * max_speed, max_speed]. The yaw rate of the
rotational mode is ``yaw_rate_per_speed * speed`` (default 0.5 rad/s per m/s: a slot 2 m
from the leader then moves at the drawn speed). ``mixed`` is piecewise constant: every
``mixed_segment_s`` seconds it draws one of the four primitive modes afresh.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from repro.config import LeaderConfig, LeaderSegment

PRIMITIVE_MODES = ("straight", "lateral", "diagonal", "rotational")


@dataclass
class LeaderMotion:
    """A leader body-twist schedule: piecewise-constant segments (start time, twist, mode)."""

    mode: str
    speed_limit: float
    starts: np.ndarray
    twists: np.ndarray
    modes: list[str] = field(default_factory=list)

    def twist(self, t: float) -> np.ndarray:
        k = int(np.searchsorted(self.starts, t + 1e-9, side="right") - 1)
        return self.twists[max(k, 0)]

    def mode_at(self, t: float) -> str:
        k = int(np.searchsorted(self.starts, t + 1e-9, side="right") - 1)
        return self.modes[max(k, 0)]


def primitive_twist(mode: str, speed: float, rng: np.random.Generator, cfg: LeaderConfig) -> np.ndarray:
    sign = 1.0 if rng.random() < 0.5 else -1.0
    if mode == "straight":
        return np.array([speed, 0.0, 0.0])
    if mode == "lateral":
        return np.array([0.0, sign * speed, 0.0])
    if mode == "diagonal":
        a = np.deg2rad(rng.uniform(cfg.diagonal_angle_deg.low, cfg.diagonal_angle_deg.high))
        return np.array([speed * np.cos(a), sign * speed * np.sin(a), 0.0])
    if mode == "rotational":
        return np.array([0.0, 0.0, sign * cfg.yaw_rate_per_speed * speed])
    raise ValueError(f"unknown leader mode {mode!r}")


def draw_leader_motion(rng: np.random.Generator, cfg: LeaderConfig, duration_s: float,
                       max_speed: float | None = None, mode: str | None = None) -> LeaderMotion:
    """Draw one episode's leader motion: first the mode, then the speeds."""
    if max_speed is None:
        lo, hi = cfg.speed_min, cfg.speed_max
    else:
        lo, hi = cfg.eval_speed_min_fraction * max_speed, max_speed
    mode = mode or str(rng.choice(cfg.modes))
    if mode != "mixed":
        tw = primitive_twist(mode, rng.uniform(lo, hi), rng, cfg)
        return LeaderMotion(mode, hi, np.array([0.0]), tw[None, :], [mode])
    n = max(1, int(np.ceil(duration_s / cfg.mixed_segment_s)))
    sub = [str(rng.choice(PRIMITIVE_MODES)) for _ in range(n)]
    twists = np.stack([primitive_twist(m, rng.uniform(lo, hi), rng, cfg) for m in sub])
    return LeaderMotion("mixed", hi, np.arange(n) * cfg.mixed_segment_s, twists, sub)


def scripted_leader_motion(segments: list[LeaderSegment]) -> LeaderMotion:
    """A fixed leader path from config (the V-shape run of Fig. 7)."""
    starts = np.cumsum([0.0] + [s.duration_s for s in segments[:-1]])
    twists = np.array([[s.vx, s.vy, s.wz] for s in segments])
    return LeaderMotion("scripted", float(np.max(np.hypot(twists[:, 0], twists[:, 1]))), starts, twists,
                        ["scripted"] * len(segments))
