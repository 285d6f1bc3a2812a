"""The exact reference metrics against independent oracles (Qhull, analytic polytopes)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy.optimize import lsq_linear, nnls
from scipy.spatial import ConvexHull

import graspcore as gc
from oracles import hull_radius, sphere_grasp


def hull_points(ws: gc.WrenchSystem) -> np.ndarray:
    return np.concatenate([ws.bisense, -ws.bisense, ws.unisense])


def _random_systems(seed: int):
    rng = np.random.default_rng(seed)
    cases = []
    for _ in range(60):  # Gaussian sets, d = 3 and 6, with and without bisense
        d = int(rng.choice([3, 6]))
        n = int(rng.integers(d + 1, 15 if d == 6 else 25))
        k = int(rng.integers(0, 3))
        cases.append(
            gc.WrenchSystem(rng.normal(size=(n, d)), rng.normal(size=(k, d)) if k else None)
        )
    for _ in range(70):  # friction-cone grasps on a sphere, spatial and planar
        planar = bool(rng.random() < 0.4)
        m = int(rng.integers(2, 5))
        edges = int(rng.integers(3, 6)) if not planar else 2
        ws = sphere_grasp(
            rng, m if planar else min(m, 4), edges, mu=float(rng.uniform(0.2, 1)), planar=planar
        )
        if not planar and len(ws) > 16:
            ws = gc.WrenchSystem(ws.unisense[:16])
        cases.append(ws)
    for _ in range(70):  # bisense mixes: sticky contacts plus unisense wrenches
        d = int(rng.choice([3, 6]))
        k = int(rng.integers(1, d))
        n = int(rng.integers(2, 10))
        cases.append(gc.WrenchSystem(rng.normal(size=(n, d)), rng.normal(size=(k, d))))
    return cases


@pytest.mark.parametrize("seed", [0, 1])
def test_l1_equals_qhull(seed):
    cases = _random_systems(seed)
    assert len(cases) >= 200
    closed = 0
    for ws in cases:
        q = gc.quality(ws, "l1", method="brute")
        ref = hull_radius(hull_points(ws))
        assert q.value == pytest.approx(ref, rel=1e-9, abs=1e-12), ws
        assert q.closed == (ref > 1e-12)
        closed += q.closed
        if q.closed:
            # The limiting facet: its normal's support equals the radius.
            h = np.max(hull_points(ws) @ q.direction)
            assert h == pytest.approx(q.value, rel=1e-9)
            assert q.bounds == (q.value, q.value)
            assert q.signed == q.value
    assert closed > 40  # the families really exercise the closed case


def test_l1_signed_is_minus_distance_when_open(rng):
    # A set strictly to one side of the origin: signed = -distance to the hull.
    pts = rng.normal(size=(12, 3)) * 0.2 + np.array([2.0, 0.0, 0.0])
    q = gc.quality(gc.WrenchSystem(pts), "l1")
    assert q.value == 0.0 and not q.closed
    from scipy.optimize import minimize

    n = len(pts)
    res = minimize(
        lambda lam: float(np.sum((lam @ pts) ** 2)),
        np.full(n, 1.0 / n),
        jac=lambda lam: 2 * pts @ (lam @ pts),
        method="SLSQP",
        bounds=[(0, 1)] * n,
        constraints=[{"type": "eq", "fun": lambda lam: lam.sum() - 1}],
        options={"ftol": 1e-15, "maxiter": 1000},
    )
    assert q.signed == pytest.approx(-np.sqrt(res.fun), rel=1e-6)
    assert q.signed < 0


@pytest.mark.parametrize("d", [2, 3, 4, 5, 6])
def test_cross_polytope(d):
    pts = np.vstack([np.eye(d), -np.eye(d)])
    assert gc.residual_radius(pts) == pytest.approx(1 / np.sqrt(d), rel=1e-12)
    # The same set as bisense unit vectors.
    q = gc.quality(gc.WrenchSystem(np.zeros((0, d)), np.eye(d)), "l1")
    assert q.value == pytest.approx(1 / np.sqrt(d), rel=1e-12)


def regular_simplex(d: int) -> np.ndarray:
    e = np.eye(d + 1)
    c = e - e.mean(axis=0)
    # Orthonormal basis of the hyperplane sum(x) = 0.
    q, _ = np.linalg.qr(c.T)
    v = c @ q[:, :d]
    return v / np.linalg.norm(v, axis=1, keepdims=True)


@pytest.mark.parametrize("d", [2, 3, 4, 5, 6])
def test_regular_simplex(d):
    assert gc.residual_radius(regular_simplex(d)) == pytest.approx(1 / d, rel=1e-12)


@pytest.mark.parametrize("d", [13, 14])
def test_auto_enumerates_above_the_expansions_dimensions(d):
    """`"auto"` is the fastest exact engine: above dimension 12, where the expansion stops,
    the enumeration (it raised ValueError). Interior points do not move the simplex's radius;
    the bisense axes' zonotope is the cube [-1, 1]^d."""
    inside = 0.5 * np.random.default_rng(d).uniform(-1, 1, size=(5, d)) / d
    simplex = np.vstack([regular_simplex(d), inside])
    assert gc.residual_radius(simplex) == pytest.approx(1 / d, rel=1e-12)
    q = gc.quality(gc.WrenchSystem(simplex), "l1")
    assert q.closed and q.value == pytest.approx(1 / d, rel=1e-12)
    assert q.bounds == (q.value, q.value) and len(q.support) == d
    cube = gc.quality(gc.WrenchSystem(np.zeros((0, d)), np.eye(d)), "linf")
    assert cube.closed and cube.value == pytest.approx(1.0, rel=1e-12)
    values = gc.quality_batch(simplex[None].repeat(3, axis=0), workers=2)
    assert values == pytest.approx([1 / d] * 3, rel=1e-12)


