"""Quantitative Steinitz selection (paper, sections 3 and 7.2): the B.K.P. and K.M.Y.
constructions and the axis-ray bound keep the guaranteed fraction of r(X), measured by Qhull."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import graspcore as gc
from graspcore import qst
from oracles import hull_radius


def _cloud(seed: int, n: int, d: int, shift: float) -> np.ndarray | None:
    x = np.random.default_rng(seed).normal(size=(n, d)) + shift
    return x if hull_radius(x) > 1e-6 else None


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10**6), d=st.sampled_from([2, 3, 4, 6]), shift=st.floats(0, 0.6))
def test_bkp_keeps_2d_points_and_theorem_3_3(seed, d, shift):
    x = _cloud(seed, 40 + 10 * d, d, shift)
    if x is None:
        return
    s = qst.select(x, 2 * d, method="bkp")
    assert len(s.indices) <= 2 * d
    r_y = hull_radius(x[s.indices])
    assert r_y > 0 and s.radius == pytest.approx(r_y, rel=1e-9)
    assert s.ratio >= d ** (-2.0 * d) and s.bound == qst.bkp_bound(d)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10**6), d=st.sampled_from([2, 3, 4]), shift=st.floats(0, 0.6))
def test_kmy_keeps_one_over_root_d(seed, d, shift):
    x = _cloud(seed, 150, d, shift)
    if x is None:
        return
    m = qst.kmy_minimum(d) + seed % 50
    s = qst.select(x, m)
    assert s.method == "kmy" and len(s.indices) <= m
    assert hull_radius(x[s.indices]) >= hull_radius(x) / math.sqrt(d) * (1 - 1e-9)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10**6), d=st.sampled_from([3, 6]), shift=st.floats(0, 0.6))
def test_axis_rays_prove_the_bound_in_bounds(seed, d, shift):
    """r_d(m) >= 1/√d for m >= 2d²: the 2d axis rays' supports (at most 2d² points)."""
    x = _cloud(seed, 80, d, shift)
    if x is None:
        return
    chosen: set[int] = set()
    for i in range(d):
        for sign in (1.0, -1.0):
            _, support = gc.ray_shoot(x, sign * np.eye(d)[i])
            chosen.update(int(j) for j in support)
    assert len(chosen) <= 2 * d * d
    y = x[sorted(chosen)]
    assert hull_radius(y) >= qst.axis_bound(d) * hull_radius(x) * (1 - 1e-9)
    assert qst.bounds(d, 2 * d * d)[0] == pytest.approx(qst.axis_bound(d))


def test_method_errors_name_their_argument():
    x = np.random.default_rng(0).normal(size=(60, 6))
    with pytest.raises(ValueError, match="m: the K.M.Y. grid needs m >= .* = 2304"):
        qst.select(x, 12)
    assert len(qst.select(x, 12, method="bkp").indices) <= 12
    assert qst.kmy_minimum(6) == 2304 and qst.kmy_minimum(1) == 2
    planar = np.random.default_rng(1).normal(size=(50, 2))
    with pytest.raises(ValueError, match="m: the K.M.Y. grid would shoot"):
        qst.select(planar, 10**15)  # answered at once, not by counting the grid up to m
    with pytest.raises(ValueError, match="method"):
        qst.guaranteed_ratio("magic", 3, 10)
