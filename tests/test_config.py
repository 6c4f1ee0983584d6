import subprocess
import sys

import pytest

from repro.config import FormationConfig, load_env_config, load_formation_config, load_train_config
from repro.envs.formation import validate_tree
from repro.io import ConfigError


def test_shipped_configs_load():
    load_env_config()
    for algo in ("rsac", "sac", "td3", "ddpg", "sb3_sac"):
        assert load_train_config(f"configs/train/{algo}.yaml").algo == algo
    load_formation_config("configs/formations/v_shape.yaml")


def test_bad_value_names_file_field_and_range(tmp_path):
    p = tmp_path / "env.yaml"
    p.write_text("task:\n  bound_x: -1.0\n")
    with pytest.raises(ConfigError) as e:
        load_env_config(p)
    msg = str(e.value)
    assert str(p) in msg and "task.bound_x" in msg and "greater than 0" in msg and "-1.0" in msg
    assert "\n" not in msg


def test_unknown_field_and_bad_yaml(tmp_path):
    p = tmp_path / "env.yaml"
    p.write_text("task:\n  boundx: 1.0\n")
    with pytest.raises(ConfigError, match=r"task\.boundx"):
        load_env_config(p)
    p.write_text("task: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_env_config(p)
    with pytest.raises(ConfigError, match="file not found"):
        load_env_config(tmp_path / "missing.yaml")


def test_cli_bad_config_exits_2_with_one_line(tmp_path):
    p = tmp_path / "env.yaml"
    p.write_text("world:\n  substeps: 0\n")
    r = subprocess.run(
        [sys.executable, "-m", "repro.cli", "world", "info", "--config", str(p)], capture_output=True, text=True
    )
    assert r.returncode == 2
    assert "world.substeps" in r.stderr and "Traceback" not in r.stdout + r.stderr


def _formation(edges, robots=("R1", "R2", "R3")):
    return FormationConfig(
        name="t",
        robots=list(robots),
        edges=edges,
        initial_poses={n: {"x": 0, "y": i} for i, n in enumerate(robots)},
        leader_path=[{"duration_s": 1, "vx": 0.1}],
        duration_s=1,
    )


def test_formation_graph_validation():
    ok = _formation(
        [
            {"leader": "R1", "follower": "R2", "distance": 2, "bearing_deg": 0},
            {"leader": "R2", "follower": "R3", "distance": 2, "bearing_deg": 0},
        ]
    )
    assert validate_tree(ok) == "R1"
    with pytest.raises(ConfigError, match="unknown robot 'R9'"):
        validate_tree(_formation([{"leader": "R9", "follower": "R2", "distance": 2, "bearing_deg": 0}]))
    with pytest.raises(ConfigError, match="two leaders"):
        validate_tree(
            _formation(
                [
                    {"leader": "R1", "follower": "R3", "distance": 2, "bearing_deg": 0},
                    {"leader": "R2", "follower": "R3", "distance": 2, "bearing_deg": 0},
                ]
            )
        )
    with pytest.raises(ConfigError, match="cycle"):
        validate_tree(
            _formation(
                [
                    {"leader": "R2", "follower": "R3", "distance": 2, "bearing_deg": 0},
                    {"leader": "R3", "follower": "R2", "distance": 2, "bearing_deg": 0},
                ]
            )
        )


def test_sb3_baselines_take_whole_or_fractional_update_rates_and_refuse_what_they_cannot_honour():
    from repro.io import ConfigError
    from repro.learn.sb3_baselines import check_sb3_options, sb3_schedule

    assert sb3_schedule(0.2) == (5, 1) and sb3_schedule(1.0) == (1, 1) and sb3_schedule(2.0) == (1, 2)
    assert sb3_schedule(0.3) is None and sb3_schedule(1.5) is None
    td3 = load_train_config("configs/train/td3.yaml")
    check_sb3_options(td3)  # the shipped config: one gradient step every 5 env steps
    for bad in ({"updates_per_step": 0.3}, {"privileged_critic": True}, {"num_envs": 8}):
        cfg = type(td3).model_validate({**td3.model_dump(exclude_unset=True), **bad})
        with pytest.raises(ConfigError, match=next(iter(bad))):
            check_sb3_options(cfg)
