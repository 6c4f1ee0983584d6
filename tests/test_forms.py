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
