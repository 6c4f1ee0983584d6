"""``repro tune observer``: the one documented tuning of ``pid_observer`` (``configs/pid/observer.yaml``).

Procedure (fixed before any evaluation): a grid over the PID's proportional gain and the filter's
acceleration density (the yaw density follows it), integral gain 0.5; each point runs the Fig. 8
protocol at two leader speeds, 0.8 and 1.5 m/s, on **tuning seeds 1000-1004**, which no evaluation
uses (Fig. 8/9, the sweeps and the checks use seeds from 0). The score is the mean distance error
plus 0.01 m per degree of mean heading error, averaged over the two speeds; the lowest score wins.
The result and the whole grid are written into the config's ``tuning`` field (provenance).
"""

from __future__ import annotations

import itertools
import time
from pathlib import Path
from typing import Any

import numpy as np

from repro.config import EnvConfig, ObserverPIDConfig, read_yaml
from repro.io import ReproError, atomic_write_text, git_commit

TUNING_SEEDS = (1000, 1001, 1002, 1003, 1004)
SPEEDS = (0.8, 1.5)
KP = (1.0, 2.0, 3.0, 4.0)
ACCEL_PSD = (0.03, 0.1, 0.3, 1.0, 3.0)
KI = 0.5
DEG_WEIGHT = 0.01  # m per degree


def score(env_cfg: EnvConfig, cfg: ObserverPIDConfig, seeds=TUNING_SEEDS, speeds=SPEEDS) -> tuple[float, float, float]:
    """(score, mean distance error m, mean heading error deg) of one observer config."""
    from repro.control.factory import make_observer

    return _score(env_cfg, lambda: make_observer(env_cfg, cfg), [env_cfg], seeds, speeds)


def _score(env_cfg: EnvConfig, make, conditions, seeds, speeds) -> tuple[float, float, float]:
    """(score, mean distance error m, mean heading error deg) of the controllers ``make()`` builds, over every run
    condition x speed x seed (the controller is built from ``env_cfg``, the nominal figures, whatever the run meets)."""
    from repro.control.base import SafeController
    from repro.envs import task as T
    from repro.experiments.random_motion import random_motion_env
    from repro.rollout import rollout

    d, a = [], []
    for run_cfg in conditions:
        for v in speeds:
            env = random_motion_env(run_cfg, v)
            ctrl = SafeController(make(), T.normalize_action([0.0, 0.0, 0.0], env_cfg.robot))
            for s in seeds:
                tr = rollout(env, ctrl, s)
                d.append(tr.distance_error["follower"].mean())
                a.append(np.rad2deg(tr.angle_error["follower"].mean()))
    dist, ang = float(np.mean(d)), float(np.mean(a))
    return dist + DEG_WEIGHT * ang, dist, ang


def candidate(kp: float, psd: float) -> ObserverPIDConfig:
    axis = {"kp": kp, "ki": KI, "kd": 0.0}
    return ObserverPIDConfig.model_validate(
        {"x": axis, "y": axis, "z": axis, "observer": {"accel_psd": psd, "yaw_accel_psd": psd, "feedforward": 1.0}}
    )


def tune(env_cfg: EnvConfig, progress=None) -> tuple[ObserverPIDConfig, list[dict]]:
    grid = []
    for kp, psd in itertools.product(KP, ACCEL_PSD):
        sc, dist, ang = score(env_cfg, candidate(kp, psd))
        grid.append(
            {
                "kp": kp,
                "accel_psd": psd,
                "score": round(sc, 5),
                "distance_m": round(dist, 5),
                "angle_deg": round(ang, 4),
            }
        )
        if progress:
            progress()
    best = min(grid, key=lambda g: g["score"])
    return candidate(best["kp"], best["accel_psd"]), grid