def test_degenerate_sets_give_zero():
    flat = np.array([[1.0, 0, 0], [0, 1.0, 0], [-1.0, -1.0, 0], [0.5, 0.5, 0]])
    q = gc.quality(gc.WrenchSystem(flat), "l1")
    assert q.value == 0.0 and not q.closed and q.signed == 0.0
    # Repeated points and many points on one facet are normal input.
    cube = np.array(list(itertools.product([-1.0, 1.0], repeat=3)))
    face = np.column_stack([np.linspace(-1, 1, 7), np.zeros(7), np.ones(7)])
    pts = np.vstack([cube, cube, face])
    assert gc.residual_radius(pts) == pytest.approx(1.0, rel=1e-12)
    assert gc.residual_radius(np.zeros((5, 3))) == 0.0
    assert gc.residual_radius(np.ones((1, 4))) == 0.0


def zonotope_vertices(uni: np.ndarray, bi: np.ndarray) -> np.ndarray:
    gens = [(np.zeros_like(u), u) for u in uni] + [(-b, b) for b in bi]
    return np.array([sum(c) for c in itertools.product(*gens)])


@pytest.mark.parametrize("seed", range(4))
def test_linf_equals_hull_of_zonotope_vertices(seed):
    rng = np.random.default_rng(100 + seed)
    for _ in range(15):
        d = int(rng.choice([2, 3, 4]))
        n = int(rng.integers(d + 1, 9))
        k = int(rng.integers(0, 2))
        uni = rng.normal(size=(n, d))
        bi = rng.normal(size=(k, d))
        ws = gc.WrenchSystem(uni, bi if k else None)
        q = gc.quality(ws, "linf")
        assert q.value == pytest.approx(
            hull_radius(zonotope_vertices(uni, bi)), rel=1e-9, abs=1e-12
        )


def test_linf_cube_and_chain(rng):
    d = 4
    q = gc.quality(gc.WrenchSystem(np.zeros((0, d)), np.eye(d)), "linf")
    assert q.value == pytest.approx(1.0)
    for _ in range(30):
        ws = gc.WrenchSystem(rng.normal(size=(9, 3)))
        r1, rinf = gc.quality(ws, "l1").value, gc.quality(ws, "linf").value
        assert r1 <= rinf * (1 + 1e-12) + 1e-15
        assert rinf <= len(ws) * r1 * (1 + 1e-12) + 1e-15


