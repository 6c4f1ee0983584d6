"""The README's "Use it from your own code" block runs as written, without a warning (so it cannot rot)."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def readme_block() -> str:
    text = (ROOT / "README.md").read_text()
    section = text.split("## Use it from your own code", 1)[1]
    m = re.search(r"```python\n(.*?)```", section, re.S)
    assert m, "no python block under 'Use it from your own code'"
    return m.group(1)


@pytest.mark.slow
def test_the_readme_code_block_runs_as_written_without_warnings():
    runner = (
        "import sys, warnings\n"
        "warnings.simplefilter('always')\n"
        "with warnings.catch_warnings(record=True) as caught:\n"
        "    warnings.simplefilter('always')\n"
        "    exec(compile(sys.stdin.read(), 'README.md', 'exec'), {'__name__': '__readme__'})\n"
        "for w in caught:\n"
        "    print(f'WARNING {w.category.__name__}: {w.message} ({w.filename}:{w.lineno})')\n"
    )
    r = subprocess.run(
        [sys.executable, "-c", runner], input=readme_block(), capture_output=True, text=True, cwd=ROOT, timeout=600
    )
    assert r.returncode == 0, r.stderr[-2000:]
    warned = [line for line in r.stdout.splitlines() if line.startswith("WARNING")]
    assert not warned, warned
