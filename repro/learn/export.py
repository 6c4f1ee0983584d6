"""``repro export``: a trained actor as an ONNX file for deployment (onnxruntime, no torch).

The graph is the deterministic actor -- tanh of the Gaussian mean, as every evaluation uses -- for
one step: ``obs (1, in_dim) [, h (1, 1, H), c (1, 1, H)] -> action (1, act_dim) [, h_out, c_out]``,
where ``in_dim`` includes the previous action for actors that read it (the controller feeds it back).
The LSTM state is an explicit input and output, so the caller owns it. The model's metadata (key
``repro``) holds the architecture, the source checkpoint's SHA-1 and the git commit. After writing,
the exporter replays a 200-step random observation sequence through torch and onnxruntime and
refuses the file if any action differs by more than ``TOLERANCE``.
"""

from __future__ import annotations

import hashlib
import json
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import torch

from repro.extras import require
from repro.io import CheckpointError, OutputError, atomic_write_bytes, git_commit
from repro.learn.policy import load_policy

TOLERANCE = 1e-5
OPSET = 17


class _OneStep(torch.nn.Module):
    def __init__(self, actor: torch.nn.Module, recurrent: bool):
        super().__init__()
        self.actor, self.recurrent = actor, recurrent

    def forward(self, obs, h=None, c=None):
        if self.recurrent:
            a, _, (h2, c2) = self.actor(obs.view(1, 1, -1), (h, c), True, with_logp=False)
            return a.view(1, -1), h2, c2
        a, _, _ = self.actor(obs, None, True, with_logp=False)
        return a.view(1, -1)


def export_policy(checkpoint: Path, out: Path, which: str = "best") -> dict:
    """Write ``out`` (.onnx) from ``checkpoint/policy_{which}.pt``; returns the metadata and the check."""
    require("onnx", "repro export")
    require("onnxruntime", "repro export")
    torch.set_num_threads(1)
    checkpoint, out = Path(checkpoint), Path(out)
    if not out.parent.is_dir():
        raise OutputError(f"-o: folder {out.parent} does not exist")
    policy = load_policy(checkpoint, which, dtype=torch.float32)  # ONNX runs the float32 graph
    arch = policy.meta["architecture"]
    recurrent = bool(arch["recurrent"])
    in_dim = int(arch["obs_dim"]) + (int(arch["act_dim"]) if policy.prev_action else 0)
    hidden = int(arch["hidden"])
    weights = checkpoint / f"policy_{which}.pt"
    meta: dict[str, Any] = {
        "algo": policy.meta.get("algo"),
        "obs_dim": int(arch["obs_dim"]),
        "act_dim": int(arch["act_dim"]),
        "prev_action": bool(policy.prev_action),
        "recurrent": recurrent,
        "hidden": hidden,
        "source": _relative(weights),
        "source_sha1": hashlib.sha1(weights.read_bytes()).hexdigest(),
        "git_commit": git_commit(),
        "opset": OPSET,
        "deterministic": True,
    }
    extra = (policy.meta.get("train_config") or {}).get("actor_inputs")
    if extra:  # its inputs need the slot and an observer beside the actor: the file could not be run alone
        raise CheckpointError(
            f"{checkpoint}: this actor reads {', '.join(extra)} beyond Eq. (9) "
            "(repro/learn/actor_inputs.py); exporting it is not supported (a diagnosis run)"
        )
    residual = (policy.meta.get("train_config") or {}).get("residual")
    if residual:  # the file runs composed with its base (repro.learn.residual): it records which, and how far
        meta["residual"] = {
            "base": residual["base"],
            "bound": float(residual["bound"]),
            "noise_input": bool(residual.get("noise_input", False)),
            **({"axes": list(residual["axes"])} if "axes" in residual else {}),
        }
        if policy.meta.get("residual_base"):  # the base the run pins (issue 39): the deployed file builds that one
            meta["residual_base"] = policy.meta["residual_base"]
    model = _OneStep(policy.actor.eval(), recurrent).eval()
    args = (torch.zeros(1, in_dim),) + ((torch.zeros(1, 1, hidden), torch.zeros(1, 1, hidden)) if recurrent else ())
    names_in = ["obs", "h", "c"] if recurrent else ["obs"]
    names_out = ["action", "h_out", "c_out"] if recurrent else ["action"]

    def write(tmp: str) -> None:
        onnx = require("onnx", "repro export")

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            torch.onnx.export(
                model,
                args,
                tmp,
                input_names=names_in,
                output_names=names_out,
                opset_version=OPSET,
                dynamo=False,
                do_constant_folding=True,
            )
        m = onnx.load(tmp)
        m.metadata_props.add(key="repro", value=json.dumps(meta))
        onnx.checker.check_model(m)
        onnx.save(m, tmp)
        meta["max_abs_diff"] = _compare(policy, tmp)
        if meta["max_abs_diff"] > TOLERANCE:
            raise CheckpointError(
                f"{out}: exported actor differs from torch by {meta['max_abs_diff']:.2e} (> {TOLERANCE:g}); not written"
            )

    atomic_write_bytes(out, write)
    return meta


def _relative(path: Path) -> str:
    """``path`` relative to the repository when it lies inside it (the file names its source portably)."""
    from repro.io import REPO_ROOT

    p = Path(path).resolve()
    try:
        return str(p.relative_to(REPO_ROOT))
    except ValueError:
        return str(p)


def _compare(policy, path: str, steps: int = 200) -> float:
    """Largest |action difference| between torch and onnxruntime over one random observation sequence,
    both fed the same inputs (the ONNX graph gets torch's previous action where the actor reads it).
    (The deployed controller, ``repro.control.onnx_policy``, is tested against torch the same way.)"""
    ort = require("onnxruntime", "repro export")

    so = ort.SessionOptions()
    so.intra_op_num_threads = 1
    sess = ort.InferenceSession(path, so, providers=["CPUExecutionProvider"])
    arch = policy.meta["architecture"]
    obs_dim, act_dim, hidden = int(arch["obs_dim"]), int(arch["act_dim"]), int(arch["hidden"])
    recurrent = bool(arch["recurrent"])
    h = c = np.zeros((1, 1, hidden), np.float32)
    last = np.zeros((1, act_dim), np.float32)
    rng = np.random.default_rng(0)
    policy.reset()
    worst = 0.0
    for _ in range(steps):
        obs = rng.uniform(-0.5, 0.5, obs_dim).astype(np.float32)
        x = np.concatenate([obs[None], last], -1) if policy.prev_action else obs[None]
        if recurrent:
            a, h, c = sess.run(None, {"obs": x, "h": h, "c": c})
        else:
            (a,) = sess.run(None, {"obs": x})
        ref = policy.act(obs)
        last = ref.reshape(1, act_dim).astype(np.float32)
        worst = max(worst, float(np.max(np.abs(a[0] - ref))))
    return worst
