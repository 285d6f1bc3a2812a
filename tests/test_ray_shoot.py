"""Ray shooting (7.2) against scipy's linprog on the primal (n-variable) LP."""

from __future__ import annotations

import numpy as np
import pytest

import graspcore as gc
from oracles import exact_ray, linprog_ray, slab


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


@pytest.mark.parametrize("d", [2, 3, 6])
def test_ray_shoot_on_flat_point_sets(d):
    """Points spanning a proper subspace: the dual LP's directions orthogonal to it are free,
    and it used to stop on its box there, reporting a missed line (-inf) for rays that hit."""
    rng = np.random.default_rng(10 + d)
    assert gc.ray_shoot([[2.0] + [0.0] * (d - 1), [3.0] + [0.0] * (d - 1)], np.eye(d)[0])[0] == 3
    assert gc.ray_shoot([[2.0] + [0.0] * (d - 1)], np.eye(d)[0])[0] == 2
    hits = 0
    for i in range(120):
        r = int(rng.integers(1, d))  # the points span r < d dimensions
        basis = np.linalg.qr(rng.normal(size=(d, d)))[0][:, :r].T
        pts = rng.normal(size=(int(rng.integers(1, 3 * r + 3)), r)) @ basis
        if i % 3 == 0:
            pts = pts[rng.integers(0, len(pts), size=len(pts) + 2)]  # repeated points
        kind = i % 4
        if kind == 0:
            b = pts[rng.integers(0, len(pts))]  # a point of the set: the line meets the hull
        elif kind == 1:
            b = rng.normal(size=r) @ basis  # in the span
        elif kind == 2:
            b = rng.normal(size=d)  # out of the span: the line meets it at the origin only
        else:
            pts = np.vstack([pts, -pts.sum(axis=0)])  # the origin inside, b out of the span
            b = rng.normal(size=d)
        if not np.any(b):
            continue
        lam, support = gc.ray_shoot(pts, b)
        ref = linprog_ray(pts, b)
        if np.isinf(ref):
            assert lam == -np.inf and support.size == 0
            continue
        hits += 1
        scale = np.abs(pts).max() / np.linalg.norm(b)
        assert lam == pytest.approx(ref, rel=1e-9, abs=1e-9 * scale)
        assert linprog_ray(pts[support], b) == pytest.approx(lam, rel=1e-9, abs=1e-9 * scale)
    assert hits > 60


@pytest.mark.parametrize("d", [2, 3, 6])
def test_ray_shoot_through_thin_hulls(d):
    """Hulls 1e-7 to 1e-3 of their size thick across some direction, rays along them: the
    dual LP's coefficients across the line are that small and its optimum that large; it used
    to miss the optimum (a hull 1e-7 thick, hit at λ = 0.48, read as a missed line, or a
    λ 3e-3 short). λ does not change under a linear map of points and ray, so the oracle
    solves the unflattened set."""
    rng = np.random.default_rng(20 + d)
    hits = 0
    for _ in range(200):
        pts = rng.normal(size=(int(rng.integers(d + 1, 3 * d + 3)), d))
        b = -pts.sum(axis=0)  # along -Σ x_i, as the closure test shoots
        flatten = np.diag(np.r_[np.ones(d - 1), 10.0 ** rng.uniform(-7, -3)])
        flatten = flatten @ np.linalg.qr(rng.normal(size=(d, d)))[0]
        lam, support = gc.ray_shoot(pts @ flatten, b @ flatten)
        ref = linprog_ray(pts, b)
        if np.isinf(ref):
            assert lam == -np.inf
            continue
        hits += 1
        assert lam == pytest.approx(ref, rel=1e-7, abs=1e-9)
        assert linprog_ray(pts[support], b) == pytest.approx(lam, rel=1e-7, abs=1e-9)
    assert hits > 60


@pytest.mark.parametrize("d", [2, 3, 4, 6])
def test_ray_shoot_through_a_point_of_a_thin_hull(d):
    """Rays through one of the points of a hull 1e-8 to 1e-3 of its size thick: where the line
    touches a vertex, both LPs can fail their certificates, and such a line used to read as a
    miss (about 1 in 400). Where the line leaves the hull along its thin direction, λ is only
    determined to about rounding over that thickness; the oracle solves the unflattened set."""
    rng = np.random.default_rng(40 + d)
    for _ in range(400):
        pts = rng.normal(size=(int(rng.integers(d + 1, 3 * d + 3)), d))
        b = pts[rng.integers(0, len(pts))]
        flatten = np.diag(np.r_[np.ones(d - 1), 10.0 ** rng.uniform(-8, -3)])
        flatten = flatten @ np.linalg.qr(rng.normal(size=(d, d)))[0]
        lam, support = gc.ray_shoot(pts @ flatten, b @ flatten)
        assert lam == pytest.approx(linprog_ray(pts, b), rel=1e-5)
        assert len(support) > 0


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


@pytest.mark.parametrize("d", [2, 3])
def test_ray_shoot_on_very_thin_hulls_against_exact_arithmetic(d):
    """Hulls 1e-9 to 1e-6 thin, rays through a point or along a random direction, against λ*
    of the same floats computed exactly: the LP's s had been taken when its dual had lost its
    normalisation and when its weights placed λ·b within 1e-9 of a hull thin along the line,
    but not in it (λ 2.4× too long, and up to 240× on such sets)."""
    rng = np.random.default_rng(60 + d)
    checked = 0
    for i in range(300):
        pts = rng.normal(size=(int(rng.integers(d + 1, 2 * d + 3)), d))
        b = pts[rng.integers(0, len(pts))] if i % 3 == 0 else rng.normal(size=d)
        flatten = np.diag(np.r_[np.ones(d - 1), 10.0 ** rng.uniform(-9, -6)])
        flatten = flatten @ np.linalg.qr(rng.normal(size=(d, d)))[0]
        p, direction = pts @ flatten, b @ flatten
        exact = exact_ray(p, direction)
        lam, _ = gc.ray_shoot(p, direction)
        if exact is None:
            continue  # a line through a vertex that rounding moved off it, or a miss
        checked += 1
        # λ of a hull this thin is determined to ~ε / thickness of the points' scale.
        scale = np.linalg.norm(p, axis=1).max()
        assert abs(lam - float(exact)) * np.linalg.norm(direction) <= 1e-4 * scale
    assert checked > 150


@pytest.mark.parametrize("n", [30, 300, 1000])
def test_ray_shoot_along_a_hull_thin_along_the_line_is_exact(n):
    """The slab of n points, shot along e6: λ* is linear in t, so t = 1 is the oracle. λ* of
    a hull this thin along the line was below the LP's absolute tolerances: ray_shoot
    returned 0 at t = 1e-8 and was 2–16 % short at 1e-7, where linprog is exact."""
    b = np.eye(6)[5]

    def lam(t):
        return gc.ray_shoot(slab(n, t), b)[0]

    unit = lam(1.0)
    assert unit == pytest.approx(linprog_ray(slab(n, 1.0), b), rel=1e-9)
    for t in (1e-4, 1e-7, 1e-8, 1e-10, 1e-13):
        assert lam(t) == pytest.approx(unit * t, rel=1e-12), t
