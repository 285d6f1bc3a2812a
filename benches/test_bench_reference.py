"""pytest-benchmark: graspcore against the tools a user would otherwise call, in one run.

Run: ``pytest benches --benchmark-enable --benchmark-only --benchmark-group-by=group``.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import ConvexHull

import graspcore as gc
from bench_grasps import fibonacci_contacts, fibonacci_grasp


def scipy_l1(ws: gc.WrenchSystem) -> float:
    pts = np.concatenate([ws.bisense, -ws.bisense, ws.unisense])
    return max(0.0, float(np.min(-ConvexHull(pts).equations[:, -1])))


def scipy_closure(ws: gc.WrenchSystem) -> bool:
    w = ws.grip_matrix()
    d, n = w.shape
    c = np.zeros(n + 1)
    c[-1] = -1
    a_ub = np.hstack([-np.eye(n), np.ones((n, 1))])
    res = linprog(
        c,
        A_ub=a_ub,
        b_ub=np.zeros(n),
        A_eq=np.hstack([w, np.zeros((d, 1))]),
        b_eq=np.zeros(d),
        bounds=[(0, 1)] * n + [(None, 1)],
        method="highs",
    )
    return bool(-res.fun > 1e-9) and np.linalg.matrix_rank(w) == d


GRASPS = {"4x4": (4, 4), "4x8": (4, 8)}


@pytest.mark.parametrize("size", list(GRASPS))
@pytest.mark.benchmark(group="l1")
def test_l1_scipy_convexhull(benchmark, size):
    ws = fibonacci_grasp(*GRASPS[size])
    r = benchmark(scipy_l1, ws)
    assert r == pytest.approx(gc.quality(ws, "l1", method="brute").value, rel=1e-9)


@pytest.mark.parametrize("size", list(GRASPS))
@pytest.mark.benchmark(group="l1")
def test_l1_graspcore_brute(benchmark, size):
    ws = fibonacci_grasp(*GRASPS[size])
    q = benchmark(gc.quality, ws, "l1", method="brute")
    assert q.closed


ENGINE_SIZES = {"4x8": (4, 8), "20x16": (20, 16)}


@pytest.mark.parametrize("size", list(ENGINE_SIZES))
@pytest.mark.benchmark(group="l1-engine")
def test_l1_engine_scipy_convexhull(benchmark, size):
    ws = fibonacci_grasp(*ENGINE_SIZES[size])
    benchmark(scipy_l1, ws)


@pytest.mark.parametrize("size", list(ENGINE_SIZES))
@pytest.mark.benchmark(group="l1-engine")
def test_l1_engine_graspcore_auto(benchmark, size):
    ws = fibonacci_grasp(*ENGINE_SIZES[size])
    q = benchmark(gc.quality, ws, "l1")
    assert q.value == pytest.approx(scipy_l1(ws), rel=1e-9)


@pytest.mark.parametrize("metric", ["linf", "hybrid", "l2", "null"])
@pytest.mark.benchmark(group="metrics-4x8")
def test_metric_graspcore_4x8(benchmark, metric):
    ws = fibonacci_grasp(4, 8)
    assert benchmark(gc.quality, ws, metric).closed


@pytest.mark.benchmark(group="linf")
def test_linf_graspcore_brute_4x4(benchmark):
    ws = fibonacci_grasp(4, 4)
    assert benchmark(gc.quality, ws, "linf", method="brute").closed


@pytest.mark.parametrize("size", [(4, 8), (20, 16)])
@pytest.mark.benchmark(group="closure")
def test_closure_scipy_linprog(benchmark, size):
    ws = fibonacci_grasp(*size)
    assert benchmark(scipy_closure, ws)


@pytest.mark.parametrize("size", [(4, 8), (20, 16)])
@pytest.mark.benchmark(group="closure")
def test_closure_graspcore(benchmark, size):
    ws = fibonacci_grasp(*size)
    assert benchmark(gc.closure, ws).closed


@pytest.mark.benchmark(group="sigma_min")
def test_sigma_min_numpy(benchmark):
    ws = fibonacci_grasp(4, 8)
    benchmark(lambda: np.linalg.svd(ws.grip_matrix(), compute_uv=False).min())


@pytest.mark.benchmark(group="sigma_min")
def test_sigma_min_graspcore(benchmark):
    ws = fibonacci_grasp(4, 8)
    benchmark(gc.quality, ws, "sigma_min")


# Exact cones: point contacts and soft fingers (torsion 0.2) on the 4-contact grasp, against
# their linearisations scored by graspcore and by Qhull.
SOFT = dict(model="soft", torsion=0.2)


@pytest.mark.parametrize("torsion", [0.0, 0.2])
@pytest.mark.benchmark(group="exact-cones")
def test_exact_cones_graspcore(benchmark, torsion):
    p = fibonacci_contacts(4)
    assert benchmark(gc.exact_cone_quality, p, -p, mu=0.5, torsion=torsion).closed


@pytest.mark.parametrize("edges", [8, 32])
@pytest.mark.benchmark(group="exact-cones")
def test_soft_linearised_graspcore(benchmark, edges):
    ws = fibonacci_grasp(4, edges, **SOFT)
    assert benchmark(gc.quality, ws).closed


@pytest.mark.benchmark(group="exact-cones")
def test_soft_linearised_scipy_convexhull(benchmark):
    ws = fibonacci_grasp(4, 8, **SOFT)
    assert benchmark(scipy_l1, ws) > 0


@pytest.mark.benchmark(group="exact-cones")
def test_parallel_jaw_pinch_graspcore(benchmark):
    """Two soft fingers (torsion 2 cm, mu = 0.3) pinching along z on a jaw line 5 mm off the
    centre of a 5 cm object: a pinch about a line that misses the torque origin, whose weakest
    directions form circles (README, `exact_cone_quality`)."""
    p = np.array([[0.005, 0.0, 0.05], [0.005, 0.0, -0.05]])
    n = np.array([[0.0, 0.0, -1.0], [0.0, 0.0, 1.0]])
    kw = dict(mu=0.3, torsion=0.02, torque_scale=0.05)
    q = benchmark(gc.exact_cone_quality, p, n, **kw)
    assert q.closed and q.bounds[1] - q.bounds[0] <= 1e-9 * q.value
