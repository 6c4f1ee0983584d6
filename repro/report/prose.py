"""Numbers that RESULTS.md's diagnostic prose quotes, each read from the file a command wrote.

:mod:`repro.report.tables` builds the tables and verdicts; this module holds the smaller figures
the running text cites (the critic probe, the ladder's rungs, the learner checks, training logs),
so that no paragraph carries a hand-typed result. A missing file leaves the command that makes it.
"""

from __future__ import annotations

import json
from pathlib import Path

from repro import registry
from repro import results as R
from repro.report.common import load_json

PROBED = (
    "rsac_priv_mlp_critic",
    "rsac_asym",
)  # the critic probes: the 50k-step run, the shipped seed 0 (named rsac_asym then)
AGAIN = {
    "probe": "(run python -m repro.experiments.critic_probe)",
    "rungs": "(run ./reproduce.sh ladder)",
    "pomdp": "(run ./reproduce.sh checks)",
    "variants": "(run ./reproduce.sh ablations)",
    "bench": "(run ./reproduce.sh bench)",
}


def _span(xs, fmt: str = ".2f") -> str:
    lo, hi = min(xs), max(xs)
    return f"{lo:{fmt}}" if f"{lo:{fmt}}" == f"{hi:{fmt}}" else f"{lo:{fmt}}-{hi:{fmt}}"


def _q_flatness_pct(steps: dict) -> float:
    """The largest change of the critic's value over a scan, in % of its value at the actor's action."""
    return max(
        100.0 * (a["q_max"] - a["q_min"]) / abs(a["q_at_actor"]) for s in steps.values() for a in s["action"].values()
    )


def critic_probe(results: Path, vx_high_mps: float = 2.0) -> dict[str, str]:
    """The two probes of RESULTS "What made the difference" (`repro.experiments.critic_probe`)."""
    early, shipped = (R.load("critic_probe", Path(results), name=n, seed=0) for n in PROBED)
    out = {
        k: AGAIN["probe"]
        for k in (
            "vx_gap",
            "vx_gap_mps",
            "wz_gap",
            "std",
            "flat",
            "err_along",
            "err_across",
            "err_deg",
            "std_shipped",
            "flat_shipped",
        )
    }
    if early:
        st = early["steps"].values()
        vx = [s["action"]["vx"]["critic_argmax"] - s["action"]["vx"]["actor"] for s in st]
        out.update(
            vx_gap=_span(vx),
            vx_gap_mps=_span([vx_high_mps * v for v in vx]),
            wz_gap=_span([abs(s["action"]["wz"]["critic_argmax"] - s["action"]["wz"]["actor"]) for s in st]),
            std=_span([x for s in st for x in s["pre_squash_std"]]),
            flat=f"{_q_flatness_pct(early['steps']):.1f}",
        )
    if shipped:
        st = shipped["steps"].values()
        err = [s["error_xy_m_theta_deg"] for s in st]
        out.update(
            err_along=_span([abs(e[0]) for e in err], ".3f"),
            err_across=_span([abs(e[1]) for e in err]),
            err_deg=_span([abs(e[2]) for e in err], ".1f"),
            std_shipped=_span([x for s in st for x in s["pre_squash_std"]]),
            flat_shipped=f"{_q_flatness_pct(shipped['steps']):.1f}",
        )
    return out


def _log_rows(path: Path) -> list[dict]:
    """A training log's rows (``log.jsonl``); none when it is missing or unreadable."""
    try:
        return [json.loads(x) for x in Path(path).read_text().splitlines()]
    except (OSError, ValueError):
        return []


def _last_log_row(path: Path) -> dict | None:
    rows = _log_rows(path)
    return rows[-1] if rows else None


def ladder(results: Path, checkpoints: Path, speed_mps: float = 1.0) -> dict:
    """Rung (a), (c), (e) errors per learner and the reference, the memoryless gain that rung (a)'s
    SAC-MLP error implies (a lagging follower's error is speed / gain), and the final temperatures."""
    from repro.experiments.ladder import LEARNERS, REFERENCE

    out: dict = {}
    for rung in ("a", "c", "e"):
        out[rung] = {}
        for c in (*LEARNERS, REFERENCE):
            s = load_json(Path(results) / R.LADDER / rung / c / R.SUMMARY)
            out[rung][c] = f"{s['distance_error_mean_m']:.2f}" if s else AGAIN["rungs"]
    s = load_json(Path(results) / R.LADDER / "a" / registry.MEMORYLESS / R.SUMMARY)
    out["sac_gain"] = f"{speed_mps / s['distance_error_mean_m']:.1f}" if s else AGAIN["rungs"]
    a = _last_log_row(Path(checkpoints) / R.LADDER / "a" / registry.PAPER_FORM / "seed0" / R.LOG)
    out["alpha_a"] = f"{a['alpha']:.1f}" if a else AGAIN["rungs"]
    out["entropy_a"] = f"{a['entropy']:.1f}" if a else AGAIN["rungs"]
    e9 = _last_log_row(Path(checkpoints) / R.ABLATIONS / "rsac_ent9" / "seed0" / R.LOG)
    out["alpha_ent9"] = f"{e9['alpha']:.2f}" if e9 else AGAIN["variants"]
    return out


