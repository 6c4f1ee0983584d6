"""``rsac_residual``: a classical base controller plus a bounded learned residual (residual policy learning).

Silver et al. 2018 (arXiv 1812.06298) and Johannink et al. 2019 (arXiv 1812.03201): the command is

    total = clip(base + bound * residual, -1, 1)          (Eq. 10 units, [-1, 1]^3)

(on the channels ``axes`` names, all three unless a config says otherwise; the others are the base's command)

where ``base`` is a classical controller built from the nominal config (here ``pid_observer_adaptive``)
and ``residual`` in [-1, 1]^3 is the recurrent actor's output. The actor's last layer starts at zero, so
at the first step of training the controller *is* its base, and it learns only what the base gets wrong.

The actor reads (:func:`ResidualComposer.features`, 13 columns):

- Eq. (9), the observation every controller here gets (3);
- its previous *total* command (3) -- what was really sent;
- the base's command for this step (3);
- the base observer's slot-velocity estimate in the follower frame (its feedforward, Eq. 10 units, 3) and
  its delay estimate (``delay_s / 0.5``, 1): what the observer-PID knows and the plain actor does not.

One composer is used both in training (:class:`ResidualVecEnv` wraps the K-pair scene with K of them) and
in deployment (:class:`ResidualController`, torch or onnxruntime actor), so the two cannot drift apart. This
module knows no controller by name: whoever builds it (``repro.control.factory.make_composer``) hands it the
base controller.
"""

from __future__ import annotations

import numpy as np

from repro.envs.pair_wrapper import PairsWrapper

FEATURES = 13  # 14 with ``noise_input``
AXES = ("vx", "vy", "wz")  # the command channels, in Eq. (10)'s order
DELAY_SCALE_S = 0.5  # the delay estimate is fed as delay / 0.5 s (the top of the training range)
NOISE_SCALE_M = 0.05  # the base's sigma hypothesis, with ``noise_input``, as sigma / 0.05 m (the range's top)


class ResidualComposer:
    """One follower's base controller and the bookkeeping of the composed command."""

    def __init__(
        self,
        base,
        bound: float,
        action_high: np.ndarray,
        obs_bound: float | None = None,
        noise_input: bool = False,
        axes: tuple[str, ...] = AXES,
    ):
        """``base``: an unwrapped classical controller (``act(obs) -> [-1, 1]^3``); ``action_high``: the
        command limits (vx, vy, wz) that normalise its feedforward; ``obs_bound``: the actor reads Eq. (9)
        clipped to the bounds it was trained in (the base reads it unclipped, as every PID does)."""
        self.base, self.bound = base, float(bound)
        unknown = [a for a in axes if a not in AXES]
        if unknown or not axes:
            raise ValueError(f"residual axes: {list(axes)}; choose some of {list(AXES)}")
        self.axes = tuple(axes)
        # the residual's reach per channel: ``bound`` on its axes, 0 on the base's alone
        self.scale = np.array([self.bound if a in self.axes else 0.0 for a in AXES], np.float32)
        self.base_pin: dict | None = None  # what a run records of its base (repro.control.factory.base_pin)
        self.action_high = np.asarray(action_high, float)
        # a base that dead-reckons its own motion (the observer-PIDs) integrates the *total* command, which is what
        # the robot executes; otherwise its delay compensation would miss every residual it did not ask for
        self.tells_base = hasattr(base, "sent")
        if self.tells_base:
            base.sends_own_command = True
        self.obs_bound = obs_bound
        self.noise_input = bool(noise_input)  # also feed the base's acted-on sigma hypothesis (a 14th column)
        self.n_features = FEATURES + int(self.noise_input)
        self.reset()

    def reset(self) -> None:
        self.base.reset()
        self.prev_total = np.zeros(3, np.float32)
        self.base_action = np.zeros(3, np.float32)

    def features(self, obs: np.ndarray) -> np.ndarray:
        """Run the base on ``obs`` and return the actor's input for this step (FEATURES,)."""
        obs = np.asarray(obs, np.float32)
        self.base_action = np.asarray(self.base.act(obs), np.float32).clip(-1.0, 1.0)
        ff = getattr(self.base, "slot_velocity", np.zeros(3)) / self.action_high
        delay = getattr(self.base, "delay_estimate_s", 0.0) / DELAY_SCALE_S
        e = obs[:3] if self.obs_bound is None else np.clip(obs[:3], -self.obs_bound, self.obs_bound)
        extra = [getattr(self.base, "noise_estimate_m", 0.0) / NOISE_SCALE_M] if self.noise_input else []
        return np.concatenate([e, self.prev_total, self.base_action, ff, [delay], extra]).astype(np.float32)

    def compose(self, residual: np.ndarray) -> np.ndarray:
        """The total command of this step from the actor's residual in [-1, 1]^3."""
        total = np.clip(self.base_action + self.scale * np.asarray(residual, np.float32), -1.0, 1.0).astype(np.float32)
        self.prev_total = total
        if self.tells_base:  # Eq. (10) is affine: the sent twist is the base's plus the residual's share, in m/s, rad/s
            lo, hi = self.base.lo, self.base.hi
            self.base.sent(
                self.base.command_out + (total.astype(float) - self.base_action.astype(float)) * 0.5 * (hi - lo)
            )
        return total


