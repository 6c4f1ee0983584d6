"""The run catalogue (configs/runs.yaml) lists every folder of weights under checkpoints/, once, with a role."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from repro import registry, runs
from repro.io import ConfigError

ROOT = Path(__file__).resolve().parent.parent


def test_every_weights_folder_is_catalogued_once_and_every_row_has_its_folder():
    listed = [r.path for r in runs.catalogue()]
    assert len(listed) == len(set(listed))
    missing = sorted(set(runs.weight_folders()) - set(listed))
    assert not missing, f"weights folders not in configs/runs.yaml: {missing[:5]}"
    ghosts = [r.path for r in runs.catalogue() if not (r.folder / "policy.json").is_file()]
    assert not ghosts, f"catalogued runs without a run folder: {ghosts[:5]}"


def test_every_registry_entry_s_weights_are_shipped_and_the_rest_are_not():
    role = {r.path: r.role for r in runs.catalogue()}
    for name in registry.REGISTRY:
        for seed in range(3):
            ck = registry.get(name).checkpoint(seed)
            if ck is not None and ck.is_dir():
                assert role[str(ck.relative_to(ROOT))] == "shipped", ck
    shipped_runs = {r.run for r in runs.runs(role="shipped")}
    assert shipped_runs <= set(registry.REGISTRY)


def test_catalogued_configs_exist_and_commits_match_the_run_records():
    for r in runs.catalogue():
        if r.config is not None:
            assert (ROOT / r.config).is_file(), f"{r.id}: {r.config}"
        meta = json.loads((r.folder / "policy.json").read_text())
        assert r.commit == meta.get("git_commit"), r.id
        assert r.seed == meta.get("seed"), r.id


def test_report_tables_take_their_runs_by_tag_in_catalogue_order():
    attempts = [run for run, _ in runs.labelled("residual-attempt")]
    assert attempts[0] == "ablations/rsac_residual_tau005_scale10" and attempts[-1] == registry.RESIDUAL
    assert all(label for _, label in runs.labelled("residual-ratio"))


def test_a_bad_catalogue_is_one_line(tmp_path):
    bad = tmp_path / "runs.yaml"
    bad.write_text("runs:\n- id: a/seed0\n  role: favourite\n")
    with pytest.raises(ConfigError) as e:
        runs.catalogue(bad)
    assert "runs.yaml" in str(e.value) and "\n" not in str(e.value)


def test_runs_list_json_prints_every_run_with_its_path():
    r = subprocess.run(
        [sys.executable, "-c", "from repro.cli import main; main()", "runs", "list", "--json"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    rows = json.loads(r.stdout)
    assert len(rows) == len(runs.catalogue())
    assert {"id", "role", "path"} <= set(rows[0])
