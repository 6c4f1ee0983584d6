"""Probe behind docs/diagnosis.md's "What the residual does with no delay" (issue 39, 0.26.0). Issue 26's bar
(regression/residual-2) is short at delay 0: there rsac_residual must gain about 5 % over its base, and on the 40
fresh motions (seeds 2000-2039) the shipped weights gain nothing (0.999, 1.075, 1.050 of the base). Three
interventions, each on the 40 fresh motions at 1.0 m/s, paired per episode with the base alone on the same motion:

    .venv/bin/python docs/probes/residual_delay0_probe.py pin delay_s 0      # the actor's delay input (column 12) set
    .venv/bin/python docs/probes/residual_delay0_probe.py pin delay_s 0.1    # to the run's true delay, not the bank's
                                                                             # estimate (an oracle input; ~4 min each)
    .venv/bin/python docs/probes/residual_delay0_probe.py scale delay_s 0    # the residual's reach x 0.5, 1, 1.5, 2
    .venv/bin/python docs/probes/residual_delay0_probe.py scale jitter_s 0.1 # (~7 min each)
    .venv/bin/python docs/probes/residual_delay0_probe.py trained RUN [RUN ...]  # runs of
                                       # configs/ablations/rsac_residual_delay0.yaml (trained with no delay at all):
                                       # policy_best.pt and policy_final.pt at delay 0 and at the paper's point
    .venv/bin/python docs/probes/residual_delay0_probe.py dwell-grid        # tuning stage 8 (the delay dwell) on a
                                       # copy of the config (~3 min): results/diagnostics/adaptive_stage8_grid.json
    .venv/bin/python docs/probes/residual_delay0_probe.py dwell-conditions  # dwell 0 against 2, condition by condition
                                       # on tuning seeds 1000-1004, 1 m/s, with the delay switches per episode (~2 min)
    .venv/bin/python docs/probes/residual_delay0_probe.py evidence-variants # two more ways past the manoeuvre's
                                       # wrong delay, on stage 4's conditions and tuning seeds (~2 min): a slew limit on
                                       # the acted-on delay, and the evidence aligned in capture time
                                       # (results/diagnostics/adaptive_evidence_variants.json)
    .venv/bin/python docs/probes/residual_delay0_probe.py trace             # the committed sweep's delay_s 0 point,
                                       # episode 7 (seed 7), base and pid_observer per period: the error and the bank's
                                       # acted-on delay (seconds): results/diagnostics/residual_delay0_trace.json

Each writes results/diagnostics/residual_delay0_<what>.json (``trained``: residual_delay0_trained.json). Not part of
the package, not a test."""

import json
import sys
from collections import deque
from pathlib import Path

import numpy as np
import torch

from repro.config import EnvConfig
from repro.control.factory import make_controller
from repro.experiments.random_motion import random_motion_env
from repro.learn.residual import DELAY_SCALE_S
from repro.rollout import rollout
from repro.sim.condition import point_setting

torch.set_num_threads(1)
nominal = EnvConfig()
SEEDS = range(2000, 2040)
DELAY_COLUMN = 12  # Eq. (9) 3, previous total 3, base command 3, feedforward 3, then the delay estimate
OUT = Path("results/diagnostics")


def env_at(axis: str, value: float):
    cfg, speed = point_setting(nominal, {"axis": axis, "value": value})
    return random_motion_env(cfg, speed)


def errors(env, ctrl) -> np.ndarray:
    return np.array([rollout(env, ctrl, s).distance_error["follower"].mean() for s in SEEDS])


def paired(r: np.ndarray, base: np.ndarray) -> dict:
    d = r - base
    return {
        "distance_m": float(r.mean()),
        "ratio_to_base": float(r.mean() / base.mean()),
        "paired_diff_m": float(d.mean()),
        "paired_95_half_width_m": float(1.96 * d.std(ddof=1) / np.sqrt(len(d))),
    }


def residual(checkpoint: Path):
    return make_controller("rsac_residual", nominal, checkpoint=checkpoint)


def composer(ctrl):
    return ctrl.inner.composer  # make_controller wraps it in a SafeController