def write_config(path, cfg: ObserverPIDConfig, grid: list[dict], wall_s: float) -> None:
    import yaml

    best = min(grid, key=lambda g: g["score"])
    doc = cfg.model_dump()
    doc["tuning"] = {
        "procedure": "repro tune observer (repro/experiments/tune_observer.py): grid kp x accel_psd, ki 0.5, "
        f"speeds {list(SPEEDS)} m/s, tuning seeds {list(TUNING_SEEDS)} (no evaluation uses them), "
        f"score = mean distance error + {DEG_WEIGHT} m/deg x mean heading error",
        "best": dict(best),
        "grid": grid,
        "git_commit": git_commit(),
        "wall_time_s": round(wall_s, 1),
        "command": "repro tune observer",
    }
    head = (
        "# A reference, not a paper controller: pid_observer (repro/control/observer.py), a PID on the\n"
        "# delay-compensated error plus the Kalman-estimated slot velocity as feedforward.\n"
        "# Written by `repro tune observer`; the procedure and the whole grid are under `tuning`.\n"
    )
    atomic_write_text(path, head + yaml.safe_dump(doc, sort_keys=False, width=120))


def run(env_cfg: EnvConfig, path, progress=None) -> dict:
    t0 = time.perf_counter()
    cfg, grid = tune(env_cfg, progress)
    write_config(path, cfg, grid, time.perf_counter() - t0)
    read_yaml(path)  # what was written parses
    return min(grid, key=lambda g: g["score"])


# ----------------------------------------------------------------------------- pid_observer_adaptive
# The adaptive observer keeps pid_observer's gains and densities (tuned above) and adds choices of its own: how fast
# the bank forgets (the per-period decay of the accumulated log-likelihoods; 0.99 of 0.9-1.0 in the first tuning,
# 0.9.0), how far it softens the PID under its noisiest hypothesis (noise_gain_scale) and how far another hypothesis
# must lead before it switches (switch_margin), and how far the nominal hypothesis leads at an episode start
# (prior_nats). They are tuned once over the ranges it is built for -- every delay at
# the nominal noise, and the noise range at the nominal delay -- on the same tuning seeds, with the same score.
FORGETTING = (0.99,)
NOISE_GAIN_SCALE = (1.0, 0.7, 0.5, 0.35, 0.25)
SWITCH_MARGIN = (0.0, 2.0)
# the nominal hypothesis' lead at an episode start (0.11.0): the bank's wrong picks fall in an episode's first
# periods, before the likelihoods separate, but a lead also delays finding a long delay
PRIOR_NATS = (0.0, 3.0)
# what scores the hypotheses (0.13.0): the innovation likelihood, or the error in predicting each measurement 2 or 3
# periods ahead (a leader's manoeuvre makes every filter's innovations large, and a large sigma explains them best;
# the filter that predicts best is the fast one there, and the smooth one under a noisy sensor)
EVIDENCE = (("likelihood", 2), ("prediction", 2), ("prediction", 3))
# a second stage, over the first stage's winner (0.15.0): how many scored periods at each episode start the bank acts on
# the nominal sigma hypothesis (an episode's start-up correction makes every filter's prediction misses large, and the
# noisiest, smoothest hypothesis explains them best, so without the hold the bank softens its gains just then)
NOISE_HOLD_PERIODS = (0, 5, 10, 15, 20)
# a third stage, over the second stage's winner (0.18.0): the blend toward a plain PID on the raw error (``bank.blend``,
# repro.control.adaptive_observer.RawPIDBlend), none or each of this grid; its ramps (sigma 0.01 -> 0.04 m, loss
# 0.2 -> 0.45) are fixed. Scored on the conditions above plus two packet-loss rates at the nominal delay: without them
# its loss schedule would have nothing to act on
BLEND_WINDOW = (50, 100)
BLEND_MIN_NOISE_SAMPLES = (2, 10)
BLEND_WEIGHT_AT_NOISE_HIGH = (0.0, 0.5)
BLEND_WEIGHT_AT_LOSS_HIGH = (0.5, 1.0)
TUNE_LOSSES = (0.3, 0.5)
BLEND_GRID = [None] + [
    {"window": w, "min_noise_samples": m, "weight_at_noise_high": n, "weight_at_loss_high": lo}
    for w, m, n, lo in itertools.product(
        BLEND_WINDOW, BLEND_MIN_NOISE_SAMPLES, BLEND_WEIGHT_AT_NOISE_HIGH, BLEND_WEIGHT_AT_LOSS_HIGH
    )
]
ADAPTIVE_GRID_SIZE = (
    len(FORGETTING) * len(NOISE_GAIN_SCALE) * len(SWITCH_MARGIN) * len(PRIOR_NATS) * len(EVIDENCE)
    + len(NOISE_HOLD_PERIODS)
    - 1
    + len(BLEND_GRID)
)
TUNE_DELAYS = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5)
TUNE_NOISES = (0.0, 0.025, 0.05)  # [m], at the nominal delay; sigma rad = sigma m, as in the sweep


