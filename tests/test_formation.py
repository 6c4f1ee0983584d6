"""Formations at scale: builders, string-stability metrics, the CLI on a shipped formation."""

import json
import subprocess
import sys

import numpy as np
import pytest

from repro.config import EnvConfig, load_formation_config
from repro.envs.formation import validate_tree
from repro.experiments.formation import column, depths, diamond, grid, peak_window_start_s, run_formation
from repro.io import REPO_ROOT, ConfigError


def test_builders_make_valid_trees_with_the_expected_depths():
    c = column(6)
    assert validate_tree(c) == "R1" and [depths(c)[f"R{i + 1}"] for i in range(6)] == list(range(6))
    g = grid(3, 5)
    assert validate_tree(g) == "R0_2" and len(g.robots) == 15 and max(depths(g).values()) == 4
    d = diamond()
    assert validate_tree(d) == "R1" and depths(d)["R4"] == 2
    for name in ("column_20", "grid_3x5", "diamond_4", "v_shape"):
        validate_tree(load_formation_config(REPO_ROOT / "configs" / "formations" / f"{name}.yaml"))
    assert len(load_formation_config(REPO_ROOT / "configs/formations/column_20.yaml").robots) == 20


def test_string_stability_summary_is_consistent_with_the_per_follower_errors():
    f = column(4, duration_s=3.0)
    (trace,), summary, timing = run_formation("pid_tuned", EnvConfig(), f)
    per, ss = summary["per_follower"], summary["string_stability"]
    assert set(per) == {"R2", "R3", "R4"} and ss["depth_of"] == {"R2": 1, "R3": 2, "R4": 3}
    rows = ss["error_vs_depth"]
    assert [r["depth"] for r in rows] == [1, 2, 3]
    assert rows[0]["distance_error_mean_m"] == pytest.approx(per["R2"]["distance_error_mean_m"])
    assert ss["last_over_first_mean"] == pytest.approx(
        per["R4"]["distance_error_mean_m"] / per["R2"]["distance_error_mean_m"]
    )
    e1, e3 = trace.distance_error["R2"], trace.distance_error["R4"]
    assert rows[2]["l2_gain"] == pytest.approx(np.sqrt(np.mean(e3**2)) / np.sqrt(np.mean(e1**2)))
    assert rows[2]["linf_gain"] == pytest.approx(e3.max() / e1.max()) and rows[0]["l2_gain"] == pytest.approx(1.0)
    assert summary["lost_followers"] == [[f for f in ("R2", "R3", "R4") if trace.distance_error[f].max() > 1.5]]
    assert rows[2]["distance_error_peak_m"] == pytest.approx(float(trace.distance_error["R4"].max()))
    # the successive peak ratio: each depth's peak (after the leader's first segment) over the depth ahead's
    after = trace.times >= peak_window_start_s(f)
    peaks = [float(trace.distance_error[r][after].max()) for r in ("R2", "R3", "R4")]
    assert [r["peak_after_start_m"] for r in rows] == pytest.approx(peaks)
    assert ss["successive_peak_ratio_max"] == pytest.approx(max(peaks[1] / peaks[0], peaks[2] / peaks[1]))
    assert timing["wall_per_control_step_ms"] > 0 and summary["robots"] == 4


def test_the_peak_window_starts_after_the_leaders_first_segment():
    from repro.experiments.strings import string_column

    assert peak_window_start_s(string_column(10)) == 5.0
    assert peak_window_start_s(column(3, duration_s=2.0).model_copy(update={"leader_path": []})) == 0.0


def test_more_than_a_hundred_robots_are_refused():
    f = column(101, spacing=0.6, duration_s=1.0)
    with pytest.raises(ConfigError, match="at most 100 robots"):
        run_formation("pid", EnvConfig(), f)


def test_cli_evaluates_a_shipped_formation_for_two_controllers(tmp_path):
    out = tmp_path / "diamond"
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "repro.cli",
            "eval",
            "formation",
            "--formation",
            str(REPO_ROOT / "configs/formations/diamond_4.yaml"),
            "--controllers",
            "pid,pid_observer",
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert r.returncode == 0, r.stderr[-1500:]
    for c in ("pid", "pid_observer"):
        s = json.loads((out / c / "summary.json").read_text())
        assert set(s["per_follower"]) == {"R2", "R3", "R4"} and np.isfinite(
            s["string_stability"]["last_over_first_peak"]
        )
    assert (out / "formation.png").stat().st_size > 10_000


def test_a_formation_whose_robots_start_overlapping_is_refused_naming_both():
    from repro.config import EnvConfig, FormationConfig
    from repro.envs.formation import FormationEnv
    from repro.io import ConfigError

    f = FormationConfig.model_validate(
        {
            "name": "overlap",
            "robots": ["A", "B", "C"],
            "duration_s": 2.0,
            "leader_path": [{"duration_s": 2.0, "vx": 0.5}],
            "edges": [
                {"leader": "A", "follower": "B", "distance": 1.5, "bearing_deg": 20},
                {"leader": "A", "follower": "C", "distance": 1.5, "bearing_deg": -20},
            ],
            "initial_poses": {"A": {"x": 0.0, "y": 0.0}, "B": {"x": -1.5, "y": 0.1}, "C": {"x": -1.5, "y": 0.0}},
        }
    )
    with pytest.raises(ConfigError, match=r"'B' and 'C' start 0\.10 m apart"):
        FormationEnv(EnvConfig(), f, source="overlap.yaml")