def pin(axis: str, value: float) -> dict:
    env = env_at(axis, value)
    true = float(point_setting(nominal, {"axis": axis, "value": value})[0].sensing.delay_s)
    base = errors(env, make_controller("pid_observer_adaptive", nominal))
    rows: dict = {"base_m": float(base.mean())}
    for k in (0, 1, 2):
        ck = Path(f"checkpoints/rsac_residual/seed{k}")
        shipped = errors(env, residual(ck))
        ctrl = residual(ck)
        comp = composer(ctrl)
        features = comp.features

        def pinned(obs, features=features):
            x = features(obs)
            x[DELAY_COLUMN] = true / DELAY_SCALE_S
            return x

        comp.features = pinned
        rows[f"seed{k}"] = {"shipped": paired(shipped, base), "pinned": paired(errors(env, ctrl), base)}
        print(k, rows[f"seed{k}"], flush=True)
    return {"what": f"{axis} {value:g}: the actor's delay input pinned to the true {true:g} s", "rows": rows}


def scale(axis: str, value: float) -> dict:
    env = env_at(axis, value)
    base = errors(env, make_controller("pid_observer_adaptive", nominal))
    rows: dict = {"base_m": float(base.mean())}
    for k in (0, 1, 2):
        for c in (0.5, 1.0, 1.5, 2.0):
            ctrl = residual(Path(f"checkpoints/rsac_residual/seed{k}"))
            comp = composer(ctrl)
            comp.scale = comp.scale * c  # total = base + c * 0.25 * actor
            rows[f"seed{k} x{c:g}"] = paired(errors(env, ctrl), base)
            print(k, c, round(rows[f"seed{k} x{c:g}"]["ratio_to_base"], 4), flush=True)
    return {"what": f"{axis} {value:g}: the residual's reach scaled by c", "rows": rows}


def trained(runs: list[str]) -> dict:
    rows: dict = {}
    for axis, value in (("delay_s", 0.0), ("delay_s", 0.1)):
        env = env_at(axis, value)
        base = errors(env, make_controller("pid_observer_adaptive", nominal))
        here: dict = {"base_m": float(base.mean())}
        for run in runs:
            for which in ("policy_best.pt", "policy_final.pt"):
                # the registry entry loads policy_best.pt; policy_final.pt is loaded through a copy of the folder
                ck = Path(run)
                if which == "policy_final.pt":
                    ck = _final_copy(ck)
                name = f"{Path(run).parent.name}/{Path(run).name} {which}"
                here[name] = paired(errors(env, residual(ck)), base)
                print(axis, value, name, round(here[name]["ratio_to_base"], 4), flush=True)
        rows[f"{axis} {value:g}"] = here
    return {"what": "configs/ablations/rsac_residual_delay0.yaml's runs (trained with no delay)", "rows": rows}


def dwell_grid() -> dict:
    """Stage 8 (``repro tune observer-adaptive --dwell-only``) run on a copy of the shipped config."""
    from repro.experiments.tune_observer import run_dwell_stage, stage_on_copy

    grid = stage_on_copy(nominal, "configs/pid/observer_adaptive.yaml", run_dwell_stage, 8)
    grid["note"] = "repro tune observer-adaptive --dwell-only on a copy of the shipped config; not adopted"
    return grid


def dwell_conditions() -> dict:
    """The base with delay_dwell_periods 0 and 2 on the tuning seeds, per condition: distance [m] and how often the
    acted-on delay changes in an episode."""
    from repro.config import load_adaptive_observer_config
    from repro.control.base import SafeController
    from repro.control.factory import make_adaptive_observer
    from repro.envs import task as T
    from repro.sim.condition import with_condition, with_link

    cfg = load_adaptive_observer_config("configs/pid/observer_adaptive.yaml")
    conds = {
        "delay 0": with_condition(nominal, delay_s=0.0),
        "delay 0.1": nominal,
        "delay 0.3": with_condition(nominal, delay_s=0.3),
        "delay 0.5": with_condition(nominal, delay_s=0.5),
        "step up 0.1 -> 0.35 s": with_link(nominal, delay_step=(10.0, 0.35)),
        "jitter 0.07 s": with_link(nominal, jitter_s=0.07),
    }
    rows: dict = {}
    for name, c in conds.items():
        env = random_motion_env(c, 1.0)
        for n in (0, 2):
            bank = cfg.model_copy(update={"bank": cfg.bank.model_copy(update={"delay_dwell_periods": n})})
            e, switches = [], []
            for s in range(1000, 1005):
                ctrl = SafeController(
                    make_adaptive_observer(nominal, bank), T.normalize_action([0, 0, 0], nominal.robot)
                )
                tr = rollout(env, ctrl, s)
                e.append(tr.distance_error["follower"].mean())
                switches.append(int((np.diff(np.asarray(tr.telemetry["follower"]["delay_estimate_s"])) != 0).sum()))
            rows[f"{name} dwell {n}"] = {"distance_m": float(np.mean(e)), "delay_switches": float(np.mean(switches))}
            print(name, n, rows[f"{name} dwell {n}"], flush=True)
    return {"what": "the base, delay_dwell_periods 0 and 2, tuning seeds 1000-1004 at 1.0 m/s", "rows": rows}


