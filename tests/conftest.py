import os

os.environ.setdefault("CI", "1")  # keeps Rerun analytics off
os.environ.setdefault("OMP_NUM_THREADS", "1")

import pytest

from repro.config import EnvConfig, SensingConfig


@pytest.fixture
def ideal_cfg() -> EnvConfig:
    """Default env with perfect sensing (no noise, no delay)."""
    return EnvConfig(sensing=SensingConfig(position_noise_std=0, angle_noise_std=0, delay_s=0))


def pytest_collection_modifyitems(config, items):
    """The long tests (marked slow) first: on both cores (pytest-xdist) the short ones then fill the gaps, instead
    of one long test starting last and running alone. The order within each kind stays the collection order."""
    items.sort(key=lambda item: 0 if item.get_closest_marker("slow") else 1)
