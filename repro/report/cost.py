"""What things cost: per-frame latency, benchmarks, training throughput and where a gradient step's time goes."""

from __future__ import annotations

from pathlib import Path

from repro import registry
from repro import results as R
from repro.config import PAPER
from repro.report.common import LABEL, ONNX, load_json

BAR_S_PER_20K = 36  # issue 17: <= 30 min per 1M env steps


def cost_table(results: Path) -> str:
    b = load_json(results / R.BENCH_JSON)
    if not b:
        return "_no cost measurement yet: `repro bench`_\n"
    rows = [
        "| controller | per-frame p50 [µs] | p99 [µs] | process peak RSS [MB] | process CPU [% of one core] |",
        "|---|---|---|---|---|",
    ]
    for c, r in b["controllers"].items():
        name = f"{LABEL[ONNX]} exported to ONNX (onnxruntime)" if c == "onnx_" + ONNX else LABEL.get(c, c)
        rows.append(
            f"| {name} | {r['latency_p50_us']:.0f} | {r['latency_p99_us']:.0f} | {r['peak_rss_mb']:.0f} | "
            f"{r['cpu_percent']:.0f} |"
        )
    p = PAPER["cost"]
    rows.append(
        f"| paper (ROS, i9-14900K, RTX 4090) | {p['per_frame_ms'] * 1000:.0f} | - | ~{p['memory_gb'] * 1000:.0f} | "
        f"{p['cpu_percent']} |"
    )
    r = b.get("recording_60s_v_shape")
    if r:
        rows.append(
            f"\nRecording cost, 60 s five-robot V shape ({r['steps']} steps): rollout {r['rollout_s']:.1f} s, "
            f"recording {r['recording_s']:.2f} s ({r['overhead_percent']:.1f} % of the rollout), file "
            f"{r['file_mb']:.1f} MB."
        )
    return "\n".join(rows) + "\n"


def benchmark_table(results: Path) -> str:
    b = load_json(results / R.BENCHMARKS / R.BENCHMARKS_JSON)
    if not b:
        return "_no benchmark run yet: `./reproduce.sh bench`_\n"
    rows = ["| benchmark | mean | median | ops/s |", "|---|---|---|---|"]
    for x in b[R.BENCH_ROWS]:
        st = x["stats"]
        rows.append(f"| {x['name']} | {st['mean'] * 1e3:.3f} ms | {st['median'] * 1e3:.3f} ms | {st['ops']:.0f} |")
    return "\n".join(rows) + "\n"


def onnx_line(results: Path) -> str:
    b = load_json(results / R.BENCH_JSON)
    c = (b or {}).get("controllers", {})
    if "onnx_" + ONNX not in c or ONNX not in c:
        return "_no ONNX measurement yet: `repro bench`_"
    o, t = c["onnx_" + ONNX], c[ONNX]
    line = (
        f"in the rollout loop (`repro bench`: each call right after a physics step) per-frame p50 "
        f"{o['latency_p50_us']:.0f} µs on ONNX Runtime against {t['latency_p50_us']:.0f} µs on torch, "
        f"{o['latency_p50_us'] / t['latency_p50_us']:.2f}x; process peak RSS {o['peak_rss_mb']:.0f} MB against "
        f"{t['peak_rss_mb']:.0f} MB (one thread; torch is never imported on the ONNX path)"
    )
    m = {}
    bj = load_json(results / R.BENCHMARKS / R.BENCHMARKS_JSON)
    for x in (bj or {}).get(R.BENCH_ROWS, []):
        m[x["name"]] = x["stats"]["median"] * 1e6
    on, to = m.get(f"test_controller_step[onnx_{ONNX}]"), m.get(f"test_controller_step[{ONNX}]")
    if on and to:
        line += (
            f"; called back to back (pytest-benchmark `test_controller_step`) {on:.0f} µs against {to:.0f} µs, "
            f"{on / to:.2f}x"
        )
    return line


def _bench_means_ms(results: Path) -> dict[str, float]:
    b = load_json(results / R.BENCHMARKS / R.BENCHMARKS_JSON) or {R.BENCH_ROWS: []}
    return {x["name"]: x["stats"]["mean"] * 1e3 for x in b[R.BENCH_ROWS]}