class CaptureAlignedBank:
    """The bank's filters as they are, but the prediction misses it reports are aligned in capture time: hypothesis d's
    miss from ``dmax - d`` periods ago, so that every hypothesis is scored on the same capture instant (under d the
    packet at tick k was taken at k - d). A period with a lost packet in that window reports no evidence (zeros)."""

    def __init__(self, inner, hyp_delay: np.ndarray):
        lag = int(hyp_delay.max()) - hyp_delay  # (set through __dict__: __getattr__ forwards what is not here)
        self.__dict__.update(inner=inner, lag=lag, hist=deque(maxlen=int(lag.max()) + 1))

    def __getattr__(self, name):
        return getattr(self.inner, name)

    def reset(self) -> None:
        self.inner.reset()
        self.hist.clear()

    def step(self, z):
        was = self.inner.initialised
        out = self.inner.step(z)
        self.hist.append(self.inner.prediction_sq.reshape(-1).copy() if z is not None and was else None)
        return out

    @property
    def prediction_sq(self) -> np.ndarray:
        shape = self.inner.prediction_sq.shape
        if len(self.hist) < self.hist.maxlen:
            return np.zeros(shape)
        rows = [self.hist[-1 - int(k)] for k in self.lag]
        if any(r is None for r in rows):
            return np.zeros(shape)
        return np.array([r[h] for h, r in enumerate(rows)]).reshape(shape)


def _variant(name: str):
    """The shipped base with one change (name: "shipped", "slew N", "slewup N" or "aligned F", F the forgetting)."""
    from repro.config import load_adaptive_observer_config
    from repro.control.adaptive_observer import AdaptiveObserverPIDController
    from repro.control.factory import make_adaptive_observer

    cfg = load_adaptive_observer_config("configs/pid/observer_adaptive.yaml")
    kind, _, arg = name.partition(" ")
    if kind == "aligned":
        cfg = cfg.model_copy(update={"bank": cfg.bank.model_copy(update={"forgetting": float(arg)})})
    ctrl = make_adaptive_observer(nominal, cfg)
    if kind == "aligned":
        ctrl.bank = CaptureAlignedBank(ctrl.bank, ctrl.hyp_delay)
    elif kind in ("slew", "slewup"):
        step, up_only = int(arg), kind == "slewup"

        class Slew(AdaptiveObserverPIDController):
            def _pick(self) -> int:  # the acted-on delay moves at most `step` periods toward the bank's choice
                choice, S = super()._pick(), len(self.sigmas)  # (slewup: a shorter delay is taken at once)
                di, dc = self.best // S, choice // S
                if abs(dc - di) <= step or (up_only and dc < di):
                    return choice
                return (di + step * int(np.sign(dc - di))) * S + choice % S

        ctrl.__class__ = Slew
    ctrl.reset()
    return ctrl


EVIDENCE_VARIANTS = ("shipped", "slew 1", "slew 2", "slewup 1", "slewup 2", "aligned 0.8", "aligned 0.95")


def _variant_job(args) -> tuple[str, int, tuple[float, float, float]]:
    from repro.experiments.tune_observer import SPEEDS, TUNING_SEEDS, _score, network_conditions

    name, ci = args
    cond = network_conditions(nominal)[ci]
    return name, ci, _score(nominal, lambda: _variant(name), [cond], TUNING_SEEDS, SPEEDS)


