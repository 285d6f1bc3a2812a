"""Shared generators and checks of the planar tests."""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull

from graspcore._planar_examples import _comb
from graspcore.planar import PlanarGrasp


def star(rng: np.random.Generator, n: int) -> np.ndarray:
    t = np.sort(rng.uniform(0, 2 * np.pi, n))
    r = rng.uniform(0.3, 1.0, n)
    return np.column_stack([r * np.cos(t), r * np.sin(t)])


def convex(rng: np.random.Generator, n: int) -> np.ndarray:
    pts = rng.normal(size=(max(n, 3) * 3, 2))
    h = ConvexHull(pts)
    return pts[h.vertices]


def random_walk(rng: np.random.Generator, n: int) -> np.ndarray:
    """An x-monotone polygon whose upper and lower chains are random walks."""
    k = max(n // 2, 2)
    x = np.cumsum(rng.uniform(0.2, 1.0, k))
    up = 2.0 + np.cumsum(rng.normal(0, 0.7, k))
    lo = up - rng.uniform(0.5, 3.0, k)
    return np.vstack([np.column_stack([x, lo]), np.column_stack([x[::-1], up[::-1]])])


def comb(teeth: int) -> np.ndarray:
    """The embedded comb polygon with ``teeth`` teeth (axis-parallel edges only)."""
    return _comb(teeth)


def rotate(p: np.ndarray, angle: float, shift=(0.0, 0.0)) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return p @ np.array([[c, s], [-s, c]]) + np.asarray(shift)


def split_edges(p: np.ndarray, parts) -> np.ndarray:
    """Splits edge i of ``p`` into ``parts[i]`` collinear edges."""
    out = []
    n = len(p)
    for i in range(n):
        a, b = p[i], p[(i + 1) % n]
        for k in range(parts[i % len(parts)]):
            out.append(a + (b - a) * k / parts[i % len(parts)])
    return np.array(out)


def hull_residual(normals: np.ndarray, metric: str) -> float:
    """Independent residual radius: scipy's hull of the normals (l1) or of the zonotope
    sum_i [0, 1] n_i (linf); the distance from the origin to the nearest facet."""
    if metric == "l1":
        pts = normals
    else:
        pts = np.array([np.array(b) @ normals for b in np.ndindex(2, 2, 2)])
    h = ConvexHull(pts)
    return float(max(0.0, np.min(-h.equations[:, 2])))


def check_grasp(p: np.ndarray, g: PlanarGrasp, feasible=None, center=None) -> None:
    """Contacts on their edges (inside feasible sub-segments), normals inward unit and
    perpendicular to their edges, normal lines concurrent at the centre, rho = formula."""
    assert g.edges is not None and g.rho > 0
    n = len(p)
    scale = float(np.ptp(p, axis=0).max())
    for i, e in enumerate(g.edges):
        a, b = p[e], p[(e + 1) % n]
        d = b - a
        c = g.contacts[i]
        t = float(np.dot(c - a, d) / np.dot(d, d))
        assert 0.0 < t < 1.0
        if feasible is not None:
            assert any(fe == e and t0 - 1e-9 <= t <= t1 + 1e-9 for fe, t0, t1 in feasible)
        off = float(d[0] * (c - a)[1] - d[1] * (c - a)[0]) / np.linalg.norm(d)
        assert abs(off) < 1e-9 * scale
        q = g.normals[i]
        assert abs(np.linalg.norm(q) - 1) < 1e-12
        assert abs(np.dot(q, d)) < 1e-9 * np.linalg.norm(d)
        # Inward: a point slightly along the normal is inside (even-odd ray cast).
        assert _inside(p, c + 1e-6 * scale * q)
        r = g.center - c
        assert abs(q[0] * r[1] - q[1] * r[0]) < 1e-9 * scale
    if center is not None:
        assert np.allclose(g.center, center)
    ang = np.sort(np.mod(np.arctan2(g.normals[:, 1], g.normals[:, 0]), 2 * np.pi))
    gaps = np.diff(np.append(ang, ang[0] + 2 * np.pi))
    amax = gaps.max()
    assert abs(amax - g.alpha_max) < 1e-9
    want = np.cos(amax / 2) if g.metric == "l1" else np.sin(amax)
    assert abs(g.rho - want) < 1e-12
    assert abs(g.rho - hull_residual(g.normals, g.metric)) < 1e-9


def _inside(p: np.ndarray, x: np.ndarray) -> bool:
    q = np.roll(p, -1, axis=0)
    cond = (p[:, 1] > x[1]) != (q[:, 1] > x[1])
    with np.errstate(divide="ignore", invalid="ignore"):
        xs = p[:, 0] + (x[1] - p[:, 1]) * (q[:, 0] - p[:, 0]) / (q[:, 1] - p[:, 1])
    return bool(np.count_nonzero(cond & (x[0] < xs)) % 2)
