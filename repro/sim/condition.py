"""The condition an episode runs in, and its per-episode draw (``randomize:`` in an env config).

A condition is what the world is like in one episode, as opposed to what a controller was built
to assume: the follower's sensing (delay, packet loss, pose noise), its plant (mass and drive
acceleration limit, :meth:`repro.sim.world.World.set_plant`), the leader's top speed and the
follower's slot. It is a plain dict with the keys of :data:`CONDITION_KEYS`, exposed in every
step's ``info["condition"]`` and written to each evaluation's ``summary.json``.
"""

from __future__ import annotations

import numpy as np

from repro.config import EnvConfig, LinkEvent, SensingConfig

CONDITION_KEYS = (
    "delay_s",
    "packet_loss",
    "position_noise_std",
    "angle_noise_std",
    "mass_scale",
    "accel_limit_scale",
    "leader_max_speed",
    "bearing_deg",
    "distance_m",
)
# what a privileged critic reads of a condition, each divided by the edge of the training range
# (delay 0.5 s, loss 0.5, noise 0.05 m, mass and drive limit +-30 %, speed 1.5 m/s), so all lie near [0, 1]
FEATURE_SCALE = {
    "delay_s": 0.5,
    "packet_loss": 0.5,
    "position_noise_std": 0.05,
    "mass_scale": 0.3,
    "accel_limit_scale": 0.3,
    "leader_max_speed": 1.5,
}
FEATURE_DIM = len(FEATURE_SCALE)


# what a step's info["condition"] adds to the episode's condition: the true age of each follower's measurement in use
# (the link of issue 39), and on a scheduled link the base delay in force now
STEP_KEYS = ("packet_age_s", "delay_now_s")


def drawn(cond: dict) -> dict:
    """A step's ``info["condition"]`` without its per-step values (:data:`STEP_KEYS`): the episode's condition."""
    return {k: v for k, v in cond.items() if k not in STEP_KEYS}


def link_of(s: SensingConfig) -> dict:
    """Issue 39's link settings (``repro.sim.link``) a run used, for its summary's condition; {} when all are off."""
    if not s.link_active:
        return {}
    return {
        "jitter_s": s.jitter_s,
        "burst_len": s.burst_len,
        "clock_phase_s": s.clock_phase_s,
        "outlier_share": s.outlier_share,
        **({"outlier_m": s.outlier_m} if s.outlier_share > 0 else {}),
        "events": [e.model_dump() for e in s.events],
    }


def sensing_of(cfg: EnvConfig) -> dict:
    """The sensing and plant values of a config (what a controller built from it assumes); with a link of issue 39
    on, its settings too (:func:`link_of`)."""
    s, r = cfg.sensing, cfg.robot
    return {
        **link_of(s),
        "delay_s": s.delay_s,
        "packet_loss": s.packet_loss,
        "position_noise_std": s.position_noise_std,
        "angle_noise_std": s.angle_noise_std,
        "mass_scale": r.mass_scale,
        "accel_limit_scale": r.accel_limit_scale,
    }


def fixed_condition(cfg: EnvConfig, max_speed: float | None, bearing_deg: float, distance_m: float) -> dict:
    """The condition of an episode of a config without ``randomize:``."""
    return {
        **sensing_of(cfg),
        "leader_max_speed": float(max_speed if max_speed is not None else cfg.leader.speed_max),
        "bearing_deg": float(bearing_deg),
        "distance_m": float(distance_m),
    }


def draw_condition(rng: np.random.Generator, cfg: EnvConfig) -> dict:
    """One episode's randomised values (only the keys ``cfg.randomize`` names), in a fixed order."""
    rz, out = cfg.randomize, dict[str, float]()
    if rz is None:
        return out
    dt = cfg.world.control_dt
    if rz.delay_s is not None:  # the sensor delays by whole control periods: draw the period count
        k = int(rng.integers(int(round(rz.delay_s.low / dt)), int(round(rz.delay_s.high / dt)) + 1))
        out["delay_s"] = round(k * dt, 9)
    if rz.packet_loss is not None:
        out["packet_loss"] = float(rng.uniform(rz.packet_loss.low, rz.packet_loss.high))
    if rz.noise_m is not None:
        out["position_noise_std"] = out["angle_noise_std"] = float(rng.uniform(rz.noise_m.low, rz.noise_m.high))
    for key in ("leader_max_speed", "bearing_deg", "distance_m", "mass_scale", "accel_limit_scale"):
        iv = getattr(rz, key)
        if iv is not None:
            out[key] = float(rng.uniform(iv.low, iv.high))
    if rz.link is not None:  # after every other draw: a config without a link schedule draws as before
        lk = rz.link
        for key in ("jitter_s", "burst_len", "outlier_share"):
            iv = getattr(lk, key)
            if iv is not None:
                out[key] = float(rng.uniform(iv.low, iv.high))
        if lk.delay_step_to_s is not None:
            out["delay_step_at_s"] = float(rng.uniform(lk.delay_step_at_s.low, lk.delay_step_at_s.high))
            out["delay_step_to_s"] = float(rng.uniform(lk.delay_step_to_s.low, lk.delay_step_to_s.high))
    return out


