"""Formations at scale (``repro eval formation``, ``./reproduce.sh formations``).

Any leader->follower tree from YAML (``configs/formations/``): the V of Fig. 7, a 20-robot column,
a diamond, a grid; up to 100 robots in one SAPIEN scene. Every follower runs its own copy of the
controller and sees only its own leader (Eq. 9), exactly as in the V shape.

String stability: in a chain, each follower tracks a leader that is itself tracking with some
error, so errors may grow along the chain. We report the error of every follower against its
depth in the tree (root = 0) and the last-over-first ratio: the deepest followers' error over the
depth-1 followers' (mean and peak distance error). A ratio above 1 means the disturbance grows
down the chain (string instability in the peak sense).

Builders (:func:`column`, :func:`grid`, :func:`diamond`) make the shipped YAML files and the
robot-count sweep of :func:`cost_vs_robots`: wall time per control step (physics + every
controller) and controller time per follower, against the number of robots.
"""

from __future__ import annotations

import itertools
import time
from pathlib import Path
from typing import Any

import numpy as np

from repro.config import EnvConfig, FormationConfig
from repro.rollout import Trace

MAX_ROBOTS = 100  # one SAPIEN scene; the shipped columns go to 50, the cost table to 100
# Fig. 7's metrics, for any formation: formed when every follower is within 0.1 m; settled from the time every
# one stays within 0.05 m and 2 degrees to the end
FORM_DISTANCE_M = 0.1
SETTLE_DISTANCE_M, SETTLE_ANGLE_DEG = 0.05, 2.0


def first_time(times: np.ndarray, ok: np.ndarray, hold: bool) -> float | None:
    """First time ``ok`` is true (``hold``: and stays true to the end); None if never."""
    if hold:
        bad = np.nonzero(~ok)[0]
        k = 0 if len(bad) == 0 else bad[-1] + 1
        return float(times[k]) if k < len(times) else None
    idx = np.nonzero(ok)[0]
    return float(times[idx[0]]) if len(idx) else None


# ----------------------------------------------------------------------------- builders
def _formation(
    name: str,
    edges: list[tuple[str, str, float, float]],
    slots: dict[str, tuple[float, float]],
    leader_path: list[dict],
    duration_s: float,
    jitter: float = 0.3,
) -> FormationConfig:
    """Initial poses = the slots (leader facing +x) perturbed by a deterministic +-``jitter`` pattern."""
    names = list(slots)
    poses = {}
    for i, n in enumerate(names):
        x, y = slots[n]
        if i == 0:
            poses[n] = {"x": x, "y": y, "theta_deg": 0.0}
        else:
            sgn = 1.0 if i % 2 else -1.0
            poses[n] = {"x": x - 0.5 * jitter, "y": y + sgn * jitter, "theta_deg": sgn * 10.0}
    return FormationConfig.model_validate(
        {
            "name": name,
            "robots": names,
            "edges": [
                {"leader": lf, "follower": f, "distance": d, "bearing_deg": b, "heading_deg": 0.0}
                for lf, f, d, b in edges
            ],
            "initial_poses": poses,
            "leader_path": leader_path,
            "duration_s": duration_s,
        }
    )


def default_path(duration_s: float = 30.0) -> list[dict]:
    """Straight at 0.5 m/s, a lane change to the left (0.3 m/s sideways for 5 s, heading kept), straight.

    The disturbance every follower must pass down the chain is the lane change; the leader does not
    turn, because a rigid formation turning at w sweeps a robot d metres back at w * d (a 20-robot
    column turning at 0.1 rad/s would ask 3.8 m/s of its tail, beyond the 2 m/s command limit)."""
    a = duration_s / 3.0
    lane = min(5.0, a)
    return [
        {"duration_s": a, "vx": 0.5},
        {"duration_s": lane, "vx": 0.5, "vy": 0.3},
        {"duration_s": duration_s - a - lane, "vx": 0.5},
    ]


def column(
    n: int, spacing: float = 2.0, x0: float = 16.0, y0: float = -10.0, duration_s: float = 30.0
) -> FormationConfig:
    """R1 leads, R_{i+1} follows R_i ``spacing`` m behind (bearing 0: the leader straight ahead)."""
    names = [f"R{i + 1}" for i in range(n)]
    slots = {nm: (x0 - spacing * i, y0) for i, nm in enumerate(names)}
    edges = [(names[i], names[i + 1], spacing, 0.0) for i in range(n - 1)]
    return _formation(f"column-{n}", edges, slots, default_path(duration_s), duration_s)


