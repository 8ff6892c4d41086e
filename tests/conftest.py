import numpy as np
import pytest

import omnicopter


@pytest.fixture(scope="session")
def vehicle():
    return omnicopter.load_vehicle("stevens2012")


@pytest.fixture
def rng():
    return np.random.default_rng(20120812)
