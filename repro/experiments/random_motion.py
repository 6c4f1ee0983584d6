"""Fig. 8 / 9: two robots, the leader in random motion (SPEC section 2) at a given max speed.

Every controller runs the same ``episodes`` on the same seed list (``seed, seed+1, ...``), so
each sees the same leader modes, speeds and start poses. The follower's slot is directly
behind the leader (bearing 0, r = 2 m, theta = 0). Episodes run their full length: leaving
the bounds does not end them (it is counted in ``lost_leader_episodes``).
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from repro import registry
from repro.config import EnvConfig, eval_env_config
from repro.control.factory import checkpoint_sha1, config_sha1, make_controller
from repro.envs.leader_follower import LeaderFollowerEnv
from repro.experiments.summary import command_stats, summarize, timing
from repro.rollout import Trace, rollout
from repro.sim.condition import fixed_condition, sensing_of


def random_motion_env(env_cfg: EnvConfig, max_speed: float, leader_motion=None) -> LeaderFollowerEnv:
    return LeaderFollowerEnv(
        eval_env_config(env_cfg), max_speed=max_speed, desired_bearing_deg=0.0, leader_motion=leader_motion
    )


def run_random_motion(
    controller: str,
    max_speed: float,
    episodes: int,
    seed: int,
    env_cfg: EnvConfig,
    checkpoint: Path | None = None,
    progress=None,
    leader_motion=None,
    actor_window: int | None = None,
    controller_cfg: EnvConfig | None = None,
    check_critic: bool = True,
) -> tuple[list[Trace], dict, dict]:
    """``episodes`` episodes on seeds ``seed, seed+1, ...``: traces, the deterministic summary, the timing.

    ``env_cfg`` is the condition the env runs; ``controller_cfg`` (default: the same) is what the
    controller is built from -- the nominal figures, in a sweep -- so no controller is told the
    true condition (an ``oracle`` registry entry excepted). The summary records both
    (``condition``, ``controller_assumes``). ``progress``: optional callable, called after each episode."""
    env = random_motion_env(env_cfg, max_speed, leader_motion)
    spec = registry.resolve(controller)  # the one registry visit of this run
    ctrl = make_controller(
        spec, controller_cfg or env_cfg, checkpoint, actor_window, true_cfg=env_cfg, check_critic=check_critic
    )
    built = env_cfg if (controller_cfg is None or spec.oracle) else controller_cfg
    seeds = [seed + i for i in range(episodes)]
    cpu0, t0 = time.process_time(), time.perf_counter()
    traces = []
    for s in seeds:
        traces.append(rollout(env, ctrl, s))
        if progress:
            progress()
    cpu = (time.process_time() - cpu0) / max(time.perf_counter() - t0, 1e-9)
    tk = env_cfg.task
    lost = sum(
        int(np.any(np.abs(t.relative["follower"][:, :2] - t.desired["follower"][:2]) > [tk.bound_x, tk.bound_y]))
        for t in traces
    )
    summary = summarize(
        traces,
        "random-motion",
        controller,
        env_cfg.model_dump(),
        {
            "max_speed": max_speed,
            "lost_leader_episodes": lost,
            "obs_clipped_steps": int(sum(t.meta["obs_clipped_steps"] for t in traces)),
            "checkpoint_sha1": checkpoint_sha1(spec, checkpoint),
            **({"config_sha1": c} if (c := config_sha1(spec)) else {}),  # a classical config (or a residual's base)
            "leader_modes": [t.meta["leader_mode"] for t in traces],
            "per_episode_distance_error_mean_m": [float(t.distance_error["follower"].mean()) for t in traces],
            **phase_errors(traces),
            **command_stats(traces, env_cfg.world.control_hz),
            "condition": fixed_condition(env_cfg, max_speed, 0.0, env_cfg.task.desired_distance),
            "controller_assumes": sensing_of(built),
            **step_metrics(traces, env_cfg),
        },
    )
    return traces, summary, timing(traces, 100.0 * cpu)


PRE_STEP_S, HOLD_S, RECOVERY_FLOOR_M = 5.0, 2.0, 0.1  # the recovery_s definition (docs/robustness.md)


def step_recovery(times: np.ndarray, dist: np.ndarray, t_step: float) -> tuple[float, float | None]:
    """(peak, recovery) of one episode after a delay step at ``t_step``: the largest distance error after the step
    [m], and the time [s] from the step until the error is back below max(0.1 m, 1.5 x its mean over the 5 s before
    the step) and stays there for 2 s (None: not within the episode)."""
    after = times >= t_step - 1e-9
    before = (times >= t_step - PRE_STEP_S - 1e-9) & (times < t_step - 1e-9)
    peak = float(dist[after].max()) if after.any() else float("nan")
    limit = max(RECOVERY_FLOOR_M, 1.5 * float(dist[before].mean())) if before.any() else RECOVERY_FLOOR_M
    t_a, d_a = times[after], dist[after]
    dt = float(np.median(np.diff(times))) if len(times) > 1 else 0.1
    hold = int(round(HOLD_S / dt))
    below = d_a < limit
    for i in range(len(d_a)):
        if i + hold <= len(d_a) and below[i : i + hold].all():
            return peak, float(t_a[i] - t_step)
    return peak, None


def step_metrics(traces: list[Trace], env_cfg: EnvConfig) -> dict:
    """On a run whose delay steps (``sensing.events``), per episode and as medians: ``peak_after_step_m`` and
    ``recovery_s`` (:func:`step_recovery`; a median of None-or-times counts an unrecovered episode as infinite)."""
    steps = [e for e in env_cfg.sensing.events if e.key == "delay_s"]
    if not steps:
        return {}
    t_step = steps[0].t_s
    res = [step_recovery(t.times, t.distance_error["follower"], t_step) for t in traces]
    rec = np.array([np.inf if r is None else r for _, r in res])
    med = float(np.median(rec))
    return {
        "step_at_s": t_step,
        "peak_after_step_m": float(np.median([p for p, _ in res])),
        "recovery_s": med if np.isfinite(med) else None,
        "per_episode_peak_after_step_m": [p for p, _ in res],
        "per_episode_recovery_s": [r for _, r in res],
    }


PHASE_S = 2.0  # the window of the *_first_2s / *_last_2s summary fields


def phase_errors(traces: list[Trace]) -> dict:
    """Mean errors over the first and the last 2 s of the episodes: convergence vs. drift."""
    out = {}
    for name, pick in (
        ("first", lambda t: t.times < t.times[0] + PHASE_S),
        ("last", lambda t: t.times > t.times[-1] - PHASE_S),
    ):
        d = np.concatenate([t.distance_error["follower"][pick(t)] for t in traces])
        a = np.concatenate([t.angle_error["follower"][pick(t)] for t in traces])
        out[f"distance_error_{name}_2s_m"] = float(d.mean())
        out[f"angle_error_{name}_2s_deg"] = float(np.rad2deg(a.mean()))
    return out


def path_env(env_cfg: EnvConfig, leader_motion) -> EnvConfig:
    """With a waypoint path the episode lasts as long as the path (plus 1 s to settle)."""
    if leader_motion is None:
        return env_cfg
    return env_cfg.model_copy(
        update={"task": env_cfg.task.model_copy(update={"episode_s": float(leader_motion.t[-1]) + 1.0})}
    )


CONDITION_LIMITS = {
    "--delay": (0.0, 5.0),
    "--loss": (0.0, 0.99),
    "--noise": (0.0, 1.0),
    "--mass-scale": (0.2, 5.0),
    "--accel-limit-scale": (0.2, 5.0),
}


LINK_LIMITS = {"--jitter": (0.0, 1.0), "--burst": (1.0, 100.0), "--outliers": (0.0, 0.99)}


def condition_configs(
    env_cfg: EnvConfig,
    leader_motion=None,
    delay=None,
    loss=None,
    noise=None,
    mass=None,
    drive=None,
    link: dict | None = None,
) -> tuple[EnvConfig, EnvConfig]:
    """(the condition the env runs, what the controller assumes): ``env_cfg`` (the nominal figures)
    with the given values applied to the env only. An out-of-range value is a one-line ReproError."""
    from repro.io import ReproError
    from repro.sim.condition import with_condition

    for (opt, (lo, hi)), v in zip(CONDITION_LIMITS.items(), (delay, loss, noise, mass, drive), strict=True):
        if v is not None and not (lo <= v <= hi):  # NaN fails too
            raise ReproError(f"{opt}: must lie in [{lo:g}, {hi:g}] (got {v})")
    nominal = path_env(env_cfg, leader_motion)
    link = link or {}
    for opt, key in (("--jitter", "jitter_s"), ("--burst", "burst_len"), ("--outliers", "outlier_share")):
        lo, hi = LINK_LIMITS[opt]
        v = link.get(key)
        if v is not None and not (lo <= v <= hi):
            raise ReproError(f"{opt}: must lie in [{lo:g}, {hi:g}] (got {v})")
    step = link.get("delay_step")
    if step is not None:
        t, s = step
        length = nominal.task.episode_s
        if not (0.0 <= t <= length) or not (0.0 <= s <= 5.0):
            raise ReproError(
                f"--delay-step: T:S with T in [0, {length:g}] s (the episode) and S in [0, 5] s (got {t}:{s})"
            )
    from repro.sim.condition import with_link

    run = with_link(
        with_condition(nominal, delay, loss, noise, mass, drive),
        link.get("jitter_s"),
        link.get("burst_len"),
        step,
        link.get("outlier_share"),
    )
    return run, nominal
