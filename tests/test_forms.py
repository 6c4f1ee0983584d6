"""Weights of another form are refused in one line, never run under another controller's label."""

import itertools
import subprocess
import sys
from pathlib import Path

import pytest

from repro import registry
from repro.io import CheckpointError
from repro.learn.form import PolicyForm, check_form, form_of_entry, form_of_run
from repro.runs import section

ROOT = Path(__file__).resolve().parent.parent
LEARNED = [n for n in registry.evaluable() if registry.get(n).learned]


def shipped(name: str) -> Path | None:
    ck = registry.get(name).checkpoint()
    return ck if ck is not None and (ck / "policy.json").is_file() else None


def test_forms_read_from_the_run_records():
    assert form_of_run(ROOT / "checkpoints/rsac/seed0") == PolicyForm(None, True, 1, 3)
    assert form_of_run(ROOT / "checkpoints/sac/seed0") == PolicyForm(None, False, 0, 3)
    assert form_of_run(ROOT / "checkpoints/rsac_two_lstm/seed0") == PolicyForm(None, True, 2, 3)
    assert form_of_run(ROOT / "checkpoints/rsac_residual/seed0") == PolicyForm("pid_observer_adaptive", True, 1, 13)
    assert form_of_run(ROOT / "checkpoints/rsac_chain_lp/seed0").inputs == 12  # 9 broadcast columns + 3 previous


def test_every_entry_refuses_every_shipped_checkpoint_of_another_form():
    pairs = [(a, b) for a, b in itertools.permutations(LEARNED, 2) if shipped(b)]
    foreign = [(a, b) for a, b in pairs if form_of_run(shipped(b)).differs_from(form_of_entry(a))]
    assert len(foreign) > 40
    for a, b in foreign:
        with pytest.raises(CheckpointError) as e:
            check_form(a, shipped(b))
        msg = str(e.value)
        assert "\n" not in msg and f"`{a}` needs" in msg and str(shipped(b)) in msg
    for a, b in set(pairs) - set(foreign):  # the same form (e.g. nominal- and randomised-trained RSAC) loads
        check_form(a, shipped(b))


def test_the_catalogued_ablations_load_as_their_controllers():
    """Critic ablations (an LSTM critic under `rsac`) are checked on the actor's form, as repro eval ablations runs
    them; every one of the catalogue's learned variants loads."""
    variants = section("variants")
    n = 0
    for v in variants:
        ck = ROOT / v["checkpoint"] if v.get("checkpoint") else None
        if ck is not None and (ck / "policy.json").is_file() and v["controller"] in LEARNED:
            check_form(v["controller"], ck, critic=False)
            n += 1
    assert n >= 20
    with pytest.raises(CheckpointError, match="an LSTM actor and an LSTM critic"):  # but not under --checkpoint
        check_form("rsac", ROOT / "checkpoints/rsac_two_lstm/seed0")


