"""Load a trained SAC-MLP / RSAC policy from ``policy.pt`` + ``policy.json`` as a controller."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from repro.io import CheckpointError, read_json
from repro.learn.networks import actor_step, build_networks
from repro.learn.run_folder import load_tensors

# A deployed actor computes in float64 and acts in float32. In float32 the kernels round differently per
# instruction set and vendor (oneDNN's LSTM, MKL's matrix products pick AVX2 or AVX-512 code at run time),
# and a closed loop amplifies one different rounding into a different trajectory: the learned controllers'
# committed numbers moved in the third decimal between an Intel and an AMD machine. In float64 the kernels
# still differ, by ~1e-16, far below the float32 step each action is rounded to, so a rollout is the same on
# every x86 CPU (tests/test_policy.py runs one under two oneDNN and two MKL code paths). Training, and its
# evaluations of the live actor, stay float32 (so a retraining repeats its run bit for bit on the same CPU).
INFERENCE_DTYPE = torch.float64


class PolicyController:
    """Deterministic (mean) action of a trained actor; carries (h, c) for RSAC.

    ``window``: instead of carrying (h, c) over the episode, re-run the actor from the zero
    state over the last ``window`` inputs at every step -- exactly the windows it was trained
    on (a diagnostic: does the carried state drift where training never took it?)."""

    def __init__(
        self,
        actor: torch.nn.Module,
        name: str,
        act_dim: int,
        prev_action: bool,
        meta: dict | None = None,
        window: int | None = None,
        dtype: torch.dtype = torch.float32,
    ):
        """``dtype``: what the actor computes in (it is converted in place); :func:`load_policy` passes
        :data:`INFERENCE_DTYPE`, training's evaluation of its live actor the default."""
        self.actor, self.name, self.act_dim, self.prev_action = actor.to(dtype).eval(), name, act_dim, prev_action
        self.dtype = dtype
        self.meta = meta or {}
        self.window = window
        self.reset()

    def reset(self) -> None:
        self._hc = None
        self._last = np.zeros(self.act_dim, np.float32)
        self._history: list[np.ndarray] = []

    @torch.no_grad()
    def act(self, obs: np.ndarray) -> np.ndarray:
        if self.window:  # the diagnostic: re-run the actor over the last `window` inputs
            x = np.asarray(obs, np.float32)
            if self.prev_action:
                x = np.concatenate([x, self._last])
            self._history = ([*self._history, x])[-self.window :]
            seq = torch.from_numpy(np.stack(self._history)).to(self.dtype).view(1, len(self._history), -1)
            a = self.actor(seq, None, True, with_logp=False)[0][:, -1]
            self._last = a.reshape(-1).numpy().astype(np.float32)
        else:
            a, self._hc = actor_step(
                self.actor,
                np.asarray(obs, np.float32)[None],
                self._last[None] if self.prev_action else None,
                self._hc,
                True,
                self.dtype,
            )
            self._last = a.reshape(-1).astype(np.float32)
        return self._last.copy()


# a run that chose its deployed weights after training (``select_on``, repro.learn.train.RunLog.select) wrote them to
# policy_best.pt, so its folder loads those whatever its entry's default (``ControllerSpec.weights``)
SELECTED_AFTER_TRAINING = ("tuning_seeds", "v_shape_starts")


def deployed_weights(folder: str | Path, default: str) -> str:
    """Which weights (``best`` or ``final``) a registry entry loads from the run folder ``folder``: ``best`` for a run
    that chose them after training (its policy.json's ``best.selected_on``), else the entry's ``default``."""
    meta = Path(folder) / "policy.json"
    if Path(folder).suffix == ".pt" or not meta.is_file():
        return default
    best = read_json(meta).get("best") or {}
    return "best" if best.get("selected_on") in SELECTED_AFTER_TRAINING else default


def weights_path(checkpoint: str | Path, which: str = "best") -> Path:
    """The weights file a checkpoint names: a run folder means its ``policy_{which}.pt``; a weights file
    of a run folder (``.../policy_final.pt``, the last checkpoint instead of the best) means itself."""
    p = Path(checkpoint)
    return p if p.suffix == ".pt" else p / f"policy_{which}.pt"


def load_policy(
    policy_dir: str | Path, which: str = "best", window: int | None = None, dtype: torch.dtype = INFERENCE_DTYPE
) -> PolicyController:
    """Load ``policy_dir/policy_{which}.pt`` described by ``policy_dir/policy.json`` (``policy_dir`` may also
    name one weights file of a run folder, e.g. ``run/policy_final.pt``); it computes in ``dtype``."""
    weights = weights_path(policy_dir, which)
    policy_dir = weights.parent
    meta = read_json(policy_dir / "policy.json")
    try:
        arch = meta["architecture"]
        recurrent, hidden = bool(arch["recurrent"]), int(arch["hidden"])
        obs_dim, act_dim, prev = int(arch["obs_dim"]), int(arch["act_dim"]), bool(arch["prev_action"])
        obs_scale = float(arch.get("obs_scale", 1.0))
    except (KeyError, TypeError, ValueError):
        raise CheckpointError(f"{policy_dir / 'policy.json'}: missing or bad 'architecture' section") from None
    sd = load_tensors(weights, required=("actor",))
    actor, _ = build_networks(recurrent, obs_dim + (act_dim if prev else 0), act_dim, hidden, obs_dim, obs_scale)
    actor_weights = dict(sd["actor"])
    actor_weights.setdefault("scale.scale", actor.scale.scale.clone())  # files from before InputScale: scale 1
    try:
        actor.load_state_dict(actor_weights)
    except RuntimeError as exc:
        raise CheckpointError(
            f"{weights}: weights do not match policy.json ({str(exc).splitlines()[0][:120]})"
        ) from None
    return PolicyController(
        actor, meta.get("algo", "policy"), act_dim, prev, meta, window=window if recurrent else None, dtype=dtype
    )
