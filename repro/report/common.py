"""What every results page shares: reading a result file, the registry labels, the robustness sweep's medians and
the points the verdicts name (the paper's point, the harsh points, the plant points)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from repro import registry
from repro import results as R

LABEL = {name: spec.label for name, spec in registry.REGISTRY.items()}


RECURRENT_ALGO = registry.get(registry.DEFAULT_CONTROLLER).algo  # the recurrent learner ("rsac" configs)


ONNX = registry.DEFAULT_CONTROLLER  # the controller `repro bench` also runs exported to ONNX


def load_json(p: Path) -> Any:
    """A result file's JSON, or None when it is missing or unreadable (the page then names the command)."""
    try:
        return json.loads(Path(p).read_text())
    except (OSError, ValueError):
        return None


def _phases(s: dict) -> str:
    if "distance_error_first_2s_m" not in s:
        return "-"
    return (
        f"{s['distance_error_first_2s_m']:.2f} m / {s['angle_error_first_2s_deg']:.0f}° → "
        f"{s['distance_error_last_2s_m']:.2f} m / {s['angle_error_last_2s_deg']:.0f}°"
    )


# ------------------------------------------------------------------ issue 17: fair references, adaptation, smoothness
ADAPTIVE = registry.adaptive_controllers()


HARSH = (
    ("delay_s", 0.3),
    ("delay_s", 0.5),
    ("packet_loss", 0.3),
    ("packet_loss", 0.5),
    ("noise_m", 0.03),
    ("noise_m", 0.05),
)


BEYOND = (("delay_s", 0.7), ("packet_loss", 0.7))


PLANT = (("mass_scale", 0.7), ("mass_scale", 1.3), ("accel_limit_scale", 0.7), ("accel_limit_scale", 1.3))


PAPER_POINT = ("delay_s", 0.1)  # 1.0 m/s, 0.1 s, 5 mm: the paper's condition


def _robustness(results: Path) -> dict | None:
    return load_json(results / R.ROBUSTNESS / R.ROBUSTNESS_JSON)


def _median(rob: dict) -> dict:
    return {(r["controller"], r["axis"], json.dumps(r["value"])): r for r in rob.get("median_rows", [])}


def _row(med: dict, c: str, axis: str, value) -> Any:
    return med.get((c, axis, json.dumps(float(value))))


def _best_classical(med: dict, axis: str, value) -> tuple[str, dict] | None:
    rows = [(c, r) for c in registry.classical_references() if (r := _row(med, c, axis, value))]
    return min(rows, key=lambda cr: cr[1]["distance_m"]) if rows else None


def _versus_best(med: dict, c: str, points) -> tuple[list, list]:
    """(below, not below): the points where ``c``'s median is below the best classical controller's, and the
    rest; each entry (axis, value, c's row, (best name, best row))."""
    below: list[tuple] = []
    above: list[tuple] = []
    for a, v in points:
        r, best = _row(med, c, a, v), _best_classical(med, a, v)
        if r and best:
            (below if r["distance_m"] < best[1]["distance_m"] else above).append((a, v, r, best))
    return below, above


def _cell(r: dict | None) -> str:
    if not r:
        return "-"
    spread = (
        f" [{r['distance_seed_min_m']:.3f}-{r['distance_seed_max_m']:.3f}]"
        if len(r.get("weights_seeds") or []) > 1
        else ""
    )
    return f"{r['distance_m']:.3f}{spread} / {r['lost']:g}"
