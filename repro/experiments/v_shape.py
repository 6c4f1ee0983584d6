"""Fig. 7: the V shape with five robots on a leader->follower tree.

Each follower runs its own copy of the controller and sees only its own leader. Metrics:
time to form = first time all distance errors are < 0.1 m; time to settle = first time after
which every distance error stays < 0.05 m and every angle error < 2 deg to the end.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from repro.config import EnvConfig, FormationConfig
from repro.control.factory import make_controller
from repro.envs import task as T
from repro.envs.formation import FormationRunner
from repro.experiments.summary import summarize
from repro.experiments.trace import Trace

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


def run_v_shape(controller: str, env_cfg: EnvConfig, formation: FormationConfig, seed: int = 0,
                checkpoint: Path | None = None, source: str = "formation") -> tuple[Trace, dict]:
    cfg = env_cfg.model_copy(update={"task": env_cfg.task.model_copy(update={"terminate_on_bounds": False})})
    runner = FormationRunner(cfg, formation, source)
    ctrls = {f: make_controller(controller, cfg, checkpoint) for f in runner.followers}
    obs = runner.reset(seed)
    for c in ctrls.values():
        c.reset()
    fs, world = runner.followers, runner.world
    poses, wheels, times = [world.poses()], [world.wheel_angles()], [0.0]
    rel0 = runner.relative(poses[0])
    rel = {f: [rel0[f]] for f in fs}
    dist = {f: [T.distance_error(rel0[f], runner.desired[f])] for f in fs}
    ang = {f: [T.angle_error(rel0[f], runner.desired[f])] for f in fs}
    ach = {f: [world.body_twists()[runner.index[f]]] for f in fs}
    cmds, lat = {f: [] for f in fs}, {f: [] for f in fs}
    for _ in range(runner.max_steps):
        actions = {}
        for f in fs:
            t0 = time.perf_counter_ns()
            actions[f] = ctrls[f].act(obs[f])
            lat[f].append(time.perf_counter_ns() - t0)
        obs, info = runner.step(actions)
        times.append(info["time"])
        poses.append(info["poses"])
        wheels.append(world.wheel_angles())
        tw = world.body_twists()
        for f in fs:
            rel[f].append(info["relative_pose"][f])
            dist[f].append(info["distance_error"][f])
            ang[f].append(info["angle_error"][f])
            cmds[f].append(info["follower_command"][f])
            ach[f].append(tw[runner.index[f]])
    arr = lambda d: {k: np.array(v) for k, v in d.items()}  # noqa: E731
    trace = Trace("v-shape", controller, seed, runner.names, {e.follower: e.leader for e in runner.edges},
                  runner.desired, np.array(times), np.array(poses), np.array(wheels), arr(rel), arr(dist), arr(ang),
                  arr(cmds), arr(ach), {f: np.array(v, dtype=np.int64) for f, v in lat.items()},
                  ["scripted"] * len(times), {"formation": formation.name})
    t = trace.times
    all_d = np.stack([trace.distance_error[f] for f in fs])
    all_a = np.rad2deg(np.stack([trace.angle_error[f] for f in fs]))
    formed = first_time(t, np.all(all_d < FORM_DISTANCE_M, 0), hold=False)
    settled = first_time(t, np.all(all_d < SETTLE_DISTANCE_M, 0) & np.all(all_a < SETTLE_ANGLE_DEG, 0), hold=True)
    per = {f: {"distance_error_final_m": float(trace.distance_error[f][-1]),
               "angle_error_final_deg": float(np.rad2deg(trace.angle_error[f][-1])),
               "distance_error_mean_m": float(trace.distance_error[f].mean())} for f in fs}
    summary = summarize([trace], "v-shape", controller, {"env": cfg.model_dump(), "formation": formation.model_dump()},
                        {"time_to_form_s": formed, "time_to_settle_s": settled, "per_follower": per,
                         "duration_s": formation.duration_s})
    trace.meta.update({"time_to_form_s": formed, "time_to_settle_s": settled})
    return trace, summary
