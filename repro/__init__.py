"""repro: reproduction of Li et al. (2024), recurrent SAC for leader-follower formation control.

Layout (data flows one way):
  io, config -> sim (kinematics, world, leader, sensing) -> envs (core, leader_follower, formation)
  -> rollout -> learn (networks, buffer, sac, train, policy) -> control (PID, factory)
  -> experiments (random motion, V shape, ablations, ladder, report) -> viz (recording, figures)
  -> paper (the figures end to end) -> cli
``registry`` names every controller; ``import repro`` registers ``repro/LeaderFollower-v0``.
"""

from importlib import metadata as _metadata

try:  # one version, pyproject.toml's, as installed (./reproduce.sh reinstalls when the two differ)
    __version__ = _metadata.version("repro")
except _metadata.PackageNotFoundError:  # a source tree on sys.path without an install
    __version__ = "0+unknown"

import gymnasium as _gym

if "repro/LeaderFollower-v0" not in _gym.registry:
    _gym.register(id="repro/LeaderFollower-v0", entry_point="repro.envs.leader_follower:LeaderFollowerEnv")
