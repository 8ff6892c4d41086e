"""The simulator's normal generator (core/sim/oc_rng.c, 128-layer ziggurat): its committed table is what the
generator script writes, and its draws are standard normal (Kolmogorov-Smirnov, the tail beyond the base
strip's edge, moments), with one fixed seed so that the test is deterministic."""

import math
import sys
from pathlib import Path

import numpy as np
from omnicopter._core import ffi, lib
from scipy import stats

ROOT = Path(__file__).resolve().parent.parent


def test_committed_table_is_the_generators_output():
    sys.path.insert(0, str(ROOT / "scripts"))
    try:
        import ziggurat_table
    finally:
        sys.path.pop(0)
    assert (ROOT / "core" / "sim" / "oc_ziggurat_table.h").read_text() == ziggurat_table.header()


def _draws(seed: int, n: int) -> np.ndarray:
    r = ffi.new("oc_rng *")
    lib.oc_rng_seed(r, seed)
    return np.array([lib.oc_rng_normal(r) for _ in range(n)])


def test_draws_are_standard_normal():
    x = _draws(2012, 400_000)
    assert stats.kstest(x, "norm").pvalue > 0.01
    assert abs(x.mean()) < 4 / math.sqrt(x.size)
    assert abs(x.var() - 1.0) < 4 * math.sqrt(2 / x.size)
    assert abs(stats.kurtosis(x)) < 4 * math.sqrt(24 / x.size)
    # the tail sampler: beyond R = 3.4426, probability 5.76e-4 (about 230 draws here)
    tail = np.mean(np.abs(x) > 3.442619855899)
    expected = 2 * stats.norm.sf(3.442619855899)
    assert abs(tail - expected) < 4 * math.sqrt(expected / x.size)
    assert np.any(x > 3.442619855899) and np.any(x < -3.442619855899)


def test_same_seed_same_draws():
    np.testing.assert_array_equal(_draws(5, 1000), _draws(5, 1000))
    assert not np.array_equal(_draws(5, 1000), _draws(6, 1000))
