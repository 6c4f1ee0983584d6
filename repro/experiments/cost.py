"""Per-frame cost (paper 4.2): controller time, process memory and CPU for each controller.

Measured in-process around ``controller.act`` (observation in -> action out), like the paper's
per-frame processing time. Each controller runs in its own fresh process so that peak
memory is its own.
"""

from __future__ import annotations

import os
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from repro import registry
from repro.config import PAPER, EnvConfig


def _export(args) -> str:
    name, path = args
    from repro import registry
    from repro.learn.export import export_policy

    folder = registry.get(name).checkpoint()
    assert folder is not None  # a learned entry
    export_policy(folder, path)
    return path


def _one(args) -> dict:
    name, env_cfg_json, episodes, max_speed = args
    from repro.control.onnx_policy import is_onnx

    if not is_onnx(name):  # the ONNX controller's process never loads torch
        import torch

        torch.set_num_threads(1)
    from repro.experiments.random_motion import run_random_motion
    from repro.experiments.summary import WARMUP_STEPS, latency_stats, peak_rss_mb

    env_cfg = EnvConfig.model_validate_json(env_cfg_json)
    c0, t0 = time.process_time(), time.perf_counter()
    traces, _, _ = run_random_motion(name, max_speed, episodes, 1000, env_cfg)
    cpu = 100.0 * (time.process_time() - c0) / (time.perf_counter() - t0)
    lat = np.concatenate([t.latency_ns["follower"][WARMUP_STEPS:] for t in traces]) / 1e3  # as the summaries measure it
    return {
        **latency_stats(traces),
        "latency_mean_us": float(lat.mean()),
        "frames": len(lat),
        "peak_rss_mb": peak_rss_mb(),
        "cpu_percent": cpu,
        "cpu_percent_note": "whole process (simulation + controller), one core = 100 %",
    }


def _recording_cost(env_cfg_json: str) -> dict:
    """A 60 s five-robot V shape: rollout time, recording time and file size."""
    import tempfile
    from pathlib import Path

    import torch

    torch.set_num_threads(1)
    from repro.config import CONFIG_DIR, FormationConfig, LeaderSegment, load_formation_config
    from repro.experiments.v_shape import run_v_shape
    from repro.viz.recording import write_recording

    env_cfg = EnvConfig.model_validate_json(env_cfg_json)
    f = load_formation_config(CONFIG_DIR / "formations" / "v_shape.yaml")
    f = FormationConfig(
        **{
            **f.model_dump(),
            "duration_s": 60.0,
            "leader_path": [*f.model_dump()["leader_path"], LeaderSegment(duration_s=45.0, vx=0.5).model_dump()],
        }
    )
    t0 = time.perf_counter()
    trace, _, _ = run_v_shape(registry.COST_CONTROLLER, env_cfg, f)
    rollout_s = time.perf_counter() - t0
    with tempfile.TemporaryDirectory() as d:
        info = write_recording(trace, Path(d) / "v60.rrd", env_cfg)
    return {
        "rollout_s": rollout_s,
        "recording_s": info["seconds"],
        "overhead_percent": 100 * info["seconds"] / rollout_s,
        "file_mb": info["bytes"] / 1e6,
        "steps": len(trace.times) - 1,
        "robots": len(trace.names),
    }


ONNX_PREFIX = "onnx_"  # "onnx_rsac": the shipped rsac exported by ``repro export`` to a temporary file


def measure_costs(
    env_cfg: EnvConfig, episodes: int = 3, max_speed: float = 1.0, controllers=registry.BENCH_CONTROLLERS
) -> dict:
    """Each controller in a fresh process (``max_tasks_per_child=1``): its peak memory is its own."""
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as tmp, ProcessPoolExecutor(max_workers=1, max_tasks_per_child=1) as ex:

        def resolve(c: str) -> str:
            if not c.startswith(ONNX_PREFIX):
                return c
            from repro.control.onnx_policy import PREFIX

            return PREFIX + ex.submit(_export, (c[len(ONNX_PREFIX) :], str(Path(tmp) / f"{c}.onnx"))).result()

        jobs = [(resolve(c), env_cfg.model_dump_json(), episodes, max_speed) for c in controllers]
        results = list(ex.map(_one, jobs))  # one at a time: no competition for the cores
        recording = ex.submit(_recording_cost, env_cfg.model_dump_json()).result()
    import platform

    return {
        "machine": f"{platform.processor() or platform.machine()}, {__import__('os').cpu_count()} cores",
        "controllers": dict(zip(controllers, results, strict=True)),
        "recording_60s_v_shape": recording,
        "paper": dict(PAPER["cost"]),
    }