def tune_conditions(env_cfg: EnvConfig, losses: bool = False) -> list[EnvConfig]:
    """The tuning conditions; ``losses``: also ``TUNE_LOSSES`` (the blend's stage)."""
    from repro.sim.condition import with_condition

    return (
        [with_condition(env_cfg, delay_s=x) for x in TUNE_DELAYS]
        + [with_condition(env_cfg, noise_m=x) for x in TUNE_NOISES]
        + ([with_condition(env_cfg, packet_loss=x) for x in TUNE_LOSSES] if losses else [])
    )


def score_adaptive(
    env_cfg: EnvConfig, cfg, seeds=TUNING_SEEDS, speeds=SPEEDS, losses: bool = False
) -> tuple[float, float, float]:
    """(score, mean distance error m, mean heading error deg) of one adaptive config over the conditions it is built
    for: the env runs each condition, the controller is built from ``env_cfg`` (the nominal figures)."""
    from repro.control.factory import make_adaptive_observer

    return _score(
        env_cfg, lambda: make_adaptive_observer(env_cfg, cfg), tune_conditions(env_cfg, losses), seeds, speeds
    )


def _score_point(args) -> dict:
    env_doc, doc, point, losses = args
    from repro.config import AdaptiveObserverPIDConfig

    sc, dist, ang = score_adaptive(
        EnvConfig.model_validate(env_doc), AdaptiveObserverPIDConfig.model_validate(doc), losses=losses
    )
    return {**point, "score": round(sc, 5), "distance_m": round(dist, 5), "angle_deg": round(ang, 4)}


