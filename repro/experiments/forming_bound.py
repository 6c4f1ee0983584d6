"""The physical lower bound on a formation's forming time (issue 40): how soon the drive limits let it form at all.

"Formed" is Fig. 7's metric: every follower's distance error below ``FORM_DISTANCE_M`` (0.1 m) at once. The
distance error of a follower is ``|p_L - p - R(theta) d*|`` (its leader's position seen in its frame against its
slot ``d*``), so a follower is in place wherever it stands on the circle of radius ``|d*|`` around its leader *with the
heading that puts the leader at the slot's bearing*: heading and position must both be right.

The model, each part an optimistic relaxation of the robot (so the bound is a lower bound):

- **Translation**: from rest, each world axis on its own, acceleration up to ``robot.max_linear_accel`` (the planar
  drives' force limit is per axis) and speed up to the mecanum wheels' top speed along the best direction
  (``|vx| + |vy| <= r w_max`` with ``|vx|, |vy|`` within the command range). In time ``t`` a follower can be anywhere in
  the square of half side ``s(t)`` around its start (bang-bang on each axis).
- **Rotation**: from rest, yaw acceleration up to ``robot.max_angular_accel``, yaw rate up to the command range; in time
  ``t`` any heading within ``r(t)`` of its start. Translation and rotation are not coupled (the wheels couple them).
- **The leader**: the root drives its scripted path from ``t = 0`` (no acceleration lag); a leader that is itself a
  follower is already in its ideal slot (the V as it should be), wherever its own bound puts it.
- **Chained as the tree is**: a follower reads only its own leader, so it learns its final target no sooner than
  one sensing delay (the nominal ``sensing.delay_s``) after its leader has reached its own:
  ``t(f) >= t(leader(f)) + delay`` for a leader that is a follower and not in place from the start.

``forming_bound`` returns each follower's own time, its chained time and the formation's (the slowest follower's),
and the same rounded up to the control period (the metric is read once per period).
"""

from __future__ import annotations

import math

import numpy as np

from repro.config import EnvConfig, FormationConfig
from repro.envs import task as T
from repro.envs.formation import validate_tree
from repro.experiments.formation import FORM_DISTANCE_M, depths

DT_S = 0.005  # the bound's time grid
PAPER_FORM_S, PAPER_SETTLE_S = 2.0, 4.0  # the paper's Fig. 7: formed in about 2 s, stable at about 4 s (SPEC)


def reach(t: float | np.ndarray, accel: float, speed: float) -> np.ndarray:
    """How far a 1-D double integrator gets from rest in time ``t`` with ``|a| <= accel``, ``|v| <= speed``."""
    t = np.asarray(t, float)
    t_top = speed / accel
    return np.where(t <= t_top, 0.5 * accel * t**2, 0.5 * speed * t_top + speed * (t - t_top))


def top_speed(env_cfg: EnvConfig) -> float:
    """The fastest a robot can translate along its best direction (m/s): the command range and the wheel limit."""
    rc = env_cfg.robot
    vx, vy = max(abs(rc.vx.low), abs(rc.vx.high)), max(abs(rc.vy.low), abs(rc.vy.high))
    wheel = rc.wheel_radius * rc.max_wheel_speed  # |vx| + |vy| + (lx + ly) |wz| <= r w_max
    return float(math.hypot(min(vx, wheel), min(vy, max(wheel - min(vx, wheel), 0.0))))


def _root_path(formation: FormationConfig, times: np.ndarray) -> np.ndarray:
    """(len(times), 3) the root's pose along its scripted path (body-frame twists, Euler steps of DT_S)."""
    p0 = formation.initial_poses[validate_tree(formation)]
    x, y, th = p0.x, p0.y, math.radians(p0.theta_deg)
    out = np.empty((len(times), 3))
    seg_end = np.cumsum([s.duration_s for s in formation.leader_path])
    for k, t in enumerate(times):
        out[k] = (x, y, th)
        i = int(np.searchsorted(seg_end, t, side="right"))
        if i >= len(formation.leader_path):  # the path has ended: the root stands
            continue
        s = formation.leader_path[i]
        x += DT_S * (s.vx * math.cos(th) - s.vy * math.sin(th))
        y += DT_S * (s.vx * math.sin(th) + s.vy * math.cos(th))
        th += DT_S * s.wz
    return out


