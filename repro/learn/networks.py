"""Actor and critic networks for SAC-MLP and recurrent SAC (RSAC).

All networks take sequences shaped (batch, time, features); an MLP simply ignores time, so
SAC-MLP and RSAC share one SAC update (``repro.learn.sac``) and the LSTM is the only
difference. RSAC uses two independent LSTMs (SPEC section 3): one inside the actor, one
inside the critic; the critic's LSTM output is concatenated with the encoded action and
feeds both soft-Q heads.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import torch
from torch import nn

LOG_STD_MIN, LOG_STD_MAX = -5.0, 2.0
Hidden = tuple[torch.Tensor, torch.Tensor] | None


def mlp(sizes: list[int]) -> nn.Sequential:
    layers: list[nn.Module] = []
    for a, b in itertools.pairwise(sizes):
        layers += [nn.Linear(a, b), nn.ReLU()]
    return nn.Sequential(*layers)


class InputScale(nn.Module):
    """Fixed per-feature input scale (saved with the weights).

    Eq. (9) observations are tiny while the formation is held (0.1 m -> 0.03); a fixed gain,
    like SB3's observation normalisation, lets the first layers resolve them from the start.
    """

    def __init__(self, in_dim: int, obs_dim: int, obs_scale: float):
        super().__init__()
        scale = torch.ones(in_dim)
        scale[:obs_dim] = obs_scale
        self.scale: torch.Tensor
        self.register_buffer("scale", scale)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x * self.scale


def init_lstm(lstm: nn.LSTM) -> None:
    """Orthogonal recurrent weights, Xavier input weights, forget-gate bias 1."""
    for name, p in lstm.named_parameters():
        if "weight_hh" in name:
            nn.init.orthogonal_(p)
        elif "weight_ih" in name:
            nn.init.xavier_uniform_(p)
        elif "bias" in name:
            nn.init.zeros_(p)
            h = p.shape[0] // 4
            p.data[h : 2 * h] = 0.5  # ih + hh biases sum to a forget bias of 1


class SquashedGaussianHead(nn.Module):
    def __init__(self, hidden: int, act_dim: int):
        super().__init__()
        self.mean = nn.Linear(hidden, act_dim)
        self.log_std = nn.Linear(hidden, act_dim)

    def forward(self, z: torch.Tensor, deterministic: bool = False, with_logp: bool = True):
        mean = self.mean(z)
        log_std = self.log_std(z).clamp(LOG_STD_MIN, LOG_STD_MAX)
        std = log_std.exp()
        u = mean if deterministic else mean + std * torch.randn_like(mean)
        a = torch.tanh(u)
        self.last_mean = (
            mean  # pre-squash mean of the last pass: CAPS squashes it (a reference, no work on the control step)
        )
        if not with_logp:
            return a, None
        logp = (-0.5 * ((u - mean) / std) ** 2 - log_std - 0.5 * math.log(2 * math.pi)).sum(-1)
        logp = logp - (2 * (math.log(2) - u - nn.functional.softplus(-2 * u))).sum(-1)
        return a, logp


class MLPActor(nn.Module):
    """The paper's "common network controller": 4 fully connected feature layers, mean and log-std heads."""

    recurrent = False

    def __init__(
        self, in_dim: int, act_dim: int, hidden: int, layers: int = 4, obs_dim: int = 3, obs_scale: float = 1.0
    ):
        super().__init__()
        self.scale = InputScale(in_dim, obs_dim, obs_scale)
        self.body = mlp([in_dim] + [hidden] * layers)
        self.head = SquashedGaussianHead(hidden, act_dim)

    def forward(self, x, hc: Hidden = None, deterministic=False, with_logp=True):
        a, logp = self.head(self.body(self.scale(x)), deterministic, with_logp)
        return a, logp, None


class LSTMTrunk(nn.Module):
    """Input scale -> encoder -> LSTM: the part RSAC's actor and critic each have their own copy of."""

    def __init__(self, in_dim: int, hidden: int, obs_dim: int, obs_scale: float):
        super().__init__()
        self.scale = InputScale(in_dim, obs_dim, obs_scale)
        self.enc = mlp([in_dim, hidden])
        self.lstm = nn.LSTM(hidden, hidden, batch_first=True)
        init_lstm(self.lstm)

    def trunk(self, x: torch.Tensor, hc: Hidden = None):
        return self.lstm(self.enc(self.scale(x)), hc)


