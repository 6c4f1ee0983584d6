"""Soft actor-critic on sequences: one code path for RSAC (LSTM) and SAC-MLP.

Relation to the paper's Algorithm 1: it is written in the original SAC form with a separate
state-value net V_psi and its target. We implement the now-standard form (Haarnoja et al.
2018b, "SAC: algorithms and applications"): no V network; the soft value of the next state is
computed from the twin target Q networks, V(s') = min_i Q_target_i(s', a') - alpha log pi(a'|s')
with a' ~ pi, and the temperature alpha is learned (the paper's 4.3.1 gives it a learning
rate). Both forms have the same fixed point; the V-less one has one network fewer.

Every sampled sequence starts from a zero LSTM state (SPEC section 3); losses are averaged
over the valid (masked) steps only; a time-limit truncation bootstraps.
"""

from __future__ import annotations

import copy

import numpy as np
import torch
from torch import nn

from repro.learn.buffer import SequenceBatch
from repro.learn.networks import actor_step, build_networks

RESIDUAL_LOG_STD0 = -2.0  # a residual actor's initial log-std (its exploration around the base)


class SACAgent:
    def __init__(
        self,
        obs_dim: int,
        act_dim: int,
        *,
        recurrent: bool,
        hidden: int,
        lr: float = 3e-4,
        gamma: float = 0.99,
        tau: float = 0.005,
        reward_scale: float = 1.0,
        grad_clip: float = 1.0,
        prev_action: bool = False,
        critic_prev_action: bool = False,
        obs_scale: float = 1.0,
        target_entropy: float | None = None,
        privileged_dim: int = 0,
        critic_memory: bool = True,
        caps_temporal: float = 0.0,
        caps_spatial: float = 0.0,
        caps_sigma: float = 0.01,
        residual_bound: float = 0.0,
        base_cols: tuple[int, int] | None = None,
        residual_penalty: float = 0.0,
        seed: int = 0,
        acting_only: bool = False,
    ):
        """``privileged_dim``: the replayed observations carry that many extra columns of simulator
        state after the ``obs_dim`` the actor reads; only the critic (training) reads them: an
        asymmetric actor-critic. ``critic_memory=False`` gives a recurrent actor a feed-forward critic.

        ``caps_temporal`` / ``caps_spatial``: weights of CAPS' smoothness terms on the actor
        (Mysore et al., ICRA 2021), a training-time loss that leaves the reward alone: the mean
        |a_mean(t+1) - a_mean(t)|_1 of consecutive deterministic actions, and the mean
        |a_mean(s) - a_mean(s + N(0, caps_sigma))|_1 under observation noise; 0 = off.

        ``residual_bound`` > 0: the actor is a residual on a classical base (``repro.learn.residual``):
        its mean-action layer starts at zero (the controller starts as its base), its log-std at
        ``RESIDUAL_LOG_STD0`` (it explores near the base), and CAPS acts on the
        total command ``base + residual_bound * a`` with the base's command read from the observation
        columns ``base_cols`` (start, stop). ``residual_penalty``: weight of the mean squared deterministic
        residual (``|tanh(mean)|^2`` over the axes, loss steps): the residual pays for moving away from its
        base, so it stays at zero where the critic sees no gain (a KL to the base, for a fixed std).

        ``acting_only``: an agent that only acts (a collection worker's, its weights loaded each round): no target
        critic and no optimisers (building torch's first optimiser imports torch._dynamo, 2 s)."""
        torch.manual_seed(seed)
        self.obs_dim, self.act_dim = obs_dim, act_dim
        self.privileged_dim, self.critic_memory = int(privileged_dim), bool(critic_memory)
        self.stored_obs_dim = obs_dim + self.privileged_dim  # columns of the replayed observations
        self.recurrent, self.hidden, self.prev_action = recurrent, hidden, prev_action
        self.critic_prev_action = critic_prev_action or prev_action  # what the actor reads, the critic reads too
        self.in_dim = obs_dim + (act_dim if prev_action else 0)
        critic_in = self.stored_obs_dim + (act_dim if self.critic_prev_action else 0)
        self.obs_scale = obs_scale
        self.actor, self.critic = build_networks(
            recurrent,
            self.in_dim,
            act_dim,
            hidden,
            obs_dim,
            obs_scale,
            critic_in,
            critic_recurrent=recurrent and self.critic_memory,
        )
        self.residual_bound, self.base_cols = float(residual_bound), base_cols
        if self.residual_bound:
            with torch.no_grad():  # the residual starts at zero: at the first step the controller is its base
                self.actor.head.mean.weight.zero_()
                self.actor.head.mean.bias.zero_()
                # and explores close to it: std exp(-2) = 0.14 before the squash (about the std SAC's default entropy
                # target -act_dim settles at), not ~1, which would drive a whole quarter of the command range at random
                self.actor.head.log_std.weight.zero_()
                self.actor.head.log_std.bias.fill_(RESIDUAL_LOG_STD0)
        self.log_alpha = torch.zeros(1, requires_grad=True)
        self.target_entropy = -float(act_dim) if target_entropy is None else float(target_entropy)
        if not acting_only:
            self.critic_target = copy.deepcopy(self.critic).requires_grad_(False)
            self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=lr, fused=True)
            self.critic_opt = torch.optim.Adam(self.critic.parameters(), lr=lr, fused=True)
            self.alpha_opt = torch.optim.Adam([self.log_alpha], lr=lr, fused=True)
        self.gamma, self.tau, self.reward_scale, self.grad_clip = gamma, tau, reward_scale, grad_clip
        self.caps_temporal, self.caps_spatial, self.caps_sigma = (
            float(caps_temporal),
            float(caps_spatial),
            float(caps_sigma),
        )
        self.residual_penalty = float(residual_penalty)
        self.updates = 0
        self.reset_state()

    # ----------------------------------------------------------------- acting
    def reset_state(self, n: int = 1) -> None:
        """Zero (h, c) and the previous action of ``n`` parallel episodes: call at every episode start."""
        self._hc = None
        self._last_action = np.zeros((n, self.act_dim), np.float32)

    def override_last_action(self, action: np.ndarray) -> None:
        """Record the action actually taken (e.g. a random warm-up action) as the previous action."""
        self._last_action = np.asarray(action, np.float32).reshape(-1, self.act_dim).copy()

    @torch.no_grad()
    def act(self, obs: np.ndarray, deterministic: bool = True) -> np.ndarray:
        """Observation (obs_dim,) -> action (act_dim,) in [-1, 1], or a batch (K, obs_dim) -> (K, act_dim)
        for K parallel episodes; (h, c) of each is carried to the next call."""
        x = np.asarray(obs, np.float32)
        single = x.ndim == 1
        x = x.reshape(-1, self.obs_dim)
        last = np.broadcast_to(self._last_action, (len(x), self.act_dim)) if self.prev_action else None
        action, self._hc = actor_step(self.actor, x, last, self._hc, deterministic)
        self._last_action = action.astype(np.float32)
        return action[0] if single else action

    # --------------------------------------------------------------- learning
    def _inputs(self, batch: SequenceBatch, with_prev_action: bool, privileged: bool = False) -> torch.Tensor:
        obs = torch.from_numpy(batch.obs)
        if not privileged:
            obs = obs[..., : self.obs_dim]
        if with_prev_action:
            obs = torch.cat([obs, torch.from_numpy(batch.prev_act)], -1)
        return obs

    def update(self, batch: SequenceBatch) -> dict[str, float]:
        x = self._inputs(batch, self.prev_action)  # actor input (B, W+1, in)
        xc = self._inputs(batch, self.critic_prev_action, privileged=True)  # critic input
        act = torch.from_numpy(batch.act)
        rew = torch.from_numpy(batch.rew) * self.reward_scale
        done = torch.from_numpy(batch.done)
        mask = torch.from_numpy(batch.mask)
        n_valid = mask.sum().clamp(min=1.0)
        alpha = self.log_alpha.exp().detach()

        # one actor pass over the whole window: steps 1..W give the target's next actions (detached),
        # steps 0..W-1 the policy loss; the two are independent samples of the same distributions
        a_all, logp_all, _ = self.actor(x)
        a_next, logp_next = a_all[:, 1:].detach(), logp_all[:, 1:].detach()
        a_new, logp = a_all[:, :-1], logp_all[:, :-1]
        if self.critic.recurrent:  # the critic's LSTM needs every step of the window, burn-in included
            feat_now = self.critic.features(xc)[:, :-1]
            with torch.no_grad():
                feat_next = self.critic_target.features(xc)[:, 1:]
            a_pi, logp_pi, w = a_new, logp, mask
        else:  # a feed-forward critic is evaluated on the loss-carrying steps only: masked rows add exactly zero
            keep = mask > 0
            feat_now, feat_next = self.critic.features(xc[:, :-1][keep]), self.critic_target.features(xc[:, 1:][keep])
            act, rew, done, a_next, logp_next = act[keep], rew[keep], done[keep], a_next[keep], logp_next[keep]
            a_pi, logp_pi, w = a_new[keep], logp[keep], mask[keep]
        with torch.no_grad():
            q1_t, q2_t = self.critic_target.q(feat_next, a_next)
            v_next = torch.min(q1_t, q2_t) - alpha * logp_next
            target = rew + self.gamma * (1.0 - done) * v_next

        q1, q2 = self.critic.q(feat_now, act)
        critic_loss = ((((q1 - target) ** 2 + (q2 - target) ** 2) * w).sum()) / n_valid
        self.critic_opt.zero_grad()
        critic_loss.backward()
        critic_lstm_norm = self._lstm_grad_norm(self.critic)
        nn.utils.clip_grad_norm_(self.critic.parameters(), self.grad_clip)
        self.critic_opt.step()

        q1_pi, q2_pi = self.critic.q(feat_now.detach(), a_pi)
        actor_loss = ((alpha * logp_pi - torch.min(q1_pi, q2_pi)) * w).sum() / n_valid
        penalty = {}
        if (
            self.residual_penalty
        ):  # the actor pass above left its mean layer's output in head.last_mean (before CAPS' pass)
            penalty["residual_l2"] = (
                (torch.tanh(self.actor.head.last_mean[:, :-1]) ** 2).sum(-1) * mask
            ).sum() / n_valid
            actor_loss = actor_loss + self.residual_penalty * penalty["residual_l2"]
        smooth = self._caps(x, mask, n_valid) if (self.caps_temporal or self.caps_spatial) else {}
        if smooth:
            actor_loss = (
                actor_loss + self.caps_temporal * smooth["caps_temporal"] + self.caps_spatial * smooth["caps_spatial"]
            )
        smooth.update(penalty)
        self.actor_opt.zero_grad()
        actor_loss.backward()
        actor_lstm_norm = self._lstm_grad_norm(self.actor)
        nn.utils.clip_grad_norm_(self.actor.parameters(), self.grad_clip)
        self.actor_opt.step()

        alpha_loss = -(self.log_alpha * ((logp.detach() + self.target_entropy) * mask)).sum() / n_valid
        self.alpha_opt.zero_grad()
        alpha_loss.backward()
        self.alpha_opt.step()

        with torch.no_grad():
            for p, pt in zip(self.critic.parameters(), self.critic_target.parameters(), strict=True):
                pt.mul_(1.0 - self.tau).add_(p, alpha=self.tau)
        self.updates += 1
        return {
            "critic_loss": float(critic_loss.detach()),
            "actor_loss": float(actor_loss.detach()),
            "alpha": float(alpha),
            "q_mean": float((q1.detach() * w).sum() / n_valid),
            "entropy": float(-(logp.detach() * mask).sum() / n_valid),
            "actor_lstm_grad_norm": actor_lstm_norm,
            "critic_lstm_grad_norm": critic_lstm_norm,
            **{k: float(v.detach()) for k, v in smooth.items()},
        }

    def _caps(self, x: torch.Tensor, mask: torch.Tensor, n_valid: torch.Tensor) -> dict[str, torch.Tensor]:
        """CAPS' temporal and spatial terms on the actor pass just made (its mean actions) over loss steps."""
        mean_a = self._commanded(x, torch.tanh(self.actor.head.last_mean))  # deterministic commands (B, W+1, act)
        temporal = ((mean_a[:, 1:] - mean_a[:, :-1]).abs().sum(-1) * mask).sum() / n_valid
        spatial = torch.zeros(())
        if self.caps_spatial:
            noisy = x.clone()
            noisy[..., : self.obs_dim] += self.caps_sigma * torch.randn_like(noisy[..., : self.obs_dim])
            self.actor(noisy, with_logp=False)
            noisy_a = self._commanded(x, torch.tanh(self.actor.head.last_mean))
            spatial = ((noisy_a[:, :-1] - mean_a[:, :-1]).abs().sum(-1) * mask).sum() / n_valid
        return {"caps_temporal": temporal, "caps_spatial": spatial}

    def _commanded(self, x: torch.Tensor, a: torch.Tensor) -> torch.Tensor:
        """What is commanded for actor output ``a``: itself, or base + bound * a for a residual actor (the
        base read from the unperturbed input columns; smoothness is of the command the robot gets)."""
        if not self.residual_bound or self.base_cols is None:
            return a
        lo, hi = self.base_cols
        return x[..., lo:hi] + self.residual_bound * a

    @staticmethod
    def _lstm_grad_norm(net: nn.Module) -> float:
        lstm = getattr(net, "lstm", None)
        if lstm is None:
            return 0.0
        grads = [p.grad.norm() for p in lstm.parameters() if p.grad is not None]
        return float(torch.stack(grads).norm()) if grads else 0.0

    # ------------------------------------------------------------ persistence
    def state_dict(self) -> dict:
        return {
            "actor": self.actor.state_dict(),
            "critic": self.critic.state_dict(),
            "critic_target": self.critic_target.state_dict(),
            "log_alpha": self.log_alpha.detach().clone(),
            "actor_opt": self.actor_opt.state_dict(),
            "critic_opt": self.critic_opt.state_dict(),
            "alpha_opt": self.alpha_opt.state_dict(),
            "updates": self.updates,
        }

    def load_state_dict(self, sd: dict) -> None:
        self.actor.load_state_dict(sd["actor"])
        self.critic.load_state_dict(sd["critic"])
        self.critic_target.load_state_dict(sd["critic_target"])
        with torch.no_grad():
            self.log_alpha.copy_(sd["log_alpha"])
        self.actor_opt.load_state_dict(sd["actor_opt"])
        self.critic_opt.load_state_dict(sd["critic_opt"])
        self.alpha_opt.load_state_dict(sd["alpha_opt"])
        self.updates = int(sd["updates"])
