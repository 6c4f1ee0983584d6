"""Probe behind docs/diagnosis.md's "The residual on the string-damped observer" and "Forming the V fast" (issue 40):
the hand-measured numbers those sections and the two training configs quote. Run from the repository:

    .venv/bin/python docs/probes/string_residual_probe.py [OUT]      # about 5 min on 2 quiet cores

1. On `column_50` (seed 0, one episode): every follower's signed heading and lateral offset against its leader over
   5-20 s (the mean over R2-R29), for the base alone, the first recipe's seeds 0 and 1 and the vx residual; and the
   longitudinal lag (rel_x - 1.5 m) of R2 and R31 over 17-20 s.
2. On the tuning column (`column_20`, tuning seeds 1000-1001): the `repro tune string` score of the shipped recipe's 3
   seeds and of the runner-up's (string_penalty 2), and their medians.
3. At the paper's random-motion point (1.0 m/s, 10 episodes): `rsac_residual_forming` seed 0 against its base.

Everything runs through `repro eval`, into OUT (default a temporary folder); not part of the package, not a test."""

import csv
import json
import statistics
import subprocess
import sys
import tempfile
from collections import defaultdict
from pathlib import Path

import numpy as np

from repro import registry
from repro.experiments.strings import score

OUT = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp(prefix="string-probe-"))
REPRO = [sys.executable, "-m", "repro.cli"]
C = registry.STRING_RESIDUAL


def run(args: list[str]) -> None:
    subprocess.run(REPRO + args, check=True, capture_output=True)


def column(name: str, controller: str, checkpoint: str | None, n: int, seed: int = 0, episodes: int = 1) -> Path:
    out = OUT / name / f"column_{n}"
    ck = ["--checkpoint", checkpoint] if checkpoint else []
    run(
        [
            "eval",
            "formation",
            "--formation",
            f"configs/formations/column_{n}.yaml",
            "--controller",
            controller,
            *ck,
            "--seed",
            str(seed),
            "--episodes",
            str(episodes),
            "--out",
            str(out),
        ]
    )
    return out


def summary(folder: Path) -> dict:
    return json.loads((folder / "summary.json").read_text())


def biases(folder: Path) -> str:
    by = defaultdict(list)
    with open(folder / "steps.csv") as fh:
        rows = list(csv.DictReader(fh))
    for r in rows:
        t = float(r["time_s"])
        by[r["follower"]].append((t, float(r["rel_theta"]), float(r["rel_x"]) - 1.5, float(r["rel_y"])))
    win = lambda f, a, b, k: np.mean([v[k] for v in by[f] if a <= v[0] < b])
    th = np.mean([win(f"R{i}", 5, 20, 1) for i in range(2, 30)])
    ry = np.mean([win(f"R{i}", 5, 20, 3) for i in range(2, 30)])
    return (
        f"heading {np.rad2deg(th):+.2f} deg, lateral {ry:+.3f} m a hop (5-20 s); lag over 17-20 s: "
        f"R2 {win('R2', 17, 20, 2):+.2f} m, R31 {win('R31', 17, 20, 2):+.2f} m"
    )


print("1. column_50, seed 0:")
for name, ctl, ck in (
    ("base", registry.STRING_REFERENCES[1], None),
    ("all_axes_seed0", C, "checkpoints/ablations/rsac_residual_string_all_axes/seed0"),
    ("all_axes_seed1", C, "checkpoints/ablations/rsac_residual_string_all_axes/seed1"),
    ("vx_seed0", C, "checkpoints/ablations/rsac_residual_string_vx/seed0"),
):
    print(f"   {name}: {biases(column(name, ctl, ck, 50))}")

print("2. column_20, tuning seeds 1000-1001, the repro tune string score:")
for name, root in (("shipped", f"checkpoints/{C}"), ("vx_pen2", "checkpoints/ablations/rsac_residual_string_vx_pen2")):
    sc = [score(summary(column(f"{name}_s{k}", C, f"{root}/seed{k}", 20, 1000, 2))) for k in range(3)]
    print(f"   {name}: {' / '.join(f'{x:.3f}' for x in sc)}, median {statistics.median(sc):.3f}")

print("3. random motion, 1.0 m/s, 10 episodes:")
for ctl, ck in (
    (registry.FORMING_RESIDUAL, f"checkpoints/{registry.FORMING_RESIDUAL}/seed0"),
    (registry.ADAPTIVE_CLASSICAL, None),
):
    out = OUT / f"rm_{ctl}"
    run(
        [
            "eval",
            "random-motion",
            "--controller",
            ctl,
            *(["--checkpoint", ck] if ck else []),
            "--max-speed",
            "1.0",
            "--episodes",
            "10",
            "--out",
            str(out),
        ]
    )
    print(f"   {ctl}: {summary(out)['distance_error_mean_m']:.3f} m")
print(f"outputs in {OUT}")
