"""How the leader moves: the paper's motion augmentation (3.1) and user-given paths.

Every kind is a :class:`LeaderPath`: ``twist(t, pose)`` gives the leader's body twist at time
``t`` (seconds since the episode start) and pose ``(x, y, theta)``; ``mode_at(t)`` names what
it is doing; ``start_pose`` (or None) is where it wants to start. The kinds:

- :class:`LeaderMotion` -- piecewise-constant twist segments: the five random modes
  (:func:`draw_leader_motion`) and fixed segment lists (:func:`scripted_leader_motion`);
- :class:`WaypointPath` -- a timed (t, x, y[, yaw]) path, e.g. from a CSV
  (:func:`load_waypoints_csv`), followed by a feedforward + feedback path tracker;
- :class:`CallableMotion` -- any Python callable ``t -> body twist``.

The paper's augmentation:

Two-stage random draw per episode: a mode among straight, lateral, diagonal, rotational and
mixed, then its speeds. Speeds are translational speed magnitudes in m/s, drawn in
[speed_min, speed_max]; an evaluation passes ``max_speed`` (Fig. 8/9: 0.4 ... 1.5 m/s) and
speeds are then drawn in [eval_speed_min_fraction * max_speed, max_speed]. The yaw rate of the
rotational mode is ``yaw_rate_per_speed * speed`` (default 0.5 rad/s per m/s: a slot 2 m
from the leader then moves at the drawn speed). ``mixed`` is piecewise constant: every
``mixed_segment_s`` seconds it draws one of the four primitive modes afresh.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol

import numpy as np

from repro.config import LeaderConfig, LeaderSegment
from repro.io import ConfigError

PRIMITIVE_MODES = ("straight", "lateral", "diagonal", "rotational")


class LeaderPath(Protocol):
    mode: str
    speed_limit: float
    start_pose: np.ndarray | None

    def twist(self, t: float, pose: np.ndarray | None = None) -> np.ndarray: ...

    def mode_at(self, t: float) -> str: ...


@dataclass
class LeaderMotion:
    """A leader body-twist schedule: piecewise-constant segments (start time, twist, mode)."""

    mode: str
    speed_limit: float
    starts: np.ndarray
    twists: np.ndarray
    modes: list[str] = field(default_factory=list)
    start_pose: np.ndarray | None = None

    def twist(self, t: float, pose: np.ndarray | None = None) -> np.ndarray:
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


def draw_leader_motion(
    rng: np.random.Generator,
    cfg: LeaderConfig,
    duration_s: float,
    max_speed: float | None = None,
    mode: str | None = None,
) -> LeaderMotion:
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
    return LeaderMotion(
        "scripted", float(np.max(np.hypot(twists[:, 0], twists[:, 1]))), starts, twists, ["scripted"] * len(segments)
    )


@dataclass
class CallableMotion:
    """Any callable ``t -> (vx, vy, wz)`` body twist as a leader path."""

    fn: Callable[[float], object]
    mode: str = "callable"
    speed_limit: float = float("nan")
    start_pose: np.ndarray | None = None

    def twist(self, t: float, pose: np.ndarray | None = None) -> np.ndarray:
        tw = np.asarray(self.fn(float(t)), float).reshape(-1)
        if tw.shape != (3,):
            raise ValueError(f"leader callable must return (vx, vy, wz), got shape {tw.shape}")
        return tw

    def mode_at(self, t: float) -> str:
        return self.mode


@dataclass
class WaypointPath:
    """A timed path (t, x, y[, yaw]) followed by a path tracker.

    The reference pose is linearly interpolated in time (held at the last waypoint after the
    end); yaw, when not given, is the direction of travel. The tracker commands the body twist
    of the reference velocity (feedforward) plus ``gain`` times the pose error (feedback), so
    the leader stays on the path although its drives lag and saturate.
    """

    t: np.ndarray
    xy: np.ndarray  # (K, 2)
    yaw: np.ndarray  # (K,)
    gain: float = 2.0
    mode: str = "path"
    source: str = "waypoints"

    def __post_init__(self):
        v = np.diff(self.xy, axis=0) / np.diff(self.t)[:, None]
        self._vel = np.vstack([v, np.zeros((1, 2))])
        self._wz = np.append(np.diff(np.unwrap(self.yaw)) / np.diff(self.t), 0.0)
        self.speed_limit = float(np.max(np.hypot(v[:, 0], v[:, 1]))) if len(v) else 0.0
        self.start_pose = np.array([self.xy[0, 0], self.xy[0, 1], self.yaw[0]])

    def reference(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Reference pose and world-frame velocity (vx, vy, wz) at time ``t``."""
        k = int(np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, len(self.t) - 1))
        if t >= self.t[-1]:
            return np.array([*self.xy[-1], self.yaw[-1]]), np.zeros(3)
        a = (t - self.t[k]) / (self.t[k + 1] - self.t[k])
        xy = (1 - a) * self.xy[k] + a * self.xy[k + 1]
        dyaw = math.remainder(self.yaw[k + 1] - self.yaw[k], 2 * math.pi)
        return np.array([xy[0], xy[1], self.yaw[k] + a * dyaw]), np.array([*self._vel[k], self._wz[k]])

    def twist(self, t: float, pose: np.ndarray | None = None) -> np.ndarray:
        ref, vel = self.reference(t)
        if pose is None:
            pose = ref
        err = np.array([ref[0] - pose[0], ref[1] - pose[1], math.remainder(ref[2] - pose[2], 2 * math.pi)])
        w = vel + self.gain * err  # world frame
        c, s = math.cos(pose[2]), math.sin(pose[2])
        return np.array([c * w[0] + s * w[1], -s * w[0] + c * w[1], w[2]])

    def mode_at(self, t: float) -> str:
        return self.mode


