"""Gymnasium environments. Importing this package registers ``repro/LeaderFollower-v0``."""
import gymnasium as gym

if "repro/LeaderFollower-v0" not in gym.registry:
    gym.register(id="repro/LeaderFollower-v0", entry_point="repro.envs.leader_follower:LeaderFollowerEnv")