def run_adaptive(env_cfg: EnvConfig, path, progress=None, workers: int = 2, blend_only: bool = False) -> dict:
    """Tune the adaptive observer's bank settings; rewrite ``path`` with the winner and the grid (provenance).
    ``blend_only``: keep the bank settings and the first two stages' grids recorded in ``path`` and run stage 3 only."""
    import multiprocessing as mp

    import yaml

    from repro.config import RawPIDBlendConfig, load_adaptive_observer_config

    t0 = time.perf_counter()
    base = load_adaptive_observer_config(path)
    points = [
        {
            "evidence": e,
            "evidence_horizon": h,
            "forgetting": f,
            "noise_gain_scale": g,
            "switch_margin": m,
            "prior_nats": p,
            "noise_hold_periods": 0,
        }
        for (e, h), f, g, m, p in itertools.product(EVIDENCE, FORGETTING, NOISE_GAIN_SCALE, SWITCH_MARGIN, PRIOR_NATS)
    ]

    def scored(pool, pts: list[dict], losses: bool = False) -> list[dict]:
        """Each bank setting of ``pts`` over the tuning conditions, in order (one progress tick per row)."""
        jobs = []
        for pt in pts:
            doc = base.model_dump()
            doc["bank"].update(pt)
            doc.pop("tuning", None)
            jobs.append((env_cfg.model_dump(), doc, pt, losses))
        rows = []
        for row in pool.imap(_score_point, jobs):
            rows.append(row)
            if progress:
                progress()
        return rows

    blend_defaults = RawPIDBlendConfig().model_dump()
    recorded = base.tuning or {}
    if blend_only and not ("grid" in recorded and "stage2" in recorded):
        raise ReproError(f"{path}: --blend-only needs the first two stages recorded under tuning (grid, stage2)")
    with mp.get_context("spawn").Pool(max(1, workers)) as pool:  # every point is independent and deterministic
        if blend_only:
            grid, stage2 = recorded["grid"], recorded["stage2"]
        else:
            grid = scored(pool, points)
            first = {k: min(grid, key=lambda g: g["score"])[k] for k in points[0]}
            stage2 = scored(pool, [{**first, "noise_hold_periods": n} for n in NOISE_HOLD_PERIODS[1:]])
        best = min(grid + stage2, key=lambda g: g["score"])
        settings = {k: best[k] for k in points[0]}
        stage3 = scored(
            pool,
            [{**settings, "blend": None if b is None else {**blend_defaults, **b}} for b in BLEND_GRID],
            losses=True,
        )
    best3 = min(stage3, key=lambda g: g["score"])
    doc = base.model_dump()
    doc["bank"].update({**settings, "blend": best3["blend"]})
    doc["tuning"] = {
        "procedure": "repro tune observer-adaptive (repro/experiments/tune_observer.py): grid over the bank's evidence "
        "(likelihood, or prediction 2 or 3 periods ahead) x forgetting x noise gain scale x switch margin x "
        "nominal prior, then (stage 2, over the winner) the periods the nominal sigma is held at an episode "
        f"start {list(NOISE_HOLD_PERIODS)}; gains and densities from pid_observer; conditions: delays "
        f"{list(TUNE_DELAYS)} s at the nominal noise and noises {list(TUNE_NOISES)} m at the nominal delay, "
        f"x speeds {list(SPEEDS)} m/s, tuning seeds {list(TUNING_SEEDS)} (no evaluation uses them), "
        f"score = mean distance error + {DEG_WEIGHT} m/deg x mean heading error; then (stage 3, over the "
        f"winner, the same conditions plus packet losses {list(TUNE_LOSSES)}) no blend toward a raw PID, or "
        f"one of window {list(BLEND_WINDOW)} x min noise samples {list(BLEND_MIN_NOISE_SAMPLES)} x observer "
        f"weight at high noise {list(BLEND_WEIGHT_AT_NOISE_HIGH)} x at high loss {list(BLEND_WEIGHT_AT_LOSS_HIGH)}",
        "best": dict(best),
        "grid": grid,
        "stage2": stage2,
        "stage3": stage3,
        "best_stage3": dict(best3),
        "git_commit": git_commit(),
        "wall_time_s": round(time.perf_counter() - t0, 1),
        "command": "repro tune observer-adaptive" + (" --blend-only" if blend_only else ""),
    }
    head = (
        "# A reference, not a paper controller: pid_observer_adaptive (repro/control/adaptive_observer.py), the\n"
        "# observer-PID over a bank of (delay, sensor sigma) hypotheses, each scored every period (MMAE).\n"
        "# Built from the nominal config plus the ranges under `bank` (the training ranges of\n"
        "# configs/env_randomized.yaml); never told the run's condition. Gains and filter densities are\n"
        "# pid_observer's; the bank's settings are tuned by `repro tune observer-adaptive` (grid under `tuning`).\n"
    )
    atomic_write_text(path, head + yaml.safe_dump(doc, sort_keys=False, width=120))
    load_adaptive_observer_config(path)  # what was written parses
    return best3


# ----------------------------------------------------------------------------- stage 4 (0.19.0, issue 39)
# the bank's evidence memory and the blend's outage ramp, on the stage-3 conditions plus time-varying links: a delay
# step up and one down at t = 10 s, loss bursts and jitter (the sweep's network axes use other values and other seeds)
NETWORK_FORGETTING = (0.99, 0.97, 0.95, 0.92, 0.9, 0.85, 0.8)
NETWORK_OUTAGE = (None, (1, 5, 0.3), (2, 10, 0.0))  # (outage_low, outage_high, weight_at_outage_high); None: off
NETWORK_GRID_SIZE = len(NETWORK_FORGETTING) * len(NETWORK_OUTAGE)
# the choice is the lowest score, as in stages 1-3. A shorter memory makes the bank flicker between neighbouring delay
# hypotheses (measured: at a constant 0.3 s it acts on the true one in 73 % of the second half's periods at 0.8, 96 %
# at 0.95, 100 % at 0.99), which the score does not see: the error it costs is in the score