class RecurrentActor(LSTMTrunk):
    """Observation encoder -> LSTM -> fully connected -> squashed Gaussian."""

    recurrent = True

    def __init__(self, in_dim: int, act_dim: int, hidden: int, obs_dim: int = 3, obs_scale: float = 1.0):
        super().__init__(in_dim, hidden, obs_dim, obs_scale)
        self.post = mlp([hidden, hidden])
        self.head = SquashedGaussianHead(hidden, act_dim)

    def forward(self, x, hc: Hidden = None, deterministic=False, with_logp=True):
        z, hc = self.trunk(x, hc)
        a, logp = self.head(self.post(z), deterministic, with_logp)
        return a, logp, hc


class MLPCritic(nn.Module):
    """Twin soft-Q networks on (observation, action)."""

    recurrent = False

    def __init__(
        self, in_dim: int, act_dim: int, hidden: int, layers: int = 3, obs_dim: int = 3, obs_scale: float = 1.0
    ):
        super().__init__()
        self.scale = InputScale(in_dim, obs_dim, obs_scale)
        self.q1 = nn.Sequential(mlp([in_dim + act_dim] + [hidden] * layers), nn.Linear(hidden, 1))
        self.q2 = nn.Sequential(mlp([in_dim + act_dim] + [hidden] * layers), nn.Linear(hidden, 1))

    def features(self, x, hc: Hidden = None) -> torch.Tensor:
        return self.scale(x)

    def q(self, feat: torch.Tensor, act: torch.Tensor):
        xa = torch.cat([feat, act], -1)
        return self.q1(xa).squeeze(-1), self.q2(xa).squeeze(-1)


class RecurrentCritic(LSTMTrunk):
    """Observation encoder -> LSTM; concatenated with the encoded action; two soft-Q heads."""

    recurrent = True

    def __init__(self, in_dim: int, act_dim: int, hidden: int, obs_dim: int = 3, obs_scale: float = 1.0):
        super().__init__(in_dim, hidden, obs_dim, obs_scale)
        self.act_enc = mlp([act_dim, hidden])
        self.q1 = nn.Sequential(mlp([2 * hidden, hidden]), nn.Linear(hidden, 1))
        self.q2 = nn.Sequential(mlp([2 * hidden, hidden]), nn.Linear(hidden, 1))

    def features(self, x, hc: Hidden = None) -> torch.Tensor:
        return self.trunk(x, hc)[0]

    def q(self, feat: torch.Tensor, act: torch.Tensor):
        za = torch.cat([feat, self.act_enc(act)], -1)
        return self.q1(za).squeeze(-1), self.q2(za).squeeze(-1)


@torch.no_grad()
def actor_step(
    actor: nn.Module,
    obs: np.ndarray,
    last_action: np.ndarray | None,
    hc: Hidden,
    deterministic: bool,
    dtype: torch.dtype = torch.float32,
):
    """One control step of an actor for K parallel episodes: observations (K, obs_dim), plus the
    previous actions (K, act_dim) for an actor that reads them -> actions (K, act_dim, float32) and the
    new (h, c). Training (``SACAgent.act``) and deployment (``PolicyController.act``) share it; ``dtype``
    is the actor's (deployment computes in float64: ``repro.learn.policy.INFERENCE_DTYPE``)."""
    x = obs if last_action is None else np.concatenate([obs, last_action], -1)
    a, _, hc = actor(
        torch.from_numpy(np.ascontiguousarray(x, np.float32)).to(dtype).view(len(x), 1, -1),
        hc,
        deterministic,
        with_logp=False,
    )
    return a.view(len(x), -1).numpy().astype(np.float32, copy=False), hc


def build_networks(
    recurrent: bool,
    in_dim: int,
    act_dim: int,
    hidden: int,
    obs_dim: int = 3,
    obs_scale: float = 1.0,
    critic_in_dim: int | None = None,
    critic_recurrent: bool | None = None,
):
    """Actor and critic; ``critic_in_dim`` (default ``in_dim``) lets the critic read more than the actor,
    ``critic_recurrent`` (default ``recurrent``) gives a recurrent actor a feed-forward critic (one that
    reads a Markov, privileged state needs no memory)."""
    c_in = in_dim if critic_in_dim is None else critic_in_dim
    c_rec = recurrent if critic_recurrent is None else critic_recurrent
    actor_cls = RecurrentActor if recurrent else MLPActor
    critic_cls = RecurrentCritic if c_rec else MLPCritic
    actor = actor_cls(in_dim, act_dim, hidden, obs_dim=obs_dim, obs_scale=obs_scale)
    critic = critic_cls(c_in, act_dim, hidden, obs_dim=obs_dim, obs_scale=obs_scale)
    return actor, critic
