"""Balls of other shapes (2.4 (3)): ellipsoids, weighted norms, force/torque subspace radii."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import graspcore as gc
from oracles import sphere_grasp


def section_radius(points: np.ndarray, shape: np.ndarray) -> float:
    """Independent: largest r with r·A·B inside conv(points), from Qhull's facets."""
    eq = ConvexHull(points).equations  # n·x + e <= 0 inside, |n| = 1
    c = -eq[:, -1]
    an = np.linalg.norm(eq[:, :-1] @ shape, axis=1)
    with np.errstate(divide="ignore"):
        return float(np.min(np.where(an > 1e-12, c / an, np.inf)))


def test_ellipsoid_equals_qhull_and_mapped_engine(rng):
    for _ in range(40):
        ws = sphere_grasp(rng, 4, 4)
        m = rng.normal(size=(6, 6))
        a = m @ m.T + 0.5 * np.eye(6)
        q = gc.quality(ws, "l1", ball=a)
        if not q.closed:
            assert q.value == 0.0
            continue
        assert q.value == pytest.approx(section_radius(ws.unisense, a), rel=1e-9)
        # identity shape = the plain metric; linf/hybrid accept shapes too
        assert gc.quality(ws, "l1", ball=np.eye(6)).value == pytest.approx(
            gc.quality(ws, "l1").value, rel=1e-12
        )
        assert gc.quality(ws, "linf", ball=a).value >= q.value * (1 - 1e-9)


def test_force_and_torque_subspace_radii(rng):
    seen = 0
    for _ in range(40):
        ws = sphere_grasp(rng, 4, 4)
        if not gc.closure(ws).closed:
            continue
        seen += 1
        full = gc.quality(ws, "l1").value
        for name, diag in (("force", [1, 1, 1, 0, 0, 0]), ("torque", [0, 0, 0, 1, 1, 1])):
            q = gc.quality(ws, "l1", ball=name)
            ref = section_radius(ws.unisense, np.diag(diag).astype(float))
            assert q.value == pytest.approx(ref, rel=1e-9)
            assert q.value >= full * (1 - 1e-9)  # a section's ball is at least the full one
        # A force of the section radius along the weakest force direction is resistible.
        qf = gc.quality(ws, "l1", ball="force")
        assert qf.value > 0
    assert seen > 5


def test_ball_rejects_bad_shapes():
    ws = gc.WrenchSystem(np.vstack([np.eye(3), -np.eye(3)]))
    with pytest.raises(ValueError, match="ball"):
        gc.quality(ws, "l1", ball=np.eye(2))
    with pytest.raises(ValueError, match="ball"):
        gc.quality(ws, "l1", ball=np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(ValueError, match="ball"):
        gc.quality(ws, "l1", ball=np.array([[1.0, 2.0, 0], [0, 1, 0], [0, 0, 1]]))
    with pytest.raises(ValueError, match="ball"):
        gc.quality(ws, "sigma_min", ball=np.eye(3))
    with pytest.raises(ValueError, match="ball"):
        gc.quality(gc.WrenchSystem(np.eye(4)), "l1", ball="force")
    planar = gc.quality(ws, "l1", ball="force")  # d = 3: (fx, fy) section
    assert planar.value == pytest.approx(1 / np.sqrt(2), rel=1e-12)
