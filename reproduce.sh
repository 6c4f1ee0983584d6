#!/usr/bin/env bash
# One command per job; sets itself up on a fresh machine.
#   ./reproduce.sh test            run the test suite (what CI runs)
#   ./reproduce.sh fig6|fig7|fig8|fig9|all [--retrain] [extra repro figure options]
#   ./reproduce.sh fig7-forms      the companion of Fig. 7: the V by the newer entries, their forming times, the bound
#   ./reproduce.sh fig8-forms      the companion of Fig. 8/9: the other learned forms and the adaptive observer
#   ./reproduce.sh ablations       evaluate the measured variants (results/ablations/)
#   ./reproduce.sh ladder          the difficulty ladder: train + evaluate on 5 rungs (results/ladder_table.md)
#   ./reproduce.sh checks          learner checks: RSAC forms and SAC-MLP on Pendulum-P (results/checks/)
#   ./reproduce.sh robustness      delay / loss / noise / speed sweeps on Ray (results/robustness/)
#   ./reproduce.sh formations      10/20/50-robot columns (both topologies), the 100-robot column, grid, diamond + cost
#   ./reproduce.sh bench           pytest-benchmark suite (JSON in results/benchmarks/)
#   ./reproduce.sh setup           only create .venv and install
set -euo pipefail
cd "$(dirname "$0")"
export CI="${CI:-1}"            # keeps Rerun analytics off
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
VENV=.venv
PY="$VENV/bin/python"
TARGETS="test fig6 fig7 fig7-forms fig8 fig9 fig8-forms all ablations ladder checks robustness formations bench setup"

setup() {
  if [ ! -x "$PY" ]; then
    echo "[setup] creating $VENV"
    python3 -m venv "$VENV"
  fi
  want=$(sed -n 's/^version = "\(.*\)"/\1/p' pyproject.toml | head -n1)
  # a stamp of what was installed (version + pyproject): a set-up venv skips the import check (~5 s per job)
  stamp="$want $(sha1sum pyproject.toml | cut -c1-40)"
  if [ -f "$VENV/.repro-setup" ] && [ "$(cat "$VENV/.repro-setup")" = "$stamp" ] && [ -x "$VENV/bin/repro" ]; then
    return 0
  fi
  if ! "$PY" -c "import repro, sapien, torch, rerun, gymnasium, pettingzoo, stable_baselines3, onnx, onnxruntime, ray, jinja2, pytest, pytest_benchmark, xdist, yourdfpy, hypothesis, mypy; assert repro.__version__ == '$want'" 2>/dev/null || [ ! -x "$VENV/bin/ruff" ]; then
    echo "[setup] installing (CPU torch first, then the package)"
    "$PY" -m pip install -q --upgrade pip
    # the pinned CPU wheel: an unpinned torch would pull a multi-GB CUDA build
    "$PY" -m pip install -q "torch==2.13.0"
    # every extra (Ray, SB3, ONNX, PettingZoo: repro/extras.py) and the test tools (pytest, ruff, mypy)
    "$PY" -m pip install -q -e ".[all,test]"
  fi
  echo "$stamp" > "$VENV/.repro-setup"
}

