"""Build any registered controller by name (``repro.registry``), wrapped in the same safety layer."""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

from repro import registry
from repro.config import EnvConfig, ObserverPIDConfig, load_observer_config, load_pid_config
from repro.control.base import OwnLeaderOnly, SafeController
from repro.control.observer import ObserverParams, ObserverPIDController
from repro.control.onnx_policy import OnnxPolicyController, onnx_path
from repro.control.pid import PIDController, PIDGains
from repro.envs import task as T
from repro.io import REPO_ROOT, ReproError
from repro.learn.residual import AXES

if TYPE_CHECKING:
    from repro.config import AdaptiveObserverPIDConfig, RawPIDBlendConfig, TrainConfig
    from repro.control.adaptive_observer import AdaptiveObserverPIDController, RawPIDBlend
    from repro.learn.actor_inputs import ActorInputs
    from repro.learn.residual import ResidualComposer


class BuildRequest(NamedTuple):
    """What a kind's builder gets: the entry, the nominal config it is built from, its weights folder (None: the
    shipped ones), a sliding actor window, and the run's true condition (an oracle entry's only)."""

    spec: registry.ControllerSpec
    env_cfg: EnvConfig
    checkpoint: Path | None
    actor_window: int | None
    true_cfg: EnvConfig | None


# a kind's builder: the request -> (the controller, the observation bound its inputs are clipped to, or None)
Builder = Callable[[BuildRequest], "tuple[Any, float | None]"]


def pid_gains(name: str) -> dict[str, PIDGains]:
    return gains_of(load_pid_config(registry.get(name).pid_path))


def gains_of(cfg: Any) -> dict[str, PIDGains]:
    """The three axes' gains of a PID config (any config with ``x``, ``y`` and ``z`` gains)."""
    return {ax: PIDGains(g.kp, g.ki, g.kd) for ax, g in (("x", cfg.x), ("y", cfg.y), ("z", cfg.z))}


def make_observer(env_cfg: EnvConfig, cfg: ObserverPIDConfig) -> ObserverPIDController:
    """The (unwrapped) ``pid_observer`` controller of an observer config."""
    o = cfg.observer
    return ObserverPIDController(env_cfg, gains_of(cfg), ObserverParams(o.accel_psd, o.yaw_accel_psd, o.feedforward))


def make_adaptive_observer(
    env_cfg: EnvConfig, cfg: AdaptiveObserverPIDConfig, files: dict[str, str] | None = None
) -> AdaptiveObserverPIDController:
    """The (unwrapped) ``pid_observer_adaptive`` controller of an adaptive observer config; ``files``: the texts of
    the config files it names (a pinned base's, :func:`base_pin`), read instead of the repository's."""
    from repro.control.adaptive_observer import AdaptiveObserverPIDController

    o, b = cfg.observer, cfg.bank
    return AdaptiveObserverPIDController(
        env_cfg,
        gains_of(cfg),
        ObserverParams(o.accel_psd, o.yaw_accel_psd, o.feedforward),
        b.delays_steps(env_cfg.world.control_dt),
        b.sigmas(),
        b.forgetting,
        b.noise_gain_scale,
        b.switch_margin,
        b.prior_nats,
        b.noise_window,
        b.noise_min_samples,
        b.evidence,
        b.evidence_horizon,
        b.noise_hold_periods,
        raw_pid_blend(env_cfg, b.blend, files),
        b.motion_model,
        b.noise_forgetting,
        b.delay_gain_scale,
        b.delay_dwell_periods,
    )


def raw_pid_blend(
    env_cfg: EnvConfig, cfg: RawPIDBlendConfig | None, files: dict[str, str] | None = None
) -> RawPIDBlend | None:
    """The :class:`~repro.control.adaptive_observer.RawPIDBlend` of a ``bank.blend`` config (None: none)."""
    if cfg is None:
        return None
    from repro.config import PIDConfig
    from repro.control.adaptive_observer import RawPIDBlend

    gains = _config_from(PIDConfig, cfg.pid_config, files) if files else load_pid_config(REPO_ROOT / cfg.pid_config)
    pid = PIDController(env_cfg.robot, env_cfg.task, env_cfg.world.control_dt, gains_of(gains))
    return RawPIDBlend(pid, **cfg.model_dump(exclude={"pid_config"}))  # the config's fields are its arguments


