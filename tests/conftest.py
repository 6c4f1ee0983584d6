import os

os.environ.setdefault("CI", "1")  # keeps Rerun analytics off
os.environ.setdefault("OMP_NUM_THREADS", "1")

import pytest  # noqa: E402

from repro.config import EnvConfig, SensingConfig  # noqa: E402


@pytest.fixture
def ideal_cfg() -> EnvConfig:
    """Default env with perfect sensing (no noise, no delay)."""
    return EnvConfig(sensing=SensingConfig(position_noise_std=0, angle_noise_std=0, delay_s=0))