def time_training(name: str = registry.DEFAULT_CONTROLLER, steps: int = 20_000) -> dict:
    """End-to-end training throughput: ``repro train NAME --steps STEPS`` with the shipped config, in a fresh
    process (start-up, warm-up, learning and its one evaluation included), extrapolated to 1M env steps.
    The load average before the run is recorded beside it: time only on an otherwise idle machine."""
    import os
    import subprocess
    import sys
    import tempfile

    from repro.io import git_commit

    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="repro_train_timing_") as tmp:
        t0 = time.perf_counter()
        r = subprocess.run(
            [
                sys.executable,
                "-m",
                "repro.cli",
                "train",
                name,
                "--steps",
                str(steps),
                "--seed",
                "0",
                "--out",
                f"{tmp}/run",
                "--no-progress",
            ],
            capture_output=True,
            text=True,
        )
        wall = time.perf_counter() - t0
    if r.returncode != 0:
        from repro.io import ReproError

        raise ReproError(
            f"repro train {name} --steps {steps} failed: {(r.stderr or r.stdout).strip().splitlines()[-1:]}"
        )
    return {
        "name": name,
        "steps": steps,
        "wall_s": wall,
        "min_per_1m_steps": wall * 1e6 / steps / 60,
        "load_average_before": load_before,
        "cpus": os.cpu_count(),
        "cpu": cpu_model(),
        "git_commit": git_commit(),
    }


# where a gradient step's time goes: torch.profiler's self-CPU time grouped by what the op does
PROFILE_GROUPS = (
    ("LSTM backward", ("rnn_layer_backward", "lstm_backward", "_thnn_fused_lstm_cell_backward")),
    ("LSTM forward", ("rnn_layer", "lstm", "_thnn_fused_lstm_cell")),
    ("matrix products (MLP layers, fwd + bwd)", ("aten::mm", "aten::addmm", "aten::bmm", "aten::linear")),
    (
        "activations (ReLU, tanh, exp, softplus, fwd + bwd)",
        ("clamp_min", "threshold_backward", "relu", "tanh", "softplus", "exp", "log"),
    ),
    ("optimisers (Adam step, zero_grad, grad clipping)", ("Optimizer", "_fused_adam", "clip_grad", "norm", "zero_")),
    ("copies, indexing, masks", ("copy_", "index", "nonzero", "cat", "masked", "where", "clone", "contiguous")),
    ("elementwise arithmetic and reductions", ("mul", "add", "sub", "div", "sum", "mean", "pow", "min", "neg")),
)


def cpu_model() -> str:
    """The processor's name (timings move with it: the same code ran 12 ms and 18 ms per gradient step on two
    2-core machines of this project's kind), written beside every timing."""
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    import platform

    return platform.processor() or "unknown"


def _agent_and_batches(config: str, n: int, seed: int = 0):
    """``config``'s agent and ``n`` batches from a synthetic buffer (the gradient-step benchmark's)."""
    from repro.config import load_train_config
    from repro.envs.core import FormationCore
    from repro.learn.buffer import EpisodeReplayBuffer
    from repro.learn.state import make_agent

    cfg = load_train_config(config)
    agent = make_agent(cfg, seed, 3, 3, FormationCore.PRIVILEGED_DIM)
    rng = np.random.default_rng(seed)
    buf = EpisodeReplayBuffer(100_000, agent.stored_obs_dim, 3)
    for _ in range(50):
        buf.add(rng.normal(size=(201, agent.stored_obs_dim)), rng.uniform(-1, 1, (200, 3)), rng.normal(size=200), False)
    seq, burn = (cfg.seq_len, cfg.burn_in) if cfg.algo == "rsac" else (1, 0)
    return cfg, agent, [buf.sample(cfg.batch_size, seq, burn, rng) for _ in range(n)]