@pytest.mark.slow
@pytest.mark.parametrize(
    "controller,weights",
    [
        ("rsac_residual", "rsac"),
        ("rsac", "rsac_residual"),
        ("sac", "rsac"),
        ("rsac_two_lstm", "rsac"),
        ("rsac_chain_lp", "rsac_chain"),
    ],
)
def test_the_cli_refuses_foreign_weights_in_one_line(tmp_path, controller, weights):
    cmd = (
        ["eval", "formation", "--formation", "configs/formations/column_10_lp.yaml"]
        if controller == "rsac_chain_lp"
        else ["eval", "random-motion"]
    )
    args = [*cmd, "--controller", controller, "--checkpoint", f"checkpoints/{weights}/seed0", "--episodes", "1"]
    r = subprocess.run(
        [sys.executable, "-c", "from repro.cli import main; main()", *args, "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=300,
    )
    out = (r.stdout + r.stderr).strip()
    assert r.returncode == 2 and "Traceback" not in out, out[-800:]
    assert len([ln for ln in out.splitlines() if ln.strip()]) <= 3, out
    assert f"checkpoints/{weights}/seed0 holds" in out and f"`{controller}` needs" in out, out
    assert not (tmp_path / "summary.json").exists()


def test_v_shape_selection_starts_are_held_out_perturbations_of_fig7():
    """select_on: v_shape_starts ranks candidates on Fig. 7's V from perturbed starts: the root and the path are the
    V's, every follower moves by at most the stated offsets, the draws are fixed by the tuning seeds, and none is the
    V that `repro eval v-shape` runs."""
    from repro.config import CONFIG_DIR, load_formation_config
    from repro.experiments.validate import V_START_OFFSET_DEG, V_START_OFFSET_M, perturbed_v_starts

    v = load_formation_config(CONFIG_DIR / "formations" / "v_shape.yaml")
    root = next(r for r in v.robots if r not in {e.follower for e in v.edges})
    starts = [perturbed_v_starts(v, k) for k in range(10)]
    assert perturbed_v_starts(v, 3) == starts[3]  # deterministic
    for s in starts:
        assert s.leader_path == v.leader_path and s.edges == v.edges
        assert s.initial_poses[root] == v.initial_poses[root]
        moved = 0.0
        for name in v.robots:
            a, b = v.initial_poses[name], s.initial_poses[name]
            assert abs(a.x - b.x) <= V_START_OFFSET_M and abs(a.y - b.y) <= V_START_OFFSET_M
            assert abs(a.theta_deg - b.theta_deg) <= V_START_OFFSET_DEG
            moved += abs(a.x - b.x) + abs(a.y - b.y)
        assert moved > 0.1  # not the evaluated V
    assert len({s.initial_poses["R4"].x for s in starts}) == 10
    from repro.config import EnvConfig
    from repro.envs.formation import check_no_overlap

    robot = EnvConfig().robot
    for s in starts:  # every start is one the formation env accepts
        check_no_overlap(s, 2.0 * max(robot.half_length, robot.half_width))


def test_v_shape_selection_scores_time_to_form_and_counts_a_v_never_formed_as_the_whole_run(monkeypatch):
    """The scorer's row per candidate: the mean time to form over the starts, a V never formed counting as the
    episode's duration, so a candidate that never forms ranks last."""
    from pathlib import Path

    import repro.experiments.v_shape as vs
    from repro.experiments.validate import v_shape_selection

    times = {"fast.pt": [1.5, 2.5], "never.pt": [None, 1.0]}
    calls: dict[str, int] = {}

    def fake(controller, env_cfg, form, seed, checkpoint):
        k = calls.setdefault(checkpoint.name, 0)
        calls[checkpoint.name] += 1
        return None, {"time_to_form_s": times[checkpoint.name][k], "distance_error_mean_m": 0.1}, {}

    monkeypatch.setattr(vs, "run_v_shape", fake)
    rows = v_shape_selection("rsac_residual_forming", episodes=2)([Path("fast.pt"), Path("never.pt")])
    assert rows[0]["score"] == 2.0 and rows[0]["conditions"] == {"v_start_1000": 1.5, "v_start_1001": 2.5}
    assert rows[1]["score"] == (15.0 + 1.0) / 2  # the V's 15 s
    assert calls == {"fast.pt": 2, "never.pt": 2}


def test_v_shape_selection_first_scores_the_held_out_starts_past_the_selections(monkeypatch):
    """``first``: the starts ``first, first + 1, ...`` (draws and env seeds 1000 + k), none of the selection's own, so a
    recipe's chosen weights can be scored on starts that no choice has seen."""
    from pathlib import Path

    import repro.experiments.v_shape as vs
    from repro.config import CONFIG_DIR, load_formation_config
    from repro.experiments.validate import perturbed_v_starts, v_shape_selection

    v = load_formation_config(CONFIG_DIR / "formations" / "v_shape.yaml")
    seen: list[tuple[int, object]] = []

    def fake(controller, env_cfg, form, seed, checkpoint):
        seen.append((seed, form))
        return None, {"time_to_form_s": 2.0, "distance_error_mean_m": 0.1}, {}

    monkeypatch.setattr(vs, "run_v_shape", fake)
    (row,) = v_shape_selection("rsac_residual_forming", episodes=3, first=10)([Path("w.pt")])
    assert list(row["conditions"]) == ["v_start_1010", "v_start_1011", "v_start_1012"]
    assert [s for s, _ in seen] == [1010, 1011, 1012]
    assert [f for _, f in seen] == [perturbed_v_starts(v, k) for k in (10, 11, 12)]
    assert all(f != perturbed_v_starts(v, k) for _, f in seen for k in range(10))  # never a selection start
