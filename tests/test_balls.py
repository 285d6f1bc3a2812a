"""Balls of other shapes (2.4 (3)): ellipsoids, weighted norms, force/torque subspace radii."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import graspcore as gc
from oracles import sphere_grasp


def section_radius(points: np.ndarray, shape: np.ndarray) -> float:
    """Independent: largest r with r·A·B inside conv(points), from Qhull's facets (-inf when
    the origin is beyond a facet parallel to the section)."""
    eq = ConvexHull(points).equations  # n·x + e <= 0 inside, |n| = 1
    c = -eq[:, -1]
    an = np.linalg.norm(eq[:, :-1] @ shape, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        parallel = np.where(c < 0, -np.inf, np.inf)
        return float(np.min(np.where(an > 1e-12, c / an, parallel)))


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


@pytest.mark.parametrize("d", [2, 3, 4])
def test_ill_conditioned_ellipsoids_in_low_dimensions_equal_qhull(rng, d):
    """An invertible A maps G by A⁻¹. nalgebra's `try_inverse` takes cofactors in d <= 4,
    whose error grows as the square of A's condition: with condition 3e4 the radii were up to
    2.9e-6 (d = 3) and 2.3e-9 (d = 4) off, with equal bounds; by LU, 7e-12."""
    worst = 0.0
    for _ in range(60):
        w = rng.normal(size=(int(rng.integers(d + 2, 4 * d)), d)) + 0.3 * rng.normal(size=d)
        u, _ = np.linalg.qr(rng.normal(size=(d, d)))
        lam = 10.0 ** rng.uniform(-4.5, 0.0, size=d)
        lam[0], lam[-1] = 10.0**-4.5, 1.0
        a = u @ np.diag(lam) @ u.T
        a = 0.5 * (a + a.T)
        q = gc.quality(gc.WrenchSystem(w), "l1", ball=a)
        ref = section_radius(w, a)
        if ref <= 1e-9 or not q.closed:
            continue
        worst = max(worst, abs(q.value - ref) / ref)
    assert worst < 1e-10


def test_force_and_torque_subspace_radii(rng):
    """Force/torque sections by the expansion: l1 against Qhull and the enumeration, hybrid
    against Qhull of the Minkowski-sum vertices, l2 above l1; and on a 20-contact grasp that
    the enumeration cannot reach."""
    from test_engine import minkowski_vertices

    seen = 0
    for _ in range(40):
        ws = sphere_grasp(rng, 4, 3 + seen % 2)
        if not gc.closure(ws).closed:
            continue
        seen += 1
        full = gc.quality(ws, "l1").value
        verts = minkowski_vertices(ws, ws.contact)
        for name, diag in (("force", [1, 1, 1, 0, 0, 0]), ("torque", [0, 0, 0, 1, 1, 1])):
            shape = np.diag(diag).astype(float)
            q = gc.quality(ws, "l1", ball=name)
            ref = section_radius(ws.unisense, shape)
            assert q.value == pytest.approx(ref, rel=1e-9)
            brute = gc.quality(ws, "l1", ball=name, method="brute").value
            assert q.value == pytest.approx(brute, rel=1e-9)
            h = gc.quality(ws, "hybrid", ball=name)
            assert h.value == pytest.approx(section_radius(verts, shape), rel=1e-9)
            l2 = gc.quality(ws, "l2", ball=name)
            assert q.value <= l2.value * (1 + 1e-9) and l2.bounds[0] <= l2.value
            assert q.value >= full * (1 - 1e-9)  # a section's ball is at least the full one
        # A force of the section radius along the weakest force direction is resistible.
        qf = gc.quality(ws, "l1", ball="force")
        assert qf.value > 0
    assert seen > 5
    big = sphere_grasp(rng, 20, 16)
    q = gc.quality(big, "l1", ball="force")
    assert q.value == pytest.approx(section_radius(big.unisense, np.diag([1.0] * 3 + [0] * 3)))


def test_section_radii_around_an_offset_do_not_need_closure(rng):
    """Wrenches around (0, 1, 0): not closure, yet G holds balls and sections around it. With
    an offset the value measures the task set, closure or not, whatever the ball (the flat
    sections scored 0 here)."""
    w = np.array([0.0, 1.0, 0.0]) + 0.5 * rng.normal(size=(20, 3)) / np.sqrt(3)
    ws = gc.WrenchSystem(w)
    assert not gc.closure(ws).closed
    offset = np.array([0.0, -1.0, 0.0])
    shapes = {
        "force": np.diag([1.0, 1.0, 0.0]),
        "torque": np.diag([0.0, 0.0, 1.0]),
        "weighted": np.diag([1.0, 2.0, 3.0]),
    }
    for name, shape in shapes.items():
        ball = shape if name == "weighted" else name
        ref = section_radius(w + offset, shape)
        assert ref > 0.1
        for method in ("auto", "brute"):
            q = gc.quality(ws, "l1", offset=offset, ball=ball, method=method)
            assert not q.closed
            assert q.value == pytest.approx(ref, rel=1e-9)


def test_closure_in_a_section_is_the_closure_tests_across_its_boundary(rng):
    """In an ellipsoid the expansion decides closure itself where the origin lies beyond the
    closure band from G's boundary (a Euclidean ball in its first inner polytope, or outside
    G), not by the ellipsoid's radius: closure grasps moved until the origin is delta of the
    scale from their nearest facet, inside and outside, keep the closure test's verdict; and
    a flat G that holds a force disc is not closure and scores 0."""
    flat_ellipsoid = np.diag([1.0, 1.0, 1.0, 0.5, 0.5, 0.0])
    moved = 0
    while moved < 12:
        ws = sphere_grasp(rng, 4, 8)
        q = gc.quality(ws, "l1")
        if not q.closed:
            continue
        moved += 1
        scale = np.abs(ws.unisense).max()
        for delta in (1e-6, 3e-8, 1e-9, 1e-10, 0.0, -1e-9, -3e-8, -1e-6):
            w = ws.unisense - (q.value - delta * scale) * np.asarray(q.direction)
            shifted = gc.WrenchSystem(w)
            closed = gc.closure(shifted).closed
            assert closed == (delta > 1e-9) or abs(delta) <= 1e-9
            for ball, shape in (
                ("force", np.diag([1.0] * 3 + [0.0] * 3)),
                ("torque", np.diag([0.0] * 3 + [1.0] * 3)),
                (flat_ellipsoid, flat_ellipsoid),
            ):
                r = gc.quality(shifted, "l1", ball=ball)
                assert r.closed == closed, (delta, r)
                if closed:  # a radius within 1e-10 of the scale is 0
                    ref = section_radius(w, shape)
                    assert r.value == pytest.approx(ref, rel=1e-6, abs=1e-9 * scale)
                else:
                    assert r.value == 0.0 and r.signed <= 0.0
    disc = gc.WrenchSystem(np.vstack([np.eye(6)[:5], -np.eye(6)[:5]]))
    assert not gc.closure(disc).closed
    for method in ("auto", "brute"):
        r = gc.quality(disc, "l1", ball="force", method=method)
        assert not r.closed and r.value == 0.0


def test_a_section_outside_g_scores_zero_with_every_method():
    """The reference enumeration let a facet parallel to the section (|A n| = 0) put no limit
    on r even with the task beyond it, and took one side of a flat G for a facet: both scored
    a task outside G positive (and a flat zonotope's `signed` 0)."""
    cube = np.array(list(itertools.product([-1.0, 1.0], repeat=3)))
    triangle = np.array(
        [
            [0.11389588, -0.16673134, -0.27869013],
            [0.11389588, -0.16673134, -0.27869013],
            [0.07463564, 0.09291599, -2.35821734],
            [0.52714146, -0.32915493, -0.28922846],
        ]
    )
    cases = [
        # beyond the facet x = 1 of the cube, and of the zonotope [0, 1]^3 of the axes
        (cube, "l1", np.array([2.0, 0.0, 0.0]), "torque", -1.0),
        (np.eye(3), "linf", np.array([2.0, 0.5, 0.5]), "torque", -1.0),
        (triangle, "l1", np.array([0.04583881, -0.63875176, 0.55395834]), "force", None),
        # a flat zonotope in z = 0, the task 1 above it
        (
            np.array([[1.0, 0, 0], [0, 1, 0], [1, 1, 0]]),
            "linf",
            np.array([0.5, 0.5, 1]),
            "force",
            -1.0,
        ),
    ]
    for w, metric, t, ball, signed in cases:
        ws = gc.WrenchSystem(w)
        for method in ("auto", "brute"):
            q = gc.quality(ws, metric, task=t[None], ball=ball, method=method)
            assert q.value == 0.0 and q.signed < 0.0, (method, metric, q)
            if signed is not None:
                assert q.signed == pytest.approx(signed, rel=1e-9)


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
    # r(c·A) = r(A) / c: an ellipsoid of 5e-324 leaves a radius beyond f64 (it scored inf);
    # one of 1e-300 a finite one.
    exact = 1 / np.sqrt(3)
    assert gc.quality(ws, "l1", ball=1e-300 * np.eye(3)).value == pytest.approx(exact * 1e300)
    for score in (
        lambda a: gc.quality(ws, "l1", ball=a),
        lambda a: gc.quality_batch(ws.unisense[None], "l1", ball=a),
        lambda a: gc.exact_cone_quality([[1.0, 0], [-1.0, 0]], [[-1.0, 0], [1.0, 0]], ball=a),
    ):
        with pytest.raises(ValueError, match="ball: is so small that the radius in it exceeds"):
            score(5e-324 * np.eye(3))
        # Entries of 1e308 (finite eigenvalues would not be) were called "so small" too.
        with pytest.raises(ValueError, match="^ball: its eigenvalues overflow"):
            score(1e308 * np.ones((3, 3)))


def norm_ball_radius(points: np.ndarray, dual: int | float) -> float:
    """Independent: largest r with r·B_p inside conv(points) from Qhull's facets, where
    h_B(n) = |n|_dual (``dual=1`` for the cube, ``np.inf`` for the cross-polytope)."""
    eq = ConvexHull(points).equations
    return float(np.min(-eq[:, -1] / np.linalg.norm(eq[:, :-1], ord=dual, axis=1)))


def test_box_and_cross_balls_equal_qhull(rng):
    from test_engine import minkowski_vertices

    seen = 0
    for _ in range(25):
        ws = sphere_grasp(rng, 4, int(rng.integers(3, 5)))
        if not gc.closure(ws).closed:
            assert gc.quality(ws, "l1", ball="box").value == 0.0
            continue
        seen += 1
        for ball, dual in (("box", 1), ("cross", np.inf)):
            q = gc.quality(ws, "l1", ball=ball)
            assert q.value == pytest.approx(norm_ball_radius(ws.unisense, dual), rel=1e-9)
            h = gc.quality(ws, "hybrid", ball=ball)
            ref = norm_ball_radius(minkowski_vertices(ws, ws.contact), dual)
            assert h.value == pytest.approx(ref, rel=1e-9)
        # the cube r·[-1,1]^6 has its 64 vertices in G: ray shooting reaches past each
        r_box = gc.quality(ws, "l1", ball="box").value
        signs = np.array(np.meshgrid(*[[-1.0, 1.0]] * 6)).reshape(6, -1).T
        lam = [gc.ray_shoot(ws.unisense, s)[0] for s in signs]
        assert min(lam) == pytest.approx(r_box, rel=1e-9)
        # B_1 ⊆ B_2 ⊆ B_∞ with the same r: r_cross >= r_l2 >= r_box
        l2 = gc.quality(ws, "l1").value
        r_cross = gc.quality(ws, "l1", ball="cross").value
        assert r_cross >= l2 * (1 - 1e-12) and l2 >= r_box * (1 - 1e-12)
    assert seen > 5
    with pytest.raises(ValueError, match="ball"):
        gc.quality(ws, "sigma_min", ball="box")


def test_p_norm_balls_equal_qhull(rng):
    """The unit ball of the p-norm (h_B(n) = |n|_q, 1/p + 1/q = 1), and its limits."""
    seen = 0
    for _ in range(25):
        ws = sphere_grasp(rng, 4, 4)
        if not gc.closure(ws).closed:
            continue
        seen += 1
        for p in (1.5, 3.0, 7.0):
            q = p / (p - 1)
            r = gc.quality(ws, "l1", ball=p).value
            assert r == pytest.approx(norm_ball_radius(ws.unisense, q), rel=1e-9)
            lin = gc.quality(ws, "linf", ball=p)
            assert lin.value >= r * (1 - 1e-9)
        assert gc.quality(ws, "l1", ball=1).value == gc.quality(ws, "l1", ball="cross").value
        assert gc.quality(ws, "l1", ball=np.inf).value == gc.quality(ws, "l1", ball="box").value
        assert gc.quality(ws, "l1", ball=2).value == gc.quality(ws, "l1").value
    assert seen > 5
    with pytest.raises(ValueError, match="ball"):
        gc.quality(ws, "l1", ball=0.5)


def zonotope_distance(w: np.ndarray, t: np.ndarray) -> float:
    """Independent: the Euclidean distance from t to the zonotope sum of [0, w_i], by bounded
    least squares (scipy's BVLS, an exact active-set method)."""
    from scipy.optimize import lsq_linear

    fit = lsq_linear(w.T, t, bounds=(0.0, 1.0), method="bvls", tol=1e-15)
    return float(np.linalg.norm(w.T @ fit.x - t))


def test_signed_is_the_euclidean_distance_whatever_the_ball(rng):
    """API: an open grasp's `signed` is minus the distance from the origin to G, a task outside
    G's minus its largest distance. An invertible ellipsoid reported the distance in its own
    coordinates (-0.49 for -1.39 here), and the reference enumeration with a force or torque
    section a ratio of its facets' offsets."""
    w = rng.normal(size=(20, 6)) + np.array([3.0, 0, 0, 0, 0, 0])
    ws = gc.WrenchSystem(w)
    assert not gc.closure(ws).closed
    m = rng.normal(size=(6, 6))
    balls = [np.diag([4.0, 1, 1, 1, 1, 1]), m @ m.T + 0.1 * np.eye(6), "force", "torque"]
    balls += ["box", "cross", 3.0]
    task = np.array([[8.0, 0, 0, 0, 0, 0], [0, 0, 0, 5.0, 0, 0]])
    linf_ref = -max(zonotope_distance(w, t) for t in task)
    assert linf_ref < -0.1
    cases = [("l1", None), ("l1", task), ("linf", task), ("hybrid", task), ("l2", task)]
    for metric, t in cases:
        plain = gc.quality(ws, metric, task=t).signed
        assert plain < -0.1, (metric, plain)
        if metric in ("linf", "hybrid"):  # one group per wrench: hybrid's set is linf's
            assert plain == pytest.approx(linf_ref, rel=1e-9)
        methods = ("auto", "brute") if metric in ("l1", "linf") else ("auto",)
        for ball, method in itertools.product(balls, methods):
            q = gc.quality(ws, metric, task=t, ball=ball, method=method)
            assert q.value == 0.0 and not q.closed
            assert q.signed == pytest.approx(plain, rel=1e-9), (metric, ball, method)