class ResidualController:
    """The deployed residual controller: base + bounded actor output. ``actor`` is any controller over the
    13 features (a torch :class:`~repro.learn.policy.PolicyController` or an ONNX one)."""

    def __init__(self, composer: ResidualComposer, actor, name: str = "residual"):
        self.composer, self.actor, self.name = composer, actor, name
        self.last_residual = np.zeros(3, np.float32)

    @property
    def base(self):
        return self.composer.base

    def reset(self) -> None:
        self.composer.reset()
        self.actor.reset()
        self.last_residual = np.zeros(3, np.float32)

    def act(self, obs: np.ndarray) -> np.ndarray:
        x = self.composer.features(obs)
        self.last_residual = np.asarray(self.actor.act(x), np.float32)
        return self.composer.compose(self.last_residual)

    def telemetry(self) -> dict[str, float]:
        """What a recording draws: the base command, the residual (scaled, Eq. 10 units) and the total."""
        out = {f"base_{k}": float(v) for k, v in zip(("vx", "vy", "wz"), self.composer.base_action, strict=True)}
        out.update(
            {f"residual_{k}": float(v) for k, v in zip(AXES, self.composer.scale * self.last_residual, strict=True)}
        )
        out.update({f"total_{k}": float(v) for k, v in zip(("vx", "vy", "wz"), self.composer.prev_total, strict=True)})
        base_t = getattr(self.composer.base, "telemetry", None)
        if base_t is not None:
            out.update(base_t())
        return out


class ResidualVecEnv(PairsWrapper):
    """The collection scene of a residual policy: each pair's action is the actor's residual, the env gets the
    total. Wraps a :class:`~repro.envs.formation.VecLeaderFollowerEnv` with one composer per pair (its own base
    controller, built from the nominal config); observations are the 13 features, actions the residuals in
    [-1, 1]^3, so the replay buffer and the SAC update are the ordinary ones."""

    def __init__(self, vec, composers: list[ResidualComposer]):
        super().__init__(vec, composers, composers[0].n_features, "composer")
        self.composers = composers

    def _features(self, obs: np.ndarray, pairs) -> np.ndarray:
        for k in pairs:
            self._last[k] = self.composers[k].features(obs[k])
        return self._last.copy()

    def reset_pairs(self, pairs: list[int], seeds: list[int]) -> np.ndarray:
        obs = self.vec.reset_pairs(pairs, seeds)
        for k in pairs:
            self.composers[k].reset()
        return self._features(obs, pairs)

    def step(self, residuals: np.ndarray):
        total = np.stack([c.compose(r) for c, r in zip(self.composers, np.asarray(residuals, np.float32), strict=True)])
        obs, reward, term, trunc, info = self.vec.step(total)
        return self._features(obs, range(self.num_pairs)), reward, term, trunc, info