def run_cost_minutes(results: Path, algo: str, controller: str, steps: int = 50_000) -> float | None:
    """Estimated wall time of a training run alone on one core: steps x (env step + act + gradient step)."""
    m = _bench_means_ms(results)
    keys = ("test_env_step", f"test_controller_step[{controller}]", f"test_gradient_step[{algo}]")
    return steps * sum(m[k] for k in keys) / 60e3 if all(k in m for k in keys) else None


def training_cost_lines(results: Path) -> str:
    """The earlier one-pair, one-update-per-env-step form (rsac_two_lstm's budget), from the benchmarks."""
    rows = []
    for algo, ctrl, label in (
        (registry.PAPER_FORM, ONNX, f"{LABEL[registry.PAPER_FORM]}"),
        (f"{ONNX}_whole_episodes", ONNX, "the same on whole episodes"),
    ):
        t = run_cost_minutes(results, algo, ctrl)
        if t is not None:
            rows.append(f"{label} ≈ {t:.0f} min")
    return (
        (
            "Estimated 50k-step run with one pair and one gradient step per env step, alone on one core "
            "(50k × (env step + controller step + gradient step), from the benchmarks above): "
            + ", ".join(rows)
            + ".\n"
        )
        if rows
        else ""
    )


def throughput_sentence(results: Path) -> str:
    """'1M env steps of RSAC training take N min here', from the end-to-end timing (repro bench --train-steps)."""
    t = load_json(results / R.THROUGHPUT_JSON)
    if not t:
        return "_no end-to-end training timing yet: `repro bench --train-steps 20000`_"
    return (
        "1M env steps of RSAC training (`repro train rsac`, the shipped config) take about "
        f"**{t['min_per_1m_steps']:.0f} min** "
        f"here: `repro train rsac --steps {t['steps']}` ran {t['wall_s']:.0f} s end to end (start-up, warm-up, "
        "learning and its "
        f"evaluation; load average {t['load_average_before']:.2f} before it, {t['cpus']} "
        f"CPUs{_on(t.get('cpu'))}; `repro bench --train-steps {t['steps']}`)."
    )


def _on(cpu: str | None) -> str:
    return f" ({cpu})" if cpu else ""


def _bench_cpu(results: Path) -> str | None:
    b = load_json(results / R.BENCHMARKS / R.BENCHMARKS_JSON) or {}
    return (b.get("machine_info", {}).get("cpu") or {}).get("brand_raw")


def throughput_lines(results: Path) -> str:
    """The end-to-end figure, then its parts from the collector and gradient-step benchmarks."""
    m = _bench_means_ms(results)
    coll8, coll1 = m.get("test_collector_transitions[8]"), m.get("test_collector_transitions[1]")
    grad = m.get("test_gradient_samples[32]")
    parts = throughput_sentence(results)
    if not (coll8 and coll1 and grad):
        return parts + " _no throughput benchmark yet: `./reproduce.sh bench`_"
    per_tr8, per_tr1 = coll8 / 8, coll1  # ms per collected transition
    est = 1e6 * (per_tr8 + 0.2 * grad) / 60e3
    cpu = _bench_cpu(results)
    return (
        parts + f" Its parts (pytest-benchmark, one thread{', ' + cpu if cpu else ''}): collection "
        f"{1e3 / per_tr1:.0f} transitions/s with one pair, "
        f"{1e3 / per_tr8:.0f} transitions/s with 8 pairs in one scene (one batched actor call); one gradient "
        "step of the "
        f"shipped RSAC (32 windows of 16 + 32 steps, feed-forward critic): {grad:.1f} ms "
        f"({32 * 32 / grad * 1e3:.0f} loss "
        f"samples/s); at 0.2 gradient steps per env step these parts alone add up to about {est:.0f} min per "
        "1M env steps "
        f"on one thread (no replay sampling, evaluations or start-up; the end-to-end run uses 2 gradient threads)."
    )


