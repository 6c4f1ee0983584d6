"""Episode-based replay buffer (paper 3.3, SPEC section 4).

One item is a whole episode: observations (T+1, obs_dim) -- the last one is the observation
after the final action --, actions (T, act_dim), rewards (T,), and whether the episode ended
in a true terminal state (time-limit truncation is *not* a terminal: the value bootstraps).

Sampling picks ``batch`` episodes uniformly at random, a random start in each, and a window of
``burn_in + seq_len`` steps. The LSTM runs the whole window from a zero state; the loss mask
is zero on burn-in steps (unless the window starts at the episode start, where the zero state
is the true one) and past the episode end. With ``burn_in = 0`` this is exactly the paper's
scheme. Starts are drawn uniformly in [-burn_in, T - 1] and clamped at 0, so every step of an
episode is about equally likely to carry loss. With ``from_start`` every window starts at step 0:
with ``seq_len`` >= the episode length that is whole-episode training (pomdp-baselines).

Memory: ``4 * (2 * obs_dim + act_dim + 1)`` bytes per transition (float32), i.e. 40 B for the
3-D observation and action here, so 200k transitions take ~8 MB.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np


@dataclass
class Episode:
    obs: np.ndarray  # (T+1, obs_dim)
    act: np.ndarray  # (T, act_dim)
    rew: np.ndarray  # (T,)
    terminal: bool

    def __len__(self) -> int:
        return len(self.rew)


@dataclass
class SequenceBatch:
    obs: np.ndarray  # (B, W+1, obs_dim)
    act: np.ndarray  # (B, W, act_dim)
    prev_act: np.ndarray  # (B, W+1, act_dim): action before each observation (zero at episode start)
    rew: np.ndarray  # (B, W)
    done: np.ndarray  # (B, W) 1 where the step ends the episode in a terminal state
    mask: np.ndarray  # (B, W) 1 where the step carries loss
    starts: np.ndarray  # (B,) start index in each episode
    episode_ids: np.ndarray  # (B,)


class EpisodeReplayBuffer:
    def __init__(self, capacity_transitions: int, obs_dim: int, act_dim: int):
        self.capacity = int(capacity_transitions)
        self.obs_dim, self.act_dim = obs_dim, act_dim
        self.episodes: deque[Episode] = deque()
        self.transitions = 0
        self.added = 0  # episodes ever added

    def __len__(self) -> int:
        return len(self.episodes)

    def add(self, obs, act, rew, terminal: bool) -> None:
        ep = Episode(
            np.asarray(obs, np.float32), np.asarray(act, np.float32), np.asarray(rew, np.float32), bool(terminal)
        )
        if ep.obs.shape != (len(ep) + 1, self.obs_dim) or ep.act.shape != (len(ep), self.act_dim) or len(ep) == 0:
            raise ValueError(f"bad episode shapes obs {ep.obs.shape} act {ep.act.shape} rew {ep.rew.shape}")
        self.episodes.append(ep)
        self.transitions += len(ep)
        self.added += 1
        while self.transitions > self.capacity and len(self.episodes) > 1:
            self.transitions -= len(self.episodes.popleft())  # oldest first

    def nbytes(self) -> int:
        return sum(e.obs.nbytes + e.act.nbytes + e.rew.nbytes for e in self.episodes)

    def sample(
        self, batch: int, seq_len: int, burn_in: int, rng: np.random.Generator, from_start: bool = False
    ) -> SequenceBatch:
        """``from_start``: every window starts at the episode's first step (whole-episode training
        when ``seq_len`` >= the episode length), so the LSTM trains on the states it acts with."""
        W = burn_in + seq_len
        B = batch
        obs = np.zeros((B, W + 1, self.obs_dim), np.float32)
        act = np.zeros((B, W, self.act_dim), np.float32)
        prev = np.zeros((B, W + 1, self.act_dim), np.float32)
        rew = np.zeros((B, W), np.float32)
        done = np.zeros((B, W), np.float32)
        mask = np.zeros((B, W), np.float32)
        ids = rng.integers(0, len(self.episodes), B)
        starts = np.empty(B, np.int64)
        for b, i in enumerate(ids):
            ep = self.episodes[i]
            T = len(ep)
            s = 0 if from_start else max(0, int(rng.integers(-burn_in, T)))
            n = min(W, T - s)
            starts[b] = s
            obs[b, : n + 1] = ep.obs[s : s + n + 1]
            obs[b, n + 1 :] = ep.obs[s + n]
            act[b, :n] = ep.act[s : s + n]
            if s > 0:
                prev[b, 0] = ep.act[s - 1]
            prev[b, 1 : n + 1] = ep.act[s : s + n]
            rew[b, :n] = ep.rew[s : s + n]
            if ep.terminal and s + n == T:
                done[b, n - 1] = 1.0
            first = 0 if s == 0 else burn_in
            mask[b, first:n] = 1.0
        return SequenceBatch(obs, act, prev, rew, done, mask, starts, ids)