def learner_checks(results: Path) -> dict[str, str]:
    """SAC-MLP's final returns on Pendulum-P and -V (the memoryless control of the learner checks)."""
    out = {}
    for task in ("pendulum-p", "pendulum-v"):
        s = load_json(Path(results) / R.CHECKS / task / registry.MEMORYLESS / "seed0" / R.SUMMARY)
        out[task.split("-")[1]] = f"{s['final_eval_return']:,.0f}" if s else AGAIN["pomdp"]
    return out


class _OrRerun(dict):
    """A mapping whose missing keys read as the command that makes them."""

    def __init__(self, again: str):
        super().__init__()
        self.again = again

    def __missing__(self, key):
        return self.again


def _passes_from(summary: dict, bar: float = -300.0) -> str:
    """The first evaluation from which every later one holds the bar (``-`` if none does)."""
    ev = summary["eval_returns"]
    k = next((i for i in range(len(ev)) if all(e["return"] >= bar for e in ev[i:])), None)
    return f"{ev[k]['env_steps'] // 1000}k" if k is not None else "-"


def check_curves(results: Path) -> dict[str, str]:
    """``<task>/<learner>/<seed>`` -> the env steps from which that learner check holds the bar,
    and ``<...>@40k`` -> its return at the 40k-step evaluation."""
    out = _OrRerun(AGAIN["pomdp"])
    for f in sorted((Path(results) / R.CHECKS).glob(f"*/*/seed*/{R.SUMMARY}")):
        s = load_json(f)
        if s and s.get("eval_returns"):
            key = "/".join(f.parts[-4:-1])
            out[key] = _passes_from(s)
            at = [e["return"] for e in s["eval_returns"] if e["env_steps"] == 40_000]
            out[key + "@40k"] = f"{at[0]:.0f}" if at else "-"
    return out


def best_checkpoint_steps(checkpoints: Path, runs=("rsac_asym_fast", "rsac_asym_1m")) -> dict[str, str]:
    """Env steps of each run's best checkpoint (its log row of the best evaluation's episode), and where it stopped."""
    out = {}
    for run in runs:
        d = Path(checkpoints) / R.ABLATIONS / run / "seed0"
        meta = load_json(d / R.POLICY) or {}
        ep = (meta.get("best") or {}).get("episode")
        at = [r["env_steps"] for r in _log_rows(d / R.LOG) if r.get("episode") == ep]
        out[run] = f"{round(at[0], -4) // 1000:.0f}k" if at else AGAIN["variants"]
        out[run + "_stopped"] = (
            f"{round(meta['env_steps'], -4) // 1000:.0f}k" if meta.get("env_steps") else AGAIN["variants"]
        )
    return out


def training_wall(results: Path, checkpoints: Path) -> dict[str, str]:
    """The shipped run's budget at the benchmarked throughput, and its own recorded wall time."""
    tp = load_json(Path(results) / R.THROUGHPUT_JSON)
    meta = load_json(Path(checkpoints) / registry.DEFAULT_CONTROLLER / "seed0" / R.POLICY)
    steps = (meta or {}).get("env_steps")
    grad = next(
        (
            x["stats"]["median"]
            for x in (load_json(Path(results) / R.BENCHMARKS / R.BENCHMARKS_JSON) or {}).get(R.BENCH_ROWS, [])
            if x["name"] == f"test_gradient_step[{registry.DEFAULT_CONTROLLER}]"
        ),
        None,
    )
    upd = (meta or {}).get("train_config", {}).get("updates_per_step")
    share = grad * upd * tp["steps"] / tp["wall_s"] if grad and upd and tp else None
    return {
        "update_share": f"{100 * share:.0f} %" if share else AGAIN["bench"],
        "shipped_min_at_bench": f"{tp['min_per_1m_steps'] * steps / 1e6:.0f}" if tp and steps else AGAIN["bench"],
        "shipped_fraction": f"{steps / 1e6:.1f}" if steps else AGAIN["bench"],
        "shipped_wall_min": f"{meta['wall_time_s'] / 60:.0f}" if meta and meta.get("wall_time_s") else AGAIN["bench"],
    }


def stopped_run(checkpoints: Path, run: str = "rsac_critic_prev_noterm") -> dict[str, str]:
    """The last training evaluation of a run stopped before its end (its env steps and distance error)."""
    ev = [r for r in _log_rows(Path(checkpoints) / R.ABLATIONS / run / "seed0" / R.LOG) if "eval_distance_error_m" in r]
    return (
        {
            "steps": f"{ev[-1]['env_steps'] // 1000}k",
            "distance": f"{ev[-1]['eval_distance_error_m']:.0f}",
            "evals": str(len(ev)),
        }
        if ev
        else {k: AGAIN["variants"] for k in ("steps", "distance", "evals")}
    )


def values(results: Path, checkpoints: Path) -> dict:
    """Everything the prose names, as one ``prose`` mapping in the template's context."""
    return {
        "probe": critic_probe(results),
        "rungs": ladder(results, checkpoints),
        "pomdp": learner_checks(results),
        "wall": training_wall(results, checkpoints),
        "noterm": stopped_run(checkpoints),
        "curves": check_curves(results),
        "best": best_checkpoint_steps(checkpoints),
    }