def _slot_of(leader_pose: np.ndarray, desired: np.ndarray) -> np.ndarray:
    """(N, 3) the follower's ideal pose behind ``leader_pose`` (N, 3): the leader at ``desired`` in its frame."""
    th = leader_pose[:, 2] - desired[2]
    c, s = np.cos(th), np.sin(th)
    x = leader_pose[:, 0] - (c * desired[0] - s * desired[1])
    y = leader_pose[:, 1] - (s * desired[0] + c * desired[1])
    return np.stack([x, y, th], 1)


def own_time(
    start: np.ndarray, leader: np.ndarray, desired: np.ndarray, times: np.ndarray, env_cfg: EnvConfig, tol: float
) -> float | None:
    """First time a follower starting at rest at ``start`` (x, y, theta) can have its distance error below ``tol``
    against a leader at ``leader`` (len(times), 3): some heading it can reach, and the position that heading asks for
    within the square it can reach (module docstring)."""
    rc = env_cfg.robot
    s = reach(times, rc.max_linear_accel, top_speed(env_cfg))
    r = reach(times, rc.max_angular_accel, max(abs(rc.wz.low), abs(rc.wz.high)))
    offsets = np.linspace(-1.0, 1.0, 241)
    for k, t in enumerate(times):
        heading = start[2] + offsets * min(r[k], math.pi)  # every heading it can have turned to by t
        c, sn = np.cos(heading), np.sin(heading)
        px = leader[k, 0] - (c * desired[0] - sn * desired[1])  # where each heading puts its slot
        py = leader[k, 1] - (sn * desired[0] + c * desired[1])
        gap = np.hypot(np.maximum(np.abs(px - start[0]) - s[k], 0.0), np.maximum(np.abs(py - start[1]) - s[k], 0.0))
        if gap.min() <= tol:
            return float(t)
    return None


def forming_bound(formation: FormationConfig, env_cfg: EnvConfig, tol: float = FORM_DISTANCE_M) -> dict:
    """The lower bound on ``formation``'s time to form (module docstring): per follower and for the whole tree."""
    times = np.arange(0.0, formation.duration_s + 1e-9, DT_S)
    dep = depths(formation)
    edges = {e.follower: e for e in formation.edges}
    pose: dict[str, np.ndarray | None] = dict.fromkeys(formation.robots)
    pose[validate_tree(formation)] = _root_path(formation, times)
    delay = env_cfg.sensing.delay_s
    per: dict[str, dict] = {}
    for f in sorted(edges, key=lambda n: dep[n]):  # leaders first
        e = edges[f]
        desired = T.desired_relative_pose(e.distance, e.bearing_deg, e.heading_deg)
        lead = pose[e.leader]
        assert lead is not None  # its leader is shallower
        pose[f] = _slot_of(lead, desired)
        p0 = formation.initial_poses[f]
        own = own_time(np.array([p0.x, p0.y, math.radians(p0.theta_deg)]), lead, desired, times, env_cfg, tol)
        chained = own
        lead_s = per[e.leader]["chained_s"] if e.leader in per else 0.0
        if own is not None and lead_s:  # a leader in place from the start is seen in place from the start
            chained = max(own, lead_s + delay)
        per[f] = {"leader": e.leader, "depth": dep[f], "own_s": own, "chained_s": chained}
    chained_all = [p["chained_s"] for p in per.values()]
    total = None if any(c is None for c in chained_all) else max(c for c in chained_all if c is not None)
    period = env_cfg.world.control_dt
    return {
        "tolerance_m": tol,
        "paper_form_s": PAPER_FORM_S,
        "per_follower": per,
        "bound_s": total,
        "bound_control_periods_s": None if total is None else math.ceil(total / period - 1e-9) * period,
        "model": {
            "max_linear_accel": env_cfg.robot.max_linear_accel,
            "top_speed_m_s": top_speed(env_cfg),
            "max_angular_accel": env_cfg.robot.max_angular_accel,
            "sensing_delay_s": delay,
        },
    }