def evidence_variants() -> dict:
    """Each variant on stage 4's conditions (the tuning's score: mean distance + 0.01 m/deg x heading, tuning seeds
    1000-1004 x 0.8 and 1.5 m/s), per condition and over all."""
    import multiprocessing as mp

    from repro.experiments.tune_observer import network_condition_names

    names = network_condition_names(nominal)
    jobs = [(v, ci) for v in EVIDENCE_VARIANTS for ci in range(len(names))]
    with mp.get_context("spawn").Pool(2) as pool:
        out = pool.map(_variant_job, jobs)
    rows: dict = {}
    for v in EVIDENCE_VARIANTS:
        mine = sorted((ci, sc) for name, ci, sc in out if name == v)
        rows[v] = {
            "score": round(float(np.mean([sc[0] for _, sc in mine])), 5),
            "distance_m": {names[ci]: round(sc[1], 5) for ci, sc in mine},
        }
        print(v, rows[v]["score"], flush=True)
    what = (
        "pid_observer_adaptive as shipped and with one change each: 'slew N', the acted-on delay moves at most N "
        "periods per scored period toward the bank's choice ('slewup N': toward a longer delay only); 'aligned F', "
        "each hypothesis scored on the same capture instant (hypothesis d's prediction miss from dmax - d periods "
        "ago), forgetting F; on stage 4's conditions, tuning seeds 1000-1004 x 0.8 and 1.5 m/s"
    )
    return {"what": what, "rows": rows}


def trace(seed: int = 7) -> dict:
    """One episode of the committed sweep's delay_s 0 point (the sweep's seeds are 0-9), per control period: the
    distance error of the base and of pid_observer, and the delay the base acts on."""
    env = env_at("delay_s", 0.0)
    out: dict = {"what": f"delay_s 0, 1.0 m/s, sweep episode seed {seed}: per control period", "seed": seed}
    for name in ("pid_observer_adaptive", "pid_observer"):
        tr = rollout(env, make_controller(name, nominal), seed)
        out[name] = {"distance_m": [round(float(x), 5) for x in tr.distance_error["follower"]]}
        if name == "pid_observer_adaptive":
            out[name]["delay_estimate_s"] = [round(float(x), 3) for x in tr.telemetry["follower"]["delay_estimate_s"]]
    out["control_dt_s"] = nominal.world.control_dt
    return out


def _final_copy(run: Path) -> Path:
    import shutil
    import tempfile

    tmp = Path(tempfile.mkdtemp()) / run.name
    shutil.copytree(run, tmp)
    shutil.copy(tmp / "policy_final.pt", tmp / "policy_best.pt")
    return tmp


if __name__ == "__main__":
    what = sys.argv[1]
    if what == "trace":
        doc = trace()
        doc["command"] = "docs/probes/residual_delay0_probe.py trace"
        (OUT / "residual_delay0_trace.json").write_text(json.dumps(doc) + "\n")
        sys.exit(0)
    if what in ("dwell-grid", "dwell-conditions"):
        doc = dwell_grid() if what == "dwell-grid" else dwell_conditions()
        doc["command"] = "docs/probes/residual_delay0_probe.py " + what
        name = "adaptive_stage8_grid.json" if what == "dwell-grid" else "adaptive_stage8_conditions.json"
        (OUT / name).write_text(json.dumps(doc, indent=1) + "\n")
        sys.exit(0)
    if what == "evidence-variants":
        doc = evidence_variants()
        doc["command"] = "docs/probes/residual_delay0_probe.py evidence-variants"
        (OUT / "adaptive_evidence_variants.json").write_text(json.dumps(doc, indent=1) + "\n")
        sys.exit(0)
    if what == "trained":
        doc = trained(sys.argv[2:])
        name = "residual_delay0_trained.json"
    else:
        axis, value = sys.argv[2], float(sys.argv[3])
        doc = (pin if what == "pin" else scale)(axis, value)
        name = f"residual_delay0_{what}_{axis}_{value:g}.json"
    doc["command"] = "docs/probes/residual_delay0_probe.py " + " ".join(sys.argv[1:])
    (OUT / name).write_text(json.dumps(doc, indent=1) + "\n")
