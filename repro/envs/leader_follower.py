"""``repro/LeaderFollower-v0``: one leader, one follower, one edge of a formation.

A thin Gymnasium face over :class:`~repro.envs.core.FormationCore` with two robots.

Observation: Eq. (9) of the *measured* relative pose (noise + delay, ``repro.sim.sensing``); with
``topology="leader_predecessor"`` also the leader's broadcast (9 columns, see ``FormationCore``).
Action: Eq. (10), normalised follower body twist in [-1, 1]^3.
Reward: Eq. (11)-(12) of the *true* relative pose. Termination: the true relative pose leaves
its bounds (``task.terminate_on_bounds``); truncation: ``task.episode_s`` elapsed.

The leader's motion is the paper's random augmentation by default. Give it any
:class:`~repro.sim.leader.LeaderPath` (twist segments, a waypoint path, a callable) with the
``leader_motion`` constructor argument or per episode with ``reset(options={"leader_motion": ...})``.
Other ``reset`` options: ``leader_start`` (x, y, theta) and ``follower_offset`` (dx, dy, dtheta)
from the slot, which replace the random draws.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from repro.sim.world import World

import gymnasium as gym
import numpy as np

from repro.config import EnvConfig
from repro.envs import task as T
from repro.envs.core import FormationCore
from repro.sim.condition import draw_condition, fixed_condition
from repro.sim.kinematics import slot_pose, wrap_scalar
from repro.sim.leader import CallableMotion, LeaderPath, draw_leader_motion

LEADER, FOLLOWER = "leader", "follower"


def as_leader_path(motion: Any) -> LeaderPath:
    """A LeaderPath as is; a plain callable ``t -> twist`` wrapped."""
    if hasattr(motion, "twist") and hasattr(motion, "mode_at"):
        return motion
    if callable(motion):
        return CallableMotion(motion)
    raise TypeError(f"leader_motion must be a LeaderPath or a callable t -> (vx, vy, wz), got {type(motion).__name__}")


def draw_pair_episode(
    rng: np.random.Generator,
    cfg: EnvConfig,
    max_speed: float | None = None,
    leader_mode: str | None = None,
    bearing_deg: float | None = None,
) -> dict:
    """One random episode of a pair (paper 3.1): leader motion, desired slot, leader start, follower
    offset, and the episode's condition (``repro.sim.condition``).

    The draws happen in this fixed order whatever the caller overrides later, so a seed always
    means the same episode. With ``randomize:`` in the config the condition is drawn first (an
    explicit ``max_speed`` or ``bearing_deg`` still wins); without it the draws are the paper's."""
    tk = cfg.task
    drawn = draw_condition(rng, cfg)
    speed = max_speed if max_speed is not None else drawn.get("leader_max_speed")
    motion = draw_leader_motion(rng, cfg.leader, tk.episode_s, speed, leader_mode)
    if bearing_deg is not None:
        bearing = bearing_deg
    elif "bearing_deg" in drawn:
        bearing = drawn["bearing_deg"]
    else:
        bearing = rng.uniform(tk.desired_bearing_deg.low, tk.desired_bearing_deg.high)
    distance = drawn.get("distance_m", tk.desired_distance)
    desired = T.desired_relative_pose(distance, bearing, tk.desired_heading_deg)
    leader = np.array([0.0, 0.0, rng.uniform(-np.pi, np.pi)])
    offset = np.array(
        [
            *rng.uniform(-tk.init_offset_xy, tk.init_offset_xy, 2),
            rng.uniform(-tk.init_offset_theta, tk.init_offset_theta),
        ]
    )
    condition = {**fixed_condition(cfg, speed, float(bearing), float(distance)), **drawn}
    return {"motion": motion, "desired": desired, "leader": leader, "offset": offset, "condition": condition}