def sensing_config(cfg: EnvConfig, cond: dict) -> SensingConfig:
    """The sensor settings of a condition (with a drawn link schedule: its jitter, bursts, outliers and delay step)."""
    upd: dict = {k: float(cond[k]) for k in ("delay_s", "packet_loss", "position_noise_std", "angle_noise_std")}
    for k in ("jitter_s", "burst_len", "outlier_share"):
        if k in cond:
            upd[k] = float(cond[k])
    if "delay_step_to_s" in cond:
        step = LinkEvent(t_s=float(cond["delay_step_at_s"]), key="delay_s", value=float(cond["delay_step_to_s"]))
        upd["events"] = [*cfg.sensing.events, step]
    if len(upd) == 4:
        return cfg.sensing.model_copy(update=upd)  # today's: the link keys stay the config's
    return SensingConfig.model_validate({**cfg.sensing.model_dump(), **upd})


def features(cond: dict) -> np.ndarray:
    """(FEATURE_DIM,) what a privileged critic reads of a condition (scaled, see FEATURE_SCALE)."""
    return np.array(
        [(cond[k] - (1.0 if k.endswith("_scale") else 0.0)) / s for k, s in FEATURE_SCALE.items()], np.float32
    )


def with_link(
    cfg: EnvConfig,
    jitter_s: float | None = None,
    burst_len: float | None = None,
    delay_step: tuple[float, float] | None = None,
    outlier_share: float | None = None,
) -> EnvConfig:
    """``cfg`` run over another link (None keeps a value): per-packet jitter [s], the loss channel's burst factor,
    a step of the base delay (at t [s] it becomes s [s]) and a share of outliers (``repro.sim.link``)."""
    upd: dict = {}
    if jitter_s is not None:
        upd["jitter_s"] = float(jitter_s)
    if burst_len is not None:
        upd["burst_len"] = float(burst_len)
    if outlier_share is not None:
        upd["outlier_share"] = float(outlier_share)
    if delay_step is not None:
        t, s = delay_step
        upd["events"] = [*cfg.sensing.events, LinkEvent(t_s=float(t), key="delay_s", value=float(s))]
    if not upd:
        return cfg
    sensing = SensingConfig.model_validate({**cfg.sensing.model_dump(), **{k: v for k, v in upd.items()}})
    return cfg.model_copy(update={"sensing": sensing})


def with_condition(
    cfg: EnvConfig,
    delay_s: float | None = None,
    packet_loss: float | None = None,
    noise_m: float | None = None,
    mass_scale: float | None = None,
    accel_limit_scale: float | None = None,
) -> EnvConfig:
    """``cfg`` run under another condition (None keeps a value): what the env meets, not what a
    controller built from ``cfg`` assumes. ``noise_m`` sets the position sigma [m] and the angle
    sigma [rad] to the same number (the default's 5 mrad per 5 mm)."""
    upd: dict = {}
    if delay_s is not None:
        upd["delay_s"] = float(delay_s)
    if packet_loss is not None:
        upd["packet_loss"] = float(packet_loss)
    if noise_m is not None:
        upd["position_noise_std"] = upd["angle_noise_std"] = float(noise_m)
    plant = {
        k: float(v) for k, v in (("mass_scale", mass_scale), ("accel_limit_scale", accel_limit_scale)) if v is not None
    }
    return cfg.model_copy(
        update={"sensing": cfg.sensing.model_copy(update=upd), "robot": cfg.robot.model_copy(update=plant)}
    )


BURST_LOSS = 0.3  # the average loss of the burst_len axis
STEP_AT_S = 10.0  # [s] when the delay steps on the delay_step_* axes (episodes last 20 s)
BASE_SPEED = 1.0  # [m/s] the leader's max speed at every sweep point but the speed axis (Fig. 8's 1.0 m/s)


def point_setting(env_cfg: EnvConfig, pt: dict) -> tuple[EnvConfig, float]:
    """A one-axis sweep point ``{"axis", "value"}`` (or the joint ``delay_x_loss``) as the config and leader speed it
    runs at: the nominal config with that one figure changed (``repro.experiments.robustness``, ``validate``)."""
    a, v = pt["axis"], pt["value"]
    if a in ("delay_s", "packet_loss", "noise_m", "mass_scale", "accel_limit_scale"):
        return with_condition(env_cfg, **{a: v}), BASE_SPEED
    if a == "max_speed":
        return env_cfg, float(v)
    if a == "delay_x_loss":
        return with_condition(env_cfg, delay_s=v[0], packet_loss=v[1]), BASE_SPEED
    # the network axes (issue 39), each at the paper's point but for the link
    if a == "jitter_s":  # the std of each packet's latency around the 0.1 s base
        return with_link(env_cfg, jitter_s=v), BASE_SPEED
    if a == "burst_len":  # losses in bursts at an average loss of BURST_LOSS (1: i.i.d.)
        return with_link(with_condition(env_cfg, packet_loss=BURST_LOSS), burst_len=v), BASE_SPEED
    if a == "delay_step_up":  # the delay steps from the nominal 0.1 s up to v at STEP_AT_S
        return with_link(env_cfg, delay_step=(STEP_AT_S, v)), BASE_SPEED
    if a == "delay_step_down":  # it starts at v and steps down to the nominal 0.1 s at STEP_AT_S
        start = with_condition(env_cfg, delay_s=v)
        return with_link(start, delay_step=(STEP_AT_S, env_cfg.sensing.delay_s)), BASE_SPEED
    raise ValueError(a)
