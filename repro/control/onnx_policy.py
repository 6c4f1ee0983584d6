"""A trained actor run by onnxruntime: the deployable controller (``--controller onnx:FILE``).

The file comes from ``repro export`` (``repro.learn.export``): the deterministic actor with its
LSTM state as explicit inputs and outputs (``obs [, h, c] -> action [, h_out, c_out]``) and the
facts a controller needs in the model's metadata (``repro`` key, JSON). This module imports only
numpy and onnxruntime -- never torch -- so an ONNX-only evaluation carries no torch in memory.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from repro.io import CheckpointError

PREFIX = "onnx:"


def is_onnx(name: str) -> bool:
    return name.startswith(PREFIX)


def onnx_path(name: str) -> Path:
    return Path(name[len(PREFIX) :])


class OnnxPolicyController:
    """Same interface and numbers as :class:`repro.learn.policy.PolicyController`, on onnxruntime."""

    def __init__(self, path: Path, threads: int = 1):
        from repro.extras import require

        ort = require("onnxruntime", "--controller onnx:FILE")

        path = Path(path)
        if not path.is_file():
            raise CheckpointError(f"{path}: ONNX file not found (make one with `repro export`)")
        so = ort.SessionOptions()
        so.intra_op_num_threads = threads  # one pinned thread, as every per-frame cost here
        so.inter_op_num_threads = 1
        so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
        so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        so.log_severity_level = 3
        try:
            self.session = ort.InferenceSession(str(path), so, providers=["CPUExecutionProvider"])
            meta = json.loads(self.session.get_modelmeta().custom_metadata_map["repro"])
        except Exception as e:  # onnxruntime raises its own exception types for bad files
            raise CheckpointError(f"{path}: not a repro ONNX policy ({str(e).splitlines()[0][:120]})") from None
        self.meta = meta
        self.name = f"{PREFIX}{path}"
        self.obs_dim, self.act_dim = int(meta["obs_dim"]), int(meta["act_dim"])
        self.prev_action, self.recurrent, self.hidden = (
            bool(meta["prev_action"]),
            bool(meta["recurrent"]),
            int(meta["hidden"]),
        )
        self.reset()

    def reset(self) -> None:
        self._h = np.zeros((1, 1, self.hidden), np.float32)
        self._c = np.zeros((1, 1, self.hidden), np.float32)
        self._last = np.zeros((1, self.act_dim), np.float32)

    def set_previous_action(self, action: np.ndarray) -> None:
        """Override the fed-back previous action (``prev_action`` actors): lets a test give the ONNX
        and the torch actor identical inputs at every step."""
        self._last = np.asarray(action, np.float32).reshape(1, self.act_dim)

    def act(self, obs: np.ndarray) -> np.ndarray:
        x = np.asarray(obs, np.float32).reshape(1, self.obs_dim)
        if self.prev_action:
            x = np.concatenate([x, self._last], -1)
        if self.recurrent:
            a, self._h, self._c = self.session.run(None, {"obs": x, "h": self._h, "c": self._c})
        else:
            (a,) = self.session.run(None, {"obs": x})
        self._last = a
        return a[0]