def profile_gradient_step(config: str, updates: int = 30, seed: int = 0) -> dict:
    """One thread, ``updates`` gradient steps of ``config``'s agent on a synthetic buffer (the benchmark's):
    wall time per step and its split by op group (torch.profiler self-CPU time)."""
    import torch
    from torch.profiler import ProfilerActivity, profile

    torch.set_num_threads(1)
    _cfg, agent, batches = _agent_and_batches(config, updates + 5, seed)
    for b in batches[:5]:
        agent.update(b)
    t0 = time.perf_counter()
    with profile(activities=[ProfilerActivity.CPU]) as prof:
        for b in batches[5:]:
            agent.update(b)
    wall_ms = (time.perf_counter() - t0) / updates * 1e3
    groups = {name: 0.0 for name, _ in PROFILE_GROUPS}
    groups["other"] = 0.0
    total = 0.0
    for ev in prof.key_averages():
        us = ev.self_cpu_time_total / updates
        total += us
        name = next((g for g, keys in PROFILE_GROUPS if any(k in ev.key for k in keys)), "other")
        groups[name] += us
    return {
        "config": config,
        "updates": updates,
        "torch_threads": 1,
        "wall_ms_per_update_profiled": wall_ms,
        "self_cpu_ms_per_update": total / 1e3,
        "groups_ms": {k: v / 1e3 for k, v in groups.items()},
        "load_average_before": os.getloadavg()[0],
        "cpu": cpu_model(),
        "note": "profiler overhead included in the wall time",
    }


def _interleaved_blocks(blocks: dict, per_block: int, repeats: int) -> dict[object, list[float]]:
    """Time each ``blocks[k]()`` (``per_block`` units of work) ``repeats`` times, interleaved so that a slow spell
    of a shared host hits every variant: ms per unit, per block."""
    out: dict[object, list[float]] = {k: [] for k in blocks}
    for _ in range(repeats):
        for k, fn in blocks.items():
            t0 = time.perf_counter()
            fn()
            out[k].append((time.perf_counter() - t0) / per_block * 1e3)
    return out


def two_core_scaling(
    config: str, updates: int = 50, train_steps: int = 20_000, seed: int = 0, repeats: int = 3
) -> dict:
    """What the second core can buy the shipped training (issue 17), each measured on this machine:

    - the gradient step on 1 and on 2 intra-op threads (``config``'s real update; ``repeats`` interleaved blocks
      of ``updates`` steps each, the fastest block kept);
    - a data-parallel ceiling: the update's actor and critic passes (forward and backward) on the whole batch
      on one thread, against its two halves at once on two threads (what splitting the update by sequences
      could reach at best: no reduction, no optimiser step);
    - collection: ms per transition of the 8-pair scene with the batched actor (physics, acting, privileged state);
    - the floor they imply for ``train_steps`` env steps: CPU-seconds of updates and collection, over two cores.
    """
    from concurrent.futures import ThreadPoolExecutor

    import torch

    from repro.config import load_env_config, resolve_repo_path
    from repro.envs.formation import VecLeaderFollowerEnv

    cfg, agent, batches = _agent_and_batches(config, updates + 5, seed)
    for b in batches[:5]:
        agent.update(b)

    def updates_on(threads: int) -> None:
        torch.set_num_threads(threads)
        for b in batches[5:]:
            agent.update(b)

    blocks = _interleaved_blocks({1: lambda: updates_on(1), 2: lambda: updates_on(2)}, updates, repeats)
    per_thread = {k: min(v) for k, v in blocks.items()}  # the fastest block: the floor below stays a lower bound
    torch.set_num_threads(1)
    actor, critic = agent.actor, agent.critic

    def passes(b0: int, b1: int) -> None:  # the update's networks, forward and backward, on sequences b0..b1
        b = batches[0]
        x = torch.from_numpy(b.obs[b0:b1, :, : agent.obs_dim]).contiguous()
        xc = torch.from_numpy(b.obs[b0:b1, :-1]).reshape(-1, agent.stored_obs_dim)
        a, logp, _ = actor(x)
        q1, q2 = critic.q(critic.features(xc), a[:, :-1].reshape(-1, agent.act_dim))
        (logp.sum() - q1.sum() - q2.sum()).backward()
        q1, q2 = critic.q(critic.features(xc), torch.from_numpy(b.act[b0:b1]).reshape(-1, agent.act_dim))
        (q1.sum() + q2.sum()).backward()

    half, n = cfg.batch_size // 2, max(2, updates // 2)
    with ThreadPoolExecutor(2) as pool:
        for _ in range(3):
            passes(0, cfg.batch_size)
            list(pool.map(lambda r: passes(*r), ((0, half), (half, cfg.batch_size))))

        def repeat(fn):
            return lambda: [fn() for _ in range(n)]

        pb = _interleaved_blocks(
            {
                "whole": repeat(lambda: passes(0, cfg.batch_size)),
                "halves": repeat(lambda: list(pool.map(lambda r: passes(*r), ((0, half), (half, cfg.batch_size))))),
            },
            n,
            repeats,
        )
        whole, halves = min(pb["whole"]), min(pb["halves"])
    env_cfg = load_env_config(resolve_repo_path(cfg.env) if cfg.env else None)
    vec = VecLeaderFollowerEnv(env_cfg, num_pairs=cfg.num_envs)
    obs = vec.reset_pairs(list(range(cfg.num_envs)), list(range(cfg.num_envs)))
    agent.reset_state(cfg.num_envs)
    t0, steps = time.perf_counter(), 100
    for _ in range(steps):
        obs, *_rest = vec.step(agent.act(obs, deterministic=False))
        vec.privileged_state()
    collect_ms = (time.perf_counter() - t0) / (steps * cfg.num_envs) * 1e3
    n_updates = (train_steps - cfg.warmup_steps) * cfg.updates_per_step
    cpu_s = (n_updates * per_thread[1] + train_steps * collect_ms) / 1e3
    return {
        "config": config,
        "cpu": cpu_model(),
        "load_average_before": os.getloadavg()[0],
        "update_ms": {str(k): v for k, v in per_thread.items()},
        "update_ms_blocks": {str(k): v for k, v in blocks.items()},
        "passes_whole_batch_one_thread_ms": whole,
        "passes_two_halves_two_threads_ms": halves,
        "collect_ms_per_transition": collect_ms,
        "train_steps": train_steps,
        "updates": n_updates,
        "cpu_s": cpu_s,
        "floor_two_cores_s": cpu_s / 2,
    }


