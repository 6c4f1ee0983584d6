"""Build any registered controller by name (``repro.registry``), wrapped in the same safety layer."""
from __future__ import annotations

import hashlib
from pathlib import Path

from repro import registry
from repro.config import EnvConfig, ObserverPIDConfig, load_observer_config, load_pid_config
from repro.io import REPO_ROOT, ReproError
from repro.control.base import OwnLeaderOnly, SafeController
from repro.control.onnx_policy import OnnxPolicyController, is_onnx, onnx_path
from repro.control.observer import ObserverParams, ObserverPIDController
from repro.control.pid import PIDController, PIDGains
from repro.envs import task as T


def pid_gains(name: str) -> dict[str, PIDGains]:
    cfg = load_pid_config(REPO_ROOT / registry.get(name).pid_config)
    return gains_of(cfg)


def gains_of(cfg) -> dict[str, PIDGains]:
    return {ax: PIDGains(g.kp, g.ki, g.kd) for ax, g in (("x", cfg.x), ("y", cfg.y), ("z", cfg.z))}


def make_observer(env_cfg: EnvConfig, cfg: ObserverPIDConfig):
    """The (unwrapped) ``pid_observer`` controller of an observer config."""
    o = cfg.observer
    return ObserverPIDController(env_cfg, gains_of(cfg), ObserverParams(o.accel_psd, o.yaw_accel_psd, o.feedforward))


def make_adaptive_observer(env_cfg: EnvConfig, cfg):
    """The (unwrapped) ``pid_observer_adaptive`` controller of an adaptive observer config."""
    from repro.control.adaptive_observer import AdaptiveObserverPIDController
    o, b = cfg.observer, cfg.bank
    return AdaptiveObserverPIDController(env_cfg, gains_of(cfg), ObserverParams(o.accel_psd, o.yaw_accel_psd, o.feedforward),
                                         b.delays_steps(env_cfg.world.control_dt), b.sigmas(), b.forgetting)


def checkpoint_sha1(name: str, checkpoint: Path | None = None) -> str | None:
    """SHA-1 of the weights a trained controller would load (None for PID): keys result caches."""
    if is_onnx(name):
        return hashlib.sha1(onnx_path(name).read_bytes()).hexdigest()
    spec = registry.get(name)
    if not spec.learned:
        return None
    from repro.learn.policy import weights_path
    path = weights_path(checkpoint or spec.checkpoint(), spec.weights)
    return hashlib.sha1(path.read_bytes()).hexdigest() if path.is_file() else None


def trained_obs_bound(env_cfg: EnvConfig) -> float:
    """|s| <= 0.5: Eq. (9) at the termination bounds (error = bound, range = 2 bound), where training stops."""
    return float(max(T.bounds(env_cfg.task) / (2.0 * T.bounds(env_cfg.task))))


def make_controller(name: str, env_cfg: EnvConfig, checkpoint: Path | None = None,
                    actor_window: int | None = None, true_cfg: EnvConfig | None = None,
                    topology: str = "predecessor"):
    """The controller ``name`` for a follower whose formation edge has ``topology``: a controller that
    reads Eq. (9) only gets the first 3 columns of a ``leader_predecessor`` observation (the paper's
    controllers keep Eq. 9); one that needs the root's broadcast is refused elsewhere, in one line."""
    needs = "predecessor" if is_onnx(name) else registry.get(name).topology
    if needs == "leader_predecessor" and topology != "leader_predecessor":  # refused before anything loads
        raise ReproError(f"--controller: {name} reads the root leader's broadcast (topology leader_predecessor); "
                         f"run it with `repro eval formation` on a formation whose topology is leader_predecessor "
                         f"(e.g. configs/formations/column_50_lp.yaml)")
    ctrl = _make(name, env_cfg, checkpoint, actor_window, true_cfg)
    return OwnLeaderOnly(ctrl) if topology == "leader_predecessor" and needs == "predecessor" else ctrl


