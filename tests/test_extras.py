"""Optional extras: the core install runs an evaluation; a feature used without its extra fails in one line that
names the extra (the modules are hidden here, as a core-only install would lack them)."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# a module set to None in sys.modules raises ModuleNotFoundError on import, as when it is not installed
HIDE = "import sys\nfor m in {mods!r}: sys.modules[m] = None\n"
CLI = "sys.argv = ['repro', *{args!r}]\nfrom repro.cli import main\nmain()\n"
OPTIONAL = ["ray", "stable_baselines3", "onnx", "onnxruntime", "pettingzoo"]


def run_hidden(mods: list[str], code: str, timeout: int = 300) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", HIDE.format(mods=mods) + code], capture_output=True, text=True, cwd=ROOT, timeout=timeout
    )


def one_line_naming(r: subprocess.CompletedProcess, extra: str) -> str:
    out = (r.stdout + r.stderr).strip()
    lines = [ln for ln in out.splitlines() if ln.strip()]
    assert r.returncode == 2, out[-800:]
    assert "Traceback" not in out and len(lines) <= 3, out[-800:]
    assert f"repro[{extra}]" in out, out
    return out


def test_pyproject_declares_the_extras_and_the_core_has_none_of_them():
    import tomllib

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extras = project["optional-dependencies"]
    assert {"ray", "sb3", "onnx", "marl", "all", "test"} <= set(extras)
    core = " ".join(project["dependencies"]).lower()
    for dist in ("ray", "stable-baselines3", "onnx", "pettingzoo"):
        assert dist not in core, f"{dist} is a core dependency"


def test_require_names_the_extra_and_passes_an_installed_module():
    from repro.extras import ExtraMissing, require
    from repro.io import ReproError

    assert require("ray", "x").__name__ == "ray"  # installed here (./reproduce.sh installs [all,test])
    sys.modules["pettingzoo"] = None  # type: ignore[assignment]
    try:
        with pytest.raises(ExtraMissing, match=r"needs PettingZoo: pip install 'repro\[marl\]'") as e:
            require("pettingzoo", "the PettingZoo environment")
        assert isinstance(e.value, ReproError) and "\n" not in str(e.value)
    finally:
        del sys.modules["pettingzoo"]


@pytest.mark.slow
def test_a_core_install_evaluates_rsac_with_every_extra_hidden(tmp_path):
    r = run_hidden(
        OPTIONAL,
        CLI.format(args=["eval", "random-motion", "--controller", "rsac", "--episodes", "1", "--out", str(tmp_path)]),
    )
    assert r.returncode == 0, (r.stdout + r.stderr)[-1500:]
    assert (tmp_path / "summary.json").is_file()


def test_address_without_ray_is_one_line_naming_the_extra(tmp_path):
    args = ["sweep", "eval", "--controllers", "pid", "--speeds", "1.0", "--episodes", "1"]
    r = run_hidden(["ray"], CLI.format(args=[*args, "--address", "127.0.0.1:1", "--out", str(tmp_path)]), 120)
    assert "--address needs Ray" in one_line_naming(r, "ray")
    r = run_hidden(["ray"], CLI.format(args=[*args, "--out", str(tmp_path)]), 120)  # a local Ray sweep too
    one_line_naming(r, "ray")


def test_onnx_and_sb3_features_without_their_extras_are_one_line(tmp_path):
    r = run_hidden(["onnx", "onnxruntime"], CLI.format(args=["export", "rsac", "--out", str(tmp_path / "a.onnx")]))
    one_line_naming(r, "onnx")
    fake = tmp_path / "a.onnx"
    fake.write_bytes(b"not a model")
    args = ["eval", "random-motion", "--controller", f"onnx:{fake}", "--episodes", "1", "--out", str(tmp_path / "o")]
    one_line_naming(run_hidden(["onnxruntime"], CLI.format(args=args)), "onnx")
    args = ["train", "td3", "--seed", "0", "--out", str(tmp_path / "td3")]
    one_line_naming(run_hidden(["stable_baselines3"], CLI.format(args=args)), "sb3")


def test_the_pettingzoo_env_without_its_extra_names_it():
    r = run_hidden(["pettingzoo"], "from repro.envs import FormationParallelEnv\n")
    assert r.returncode != 0 and "pip install 'repro[marl]'" in r.stderr, r.stderr[-800:]
    assert "repro.extras.ExtraMissing" in r.stderr  # an ImportError subclass naming the extra