def config_files(spec: registry.ControllerSpec) -> dict[str, str]:
    """The config files a classical entry is built from, in order (relative path -> text): its ``pid_config``, and
    for the adaptive observer its blend's PID gains."""
    if not spec.pid_config:
        return {}
    files = {spec.pid_config: spec.pid_path.read_text()}
    if spec.kind == "adaptive_observer":
        from repro.config import load_adaptive_observer_config

        blend = load_adaptive_observer_config(spec.pid_path).bank.blend
        if blend is not None:  # the blend's PID gains are part of the controller
            files[blend.pid_config] = (REPO_ROOT / blend.pid_config).read_text()
    return files


def _files_sha1(files: dict[str, str]) -> str:
    return hashlib.sha1(b"".join(t.encode() for t in files.values())).hexdigest()


def base_pin(base: str) -> dict[str, Any]:
    """What a residual run records of its base (``policy.json``'s ``residual_base``, issue 39): the entry, the full
    text of every config file it is built from, and their SHA-1 (:func:`config_sha1`'s). Loading the run builds the
    base from these texts, whatever the repository's files say by then."""
    spec = registry.get(base)
    files = config_files(spec)
    return {"controller": base, "kind": spec.kind, "files": files, "sha1": _files_sha1(files)}


def config_sha1(controller: str | registry.ControllerSpec, checkpoint: Path | None = None) -> str | None:
    """SHA-1 of the classical config a controller is built from -- its own ``pid_config``, or for a residual the base
    pinned in its run folder (``checkpoint``, default the shipped seed 0) -- (None for anything else): it keys result
    caches beside the weights, so a retuned config is evaluated again."""
    spec = registry.resolve(controller)
    if spec.kind == "residual":
        pin = pinned_base(checkpoint or spec.checkpoint(), required=False)
        if pin is not None:
            return str(pin["sha1"])
        from repro.config import load_train_config

        residual = load_train_config(spec.train_path).residual
        assert residual is not None  # a residual entry's config has a residual: section (tested)
        spec = registry.get(residual.base)
    if spec.kind == "onnx" or not spec.pid_config:
        return None
    return _files_sha1(config_files(spec))


def pinned_base(folder: Path | None, required: bool = True) -> dict[str, Any] | None:
    """The base pinned in a residual run folder's ``policy.json`` (None without one, unless ``required``: then a run
    that pins no base is refused in one line, never run quietly on the repository's current base)."""
    from repro.io import CheckpointError, read_json

    if folder is None:
        return None
    folder = Path(folder)
    meta_path = (folder.parent if folder.is_file() else folder) / "policy.json"
    pin = read_json(meta_path).get("residual_base") if meta_path.is_file() else None
    if pin is None and required:
        raise CheckpointError(
            f"{meta_path}: the run pins no base (residual_base, since 0.19.0): it would run on whatever "
            "configs/pid/ holds now; retrain it, or pin the base it was evaluated on (docs/training.md)"
        )
    return pin


def _config_from(model: Any, rel: str, files: dict[str, str]) -> Any:
    """A config model parsed from a pinned file's text (one-line error naming the file and the field)."""
    import yaml

    from repro.config import parse_model

    if rel not in files:
        raise ReproError(f"pinned base: {rel} is not among its files ({', '.join(files)})")
    return parse_model(model, yaml.safe_load(files[rel]), f"{rel} (pinned)")