def _make(name: str, env_cfg: EnvConfig, checkpoint: Path | None = None,
          actor_window: int | None = None, true_cfg: EnvConfig | None = None) -> SafeController:
    """A PID (gains from its config) or a trained policy (weights from ``checkpoint`` or the shipped seed 0).

    ``env_cfg`` is what the controller is built to assume: the nominal figures a deployed robot
    has. ``true_cfg`` is the condition the run really meets; only a registry entry marked
    ``oracle`` (a labelled reference, e.g. ``pid_observer_oracle``) is built from it.
    Trained policies see observations clipped to the bounds they were trained in
    (:func:`trained_obs_bound`); the PID reads the error unclipped."""
    if not is_onnx(name) and registry.get(name).oracle and true_cfg is not None:
        env_cfg = true_cfg
    stop = T.normalize_action([0.0, 0.0, 0.0], env_cfg.robot)
    if is_onnx(name):  # an exported actor on onnxruntime: no torch on this path
        if checkpoint is not None:
            raise ReproError(f"--checkpoint: {name} is an ONNX file and loads no other weights (got {checkpoint})")
        actor = OnnxPolicyController(onnx_path(name))
        residual = actor.meta.get("residual")
        if residual:  # an exported residual runs composed with the base it records (numpy + onnxruntime, no torch)
            from repro.learn.residual import ResidualController
            ctrl = ResidualController(make_composer(residual["base"], residual["bound"], env_cfg, true_cfg), actor, name)
            return SafeController(ctrl, stop)
        return SafeController(actor, stop, obs_bound=trained_obs_bound(env_cfg))
    spec = registry.get(name)
    if spec.kind in ("pid", "observer", "adaptive_observer", "string_pid"):
        if checkpoint is not None:
            raise ReproError(f"--checkpoint: {name} is a classical controller (a PID, kind {spec.kind}) and loads no weights (got {checkpoint})")
        path = REPO_ROOT / spec.pid_config
        if spec.kind == "pid":
            ctrl = PIDController(env_cfg.robot, env_cfg.task, env_cfg.world.control_dt, pid_gains(name))
        elif spec.kind == "observer":
            ctrl = make_observer(env_cfg, load_observer_config(path))
        elif spec.kind == "adaptive_observer":
            from repro.config import load_adaptive_observer_config
            ctrl = make_adaptive_observer(env_cfg, load_adaptive_observer_config(path))
        else:
            from repro.config import load_leader_predecessor_config
            from repro.control.string_pid import LeaderPredecessorPID
            ctrl = LeaderPredecessorPID(env_cfg, load_leader_predecessor_config(path))
        ctrl.name = name
        return SafeController(ctrl, stop)
    if spec.kind in ("policy", "residual"):
        import torch

        from repro.learn.policy import load_policy
        torch.set_num_threads(1)  # per-frame cost is measured (and best) on one pinned thread everywhere
        policy = load_policy(checkpoint or spec.checkpoint(), which=spec.weights, window=actor_window)
        policy.name = name
        if spec.kind == "residual":  # base + bounded residual; the composer clips the actor's Eq. (9) columns itself
            from repro.learn.residual import ResidualController
            res = policy.meta["train_config"]["residual"]
            ctrl = ResidualController(make_composer(res["base"], res["bound"], env_cfg, true_cfg), policy, name)
            return SafeController(ctrl, stop)
        return SafeController(policy, stop, obs_bound=trained_obs_bound(env_cfg))
    raise ReproError(f"--controller: {name} is trained by stable-baselines3 and shown in Fig. 6 only; "
                     f"choose one of {', '.join(registry.evaluable())}")


def make_composer(base: str, bound: float, env_cfg: EnvConfig, true_cfg: EnvConfig | None = None):
    """A :class:`~repro.learn.residual.ResidualComposer` over the classical entry ``base``, built from ``env_cfg``
    (the nominal figures; an oracle base from ``true_cfg``)."""
    from repro.learn.residual import ResidualComposer
    spec = registry.get(base)
    if spec.kind not in ("pid", "observer", "adaptive_observer"):
        raise ReproError(f"residual.base: {base} is not a classical controller (kind {spec.kind}); "
                         f"choose one of {', '.join(n for n, e in registry.REGISTRY.items() if e.kind in ('pid', 'observer', 'adaptive_observer'))}")
    inner = _make(base, env_cfg, true_cfg=true_cfg).inner
    return ResidualComposer(inner, bound, T.action_limits(env_cfg.robot)[1], obs_bound=trained_obs_bound(env_cfg))


def composer_factory(cfg, env_cfg: EnvConfig):
    """For a training config with ``residual:``, a callable making a composer over its base (built from ``env_cfg``'s
    nominal figures), as :func:`repro.learn.train.train` takes it; None for any other config."""
    if getattr(cfg, "residual", None) is None:
        return None
    return lambda: make_composer(cfg.residual.base, cfg.residual.bound, env_cfg)
