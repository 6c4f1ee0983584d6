"""Fig. 7: the V shape with five robots on a leader->follower tree.

Each follower runs its own copy of the controller and sees only its own leader. Metrics:
time to form = first time all distance errors are < 0.1 m; time to settle = first time after
which every distance error stays < 0.05 m and every angle error < 2 deg to the end.
"""

from __future__ import annotations

from pathlib import Path

from repro.config import EnvConfig, FormationConfig
from repro.experiments.formation import FORM_DISTANCE_M, SETTLE_ANGLE_DEG, SETTLE_DISTANCE_M, first_time, run_formation  # noqa: F401
from repro.experiments.summary import summarize, timing
from repro.rollout import Trace


def run_v_shape(
    controller: str,
    env_cfg: EnvConfig,
    formation: FormationConfig,
    seed: int = 0,
    checkpoint: Path | None = None,
    source: str = "formation",
    leader_motion=None,
    make=None,
) -> tuple[Trace, dict, dict]:
    """Fig. 7: one episode of ``formation`` (:func:`repro.experiments.formation.run_formation` with one episode), every
    follower driven by its own ``controller`` (the registry's; or, with ``make``, by ``make(topology)`` for each
    follower: a candidate under tuning), summarised with the V's metrics: when it formed and when it settled."""
    (trace,), fs, _tm = run_formation(controller, env_cfg, formation, seed, checkpoint, source, leader_motion, 1, make)
    trace.experiment = "v-shape"
    summary = summarize(
        [trace],
        "v-shape",
        controller,
        fs["config"],
        {k: fs[k] for k in ("time_to_form_s", "time_to_settle_s", "per_follower", "duration_s")},
    )
    return trace, summary, timing([trace])