vulkan() {
  # the headless Rerun viewer (screenshots, viewer tests) needs a Vulkan driver
  if [ ! -d /usr/share/vulkan/icd.d ] || ! ls /usr/share/vulkan/icd.d/*.json >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
      echo "[setup] installing mesa-vulkan-drivers for the headless viewer"
      (apt-get update -qq && apt-get install -y -qq mesa-vulkan-drivers) >/dev/null 2>&1 || echo "[setup] no Vulkan driver: viewer tests will skip"
    fi
  fi
}

retrain() {
  # the shipped weights, as committed (about 4 h on 2 cores: RSAC ~20 min a seed alone)
  for a in rsac rsac_prev_action sac; do for s in 0 1 2; do
    "$VENV/bin/repro" train "$a" --seed "$s" --force --out "checkpoints/$a/seed$s"
  done; done
  for a in td3 ddpg sb3_sac; do "$VENV/bin/repro" train "$a" --seed 0 --force --out "checkpoints/$a/seed0"; done
  "$VENV/bin/repro" train rsac_two_lstm --seed 0 --force --out checkpoints/rsac_two_lstm/seed0
}

target="${1:-}"
if [ -z "$target" ] || ! echo " $TARGETS " | grep -q " $target "; then
  echo "usage: ./reproduce.sh {$(echo $TARGETS | tr ' ' '|')} [--retrain] [options for repro figure]" >&2
  exit 2
fi
shift
RETRAIN=0
LONG=0
ARGS=()
for a in "$@"; do
  if [ "$a" = "--retrain" ]; then RETRAIN=1; elif [ "$a" = "--long" ]; then LONG=1; else ARGS+=("$a"); fi
done

setup
case "$target" in
  setup) exit 0 ;;
  test)
    vulkan
    # lint, format and types first (seconds): a finding fails the run like a failing test
    echo "[test] ruff check, ruff format --check, mypy"
    "$VENV/bin/ruff" check repro tests benchmarks
    "$VENV/bin/ruff" format --check repro tests benchmarks
    "$VENV/bin/mypy"
    # both cores (pytest-xdist); the Ray tests share one worker (xdist_group "ray"). `-n 0` runs serially.
    # --long adds the learner's benchmark checks (marker `long`: SAC and RSAC on Pendulum, 3 min of CPU); CI runs them
    LONGSEL=(-m "not long"); [ "$LONG" = 1 ] && LONGSEL=()
    exec "$PY" -m pytest -q -n 2 --dist loadgroup "${LONGSEL[@]+"${LONGSEL[@]}"}" tests "${ARGS[@]+"${ARGS[@]}"}" ;;
  ablations)
    # the measured variants of RESULTS.md (registry: repro/experiments/ablations.py), Fig. 8 protocol
    exec "$VENV/bin/repro" eval ablations "${ARGS[@]+"${ARGS[@]}"}" ;;
  ladder)
    exec "$VENV/bin/repro" ladder "${ARGS[@]+"${ARGS[@]}"}" ;;
  checks)
    # the learner checks of RESULTS.md, 50k env steps each (~15 min a run; finished runs are skipped):
    # the shipped RSAC's form and SAC-MLP on Pendulum-P and Pendulum-V, the paper's two-LSTM form on Pendulum-P
    for t in pendulum-p pendulum-v; do for a in rsac sac rsac_two_lstm; do for s in 0 1 2; do
      [ "$a" = rsac_two_lstm ] && [ "$t" = pendulum-v ] && continue
      d="results/checks/$t/$a/seed$s"
      [ -f "$d/summary.json" ] || "$VENV/bin/repro" check "$t" --algo "$a" --seed "$s" --out "$d"
    done; done; done
    exec "$VENV/bin/repro" report ;;
  robustness)
    # every shipped controller + the hand-tuned PID + the observer, 10 episodes per point, local Ray
    "$VENV/bin/repro" sweep robustness --weight-seeds shipped --out results/robustness "${ARGS[@]+"${ARGS[@]}"}"
    exec "$VENV/bin/repro" report ;;
  formations)
    # the string columns (issue 18): every evaluable controller but the oracle, 3 seeded episodes, both topologies
    # the string references first: the figure's paths panel and the recording show the first controller
    strings=$("$PY" -c "from repro import registry; print(','.join(registry.string_controllers()))")
    for f in column_10 column_10_lp column_20 column_20_lp column_50 column_50_lp; do
      "$VENV/bin/repro" eval formation --formation "configs/formations/$f.yaml" --controllers "$strings" --episodes 3 \
        --out "results/formations/$f" --record "results/formations/$f/$f.rrd"
    done
    # the string-trained controllers and their pair-trained base: every weight seed on every column (results/formations/seeds)
    for ct in $("$PY" -c "from repro import registry; print(' '.join(f'{c}:{t}' for c, t in registry.string_seed_runs()))"); do
      c=${ct%%:*}; t=${ct#*:}
      for n in 10 20 50; do
        f="column_$n"; [ "$t" = leader_predecessor ] && f="column_${n}_lp"
        for d in checkpoints/$c/seed*; do
          "$VENV/bin/repro" eval formation --formation "configs/formations/$f.yaml" --controller "$c" --checkpoint "$d" \
            --episodes 3 --out "results/formations/seeds/$f/$c/$(basename "$d")"
        done
      done
    done
    # the 100-robot column (issue 40, predecessor only): the string references, the learned controllers of the topology
    # issue and their pair-trained forms, 3 seeded episodes; then the string residual's every weight seed at 50 and 100
    "$VENV/bin/repro" eval formation --formation configs/formations/column_100.yaml --episodes 3 \
      --controllers "$("$PY" -c "from repro import registry; print(','.join(registry.long_column_controllers()))")" \
      --out results/formations/column_100 --record results/formations/column_100/column_100.rrd
    c=$("$PY" -c "from repro import registry; print(registry.STRING_RESIDUAL)")
    for n in 50 100; do for d in checkpoints/$c/seed*; do
      "$VENV/bin/repro" eval formation --formation "configs/formations/column_$n.yaml" --controller "$c" --checkpoint "$d" \
        --episodes 3 --out "results/formations/seeds/column_$n/$c/$(basename "$d")"
    done; done
    # issue 40's attempts at the string residual (seed 0 of each, the runs catalogue's tag) and the base alone: the
    # tuning column on the tuning seeds (how the recipe was chosen), the 50- and 100-robot columns on seed 0
    attempt() {  # attempt OUT CONTROLLER [--checkpoint DIR]
      local out=$1; shift
      "$VENV/bin/repro" eval formation --formation configs/formations/column_20.yaml --controller "$@" \
        --seed 1000 --episodes 2 --out "$out/column_20"
      for n in 50 100; do
        "$VENV/bin/repro" eval formation --formation "configs/formations/column_$n.yaml" --controller "$@" \
          --episodes 1 --out "$out/column_$n"
      done
    }
    attempt results/diagnostics/residual_string/pid_observer_string "$("$PY" -c "from repro import registry; print(registry.STRING_REFERENCES[1])")"
    for id in "$c/seed0" $("$PY" -c "from repro import runs; print(' '.join(r.id for r in runs.runs(tag='residual-string-attempt')))"); do
      attempt "results/diagnostics/residual_string/${id#ablations/}" "$c" --checkpoint "checkpoints/$id"
    done
    # issue 40's attempts at a residual that forms the V fast (seed 0 of each): Fig. 7's V, seed 0
    c=$("$PY" -c "from repro import registry; print(registry.FORMING_RESIDUAL)")
    for id in $("$PY" -c "from repro import runs; print(' '.join(r.id for r in runs.runs(tag='residual-forming-attempt')))") \
      "$c/seed0" "$c/seed1" "$c/seed2"; do
      "$VENV/bin/repro" eval v-shape --controller "$c" --checkpoint "checkpoints/$id" \
        --out "results/diagnostics/residual_forming/${id#ablations/}"
    done
    for f in grid_3x5 diamond_4; do
      "$VENV/bin/repro" eval formation --formation "configs/formations/$f.yaml" \
        --controllers pid,pid_tuned,pid_observer,rsac,rsac_prev_action,sac --out "results/formations/$f" \
        --record "results/formations/$f/$f.rrd"
    done
    "$VENV/bin/repro" eval formation-cost --controller pid_tuned --sizes 2,5,10,20,35,50,75,100 --out results/formations/cost
    for c in $("$PY" -c "from repro import registry; print(registry.STRING_REFERENCES[1], registry.STRING_RESIDUAL)"); do
      "$VENV/bin/repro" eval formation-cost --controller "$c" --sizes 100 --out "results/formations/cost_100/$c"
    done
    "$VENV/bin/repro" figure strings --out results
    exec "$VENV/bin/repro" report ;;
  bench)
    mkdir -p results/benchmarks
    exec "$PY" -m pytest -q benchmarks --benchmark-only --benchmark-json=results/benchmarks/benchmarks.json "${ARGS[@]+"${ARGS[@]}"}" ;;
esac
[ "$RETRAIN" = 1 ] && retrain
vulkan
figs="$target"
[ "$target" = all ] && figs="fig6 fig7 fig7-forms fig8 fig9 fig8-forms"
for f in $figs; do
  "$VENV/bin/repro" figure "$f" --out results "${ARGS[@]+"${ARGS[@]}"}"
done
echo "outputs: results/ (figures fig*.png, tables fig*_table.md, recordings results/**/*.rrd; open one with: $VENV/bin/rerun FILE.rrd)"
