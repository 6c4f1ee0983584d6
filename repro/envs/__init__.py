"""Gymnasium environments over one simulation core (``repro.envs.core``).

``repro/LeaderFollower-v0`` is registered by ``import repro`` (this package's parent)."""
import repro  # noqa: F401  (registers the environment)