def build_pinned_base(pin: dict[str, Any], env_cfg: EnvConfig, true_cfg: EnvConfig | None = None) -> Any:
    """The (unwrapped) classical base of a residual run from its pin, or a one-line error when today's code cannot
    build it (a field that no longer exists, a kind that changed)."""
    from repro.config import AdaptiveObserverPIDConfig, ObserverPIDConfig, PIDConfig
    from repro.io import CheckpointError

    spec = registry.get(pin["controller"])
    if spec.kind != pin.get("kind") or not spec.pid_config:
        raise CheckpointError(
            f"pinned base {pin['controller']}: it was a {pin.get('kind')} controller, the registry has a {spec.kind}"
        )
    files = dict(pin["files"])
    if _files_sha1(files) != pin["sha1"]:
        raise CheckpointError(f"pinned base {pin['controller']}: its files do not match its SHA-1 (edited by hand?)")
    cfg_env = true_cfg if spec.oracle and true_cfg is not None else env_cfg
    try:
        if spec.kind == "adaptive_observer":
            return make_adaptive_observer(
                cfg_env, _config_from(AdaptiveObserverPIDConfig, spec.pid_config, files), files
            )
        if spec.kind == "observer":
            return make_observer(cfg_env, _config_from(ObserverPIDConfig, spec.pid_config, files))
        cfg = _config_from(PIDConfig, spec.pid_config, files)
        return PIDController(cfg_env.robot, cfg_env.task, cfg_env.world.control_dt, gains_of(cfg))
    except ReproError as exc:
        raise CheckpointError(f"pinned base {pin['controller']} cannot be rebuilt: {exc}") from None


def checkpoint_sha1(controller: str | registry.ControllerSpec, checkpoint: Path | None = None) -> str | None:
    """SHA-1 of the weights a trained controller would load (None for PID): keys result caches."""
    spec = registry.resolve(controller)
    if spec.kind == "onnx":
        return hashlib.sha1(onnx_path(spec.name).read_bytes()).hexdigest()
    if not spec.learned:
        return None
    from repro.learn.policy import deployed_weights, weights_path

    folder = checkpoint or spec.checkpoint()
    if folder is None:
        return None
    path = weights_path(folder, deployed_weights(folder, spec.weights))
    return hashlib.sha1(path.read_bytes()).hexdigest() if path.is_file() else None


def trained_obs_bound(env_cfg: EnvConfig) -> float:
    """|s| <= 0.5: Eq. (9) at the termination bounds (error = bound, range = 2 bound), where training stops."""
    return float(max(T.bounds(env_cfg.task) / (2.0 * T.bounds(env_cfg.task))))


def make_controller(
    controller: str | registry.ControllerSpec,
    env_cfg: EnvConfig,
    checkpoint: Path | None = None,
    actor_window: int | None = None,
    true_cfg: EnvConfig | None = None,
    topology: str = "predecessor",
    check_critic: bool = True,
) -> SafeController | OwnLeaderOnly:
    """The controller ``controller`` (a registry name, ``onnx:FILE``, or the :class:`~repro.registry.ControllerSpec`
    a caller already resolved: the registry is visited once) for a follower whose formation edge has ``topology``:
    a controller that reads Eq. (9) only gets the first 3 columns of a ``leader_predecessor`` observation (the paper's
    controllers keep Eq. 9); one that needs the root's broadcast is refused elsewhere, in one line."""
    spec = registry.resolve(controller)
    if spec.topology == "leader_predecessor" and topology != "leader_predecessor":  # refused before anything loads
        raise ReproError(
            f"--controller: {spec.name} reads the root leader's broadcast (topology leader_predecessor); "
            f"run it with `repro eval formation` on a formation whose topology is leader_predecessor "
            f"(e.g. configs/formations/column_50_lp.yaml)"
        )
    if spec.learned and (folder := checkpoint or spec.checkpoint()) is not None:
        from repro.learn.form import check_form

        # weights of another form: one line naming both, never a result labelled with a controller that did not make it
        check_form(spec.name, folder, critic=check_critic)
    ctrl = build(spec, env_cfg, checkpoint, actor_window, true_cfg)
    return OwnLeaderOnly(ctrl) if topology == "leader_predecessor" and spec.topology == "predecessor" else ctrl


