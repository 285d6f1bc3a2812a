"""Ray shooting (7.2) against scipy's linprog on the primal (n-variable) LP."""

from __future__ import annotations

import numpy as np
import pytest

import graspcore as gc
from oracles import linprog_ray


@pytest.mark.parametrize("d", [2, 3, 6])
def test_ray_shoot_equals_linprog(d):
    rng = np.random.default_rng(d)
    for i in range(80):
        pts = rng.normal(size=(int(rng.integers(d + 1, 40)), d))
        if i % 4 == 0:
            pts += rng.normal(size=d) * 2  # origin often outside
        b = rng.normal(size=d)
        lam, support = gc.ray_shoot(pts, b)
        ref = linprog_ray(pts, b)
        if np.isinf(ref):
            assert lam == -np.inf and support.size == 0
            continue
        assert lam == pytest.approx(ref, rel=1e-9, abs=1e-9)
        assert 1 <= support.size <= d
        # The support's hull holds lam * b: check with an independent LP restricted to it.
        assert linprog_ray(pts[support], b) == pytest.approx(lam, rel=1e-9, abs=1e-9)


def test_ray_shoot_square_and_errors():
    sq = np.array([[1.0, 1], [1, -1], [-1, 1], [-1, -1]])
    lam, support = gc.ray_shoot(sq, [2.0, 2.0])
    assert lam == pytest.approx(0.5) and support.tolist() == [0]
    with pytest.raises(ValueError, match="direction"):
        gc.ray_shoot(sq, [0.0, 0.0])
    with pytest.raises(ValueError, match="direction"):
        gc.ray_shoot(sq, [1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="points"):
        gc.ray_shoot([[np.nan, 1.0]], [1.0, 0.0])