def waypoint_path(t, x, y, yaw=None, gain: float = 2.0, source: str = "waypoints") -> WaypointPath:
    """Build a :class:`WaypointPath`; yaw defaults to the direction of travel."""
    t, x, y = (np.asarray(v, float) for v in (t, x, y))
    if len(t) < 2 or not (len(t) == len(x) == len(y)):
        raise ConfigError(f"{source}: need at least 2 waypoints with t, x, y each")
    if not np.all(np.isfinite(np.stack([t, x, y]))):
        raise ConfigError(f"{source}: t, x, y must be finite numbers")
    if np.any(np.diff(t) <= 0):
        raise ConfigError(f"{source}: t: times must increase strictly (row {int(np.argmax(np.diff(t) <= 0)) + 3})")
    if yaw is None:
        d = np.diff(np.stack([x, y], 1), axis=0)
        heading = np.arctan2(d[:, 1], d[:, 0])
        moving = np.hypot(d[:, 0], d[:, 1]) > 1e-9
        if not moving.any():
            heading[:] = 0.0
        else:  # hold the last heading while standing still
            last = heading[np.argmax(moving)]
            for k in range(len(heading)):
                last = heading[k] = heading[k] if moving[k] else last
        yaw = np.append(heading, heading[-1])
    return WaypointPath(t, np.stack([x, y], 1), np.unwrap(np.asarray(yaw, float)), gain, source=source)


def load_waypoints_csv(path: str | Path, gain: float = 2.0) -> WaypointPath:
    """A CSV with a header ``t,x,y`` or ``t,x,y,yaw`` (s, m, m, rad)."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{path}: leader path file not found")
    try:
        rows = list(csv.DictReader(path.read_bytes().decode("utf-8").splitlines()))
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not UTF-8 text") from None
    if not rows or not {"t", "x", "y"} <= set(rows[0]):
        raise ConfigError(f"{path}: expected a CSV header with columns t, x, y (and optionally yaw)")
    cols = ["t", "x", "y"] + (["yaw"] if "yaw" in rows[0] else [])
    try:
        data = {c: [float(r[c]) for r in rows] for c in cols}
    except (TypeError, ValueError):
        raise ConfigError(f"{path}: every t, x, y{', yaw' if 'yaw' in cols else ''} must be a number") from None
    return waypoint_path(data["t"], data["x"], data["y"], data.get("yaw"), gain, source=str(path))
