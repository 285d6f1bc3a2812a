"""Fixtures of the test suite."""

import numpy as np
import pytest
from hypothesis import settings

# Hypothesis draws its examples from a fixed seed: runs are reproducible and CI cannot flake.
settings.register_profile("graspcore", derandomize=True, deadline=None)
settings.load_profile("graspcore")


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
