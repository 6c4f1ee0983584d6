"""The shipping rule of a retrained rsac_residual (issue 39; docs/diagnosis.md: 0.24.0's in "The start-up outage at
burst_len 3", BEFORE b829154a; 0.25.0's in "The sigma's memory", BEFORE 760d213e),
applied to the committed sweep: the new seeds' rows (``results/robustness/robustness.json`` now) and
the earlier seeds' rows (that file at git revision BEFORE, whose residual rows are pinned to their own base), each
against the same classical rows, today's. Counted for each: issue 39's per-point shortfalls on the 12 network points
(``repro.report.network.bar``) and issue 26's residual-2 shortfalls on the stationary axes (the check's own logic).
The new seeds ship if neither count is higher than the earlier seeds'. Writes OUT.json. Run from the repository:

    .venv/bin/python docs/probes/startup_choice.py BEFORE OUT.json [NOW.json]

NOW.json: the new seeds' sweep rows kept elsewhere instead of the committed sweep (0.25.0's, whose base was not
adopted: results/diagnostics/residual_sweep_schedule.json).

Not part of the package, not a test: it only reads two committed sweeps."""

import json
import subprocess
import sys
import tempfile
from pathlib import Path

from repro.report.network import bar

before_rev, out = sys.argv[1], Path(sys.argv[2])
SWEEP = "results/robustness/robustness.json"
RES = "rsac_residual"
CLASSICAL = ("pid", "pid_tuned", "pid_observer", "pid_observer_adaptive")
IN_RANGE = {
    "delay_s": 0.5,
    "packet_loss": 0.5,
    "noise_m": 0.05,
    "max_speed": 1.5,
    "mass_scale": 1.3,
    "accel_limit_scale": 1.3,
}


def residual2_shortfalls(doc: dict) -> list[str]:
    """regression/residual-2-sweep's per-point conditions (the paper point's command rate included)."""
    pts: dict = {}
    for x in doc["median_rows"]:
        if x["axis"] in IN_RANGE and x["value"] <= IN_RANGE[x["axis"]] + 1e-9:
            pts.setdefault((x["axis"], x["value"]), {})[x["controller"]] = x
    harsh = lambda a, v: (
        (a == "delay_s" and v >= 0.3) or (a == "packet_loss" and v >= 0.3) or (a == "noise_m" and v >= 0.03)
    )
    short = []
    for k, p in sorted(pts.items()):
        if RES not in p:
            continue
        d = p[RES]["distance_m"]
        if p[RES]["lost"] > 0:
            short.append(f"lost at {k[0]} {k[1]:g}")
        best = min((p[c]["distance_m"], c) for c in CLASSICAL if c in p)
        if harsh(*k) and d >= best[0]:
            short.append(f"{k[0]} {k[1]:g}: {d:.4f} >= {best[1]} {best[0]:.4f}")
        elif not harsh(*k) and d > 1.05 * best[0]:
            short.append(f"{k[0]} {k[1]:g}: {d:.4f} > 1.05 x {best[1]} {best[0]:.4f}")
    paper = pts.get(("delay_s", 0.1), {})
    a, b = paper[RES].get("command_rate_mean"), paper["pid_observer"].get("command_rate_mean")
    if a is None or b is None or a > b:
        short.append(f"paper-point command rate {a} > pid_observer's {b}")
    return short


def network_shortfalls(doc: dict) -> list[str]:
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "robustness" / "robustness.json"
        p.parent.mkdir()
        p.write_text(json.dumps(doc))
        return bar(Path(d))["short"]


now = json.loads(Path(sys.argv[3] if len(sys.argv) > 3 else SWEEP).read_text())
then = json.loads(
    subprocess.run(["git", "show", f"{before_rev}:{SWEEP}"], capture_output=True, text=True, check=True).stdout
)
earlier = {
    **now,
    "median_rows": [r for r in now["median_rows"] if r["controller"] != RES]
    + [r for r in then["median_rows"] if r["controller"] == RES],
}
result = {"before_commit": before_rev, "candidates": {}}
for name, doc in (("retrained (now)", now), (f"earlier ({before_rev[:7]})", earlier)):
    net, r2 = network_shortfalls(doc), residual2_shortfalls(doc)
    result["candidates"][name] = {"network_shortfalls": net, "residual2_shortfalls": r2}
    print(f"{name}: {len(net)} network shortfalls, {len(r2)} residual-2 shortfalls")
    for s in net + r2:
        print("   ", s)
new, old = result["candidates"].values()
result["ships"] = (
    "retrained"
    if (
        len(new["network_shortfalls"]) <= len(old["network_shortfalls"])
        and len(new["residual2_shortfalls"]) <= len(old["residual2_shortfalls"])
    )
    else "earlier"
)
print("ships:", result["ships"])
out.write_text(json.dumps(result, indent=1) + "\n")
