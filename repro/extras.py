"""The optional extras (``pip install 'repro[EXTRA]'``) and the one-line refusal when one is missing.

``pip install repro`` is the paper's stack (SAPIEN, torch, gymnasium, rerun-sdk, typer, ...). Four features need more:

- ``repro[ray]``: sweeps and trainings on Ray (``repro sweep``, ``./reproduce.sh robustness``), and ``--address``;
- ``repro[sb3]``: the stable-baselines3 learners (``repro train td3|ddpg|sb3_sac``) and the SB3 vector-env adapter;
- ``repro[onnx]``: ``repro export`` and evaluating an exported actor (``--controller onnx:FILE``);
- ``repro[marl]``: the PettingZoo parallel environment (``repro.envs.FormationParallelEnv``).

``repro[all]`` installs the four. A feature used without its extra raises :class:`ExtraMissing` (a
:class:`~repro.io.ReproError`: the CLI prints it as one line and exits 2), naming the extra to install.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from repro.io import ReproError

# the top-level module each extra provides -> the extra that installs it
EXTRA_OF = {
    "ray": "ray",
    "stable_baselines3": "sb3",
    "onnx": "onnx",
    "onnxruntime": "onnx",
    "pettingzoo": "marl",
}
WHAT = {"ray": "Ray", "sb3": "stable-baselines3", "onnx": "ONNX and ONNX Runtime", "marl": "PettingZoo"}


class ExtraMissing(ReproError, ImportError):
    """An optional dependency is not installed; the message names the extra that installs it."""


def require(module: str, feature: str) -> ModuleType:
    """Import ``module`` (a top-level module of :data:`EXTRA_OF`, or one below it) for ``feature`` (what the user
    asked for, e.g. ``"--address"``), or raise :class:`ExtraMissing` in one line naming the extra."""
    top = module.split(".")[0]
    extra = EXTRA_OF[top]
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as exc:
        if exc.name is None or exc.name.split(".")[0] != top:
            raise  # the extra is there but something it needs is broken: not ours to hide
        raise ExtraMissing(f"{feature} needs {WHAT[extra]}: pip install 'repro[{extra}]'") from None
