"""Benchmarks of grasp synthesis (issue 5): closure_grasp on meshes of 10^3-10^5 triangles and
on the fixture meshes, and ForceTargets.update against n (flat: O(1) in n beyond writing f).

    pytest benches/test_bench_synthesis.py --benchmark-enable --benchmark-only \
        --benchmark-group-by=group
"""

from __future__ import annotations

import pathlib

import numpy as np
import pytest

import graspcore as gc
from graspcore import examples, synthesis

DATA = pathlib.Path(__file__).parent.parent / "tests" / "data"


def _torus(nu: int, nv: int) -> gc.Object:
    v, f = examples._torus_mesh(0.04, 0.012, nu, nv)
    return gc.Object(v, f)


@pytest.mark.benchmark(group="closure_grasp mesh size")
@pytest.mark.parametrize("grid", [(25, 20), (100, 50), (250, 200)], ids=["1e3", "1e4", "1e5"])
def test_closure_grasp_torus(benchmark, grid):
    obj = _torus(*grid)
    g = benchmark(synthesis.closure_grasp, obj)
    assert g.closed and g.fingers <= 12


@pytest.mark.benchmark(group="closure_grasp fixtures")
@pytest.mark.parametrize("name", ["duck_vhacd", "random_503", "random_505"])
@pytest.mark.parametrize("model", ["frictionless", "friction"])
def test_closure_grasp_fixture(benchmark, name, model):
    obj = gc.Object.from_obj(DATA / f"{name}.obj", pieces="union")
    g = benchmark(synthesis.closure_grasp, obj, model=model)
    assert g.closed


@pytest.mark.benchmark(group="ForceTargets.update vs n")
@pytest.mark.parametrize("m", [10, 100, 1000])
def test_force_targets_update(benchmark, m):
    obj = examples.object("l_block")
    pts, nrm = obj.sample_surface(m, seed=1)
    ws = gc.contact_wrenches(pts, nrm, model="friction", mu=0.5, edges=8)
    ft = gc.ForceTargets(ws)
    w = np.random.default_rng(0).normal(size=6)
    f = benchmark(ft.update, w)
    assert np.all(f >= 0)


@pytest.mark.benchmark(group="ForceTargets.coefficients vs n")
@pytest.mark.parametrize("m", [10, 100, 1000])
def test_force_targets_coefficients(benchmark, m):
    obj = examples.object("l_block")
    pts, nrm = obj.sample_surface(m, seed=1)
    ws = gc.contact_wrenches(pts, nrm, model="friction", mu=0.5, edges=8)
    ft = gc.ForceTargets(ws)
    w = np.random.default_rng(0).normal(size=6)
    benchmark(ft.coefficients, w)