def grid(
    rows: int, cols: int, spacing: float = 2.0, x0: float = 10.0, y0: float = -10.0, duration_s: float = 30.0
) -> FormationConfig:
    """Front row abreast (each robot beside its neighbour nearer the centre, bearing +-90 deg); every
    further row follows the robot in front of it (bearing 0). ``cols`` odd puts the leader in the middle."""
    names, slots, edges = [], {}, []
    mid = cols // 2
    order = [mid] + [c for k in range(1, cols) for c in (mid - k, mid + k) if 0 <= c < cols]
    name = lambda r, c: f"R{r}_{c}"
    for r in range(rows):
        for c in order:
            n = name(r, c)
            names.append(n)
            slots[n] = (x0 - spacing * r, y0 + spacing * (c - mid))
            if r == 0 and c != mid:
                inner = c + 1 if c < mid else c - 1
                # the inner neighbour is at +y (left) of a robot right of centre: bearing +90 deg
                edges.append((name(0, inner), n, spacing, 90.0 if c < mid else -90.0))
            elif r > 0:
                edges.append((name(r - 1, c), n, spacing, 0.0))
    return _formation(f"grid-{rows}x{cols}", edges, slots, default_path(duration_s), duration_s)


def diamond(spacing: float = 2.0, x0: float = 10.0, y0: float = -10.0, duration_s: float = 30.0) -> FormationConfig:
    """Four robots: R1 leads R2 (rear left) and R3 (rear right); R2 leads R4 (behind R1's axis)."""
    d, b = spacing, 45.0
    s = d / np.sqrt(2.0)
    slots = {"R1": (x0, y0), "R2": (x0 - s, y0 + s), "R3": (x0 - s, y0 - s), "R4": (x0 - 2 * s, y0)}
    edges = [("R1", "R2", d, -b), ("R1", "R3", d, b), ("R2", "R4", d, b)]
    return _formation("diamond-4", edges, slots, default_path(duration_s), duration_s)


def to_yaml(f: FormationConfig, header: str) -> str:
    import yaml

    return header + yaml.safe_dump(f.model_dump(exclude_none=True), sort_keys=False, width=120, default_flow_style=None)


# ----------------------------------------------------------------------------- analysis
def depths(formation: FormationConfig) -> dict[str, int]:
    leader_of = {e.follower: e.leader for e in formation.edges}
    out = {}
    for n in formation.robots:
        d, m = 0, n
        while m in leader_of:
            m, d = leader_of[m], d + 1
        out[n] = d
    return out


LOST_M = 1.5  # a follower farther than this from its slot (relative to its own leader) is lost (issue 18)


def string_stability(trace: Trace, formation: FormationConfig, lost_m: float = LOST_M) -> dict:
    """One episode: error vs depth in the tree, the l2 / l-infinity gains from depth 1 to each depth,
    the deepest-over-first ratios (mean and peak distance error), and the followers lost.

    Gains: ||e_k|| / ||e_1|| over the episode, e_k the distance errors of the followers at depth k
    stacked (the l2 norm of the whole signal, the l-infinity norm its largest value). In a string-stable
    chain both stay at or below 1 (Swaroop & Hedrick 1996 use the l-infinity form)."""
    dep = depths(formation)
    fs = trace.followers
    mean = {f: float(trace.distance_error[f].mean()) for f in fs}
    peak = {f: float(trace.distance_error[f].max()) for f in fs}
    # after the leader's first segment: the peaks of what the leader's manoeuvres do to the string, not of the start
    # offsets every follower is given (docs/formations.md, "successive peak ratio")
    after = trace.times >= peak_window_start_s(formation)
    peak_after = {f: float(trace.distance_error[f][after].max()) if after.any() else peak[f] for f in fs}
    levels = sorted({dep[f] for f in fs})
    sig = {lv: np.stack([trace.distance_error[f] for f in fs if dep[f] == lv]) for lv in levels}
    l2 = {lv: float(np.sqrt(np.mean(sig[lv] ** 2))) for lv in levels}  # per follower, so levels of any width compare
    by_depth = [
        {
            "depth": lv,
            "followers": sum(dep[f] == lv for f in fs),
            "distance_error_mean_m": float(np.mean([mean[f] for f in fs if dep[f] == lv])),
            "distance_error_peak_m": float(np.mean([peak[f] for f in fs if dep[f] == lv])),
            "l2_gain": l2[lv] / max(l2[levels[0]], 1e-12),
            "linf_gain": float(sig[lv].max()) / max(float(sig[levels[0]].max()), 1e-12),
            "peak_after_start_m": float(np.mean([peak_after[f] for f in fs if dep[f] == lv])),
        }
        for lv in levels
    ]
    for prev, row in itertools.pairwise(by_depth):  # depth k's peak over depth k - 1's
        row["peak_ratio"] = row["peak_after_start_m"] / max(prev["peak_after_start_m"], 1e-12)
    first, last = by_depth[0], by_depth[-1]
    return {
        "depth_of": {f: dep[f] for f in fs},
        "error_vs_depth": by_depth,
        "max_depth": levels[-1],
        "last_over_first_mean": last["distance_error_mean_m"] / max(first["distance_error_mean_m"], 1e-12),
        "last_over_first_peak": last["distance_error_peak_m"] / max(first["distance_error_peak_m"], 1e-12),
        "l2_gain_max": max(r["l2_gain"] for r in by_depth),
        "linf_gain_max": max(r["linf_gain"] for r in by_depth),
        # the largest ratio of peak errors between successive depths (1.0 for a single depth): above 1, some hop
        # amplified the leader's disturbance
        "successive_peak_ratio_max": max((r["peak_ratio"] for r in by_depth[1:]), default=1.0),
        "lost_followers": [f for f in fs if peak[f] > lost_m],
    }