def test_sigma_min_equals_numpy_svd(rng):
    seen = 0
    for _ in range(60):
        d = int(rng.choice([3, 6]))
        ws = gc.WrenchSystem(
            rng.normal(size=(int(rng.integers(d + 1, 3 * d)), d)),
            rng.normal(size=(1, d)) if rng.random() < 0.3 else None,
        )
        q = gc.quality(ws, "sigma_min")
        sv = np.linalg.svd(ws.grip_matrix(), compute_uv=False)
        if q.closed:
            seen += 1
            assert q.value == pytest.approx(sv.min(), rel=1e-10)
            # direction is the weakest left singular vector: |W^T u| = sigma_min
            assert np.linalg.norm(ws.grip_matrix().T @ q.direction) == pytest.approx(
                sv.min(), rel=1e-8
            )
        else:
            assert q.value == 0.0
        assert q.closed == gc.closure(ws).closed
    assert seen > 10


def test_mu_con_equals_l1_under_the_screw_swap(rng):
    """2.5: the virtual-coefficient metric mu_con equals the l1 radius, because w ⊙ t is the dot
    product after the orthogonal force/torque swap, which preserves the residual radius."""
    for _ in range(10):
        uni = rng.normal(size=(10, 6))
        swapped = np.concatenate([uni[:, 3:], uni[:, :3]], axis=1)
        assert gc.residual_radius(uni) == pytest.approx(gc.residual_radius(swapped), rel=1e-12)


def test_offset_is_the_ball_around_minus_w(rng):
    for _ in range(20):
        pts = rng.normal(size=(12, 3))
        ws = gc.WrenchSystem(pts)
        w = rng.normal(size=3) * 0.1
        q = gc.quality(ws, "l1", offset=w)
        # Largest ball at -w inside conv(P) = residual radius of conv(P + w).
        assert q.value == pytest.approx(hull_radius(pts + w), rel=1e-9, abs=1e-12)
        assert q.closed == gc.closure(ws).closed


def _hull_distance(points: np.ndarray, t: np.ndarray) -> float:
    """Independent: the distance from t to conv(points), by non-negative least squares with
    the weights' sum held to 1 by a heavy row."""
    heavy = 1e6
    a = np.vstack([points.T, heavy * np.ones(len(points))])
    weights, _ = nnls(a, np.append(t, heavy))
    return float(np.linalg.norm(points.T @ weights - t))


def _zonotope_distance(w: np.ndarray, t: np.ndarray) -> float:
    """Independent: the distance from t to the zonotope sum of [0, w_i], by bounded least
    squares."""
    f = lsq_linear(w.T, t, bounds=(0.0, 1.0), tol=1e-14).x
    return float(np.linalg.norm(w.T @ f - t))


def test_a_task_outside_g_is_minus_its_farthest_distance(rng):
    # signed = min_u (h_G(u) - h_T(u)) = -max_t dist(t, G) for a task set that leaves G. The
    # reference enumeration reported the smallest facet margin instead, which is smaller in
    # magnitude when the nearest point of G is on a lower face, and 0 for a flat zonotope.
    lower_faces = 0
    for i in range(45):
        pts = rng.normal(size=(8, 3))
        flat = i % 3 == 0  # G in a plane: no facets at all
        if flat:
            pts[:, 2] = 0.0
        ws = gc.WrenchSystem(pts)
        task = rng.normal(size=(2, 3)) * 3.0
        for metric, distance in (("l1", _hull_distance), ("linf", _zonotope_distance)):
            want = -max(distance(pts, t) for t in task)
            if want > -1e-3:
                continue
            for method in ("auto", "brute"):
                q = gc.quality(ws, metric, task=task, method=method)
                assert q.value == 0.0
                assert q.signed == pytest.approx(want, rel=1e-7)
            if metric == "l1" and not flat:
                eq = ConvexHull(pts).equations
                margin = np.min(-eq[:, -1] - np.max(task @ eq[:, :-1].T, axis=0))
                lower_faces += margin > want * (1 - 1e-6)
    assert lower_faces > 5


