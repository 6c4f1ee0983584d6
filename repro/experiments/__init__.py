"""Experiments: rollouts of env + controller into plain arrays, and the paper's runs."""
