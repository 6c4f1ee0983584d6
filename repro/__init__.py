"""repro: reproduction of Li et al. (2024), recurrent SAC for leader-follower formation control.

Layout: imports run one way, each layer using only those before it (tests/test_layering.py):
  io → extras → config → results → registry → runs → sim → envs → rollout → learn → control → viz → experiments → report/paper → cli
``registry`` names every controller; ``import repro`` registers ``repro/LeaderFollower-v0``.
"""

from importlib import metadata as _metadata

try:  # one version, pyproject.toml's, as installed (./reproduce.sh reinstalls when the two differ)
    __version__ = _metadata.version("repro")
except _metadata.PackageNotFoundError:  # a source tree on sys.path without an install
    __version__ = "0+unknown"

import gymnasium as _gym

if "repro/LeaderFollower-v0" not in _gym.registry:
    _gym.register(
        id="repro/LeaderFollower-v0",
        entry_point="repro.envs.leader_follower:LeaderFollowerEnv",
        vector_entry_point="repro.envs.multi_agent:LeaderFollowerVectorEnv",
    )
