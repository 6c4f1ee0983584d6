"""Probe behind docs/diagnosis.md's "Forming the V fast" (issue 40, 0.22.0): each run's deployed weights (the ones its
registry entry loads from the folder) scored as `select_on: v_shape_starts` scores candidates -- the mean time to form
Fig. 7's V over 10 perturbed starts (seeds 1000-1009; repro.experiments.validate.v_shape_selection), never the V that
`repro eval v-shape` runs. Run from the repository, with catalogue ids:

    .venv/bin/python docs/probes/forming_validation.py rsac_residual_forming/seed0 \
        ablations/rsac_residual_forming_final/seed0

With ``--test`` first (0.23.0): 30 further perturbed starts (draws 1010-1039) that no run's choice has seen, so a
recipe's chosen weights are not scored on the very starts they were chosen on (the minimum over 24-48 candidates
of a 10-start mean is biased low). A run folder may be given instead of a catalogue id. ``--out FILE`` after the flags
adds each run's row to that JSON file (results/diagnostics/residual_forming/heldout_starts.json, which the forming table
in docs/diagnosis.md reads). Not part of the package, not a test."""

import json
import sys
from pathlib import Path

from repro import registry
from repro.experiments.validate import v_shape_selection
from repro.io import atomic_write_text
from repro.learn.policy import deployed_weights, weights_path

name = registry.FORMING_RESIDUAL
spec = registry.get(name)
args = sys.argv[1:]
test = bool(args) and args[0] == "--test"
if test:
    args = args[1:]
out = None
if args and args[0] == "--out":
    out, args = Path(args[1]), args[2:]
select = v_shape_selection(name, episodes=30, first=10) if test else v_shape_selection(name, episodes=10)
for run_id in args:
    folder = Path(run_id) if Path(run_id).is_dir() else Path("checkpoints") / run_id
    weights = weights_path(folder, deployed_weights(folder, spec.weights))
    (row,) = select([weights])
    times = ", ".join(f"{t:.1f}" for t in row["conditions"].values())
    err = row["mean_distance_m"]
    print(f"{run_id} ({weights.name}): mean time to form {row['score']:.2f} s [{times}], error {err:.3f} m")
    if out is not None:
        fresh = {"starts": "1010-1039" if test else "1000-1009", "runs": {}}
        doc = json.loads(out.read_text()) if out.is_file() else fresh
        res = {"weights": weights.name, "score": row["score"], "mean_distance_m": err, "times": row["conditions"]}
        doc["runs"][run_id] = res
        atomic_write_text(out, json.dumps(doc, indent=1, sort_keys=True) + "\n")