def profile_table(results: Path) -> str:
    p = load_json(results / R.PROFILE_JSON)
    if not p:
        return "_no profile yet: `repro bench --profile`_\n"
    tot = sum(p["groups_ms"].values())
    rows = ["| where (torch.profiler self-CPU time, one thread) | ms per gradient step | share |", "|---|---|---|"]
    rows += [
        f"| {k} | {v:.2f} | {100 * v / tot:.0f} % |" for k, v in sorted(p["groups_ms"].items(), key=lambda kv: -kv[1])
    ]
    rows.append(f"| **total self-CPU** | {tot:.2f} | |")
    text = (
        "\n".join(rows) + f"\n\nProfiled wall time {p['wall_ms_per_update_profiled']:.1f} ms per step, load average "
        f"{p['load_average_before']:.2f} before it (`repro bench --profile`, {p['updates']} steps of "
        f"`{Path(p['config']).name}`{', ' + p['cpu'] if p.get('cpu') else ''}).\n"
    )
    sc = p.get("scaling")
    if not sc:
        return text
    u, whole, halves = sc["update_ms"], sc["passes_whole_batch_one_thread_ms"], sc["passes_two_halves_two_threads_ms"]
    rows = [
        "| what the second core can buy (same machine, quiet) | ms | speed-up |",
        "|---|---|---|",
        f"| gradient step, 1 intra-op thread | {u['1']:.2f} | 1.00x |",
        f"| gradient step, 2 intra-op threads | {u['2']:.2f} | {u['1'] / u['2']:.2f}x |",
        f"| the update's actor + critic passes (fwd + bwd), whole batch on 1 thread | {whole:.2f} | 1.00x |",
        "| the same passes, the batch's two halves at once on 2 threads (a data-parallel update's ceiling) | "
        f"{halves:.2f} | {whole / halves:.2f}x |",
        f"| collection, per transition (8-pair scene, batched actor) | {sc['collect_ms_per_transition']:.3f} | |",
    ]
    blocks = sc.get("update_ms_blocks", {})
    spread = (
        (
            f"Each figure is the fastest of {len(blocks['1'])} interleaved blocks; the one-thread blocks ran "
            f"{min(blocks['1']):.1f}-{max(blocks['1']):.1f} ms, the two-thread ones "
            f"{min(blocks['2']):.1f}-{max(blocks['2']):.1f} ms "
            "(a shared host: the same code, quiet, varies this much from minute to minute)."
        )
        if blocks
        else ""
    )
    return (
        text
        + "\n"
        + "\n".join(rows)
        + f"\n\n{spread} For `repro train rsac --steps {sc['train_steps']}` ({sc['updates']:.0f} gradient "
        f"steps): {sc['cpu_s']:.0f} CPU-seconds of gradient steps (1 thread) and collection, so at least "
        f"**{sc['floor_two_cores_s']:.0f} s on two cores even if both were kept perfectly busy** (`repro bench "
        "--profile`, "
        f"`two_core_scaling`; load average {sc['load_average_before']:.2f} before it). "
        + (
            f"That is above the target's {BAR_S_PER_20K} s for 20k env steps, so no schedule of the same "
            "update meets it here."
            if sc["floor_two_cores_s"] * 20_000 / sc["train_steps"] > BAR_S_PER_20K
            else f"That is below the target's {BAR_S_PER_20K} s for 20k env steps: only a schedule that kept "
            "both cores "
            "busy almost all the time would meet it."
        )
        + "\n"
        + _compiled_sentence(p.get("compiled"), sc)
    )


def _compiled_sentence(cu: dict | None, sc: dict) -> str:
    """``torch.compile`` against eager (``repro.experiments.cost.compiled_update``), and the floor it would give."""
    if not cu:
        return ""
    gain = 1.0 - cu["compiled_ms"] / cu["eager_ms"]
    text = (
        f"\n**torch.compile** (inductor; the actor's forward and the critics' Q heads, the LSTM kernel unchanged): "
        f"{cu['compiled_ms']:.2f} ms per gradient step against {cu['eager_ms']:.2f} ms eager, one thread (fastest of "
        f"{len(cu['blocks_ms']['eager'])} interleaved blocks of {cu['updates']} steps; the first compiled step took "
        f"{cu['compile_s']:.0f} s, compiling or reading inductor's on-disk cache; load average "
        f"{cu['load_average_before']:.2f} before it; torch {cu['torch']}). "
    )
    if gain < 0.05:
        return text + (
            "It does not pay here, so the shipped training runs eager. (Dynamo does not trace `nn.LSTM`, so "
            "the LSTM's forward and backward, the largest rows of the profile above, keep their eager kernels "
            "whatever inductor fuses around them.)\n"
        )
    floor = (sc["updates"] * cu["compiled_ms"] + sc["train_steps"] * sc["collect_ms_per_transition"]) / 2e3
    return text + (
        f"It saves {100 * gain:.0f} %; with it the two-core floor for {sc['train_steps']} env steps would be "
        f"{floor:.0f} s (target {BAR_S_PER_20K} s).\n"
    )
