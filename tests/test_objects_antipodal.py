"""Antipodal candidate pairs by ray casting, against analytic and scipy-hull oracles."""

from __future__ import annotations

import pathlib

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import graspcore as gc
from graspcore import examples

DATA = pathlib.Path(__file__).with_name("data")


def _along_first_normal(p, n):
    seg = p[:, 1] - p[:, 0]
    t = np.einsum("ij,ij->i", seg, n[:, 0])
    np.testing.assert_allclose(seg, t[:, None] * n[:, 0], atol=1e-9)
    assert np.all(t > 0)
    return t


def test_box_pairs_span_the_box():
    h = np.array([0.05, 0.03, 0.02])
    p, n = examples.object("box").antipodal_pairs(300, seed=1)
    assert p.shape[0] >= 290 and p.shape[1:] == (2, 3)
    np.testing.assert_allclose(n[:, 0], -n[:, 1], atol=1e-12)
    t = _along_first_normal(p, n)
    axis = np.argmax(np.abs(n[:, 0]), axis=1)
    np.testing.assert_allclose(t, 2 * h[axis], rtol=1e-9)


def test_torus_pairs_lie_on_the_surface():
    p, n = examples.object("torus").antipodal_pairs(300, seed=2)
    assert p.shape[0] >= 290
    _along_first_normal(p, n)
    q = p.reshape(-1, 3)
    rho = np.hypot(q[:, 0], q[:, 1])
    tube = np.hypot(rho - 0.04, q[:, 2])
    # facets of a 32 x 16 torus lie within their sagitta inside the smooth torus
    assert np.all(np.abs(tube - 0.012) < 5e-4)
    # the exit normal faces along the ray (it is an exit)
    assert np.all(np.einsum("ij,ij->i", n[:, 1], p[:, 1] - p[:, 0]) < 0)


def test_union_pairs_on_the_surface_and_through_the_solid():
    obj = gc.Object.from_obj(DATA / "duck_vhacd.obj", pieces="union")
    p, n = obj.antipodal_pairs(300, seed=3)
    assert p.shape[0] >= 290
    _along_first_normal(p, n)
    hulls = [ConvexHull(v) for v, _ in obj.pieces]
    tol = 1e-6 * obj.characteristic_length

    def offsets(x):
        return np.stack(
            [np.max(x @ h.equations[:, :3].T + h.equations[:, 3], axis=1) for h in hulls]
        )

    q = p.reshape(-1, 3)
    off = offsets(q)
    assert np.all(np.min(np.abs(off), axis=0) < tol) and np.all(np.max(off, axis=0) > -tol)
    # points along the segment are inside the union
    for s in (0.25, 0.5, 0.75):
        mid = p[:, 0] + s * (p[:, 1] - p[:, 0])
        assert np.all(np.min(offsets(mid), axis=0) <= tol)
    with pytest.raises(ValueError, match="n"):
        obj.antipodal_pairs(0)