def peak_window_start_s(formation: FormationConfig) -> float:
    """Where the successive peak ratio's window starts: the end of the leader's first path segment (the start
    offsets' transient; 5 s on the shipped columns), or the start when the path has a single segment."""
    path = formation.leader_path
    return float(path[0].duration_s) if len(path) > 1 else 0.0


def pool_episodes(per_episode: list[dict]) -> dict:
    """Episodes' string-stability results -> their means (ratios, gains, error vs depth) and the per-episode lists."""
    keys = ("last_over_first_mean", "last_over_first_peak", "l2_gain_max", "linf_gain_max", "successive_peak_ratio_max")
    out: dict[str, Any] = {k: float(np.mean([e[k] for e in per_episode])) for k in keys}
    rows = []
    for k, r in enumerate(per_episode[0]["error_vs_depth"]):
        rows.append(
            {
                **r,
                **{
                    c: float(np.mean([e["error_vs_depth"][k][c] for e in per_episode]))
                    for c in (
                        "distance_error_mean_m",
                        "distance_error_peak_m",
                        "l2_gain",
                        "linf_gain",
                        "peak_after_start_m",
                        *(("peak_ratio",) if "peak_ratio" in r else ()),
                    )
                },
            }
        )
    out.update(
        {
            "depth_of": per_episode[0]["depth_of"],
            "max_depth": per_episode[0]["max_depth"],
            "error_vs_depth": rows,
            "per_episode": [{k: e[k] for k in (*keys, "lost_followers")} for e in per_episode],
        }
    )
    return out


def formation_episode(
    controller: str,
    env_cfg: EnvConfig,
    formation: FormationConfig,
    seed: int = 0,
    checkpoint: Path | None = None,
    source: str = "formation",
    leader_motion=None,
    make=None,
):
    """One episode of ``formation`` (evaluations never terminate): its trace, the config it ran (env and formation),
    its per-follower errors and when it formed and settled (:func:`repro.experiments.v_shape.first_time`)."""
    from repro.control.factory import make_controller
    from repro.envs.formation import FormationEnv
    from repro.rollout import rollout

    cfg = env_cfg.model_copy(update={"task": env_cfg.task.model_copy(update={"terminate_on_bounds": False})})
    env = FormationEnv(cfg, formation, source, leader_motion=leader_motion)
    ctrls = [
        make(env.topology[f]) if make else make_controller(controller, cfg, checkpoint, topology=env.topology[f])
        for f in env.follower_names
    ]
    trace = rollout(env, ctrls, seed, experiment="formation", name=controller)
    trace.meta["formation"] = formation.name
    fs, t = trace.followers, trace.times
    all_d = np.stack([trace.distance_error[f] for f in fs])
    all_a = np.rad2deg(np.stack([trace.angle_error[f] for f in fs]))
    formed = first_time(t, np.all(all_d < FORM_DISTANCE_M, 0), hold=False)
    settled = first_time(t, np.all(all_d < SETTLE_DISTANCE_M, 0) & np.all(all_a < SETTLE_ANGLE_DEG, 0), hold=True)
    per = {
        f: {
            "distance_error_final_m": float(trace.distance_error[f][-1]),
            "angle_error_final_deg": float(np.rad2deg(trace.angle_error[f][-1])),
            "distance_error_mean_m": float(trace.distance_error[f].mean()),
        }
        for f in fs
    }
    trace.meta.update({"time_to_form_s": formed, "time_to_settle_s": settled})
    return trace, {"env": cfg.model_dump(), "formation": formation.model_dump()}, per, formed, settled


