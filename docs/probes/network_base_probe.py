"""Probe behind RESULTS' "Networks as they are" (issue 39, 0.19.0): which change to 0.18.0's adaptive base holds a delay
step and the bursts, 5 episodes each (seeds 0-4), the base built from the nominal figures. Run from the repository:

    .venv/bin/python docs/probes/network_base_probe.py base | forget0.95 | forget0.9 | reset30 | reset100 |
        markov0.01 | markov0.001 [FORGETTING] | outage<low>_<high>_<w>

It reads 0.18.0's config from git (commit 37a8dc3); not part of the package, not a test."""
import sys, json
import numpy as np
from repro.config import EnvConfig, load_adaptive_observer_config
from repro.control.factory import make_adaptive_observer, trained_obs_bound
from repro.control.base import SafeController
from repro.envs import task as T
from repro.experiments.random_motion import condition_configs, random_motion_env
from repro.rollout import rollout
from repro import registry

variant = sys.argv[1]
pts = {"step_up_0.4": {"delay_step": (10.0, 0.4)}, "burst_10": {"burst_len": 10.0}, "paper": {}}
nominal = EnvConfig()
import subprocess, tempfile
old_yaml = subprocess.run(["git", "show", "37a8dc30:configs/pid/observer_adaptive.yaml"], capture_output=True, text=True, check=True).stdout
with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as fh:
    fh.write(old_yaml)
cfg = load_adaptive_observer_config(fh.name)
if "outage" in variant:  # outage<low>_<high>_<w>
    lo, hi, w = variant.split("outage")[1].split("_")
    cfg = cfg.model_copy(update={"bank": cfg.bank.model_copy(update={"blend": cfg.bank.blend.model_copy(update={"outage_low": int(lo), "outage_high": int(hi), "weight_at_outage_high": float(w)})})})
if "f0." in variant:
    f = float("0." + variant.split("f0.")[1].split("_")[0])
    cfg = cfg.model_copy(update={"bank": cfg.bank.model_copy(update={"forgetting": f})})
if variant.startswith("forget"):
    f = float(variant[6:])
    cfg = cfg.model_copy(update={"bank": cfg.bank.model_copy(update={"forgetting": f})})
out = {}
for name, link in pts.items():
    loss = 0.3 if name.startswith("burst") else None
    run, built = condition_configs(nominal, loss=loss, link=link)
    env = random_motion_env(run, 1.0)
    inner = make_adaptive_observer(built, cfg)
    if variant.startswith("reset"):
        # CUSUM-like: when the acted-on filter's prediction miss stays large, re-initialise the bank and flatten weights
        thr = float(variant[5:])
        orig = inner.command
        state = {"s": 0.0}
        def command(error, fresh=True, _o=orig, _i=inner, _st=state, _thr=thr):
            u = _o(error, fresh)
            if fresh and _i.bank.initialised:
                miss = float(_i.bank.prediction_sq.reshape(-1)[_i.best]) / _i.evidence_unit
                _st["s"] = max(0.0, _st["s"] + miss - 9.0)  # drift: 3 sigma squared per period
                if _st["s"] > _thr:
                    _i.logw[:] = 0.0
                    _st["s"] = 0.0
            return u
        inner.command = command
    if variant.startswith("markov"):
        eps = float(variant[6:])
        forget = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
        inner.forgetting = forget
        orig2 = inner.command
        def command2(error, fresh=True, _o=orig2, _i=inner, _e=eps):
            u = _o(error, fresh)
            p = np.exp(_i.logw - _i.logw.max())
            p = p / p.sum()
            p = (1 - _e) * p + _e / len(p)
            _i.logw = np.log(p) - np.log(p.max())
            return u
        inner.command = command2
    ctrl = SafeController(inner, T.normalize_action([0, 0, 0], built.robot), None)
    ds, lost = [], 0
    for s in range(5):
        tr = rollout(env, ctrl, s)
        d = tr.distance_error["follower"]
        ds.append(float(d.mean()))
        rel = tr.relative["follower"][:, :2] - tr.desired["follower"][:2]
        lost += int(np.any(np.abs(rel) > [run.task.bound_x, run.task.bound_y]))
    out[name] = (round(float(np.mean(ds)), 4), lost)
print(variant, json.dumps(out))