def build(
    spec: registry.ControllerSpec,
    env_cfg: EnvConfig,
    checkpoint: Path | None = None,
    actor_window: int | None = None,
    true_cfg: EnvConfig | None = None,
) -> SafeController:
    """Build ``spec``'s controller with the builder its kind names (:func:`builder_of`), in the safety wrapper.

    ``env_cfg`` is what the controller is built to assume: the nominal figures a deployed robot
    has. ``true_cfg`` is the condition the run really meets; only a registry entry marked
    ``oracle`` (a labelled reference, e.g. ``pid_observer_oracle``) is built from it.
    Trained policies see observations clipped to the bounds they were trained in
    (:func:`trained_obs_bound`); the PID reads the error unclipped."""
    if spec.oracle and true_cfg is not None:
        env_cfg = true_cfg
    make = builder_of(spec)
    if make is None:
        raise ReproError(
            f"--controller: {spec.name} is trained by stable-baselines3 and shown in Fig. 6 only; "
            f"choose one of {', '.join(registry.evaluable())}"
        )
    if checkpoint is not None and spec.kind not in ("policy", "residual"):
        what = "an ONNX file" if spec.kind == "onnx" else f"a classical controller (a PID, kind {spec.kind})"
        raise ReproError(
            f"--checkpoint: {spec.name} is {what} and loads no {'other ' if spec.kind == 'onnx' else ''}weights "
            f"(got {checkpoint})"
        )
    stop = T.normalize_action([0.0, 0.0, 0.0], env_cfg.robot)
    ctrl, obs_bound = make(BuildRequest(spec, env_cfg, checkpoint, actor_window, true_cfg))
    ctrl.name = spec.name
    return SafeController(ctrl, stop, obs_bound=obs_bound)


def _classical(req: BuildRequest) -> tuple[Any, float | None]:
    spec, env_cfg = req.spec, req.env_cfg
    path = spec.pid_path
    if spec.kind == "pid":
        return PIDController(
            env_cfg.robot, env_cfg.task, env_cfg.world.control_dt, gains_of(load_pid_config(path))
        ), None
    if spec.kind == "observer" and spec.reads_stamp:  # told each packet's age by its stamp (issue 39)
        from repro.control.stamped_observer import StampedObserverPIDController

        cfg = load_observer_config(path)
        o = cfg.observer
        params = ObserverParams(o.accel_psd, o.yaw_accel_psd, o.feedforward)
        return StampedObserverPIDController(env_cfg, gains_of(cfg), params), None
    if spec.kind == "observer":
        return make_observer(env_cfg, load_observer_config(path)), None
    if spec.kind == "adaptive_observer":
        from repro.config import load_adaptive_observer_config

        return make_adaptive_observer(env_cfg, load_adaptive_observer_config(path)), None
    from repro.config import load_leader_predecessor_config
    from repro.control.string_pid import LeaderPredecessorPID

    return LeaderPredecessorPID(env_cfg, load_leader_predecessor_config(path)), None


def _policy(req: BuildRequest) -> tuple[Any, float | None]:
    spec, env_cfg, checkpoint, actor_window, true_cfg = req
    import torch

    from repro.learn.policy import deployed_weights, load_policy

    torch.set_num_threads(1)  # per-frame cost is measured (and best) on one pinned thread everywhere
    folder = checkpoint or spec.checkpoint()
    assert folder is not None  # a learned entry has a weights folder
    policy = load_policy(folder, which=deployed_weights(folder, spec.weights), window=actor_window)
    policy.name = spec.name
    if spec.kind == "residual":  # base + bounded residual; the composer clips the actor's Eq. (9) columns itself
        from repro.learn.residual import ResidualController

        res = policy.meta["train_config"]["residual"]
        pin = pinned_base(folder)  # the base it was trained with, from its own record (refused without one)
        return ResidualController(
            make_composer(
                res["base"],
                res["bound"],
                env_cfg,
                true_cfg,
                res.get("noise_input", False),
                pin=pin,
                axes=tuple(res.get("axes", AXES)),
            ),
            policy,
            spec.name,
        ), None
    extra = policy.meta["train_config"].get("actor_inputs")
    if extra:  # an actor that reads more than Eq. (9): its inputs clip Eq. (9) themselves
        from repro.learn.actor_inputs import AugmentedController

        return AugmentedController(make_actor_inputs(extra, env_cfg, true_cfg), policy, spec.name), None
    return policy, trained_obs_bound(env_cfg)


