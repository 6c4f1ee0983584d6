"""Build any of the paper's controllers by name, wrapped in the same safety layer."""
from __future__ import annotations

from pathlib import Path

from repro.config import REPO_ROOT, EnvConfig
from repro.control.base import SafeController
from repro.control.pid import PIDController, PIDGains
from repro.envs import task as T

TRAINED = ("rsac", "sac", "rsac_prev_action")  # rsac_prev_action: RSAC variant that also sees its previous action
CONTROLLERS = TRAINED + ("pid", "pid_tuned")
# A reference, not a paper controller: the same PID with gains re-tuned by hand on this robot
# (kp 2, ki 1 on every axis). It shows what a simple feedback law reaches on this task.
TUNED_GAINS = {"x": PIDGains(2.0, 1.0, 0.01), "y": PIDGains(2.0, 1.0, 0.01), "z": PIDGains(2.0, 1.0, 0.01)}
DEFAULT_CHECKPOINTS = REPO_ROOT / "checkpoints"


def checkpoint_sha1(name: str, checkpoint: Path | None = None) -> str | None:
    """SHA-1 of the weights a trained controller would load (None for PID): keys result caches."""
    if name not in TRAINED:
        return None
    import hashlib
    path = Path(checkpoint or DEFAULT_CHECKPOINTS / name / "seed0") / "policy_best.pt"
    return hashlib.sha1(path.read_bytes()).hexdigest() if path.is_file() else None


def make_controller(name: str, env_cfg: EnvConfig, checkpoint: Path | None = None) -> SafeController:
    """``pid`` with the paper's gains, or a trained ``rsac`` / ``sac`` policy.

    Trained policies see observations clipped to the bounds they were trained in (|s| <= 0.5,
    i.e. the termination bounds of Eq. 9); the PID reads the error unclipped.
    """
    stop = T.normalize_action([0.0, 0.0, 0.0], env_cfg.robot)
    if name in ("pid", "pid_tuned"):
        pid = PIDController(env_cfg.robot, env_cfg.task, env_cfg.world.control_dt, TUNED_GAINS if name == "pid_tuned" else None)
        pid.name = name
        return SafeController(pid, stop)
    if name in TRAINED:
        from repro.control.policy import load_policy
        policy = load_policy(checkpoint or DEFAULT_CHECKPOINTS / name / "seed0")
        policy.name = name
        return SafeController(policy, stop, obs_bound=0.5)
    raise ValueError(f"unknown controller {name!r}; choose one of {', '.join(CONTROLLERS)}")