# stage 5 (0.21.0, issue 39): the filters' motion model. Through an outage of seconds a straight-line prediction sends
# the follower down the tangent of the circle that a turning leader swings its slot round (measured on the evaluation
# seeds that found it: at 30 % loss in bursts of factor 3, a 3.0 s outage in a rotational episode took the error from
# 0.1 to 2.7 m, docs/probes/burst_outage_probe.py); with the turn, the forgetting is chosen again
MOTION_MODELS = ("constant_velocity", "coordinated_turn")
MOTION_FORGETTING = (0.8, 0.9, 0.95, 0.99)
MOTION_GRID_SIZE = len(MOTION_MODELS) * len(MOTION_FORGETTING)


# stage 6 (0.24.0, issue 39): the blend's start-up hold. Until a second packet has arrived no relative motion has been
# measured, so the raw PID's repeated error carries none; through an outage right after the first packet it drove the
# follower on past its slot (the committed sweep's burst_len 3 point, episode 7; docs/probes/outage_probe.py). Holding
# the slot for the whole episode scored 0.1042 against 0.0870 there (measured with that probe): after the start the
# repeated error is a velocity extrapolation that usually pays
STARTUP_HOLD = (0, 2, 3, 5)  # hold_slot_until_packets; 0: off
STARTUP_GRID_SIZE = len(STARTUP_HOLD)


# stage 7 (0.25.0, issue 39): the sigma's memory and a gain schedule on the delay. With no delay the bank, on half a
# second of memory, read a leader's manoeuvre as sensor noise and acted on its softest gains (seeds 1000-1002: its
# noisiest sigma in 42-85 % of periods, docs/probes/delay0_probe.py); a slower sigma alone fixed that and cost at the
# long delays, where the noise hypothesis had doubled as a delay gain schedule. So the two are tuned together.
# Measured in 0.25.0 and not adopted: on fresh motions it left the point with no delay unchanged (docs/diagnosis.md)
SCHEDULE_NOISE_FORGETTING = (None, 0.9, 0.95, 0.97)  # None: the bank's own forgetting (off)
SCHEDULE_DELAY_GAIN = (1.0, 0.8, 0.7, 0.5)  # kp and ki at the longest delay hypothesis, as a factor; 1: off
SCHEDULE_GRID_SIZE = len(SCHEDULE_NOISE_FORGETTING) * len(SCHEDULE_DELAY_GAIN)


# stage 8 (0.26.0, issue 39): a dwell on the acted-on delay. With no delay, at a leader's abrupt change of motion (the
# random motions' mixed segments, every 5 s) the bank on half a second of memory acted on its longest delay hypothesis
# for up to a second, flipping between it and none, and lost the slot by up to 0.5 m where pid_observer kept it within
# 0.05 m (the committed sweep's delay_s 0 point, episode 7 at t = 15-17 s; docs/diagnosis.md)
DELAY_DWELL = (0, 2, 3, 5, 8)  # delay_dwell_periods; 0: off
DWELL_GRID_SIZE = len(DELAY_DWELL)


NETWORK_STEP_S, NETWORK_BURST_LEN, NETWORK_JITTER_S = 0.35, 5.0, 0.07  # stage 4's time-varying conditions


def network_conditions(env_cfg: EnvConfig) -> list[EnvConfig]:
    from repro.sim.condition import with_condition, with_link

    return [
        *tune_conditions(env_cfg, losses=True),
        with_link(env_cfg, delay_step=(10.0, NETWORK_STEP_S)),
        with_link(with_condition(env_cfg, delay_s=NETWORK_STEP_S), delay_step=(10.0, env_cfg.sensing.delay_s)),
        with_link(with_condition(env_cfg, packet_loss=0.3), burst_len=NETWORK_BURST_LEN),
        with_link(env_cfg, jitter_s=NETWORK_JITTER_S),
    ]