def test_task_set_margin(rng):
    for _ in range(20):
        pts = rng.normal(size=(12, 3))
        ws = gc.WrenchSystem(pts)
        task = rng.normal(size=(3, 3)) * 0.05
        q = gc.quality(ws, "l1", task=task)
        ref = min(hull_radius(pts - t) for t in task)
        assert q.value == pytest.approx(ref, rel=1e-9, abs=1e-12)
        zero = gc.quality(ws, "l1", task=np.zeros((1, 3)))
        assert zero.value == pytest.approx(gc.quality(ws, "l1").value, rel=1e-12)
        qi = gc.quality(ws, "linf", task=task)
        ref_inf = min(hull_radius(zonotope_vertices(pts, np.zeros((0, 3))) - t) for t in task)
        assert qi.value == pytest.approx(ref_inf, rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("method", ["auto", "expand", "brute"])
def test_an_open_grasp_on_the_boundary_points_its_direction_off_the_set(method):
    """An open grasp whose origin lies on G (signed 0): its direction is one along which G's
    support is at most 0, and `support` the wrenches on that face. The expansion reported
    e_1, whatever the set, where Wolfe's nearest point (the origin) tells no direction."""
    edge = gc.WrenchSystem([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0]])
    sticky = gc.WrenchSystem([[0.0, 1.0]], bisense=[[1.0, 0.0]])
    for ws, face in ((edge, [0, 1]), (sticky, [0])):  # the sticky face: ±(1, 0), wrench 0
        q = gc.quality(ws, "l1", method=method)
        assert not q.closed and q.signed == 0.0
        assert q.direction == pytest.approx([0.0, -1.0], abs=1e-12)
        assert (ws.unisense @ q.direction).max() <= 1e-12
        assert np.abs(ws.bisense @ q.direction).max(initial=0.0) <= 1e-12
        assert list(q.support) == face
    # A slab 1e-11 thin: its thin axis, whose support is ~1e-11, not a wide one.
    w = np.random.default_rng(0).normal(size=(10, 3)) * [1.0, 1.0, 1e-11]
    q = gc.quality(gc.WrenchSystem(w), "l1", method=method)
    assert q.value == 0.0 and (w @ q.direction).max() <= 1e-10


def test_a_hybrid_support_is_the_wrenches_on_each_groups_face():
    """The face of the sum of the groups' conv({0} ∪ group) along the direction is the sum of
    the groups' faces: in each group the wrenches at its support (or at 0 with the origin).
    It listed the wrenches orthogonal to the direction, a zonotope's rule."""
    u = np.array([[1, -1], [-1, -2], [-1, 2], [0, 2], [2, 1], [1, 2]], dtype=float)
    contact = np.array([0, 1, 2, 1, 0, 0])
    ws = gc.WrenchSystem(u, contact=contact)
    q = gc.quality(ws, "hybrid")
    assert q.value == pytest.approx(3 / 5**0.5, rel=1e-12)
    assert list(q.support) == [0, 1, 4]
    rng = np.random.default_rng(5)
    for _ in range(60):
        w = rng.integers(-3, 4, size=(7, 2)).astype(float)
        groups = rng.integers(0, 3, size=7)
        q = gc.quality(gc.WrenchSystem(w), "hybrid", groups=groups)
        if not q.closed:
            continue
        reach = w @ q.direction
        top = {g: max(0.0, reach[groups == g].max()) for g in set(groups)}
        face = [i for i in range(7) if reach[i] >= top[groups[i]] - 1e-9]
        assert list(q.support) == face
        assert sum(top.values()) == pytest.approx(q.value, rel=1e-12)


@pytest.mark.parametrize("t", [2.0e-10, 3.4e-10, 1e-9])
def test_a_small_radius_about_an_offset_is_measured_as_the_enumeration_measures_it(t):
    """A ball about a centre 3.4e-10 inside the octahedron's facet (radius t/√3, above the
    tolerance of 1e-10 of the largest wrench norm): the expansion took its tolerance from
    max|w| + |centre|, twice that, and zeroed radii the enumeration measures."""
    ws = gc.WrenchSystem(np.vstack([np.eye(3), -np.eye(3)]))
    centre = np.array([1 - t, 0.0, 0.0])
    exact = gc.quality(ws, "l1", offset=-centre, method="brute").value
    assert exact == pytest.approx(t / 3**0.5, rel=1e-5)
    for method in ("auto", "expand"):
        assert gc.quality(ws, "l1", offset=-centre, method=method).value == pytest.approx(
            exact, rel=1e-6
        )
