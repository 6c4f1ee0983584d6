"""Actor inputs beyond Eq. (9) (issue 26, item 2): what the observer-PID has and the plain actor does not.

A training config's ``actor_inputs`` lists them; the actor then reads Eq. (9) followed by, in this order:

- ``slot`` (2): where its leader should be, the desired relative pose (x*, y*) in the follower frame over
  ``SLOT_SCALE_M`` -- the desired distance and bearing a deployed robot reads from its formation file. The slot
  moves at v_L + w_L x r, so what the follower must do when its leader turns depends on it;
- ``slot_velocity`` (3): the observer's estimate of the slot's velocity in the follower frame (its feedforward,
  Eq. 10 units), from a ``pid_observer_adaptive`` (built from the nominal figures, as every controller here) that
  runs beside the actor, never steers, and is told every command the actor really sent.

One :class:`ActorInputs` per follower is used both in training (:class:`AugmentedVecEnv` over the K-pair scene) and
in deployment (:class:`AugmentedController`), so the two cannot drift apart. The slot reaches it at the start of an
episode from whoever knows it (the rollout passes the env's desired pose, ``set_slot``): the episode's slot, never
its condition.
"""

from __future__ import annotations

import numpy as np

from repro.envs import task as T
from repro.envs.pair_wrapper import PairsWrapper

SIZES = {"slot": 2, "slot_velocity": 3}
SLOT_SCALE_M = 2.5  # the top of the training range of the slot distance (configs/env_randomized.yaml)


def extra_dim(names: list[str]) -> int:
    return sum(SIZES[n] for n in names)


class ActorInputs:
    """One follower's extra actor inputs. ``observer``: an unwrapped observer-PID (``slot_velocity`` only)."""

    def __init__(self, names: list[str], robot, observer=None, obs_bound: float | None = None):
        unknown = [n for n in names if n not in SIZES]
        if unknown:
            raise ValueError(f"actor_inputs: unknown {unknown}; allowed: {sorted(SIZES)}")
        if ("slot_velocity" in names) != (observer is not None):
            raise ValueError("actor_inputs: slot_velocity needs an observer, and only it does")
        self.names, self.robot, self.observer, self.obs_bound = list(names), robot, observer, obs_bound
        self.high = T.action_limits(robot)[1]
        if observer is not None:
            observer.sends_own_command = True  # it never steers: it is told what was sent
        self.slot = np.zeros(2, np.float32)
        self.dim = 3 + extra_dim(self.names)

    def reset(self) -> None:
        if self.observer is not None:
            self.observer.reset()

    def set_slot(self, desired) -> None:
        """The episode's desired relative pose (x*, y*, theta*) of the leader in the follower frame."""
        self.slot = (np.asarray(desired, float)[:2] / SLOT_SCALE_M).astype(np.float32)

    def features(self, obs: np.ndarray) -> np.ndarray:
        """The actor's input for this step (``dim``,): Eq. (9) (clipped to the training bounds), then the extras."""
        obs = np.asarray(obs, np.float32)
        e = obs[:3] if self.obs_bound is None else np.clip(obs[:3], -self.obs_bound, self.obs_bound)
        parts = [e]
        for n in self.names:
            if n == "slot":
                parts.append(self.slot)
            else:  # the observer reads the unclipped measurement, as every observer-PID does
                self.observer.act(obs)
                parts.append(self.observer.slot_velocity / self.high)
        return np.concatenate(parts).astype(np.float32)

    def sent(self, action: np.ndarray) -> None:
        """The command (Eq. 10 units) the robot was sent this step: the observer dead-reckons it."""
        if self.observer is not None:
            self.observer.sent(T.denormalize_action(action, self.robot))


class AugmentedController:
    """The deployed actor with extra inputs: features -> actor -> command (the observer told what was sent)."""

    def __init__(self, inputs: ActorInputs, actor, name: str = "augmented"):
        self.inputs, self.actor, self.name = inputs, actor, name

    def reset(self) -> None:
        self.inputs.reset()
        self.actor.reset()

    def set_slot(self, desired) -> None:
        self.inputs.set_slot(desired)

    def act(self, obs: np.ndarray) -> np.ndarray:
        a = np.asarray(self.actor.act(self.inputs.features(obs)), np.float32)
        self.inputs.sent(a)
        return a


class AugmentedVecEnv(PairsWrapper):
    """The collection scene of an actor with extra inputs: wraps a
    :class:`~repro.envs.formation.VecLeaderFollowerEnv` with one :class:`ActorInputs` per pair; observations are the
    augmented features, actions unchanged, so the replay buffer and the SAC update are the ordinary ones."""

    def __init__(self, vec, inputs: list[ActorInputs]):
        super().__init__(vec, inputs, inputs[0].dim, "ActorInputs")
        self.inputs = inputs

    def reset_pairs(self, pairs: list[int], seeds: list[int]) -> np.ndarray:
        obs = self.vec.reset_pairs(pairs, seeds)
        for k in pairs:
            self.inputs[k].reset()
            self.inputs[k].set_slot(self.vec.core.desired[k])  # pair k's follower is the core's follower k
            self._last[k] = self.inputs[k].features(obs[k])
        return self._last.copy()

    def step(self, actions: np.ndarray):
        actions = np.asarray(actions, np.float32)
        for k in range(self.num_pairs):
            self.inputs[k].sent(actions[k])
        obs, reward, term, trunc, info = self.vec.step(actions)
        for k in range(self.num_pairs):
            self._last[k] = self.inputs[k].features(obs[k])
        return self._last.copy(), reward, term, trunc, info