def network_condition_names(env_cfg: EnvConfig) -> list[str]:
    """:func:`network_conditions`' labels, in order ("delay 0", ..., "jitter 0.07 s"), for the probes' tables."""
    d = env_cfg.sensing.delay_s
    return [
        *(f"delay {x:g}" for x in TUNE_DELAYS),
        *(f"noise {x:g}" for x in TUNE_NOISES),
        *(f"loss {x:g}" for x in TUNE_LOSSES),
        f"step up {d:g} -> {NETWORK_STEP_S:g} s",
        f"step down {NETWORK_STEP_S:g} -> {d:g} s",
        f"bursts of {NETWORK_BURST_LEN:g}",
        f"jitter {NETWORK_JITTER_S:g} s",
    ]


def _score_network_point(args) -> dict:
    env_doc, doc, point = args
    from repro.config import AdaptiveObserverPIDConfig
    from repro.control.factory import make_adaptive_observer

    env_cfg, cfg = EnvConfig.model_validate(env_doc), AdaptiveObserverPIDConfig.model_validate(doc)
    sc, dist, ang = _score(
        env_cfg, lambda: make_adaptive_observer(env_cfg, cfg), network_conditions(env_cfg), TUNING_SEEDS, SPEEDS
    )
    return {**point, "score": round(sc, 5), "distance_m": round(dist, 5), "angle_deg": round(ang, 4)}


def _apply_network_point(doc: dict, pt: dict) -> None:
    """A stage-4 point (forgetting, outage ramp) written into an adaptive observer config document."""
    doc["bank"]["forgetting"] = pt["forgetting"]
    if pt["outage"] is not None:
        lo, hi, w = pt["outage"]
        doc["bank"]["blend"].update({"outage_low": lo, "outage_high": hi, "weight_at_outage_high": w})


def _apply_motion_point(doc: dict, pt: dict) -> None:
    """A stage-5 point (motion model, forgetting) written into an adaptive observer config document."""
    doc["bank"]["motion_model"] = pt["motion_model"]
    doc["bank"]["forgetting"] = pt["forgetting"]


def run_network_stage(env_cfg: EnvConfig, path, progress=None, workers: int = 2) -> dict:
    """Stage 4: over the recorded stages' winner, the bank's forgetting x the blend's outage ramp on the stage-3
    conditions plus a delay step up and down, loss bursts and jitter (tuning seeds); rewrite ``path`` with the winner
    and the grid under ``tuning.stage4``, the earlier stages as recorded."""
    points: list[dict[str, Any]] = [
        {"forgetting": f, "outage": None if o is None else list(o)} for f in NETWORK_FORGETTING for o in NETWORK_OUTAGE
    ]
    procedure = (
        "repro tune observer-adaptive --network-only (0.19.0, issue 39): over the recorded "
        f"winner, the bank's forgetting {list(NETWORK_FORGETTING)} x the blend's outage ramp {list(NETWORK_OUTAGE)} "
        "(packets lost in a row: from 1 at outage_low to weight_at_outage_high at outage_high; None: off), on "
        "stage 3's conditions plus a delay step 0.1 -> 0.35 s and 0.35 -> 0.1 s at t = 10 s, bursts (factor 5) at "
        f"30 % loss and 0.07 s of jitter, x speeds {list(SPEEDS)} m/s, tuning seeds {list(TUNING_SEEDS)}; the choice: "
        "the lowest score"
    )
    return _run_network_grid(
        env_cfg, path, 4, "best_stage3", points, _apply_network_point, procedure, progress, workers
    )


def _apply_startup_point(doc: dict, pt: dict) -> None:
    """A stage-6 point (the start-up hold) written into an adaptive observer config document."""
    doc["bank"]["blend"]["hold_slot_until_packets"] = pt["hold_slot_until_packets"]


