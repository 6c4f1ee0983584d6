"""The K-pair scene seen through one adapter per pair (a residual's composer, an actor's extra inputs).

Numpy only: the deployed controllers' modules import it without the simulator."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from repro.envs.core import FormationCore

import numpy as np


class PairsWrapper:
    """A K-pair scene (:class:`~repro.envs.formation.VecLeaderFollowerEnv`) seen through one adapter per pair -- a
    residual's composer, an
    actor's extra inputs: the learner's observations are ``obs_dim`` features; the privileged state passes through.
    A subclass writes ``reset_pairs`` and ``step``."""

    def __init__(self, vec: Any, adapters: list, obs_dim: int, what: str):
        if len(adapters) != vec.num_pairs:
            raise ValueError(f"need one {what} per pair ({vec.num_pairs}), got {len(adapters)}")
        self.vec, self.cfg, self.num_pairs, self.obs_dim = vec, vec.cfg, vec.num_pairs, int(obs_dim)
        self._last = np.zeros((self.num_pairs, self.obs_dim), np.float32)

    @property
    def core(self) -> FormationCore:
        return self.vec.core

    @property
    def privileged_dim(self) -> int:
        return self.vec.privileged_dim

    def privileged_state(self) -> np.ndarray:
        return self.vec.privileged_state()
