"""repro: reproduction of Li et al. (2024), recurrent SAC for leader-follower formation control.

Layout (data flows one way):
  config -> sim (kinematics, world, leader, sensing) -> envs (leader_follower, formation)
  -> control (PID, trained policies) / learn (networks, buffer, sac, train)
  -> experiments (rollouts, summaries) -> viz (recording, figures) -> cli
"""

__version__ = "0.1.0"