def run_startup_stage(env_cfg: EnvConfig, path, progress=None, workers: int = 2) -> dict:
    """Stage 6 (issue 39): over the recorded stage-5 winner, the blend's start-up hold (the packets until which a
    lost packet's raw PID holds the last measured slot), on stage 4's conditions and tuning seeds; rewrite ``path``
    with the winner and the grid under ``tuning.stage6``, the earlier stages as recorded."""
    points: list[dict[str, Any]] = [{"hold_slot_until_packets": n} for n in STARTUP_HOLD]
    procedure = (
        "repro tune observer-adaptive --startup-only (0.24.0, issue 39): over the recorded stage-5 winner, the blend's "
        f"start-up hold {list(STARTUP_HOLD)} (until that many packets have arrived, a lost packet's raw PID holds the "
        "last measured slot seen from the odometry pose instead of repeating the last error; 0: off), on stage 4's "
        f"conditions, x speeds {list(SPEEDS)} m/s, tuning seeds {list(TUNING_SEEDS)}; the choice: the lowest score"
    )
    return _run_network_grid(
        env_cfg, path, 6, "best_stage5", points, _apply_startup_point, procedure, progress, workers
    )


def _apply_schedule_point(doc: dict, pt: dict) -> None:
    """A stage-7 point (the sigma's forgetting, the delay gain schedule) written into an adaptive observer config."""
    doc["bank"]["noise_forgetting"] = pt["noise_forgetting"]
    doc["bank"]["delay_gain_scale"] = pt["delay_gain_scale"]


def run_schedule_stage(env_cfg: EnvConfig, path, progress=None, workers: int = 2) -> dict:
    """Stage 7 (issue 39): over the recorded stage-6 winner, the forgetting of the evidence that chooses the sigma
    hypothesis x a gain schedule on the acted-on delay, on stage 4's conditions and tuning seeds; rewrite ``path``
    with the winner and the grid under ``tuning.stage7``, the earlier stages as recorded."""
    points: list[dict[str, Any]] = [
        {"noise_forgetting": f, "delay_gain_scale": g} for f in SCHEDULE_NOISE_FORGETTING for g in SCHEDULE_DELAY_GAIN
    ]
    procedure = (
        "repro tune observer-adaptive --schedule-only (0.25.0, issue 39): over the recorded stage-6 winner, the "
        f"forgetting of the sigma hypothesis' evidence {list(SCHEDULE_NOISE_FORGETTING)} (summed over the delays; the "
        "delay within it on the bank's own forgetting; None: one forgetting) x the PID's kp and ki at the longest "
        f"delay hypothesis {list(SCHEDULE_DELAY_GAIN)} (geometric in the acted-on delay; 1: off), on stage 4's "
        f"conditions, x speeds {list(SPEEDS)} m/s, tuning seeds {list(TUNING_SEEDS)}; the choice: the lowest score"
    )
    return _run_network_grid(
        env_cfg, path, 7, "best_stage6", points, _apply_schedule_point, procedure, progress, workers
    )


def run_dwell_stage(env_cfg: EnvConfig, path, progress=None, workers: int = 2) -> dict:
    """Stage 8 (issue 39): over the recorded stage-6 winner, the periods a new delay must be the bank's choice before
    it is acted on, on stage 4's conditions and tuning seeds; rewrite ``path`` with the winner and the grid under
    ``tuning.stage8``, the earlier stages as recorded."""
    points: list[dict[str, Any]] = [{"delay_dwell_periods": n} for n in DELAY_DWELL]
    procedure = (
        "repro tune observer-adaptive --dwell-only (0.26.0, issue 39): over the recorded stage-6 winner, the periods "
        f"{list(DELAY_DWELL)} that another delay must be the bank's choice in a row before the acted-on delay changes "
        f"(0: at once), on stage 4's conditions, x speeds {list(SPEEDS)} m/s, tuning seeds {list(TUNING_SEEDS)}; the "
        "choice: the lowest score"
    )
    return _run_network_grid(env_cfg, path, 8, "best_stage6", points, _apply_dwell_point, procedure, progress, workers)


def _apply_dwell_point(doc: dict, pt: dict) -> None:
    """A stage-8 point (the delay dwell) written into an adaptive observer config."""
    doc["bank"]["delay_dwell_periods"] = pt["delay_dwell_periods"]