def _onnx(req: BuildRequest) -> tuple[Any, float | None]:
    """An exported actor on onnxruntime: no torch on this path; an exported residual runs composed with the base
    its file records (numpy + onnxruntime)."""
    spec, env_cfg, true_cfg = req.spec, req.env_cfg, req.true_cfg
    actor = OnnxPolicyController(onnx_path(spec.name))
    residual = actor.meta.get("residual")
    if residual:
        from repro.learn.residual import ResidualController

        return ResidualController(
            make_composer(
                residual["base"],
                residual["bound"],
                env_cfg,
                true_cfg,
                residual.get("noise_input", False),
                pin=actor.meta.get("residual_base"),
                axes=tuple(residual.get("axes", AXES)),
            ),
            actor,
            spec.name,
        ), None
    return actor, trained_obs_bound(env_cfg)


def builder_of(spec: registry.ControllerSpec) -> Builder | None:
    """The builder ``spec``'s kind names: (spec, nominal cfg, checkpoint, window, true cfg) -> (the unwrapped
    controller, the observation bound its inputs are clipped to or None); None for a kind that is not evaluable."""
    if spec.kind in ("pid", "observer", "adaptive_observer", "string_pid"):
        return _classical
    if spec.kind in ("policy", "residual"):
        return _policy
    if spec.kind == "onnx":
        return _onnx
    return None


def make_composer(
    base: str,
    bound: float,
    env_cfg: EnvConfig,
    true_cfg: EnvConfig | None = None,
    noise_input: bool = False,
    pin: dict[str, Any] | None = None,
    axes: tuple[str, ...] = AXES,
) -> ResidualComposer:
    """A :class:`~repro.learn.residual.ResidualComposer` over the classical entry ``base``, built from ``env_cfg``
    (the nominal figures; an oracle base from ``true_cfg``): from the run's pinned base (``pin``, what a trained
    residual loads) or, to train one, from the repository's config (the composer then carries that pin)."""
    from repro.learn.residual import ResidualComposer

    spec = registry.get(base)
    if spec.kind not in ("pid", "observer", "adaptive_observer"):
        raise ReproError(
            f"residual.base: {base} is not a classical controller (kind {spec.kind}); "
            "choose one of "
            + ", ".join(n for n, e in registry.REGISTRY.items() if e.kind in ("pid", "observer", "adaptive_observer"))
        )
    if pin is not None and pin["controller"] != base:
        raise ReproError(f"residual.base: the run pins {pin['controller']}, its config names {base}")
    inner = (
        build_pinned_base(pin, env_cfg, true_cfg) if pin is not None else build(spec, env_cfg, true_cfg=true_cfg).inner
    )
    composer = ResidualComposer(
        inner,
        bound,
        T.action_limits(env_cfg.robot)[1],
        obs_bound=trained_obs_bound(env_cfg),
        noise_input=noise_input,
        axes=axes,
    )
    composer.base_pin = pin if pin is not None else base_pin(base)
    return composer


def make_actor_inputs(names: list[str], env_cfg: EnvConfig, true_cfg: EnvConfig | None = None) -> ActorInputs:
    """The :class:`~repro.learn.actor_inputs.ActorInputs` of ``names``; ``slot_velocity`` is the estimate of a
    ``pid_observer_adaptive`` built from ``env_cfg`` (the nominal figures and the ranges)."""
    from repro.learn.actor_inputs import ActorInputs

    observer = (
        build(registry.get(registry.ADAPTIVE_CLASSICAL), env_cfg, true_cfg=true_cfg).inner
        if "slot_velocity" in names
        else None
    )
    return ActorInputs(list(names), env_cfg.robot, observer, obs_bound=trained_obs_bound(env_cfg))


def composer_factory(cfg: TrainConfig, env_cfg: EnvConfig) -> Callable[[], Any] | None:
    """For a training config with ``residual:``, a callable making a composer over its base (built from ``env_cfg``'s
    nominal figures); with ``actor_inputs``, a callable making its actor inputs; as :func:`repro.learn.train.train`
    takes them (picklable: collection workers are spawned processes). None for any other config."""
    from functools import partial

    residual = getattr(cfg, "residual", None)
    if residual is not None:
        return partial(
            make_composer,
            residual.base,
            residual.bound,
            env_cfg,
            noise_input=residual.noise_input,
            axes=tuple(residual.axes),
        )
    if getattr(cfg, "actor_inputs", None):
        return partial(make_actor_inputs, list(cfg.actor_inputs), env_cfg)
    return None
