"""pytest-benchmark of graspcore.planar (section 6). Run with
``pytest benches/test_bench_planar.py --benchmark-enable``; figures in docs/planar.md."""

from __future__ import annotations

import numpy as np
import pytest

from graspcore.planar import optimal_three_finger


def star(n: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    t = 2 * np.pi * np.arange(n) / n
    r = rng.uniform(0.5, 1.0, n)
    return np.column_stack([r * np.cos(t), r * np.sin(t)])


@pytest.mark.parametrize("n", [100, 200, 400, 800, 1600, 3200])
@pytest.mark.parametrize("method", ["sweep", "arrangement"])
def test_bench_sweep(benchmark, n, method):
    p = star(n)
    benchmark.group = f"planar {method} vs n"
    rounds = 5 if method == "sweep" else (3 if n <= 800 else 1)
    benchmark.pedantic(optimal_three_finger, args=(p,), kwargs={"method": method}, rounds=rounds)


@pytest.mark.parametrize("method", ["sweep", "arrangement", "brute"])
def test_bench_1000(benchmark, method):
    p = star(1000)
    benchmark.group = "planar n=1000"
    rounds = 5 if method == "sweep" else 1
    benchmark.pedantic(optimal_three_finger, args=(p,), kwargs={"method": method}, rounds=rounds)


def test_bench_circular_million(benchmark):
    t = 2 * np.pi * np.arange(10**6) / 10**6
    p = np.column_stack([np.cos(t), np.sin(t)])
    benchmark.group = "planar circular"
    g = benchmark.pedantic(optimal_three_finger, args=(p,), kwargs={"method": "circular"}, rounds=3)
    assert abs(g.rho - 0.5) < 1e-5
