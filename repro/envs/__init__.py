"""Gymnasium environments over one simulation core (``repro.envs.core``).

``repro/LeaderFollower-v0`` is registered by ``import repro`` (this package's parent), with the K-pair
scene as its vector entry point (``gym.make_vec(..., vectorization_mode="vector_entry_point")``).
``FormationParallelEnv`` (PettingZoo) and ``LeaderFollowerVectorEnv`` live in ``repro.envs.multi_agent``
and are imported on first use, so ``import repro.envs`` does not import PettingZoo."""

from typing import Any

import repro  # noqa: F401  (registers the environment)

__all__ = ["FormationParallelEnv", "LeaderFollowerVectorEnv"]


def __getattr__(name: str) -> Any:
    if name in __all__:
        from repro.envs import multi_agent

        return getattr(multi_agent, name)
    raise AttributeError(f"module 'repro.envs' has no attribute {name!r}")