def run_motion_stage(env_cfg: EnvConfig, path, progress=None, workers: int = 2) -> dict:
    """Stage 5 (issue 39): over the recorded stage-4 winner, the filters' motion model (a straight line or a
    coordinated turn) x the bank's forgetting, on stage 4's conditions and tuning seeds; rewrite ``path`` with the
    winner and the grid under ``tuning.stage5``, the earlier stages as recorded."""
    points: list[dict[str, Any]] = [
        {"motion_model": m, "forgetting": f} for m in MOTION_MODELS for f in MOTION_FORGETTING
    ]
    procedure = (
        "repro tune observer-adaptive --motion-only (0.21.0, issue 39): over the recorded stage-4 winner, the "
        f"filters' motion model {list(MOTION_MODELS)} x the bank's forgetting {list(MOTION_FORGETTING)}, on stage "
        f"4's conditions, x speeds {list(SPEEDS)} m/s, tuning seeds {list(TUNING_SEEDS)}; the choice: the lowest score"
    )
    return _run_network_grid(env_cfg, path, 5, "best_stage4", points, _apply_motion_point, procedure, progress, workers)


def stage_on_copy(env_cfg: EnvConfig, path, run, stage: int) -> dict:
    """Run a late stage (``run``: e.g. :func:`run_dwell_stage`) on a temporary copy of the config at ``path``, which
    stays as it is; return what the stage recorded under ``tuning`` (its grid, winner, procedure, commit, wall time)."""
    import shutil
    import tempfile

    import yaml

    with tempfile.TemporaryDirectory() as d:
        copy = Path(d) / Path(path).name
        shutil.copy(path, copy)
        run(env_cfg, copy)
        tuning = yaml.safe_load(copy.read_text())["tuning"]
    return {k: v for k, v in tuning.items() if k.endswith(f"stage{stage}")}


def _run_network_grid(
    env_cfg: EnvConfig, path, stage: int, needs: str, points: list[dict], apply, procedure: str, progress, workers: int
) -> dict:
    """Score ``points`` (each written into the recorded config by ``apply``) on the network conditions and tuning
    seeds, keep the lowest score, and rewrite ``path`` with it and the grid under ``tuning.stage<stage>``."""
    import multiprocessing as mp

    import yaml

    from repro.config import load_adaptive_observer_config

    t0 = time.perf_counter()
    base = load_adaptive_observer_config(path)
    flag = {4: "--network-only", 5: "--motion-only", 6: "--startup-only", 7: "--schedule-only", 8: "--dwell-only"}[
        stage
    ]
    if not base.tuning or needs not in base.tuning:
        raise ReproError(f"{path}: {flag} needs the earlier stages recorded under tuning ({needs})")
    if base.bank.blend is None:
        raise ReproError(f"{path}: stage {stage} tunes over the blend of stage 3: the bank needs a blend")

    def doc_of(pt: dict) -> dict:
        doc = base.model_dump()
        doc.pop("tuning", None)
        apply(doc, pt)
        return doc

    jobs = [(env_cfg.model_dump(), doc_of(pt), pt) for pt in points]
    rows = []
    with mp.get_context("spawn").Pool(max(1, workers)) as pool:
        for row in pool.imap(_score_network_point, jobs):
            rows.append(row)
            if progress:
                progress()
    best = min(rows, key=lambda r: r["score"])
    doc = base.model_dump()
    apply(doc, best)
    doc["tuning"] = {
        **(base.tuning or {}),
        f"stage{stage}": rows,
        f"best_stage{stage}": dict(best),
        f"procedure_stage{stage}": procedure,
        f"git_commit_stage{stage}": git_commit(),
        f"wall_time_s_stage{stage}": round(time.perf_counter() - t0, 1),
    }
    head = (
        "# A reference, not a paper controller: pid_observer_adaptive (repro/control/adaptive_observer.py), the\n"
        "# observer-PID over a bank of (delay, sensor sigma) hypotheses, each scored every period (MMAE).\n"
        "# Built from the nominal config plus the ranges under `bank` (the training ranges of\n"
        "# configs/env_randomized.yaml); never told the run's condition. Gains and filter densities are\n"
        "# pid_observer's; the bank's settings are tuned by `repro tune observer-adaptive` (grid under `tuning`).\n"
    )
    atomic_write_text(path, head + yaml.safe_dump(doc, sort_keys=False, width=120))
    load_adaptive_observer_config(path)
    return best
