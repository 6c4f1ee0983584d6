"""The collection scene of a residual policy: each pair's action is the actor's residual; the env gets the total.

:class:`ResidualVecEnv` wraps a :class:`~repro.envs.formation.VecLeaderFollowerEnv` with one
:class:`~repro.control.residual.ResidualComposer` per pair (its own base controller, built from the
nominal config). Its observations are the residual actor's features (13 columns), its actions the
residuals in [-1, 1]^3; the replay buffer stores both, so the SAC update is the ordinary one.
"""
from __future__ import annotations

import numpy as np

from repro.config import EnvConfig, ResidualSettings
from repro.control.residual import FEATURES


class ResidualVecEnv:
    def __init__(self, vec, settings: ResidualSettings, env_cfg: EnvConfig):
        from repro.control.factory import make_composer
        self.vec, self.cfg = vec, vec.cfg
        self.num_pairs = vec.num_pairs
        self.composers = [make_composer(settings.base, settings.bound, env_cfg) for _ in range(self.num_pairs)]
        self.obs_dim = FEATURES

    @property
    def core(self):
        return self.vec.core

    @property
    def privileged_dim(self) -> int:
        return self.vec.privileged_dim

    def privileged_state(self) -> np.ndarray:
        return self.vec.privileged_state()

    def _features(self, obs: np.ndarray, pairs) -> np.ndarray:
        out = self._last if hasattr(self, "_last") else np.zeros((self.num_pairs, FEATURES), np.float32)
        for k in pairs:
            out[k] = self.composers[k].features(obs[k])
        self._last = out
        return out.copy()

    def reset_pairs(self, pairs: list[int], seeds: list[int]) -> np.ndarray:
        obs = self.vec.reset_pairs(pairs, seeds)
        for k in pairs:
            self.composers[k].reset()
        return self._features(obs, pairs)

    def step(self, residuals: np.ndarray):
        total = np.stack([c.compose(r) for c, r in zip(self.composers, np.asarray(residuals, np.float32))])
        obs, reward, term, trunc, info = self.vec.step(total)
        return self._features(obs, range(self.num_pairs)), reward, term, trunc, info
