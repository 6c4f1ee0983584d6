"""The one simulation core: N robots in one SAPIEN world on a leader->follower forest.

Every environment is a face over :class:`FormationCore`:

- ``LeaderFollowerEnv`` -- one tree of two robots (the training and Fig. 8/9 task);
- ``FormationEnv`` -- one tree of N robots from a formation config (Fig. 7, the V shape);
- ``VecLeaderFollowerEnv`` -- K independent leader-follower pairs in one scene (vectorised
  training collection); each pair is its own collision group, so pairs never touch.

Per follower (edge) the core keeps the desired relative pose and a sensor (noise + delay), and
computes the paper's Eq. (9) observation, Eq. (11) reward and the bounds test from the edge's
leader only. Per root it keeps a :class:`~repro.sim.leader.LeaderPath` and the time since that
tree's reset. ``step`` returns arrays indexed by follower plus an ``info`` dict holding
everything a trace needs (poses, twists, wheel angles, relative poses, errors, commands,
leader modes), so one rollout function (``repro.rollout``) serves every experiment.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from repro.config import EnvConfig
from repro.envs import task as T
from repro.sim import condition as C
from repro.sim.kinematics import body_to_world_velocity, relative_pose
from repro.sim.leader import LeaderPath
from repro.sim.link import make_sensor
from repro.sim.world import World


@dataclass(frozen=True)
class Tree:
    """One leader->follower tree: its root and its robots (indices into the core's robots)."""

    root: int
    robots: tuple[int, ...]


class FormationCore:
    def __init__(
        self,
        cfg: EnvConfig,
        names: list[str],
        leader_of: dict[str, str],
        separate_trees: bool = False,
        broadcast: list[bool] | None = None,
        separate_robots: bool = False,
    ):
        """``leader_of`` maps follower -> leader name; the graph must be a forest (the caller validates).

        ``separate_trees``: robots of different trees never collide (K pairs in one scene);
        ``separate_robots``: no two robots collide (the chain training scene).
        ``broadcast``: per follower (in ``follower_names`` order), whether it also hears its root
        leader (the ``leader_predecessor`` topology): its observation then has 9 columns -- Eq. (9)
        of its own leader, the same error against its slot in the root's frame (:func:`task.root_error`),
        and the root's twist in the follower frame over the command half-range -- the root's pose and
        twist passing through a sensor with the same delay, loss and noise as the leader's. Followers
        without it get zeros there. Without any broadcast the observation is the paper's 3 columns."""
        self.cfg = cfg
        self.names = list(names)
        self.index = {n: i for i, n in enumerate(self.names)}
        self.follower_names = [n for n in self.names if n in leader_of]
        self.followers = np.array([self.index[f] for f in self.follower_names], dtype=np.int64)
        self.leaders = np.array([self.index[leader_of[f]] for f in self.follower_names], dtype=np.int64)
        self.leader_of = dict(leader_of)
        self.trees = self._trees()
        self.tree_of = np.empty(len(self.names), dtype=np.int64)
        for k, tr in enumerate(self.trees):
            self.tree_of[list(tr.robots)] = k
        groups = (
            [int(self.tree_of[i]) for i in range(len(self.names))]
            if separate_trees
            else list(range(len(self.names)))
            if separate_robots
            else None
        )
        self.world = World(cfg, self.names, groups)
        self.tree_edges = [self._edges_of([k]) for k in range(len(self.trees))]  # each tree's followers (edges)
        self.sensors = [make_sensor(cfg.sensing, cfg.world.control_dt) for _ in self.follower_names]
        self.desired = np.zeros((len(self.follower_names), 3))
        self.motions: list[LeaderPath | None] = [None] * len(self.trees)
        self.steps = np.zeros(len(self.trees), dtype=np.int64)  # control steps since each tree's reset
        self.commands = np.zeros((len(self.follower_names), 3))
        self.rngs = [np.random.default_rng(0) for _ in self.trees]  # sensor noise, one stream per tree
        # the condition each tree runs in: the config's until a reset names another (randomised training)
        self.conditions = [C.fixed_condition(cfg, None, 0.0, cfg.task.desired_distance) for _ in self.trees]
        self.broadcast = np.array(broadcast if broadcast is not None else [False] * len(self.follower_names), bool)
        self.broadcasting = bool(self.broadcast.any())
        self.obs_dim = 9 if self.broadcasting else 3
        lo, hi = T.action_limits(cfg.robot)
        self._half_range = (hi - lo) / 2.0  # twists in observations are over the command half-range (Eq. 10's scale)
        self.root_of_edge = np.array([self.trees[self.tree_of[fi]].root for fi in self.followers], dtype=np.int64)
        self.root_sensors = [make_sensor(cfg.sensing, cfg.world.control_dt) for _ in self.follower_names]
        self.twist_sensors = [make_sensor(cfg.sensing, cfg.world.control_dt) for _ in self.follower_names]
        self.root_desired = np.zeros((len(self.follower_names), 3))
        # the broadcast's noise and losses draw from a child of each tree's stream (Generator.spawn does not
        # advance the parent), so a follower's Eq. (9) channel is the same with or without the broadcast
        self.broadcast_rngs = [np.random.default_rng(0) for _ in self.trees]
        self._obs = np.zeros((len(self.follower_names), self.obs_dim), np.float32)
        self._measured = np.zeros((len(self.follower_names), 3))

    def _trees(self) -> list[Tree]:
        def root_of(n: str) -> str:
            while n in self.leader_of:
                n = self.leader_of[n]
            return n

        roots = [n for n in self.names if n not in self.leader_of]
        return [Tree(self.index[r], tuple(self.index[n] for n in self.names if root_of(n) == r)) for r in roots]

    # ----------------------------------------------------------------- queries
    @property
    def dt(self) -> float:
        return self.cfg.world.control_dt

    def tree_time(self, k: int) -> float:
        return float(self.steps[k]) * self.dt

    def relative(self, poses: np.ndarray) -> np.ndarray:
        """(F, 3) true relative pose of each follower's leader in the follower frame (Eq. 2, 5)."""
        return np.array(
            [relative_pose(poses[li], poses[fi]) for li, fi in zip(self.leaders, self.followers, strict=True)]
        ).reshape(-1, 3)

    def _edges_of(self, trees: Iterable[int]) -> list[int]:
        ts = set(trees)
        return [e for e, fi in enumerate(self.followers) if self.tree_of[fi] in ts]

    # ----------------------------------------------------------------- reset / step
    def reset(
        self,
        poses: np.ndarray,
        desired: np.ndarray,
        motions: list[LeaderPath],
        rng: np.random.Generator | list[np.random.Generator],
        trees: list[int] | None = None,
        conditions: list[dict] | None = None,
    ) -> np.ndarray:
        """Reset whole trees (default: all, in order): robot poses (N_t, 3) of those trees' robots in
        core order, desired relative poses (F_t, 3) of their followers, one leader path and one
        random stream (sensor noise) per tree, and optionally one condition per tree
        (``repro.sim.condition``: its followers' sensors and plant are set to it). Returns the (F, 3)
        observations of every follower (the reset trees' are fresh)."""
        trees = list(range(len(self.trees))) if trees is None else list(trees)
        if sorted(trees) != trees:
            raise ValueError("trees must be given in increasing order")
        rngs = rng if isinstance(rng, (list, tuple)) else [rng] * len(trees)
        for k, r in zip(trees, rngs, strict=True):
            self.rngs[k] = r
            if self.broadcasting:
                self.broadcast_rngs[k] = r.spawn(1)[0]
        robots = sorted(i for k in trees for i in self.trees[k].robots)
        self.world.reset(np.asarray(poses, float).reshape(-1, 3), None if len(trees) == len(self.trees) else robots)
        for k, m in zip(trees, motions, strict=True):
            self.motions[k] = m
            self.steps[k] = 0
        if conditions is not None:
            for k, cond in zip(trees, conditions, strict=True):
                self._apply_condition(k, cond)
        edges = self._edges_of(trees)
        self.desired[edges] = np.asarray(desired, float).reshape(-1, 3)
        self.commands[edges] = 0.0
        # the sensors start from the commanded poses in float64 (the world stores float32)
        full = self.world.poses()
        full[robots] = np.asarray(poses, float).reshape(-1, 3)
        rel = self.reset_relative = self.relative(full)
        if self.broadcasting:
            want = T.root_desired_poses(
                {f: self.leader_of[f] for f in self.follower_names},
                {f: self.desired[e] for e, f in enumerate(self.follower_names)},
            )
            self.root_desired[edges] = [want[self.follower_names[e]] for e in edges]
            root_rel, root_twist = self._root_truth(full, np.zeros((len(self.names), 3)))
        for e in edges:
            self._measured[e] = self.sensors[e].reset(rel[e], self._rng_of(e))
            self._obs[e, :3] = T.normalized_state(self._measured[e], self.desired[e], self.cfg.task)
            if self.broadcast[e]:
                rng = self.broadcast_rngs[self.tree_of[self.followers[e]]]
                root_m = self.root_sensors[e].reset(root_rel[e], rng)
                self._obs[e, 3:] = self._broadcast_obs(e, root_m, self.twist_sensors[e].reset(root_twist[e], rng))
        return self._obs.copy()

    def _root_truth(self, poses: np.ndarray, twists: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(F, 3) true pose of each follower's root in the follower frame, and the root's body twist."""
        return (
            np.array(
                [relative_pose(poses[r], poses[fi]) for r, fi in zip(self.root_of_edge, self.followers, strict=True)]
            ).reshape(-1, 3),
            np.asarray(twists, float)[self.root_of_edge].reshape(-1, 3),
        )

    def _broadcast_obs(self, e: int, root_rel: np.ndarray, root_twist: np.ndarray) -> np.ndarray:
        """Columns 3-8 of a broadcast follower's observation, from the measured root pose and twist."""
        err = T.normalized_error(T.root_error(root_rel, self.root_desired[e]), self.cfg.task)
        twist_f = body_to_world_velocity(root_rel, root_twist) / self._half_range  # rotated by the root's heading here
        return np.concatenate([err, np.clip(twist_f, -1.0, 1.0)]).astype(np.float32)

    def _apply_condition(self, k: int, cond: dict) -> None:
        sensing = C.sensing_config(self.cfg, cond)
        for e in self._edges_of([k]):
            if self.sensors[e].cfg != sensing:
                self.sensors[e] = make_sensor(sensing, self.dt)
                self.root_sensors[e] = make_sensor(sensing, self.dt)
                self.twist_sensors[e] = make_sensor(sensing, self.dt)
            self.world.set_plant(int(self.followers[e]), cond["mass_scale"], cond["accel_limit_scale"])
        self.conditions[k] = dict(cond)

    def _rng_of(self, edge: int) -> np.random.Generator:
        return self.rngs[self.tree_of[self.followers[edge]]]

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict]:
        """Apply (F, 3) normalised actions (Eq. 10) and advance one control period.

        Returns (obs (F, 3), reward (F,), out_of_bounds (F,), info)."""
        actions = np.asarray(actions, float).reshape(-1, 3)
        for e, fi in enumerate(self.followers):
            self.commands[e] = self.world.set_command(int(fi), T.denormalize_action(actions[e], self.cfg.robot))
        poses = self.world.poses()
        for k, tr in enumerate(self.trees):
            motion = self.motions[k]
            if motion is None:
                raise RuntimeError("step() before reset(): a tree has no leader path")
            self.world.set_command(tr.root, motion.twist(self.tree_time(k), poses[tr.root]))
        self.world.step()
        self.steps += 1
        poses = self.world.poses()
        rel = self.relative(poses)
        tk = self.cfg.task
        obs = np.zeros((len(self.follower_names), self.obs_dim), np.float32)
        reward = np.empty(len(self.follower_names))
        oob = np.empty(len(self.follower_names), dtype=bool)
        if self.broadcasting:
            root_rel, root_twist = self._root_truth(poses, self.world.body_twists())
        for e in range(len(self.follower_names)):
            self._measured[e] = self.sensors[e].push(rel[e], self._rng_of(e))
            obs[e, :3] = T.normalized_state(self._measured[e], self.desired[e], tk)
            if self.broadcast[e]:
                rng = self.broadcast_rngs[self.tree_of[self.followers[e]]]
                obs[e, 3:] = self._broadcast_obs(
                    e, self.root_sensors[e].push(root_rel[e], rng), self.twist_sensors[e].push(root_twist[e], rng)
                )
            reward[e] = T.formation_reward(rel[e], self.desired[e], tk)
            oob[e] = T.out_of_bounds(rel[e], self.desired[e], tk)
        self._obs = obs
        return obs.copy(), reward, oob, self.info(poses, rel)

    PRIVILEGED_DIM = 9  # without randomisation

    @property
    def privileged_dim(self) -> int:
        """Columns of :meth:`privileged_state`: 9, plus the condition's features under ``randomize:``."""
        return self.PRIVILEGED_DIM + (C.FEATURE_DIM if self.cfg.randomize is not None else 0)

    def privileged_state(self) -> np.ndarray:
        """(F, privileged_dim) simulator state a training-only critic may read (never the deployed controller).

        Per follower: the *true* (noise-free, undelayed) Eq. (9) observation, the leader's achieved
        twist rotated into the follower frame, and the follower's own achieved body twist; twists
        are divided by the follower's command half-range (Eq. 10 scale), so all lie near [-1, 1].
        With these the state of the pair is Markov, whatever the sensing delay and noise."""
        poses, twists = self.world.poses(), self.world.body_twists()
        rel = self.relative(poses)
        half = self._half_range
        out = np.empty((len(self.follower_names), self.privileged_dim), np.float32)
        for e, (li, fi) in enumerate(zip(self.leaders, self.followers, strict=True)):
            leader_in_f = body_to_world_velocity(
                rel[e], twists[li]
            )  # rotated by the leader's heading in the follower frame
            out[e, :3] = T.normalized_state(rel[e], self.desired[e], self.cfg.task)
            out[e, 3:6] = leader_in_f / half
            out[e, 6:9] = twists[fi] / half
            if self.cfg.randomize is not None:
                out[e, 9:] = C.features(self.conditions[self.tree_of[fi]])
        return out

    def _conditions_now(self, ages: np.ndarray) -> list[dict]:
        """Each tree's condition, with the true age of each of its followers' measurements in use (``packet_age_s``,
        from ``ages``, per follower in core order) and, on a scheduled link, the base delay in force now
        (``delay_now_s``)."""
        out = []
        for c, edges in zip(self.conditions, self.tree_edges, strict=True):
            d = dict(c)
            d["packet_age_s"] = [float(ages[e]) for e in edges]
            if edges and self.sensors[edges[0]].cfg.events:  # the config's schedule, or the episode's drawn one
                d["delay_now_s"] = self.sensors[edges[0]].delay_now()
            out.append(d)
        return out

    def info(self, poses: np.ndarray | None = None, rel: np.ndarray | None = None) -> dict:
        """Everything a trace needs about the current state."""
        ages = np.array([s.age_s for s in self.sensors])
        poses = self.world.poses() if poses is None else poses
        rel = self.relative(poses) if rel is None else rel
        return {
            "time": np.array([self.tree_time(k) for k in range(len(self.trees))]),
            "poses": poses,
            "twists": self.world.body_twists(),
            "wheel_angles": self.world.wheel_angles(),
            "relative_pose": rel,
            "measured_relative_pose": self._measured.copy(),
            "desired_relative_pose": self.desired.copy(),
            "distance_error": np.array([T.distance_error(r, d) for r, d in zip(rel, self.desired, strict=True)]),
            "angle_error": np.array([T.angle_error(r, d) for r, d in zip(rel, self.desired, strict=True)]),
            "follower_command": self.commands.copy(),
            "leader_mode": [m.mode_at(self.tree_time(k)) if m is not None else "" for k, m in enumerate(self.motions)],
            "condition": self._conditions_now(ages),
            # the link (repro.sim.link): the true age of each follower's measurement in use, the age a follower with
            # synchronised clocks reads from its stamp (off by sensing.clock_sync_s), and the channel's burst state
            "packet_age_s": ages,
            "stamp_age_s": ages + self.cfg.sensing.clock_sync_s,
            "link_bad": np.array([s.bad for s in self.sensors], dtype=bool),
        }