def follower_start(leader: np.ndarray, desired: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """The follower's start pose: its slot behind ``leader`` moved by ``offset`` (dx, dy, dtheta)."""
    follower = slot_pose(leader, desired)
    follower[:2] += offset[:2]
    follower[2] = wrap_scalar(follower[2] + offset[2])
    return follower


class LeaderFollowerEnv(gym.Env):
    metadata = {"render_modes": []}  # noqa: RUF012 -- gymnasium declares it an instance attribute

    def __init__(
        self,
        config: EnvConfig | None = None,
        max_speed: float | None = None,
        leader_mode: str | None = None,
        desired_bearing_deg: float | None = None,
        leader_motion: Any = None,
        render_mode: str | None = None,
        topology: str = "predecessor",
    ) -> None:
        self.cfg = config or EnvConfig()
        self.max_speed = max_speed
        self.leader_mode = leader_mode
        self.fixed_bearing = desired_bearing_deg
        self.fixed_motion = as_leader_path(leader_motion) if leader_motion is not None else None
        # under leader_predecessor the follower also hears its root -- here its own leader (the chain-trained
        # policies' evaluation pair); the observation then has 9 columns (see FormationCore)
        self.core = FormationCore(
            self.cfg, [LEADER, FOLLOWER], {FOLLOWER: LEADER}, broadcast=[topology == "leader_predecessor"]
        )
        self.observation_space: gym.spaces.Box = gym.spaces.Box(-1.0, 1.0, (self.core.obs_dim,), np.float32)
        self.action_space: gym.spaces.Box = gym.spaces.Box(-1.0, 1.0, (3,), np.float32)
        self.max_steps = int(round(self.cfg.task.episode_s * self.cfg.world.control_hz))
        self.robot_names = [LEADER, FOLLOWER]
        self.leader_of = {FOLLOWER: LEADER}
        self.follower_names = [FOLLOWER]
        self.steps = 0

    @property
    def motion(self) -> LeaderPath | None:
        return self.core.motions[0]

    @property
    def desired(self) -> np.ndarray:
        return self.core.desired[0].copy()

    @property
    def world(self) -> World:
        return self.core.world

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        opts = options or {}
        ep = draw_pair_episode(self.np_random, self.cfg, self.max_speed, self.leader_mode, self.fixed_bearing)
        motion = opts.get("leader_motion", self.fixed_motion)
        motion = as_leader_path(motion) if motion is not None else ep["motion"]
        desired, leader = ep["desired"], ep["leader"]
        if "leader_start" in opts:
            leader = np.asarray(opts["leader_start"], float).copy()
        elif getattr(motion, "start_pose", None) is not None:
            leader = np.asarray(motion.start_pose, float).copy()
        offset = np.asarray(opts.get("follower_offset", ep["offset"]), float)
        follower = follower_start(leader, desired, offset)
        obs = self.core.reset(
            np.stack([leader, follower]), desired[None], [motion], self.np_random, conditions=[ep["condition"]]
        )
        self.steps = 0
        return obs[0], self._info(self.core.info(rel=self.core.reset_relative))

    @property
    def privileged_dim(self) -> int:
        return self.core.privileged_dim

    def privileged_state(self) -> np.ndarray:
        """(privileged_dim,) training-only simulator state of the pair (see ``FormationCore.privileged_state``)."""
        return self.core.privileged_state()[0]

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict]:
        obs, reward, oob, info = self.core.step(np.asarray(action, float)[None])
        self.steps += 1
        terminated = bool(self.cfg.task.terminate_on_bounds and oob[0])
        truncated = self.steps >= self.max_steps
        return obs[0], float(reward[0]), terminated, truncated, self._info(info)

    @staticmethod
    def _info(core_info: dict) -> dict:
        """The core's info for the one follower: per-follower arrays become the follower's values."""
        info = dict(core_info)
        for k in ("relative_pose", "measured_relative_pose", "desired_relative_pose", "follower_command"):
            info[k] = core_info[k][0]
        for k in ("distance_error", "angle_error", "packet_age_s", "stamp_age_s"):
            info[k] = float(core_info[k][0])
        info["link_bad"] = bool(core_info["link_bad"][0])
        info["time"] = float(core_info["time"][0])
        info["leader_mode"] = core_info["leader_mode"][0]
        info["condition"] = core_info["condition"][0]
        return info
