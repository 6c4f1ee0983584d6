"""Typed configuration models and YAML loading with one-line errors.

Every choice the paper leaves open (SPEC section 8) is a field here, with its reason in the
YAML file under ``configs/``. A bad value raises :class:`ConfigError` whose message names the
file, the field and the allowed range; the CLI prints it and exits with code 2.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any, Literal, TypeVar

import yaml
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    SerializerFunctionWrapHandler,
    ValidationError,
    model_serializer,
    model_validator,
)

from repro.io import REPO_ROOT, ConfigError

CONFIG_DIR = REPO_ROOT / "configs"


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Interval(_Model):
    low: float
    high: float

    @model_validator(mode="after")
    def _ordered(self) -> Interval:
        if not self.low < self.high:
            raise ValueError(f"low must be < high (got low={self.low}, high={self.high})")
        return self


class RobotConfig(_Model):
    """The mecanum platform: geometry, wheel motor limit, drive dynamics, command limits."""

    urdf: str = "urdf/mecanum.urdf"
    wheel_radius: float = Field(0.076, gt=0, le=0.5)
    half_length: float = Field(0.20, gt=0, le=2.0)
    half_width: float = Field(0.23, gt=0, le=2.0)
    max_wheel_speed: float = Field(40.0, gt=0, le=500.0)
    max_linear_accel: float = Field(3.0, gt=0, le=100.0)
    max_angular_accel: float = Field(6.0, gt=0, le=200.0)
    drive_time_constant: float = Field(0.05, gt=0, le=2.0)
    vx: Interval = Interval(low=-2.0, high=2.0)
    vy: Interval = Interval(low=-2.0, high=2.0)
    wz: Interval = Interval(low=-1.5, high=1.5)
    # the plant a run meets (robustness conditions, randomised training): the follower's mass as a
    # factor of the URDF's, and its motors' acceleration limit as a factor of max_linear_accel /
    # max_angular_accel at the URDF mass. The motors stay the same: a heavier robot accelerates less
    # (limit x accel_limit_scale / mass_scale) and answers slower (time constant x mass_scale).
    mass_scale: float = Field(1.0, ge=0.2, le=5.0)
    accel_limit_scale: float = Field(1.0, ge=0.2, le=5.0)

    @model_serializer(mode="wrap")
    def _omit_nominal_plant(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        # the nominal plant is not written out, so configs (and the results keyed by them) read as before
        d = handler(self)
        for k in ("mass_scale", "accel_limit_scale"):
            if d.get(k) == 1.0:
                d.pop(k)
        return d


class Obstacle(_Model):
    name: str
    kind: Literal["rack", "pillar"]
    x: float
    y: float
    size_x: float = Field(gt=0)
    size_y: float = Field(gt=0)
    height: float = Field(gt=0)


class WorldConfig(_Model):
    """The factory floor and the physics stepping."""

    control_hz: float = Field(10.0, gt=0, le=1000)
    substeps: int = Field(5, ge=1, le=100)
    floor_half_size: float = Field(40.0, gt=5, le=500)
    floor_friction: float = Field(0.8, ge=0, le=2)
    wall_height: float = Field(1.0, gt=0, le=10)
    wall_thickness: float = Field(0.3, gt=0, le=5)
    obstacles: list[Obstacle] = []

    @property
    def control_dt(self) -> float:
        return 1.0 / self.control_hz

    @property
    def physics_dt(self) -> float:
        return self.control_dt / self.substeps


LinkKey = Literal["delay_s", "jitter_s", "packet_loss", "burst_len"]


class LinkEvent(_Model):
    """A scheduled change of the link (``sensing.events``): from ``t_s`` on, ``key`` is ``value``; with ``ramp_s`` > 0
    it moves there linearly over that long (a delay ramp). A burst window is two events on ``packet_loss``."""

    t_s: float = Field(ge=0, le=3600)
    key: LinkKey
    value: float = Field(ge=0, le=100)
    ramp_s: float = Field(0.0, ge=0, le=3600)

    @model_validator(mode="after")
    def _in_range(self) -> LinkEvent:
        lim = {"delay_s": (0.0, 5.0), "jitter_s": (0.0, 1.0), "packet_loss": (0.0, 0.99), "burst_len": (1.0, 100.0)}
        lo, hi = lim[self.key]
        if not lo <= self.value <= hi:
            raise ValueError(f"events: {self.key} must lie in [{lo:g}, {hi:g}] (got {self.value})")
        return self


# the link keys of issue 39 and their "off" values: with every one off, the link is today's (repro.sim.sensing), and
# configs that do not use them read -- and key their results -- as before
LINK_OFF: dict[str, Any] = {
    "jitter_s": 0.0,
    "burst_len": 1.0,
    "clock_phase_s": 0.0,
    "outlier_share": 0.0,
    "outlier_m": 0.2,
    "events": [],
    "clock_sync_s": 0.001,
}


class SensingConfig(_Model):
    """What the follower measures of its leader (paper 4.4: error <= 0.01 m, delay <= 0.1 s), and the link it comes
    over (``repro.sim.link``, issue 39: jitter, bursts of losses, scheduled changes, outliers)."""

    position_noise_std: float = Field(0.005, ge=0, le=1)
    angle_noise_std: float = Field(0.005, ge=0, le=1)
    delay_s: float = Field(0.1, ge=0, le=5)
    # probability that a measurement is lost; the follower then holds the last one it received
    # (robustness sweeps; 0 = the paper's link, and no random draw is made). With burst_len > 1 the average loss of a
    # Gilbert-Elliott channel
    packet_loss: float = Field(0.0, ge=0, lt=1)
    # std [s] of each packet's latency around delay_s (normal, clipped at 0; continuous, not whole periods)
    jitter_s: float = Field(0.0, ge=0, le=1)
    # the Gilbert-Elliott channel's burst factor L: a loss burst lasts L / (1 - packet_loss) packets on average, L
    # times an i.i.d. channel's; L = 1 is i.i.d. loss
    burst_len: float = Field(1.0, ge=1, le=100)
    # [s] the sender captures at every control tick + this offset (its clock's phase), in [0, one period)
    clock_phase_s: float = Field(0.0, ge=0, le=1)
    # share of measurements with an outlier: an extra N(0, outlier_m) on the position (heavy-tailed pose noise)
    outlier_share: float = Field(0.0, ge=0, lt=1)
    outlier_m: float = Field(0.2, gt=0, le=10)
    events: list[LinkEvent] = []  # scheduled changes (time, key, value): delay steps, ramps, burst windows
    # [s] the error of the follower's reading of a packet's age (synchronised clocks: PTP, chrony); read only by a
    # controller whose registry entry has reads_stamp
    clock_sync_s: float = Field(0.001, ge=0, le=1)

    @property
    def link_active(self) -> bool:
        """Any of issue 39's link keys on (the packet link of ``repro.sim.link``); off: today's sensor, bit for bit.
        The stamp reading's error alone does not change what the follower receives."""
        return any(getattr(self, k) != v for k, v in LINK_OFF.items() if k not in ("clock_sync_s", "outlier_m"))

    @model_validator(mode="after")
    def _events_in_order(self) -> SensingConfig:
        if self.events != sorted(self.events, key=lambda e: e.t_s):
            raise ValueError("events: list them in time order (t_s increasing)")
        return self

    @model_serializer(mode="wrap")
    def _omit_link_off(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        d = handler(self)
        for k, off in LINK_OFF.items():
            if d.get(k, off) == off:
                d.pop(k, None)
        return d


class LeaderConfig(_Model):
    """Motion augmentation (paper 3.1): five modes, two-stage random draw per episode."""

    modes: list[Literal["straight", "lateral", "diagonal", "rotational", "mixed"]] = [
        "straight",
        "lateral",
        "diagonal",
        "rotational",
        "mixed",
    ]
    speed_min: float = Field(0.1, ge=0, le=10)
    speed_max: float = Field(1.5, gt=0, le=10)
    eval_speed_min_fraction: float = Field(0.5, ge=0, le=1)
    yaw_rate_per_speed: float = Field(0.5, ge=0, le=10)
    diagonal_angle_deg: Interval = Interval(low=30.0, high=60.0)
    mixed_segment_s: float = Field(5.0, gt=0, le=1000)

    @model_validator(mode="after")
    def _speeds(self) -> LeaderConfig:
        if self.speed_min > self.speed_max:
            raise ValueError(f"speed_min must be <= speed_max (got {self.speed_min} > {self.speed_max})")
        if not self.modes:
            raise ValueError("modes must list at least one of straight, lateral, diagonal, rotational, mixed")
        return self


class TaskConfig(_Model):
    """The leader-follower task: Eq. (9)-(12) bounds, reward constant, episodes."""

    bound_x: float = Field(1.5, gt=0, le=100)
    bound_y: float = Field(1.5, gt=0, le=100)
    bound_theta: float = Field(math.pi / 2, gt=0, le=math.pi)
    reward_offset: float = Field(1.0, ge=0, le=100)
    episode_s: float = Field(20.0, gt=0, le=3600)
    terminate_on_bounds: bool = True
    desired_distance: float = Field(2.0, gt=0, le=50)
    desired_bearing_deg: Interval = Interval(low=-45.0, high=45.0)
    desired_heading_deg: float = Field(0.0, ge=-180, le=180)
    init_offset_xy: float = Field(0.5, ge=0, le=50)
    init_offset_theta: float = Field(0.3, ge=0, le=math.pi)


class LinkRandomize(_Model):
    """A per-episode link schedule (``randomize.link``, issue 39 item 5): each named quantity drawn uniformly from its
    interval, and one step of the delay to ``delay_step_to_s`` at a time in ``delay_step_at_s`` (up or down from the
    episode's delay). The draws come after every other key's, so a config without ``link`` draws as before."""

    jitter_s: Interval | None = None  # the std of each packet's latency [s]
    burst_len: Interval | None = None  # the loss channel's burst factor (1: i.i.d.)
    delay_step_to_s: Interval | None = None  # the delay after the episode's one step [s]
    delay_step_at_s: Interval = Interval(low=2.0, high=18.0)  # when it steps [s]
    outlier_share: Interval | None = None

    @model_validator(mode="after")
    def _ranges(self) -> LinkRandomize:
        lim = {
            "jitter_s": (0.0, 1.0),
            "burst_len": (1.0, 100.0),
            "delay_step_to_s": (0.0, 5.0),
            "outlier_share": (0.0, 0.99),
        }
        for k, (lo, hi) in lim.items():
            iv = getattr(self, k)
            if iv is not None and not (lo <= iv.low and iv.high <= hi):
                raise ValueError(f"link.{k}: the interval must lie in [{lo:g}, {hi:g}] (got {iv.low:g} .. {iv.high:g})")
        return self


class RandomizeConfig(_Model):
    """Training across conditions (``randomize:`` in an env config): per episode and per pair, each
    named quantity is drawn uniformly from its interval (a missing key keeps the config's value).
    The draws are made from the episode's seed, logged and exposed in ``info["condition"]``; the
    deployed actor never reads them (a privileged critic does)."""

    delay_s: Interval | None = None  # communication delay [s]; drawn as a whole number of control periods
    packet_loss: Interval | None = None  # probability a measurement is lost (< 1)
    noise_m: Interval | None = None  # pose noise sigma [m]; the angle's sigma [rad] takes the same number
    leader_max_speed: Interval | None = (
        None  # [m/s]: the episode's leader speeds are drawn in [f V, V] (eval_speed_min_fraction)
    )
    bearing_deg: Interval | None = None  # desired slot bearing [deg]
    distance_m: Interval | None = None  # desired slot distance [m]
    mass_scale: Interval | None = None  # follower mass factor (RobotConfig.mass_scale)
    accel_limit_scale: Interval | None = None  # follower drive acceleration limit factor
    link: LinkRandomize | None = None  # a per-episode link schedule (issue 39): jitter, bursts, a delay step

    @model_serializer(mode="wrap")
    def _omit_no_link(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        d = handler(self)
        if d.get("link") is None:
            d.pop("link", None)  # a config without a link schedule reads (and keys its runs) as before
        return d

    @model_validator(mode="after")
    def _ranges(self) -> RandomizeConfig:
        lim = {
            "delay_s": (0.0, 5.0),
            "packet_loss": (0.0, 0.99),
            "noise_m": (0.0, 1.0),
            "leader_max_speed": (0.05, 10.0),
            "bearing_deg": (-180.0, 180.0),
            "distance_m": (0.3, 50.0),
            "mass_scale": (0.2, 5.0),
            "accel_limit_scale": (0.2, 5.0),
        }
        for k, (lo, hi) in lim.items():
            iv = getattr(self, k)
            if iv is not None and not (lo <= iv.low and iv.high <= hi):
                raise ValueError(f"{k}: the interval must lie in [{lo:g}, {hi:g}] (got {iv.low:g} .. {iv.high:g})")
        return self


class EnvConfig(_Model):
    robot: RobotConfig = RobotConfig()
    world: WorldConfig = WorldConfig()
    sensing: SensingConfig = SensingConfig()
    leader: LeaderConfig = LeaderConfig()
    task: TaskConfig = TaskConfig()
    randomize: RandomizeConfig | None = None

    @model_validator(mode="after")
    def _phase_within_a_period(self) -> EnvConfig:
        if not self.sensing.clock_phase_s < self.world.control_dt:
            raise ValueError(
                f"sensing.clock_phase_s: must lie in [0, {self.world.control_dt:g}) s, one control period "
                f"(got {self.sensing.clock_phase_s})"
            )
        return self

    @model_serializer(mode="wrap")
    def _omit_no_randomize(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        d = handler(self)
        if d.get("randomize") is None:
            d.pop("randomize", None)  # a fixed-condition config reads as before
        return d


class Pose2D(_Model):
    x: float
    y: float
    theta_deg: float = 0.0


# What a follower is told (issue 18): "predecessor" -- the paper's Eq. (9), the relative pose of its own
# leader only; "leader_predecessor" -- also the root leader's broadcast pose and twist relative to the
# follower, through the same delay, loss and noise model (repro.envs.core).
Topology = Literal["predecessor", "leader_predecessor"]


class FormationEdge(_Model):
    leader: str
    follower: str
    distance: float = Field(gt=0, le=50)
    bearing_deg: float = Field(ge=-180, le=180)
    heading_deg: float = Field(0.0, ge=-180, le=180)
    topology: Topology | None = None  # this edge's information topology; None: the formation's


class LeaderSegment(_Model):
    duration_s: float = Field(gt=0)
    vx: float = 0.0
    vy: float = 0.0
    wz: float = 0.0


class FormationConfig(_Model):
    """N robots on a leader->follower tree (Fig. 7)."""

    name: str
    robots: list[str]
    edges: list[FormationEdge]
    initial_poses: dict[str, Pose2D]
    leader_path: list[LeaderSegment]
    duration_s: float = Field(gt=0, le=3600)
    topology: Topology = "predecessor"  # every edge's, unless the edge names its own
    # the hall this formation runs in (world.floor_half_size, m) when it needs a larger one than the world config's:
    # a 100-robot column is 148.5 m long (None: the world config's hall)
    hall_half_size_m: float | None = Field(None, gt=5, le=500)

    @model_serializer(mode="wrap")
    def _omit_default_hall(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        d = handler(self)  # formations in the world's hall read (and key their results) as before
        if d.get("hall_half_size_m") is None:
            d.pop("hall_half_size_m", None)
        return d

    def world_of(self, env_cfg: EnvConfig) -> EnvConfig:
        """``env_cfg`` in this formation's hall (itself when the formation names none)."""
        if self.hall_half_size_m is None or env_cfg.world.floor_half_size == self.hall_half_size_m:
            return env_cfg
        world = env_cfg.world.model_copy(update={"floor_half_size": self.hall_half_size_m})
        return env_cfg.model_copy(update={"world": world})

    def edge_topology(self, follower: str) -> str:
        e = next(e for e in self.edges if e.follower == follower)
        return e.topology or self.topology


class ChainsConfig(_Model):
    """A training scene of leader->follower chains (issue 18): chain k has ``depths[k]`` followers, each following
    the one ahead, the first following a root leader on the paper's random motion. Every follower is one
    stream of experience, so the policy also meets leaders that are themselves imperfect followers."""

    depths: list[Annotated[int, Field(ge=1, le=20)]] = Field(min_length=1, max_length=32)
    topology: Topology = "predecessor"  # what every follower reads: Eq. (9), or also the root's broadcast
    # issue 40: a follower behind a follower also loses string_penalty x max(0, its distance error - its leader's) per
    # step, the hop's amplification of what it is given (|e_k| <= |e_{k-1}| is string stability's condition); 0: the
    # paper's reward alone. A training-only term: the deployed actor reads what it read before
    string_penalty: float = Field(0.0, ge=0, le=100)
    # issue 40 (0.23.0): a follower's reward is (1 - follower_share) x its own + follower_share x that of the follower
    # behind it (the last of a chain keeps its own): each follower is also paid for the string behind it, as a leader
    # of the V whose turn swings its follower's slot should be. Rewards stay in [0, A]. Centralised training,
    # decentralised execution: a training-only term, the deployed actor reads what it read before; 0: the paper's reward
    follower_share: float = Field(0.0, ge=0, lt=1)

    @model_serializer(mode="wrap")
    def _omit_no_penalty(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        d = handler(self)  # configs without them read (and key their results) as before
        for key in ("string_penalty", "follower_share"):
            if d.get(key) == 0.0:
                d.pop(key, None)
        return d


ResidualAxis = Literal["vx", "vy", "wz"]
RESIDUAL_AXES: tuple[ResidualAxis, ...] = ("vx", "vy", "wz")


class ResidualSettings(_Model):
    """A residual policy (``rsac_residual``): total = clip(base + bound * actor, -1, 1) in Eq. (10) units."""

    base: str  # a classical registry entry, built from the nominal config (e.g. pid_observer_adaptive)
    bound: float = Field(0.25, gt=0, le=2)  # the largest residual, as a fraction of the normalised command range
    # weight of the squared residual in the actor's loss (repro.learn.sac.SACAgent): 0 = a free residual
    penalty: float = Field(0.0, ge=0, le=100)
    # also read the base's acted-on sensor-sigma hypothesis (sigma / 0.05 m): which filter and gains it is using
    noise_input: bool = False
    # the command channels the residual acts on (issue 40); the others are the base's alone. In a predecessor column a
    # follower's slot is in its leader's frame, so a small lateral or heading bias of every follower adds up along it
    axes: list[ResidualAxis] = Field(default_factory=lambda: list(RESIDUAL_AXES), min_length=1)

    @model_serializer(mode="wrap")
    def _omit_all_axes(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        d = handler(self)  # a residual on every channel reads (and keys its results) as before
        if d.get("axes") == list(RESIDUAL_AXES):
            d.pop("axes", None)
        return d


class TrainConfig(_Model):
    """Learning hyperparameters (paper 4.3.1 where given, SPEC section 8 otherwise)."""

    algo: Literal["rsac", "sac", "td3", "ddpg", "sb3_sac"]
    total_steps: int = Field(ge=1, le=10_000_000)
    warmup_steps: int = Field(2000, ge=0)
    buffer_transitions: int = Field(200_000, ge=100)
    batch_size: int = Field(64, ge=1, le=4096)
    seq_len: int = Field(32, ge=1, le=2000)
    burn_in: int = Field(0, ge=0, le=2000)
    hidden: int = Field(64, ge=4, le=1024)
    lr: float = Field(3e-4, gt=0, le=1)
    gamma: float = Field(0.99, gt=0, lt=1)
    tau: float = Field(0.005, gt=0, le=1)
    updates_per_step: float = Field(0.25, gt=0, le=16)
    reward_scale: float = Field(1.0, gt=0, le=1000)
    grad_clip: float = Field(1.0, gt=0)
    whole_episodes: bool = False  # windows start at step 0 (whole episodes if seq_len >= episode length)
    prev_action: bool = False  # the actor (the deployed controller) also reads its previous action
    critic_prev_action: bool = False  # the critic (training only) reads the previous action
    obs_scale: float = Field(1.0, gt=0, le=1000)
    target_entropy: float | None = Field(None, ge=-100, le=100)  # None: -act_dim (Haarnoja 2018b)
    # asymmetric actor-critic: the critic (training only) also reads privileged simulator state (the
    # true pose error, the leader's and the follower's twists); the deployed actor keeps Eq. (9)
    privileged_critic: bool = False
    critic_memory: bool = True  # False: a feed-forward critic for the recurrent actor (with privileged_critic)
    eval_every_steps: int = Field(5000, ge=1)
    eval_episodes: int = Field(5, ge=1)
    eval_max_speed: float = Field(1.0, gt=0, le=10)
    torch_threads: int = Field(1, ge=1, le=64)
    num_envs: int = Field(1, ge=1, le=256)  # leader-follower pairs collected together (one SAPIEN scene)
    # CAPS smoothness regularisation of the actor (a training-time loss; the reward is unchanged): weights of
    # the temporal term |a(t+1) - a(t)|_1 and the spatial term |a(s) - a(s + N(0, caps_sigma))|_1 of mean actions
    caps_temporal: float = Field(0.0, ge=0, le=1000)
    caps_spatial: float = Field(0.0, ge=0, le=1000)
    caps_sigma: float = Field(0.01, gt=0, le=1)
    # the environment config this training runs in (relative to the repository root); `repro train
    # --env-config` overrides it; None: configs/env.yaml
    env: str | None = None
    # collect in chains of followers instead of ``num_envs`` leader-follower pairs (None: pairs)
    chains: ChainsConfig | None = None
    # learn a residual on a classical base instead of the whole command (None: the whole command)
    residual: ResidualSettings | None = None
    # what the actor reads beyond Eq. (9) (repro.learn.actor_inputs): its slot, the observer's slot-velocity estimate
    actor_inputs: list[Literal["slot", "slot_velocity"]] = []
    # collect in this many worker processes (repro.learn.collector_pool), each playing its share of the num_envs pairs,
    # while the main process learns: each round's gradient steps are those the earlier rounds' transitions owe (one
    # round of policy lag); 0: collect in the main process, updates interleaved with the env steps
    collect_workers: int = Field(0, ge=0, le=64)
    # which evaluated weights policy_best.pt holds: "training_eval", the highest return of the periodic evaluation
    # (eval_episodes on the fixed eval seeds); "tuning_seeds" (0.14.0), each evaluation's actor is kept and, after
    # the last, the one with the lowest mean distance error on the held-out tuning seeds at the one-axis conditions of
    # `repro eval validate` (repro.experiments.validate) becomes policy_best.pt -- the seeds and kind of conditions
    # the classical controllers were tuned on, none that an evaluation uses
    # "v_shape_starts" (0.22.0, issue 40): each evaluation's actor kept and, after the last, the one that forms Fig. 7's
    # V fastest from perturbed starts (repro.experiments.validate.v_shape_selection: the V's follower start poses moved
    # by draws of seeds 1000, 1001, ..., never the V an evaluation runs) becomes policy_best.pt
    select_on: Literal["training_eval", "tuning_seeds", "v_shape_starts"] = "training_eval"
    # with select_on: tuning_seeds, episodes per condition: the leader trajectories of seeds 1000, 1001, ... (the same
    # ones at every condition, so this is how many independent motions rank the candidates)
    select_episodes: int = Field(5, ge=1, le=100)
    # with select_on: tuning_seeds, what ranks the candidates: "mean_distance", the mean over the conditions of the
    # mean distance error (the high-error conditions weigh most); "ratio_to_base" (residual configs only, 0.16.0), the
    # geometric mean over the conditions of the candidate's error over its base alone's on the same motions: every
    # condition weighs the same, as in the bar's "never above its base"
    select_score: Literal["mean_distance", "ratio_to_base"] = "mean_distance"
    # with select_score: ratio_to_base (0.17.0): rank only the candidates at or below their base alone at every
    # selection
    # condition -- the residual's promise, "never above its base", as a constraint instead of one term of a mean; when
    # none is, the one whose worst condition is the least above it
    select_not_above_base: bool = False

    @model_validator(mode="after")
    def _ratio_needs_a_base(self) -> TrainConfig:
        if self.select_score == "ratio_to_base" and (self.residual is None or self.select_on != "tuning_seeds"):
            raise ValueError(
                "select_score: ratio_to_base ranks a residual's candidates against its base: it needs "
                "`residual:` and select_on: tuning_seeds"
            )
        if self.select_not_above_base and self.select_score != "ratio_to_base":
            raise ValueError(
                "select_not_above_base: true compares each candidate with its base alone: it needs "
                "select_score: ratio_to_base"
            )
        return self

    @model_validator(mode="after")
    def _workers_share_the_pairs(self) -> TrainConfig:
        w = self.collect_workers
        if w and (self.chains is not None or self.num_envs < w or self.num_envs % w):
            raise ValueError(
                f"collect_workers: {w} workers share num_envs {self.num_envs} leader-follower pairs: num_envs "
                f"must be a multiple of collect_workers{' (and no chains)' if self.chains is not None else ''}"
            )
        return self

    @model_serializer(mode="wrap")
    def _omit_unset_new_fields(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        d = handler(self)  # configs that do not use them read (and key their results) as before
        for k, off in (
            ("caps_temporal", 0.0),
            ("caps_spatial", 0.0),
            ("caps_sigma", 0.01),
            ("env", None),
            ("chains", None),
            ("residual", None),
            ("actor_inputs", []),
            ("collect_workers", 0),
            ("select_on", "training_eval"),
            ("select_episodes", 5),
            ("select_score", "mean_distance"),
            ("select_not_above_base", False),
        ):
            if d.get(k, off) == off:
                d.pop(k, None)
        return d


class PIDAxisGains(_Model):
    kp: float = Field(ge=0, le=1000)
    ki: float = Field(ge=0, le=1000)
    kd: float = Field(ge=0, le=1000)


class PIDConfig(_Model):
    """PID gains per axis (x, y: m/s per m; z: rad/s per rad)."""

    x: PIDAxisGains
    y: PIDAxisGains
    z: PIDAxisGains


class ObserverSettings(_Model):
    """The Kalman filter of ``pid_observer`` (``repro.control.observer``)."""

    accel_psd: float = Field(gt=0, le=1000)  # (m/s^2)^2/Hz, white-noise acceleration of the slot
    yaw_accel_psd: float = Field(gt=0, le=1000)  # (rad/s^2)^2/Hz
    feedforward: float = Field(1.0, ge=0, le=2)  # gain on the estimated slot velocity (1 = full)


class ObserverPIDConfig(PIDConfig):
    """``pid_observer``: PID gains plus the observer, and how they were tuned."""

    observer: ObserverSettings
    tuning: dict | None = None  # provenance written by ``repro tune observer``


class RawPIDBlendConfig(_Model):
    """``pid_observer_adaptive``'s blend (0.18.0, ``repro.control.adaptive_observer.RawPIDBlend``): the command is
    ``w * observer-PID + (1 - w) * PID on the raw error`` (``pid_config``'s gains; ``pid_tuned``'s), with the observer's
    weight ``w`` the product of two ramps, each from 1 at its ``*_low`` to ``weight_at_*_high`` at its ``*_high``: one
    on
    a robust estimate of the sensor sigma (log scale; the MAD of the measured slot's second differences over the last
    ``window`` periods, once ``min_noise_samples`` exist), one on the share of lost packets over the last ``window``
    periods (once ``min_loss_samples`` exist). A deployed robot knows both: it sees its measurements and counts its
    packets."""

    pid_config: str = "configs/pid/tuned.yaml"  # repository-relative: the raw PID's gains
    window: int = Field(100, ge=3, le=1000)  # [periods]
    min_noise_samples: int = Field(2, ge=1, le=1000)
    min_loss_samples: int = Field(10, ge=1, le=1000)
    noise_low: float = Field(0.01, gt=0, le=1)  # [m]
    noise_high: float = Field(0.04, gt=0, le=1)
    weight_at_noise_high: float = Field(0.0, ge=0, le=1)
    loss_low: float = Field(0.2, ge=0, lt=1)
    loss_high: float = Field(0.45, gt=0, le=1)
    weight_at_loss_high: float = Field(0.5, ge=0, le=1)
    # 0.19.0 (issue 39): a third ramp on the current outage, the packets lost in a row [periods], from 1 at outage_low
    # to weight_at_outage_high at outage_high: through a burst of losses the observer's extrapolation of its last
    # velocity estimate drifts for seconds, where the raw PID only holds its last error. outage_high 0: off
    outage_low: int = Field(0, ge=0, le=1000)
    outage_high: int = Field(0, ge=0, le=1000)
    weight_at_outage_high: float = Field(1.0, ge=0, le=1)
    # 0.24.0 (issue 39): until this many packets have arrived, a lost packet's raw PID holds the last measured slot
    # (seen from the odometry pose) instead of repeating the last error, which carries no measured motion yet. 0: off
    hold_slot_until_packets: int = Field(0, ge=0, le=1000)

    @model_validator(mode="after")
    def _ordered(self) -> RawPIDBlendConfig:
        if not (self.noise_low < self.noise_high and self.loss_low < self.loss_high):
            raise ValueError("blend: noise_low < noise_high and loss_low < loss_high are required")
        if self.outage_high and not self.outage_low < self.outage_high:
            raise ValueError("blend: outage_low < outage_high is required (or outage_high 0: off)")
        return self

    @model_serializer(mode="wrap")
    def _omit_outage_off(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        d = handler(self)  # a blend without the outage ramp reads (and pins) as before
        if d.get("outage_high") == 0:
            for k in ("outage_low", "outage_high", "weight_at_outage_high"):
                d.pop(k, None)
        if d.get("hold_slot_until_packets") == 0:
            d.pop("hold_slot_until_packets")  # off: reads and pins as before 0.24.0
        return d


class HypothesisBank(_Model):
    """The ranges ``pid_observer_adaptive`` may meet (``repro.control.adaptive_observer``): one Kalman filter per
    (delay, sensor sigma) pair; the delays are every whole control period in ``delay_s``."""

    delay_s: Interval  # [s], the training range of configs/env_randomized.yaml
    noise_m: Interval  # [m] sensor sigma; low > 0 (the nominal sigma), the levels are spaced geometrically
    noise_levels: int = Field(3, ge=1, le=10)
    forgetting: float = Field(0.98, gt=0, le=1)  # per-period decay of the accumulated evidence
    # the PID's kp and ki under the largest sigma hypothesis, as a factor of the nominal ones (geometric in between)
    noise_gain_scale: float = Field(1.0, gt=0, le=1)
    # in nats of the evidence (see `evidence`): how far another hypothesis must lead before the switch, and the nominal
    # hypothesis' prior lead at each episode start
    switch_margin: float = Field(0.0, ge=0, le=100)
    prior_nats: float = Field(0.0, ge=0, le=100)
    # > 0: the sigma hypothesis is chosen by a robust noise estimate (the MAD of the measurement's second differences
    # over the last noise_window periods) instead of by the bank's likelihoods, once noise_min_samples exist
    noise_window: int = Field(0, ge=0, le=1000)
    noise_min_samples: int = Field(10, ge=1, le=1000)
    # what scores the hypotheses each period (0.13.0): "likelihood", each filter's innovation log-likelihood (MMAE);
    # "prediction", its squared error in predicting this measurement evidence_horizon periods ahead, in units of the
    # nominal sigma (the filter that predicts best, whatever its own noise figure says). switch_margin and prior_nats
    # are in the same units
    evidence: Literal["likelihood", "prediction"] = "likelihood"
    evidence_horizon: int = Field(2, ge=1, le=10)  # [control periods], with evidence: prediction
    # [scored periods] at each episode start, the bank acts on the nominal sigma hypothesis (the delay is still chosen
    # by
    # the evidence): the start-up correction makes every filter's prediction misses large, which the noisiest
    # hypothesis explains best, so the bank would switch to its smoothest filter and softest gains just then (0.15.0).
    # The hold ends early once the bank has acted on a delay longer than the nominal one
    noise_hold_periods: int = Field(0, ge=0, le=1000)
    # 0.18.0: the command blended toward a plain PID on the raw measured error where the sensor is noisy or packets are
    # lost (``RawPIDBlendConfig``); None = the observer-PID alone (0.17.0 and before)
    blend: RawPIDBlendConfig | None = None
    # issue 39: how each filter predicts its slot -- on a straight line ("constant_velocity", 0.20.0 and before) or in
    # a coordinated turn ("coordinated_turn": the velocity turns at the estimated yaw rate, so through an outage of
    # seconds a slot swung round by a turning leader is predicted on its circle)
    motion_model: Literal["constant_velocity", "coordinated_turn"] = "constant_velocity"
    # 0.25.0 (issue 39): the sigma hypothesis chosen on the same evidence forgotten at noise_forgetting per period
    # (summed over the delays), the delay within it on the bank's own forgetting; None: one forgetting for both. On half
    # a second of memory the bank read a leader's manoeuvre as sensor noise and acted on its softest gains with no delay
    noise_forgetting: float | None = Field(None, gt=0, le=1)
    # 0.25.0: a gain schedule on the acted-on delay d: the PID's kp and ki also times
    # delay_gain_scale ** ((d - shortest) / (longest - shortest)), the role the noise hypothesis played; 1: off
    delay_gain_scale: float = Field(1.0, gt=0, le=1)
    # 0.26.0 (issue 39): [scored periods] the acted-on delay changes only once another delay has been the choice this
    # many periods in a row (0: at once). With no delay, at a leader's abrupt change of motion the bank on half a second
    # of memory jumped to its longest delay hypothesis for up to a second and lost the slot (docs/diagnosis.md)
    delay_dwell_periods: int = Field(0, ge=0, le=50)

    @model_serializer(mode="wrap")
    def _omit_schedule_off(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        d = handler(self)  # a bank without the 0.25.0 and 0.26.0 options reads (and pins) as before
        if d.get("noise_forgetting") is None:
            d.pop("noise_forgetting", None)
        if d.get("delay_gain_scale") == 1.0:
            d.pop("delay_gain_scale", None)
        if d.get("delay_dwell_periods") == 0:
            d.pop("delay_dwell_periods", None)
        return d

    def sigmas(self) -> list[float]:
        lo, hi = max(self.noise_m.low, 1e-4), self.noise_m.high
        n = self.noise_levels
        return [float(lo * (hi / lo) ** (i / (n - 1))) for i in range(n)] if n > 1 else [lo]

    def delays_steps(self, control_dt: float) -> list[int]:
        return list(range(int(round(self.delay_s.low / control_dt)), int(round(self.delay_s.high / control_dt)) + 1))


class AdaptiveObserverPIDConfig(ObserverPIDConfig):
    """``pid_observer_adaptive``: the observer-PID's gains and filter plus the hypothesis bank it adapts over."""

    bank: HypothesisBank


class AxisValues(_Model):
    x: float = Field(ge=0, le=1000)
    y: float = Field(ge=0, le=1000)
    z: float = Field(ge=0, le=1000)


class LeaderPredecessorConfig(_Model):
    """``pid_leader_predecessor`` (``repro.control.string_pid``): feedback on the own leader's error and on the
    slot error against the broadcast root, the root's twist fed forward; how it was tuned."""

    predecessor_kp: AxisValues  # on the Eq. (9) error of the robot's own leader (1/s)
    leader_kp: AxisValues  # on the error against the slot in the root's frame (1/s)
    leader_ki: AxisValues  # integral of that error (1/s^2): removes a steady offset from the root
    feedforward: float = Field(1.0, ge=0, le=2)  # times the root's twist
    tuning: dict | None = None  # provenance written by ``repro tune string``


# The paper's own figures (SPEC): every command, benchmark and page that quotes them reads them here.
PAPER: dict[str, Any] = {
    "speeds": tuple(round(0.4 + 0.1 * i, 1) for i in range(12)),  # Fig. 8/9: leader max speeds 0.4 ... 1.5 m/s
    "cost": {
        "per_frame_ms": 3.2,
        "memory_gb": 2.7,
        "cpu_percent": 41.6,  # paper 4.2
        "setup": "ROS Noetic, i9-14900K, 32 GB, RTX 4090, 2 robots, 10 Hz",
    },
}


def episode_seed(run_seed: int, episode: int) -> int:
    """The reset seed of training episode ``episode`` of a run seeded ``run_seed`` (every trainer uses it)."""
    return run_seed * 1_000_003 + episode


M = TypeVar("M", bound=BaseModel)


def _format_error(path: Path, err: ValidationError) -> str:
    first = err.errors()[0]
    field = ".".join(str(p) for p in first["loc"]) or "(top level)"
    got = first.get("input")
    got_txt = "" if isinstance(got, dict) else f" (got {got!r})"
    return f"{path}: {field}: {first['msg']}{got_txt}"


def read_yaml(path: str | Path) -> dict[str, Any]:
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{path}: file not found")
    try:
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{path}: not UTF-8 text (byte {exc.start}); save the file as UTF-8") from None
    except OSError as exc:
        raise ConfigError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: not valid YAML ({str(exc).splitlines()[0]})") from None
    if data is None:
        raise ConfigError(f"{path}: the file is empty; write the fields you want (see configs/ for examples)")
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping at the top level")
    return data


def parse_model(model: type[M], data: dict[str, Any], source: str | Path) -> M:
    try:
        return model.model_validate(data)
    except ValidationError as err:
        raise ConfigError(_format_error(Path(source), err)) from None


def eval_env_config(env_cfg: EnvConfig) -> EnvConfig:
    """Evaluation runs whole episodes: no termination when the follower leaves the bounds."""
    return env_cfg.model_copy(update={"task": env_cfg.task.model_copy(update={"terminate_on_bounds": False})})


def load_env_config(path: str | Path | None = None) -> EnvConfig:
    """Load ``configs/env.yaml``; its ``robot`` and ``world`` keys may name other YAML files."""
    path = Path(path) if path else CONFIG_DIR / "env.yaml"
    data = read_yaml(path)
    for key, model in (("robot", RobotConfig), ("world", WorldConfig)):
        if isinstance(data.get(key), str):
            sub = (path.parent / data[key]).resolve()
            data[key] = parse_model(model, read_yaml(sub), sub).model_dump()
    return parse_model(EnvConfig, data, path)


def load_formation_config(path: str | Path) -> FormationConfig:
    return parse_model(FormationConfig, read_yaml(path), path)


def load_train_config(path: str | Path) -> TrainConfig:
    return parse_model(TrainConfig, read_yaml(path), path)


def load_pid_config(path: str | Path) -> PIDConfig:
    return parse_model(PIDConfig, read_yaml(path), path)


def load_observer_config(path: str | Path) -> ObserverPIDConfig:
    return parse_model(ObserverPIDConfig, read_yaml(path), path)


def load_adaptive_observer_config(path: str | Path) -> AdaptiveObserverPIDConfig:
    return parse_model(AdaptiveObserverPIDConfig, read_yaml(path), path)


def load_leader_predecessor_config(path: str | Path) -> LeaderPredecessorConfig:
    return parse_model(LeaderPredecessorConfig, read_yaml(path), path)


def resolve_repo_path(p: str) -> Path:
    q = Path(p)
    return q if q.is_absolute() else REPO_ROOT / q
