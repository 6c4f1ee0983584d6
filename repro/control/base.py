"""The controller protocol and the safety wrapper every experiment uses.

A controller maps the Eq. (9) observation to an Eq. (10) action in [-1, 1]^3 and keeps any
memory it needs between calls; ``reset()`` clears it at every episode start.
"""

from __future__ import annotations

import logging
from typing import Protocol

import numpy as np

log = logging.getLogger("repro.control")


class Controller(Protocol):
    name: str

    def reset(self) -> None: ...

    def act(self, obs: np.ndarray) -> np.ndarray: ...


class SafeController:
    """Guards a controller's inputs and outputs.

    - A NaN or infinite observation commands zero velocity (the action that maps to a twist
      of 0 under Eq. 10), and is logged once.
    - An observation outside ``obs_bound`` (the trained bounds) is clipped to them; ``flags``
      reports it for the step. The bound is Eq. (9)'s (the first 3 columns); a broadcast's columns
      (``leader_predecessor``) pass as they are, within the env's [-1, 1].
    - A non-finite action from the inner controller also becomes the stop action.
    """

    def __init__(self, inner: Controller, stop_action: np.ndarray, obs_bound: float | None = None):
        self.inner = inner
        self.name = inner.name
        self.stop_action = np.asarray(stop_action, np.float32)
        self.obs_bound = obs_bound
        self.flags: dict[str, bool] = {"nonfinite_obs": False, "obs_clipped": False}
        self._warned = False

    def reset(self) -> None:
        self.inner.reset()

    def act(self, obs: np.ndarray) -> np.ndarray:
        obs = np.asarray(obs, np.float32)
        self.flags = {"nonfinite_obs": False, "obs_clipped": False}
        if not np.isfinite(obs).all():
            self.flags["nonfinite_obs"] = True
            if not self._warned:
                log.warning("%s: non-finite observation %s; commanding zero velocity", self.name, obs)
                self._warned = True
            return self.stop_action.copy()
        if self.obs_bound is not None and np.abs(obs[:3]).max() > self.obs_bound:
            self.flags["obs_clipped"] = True
            obs = np.concatenate([np.clip(obs[:3], -self.obs_bound, self.obs_bound), obs[3:]])
        action = np.asarray(self.inner.act(obs), np.float32)
        if not np.isfinite(action).all():
            return self.stop_action.copy()
        return action.clip(-1.0, 1.0)


class OwnLeaderOnly:
    """Feeds a controller that reads the paper's Eq. (9) only the first 3 columns of a richer
    observation (the ``leader_predecessor`` topology's), so it sees exactly what it was built for."""

    def __init__(self, inner):
        self.inner, self.name = inner, inner.name

    @property
    def flags(self) -> dict:
        return getattr(self.inner, "flags", {})

    def reset(self) -> None:
        self.inner.reset()

    def act(self, obs: np.ndarray) -> np.ndarray:
        return self.inner.act(np.asarray(obs)[:3])