def run_formation(
    controller: str,
    env_cfg: EnvConfig,
    formation: FormationConfig,
    seed: int = 0,
    checkpoint: Path | None = None,
    source: str = "formation",
    leader_motion=None,
    episodes: int = 1,
    make=None,
):
    """``episodes`` episodes of ``formation`` (seeds ``seed``, ``seed + 1``, ...: the sensor noise; the start
    poses are the config's): traces, summary (means over episodes, per follower, string stability, lost
    followers per episode), timing. ``make``: see :func:`repro.experiments.v_shape.run_v_shape`."""
    from repro.experiments.summary import summarize, timing
    from repro.io import ConfigError

    if len(formation.robots) > MAX_ROBOTS:
        raise ConfigError(f"{source}: robots: at most {MAX_ROBOTS} robots in one scene (got {len(formation.robots)})")
    env_cfg = formation.world_of(env_cfg)  # a formation may need a larger hall (hall_half_size_m)
    traces, pers, t0 = [], [], time.perf_counter()
    for k in range(episodes):
        trace, config, per, formed, settled = formation_episode(
            controller, env_cfg, formation, seed + k, checkpoint, source, leader_motion, make
        )
        traces.append(trace)
        pers.append(per)
        if k == 0:
            first = {"config": config, "time_to_form_s": formed, "time_to_settle_s": settled}
    wall = time.perf_counter() - t0
    per = [string_stability(t, formation) for t in traces]
    summary = summarize(
        traces,
        "formation",
        controller,
        first["config"],
        {
            "time_to_form_s": first["time_to_form_s"],
            "time_to_settle_s": first["time_to_settle_s"],
            "duration_s": formation.duration_s,
            "topology": formation.topology,
            "per_follower": {
                f: {key: float(np.mean([p[f][key] for p in pers])) for key in pers[0][f]} for f in pers[0]
            },
        },
    )
    summary["lost_followers"] = [e["lost_followers"] for e in per]
    summary["string_stability"] = pool_episodes(per)
    summary["robots"] = len(formation.robots)
    tm = timing(traces)
    tm["wall_per_control_step_ms"] = 1e3 * wall / max(sum(len(t.times) - 1 for t in traces), 1)
    return traces, summary, tm


def controller_summaries(folder: Path) -> dict[str, dict]:
    """controller -> ``folder/<controller>/summary.json`` for every registry controller found there (registry order)."""
    import json

    from repro import registry

    return {
        c: json.loads((Path(folder) / c / "summary.json").read_text())
        for c in registry.REGISTRY
        if (Path(folder) / c / "summary.json").is_file()
    }


def folder_summaries(folder: Path, fresh: dict[str, dict]) -> dict[str, dict]:
    """Every controller's summary in a formation folder (``folder/<controller>/summary.json``), the ``fresh``
    ones replacing what was there, string roster first: a run that adds controllers to a folder draws them all."""
    from repro import registry

    found = {**controller_summaries(folder), **fresh}
    order = [c for c in registry.string_controllers() if c in found]
    return {c: found[c] for c in order + [c for c in registry.REGISTRY if c in found and c not in order]}


def cost_vs_robots(
    controller: str, env_cfg: EnvConfig, sizes=(2, 5, 10, 20, 35, 50), duration_s: float = 5.0
) -> list[dict]:
    """Per control step: wall time (physics + all controllers) and controller time per follower, for
    grids of 5 columns (a pair for 2 robots) with ``sizes`` robots. One process, one thread."""
    from repro.experiments.summary import WARMUP_STEPS

    run_formation(controller, env_cfg, column(2, duration_s=1.0), source="warm-up")  # first-scene costs excluded
    rows = []
    for n in sizes:
        if n <= 5:
            f = column(n, duration_s=duration_s)
        else:
            cols = 5
            f = grid(int(np.ceil(n / cols)), cols, duration_s=duration_s)
            keep = f.robots[:n]
            f = FormationConfig.model_validate(
                {
                    **f.model_dump(),
                    "robots": keep,
                    "edges": [e.model_dump() for e in f.edges if e.follower in keep],
                    "initial_poses": {k: v.model_dump() for k, v in f.initial_poses.items() if k in keep},
                }
            )
        (trace,), _, tm = run_formation(controller, env_cfg, f, source=f"{n} robots")
        lat = np.concatenate([trace.latency_ns[x][WARMUP_STEPS:] for x in trace.followers]) / 1e3
        rows.append(
            {
                "robots": n,
                "followers": n - 1,
                "wall_per_control_step_ms": tm["wall_per_control_step_ms"],
                "controller_per_follower_us": float(np.median(lat)),
                "realtime_factor": 100.0 / tm["wall_per_control_step_ms"],
            }
        )
    return rows


def cost_table_md(rows: list[dict]) -> str:
    """The cost-per-step table of :func:`cost_vs_robots` as markdown."""
    return (
        "| robots | wall per control step [ms] | controller per follower p50 [µs] | real-time factor "
        "|\n|---|---|---|---|\n"
        + "".join(
            f"| {r['robots']} | {r['wall_per_control_step_ms']:.2f} | {r['controller_per_follower_us']:.0f} | "
            f"{r['realtime_factor']:.1f}x |\n"
            for r in rows
        )
    )
