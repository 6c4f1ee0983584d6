"""pid_observer_adaptive's committed sweep rows before and after a retuning (issue 39): every median row of the
adaptive base in ``results/robustness/robustness.json`` at git revision BEFORE beside the same row now, as the JSON
that RESULTS cites (``results/diagnostics/adaptive_stage5.json`` for 0.21.0's stage 5). Run from the repository:

    .venv/bin/python docs/probes/adaptive_stage_rows.py BEFORE OUT.json "what the two are" [AFTER.json]

AFTER.json: the "after" rows kept elsewhere instead of the committed sweep (0.25.0's stage 7, not adopted:
results/diagnostics/residual_sweep_schedule.json).

Not part of the package, not a test: it only reads two committed sweeps."""

import json
import subprocess
import sys
from pathlib import Path

before_rev, out, what = sys.argv[1], Path(sys.argv[2]), sys.argv[3]
SWEEP = "results/robustness/robustness.json"
CONTROLLER = "pid_observer_adaptive"


def rows(doc: dict) -> dict:
    key = lambda v: tuple(v) if isinstance(v, list) else v  # the delay x loss grid's values are pairs
    return {(r["axis"], key(r["value"])): r for r in doc["median_rows"] if r["controller"] == CONTROLLER}


old = rows(json.loads(subprocess.run(["git", "show", f"{before_rev}:{SWEEP}"], capture_output=True, text=True, check=True).stdout))
new = rows(json.loads(Path(sys.argv[4] if len(sys.argv) > 4 else SWEEP).read_text()))
points = []
for key in sorted(set(old) & set(new), key=str):
    o, n = old[key], new[key]
    p = {
        "axis": key[0],
        "value": list(key[1]) if isinstance(key[1], tuple) else key[1],
        "before_m": o["distance_m"],
        "after_m": n["distance_m"],
        "ratio": n["distance_m"] / o["distance_m"],
        "lost_before": o["lost"],
        "lost_after": n["lost"],
    }
    for k in ("recovery_s", "peak_after_step_m"):
        if k in n:
            p[f"{k}_before"], p[f"{k}_after"] = o.get(k), n.get(k)
    points.append(p)
tmp = out.with_suffix(".tmp")
tmp.write_text(json.dumps({"what": what, "before_commit": before_rev, "points": points}, indent=1) + "\n")
tmp.replace(out)
print(f"{len(points)} points; median ratio {sorted(p['ratio'] for p in points)[len(points) // 2]:.3f}; wrote {out}")