def compiled_update(config: str, updates: int = 40, seed: int = 0, repeats: int = 3) -> dict:
    """Does ``torch.compile`` (inductor, C++ kernels on CPU) pay for ``config``'s gradient step (issue 17's idea)?

    Two agents of the same config and seed, one eager, one with its actor's forward and its critics' Q heads
    compiled (dynamic shapes: a feed-forward critic sees a different row count per batch); the LSTM itself
    stays the aten kernel (Dynamo does not trace ``nn.LSTM``). One thread; the first compiled update (the
    compilation) is timed apart; then ``repeats`` interleaved blocks of ``updates`` steps on the same batches,
    the fastest kept. Same update in distribution, not bit for bit: inductor draws the actor's noise from a
    stream of its own, so the losses of the first step are reported side by side."""
    import torch

    torch.set_num_threads(1)
    _, eager, batches = _agent_and_batches(config, updates + 5, seed)
    _cfg, compiled, _b = _agent_and_batches(config, 1, seed)
    compiled.actor.compile(dynamic=True)
    for c in (compiled.critic, compiled.critic_target):
        c.q = torch.compile(c.q, dynamic=True)
    t0 = time.perf_counter()
    first = compiled.update(batches[0])
    compile_s = time.perf_counter() - t0
    ref = eager.update(batches[0])
    for b in batches[1:5]:  # both warm, and past any recompilation for the batch's row count
        eager.update(b)
        compiled.update(b)

    def block(agent):
        return lambda: [agent.update(b) for b in batches[5:]]

    blocks = _interleaved_blocks({"eager": block(eager), "compiled": block(compiled)}, updates, repeats)
    return {
        "config": config,
        "cpu": cpu_model(),
        "load_average_before": os.getloadavg()[0],
        "updates": updates,
        "compile_s": compile_s,
        "eager_ms": min(blocks["eager"]),
        "compiled_ms": min(blocks["compiled"]),
        "blocks_ms": blocks,
        "torch": torch.__version__,
        "first_step_losses": {
            "eager": {k: ref[k] for k in ("critic_loss", "actor_loss")},
            "compiled": {k: first[k] for k in ("critic_loss", "actor_loss")},
        },
    }
