"""What a 100-robot column costs to simulate and control (issue 40) on the pages: the wall time of a control step
for the string reference and the string residual, split into the controllers and the rest."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from repro import registry
from repro import results as R
from repro.report.common import load_json

STRING_LEARNED = registry.STRING_RESIDUAL


COST_100_DIR = "cost_100"  # results/formations/<this>/<controller>/cost.json (repro eval formation-cost --sizes 100)


def _cost_100(results: Path) -> dict[str, dict]:
    out = {}
    for c in (registry.STRING_REFERENCES[1], STRING_LEARNED):
        j = load_json(Path(results) / R.FORMATIONS / COST_100_DIR / c / "cost.json")
        if j and j.get("rows"):
            out[c] = j["rows"][0]
    return out


def cost_100_line(results: Path) -> str:
    rows = _cost_100(results)
    if not rows:
        return "(100 robots: not measured yet, `repro eval formation-cost --sizes 100`)."
    return (
        "at 100 robots "
        + "; ".join(
            f"`{c}` {r['wall_per_control_step_ms']:.1f} ms a 100 ms step ({r['realtime_factor']:.1f}x real time)"
            for c, r in rows.items()
        )
        + "."
    )


def cost_100_detail(results: Path) -> str:
    rows = _cost_100(results)
    if not rows:
        return "(not measured yet)."
    parts = []
    for c, r in rows.items():
        ctrl_ms = r["controller_per_follower_us"] * r["followers"] / 1e3
        rest = r["wall_per_control_step_ms"] - ctrl_ms
        parts.append(
            f"`{c}`: {r['wall_per_control_step_ms']:.1f} ms a step, {r['realtime_factor']:.1f}x faster than real "
            f"time; its {r['followers']} controllers {ctrl_ms:.1f} ms ({r['controller_per_follower_us']:.0f} µs each, "
            f"median), the physics and the env's bookkeeping the other {rest:.1f} ms"
        )
    bench = load_json(Path(results) / R.BENCHMARKS / "column_100.json")
    if bench:
        med = {b["param"]: b["stats"]["median"] * 1e3 for b in bench.get("benchmarks", []) if b.get("param")}
        if med:
            parts.append(
                "the bare step without the rollout's trace (`test_column_100_control_step`, pytest-benchmark, "
                "results/benchmarks/column_100.json): "
                + ", ".join(f"`{c}` {ms:.1f} ms" for c, ms in med.items())
                + "; the rest of a rollout's step is its bookkeeping (the trace, the telemetry)"
            )
    return "; ".join(parts) + "."


def values(results: Path) -> dict[str, Any]:
    return {"COST_100_LINE": cost_100_line(results), "COST_100_DETAIL": cost_100_detail(results)}
