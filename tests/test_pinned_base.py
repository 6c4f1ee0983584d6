"""A residual run pins its base (issue 39): loading it builds the base from the config texts it recorded, whatever the
repository's configs/pid/ say by then; a run that pins none, or a pin that cannot be rebuilt, is one line."""

import json
import shutil
from pathlib import Path

import pytest

from repro import registry
from repro.config import EnvConfig
from repro.control.factory import base_pin, build_pinned_base, config_sha1, make_controller, pinned_base
from repro.io import CheckpointError

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = ROOT / "checkpoints" / registry.RESIDUAL / "seed0"


def _copy_run(tmp_path: Path, edit=None) -> Path:
    run = tmp_path / "run"
    shutil.copytree(SHIPPED, run, ignore=shutil.ignore_patterns("*.npz"))
    meta = json.loads((run / "policy.json").read_text())
    if edit is not None:
        edit(meta)
    (run / "policy.json").write_text(json.dumps(meta))
    return run


def test_every_residual_run_pins_its_base_with_the_sha1_its_rows_carry():
    pin = pinned_base(SHIPPED)
    assert pin is not None and pin["controller"] == registry.ADAPTIVE_CLASSICAL
    assert set(pin["files"]) == {"configs/pid/observer_adaptive.yaml", "configs/pid/tuned.yaml"}
    assert config_sha1(registry.RESIDUAL) == pin["sha1"]  # what its rows carry, whatever configs/pid/ holds now
    committed = json.loads((ROOT / "results/robustness/robustness.json").read_text())
    jobs = {r["job"] for r in committed["rows"] if r["controller"] == registry.RESIDUAL}
    for job in list(jobs)[:5]:
        summary = json.loads((ROOT / "results/robustness/jobs" / job / "summary.json").read_text())
        assert summary["config_sha1"] == pin["sha1"]
    # 0.21.0 retrained the shipped residual on the repository's base (stage 5); 0.18.0's weights, kept as an ablation,
    # pin the base they were trained on, which the repository no longer has (stages 4 and 5 retuned it)
    assert base_pin(registry.ADAPTIVE_CLASSICAL)["sha1"] == pin["sha1"]
    old = pinned_base(ROOT / "checkpoints/ablations/rsac_residual_blend/seed0")
    assert old is not None and old["sha1"] != pin["sha1"]
    for p in (ROOT / "checkpoints").rglob("policy.json"):
        meta = json.loads(p.read_text())
        if (meta.get("train_config") or {}).get("residual"):
            assert meta.get("residual_base", {}).get("controller") == meta["train_config"]["residual"]["base"], p


def test_the_base_is_built_from_the_pinned_texts_not_the_repository(tmp_path):
    def soften(meta):
        files = meta["residual_base"]["files"]
        key = "configs/pid/observer_adaptive.yaml"
        files[key] = files[key].replace("x:\n  kp: 3.0", "x:\n  kp: 1.0", 1)
        meta["residual_base"]["sha1"] = base_pin_sha1(files)

    run = _copy_run(tmp_path, soften)
    base = build_pinned_base(pinned_base(run), EnvConfig())
    assert base.pid.kp[0] == 1.0  # the pin's gain, where the repository's file says 3.0
    ctrl = make_controller(registry.RESIDUAL, EnvConfig(), checkpoint=run)
    assert ctrl.inner.composer.base.pid.kp[0] == 1.0


def base_pin_sha1(files: dict) -> str:
    import hashlib

    return hashlib.sha1(b"".join(t.encode() for t in files.values())).hexdigest()


def test_a_run_without_a_pin_or_with_a_broken_one_is_refused_in_one_line(tmp_path):
    run = _copy_run(tmp_path, lambda m: m.pop("residual_base"))
    with pytest.raises(CheckpointError, match="pins no base") as e:
        make_controller(registry.RESIDUAL, EnvConfig(), checkpoint=run)
    assert "\n" not in str(e.value)

    def tamper(meta):
        meta["residual_base"]["files"]["configs/pid/tuned.yaml"] += "# edited\n"

    with pytest.raises(CheckpointError, match="do not match its SHA-1"):
        make_controller(registry.RESIDUAL, EnvConfig(), checkpoint=_copy_run(tmp_path / "b", tamper))

    def unknown_field(meta):
        files = meta["residual_base"]["files"]
        files["configs/pid/observer_adaptive.yaml"] += "retired_key: 1\n"
        meta["residual_base"]["sha1"] = base_pin_sha1(files)

    with pytest.raises(CheckpointError, match="cannot be rebuilt") as e:
        make_controller(registry.RESIDUAL, EnvConfig(), checkpoint=_copy_run(tmp_path / "c", unknown_field))
    assert "\n" not in str(e.value)
