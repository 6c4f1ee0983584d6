"""A formation trace: everything a recording, a figure or a summary needs, as plain arrays.

Both experiments produce one: random motion (2 robots, one edge) and the V shape (5 robots,
four edges). Robot 0 is the root leader.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from repro.sim.kinematics import slot_pose


@dataclass
class Trace:
    experiment: str
    controller: str
    seed: int
    names: list[str]
    leader_of: dict[str, str]  # follower -> its leader
    desired: dict[str, np.ndarray]  # follower -> desired relative pose (3,)
    times: np.ndarray  # (T+1,)
    poses: np.ndarray  # (T+1, N, 3)
    wheel_angles: np.ndarray  # (T+1, N, 4)
    relative: dict[str, np.ndarray]  # (T+1, 3)
    distance_error: dict[str, np.ndarray]  # (T+1,)
    angle_error: dict[str, np.ndarray]  # (T+1,) rad
    commands: dict[str, np.ndarray]  # (T, 3) follower twist sent to the drives
    achieved: dict[str, np.ndarray]  # (T+1, 3) follower body twist measured
    latency_ns: dict[str, np.ndarray]  # (T,) controller time per step
    leader_modes: list[str] = field(default_factory=list)  # (T+1,)
    meta: dict = field(default_factory=dict)

    @property
    def followers(self) -> list[str]:
        return list(self.leader_of)

    def slots(self, follower: str) -> np.ndarray:
        """(T+1, 3) world pose where ``follower`` should be, given its leader's pose at each step."""
        li = self.names.index(self.leader_of[follower])
        return np.array([slot_pose(p, self.desired[follower]) for p in self.poses[:, li]])
