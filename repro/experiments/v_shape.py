"""Fig. 7: the V shape with five robots on a leader->follower tree.

Each follower runs its own copy of the controller and sees only its own leader. Metrics:
time to form = first time all distance errors are < 0.1 m; time to settle = first time after
which every distance error stays < 0.05 m and every angle error < 2 deg to the end.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from repro.config import EnvConfig, FormationConfig
from repro.control.factory import make_controller
from repro.envs.formation import FormationEnv
from repro.experiments.summary import summarize, timing
from repro.rollout import Trace, rollout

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
                checkpoint: Path | None = None, source: str = "formation", leader_motion=None,
                make=None) -> tuple[Trace, dict, dict]:
    """One episode of ``formation``, every follower driven by its own ``controller`` (the registry's; or,
    with ``make``, by ``make(topology)`` for each follower: a candidate under tuning)."""
    cfg = env_cfg.model_copy(update={"task": env_cfg.task.model_copy(update={"terminate_on_bounds": False})})
    env = FormationEnv(cfg, formation, source, leader_motion=leader_motion)
    ctrls = [make(env.topology[f]) if make else make_controller(controller, cfg, checkpoint, topology=env.topology[f])
             for f in env.follower_names]
    trace = rollout(env, ctrls, seed, experiment="v-shape", name=controller)
    trace.meta["formation"] = formation.name
    fs = trace.followers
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
    return trace, summary, timing([trace])
