"""The fast engine (method="auto"/"expand") against the references: the paper's enumeration,
Qhull, and Qhull of explicit Minkowski-sum vertices; smooth sets against their brackets."""

from __future__ import annotations

import itertools
import pathlib
import warnings

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import graspcore as gc
from graspcore.screw import wrench_on_twist
from oracles import (
    exact_hybrid_radius,
    exact_linf_radius,
    exact_residual_radius,
    hull_radius,
    lp_closure,
    near_closure_boundary,
    slab,
    sphere_grasp,
)


def hull_points(ws: gc.WrenchSystem) -> np.ndarray:
    return np.concatenate([ws.bisense, -ws.bisense, ws.unisense])


def engine_cases(seed: int, count: int):
    """Random and degenerate wrench systems of every family the issue names."""
    rng = np.random.default_rng(seed)
    for i in range(count):
        kind = i % 8
        scale = float(10.0 ** rng.uniform(-6, 6))
        if kind == 0:  # spatial friction-cone grasps, 3-6 contacts x 4-16 edges
            ws = sphere_grasp(
                rng,
                int(rng.integers(3, 7)),
                int(rng.integers(4, 17)),
                mu=float(rng.uniform(0.1, 1.0)),
            )
        elif kind == 1:  # planar friction grasps with many contacts
            ws = sphere_grasp(
                rng, int(rng.integers(3, 21)), 2, mu=float(rng.uniform(0.1, 1)), planar=True
            )
        elif kind == 2:  # Gaussian sets
            d = int(rng.choice([2, 3, 4, 6]))
            ws = gc.WrenchSystem(rng.normal(size=(int(rng.integers(d + 1, 40)), d)))
        elif kind == 3:  # bisense mixes
            d = int(rng.choice([3, 6]))
            ws = gc.WrenchSystem(
                rng.normal(size=(int(rng.integers(2, 20)), d)),
                rng.normal(size=(int(rng.integers(1, d)), d)),
            )
        elif kind == 4:  # flat sets: everything in a hyperplane through the origin
            d = int(rng.choice([3, 6]))
            w = rng.normal(size=(int(rng.integers(d + 1, 30)), d))
            w[:, -1] = 0.0
            ws = gc.WrenchSystem(w @ np.linalg.qr(rng.normal(size=(d, d)))[0])
        elif kind == 5:  # repeated points
            d = int(rng.choice([3, 6]))
            w = rng.normal(size=(int(rng.integers(d + 1, 15)), d))
            ws = gc.WrenchSystem(np.vstack([w, w, w[:3]]))
        elif kind == 6:  # nearly flat sets
            d = 3
            w = rng.normal(size=(20, d))
            w[:, 2] *= 1e-7
            ws = gc.WrenchSystem(w)
        else:  # one-sided sets (not closure)
            d = int(rng.choice([3, 6]))
            w = rng.normal(size=(int(rng.integers(d, 20)), d))
            w[:, 0] = np.abs(w[:, 0]) + 0.1
            ws = gc.WrenchSystem(w)
        yield gc.WrenchSystem(
            ws.unisense * scale, ws.bisense * scale if len(ws.bisense) else None, ws.contact
        )


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_l1_expand_equals_qhull(seed):
    for ws in engine_cases(seed, 260):
        q = gc.quality(ws, "l1", method="expand")
        ref = hull_radius(hull_points(ws))
        scale = np.abs(hull_points(ws)).max()
        if ref <= 1e-9 * scale:  # on the boundary within Qhull's own precision
            assert q.value <= 1e-8 * scale
            continue
        assert q.value == pytest.approx(ref, rel=1e-9), ws
        assert q.closed and q.bounds == (q.value, q.value)
        assert np.max(hull_points(ws) @ q.direction) == pytest.approx(q.value, rel=1e-9)


@pytest.mark.parametrize("seed", [10, 11, 12, 13])
def test_l1_and_linf_expand_equal_brute(seed):
    for ws in engine_cases(seed, 260):
        if hull_points(ws).shape[0] > 24 and ws.dim == 6:
            continue  # the O(N^7) reference would take too long
        for metric in ("l1", "linf"):
            try:
                ref = gc.quality(ws, metric, method="brute")
            except ValueError:
                continue
            q = gc.quality(ws, metric)
            # Relative to the feasible set's scale (DESIGN.md, "Numerics"): for a zonotope, the
            # sum of its generators' norms.
            set_scale = (
                ws_scale(ws)
                if metric == "l1"
                else float(np.linalg.norm(hull_points(ws), axis=1).sum())
            )
            assert q.value == pytest.approx(ref.value, rel=1e-9, abs=1e-9 * set_scale)
            assert q.closed == ref.closed or ref.value <= 1e-9 * ws_scale(ws)
            if not q.closed and metric == "l1":
                assert q.signed == pytest.approx(ref.signed, rel=1e-6, abs=1e-12 * ws_scale(ws))


def ws_scale(ws):
    return max(1e-300, float(np.abs(hull_points(ws)).max(initial=0)))


def minkowski_vertices(ws: gc.WrenchSystem, groups) -> np.ndarray:
    """A superset of G_hyb's vertices: the sums of one point (or the origin) per group, group
    by group, a partial sum of more than 1000 cut to its hull's vertices by Qhull."""
    labels = np.unique(groups)
    allw = np.concatenate([ws.bisense, ws.unisense])
    k = len(ws.bisense)
    sums = np.zeros((1, ws.dim))
    for g in labels:
        members = [i for i in range(len(allw)) if groups[i] == g]
        pts = [np.zeros(ws.dim)]
        for i in members:
            pts.append(allw[i])
            if i < k:
                pts.append(-allw[i])
        sums = (sums[:, None, :] + np.array(pts)[None, :, :]).reshape(-1, ws.dim)
        if len(sums) > 1000:
            spread = np.linalg.svd(sums - sums.mean(axis=0), compute_uv=False)
            if spread[-1] > 1e-9 * spread[0]:
                sums = sums[ConvexHull(sums).vertices]
    return sums


@pytest.mark.parametrize("seed", range(4))
def test_hybrid_equals_qhull_of_minkowski_sum(seed):
    rng = np.random.default_rng(300 + seed)
    for _ in range(30):
        if rng.random() < 0.5:
            ws = sphere_grasp(rng, int(rng.integers(3, 5)), int(rng.integers(3, 5)))
        else:
            ws = sphere_grasp(rng, int(rng.integers(3, 7)), 2, planar=True)
        q = gc.quality(ws, "hybrid")  # groups default to ws.contact: per-finger limits
        ref = hull_radius(minkowski_vertices(ws, ws.contact))
        assert q.value == pytest.approx(ref, rel=1e-9, abs=1e-12)


def test_large_friction_grasps_equal_their_references():
    """The issue's larger spatial friction grasps, scaled 1e-6 to 1e6: ``l1`` of 7 to 20
    contacts with 4- to 16-edge cones against Qhull, ``linf`` of 7 and 8 contacts against the
    reference enumeration (C(40, 5) hyperplanes), and ``hybrid`` per contact of 5 and 6
    contacts against Qhull of the Minkowski sum's vertices."""
    rng = np.random.default_rng(2026)

    def grasp(m, edges):
        ws = sphere_grasp(rng, m, edges, mu=float(rng.uniform(0.2, 1.0)))
        return gc.WrenchSystem(ws.unisense * 10.0 ** rng.uniform(-6, 6), None, ws.contact)

    for m, edges in [(7, 4), (10, 8), (12, 12), (15, 6), (8, 16), (20, 16)]:
        ws = grasp(m, edges)
        ref = hull_radius(ws.unisense)
        assert gc.quality(ws, "l1").value == pytest.approx(ref, rel=1e-9), (m, edges)
    for m, edges in [(7, 4), (8, 5)]:
        ws = grasp(m, edges)
        ref = gc.quality(ws, "linf", method="brute").value
        assert gc.quality(ws, "linf").value == pytest.approx(ref, rel=1e-9), (m, edges)
    for m, edges in [(5, 3), (6, 3)]:
        ws = grasp(m, edges)
        ref = hull_radius(minkowski_vertices(ws, ws.contact))
        assert gc.quality(ws, "hybrid").value == pytest.approx(ref, rel=1e-9), (m, edges)


def test_hybrid_groups_interpolate_between_l1_and_linf(rng):
    for _ in range(40):
        ws = gc.WrenchSystem(rng.normal(size=(8, 3)))
        singletons = gc.quality(ws, "hybrid", groups=np.arange(8)).value
        assert singletons == pytest.approx(gc.quality(ws, "linf").value, rel=1e-9, abs=1e-12)
        one = gc.quality(ws, "hybrid", groups=np.zeros(8, dtype=int)).value
        with_origin = hull_radius(np.vstack([ws.unisense, np.zeros(3)]))
        assert one == pytest.approx(with_origin, rel=1e-9, abs=1e-12)
        # Group labels are names, not positions.
        big = gc.quality(ws, "hybrid", groups=10**12 + np.arange(8) // 2).value
        pairs = gc.quality(ws, "hybrid", groups=np.arange(8) // 2).value
        assert big == pairs


def test_a_zonotope_of_few_generators_in_high_dimension_is_exact(rng):
    """From d = 8 a zonotope of few generators has facets of 2^(d-1) vertices, which the
    expansion triangulates: 12 generators [I; -1/sqrt(11)] in R^11 stopped at the facet limit
    after 3 s with (0.28, 0.80) around 1/sqrt(11) (warned). `auto` enumerates such a
    zonotope's hyperplanes instead (`hybrid` with a group per wrench too: the same set), also
    in other balls and about an offset; a grasp of many wrenches keeps the expansion."""
    for d in (11, 12):
        simplex = gc.WrenchSystem(np.vstack([np.eye(d), -np.ones(d) / np.sqrt(d)]))
        for metric in ("linf", "hybrid"):
            with warnings.catch_warnings():
                warnings.simplefilter("error", gc.InexactWarning)
                q = gc.quality(simplex, metric)
            assert q.bounds[0] == q.bounds[1] == pytest.approx(1 / np.sqrt(d), rel=1e-12)
    closed = 0
    for i in range(12):
        d = int(rng.integers(8, 12))
        ws = gc.WrenchSystem(rng.normal(size=(d + 6, d)), rng.normal(size=(1, d)))
        kw = [{}, dict(ball="cross"), dict(offset=0.01 * rng.normal(size=d))][i % 3]
        reference = gc.quality(ws, "linf", method="brute", **kw)
        auto = gc.quality(ws, "linf", **kw)
        # The enumeration's own result; an open grasp without an offset is 0 by the expansion.
        assert (
            auto == reference
            if reference.closed or kw.get("offset") is not None
            else (auto.value == reference.value == 0.0)
        )
        assert gc.quality(ws, "hybrid", **kw).value == reference.value
        pairs = np.arange(len(ws)) // 2  # groups of two: not a zonotope, the expansion
        assert gc.quality(ws, "hybrid", groups=pairs, **kw).value <= reference.value * (1 + 1e-9)
        closed += reference.closed
    assert closed >= 3
    # Beyond the budget the expansion runs first; where it stops short (the 12-cube, at its
    # facet limit after ~4 s, at (0.98, 1.0) before) the enumeration follows.
    cube = gc.WrenchSystem(np.vstack([np.eye(12), -np.eye(12)]))
    with warnings.catch_warnings():
        warnings.simplefilter("error", gc.InexactWarning)
        assert gc.quality(cube, "linf").bounds == (1.0, 1.0)


def test_metric_chain_and_smooth_brackets(rng):
    """2.3: r_con <= r_hyb <= r_max <= n r_con; 2.4 (1): r_con <= r_chi2 <= sigma_min."""
    checked = 0
    for _ in range(80):
        ws = sphere_grasp(rng, int(rng.integers(3, 6)), int(rng.integers(3, 7)))
        r = {m: gc.quality(ws, m).value for m in ("l1", "hybrid", "linf", "l2", "sigma_min")}
        n = len(ws)
        tol = 1e-9
        assert r["l1"] <= r["hybrid"] * (1 + tol) + 1e-15
        assert r["hybrid"] <= r["linf"] * (1 + tol) + 1e-15
        assert r["linf"] <= n * r["l1"] * (1 + tol) + 1e-15
        assert r["l1"] <= r["l2"] * (1 + tol) + 1e-15
        assert r["l2"] <= r["sigma_min"] * (1 + tol) + 1e-15
        q2 = gc.quality(ws, "l2")
        lo, hi = q2.bounds
        # The bracket closes to the requested 1e-9 relative (the smooth set's geometric
        # tolerance is 1e-13 of its scale).
        assert lo <= q2.value <= hi and (hi - lo) <= 1e-9 * hi + 1e-12 * np.linalg.norm(ws.unisense)
        if q2.closed:
            checked += 1
            # The radius is the minimum of h over unit directions: no direction goes below it.
            u = rng.normal(size=(4000, ws.dim))
            u /= np.linalg.norm(u, axis=1, keepdims=True)
            h = np.sqrt((np.clip(u @ ws.unisense.T, 0, None) ** 2).sum(axis=1))
            assert h.min() >= lo * (1 - 1e-9)
            assert np.sqrt((np.clip(ws.unisense @ q2.direction, 0, None) ** 2).sum()) == (
                pytest.approx(hi, rel=1e-9)
            )
    assert checked > 20


def _pyramid(rng, height: float) -> np.ndarray:
    """Seven wrenches in R^6: a simplex base whose facet passes ``height`` from the origin
    (inside when positive) and an apex at distance 1 on the other side."""
    n = rng.normal(size=6)
    n /= np.linalg.norm(n)
    across = np.linalg.qr(np.column_stack([n, rng.normal(size=(6, 5))]))[0][:, 1:]
    base = rng.normal(size=(6, 5))
    base -= base.mean(axis=0)
    return np.vstack([base @ across.T + height * n, -n]) * 10.0 ** rng.uniform(-3, 3)


def test_l2_brackets_a_tiny_radius_to_its_geometric_tolerance(rng):
    # A radius below ~1e-4 of the scale cannot be bracketed to 1e-9 relative: the smooth
    # set's expansion ends within a few of its tolerance (1e-13 of the scale). Those bounds
    # are finished, and were warned about as a stopped engine (pytest makes the warning an
    # error). sqrt(n)·h_con >= h_2 >= h_con bounds the radius both ways.
    for _ in range(30):
        height = 10.0 ** rng.uniform(-9, -5)
        w = _pyramid(rng, height)
        ws = gc.WrenchSystem(w)
        r_con = gc.quality(ws, "l1").value
        q = gc.quality(ws, "l2")
        lo, hi = q.bounds
        assert q.closed and q.value == hi
        assert r_con * (1 - 1e-9) <= lo <= hi <= np.sqrt(len(w)) * r_con * (1 + 1e-9)
        assert hi - lo <= 1e-12 * np.linalg.norm(w)
        (v,) = gc.quality_batch(w[None], "l2")
        assert v == q.value
        open_grasp = gc.quality(gc.WrenchSystem(_pyramid(rng, -height)), "l2")
        assert not open_grasp.closed and open_grasp.value == 0.0


def test_bisense_only_l2_equals_sigma_min(rng):
    for _ in range(20):
        b = rng.normal(size=(int(rng.integers(3, 9)), 3))
        ws = gc.WrenchSystem(np.zeros((0, 3)), b)
        assert gc.quality(ws, "l2").value == pytest.approx(
            gc.quality(ws, "sigma_min").value, rel=1e-7
        )


def test_exact_cones_bracket_their_linearisations(rng):
    for _ in range(25):
        m = int(rng.integers(3, 6))
        p = rng.normal(size=(m, 3))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        mu = float(rng.uniform(0.2, 0.9))
        exact = gc.exact_cone_quality(p, -p, mu=mu)
        lo, hi = exact.bounds
        assert lo <= exact.value == hi and hi - lo <= 1e-8 * m
        inscribed = [
            gc.quality(gc.contact_wrenches(p, -p, model="friction", mu=mu, edges=k), "l1").value
            for k in (4, 8, 32)
        ]
        for r in inscribed:  # a linearised cone is inside the exact one
            assert r <= hi * (1 + 1e-9) + 1e-15
        assert inscribed[0] <= inscribed[2] * (1 + 1e-9) + 1e-15
        if exact.closed:
            assert inscribed[2] >= 0.95 * lo  # fine linearisations converge to it
        cap = gc.exact_cone_quality(p, -p, mu=mu, forces="cap")
        assert cap.value >= exact.value * (1 - 1e-9)  # the cap holds the disc


def test_the_cap_holds_the_zero_force_of_a_grasp_that_is_not_closure():
    """`forces="cap"` is every cone force of length at most 1, 0 included: an open grasp's
    origin is on G (signed 0), and G can hold a ball about a wrench near it. The cap's support
    was the disc's where every cone points away (negative), as if 0 were not in G: such grasps
    scored 0 about a wrench G holds, and `signed` was minus the disc's distance."""
    p = np.array([[1.0, 0.0], [0.0, -1.0]])
    n = np.array([[-1.0, 0.0], [0.0, 1.0]])
    mu = 0.5
    # An inscribed polytope of the cap: 0 and forces on each cone's arc (planar cones are
    # two rays, so their unit forces are the arc), measured by Qhull about the wrench c.
    c = np.array([-0.05, 0.05, 0.02])
    rows = [np.zeros(3)]
    for pk, nk in zip(p, n):
        tk = np.array([-nk[1], nk[0]])
        for a in np.linspace(-np.arctan(mu), np.arctan(mu), 129):
            f = np.cos(a) * nk + np.sin(a) * tk
            rows.append([f[0], f[1], pk[0] * f[1] - pk[1] * f[0]])
    hull = ConvexHull(np.array(rows))
    inscribed = (-(hull.equations[:, :-1] @ c + hull.equations[:, -1])).min()
    assert inscribed > 0.01
    q = gc.exact_cone_quality(p, n, mu=mu, forces="cap", offset=-c)
    assert not q.closed and q.bounds[0] >= inscribed * (1 - 1e-9)
    assert q.value <= inscribed * (1 + 1e-6)  # 129 points on each arc: within 1e-6 of it
    assert gc.exact_cone_quality(p, n, mu=mu, forces="cap").signed == 0.0
    assert gc.exact_cone_quality(p, n, mu=mu).signed < 0.0  # the disc does not hold 0
    batch = gc.exact_cone_quality_batch(p[None], n[None], mu=mu, forces="cap", offset=-c)
    assert batch[0] == q.value


def soft_finger_polytope(p, n, mu, torsion, center, torque_scale, edges, outer):
    """Soft-finger contacts' wrench points built here, independently of the library: unit
    edge forces on each friction cone (``outer``: the polygon circumscribing the cone's disc at
    the same height), each with the torsional moments ``±torsion·(f·n)`` about its normal."""
    c, s = np.cos(np.arctan(mu)), np.sin(np.arctan(mu))
    stretch = 1 / np.cos(np.pi / edges) if outer else 1.0
    phi = 2 * np.pi * np.arange(edges) / edges
    rows = []
    for pk, nk in zip(p, n):
        nk = nk / np.linalg.norm(nk)
        t1 = np.cross(nk, [1.0, 0, 0] if abs(nk[0]) < 0.9 else [0, 1.0, 0])
        t1 /= np.linalg.norm(t1)
        t2 = np.cross(nk, t1)
        forces = c * nk + s * stretch * (np.cos(phi)[:, None] * t1 + np.sin(phi)[:, None] * t2)
        torques = np.cross(pk - center, forces)
        for sign in (1.0, -1.0):
            moment = sign * torsion * c * nk
            rows.append(np.hstack([forces, (torques + moment) / torque_scale]))
    return np.vstack(rows)


def test_exact_soft_fingers_lie_between_their_polytopes(rng):
    checked = 0
    for _ in range(30):
        m = int(rng.integers(2, 5))
        p = rng.normal(size=(m, 3))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        mu, torsion = float(rng.uniform(0.2, 0.9)), float(rng.uniform(0.02, 0.5))
        center, scale = 0.1 * rng.normal(size=3), float(rng.uniform(0.5, 2.0))
        kw = dict(mu=mu, center=center, torque_scale=scale)
        exact = gc.exact_cone_quality(p, -p, torsion=torsion, **kw)
        lo, hi = exact.bounds
        inner_points, outer_points = (
            soft_finger_polytope(p, -p, mu, torsion, center, scale, 12, outer)
            for outer in (False, True)
        )
        inner, outer = hull_radius(inner_points), hull_radius(outer_points)
        assert inner <= hi * (1 + 1e-9) + 1e-12
        assert lo <= outer * (1 + 1e-9) + 1e-12
        assert exact.closed == (hi > 0)
        linearised = gc.contact_wrenches(p, -p, model="soft", torsion=torsion, edges=24, **kw)
        assert gc.quality(linearised, "l1").value <= hi * (1 + 1e-9) + 1e-12
        # Torsion only adds wrenches: the soft set holds the point contacts' set, and the cap
        # of forces below unit length holds the disc's.
        coulomb = gc.exact_cone_quality(p, -p, **kw)
        assert coulomb.value <= hi * (1 + 1e-9) + 1e-12
        cap = gc.exact_cone_quality(p, -p, torsion=torsion, forces="cap", **kw)
        assert exact.value <= cap.value * (1 + 1e-9) + 1e-12
        if exact.closed:  # the polygons are 1/cos(pi/12) - 1 = 3.5 % apart
            assert outer - inner <= 0.035 * np.linalg.norm(outer_points, axis=1).max()
            checked += 1
    assert checked >= 5


@pytest.mark.parametrize("forces", ["disc", "cap"])
def test_an_axisymmetric_pinch_is_exact(rng, forces):
    """Soft fingers on one line through the torque origin, pinching along it: G is invariant
    under the rotations about the line, its weakest directions form circles, and the expansion
    in R^6 stopped at ~1e-4 after ~1 s. Measured in a hyperplane every orbit crosses, it is
    exact: within the bracket of the same pinch with a normal tilted by 1e-6 (measured in R^6
    alone; the tilt moves the set by ~5e-6) and above the 64-edge inscribed polytope. Tilted by
    1e-10, the slice's bracket widened by the deviation still holds it, to 1e-8."""
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    p = np.array([[1.0], [-0.6], [0.3]]) * axis
    n = np.array([[-1.0], [1.0], [-1.0]]) * axis
    kw = dict(mu=0.5, torsion=0.5, forces=forces)
    pinch = gc.exact_cone_quality(p, n, **kw)
    lo, hi = pinch.bounds
    assert pinch.closed and hi - lo <= 1e-9 * hi + 1e-9 * 2.5  # a few 1e-10 of the scale
    side = np.cross(axis, [1.0, 0, 0])
    for tilt, slack in ((1e-6, 1e-5), (1e-10, 1e-8)):
        tilted = n.copy()
        tilted[0] += tilt * side / np.linalg.norm(side)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", gc.InexactWarning)
            near = gc.exact_cone_quality(p, tilted, **kw)
        assert near.bounds[0] - slack <= hi and lo <= near.bounds[1] + slack
    assert near.bounds[1] - near.bounds[0] <= 1e-8
    if forces == "disc":
        linearised = gc.contact_wrenches(p, n, model="soft", mu=0.5, torsion=0.5, edges=64)
        assert gc.quality(linearised).value <= hi


def library_radius(points):
    return gc.quality(gc.WrenchSystem(points), "l1").value


def random_pinch(rng, nearest):
    """Two or three contacts on a line of random direction, between ``nearest`` and 0.6 from
    the origin, their normals along it: the line's direction, the points and the normals."""
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    side = np.cross(axis, rng.normal(size=3))
    side *= rng.uniform(nearest, 0.6) / np.linalg.norm(side)
    t = np.array([0.8, -0.5, 0.3])[: int(rng.integers(2, 4))]
    return axis, t[:, None] * axis + side, -np.sign(t)[:, None] * axis


def test_a_pinch_off_the_torque_origin_is_exact(rng):
    """A parallel-jaw grasp whose jaw line misses the torque origin: the rotations about that
    line are a symmetry of G only up to the shear that moves the origin onto it, so the slice
    measures the largest multiple of the orbits' widest-point body (0.37-0.74 s and up to
    7.6e-5 relative in R^6 before). Exact, and between Qhull's radii of the 12-edge inscribed
    and circumscribed polytopes built here, and the library's of the 256-edge ones."""
    checked = 0
    for _ in range(8):
        _, p, n = random_pinch(rng, 0.05)
        mu, torsion = float(rng.uniform(0.3, 0.9)), float(rng.uniform(0.1, 0.5))
        center, scale = 0.1 * rng.normal(size=3), float(rng.uniform(0.5, 2.0))
        exact = gc.exact_cone_quality(
            p, n, mu=mu, torsion=torsion, center=center, torque_scale=scale
        )
        lo, hi = exact.bounds
        assert exact.closed and hi - lo <= 1e-9 * hi
        for edges, radius in ((12, hull_radius), (256, library_radius)):
            inner, outer = (
                radius(soft_finger_polytope(p, n, mu, torsion, center, scale, edges, o))
                for o in (False, True)
            )
            assert inner <= hi * (1 + 1e-9) and lo <= outer * (1 + 1e-9)
        checked += outer - inner > 1e-6 * hi  # the bracket above tells
    assert checked >= 2  # the others' weakest direction is the axis's own: no cone edge


def test_parallel_jaw_candidates_of_the_box_are_exact():
    # Every antipodal pair of the box is a pinch along a jaw line off its centre of mass:
    # brackets of up to 4e-6 relative in 8 ms a grasp before, in R^6.
    box = gc.examples.object("box")
    p, n = box.antipodal_pairs(40, seed=3)
    length = box.characteristic_length
    kw = dict(mu=0.5, torsion=0.2 * length, center=box.center_of_mass, torque_scale=length)
    for q in (gc.exact_cone_quality(*g, **kw) for g in zip(p, n)):
        lo, hi = q.bounds
        assert q.closed and hi - lo <= 1e-9 * hi


def test_a_pinch_in_a_section_is_measured_in_its_slice(rng):
    """In a force section (a flat ellipsoid) the rotations about the jaw line still carry the
    ball's turns into G's, so a pinch is measured in the slice with the orbits' widest section
    point: the box's parallel-jaw candidates are exact (up to 2.3e-5 relative in 13 ms a grasp
    in R^6 before) and between their 48-edge polytopes in the same ball. Random pinches in a
    flat random ellipsoid, and near pinches (normals 1e-12 and 1e-9 off, whose slice's bracket
    is widened by 2δ/ρ of it), lie between their polytopes too, exact or not."""
    box = gc.examples.object("box")
    p, n = box.antipodal_pairs(12, seed=3)
    length, center = box.characteristic_length, box.center_of_mass
    kw = dict(mu=0.5, torsion=0.2 * length, center=center, torque_scale=length)
    for pk, nk in zip(p, n):
        q = gc.exact_cone_quality(pk, nk, ball="force", **kw)
        lo, hi = q.bounds
        assert q.closed and hi - lo <= 1e-9 * hi
        inner, outer = (
            gc.quality(
                gc.WrenchSystem(
                    soft_finger_polytope(pk, nk, 0.5, 0.2 * length, center, length, 48, o)
                ),
                ball="force",
            ).value
            for o in (False, True)
        )
        assert inner <= hi * (1 + 1e-9) and lo <= outer * (1 + 1e-9)
    for i in range(12):
        axis, pk, nk = random_pinch(rng, 0.0)
        if i % 2:  # within the tolerance of a pinch (its slice answers), and beyond it
            nk[0] += (1e-12, 1e-9)[i % 4 // 2] * np.cross(axis, [1.0, 0, 0])
        m = rng.normal(size=(6, 4))
        ball = ("force", m @ m.T)[i % 3 == 0]
        mu, torsion = float(rng.uniform(0.3, 0.9)), float(rng.uniform(0.1, 0.5))
        center, scale = 0.1 * rng.normal(size=3), float(rng.uniform(0.5, 2.0))
        kw = dict(mu=mu, torsion=torsion, center=center, torque_scale=scale)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", gc.InexactWarning)
            q = gc.exact_cone_quality(pk, nk, ball=ball, **kw)
        lo, hi = q.bounds
        inner, outer = (
            gc.quality(
                gc.WrenchSystem(soft_finger_polytope(pk, nk, mu, torsion, center, scale, 48, o)),
                ball=ball,
            ).value
            for o in (False, True)
        )
        assert inner <= hi * (1 + 1e-9) + 1e-12 and lo <= outer * (1 + 1e-9) + 1e-12, i


def test_a_nearly_axisymmetric_pinch_that_stopped_is_completed():
    # A normal 1e-6 off the axis: the expansion stopped on a rounding failure with a bracket of
    # 1e-2 relative, which the linearisations now complete to their finest gap (~8e-5 here).
    p = np.array([[0.0, 0, 1], [0, 0, -1]])
    n = -p + [[1e-6, 0, 0], [0, 0, 0]]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", gc.InexactWarning)
        q = gc.exact_cone_quality(p, n, mu=0.5, torsion=0.5)
    lo, hi = q.bounds
    linearised = gc.contact_wrenches(p, n, model="soft", mu=0.5, torsion=0.5, edges=256)
    assert gc.quality(linearised).value <= hi and hi - lo <= 5e-4 * hi


def test_exact_cones_about_an_offset_lie_between_their_polytopes(rng):
    """With an offset w (gravity) the exact cones' radius about -w, and their signed distance
    when G misses -w, lie between those of the inscribed and circumscribed polytopes (built
    here, 48 edges); `closed` is still force closure, the offset-free call's."""
    held = outside = 0
    for i in range(30):
        m = int(rng.integers(2, 5))
        p = rng.normal(size=(m, 3))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        mu, torsion = float(rng.uniform(0.3, 0.9)), (0.0, float(rng.uniform(0.02, 0.3)))[i % 2]
        center, scale = 0.1 * rng.normal(size=3), float(rng.uniform(0.5, 2.0))
        kw = dict(mu=mu, torsion=torsion, center=center, torque_scale=scale)
        w = rng.normal(size=6) * rng.uniform(0.02, 0.3)
        exact = gc.exact_cone_quality(p, -p, offset=w, **kw)
        lo, hi = exact.bounds
        assert lo <= exact.value == hi
        inner, outer = (
            gc.quality(
                gc.WrenchSystem(soft_finger_polytope(p, -p, mu, torsion, center, scale, 48, o)),
                offset=w,
            )
            for o in (False, True)
        )
        assert inner.value <= hi * (1 + 1e-9) + 1e-12 and lo <= outer.value * (1 + 1e-9) + 1e-12
        slack = 1e-9 * abs(exact.signed) + 1e-12
        assert inner.signed - slack <= exact.signed <= outer.signed + slack
        assert exact.closed == gc.exact_cone_quality(p, -p, **kw).closed
        if hi > 0:  # the polygons are 1/cos(pi/48) - 1 = 0.2 % apart
            assert outer.value - inner.value <= 0.003 * max(1.0, 1.0 / scale)
            held += 1
        outside += exact.signed < 0
    assert held >= 5 and outside >= 5
    # A task set: the least of its wrenches' offset radii (G is convex), between the polytopes'.
    for _ in range(6):
        p = rng.normal(size=(4, 3))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        task = 0.05 * rng.normal(size=(3, 6))
        exact = gc.exact_cone_quality(p, -p, mu=0.7, torsion=0.1, task=task)
        each = [gc.exact_cone_quality(p, -p, mu=0.7, torsion=0.1, offset=-t) for t in task]
        assert exact.value == min(q.value for q in each)
        assert exact.signed == min(q.signed for q in each)
        assert exact.closed == each[0].closed
        inner, outer = (
            gc.quality(
                gc.WrenchSystem(soft_finger_polytope(p, -p, 0.7, 0.1, np.zeros(3), 1.0, 48, o)),
                task=task,
            )
            for o in (False, True)
        )
        assert inner.value <= exact.value * (1 + 1e-9) + 1e-12
        assert exact.bounds[0] <= outer.value * (1 + 1e-9) + 1e-12
    with pytest.raises(ValueError, match="^offset: give either"):
        gc.exact_cone_quality(p, -p, offset=task[0], task=task)
    with pytest.raises(ValueError, match="^task: must have 6 columns"):
        gc.exact_cone_quality(p, -p, task=np.zeros((2, 3)))
    # A zero offset is the origin: the same radius, within both brackets.
    p = np.array([[1.0, 0, 0], [-1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]])
    plain, zero = (gc.exact_cone_quality(p, -p, offset=o) for o in (None, np.zeros(6)))
    assert max(plain.bounds[0], zero.bounds[0]) <= min(plain.bounds[1], zero.bounds[1])
    with pytest.raises(ValueError, match="^offset: must have length 6"):
        gc.exact_cone_quality(p, -p, offset=np.zeros(3))
    with pytest.raises(ValueError, match="^offset"):
        gc.exact_cone_quality(p[:3, :2], -p[:3, :2], offset=[0.0, np.nan, 0.0])


def test_exact_cones_in_other_balls_lie_between_their_polytopes(rng):
    """In an ellipsoid, a force or torque section, the box, the cross-polytope and a p-norm
    ball, with and without an offset, the exact cones' radius lies between those of their
    inscribed and circumscribed 48-edge polytopes in the same ball; without a task a section's
    radius is 0 unless the grasp is closure, and the batch scores each grasp as alone."""
    m = rng.normal(size=(6, 6))
    balls = [m @ m.T / 6 + 0.05 * np.eye(6), "force", "torque", "box", "cross", 3.0]
    held = 0
    for i in range(36):
        p = rng.normal(size=(int(rng.integers(2, 5)), 3))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        mu, torsion = float(rng.uniform(0.3, 0.9)), (0.0, 0.15)[i % 2]
        kw = dict(mu=mu, torsion=torsion)
        ball = balls[i % len(balls)]
        target = {} if i % 3 else dict(offset=0.05 * rng.normal(size=6))
        exact = gc.exact_cone_quality(p, -p, ball=ball, **target, **kw)
        lo, hi = exact.bounds
        inner, outer = (
            gc.quality(
                gc.WrenchSystem(soft_finger_polytope(p, -p, mu, torsion, np.zeros(3), 1.0, 48, o)),
                ball=ball,
                **target,
            ).value
            for o in (False, True)
        )
        assert inner <= hi * (1 + 1e-9) + 1e-12 and lo <= outer * (1 + 1e-9) + 1e-12, (i, ball)
        closed = gc.exact_cone_quality(p, -p, **kw).closed
        assert exact.closed == closed
        if not target:
            assert closed or exact.value == 0.0
        held += hi > 0
    assert held >= 10
    grasps = rng.normal(size=(10, 4, 3))
    grasps /= np.linalg.norm(grasps, axis=2, keepdims=True)
    for ball in ("force", balls[0]):
        alone = [gc.exact_cone_quality(g, -g, ball=ball).value for g in grasps]
        assert gc.exact_cone_quality_batch(grasps, -grasps, ball=ball, workers=2).tolist() == alone
        assert gc.exact_cone_quality_batch(list(grasps), list(-grasps), ball=ball).tolist() == alone
    with pytest.raises(ValueError, match="^ball: must be symmetric"):
        gc.exact_cone_quality_batch(grasps[:0], -grasps[:0], ball=np.triu(np.ones((6, 6))))
    with pytest.raises(ValueError, match="^ball"):
        gc.exact_cone_quality(grasps[0], -grasps[0], ball=np.eye(3))


def test_exact_cones_in_unbalanced_units_close_their_brackets(rng):
    """Torque scales from 1e-6 to 1e6 make torques 1e6 times smaller or larger than forces: the
    bracket of such a set closed only to a few 1e-10 of its larger part (1.7e-4 and 3.4e-4
    relative here, before its torques were balanced by a power of two and the radius measured
    in the matching ellipsoid). Now every bracket meets 1e-8 relative, between the polytopes."""
    for i in range(24):
        p = rng.normal(size=(4, 3))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        scale = 10.0 ** (6 if i % 2 else -6) * rng.uniform(0.5, 2)
        kw = dict(mu=0.8, torsion=0.1 * min(scale, 1.0), torque_scale=scale)
        target = [{}, dict(offset=[0, 0, -0.05, 0, 0, 0]), dict(ball="force"), dict(ball="torque")]
        target = target[i % 4]
        exact = gc.exact_cone_quality(p, -p, **kw, **target)
        lo, hi = exact.bounds
        polytopes = [
            gc.quality(
                gc.WrenchSystem(
                    soft_finger_polytope(p, -p, 0.8, kw["torsion"], np.zeros(3), scale, 48, o)
                ),
                **target,
            ).value
            for o in (False, True)
        ]
        assert polytopes[0] <= hi * (1 + 1e-9) and lo <= polytopes[1] * (1 + 1e-9)
        assert exact.closed == gc.exact_cone_quality(p, -p, **kw).closed
        if exact.closed:
            assert hi - lo <= 1e-8 * hi, (i, exact.bounds)


def test_exact_cones_with_subnormal_torque_arms_name_the_points():
    """Contact points of 1e-310 leave torques no power of two balances against unit forces:
    the balancing ball was inf, and the error blamed `ball`, which was not given."""
    p = np.array([[1.0, 0.2, 0.1], [-1, -0.1, 0.2], [0.1, 1, 0.3], [-0.2, -1, -0.1]])
    assert gc.exact_cone_quality(p * 1e-300, -p).closed
    with pytest.raises(ValueError, match="^points: the torque arms .* too small"):
        gc.exact_cone_quality(p * 1e-310, -p)
    with pytest.raises(ValueError, match="^points: the torque arms .* too small"):
        gc.exact_cone_quality_batch((p * 1e-310)[None], -p[None])


def test_planar_exact_cones_about_an_offset_are_their_two_edge_polytopes(rng):
    """A planar friction cone is its two edges, so the exact set is the linearised one: about
    an offset (and a task) both score the same, repeated contacts included."""
    held = 0
    for i in range(40):
        m = int(rng.integers(2, 6))
        p = rng.normal(size=(m, 2))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        if i % 4 == 0:
            p[-1] = p[0]
        kw = dict(mu=float(rng.uniform(0.1, 1.5)), center=0.2 * rng.normal(size=2))
        ws = gc.contact_wrenches(p, -p, model="friction", **kw)
        scale = np.linalg.norm(ws.unisense, axis=1).max()
        w = rng.normal(size=3) * 10 ** rng.uniform(-3, 0)
        for target in (dict(offset=w), dict(task=[-w, 0.5 * w])):
            exact, linear = gc.exact_cone_quality(p, -p, **kw, **target), gc.quality(ws, **target)
            assert abs(exact.value - linear.value) <= 1e-12 * scale
            assert abs(exact.signed - linear.signed) <= 1e-12 * scale
            assert exact.closed == linear.closed
        held += exact.value > 0
    assert held >= 5


@pytest.mark.parametrize(
    ("space", "kw"),
    [
        (3, dict(mu=0.5)),
        (3, dict(mu=0.8, torsion=0.3, center=[0.1, 0, 0], torque_scale=1.5)),
        (3, dict(mu=0.4, torsion=0.2, forces="cap")),
        (2, dict(mu=0.6)),
    ],
)
def test_exact_cone_batches_score_each_grasp_as_alone(rng, space, kw):
    p = rng.normal(size=(40, 4, space))
    p /= np.linalg.norm(p, axis=2, keepdims=True)
    alone = [gc.exact_cone_quality(g, -g, **kw).value for g in p]
    assert 0 < sum(v > 0 for v in alone) < len(alone)  # closure grasps and open ones
    for workers in (1, 2, None):
        batch = gc.exact_cone_quality_batch(p, -p, workers=workers, **kw)
        assert batch.dtype == np.float64 and batch.tolist() == alone
    assert gc.exact_cone_quality_batch(np.zeros((0, 4, space)), np.zeros((0, 4, space))).shape == (
        0,
    )
    # An offset (gravity) serves every grasp of both forms, as it does alone.
    w = 0.1 * rng.normal(size=3 * space - 3)
    alone = [gc.exact_cone_quality(g, -g, offset=w, **kw).value for g in p[:12]]
    assert sum(v > 0 for v in alone) >= 2
    dense = gc.exact_cone_quality_batch(p[:12], -p[:12], offset=w, workers=2, **kw)
    ragged = gc.exact_cone_quality_batch(list(p[:12]), list(-p[:12]), offset=w, **kw)
    assert dense.tolist() == alone == ragged.tolist()
    task = np.stack([-w, 0.5 * w])
    alone = [gc.exact_cone_quality(g, -g, task=task, **kw).value for g in p[:6]]
    assert gc.exact_cone_quality_batch(p[:6], -p[:6], task=task, **kw).tolist() == alone
    with pytest.raises(ValueError, match="^offset"):
        gc.exact_cone_quality_batch(p, -p, offset=np.zeros(4), **kw)


@pytest.mark.parametrize("workers", [1, 2])
def test_exact_cone_batches_of_different_sizes_score_each_grasp_as_alone(rng, workers):
    grasps = []
    for m in (2, 3, 4, 5, 3, 2, 6, 4):
        p = rng.normal(size=(m, 3))
        grasps.append(p / np.linalg.norm(p, axis=1, keepdims=True))
    kw = dict(mu=0.6, torsion=0.2, center=[0.1, 0, 0], torque_scale=1.5)
    alone = [gc.exact_cone_quality(p, -p, **kw).value for p in grasps]
    assert 0 < sum(v > 0 for v in alone) < len(alone)
    ragged = gc.exact_cone_quality_batch(grasps, [-p for p in grasps], workers=workers, **kw)
    assert ragged.tolist() == alone
    # The grasp the engine cannot close is named by its place in the list.
    with pytest.warns(gc.InexactWarning, match=r"1 of 3 grasps \(at 2\)"):
        gc.exact_cone_quality_batch(
            [grasps[0], grasps[1], EQUATOR], [-grasps[0], -grasps[1], -EQUATOR], mu=2.0
        )
    for points, normals, name in (
        ([grasps[0], np.zeros((0, 3))], [-grasps[0], np.zeros((0, 3))], r"points.*\(grasp 1\)"),
        ([grasps[0], grasps[1][:, :2]], [-grasps[0], -grasps[1][:, :2]], "same 2 or 3 columns"),
        ([grasps[0], grasps[1]], [-grasps[0]], "normals: must be a sequence of 2"),
        ([grasps[0], grasps[1]], [-grasps[0], 0 * grasps[1]], r"normals.*zero \(grasp 1\)"),
    ):
        with pytest.raises(ValueError, match=name):
            gc.exact_cone_quality_batch(points, normals)


def test_exact_cone_batches_warn_about_the_grasps_they_cannot_close():
    spread = [[-0.363, -0.097, 0.927], [0.373, -0.928, -0.003], [-0.36, 0.086, -0.929]]
    spread += [[0.15, 0.146, 0.978], [0.197, 0.317, -0.928]]  # exact at mu = 2
    grasps = np.stack([spread, EQUATOR])  # EQUATOR reaches the limits, below
    with pytest.warns(gc.InexactWarning, match=r"1 of 2 grasps \(at 1\).*exact_cone_quality"):
        values = gc.exact_cone_quality_batch(grasps, -grasps, mu=2.0)
    with pytest.warns(gc.InexactWarning):
        alone = gc.exact_cone_quality(EQUATOR, -EQUATOR, mu=2.0)
    assert values[1] == alone.value


def test_exact_cone_batches_reject_bad_input():
    p = np.tile(np.eye(3), (2, 1, 1))
    for args, kw, name in [
        ((p[0], -p[0]), {}, "points"),
        ((p, -p[:, :2]), {}, "normals"),
        ((p, np.zeros_like(p)), {}, "normals"),
        ((p, -p), dict(torsion=-1.0), "torsion"),
        ((p[:, :2, :2], -p[:, :2, :2]), dict(torsion=0.1), "torsion"),
        ((p, -p), dict(forces="ring"), "forces"),
        ((p, -p), dict(workers=0), "workers"),
        ((p, -p), dict(center=[0, 0]), "center"),
        ((p, -p), dict(tolerance=0.0), "tolerance"),
    ]:
        with pytest.raises(ValueError, match=name):
            gc.exact_cone_quality_batch(*args, **kw)


def test_exact_cones_without_torsion_are_point_contacts(rng):
    p = rng.normal(size=(4, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    for forces in ("disc", "cap"):
        a = gc.exact_cone_quality(p, -p, mu=0.6, forces=forces)
        b = gc.exact_cone_quality(p, -p, mu=0.6, forces=forces, torsion=0.0)
        assert (a.value, a.bounds) == (b.value, b.bounds)
        assert a.direction.tolist() == b.direction.tolist()


def test_exact_soft_fingers_reject_bad_torsion():
    p = np.array([[1.0, 0, 0], [-1.0, 0, 0], [0, 1.0, 0]])
    with pytest.raises(ValueError, match="torsion"):
        gc.exact_cone_quality(p, -p, torsion=-0.1)
    with pytest.raises(ValueError, match="torsion"):
        gc.exact_cone_quality(p, -p, torsion=float("nan"))
    with pytest.raises(ValueError, match="torsion"):
        gc.exact_cone_quality(p[:, :2], -p[:, :2], torsion=0.1)
    assert gc.exact_cone_quality(p[:, :2], -p[:, :2], torsion=0.0).closed
    # Beyond the engine's range (it squares wrench entries): errors naming the argument.
    with pytest.raises(ValueError, match="points: torque arms"):
        gc.exact_cone_quality(1e160 * p, -p)
    with pytest.raises(ValueError, match="torsion: .* torque_scale"):
        gc.exact_cone_quality(p, -p, torsion=1e200)
    with pytest.raises(ValueError, match="points: torque arms"):
        gc.exact_cone_quality_batch(1e160 * p[None], -p[None])
    scaled = gc.exact_cone_quality(1e140 * p, -p, torsion=1e139, torque_scale=1e140)
    assert scaled.value == pytest.approx(gc.exact_cone_quality(p, -p, torsion=0.1).value)


def trinkle_lp(ws: gc.WrenchSystem) -> float:
    """r_null by scipy: max lam with W f = 0, f_u >= lam, sum |f| <= 1 (f_b = p - q)."""
    from scipy.optimize import linprog

    w = ws.grip_matrix()
    d, total = w.shape
    k = len(ws.bisense)
    n = total - k
    # variables: p (k), q (k), f_u (n), lam
    nv = 2 * k + n + 1
    c = np.zeros(nv)
    c[-1] = -1
    a_eq = np.hstack([w[:, :k], -w[:, :k], w[:, k:], np.zeros((d, 1))])
    a_ub = [np.concatenate([np.ones(2 * k + n), [0.0]])]
    b_ub = [1.0]
    for i in range(n):
        row = np.zeros(nv)
        row[2 * k + i] = -1
        row[-1] = 1
        a_ub.append(row)
        b_ub.append(0.0)
    res = linprog(
        c,
        A_ub=np.array(a_ub),
        b_ub=b_ub,
        A_eq=a_eq,
        b_eq=np.zeros(d),
        bounds=[(0, None)] * nv,
        method="highs",
    )
    assert res.status == 0
    return float(-res.fun)


def test_null_metric_equals_trinkle_lp(rng):
    closed = 0
    for i in range(150):
        if i % 3 == 0:
            ws = sphere_grasp(rng, int(rng.integers(2, 6)), 4)
        elif i % 3 == 1:
            d = int(rng.choice([3, 6]))
            ws = gc.WrenchSystem(
                rng.normal(size=(int(rng.integers(d + 1, 3 * d)), d)) * 10.0 ** rng.uniform(-3, 3)
            )
        else:
            ws = gc.WrenchSystem(rng.normal(size=(8, 3)), rng.normal(size=(1, 3)))
        q = gc.quality(ws, "null")
        if lp_closure(ws.unisense, ws.bisense):
            closed += 1
            assert q.value == pytest.approx(trinkle_lp(ws), rel=1e-7)
            assert q.value <= 1.0 / len(ws.unisense) + 1e-12
        else:
            assert q.value == 0.0 and not q.closed
    assert closed > 40


def test_null_bound_of_the_paper(rng):
    """2.4 (2): r_con >= d(W*) r_null / (1 + d r_null) — checked, not assumed."""
    for _ in range(60):
        d = 3
        ws = gc.WrenchSystem(rng.normal(size=(int(rng.integers(4, 9)), d)))
        dstar, bound = gc.null_bound(ws)
        # Hadamard: d(W) <= min over the basis of |w|, so d(W*) <= the largest norm.
        assert 0 <= dstar <= np.linalg.norm(ws.unisense, axis=1).max() * (1 + 1e-12)
        assert gc.quality(ws, "l1").value >= bound * (1 - 1e-9)
    big = gc.WrenchSystem(rng.normal(size=(100, 6)))
    with pytest.raises(ValueError, match=r"^ws: d\(W\*\) enumerates every basis, C\(100, 6\)"):
        gc.null_bound(big)


def test_offset_by_expansion_equals_brute(rng):
    for _ in range(40):
        ws = sphere_grasp(rng, 4, 3)
        w = rng.normal(size=6) * 0.02
        for metric in ("l1", "linf"):
            a = gc.quality(ws, metric, offset=w)
            b = gc.quality(ws, metric, offset=w, method="brute")
            assert a.value == pytest.approx(b.value, rel=1e-9, abs=1e-13)
        assert (
            gc.quality(ws, "hybrid", offset=w).value
            <= gc.quality(ws, "linf", offset=w).value + 1e-12
        )


def test_pathological_inputs_terminate(rng):
    big = gc.WrenchSystem(rng.normal(size=(10_000, 6)))
    q = gc.quality(big, "l1")
    assert q.closed and q.value == pytest.approx(hull_radius(big.unisense), rel=1e-9)
    for s in (1e-150, 1e150):
        w = rng.normal(size=(12, 3)) * s
        assert gc.quality(gc.WrenchSystem(w), "l1").value == pytest.approx(hull_radius(w), rel=1e-9)
    # Beyond 1e±154 the squares of the entries overflow or underflow: the scale itself came out
    # inf or 0 there, and the grasp scored NaN or an open 0.
    ws = sphere_grasp(rng, 4, 8)
    for metric in ("l1", "linf", "hybrid", "l2"):
        unit = gc.quality(ws, metric)
        for s in (1e-305, 1e-200, 1e200, 1e300):
            scaled = gc.WrenchSystem(ws.unisense * s, contact=ws.contact)
            q = gc.quality(scaled, metric)
            assert q.closed == unit.closed and q.value == pytest.approx(unit.value * s, rel=1e-12)
            if metric == "l1":
                assert gc.closure(scaled).closed == unit.closed
                batch = gc.quality_batch(scaled.unisense[None], metric)[0]
                assert batch == pytest.approx(unit.value * s, rel=1e-12)
    nearly = rng.normal(size=(50, 6))
    nearly[:, 5] *= 1e-13
    assert gc.quality(gc.WrenchSystem(nearly), "l1").value <= 1e-12 * np.abs(nearly).max()


@pytest.mark.parametrize("s", [1e-300, 1e-200, 1e200, 1e300])
def test_every_measure_scales_at_extreme_magnitudes(rng, s):
    """Closure, its certificates, every metric (with offsets and other balls) and d(W*) scale
    with the wrenches, where squares of the entries underflow or overflow. Closure and d(W*)
    used to work on the raw entries: fewer wrenches than d + 1 came out closure, d(W*) 0."""
    for _ in range(24):
        d = int(rng.integers(2, 7))
        n = int(rng.integers(1, 3 * d))
        u, b = rng.normal(size=(n, d)), rng.normal(size=(int(rng.integers(0, 3)), d))
        unit, big = gc.WrenchSystem(u, b), gc.WrenchSystem(u * s, b * s)
        c, cs = gc.closure(unit), gc.closure(big)
        assert cs.closed == c.closed
        if len(b) == 0 and n <= d:
            assert not cs.closed
        if c.closed:
            np.testing.assert_allclose(cs.internal_force, c.internal_force, rtol=1e-9, atol=1e-12)
        else:  # the escape twist of the scaled system is one of the unit system
            t = cs.escape_twist
            assert np.all(wrench_on_twist(u, t) >= -1e-9 * np.abs(u).max())
            if len(b):
                assert np.all(np.abs(wrench_on_twist(b, t)) <= 1e-9 * np.abs(b).max())
        checks = [("l1", {}), ("linf", {}), ("l2", {}), ("sigma_min", {}), ("l1", {"ball": "box"})]
        if d in (3, 6):
            checks.append(("l1", {"ball": "force"}))
        m = rng.normal(size=(d, d))
        checks.append(("linf", {"ball": m @ m.T}))
        for metric, kw in checks:
            q, qs = gc.quality(unit, metric, **kw), gc.quality(big, metric, **kw)
            assert qs.closed == q.closed, (metric, kw)
            assert qs.value == pytest.approx(q.value * s, rel=1e-9, abs=1e-300), (metric, kw)
        w = rng.normal(size=d) * 0.05
        assert gc.quality(big, "l1", offset=w * s).value == pytest.approx(
            gc.quality(unit, "l1", offset=w).value * s, rel=1e-9, abs=1e-300
        )
        dstar, bound = gc.null_bound(unit)
        dstar_s, bound_s = gc.null_bound(big)
        assert dstar_s == pytest.approx(dstar * s, rel=1e-9, abs=1e-300)
        assert bound_s == pytest.approx(bound * s, rel=1e-9, abs=1e-300)


@pytest.mark.parametrize("s", [1e-300, 1e-200, 1e200, 1e300])
def test_rays_screws_and_normals_scale_at_extreme_magnitudes(rng, s):
    """Ray shooting, the nasty-finger metric (both invariant when everything scales), a
    screw's pitch and magnitude, and contact normals, where squares of the entries underflow
    or overflow: a direction's norm came out 0 ("must not be zero") or inf (lam 0, nasty 0),
    a pitch inf or NaN, a normal zero or its wrenches NaN."""
    for _ in range(12):
        w = rng.normal(size=(14, 3))
        gamma = rng.normal(size=(4, 3))
        lam = gc.ray_shoot(w, gamma[0])[0]
        assert gc.ray_shoot(w * s, gamma[0] * s)[0] == pytest.approx(lam, rel=1e-9)
        assert gc.ray_shoot(w, gamma[0] * s)[0] == pytest.approx(lam / s, rel=1e-9)
        ws = gc.WrenchSystem(w)
        if gc.closure(ws).closed:
            nasty = gc.nasty(ws, gamma)
            assert nasty > 0
            assert gc.nasty(gc.WrenchSystem(w * s), gamma * s) == pytest.approx(nasty, rel=1e-9)
        screw = rng.normal(size=6)
        assert gc.screw.pitch(screw * s) == pytest.approx(gc.screw.pitch(screw), rel=1e-12)
        assert gc.screw.magnitude(screw * s) == pytest.approx(
            gc.screw.magnitude(screw) * s, rel=1e-12
        )
    p = np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]])
    cones = gc.contact_wrenches(p, -p, model="friction")
    scaled = gc.contact_wrenches(p, -p * s, model="friction")
    np.testing.assert_allclose(scaled.unisense, cones.unisense, rtol=1e-12, atol=1e-15)


def test_rows_whose_norms_overflow_are_rejected():
    """Finite entries whose norm exceeds the largest float: every measure would overflow.
    d(W*) recursed without end on such a system (a segmentation fault), ray shooting
    returned NaN."""
    huge = np.random.default_rng(0).normal(size=(12, 3))
    huge *= 1.7e308 / np.abs(huge).max()
    with pytest.raises(ValueError, match="^unisense: a row's norm overflows"):
        gc.WrenchSystem(huge)
    with pytest.raises(ValueError, match="^bisense: a row's norm overflows"):
        gc.WrenchSystem(np.eye(3), bisense=huge)
    with pytest.raises(ValueError, match="^points: a row's norm overflows"):
        gc.residual_radius(huge)
    with pytest.raises(ValueError, match="^points: a row's norm overflows"):
        gc.ray_shoot(huge, np.ones(3))
    with pytest.raises(ValueError, match="^direction: a row's norm overflows"):
        gc.ray_shoot(np.eye(3), np.full(3, 1.7e308))
    # A lam beyond the floats is inf, with the point that attains it (as documented).
    square = np.array([[1e300, 0], [-1e300, 0], [0, 1e300], [0, -1e300]])
    lam, support = gc.ray_shoot(square, [1e-300, 0])
    assert lam == np.inf and support.tolist() == [0]
    with pytest.raises(ValueError, match="^boundary_wrenches: a row's norm overflows"):
        gc.nasty(gc.WrenchSystem(np.vstack([np.eye(3), -np.eye(3)])), huge)
    with pytest.raises(ValueError, match="^wrenches: a row's norm overflows"):
        gc.quality_batch(huge[None])
    # An offset or task whose norm overflows named no argument ("set: scale is not finite").
    ws = gc.WrenchSystem(np.vstack([np.eye(3), -np.eye(3)]))
    over = np.full((2, 3), 1.5e308)
    for kw, name in [({"offset": over[0]}, "offset"), ({"task": over}, "task")]:
        for call, first in ((gc.quality, ws), (gc.quality_batch, ws.unisense[None])):
            with pytest.raises(ValueError, match=f"^{name}: a row's norm overflows"):
                call(first, "linf", **kw)
    # Just below the overflow everything still works.
    big = huge / 4
    assert gc.residual_radius(big) == pytest.approx(
        gc.residual_radius(huge / 1.7e308) * 1.7e308 / 4
    )


def test_a_result_short_of_exact_warns_with_its_bounds(rng):
    # 3000 Gaussian generators: the zonotope has ~10^16 facets, and the expansion stops at its
    # limit of 2 000 000 (about 2 s) with a bracket a few per cent wide.
    big = gc.WrenchSystem(rng.normal(size=(3000, 6)))
    with pytest.warns(gc.InexactWarning, match=r"linf: bounds = \("):
        q = gc.quality(big, "linf")
    lo, hi = q.bounds
    assert q.closed and 0 < lo < hi == q.value
    w = big.unisense
    assert np.maximum(w @ q.direction, 0).sum() == pytest.approx(hi, rel=1e-12)
    u = rng.normal(size=(2000, 6))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    assert np.maximum(u @ w.T, 0).sum(axis=1).min() >= lo
    small = sphere_grasp(rng, 4, 8)
    with pytest.warns(gc.InexactWarning, match=r"1 of 3 grasps \(at 1\)"):
        v = gc.quality_batch([small, big, small], "linf")
    assert v[1] == hi and v[0] == v[2] == gc.quality(small, "linf").value


@pytest.mark.parametrize(("n", "t"), [(100, 1e-8), (1000, 1e-7), (3000, 1e-7)])
def test_a_thin_slab_of_many_wrenches_has_its_exact_linf_radius(n, t):
    # The zonotope's scale sums the n norms (~2.4 n here); at a tolerance of 1e-10 of it the
    # slab counted as flat (radius 0, the hull's l1 radius positive) or its radius came out
    # 67 % high, both reported exact.
    ws = gc.WrenchSystem(slab(n, t))
    for metric in ("linf", "hybrid"):
        q = gc.quality(ws, metric)
        assert q.closed and q.bounds == (q.value, q.value)
        assert q.value == pytest.approx(2 * t, rel=1e-9), metric
    assert 0 < gc.quality(ws, "l1").value <= gc.quality(ws, "linf").value


def test_thin_hulls_have_their_exact_radius():
    """Sets 2e-8 to 5e-8 of their scale thin (fuzzed): the expansion closed its bracket within
    its tolerance, 1e-10 of the scale, on a facet through points that are not all on one facet
    of the hull, and reported a radius 1.3e-3 and 1.7e-3 high as exact (Qhull and the
    reference enumeration erred the other way); a set 3e-9 thin made it cycle until its query
    cap, then warn. Exact arithmetic is the oracle."""
    data = np.load(pathlib.Path(__file__).with_name("data") / "thin_hulls.npz")
    for key in ("a", "b", "c"):
        points = data[key]
        exact = exact_residual_radius(points)
        assert gc.quality(gc.WrenchSystem(points), "l1").value == pytest.approx(exact, rel=1e-12)
        assert gc.quality_batch(points[None], "l1")[0] == pytest.approx(exact, rel=1e-12)
        # The reference enumeration took planes that miss a point by < 1e-10 of the scale for
        # facets: 7.7e-5 and 9.4e-5 low; exact facets now come first.
        brute = gc.quality(gc.WrenchSystem(points), "l1", method="brute").value
        assert brute == pytest.approx(exact, rel=1e-12)
    rng = np.random.default_rng(6)
    checked = 0
    while checked < 12:
        points = rng.normal(size=(int(rng.integers(9, 13)), 6))
        points[:, -1] *= 10.0 ** rng.uniform(-9, -5)
        if not lp_closure(points / np.abs(points).max(), np.zeros((0, 6))):
            continue
        exact = exact_residual_radius(points)
        if exact < 1e-9 * np.linalg.norm(points, axis=1).max():
            continue  # below the engine's tolerance: a radius of 0 is documented there
        checked += 1
        assert gc.residual_radius(points) == pytest.approx(exact, rel=1e-12)
    # Seven generators, one 1e-9 off the plane z = 0: r_linf = h(e_z) = 1/8 + 1e-9 (exact
    # enumeration of the zonotope's facets); it came out 2.3e-10 high (1.8e-9 relative).
    w = np.array(
        [[4, 0, 0.125], [0, -4, 0], [-4, -4, -4], [-4, -4, -4], [-4, -4, 0], [-4, 1, 1e-9]]
        + [[-4, -4, -4.0]]
    )
    exact = pytest.approx(0.125 + 1e-9, rel=1e-14)
    assert gc.quality(gc.WrenchSystem(w), "linf").value == exact
    assert gc.quality(gc.WrenchSystem(w), "hybrid").value == exact


def test_thin_sets_score_as_the_reference_enumeration():
    """Gaussian sets in R⁶ 1e-10.5 to 1e-8.5 of their size thin (the fuzz that found this). An
    l1 radius within 1e-10 of the scale is 0 for every method: the expansion told one from 0
    only when its run happened to end above its tolerance, and the reference enumeration
    called sets up to ten times thicker than that flat. Above it both are exact, against
    rational arithmetic (its closure decided by the closure test, which the methods follow)."""
    rng = np.random.default_rng(21)
    seen = {"zero": 0, "exact": 0}
    while min(seen.values()) < 10:
        points = rng.normal(size=(int(rng.integers(12, 17)), 6))
        points[:, -1] *= 10.0 ** rng.uniform(-10.5, -8.5)
        points *= 10.0 ** rng.uniform(-4, 4)
        ws = gc.WrenchSystem(points)
        auto, brute = gc.quality(ws, "l1"), gc.quality(ws, "l1", method="brute")
        assert auto.closed == brute.closed == gc.closure(ws).closed
        if not auto.closed:
            assert auto.value == brute.value == 0.0
            continue
        exact = exact_residual_radius(points)
        relative = exact / np.linalg.norm(points, axis=1).max()
        if relative < 0.5e-10:
            assert auto.value == brute.value == 0.0, (relative, auto, brute)
            seen["zero"] += 1
        elif relative > 2e-10:
            assert auto.value == pytest.approx(exact, rel=1e-12), (relative, auto)
            assert brute.value == pytest.approx(exact, rel=1e-12), (relative, brute)
            seen["exact"] += 1
    # A fuzzed set whose radius, 9.4e-11 of its scale, is below 4 eps: the expansion cycled
    # to its query cap (0.3 s) and warned with the bracket (0, 1.5e-15).
    points = np.load(pathlib.Path(__file__).with_name("data") / "thin_hulls.npz")["d"]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert gc.quality(gc.WrenchSystem(points), "l1").value == 0.0
        assert gc.quality(gc.WrenchSystem(points), "l1", method="brute").value == 0.0


def test_thin_sets_off_the_axes_score_as_rational_arithmetic():
    """Thin Gaussian sets in R⁶ rotated off the axes, some with bisense wrenches, some with
    repeated points: their facets' offsets cancel in every coordinate, so a radius 1e-9 of the
    scale was measured to 1e-7 (a few eps of the scale), and the two methods disagreed there.
    Measured again (`refine`), both equal rational arithmetic to 1e-14 (seen: 3e-16), and
    each other in the p-norm balls."""
    rng = np.random.default_rng(5)
    d, checked = 6, 0
    while checked < 30:
        points = rng.normal(size=(int(rng.integers(8, 12)), d))
        points[:, -1] *= 10.0 ** rng.uniform(-9.5, -7.5)
        points = points @ np.linalg.qr(rng.normal(size=(d, d)))[0]
        points *= 10.0 ** rng.uniform(-3, 3)
        uni, bi = points, np.zeros((0, d))
        if checked % 3 == 1:
            uni, bi = points[2:], points[:2]
        elif checked % 3 == 2:
            uni = np.vstack([points, points[:3]])
        ws = gc.WrenchSystem(uni, bi)
        auto, brute = gc.quality(ws, "l1"), gc.quality(ws, "l1", method="brute")
        assert auto.closed == brute.closed
        if not auto.closed or auto.value == 0.0:
            continue
        exact = exact_residual_radius(np.vstack([uni, bi, -bi]))
        assert auto.value == pytest.approx(exact, rel=1e-14, abs=0)
        assert brute.value == pytest.approx(exact, rel=1e-14, abs=0)
        # In the p-norm balls (the radius over the ball's support along the facet normal),
        # the methods agree as closely where the expansion closes (they differed by up to
        # 2e-6; on some of these sets it stops short, and warns).
        for ball in ("box", "cross", 3.0):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", gc.InexactWarning)
                a = gc.quality(ws, "l1", ball=ball)
            if a.bounds[0] == a.bounds[1]:
                b = gc.quality(ws, "l1", ball=ball, method="brute").value
                assert b == pytest.approx(a.value, rel=1e-14, abs=0), ball
        checked += 1


def test_an_offset_near_the_boundary_scores_as_rational_arithmetic():
    """An offset that leaves a ball 1e-9.5 to 1e-7 of the scale around its centre -w, and a task
    set of three wrenches whose nearest is -w: the shifted points round by the shift, so that
    radius was measured to 3e-7. Measured again about the centre, both methods equal rational
    arithmetic on the unshifted points to 1e-14 (seen: 3e-16)."""
    rng = np.random.default_rng(8)
    d, checked = 6, 0
    while checked < 20:
        points = rng.normal(size=(int(rng.integers(8, 12)), d))
        points = points @ np.linalg.qr(rng.normal(size=(d, d)))[0] * 10.0 ** rng.uniform(-3, 3)
        ws = gc.WrenchSystem(points)
        plain = gc.quality(ws, "l1")
        if not plain.closed:
            continue
        gap = 10.0 ** rng.uniform(-9.5, -7) * np.linalg.norm(points, axis=1).max()
        w = -(plain.value - gap) * np.asarray(plain.direction)
        auto = gc.quality(ws, "l1", offset=w)
        brute = gc.quality(ws, "l1", offset=w, method="brute")
        if auto.value == 0.0:
            continue
        exact = exact_residual_radius(points, -w)
        assert auto.value == pytest.approx(exact, rel=1e-14, abs=0)
        assert brute.value == pytest.approx(exact, rel=1e-14, abs=0)
        # A task set whose nearest wrench is that centre: the same radius.
        task = np.vstack([-w, 0.1 * plain.value * rng.normal(size=(2, d))])
        for method in ("auto", "brute"):
            q = gc.quality(ws, "l1", task=task, method=method)
            assert q.value == pytest.approx(exact, rel=1e-14, abs=0), method
        checked += 1


def test_thin_friction_grasps_score_as_rational_arithmetic():
    """Friction grasps near the boundary of closure (mu bisected until the radius is 1e-9.5 to
    1e-7 of the scale), in space (3 and 4 contacts, 4-edge cones) and in the plane (5
    contacts). A cone's edges lie on one 2-plane, so a facet holds several wrenches coplanar
    to rounding, and the hull of the rounded wrenches has several facets there, a few eps of
    the scale apart; a planar grasp's set can be a slab whose two sides tie as closely. One
    plane through d of the points, and the nearest facet as measured, were 1e-9 to 1e-7 off;
    every d-subset's plane solved in double-double, the tied facets' too, gives rational
    arithmetic's radius to 1e-14 (seen: 3e-16) by both methods."""
    rng = np.random.default_rng(21)
    checked = 0
    for m, edges, dim in [(3, 4, 3)] * 8 + [(4, 4, 3)] * 4 + [(5, 2, 2)] * 8:
        ws = near_closure_boundary(rng, m, edges, dim)
        if ws is None:
            continue
        exact = exact_residual_radius(ws.unisense)
        for method in ("auto", "brute"):
            q = gc.quality(ws, "l1", method=method)
            assert q.value == pytest.approx(exact, rel=1e-14, abs=0), (m, method)
        checked += 1
    assert checked >= 12


def test_thin_zonotopes_score_as_rational_arithmetic():
    """chi_max of Gaussian sets thin across a direction off the axes (d = 3, 4 and 6, some with
    bisense wrenches), radii 1e-10 to 1e-6 of the summed norms: support values measured in
    floating point carry a few eps of those norms, and both methods were up to 4e-7 off. The
    facet normals near the measured ones (and their ties), solved in double-double, give
    rational arithmetic's radius to 1e-14 (seen: 3e-16) by both methods."""
    rng = np.random.default_rng(13)
    checked = 0
    while checked < 10:
        d = int(rng.choice([3, 4, 6]))
        points = rng.normal(size=(int(rng.integers(d + 2, d + 5)), d))
        points[:, -1] *= 10.0 ** rng.uniform(-9, -6)
        points = points @ np.linalg.qr(rng.normal(size=(d, d)))[0] * 10.0 ** rng.uniform(-3, 3)
        k = checked % 3
        ws = gc.WrenchSystem(points[k:], points[:k])
        auto = gc.quality(ws, "linf")
        summed = np.linalg.norm(points, axis=1).sum()
        if not auto.closed or auto.value <= 1e-10 * summed:
            continue
        exact = exact_linf_radius(points[k:], points[:k])
        assert auto.value == pytest.approx(exact, rel=1e-14, abs=0)
        brute = gc.quality(ws, "linf", method="brute")
        assert brute.value == pytest.approx(exact, rel=1e-14, abs=0)
        checked += 1


def thin_gaussian_groups(rng: np.random.Generator, fewest: int):
    """Gaussian points in d = 3 or 4 (d + ``fewest`` to d + 5 of them), thin across a random
    direction (1e-9 to 1e-6 of their size), in three random groups."""
    d = int(rng.choice([3, 4]))
    points = rng.normal(size=(int(rng.integers(d + fewest, d + 6)), d))
    points[:, -1] *= 10.0 ** rng.uniform(-9, -6)
    points = points @ np.linalg.qr(rng.normal(size=(d, d)))[0]
    return points, rng.integers(0, 3, size=len(points))


def test_thin_sums_of_hulls_score_as_rational_arithmetic():
    """chi_hyb per contact of friction grasps near the boundary of closure (3 contacts, 4-edge
    cones; planar ones with 2-edge cones, slabs whose two sides tie), and of thin Gaussian sets
    in groups, some with bisense wrenches: radii 1e-10 to 1e-6 of the scale were up to 4e-7
    off. The normals to the summands' edges near the measured normals, solved in
    double-double, give rational arithmetic's radius to 1e-14 (seen: 4e-16), in the Euclidean
    and the cross-polytope ball."""
    rng = np.random.default_rng(21)
    checked = {"friction": 0, "planar": 0, "gaussian": 0}
    while min(checked.values()) < 4:
        kind = min(checked, key=checked.get)
        if kind == "gaussian":
            points, groups = thin_gaussian_groups(rng, fewest=3)
            k = checked[kind] % 3
            ws = gc.WrenchSystem(points[k:], points[:k], contact=groups)
            uni, bi, ug, bg = points[k:], points[:k], groups[k:], groups[:k]
        else:
            ws = near_closure_boundary(rng, *((3, 4, 3) if kind == "friction" else (4, 2, 2)))
            if ws is None:
                continue
            uni, bi, ug, bg = ws.unisense, None, ws.contact, ()
        summed = np.linalg.norm(points if kind == "gaussian" else uni, axis=1).sum()
        if gc.quality(ws, "hybrid").value <= 1e-10 * summed:
            continue  # open, or below the tolerance: the radius 0 stands
        for ball in (None, "cross"):
            q = gc.quality(ws, "hybrid", ball=ball)
            exact = exact_hybrid_radius(uni, ug, bi, bg, ball=ball)
            assert q.value == pytest.approx(exact, rel=1e-14, abs=0), (kind, ball)
        checked[kind] += 1


def test_thin_offsets_score_as_rational_arithmetic():
    """chi_max and chi_hyb about an offset's ball centre c (a point of G) on Gaussian sets thin
    across a direction off the axes (d = 3 and 4, in groups for hybrid): h(u) and u.c are of
    the set's size and their difference of the radius, 1e-9 to 1e-6 of it, so both methods
    were up to 1e-7 off and apart. Measured again in double-double (the support and u.c
    summed in it), they give rational arithmetic's radius to 1e-14 (seen: 3e-16)."""
    rng = np.random.default_rng(1)
    checked = 0
    while checked < 12:
        points, groups = thin_gaussian_groups(rng, fewest=2)
        ws = gc.WrenchSystem(points, contact=groups)
        metric = ("linf", "hybrid")[checked % 2]
        if metric == "linf":
            centre = rng.uniform(0, 0.2, size=len(points)) @ points
        else:
            picks = [rng.choice(np.nonzero(groups == g)[0]) for g in np.unique(groups)]
            centre = sum(rng.uniform(0, 0.5) * points[i] for i in picks)
        q = gc.quality(ws, metric, offset=-centre)
        if not q.closed or q.value <= 1e-10 * np.linalg.norm(points, axis=1).sum():
            continue
        own = np.arange(len(points)) if metric == "linf" else groups
        exact = exact_hybrid_radius(points, own, centre=centre)
        assert q.value == pytest.approx(exact, rel=1e-14, abs=0), metric
        if metric == "linf":
            brute = gc.quality(ws, metric, offset=-centre, method="brute")
            assert brute.value == pytest.approx(exact, rel=1e-14, abs=0)
        checked += 1


@pytest.mark.parametrize("kind", ["gaussian", "planar"])
def test_offsets_in_the_cross_ball_and_about_planar_grasps_are_exact(kind):
    """chi_max and chi_hyb about an offset's ball centre: Gaussian sets thin across a direction
    off the axes in the cross-polytope ball (the ball's ratio offset/|u|_inf stretches the
    expansion's tolerance by up to sqrt(d), so 3 of 100 ended with brackets 2-3 % wide and a
    warning), and planar friction grasps near closure in both balls (the expansion had
    stopped at its 1e-9 relative gap short of the final facet: 8e-10 off, no warning). Both
    now end on the facet and are measured again: rational arithmetic's radius to 1e-14."""
    rng = np.random.default_rng(5 if kind == "gaussian" else 3)
    checked = 0
    for _ in range(100 if kind == "gaussian" else 60):
        if kind == "gaussian":
            points, groups = thin_gaussian_groups(rng, fewest=2)
            ws = gc.WrenchSystem(points, contact=groups)
        else:
            ws = near_closure_boundary(rng, int(rng.integers(3, 6)), 2, 2)
            if ws is None:
                continue
            points, groups = ws.unisense, np.asarray(ws.contact)
        centre = rng.uniform(0, 0.2, size=len(points)) @ points
        picks = [rng.choice(np.nonzero(groups == g)[0]) for g in np.unique(groups)]
        group_centre = sum(rng.uniform(0, 0.5) * points[i] for i in picks)
        summed = np.linalg.norm(points, axis=1).sum()
        for metric, c in (("linf", centre), ("hybrid", group_centre)):
            for ball in ("cross",) if kind == "gaussian" else (None, "cross"):
                q = gc.quality(ws, metric, offset=-c, ball=ball)
                if not q.closed or q.value <= 1e-10 * summed:
                    continue
                own = np.arange(len(points)) if metric == "linf" else groups
                exact = exact_hybrid_radius(points, own, ball=ball, centre=c)
                assert q.value == pytest.approx(exact, rel=1e-14, abs=0), (metric, ball)
                assert q.bounds == (q.value, q.value)
                checked += 1
    assert checked >= 60


def thin_grasps_and_rotations(rng):
    """Friction grasps near the boundary of closure (3 contacts, 4 edges), each with a random
    rotation of R⁶, without end."""
    while True:
        ws = near_closure_boundary(rng, 3, 4, 3)
        if ws is not None:
            yield ws, np.linalg.qr(rng.normal(size=(6, 6)))[0]


def ellipsoid(rotation, stretch):
    """The symmetric matrix with eigenvectors `rotation`'s columns and eigenvalues `stretch`."""
    a = (rotation * stretch) @ rotation.T
    return 0.5 * (a + a.T)


def test_thin_grasps_in_ellipsoids_score_as_rational_arithmetic():
    """Friction grasps near the boundary of closure in an ellipsoid A·B, A invertible or flat
    (a section): mapped by A⁻¹ the wrenches were rounded, and in a flat A the radius was not
    measured again, so `l1` was up to 2e-8 off and `linf` and `hybrid` up to 6e-7. Such a
    radius is now measured in wrench coordinates, the ratio c / |A n| of refined facets:
    rational arithmetic's to 1e-14 (seen: 4e-16), by both methods."""
    rng = np.random.default_rng(3)
    checked = 0
    for ws, rotation in thin_grasps_and_rotations(rng):
        if checked >= 12:
            break
        for flat in (False, True):
            stretch = rng.uniform(0.5, 2, size=6)
            stretch[:3] *= not flat
            a = ellipsoid(rotation, stretch)
            summed = np.linalg.norm(ws.unisense, axis=1).sum()
            for metric in ("l1", "linf", "hybrid"):
                q = gc.quality(ws, metric, ball=a)
                if not q.closed or q.value <= 1e-10 * summed:
                    continue
                if metric == "l1":
                    exact = exact_residual_radius(ws.unisense, shape=a)
                else:
                    own = np.arange(len(ws.unisense)) if metric == "linf" else ws.contact
                    exact = exact_hybrid_radius(ws.unisense, own, ball=a)
                assert q.value == pytest.approx(exact, rel=1e-14, abs=0), (metric, flat)
                if metric != "hybrid":
                    brute = gc.quality(ws, metric, ball=a, method="brute")
                    assert brute.value == pytest.approx(exact, rel=1e-14, abs=0), (metric, flat)
                checked += 1


def test_ellipsoids_of_any_size_and_conditioning_score_as_rational_arithmetic():
    """`r(c·A) = r(A) / c`. The engines' tolerances are relative to the wrenches' scale, so
    they measured the ratio `c_f / |A n_f|` as a facet's distance only for λ_max(A) near 1:
    with A 100 times larger a thin grasp's radius (1e-11) was reported 0, 1e-4 times smaller
    it was not measured again (1e-7 off), and along an eigenvalue 1e-6 of the largest not
    either (2e-9 off). A is now scaled by a power of two to λ_max in [1, 2), whether a radius
    is measured again is decided by its facet's distance, r·|A n|, and a mapped radius is
    measured again in wrench coordinates where r·λ_min (not r·λ_max) is small."""
    rng = np.random.default_rng(11)
    for ws, rotation in itertools.islice(thin_grasps_and_rotations(rng), 3):
        for size, spread in ((1e-4, 1.0), (1e4, 1.0), (1.0, 1e-6)):
            stretch = size * rng.uniform(0.5, 2, size=6) * spread ** rng.uniform(0, 1, size=6)
            a = ellipsoid(rotation, stretch)
            runs = (("l1", "auto"), ("l1", "brute"), ("linf", "auto"), ("hybrid", "auto"))
            for metric, method in runs:
                q = gc.quality(ws, metric, ball=a, method=method)
                assert q.closed and q.value > 0, (metric, size, spread)
                if metric == "l1":
                    exact = exact_residual_radius(ws.unisense, shape=a)
                else:
                    own = np.arange(len(ws.unisense)) if metric == "linf" else ws.contact
                    exact = exact_hybrid_radius(ws.unisense, own, ball=a)
                assert q.value == pytest.approx(exact, rel=1e-13, abs=0), (metric, size, spread)
                assert q.bounds == (q.value, q.value)
                doubled = gc.quality(ws, metric, ball=a * 2.0**40, method=method)
                assert doubled.value == q.value * 2.0**-40
            # About an offset the radius is larger (1e-3), but mapped by A⁻¹ the wrenches are
            # rounded by eps·S/λ_min: it was 4e-9 off along an eigenvalue 1e-6 of the largest.
            centre = rng.uniform(0, 0.3, size=len(ws.unisense)) @ ws.unisense * 1e-3
            exact = exact_residual_radius(ws.unisense, center=centre, shape=a)
            for method in ("auto", "brute"):
                q = gc.quality(ws, "l1", ball=a, offset=-centre, method=method)
                assert q.value == pytest.approx(exact, rel=1e-10, abs=0), (method, size, spread)


def test_a_radius_below_the_tolerance_is_bracketed_by_the_chain():
    # 1000 wrenches in a slab 2e-8 thick: r_linf = 2e-8 lies below the zonotope's tolerance
    # (1e-11 of ~2100), but the hull's l1 radius, at the input's scale, does not: the paper's
    # chain l1 <= r <= n l1 brackets it, with the support bound of the tolerance.
    ws = gc.WrenchSystem(slab(1000, 1e-8))
    l1 = gc.quality(ws, "l1").value
    assert l1 > 0
    for metric in ("linf", "hybrid"):
        with pytest.warns(gc.InexactWarning, match=rf"too thin .*{metric}: bounds = \("):
            q = gc.quality(ws, metric)
        lo, hi = q.bounds
        assert q.closed and q.value == hi
        assert lo == l1 <= 2e-8 <= hi < 2.2e-8
    with pytest.warns(gc.InexactWarning, match="1 of 1 grasps"):
        v = gc.quality_batch(ws.unisense[None], "linf")
    assert v[0] == hi
    # The chain holds in every ball; in another ball such a radius was an exact 0, below the
    # hull's radius. The slab's sides (normal e6, offset 2e-8) are the nearest facets; the
    # support that ended the expansion bounds r·h_B, so r by the tolerance over B's inradius.
    stretched = np.diag([1.0, 1, 1, 1, 1, 2])
    for ball, side, inradius in (("box", 1, 1), ("cross", 1, 6**-0.5), (stretched, 2, 1)):
        l1 = gc.quality(ws, "l1", ball=ball).value
        for metric in ("linf", "hybrid"):
            with pytest.warns(gc.InexactWarning, match=rf"too thin .*{metric}: bounds = \("):
                q = gc.quality(ws, metric, ball=ball)
            lo, hi = q.bounds
            assert q.closed and q.value == hi
            assert lo == l1 <= 2e-8 / side <= hi < 2.2e-8 / inradius
    # The reference enumeration brackets it the same way (it had scored an exact 0): 300
    # wrenches in R³, a slab 2e-9 thick (r_linf = 2e-9, its tolerance 3.7e-9).
    w = np.random.default_rng(300).normal(size=(300, 3))
    w[:, 2] = 0.0
    w[:2, 2], w[2:4, 2] = 1e-9, -1e-9
    ws = gc.WrenchSystem(w)
    for ball, side in ((None, 1), ("box", 1), (np.diag([1.0, 1, 2]), 2)):
        l1 = gc.quality(ws, "l1", ball=ball).value
        with pytest.warns(gc.InexactWarning, match=r"too thin .*linf: bounds = \("):
            brute = gc.quality(ws, "linf", ball=ball, method="brute")
        with pytest.warns(gc.InexactWarning):
            auto = gc.quality(ws, "linf", ball=ball)
        assert brute.closed and brute.bounds == auto.bounds
        lo, hi = brute.bounds
        assert lo == pytest.approx(l1, rel=1e-15) and l1 <= 2e-9 / side <= brute.value == hi


def test_batch_is_bit_identical_across_workers(rng):
    arr = np.stack([sphere_grasp(rng, 4, 8).unisense for _ in range(64)])
    a = gc.quality_batch(arr, "l1", workers=1)
    b = gc.quality_batch(arr, "l1", workers=2)
    c = gc.quality_batch(arr, "l1")
    assert a.tobytes() == b.tobytes() == c.tobytes()
    np.testing.assert_array_equal(a, [gc.quality(gc.WrenchSystem(x)).value for x in arr])
    groups = np.repeat(np.arange(4), 8)
    h = gc.quality_batch(arr, "hybrid", groups=groups, workers=2)
    np.testing.assert_array_equal(
        h, [gc.quality(gc.WrenchSystem(x, contact=groups), "hybrid").value for x in arr]
    )


@pytest.mark.parametrize("seed", range(3))
def test_task_sets_for_every_metric(seed):
    """conv(T) ⊕ r·B ⊆ G: the engine's task radius equals the smallest Qhull radius of G - t
    (hybrid: the Minkowski-sum vertices; l1/linf also against the reference enumeration),
    and l2's bracket holds it between those of the offsets."""
    rng = np.random.default_rng(700 + seed)
    for _ in range(12):
        ws = sphere_grasp(rng, int(rng.integers(3, 5)), int(rng.integers(3, 5)))
        g = hull_radius(hull_points(ws))
        task = rng.normal(size=(int(rng.integers(2, 6)), ws.dim)) * 0.3 * g
        verts = minkowski_vertices(ws, ws.contact)
        q = gc.quality(ws, "hybrid", task=task)
        ref = max(0.0, min(hull_radius(verts - t) for t in task))
        assert q.value == pytest.approx(ref, rel=1e-9, abs=1e-12)
        assert q.closed == gc.closure(ws).closed
        for metric in ("l1", "linf"):
            auto = gc.quality(ws, metric, task=task)
            brute = gc.quality(ws, metric, task=task, method="brute")
            assert auto.value == pytest.approx(brute.value, rel=1e-9, abs=1e-12)
        l2 = gc.quality(ws, "l2", task=task)
        each = [gc.quality(ws, "l2", offset=-t) for t in task]
        assert l2.value == pytest.approx(min(e.value for e in each), rel=1e-12, abs=1e-15)
        assert l2.bounds[0] <= l2.value <= l2.bounds[1] + 1e-15


def test_a_system_without_wrenches_holds_the_zero_wrench_about_any_offset_or_task():
    """No wrenches, or only zero ones: G = {0} for every metric and method, so about an offset
    or a task `signed` is minus the farthest task wrench's norm. `l1`'s expansion indexed its
    empty point set (a panic, "internal error"), and its enumeration reported 0."""
    task = np.array([[1.0, 2, 0, 0, 0, 2], [0, 0, 1, 0, 0, 0]])
    for ws in (gc.WrenchSystem(np.zeros((0, 6))), gc.WrenchSystem(np.zeros((3, 6)))):
        for metric in ("l1", "linf", "hybrid", "l2"):
            methods = ("auto", "brute") if metric in ("l1", "linf") else ("auto",)
            for method, (kw, far) in itertools.product(
                methods, [({"offset": -task[0]}, 3.0), ({"task": task}, 3.0), ({}, 0.0)]
            ):
                q = gc.quality(ws, metric, method=method, **kw)
                assert (q.value, q.closed) == (0.0, False)
                assert q.signed == pytest.approx(-far, rel=1e-15), (metric, method, kw)
    values = gc.quality_batch(np.zeros((2, 0, 6)), "l1", task=task)
    np.testing.assert_array_equal(values, [0.0, 0.0])
    ragged = gc.quality_batch([gc.WrenchSystem(np.zeros((0, 6)))], "l1", offset=task[0])
    np.testing.assert_array_equal(ragged, [0.0])


def test_grasps_whose_wolfe_point_stops_short_of_the_origin():
    """Five random 4 x 8 grasps (origin well inside, r = 0.004..0.07) where Wolfe's algorithm
    stops at |x| ~ 1e-7 instead of 0: the outside probe must not take them for open grasps."""
    grasps = np.load(pathlib.Path(__file__).with_name("data") / "interior_origin_grasps.npy")
    for w in grasps:
        q = gc.quality(gc.WrenchSystem(w))
        assert q.closed and q.value == pytest.approx(hull_radius(w), rel=1e-9)
    np.testing.assert_allclose(
        gc.quality_batch(grasps), [hull_radius(w) for w in grasps], rtol=1e-9
    )


# Closure grasps whose exact-cone expansion used to stop on a failed insertion before enclosing
# the origin, and so reported them open (value 0) although a linearised cone inside the exact
# one scores them positive (found by 3000 random grasps; the expansion now retries from a
# second start).
STOPPED_EARLY = [
    (
        [
            [0.17362835192703588, -0.7929162352735882, 0.5840693787955856],
            [0.050993556942496604, -0.9522588185304434, -0.3010029894890691],
            [-0.02740107248082386, 0.9975060553303112, 0.06504499063158205],
            [-0.29318238132012364, 0.9250155156210392, -0.24164102951238348],
            [-0.2769868063878985, 0.9136203942512588, -0.29761734542060436],
            [0.037199682591264736, 0.6278345126402756, -0.7774573997029399],
        ],
        0.4095583138906388,
    ),
    (
        [
            [-0.6411150466853094, 0.7155206435927347, 0.27749181160231023],
            [0.7549782409377671, -0.41723610331023064, 0.5058872303241201],
            [0.06022662367599228, 0.9918350421883004, 0.11240997681666312],
            [0.8507495199668619, -0.4045362600080593, 0.3355229777747656],
            [-0.7314678824994603, 0.5543958588777331, 0.39698862519091965],
        ],
        0.8158338822120195,
    ),
    (
        [
            [0.13290324591225702, 0.8439286003405194, -0.519731896994285],
            [-0.09712563463950176, 0.4446028195038453, -0.8904464857503258],
            [0.19503343991873437, 0.5394504182468258, 0.819118552815641],
            [0.8573108108717274, 0.42319912092912854, 0.2931222912152434],
        ],
        0.6367528952654002,
    ),
    (
        [
            [0.6141980715328382, -0.15849389771231104, -0.7730720621735739],
            [0.008514445609726994, 0.5054917368655459, 0.8627894344372865],
            [0.3684512233097203, 0.1255393778157541, 0.9211316738985822],
            [-0.5055228571834467, 0.09425508601913683, -0.8576494736339606],
        ],
        0.8598150419474526,
    ),
    (
        [
            [-0.014136922159593664, 0.25262875255470557, -0.967460004762216],
            [0.6863952514640108, 0.47609028137943976, -0.5497268437539713],
            [-0.5431214811652936, -0.5194719944103737, 0.6596725731149707],
            [0.7988223132706715, 0.07886771136824633, 0.5963747110034328],
            [-0.9369550111156133, 0.34793823614930425, 0.03246984709930102],
        ],
        0.5897953140670099,
    ),
    # Two grasps whose expansions stopped on slivers (a point on a ridge's affine hull) and
    # reported open grasps, and one on which a slot search indexed out of bounds (an internal
    # error), in the build before the sliver check.
    (
        [
            [-0.4145920599416994, -0.4329735056881583, -0.8004045022395891],
            [0.6663375587254604, -0.014237499276147763, 0.745514286547317],
            [0.689984180669019, 0.6202667748360459, 0.3730830449926564],
        ],
        0.393254343666414,
    ),
    (
        [
            [0.46573566355247104, -0.8573106386903515, 0.21933709326897047],
            [0.48055662973494423, -0.7649683649957603, 0.42882248795218897],
            [0.9726121881525688, -0.21967350311223605, 0.07595448299784759],
            [0.7586548935174858, 0.6201547433112721, 0.1996267689727574],
            [0.2968897480516689, -0.905610701402035, -0.3028625678553403],
        ],
        0.9128103752932928,
    ),
    (
        [
            [0.7779429358000615, 0.10956024602025549, -0.6187094157443883],
            [-0.9276984018861628, 0.19544980810107293, 0.318080253475618],
            [0.15092613164307705, -0.8087209122993754, -0.5684995943683009],
            [0.3876034053730347, -0.6897683866740582, -0.6115416362671423],
            [0.9464201928485916, -0.31612003814072054, -0.0660071212396377],
            [0.7749807008508235, 0.5576269237957748, -0.29741742915778746],
            [-0.3094604498098054, 0.9265207779688249, -0.21399410738512437],
        ],
        0.6646997878666061,
    ),
]


@pytest.mark.parametrize(("points", "mu"), STOPPED_EARLY)
def test_exact_cones_of_grasps_that_stopped_early(points, mu):
    p = np.array(points)
    exact = gc.exact_cone_quality(p, -p, mu=mu)
    inscribed = gc.quality(gc.contact_wrenches(p, -p, model="friction", mu=mu, edges=8), "l1")
    assert inscribed.value > 0
    assert exact.closed
    assert inscribed.value <= exact.bounds[1] * (1 + 1e-9)


def test_exact_cones_that_the_expansion_cannot_finish():
    # 4 contacts whose exact-cone expansion stops on a rounding failure before its inner
    # polytope encloses the origin (it was reported open). Linearisations complete the
    # bracket: checked here against 256-edge ones, inscribed (below r) and circumscribed
    # (above r: the disc's polygon at the same height, mu / cos(pi / k)).
    p = np.array(
        [
            [0.4693044775545031, 0.5887956412519737, 0.6580828216797425],
            [-0.8891728321125395, 0.09949683403365851, -0.44662294460791474],
            [-0.49423437732808634, 0.638676881121299, 0.5897662433441649],
            [-0.6074773936869052, 0.6147256339274212, 0.5030741606879596],
        ]
    )
    mu, k = 0.4888250154711652, 256
    exact = gc.exact_cone_quality(p, -p, mu=mu)
    inner = gc.quality(gc.contact_wrenches(p, -p, model="friction", mu=mu, edges=k), "l1")
    wide = mu / np.cos(np.pi / k)
    ws = gc.contact_wrenches(p, -p, model="friction", mu=wide, edges=k)
    stretch = np.sqrt((1 + wide**2) / (1 + mu**2))
    outer = gc.quality(gc.WrenchSystem(ws.unisense * stretch, ws.bisense), "l1")
    assert exact.closed and inner.closed
    lo, hi = exact.bounds
    assert 0 < lo <= hi == exact.value
    assert inner.value <= hi * (1 + 1e-9)
    assert lo <= outer.value * (1 + 1e-9)
    assert hi - lo <= 1e-3 * hi  # the 1024-edge linearisation's gap, ~5e-6 of the scale


# Five contacts on a great circle with wide cones (mu = 2): the linearised hulls' facets hold
# whole cone polygons, triangulated into so many simplices that the expansion reaches its
# 2 000 000 facets after ~450 support queries (128 edges and up; 64 edges finish in 0.2 s).
# The exact cones' expansion stops the same way, a bracket of ~7e-4 relative.
EQUATOR = np.array(
    [
        [-0.8741303722744185, -0.4856913549440494, 0.0],
        [-0.46821607701262336, 0.8836140023940935, 0.0],
        [-0.15864683165927757, -0.9873353952960832, 0.0],
        [0.927635155274082, -0.3734876419637329, 0.0],
        [0.915200867281996, 0.4029979807967807, 0.0],
    ]
)


def test_cones_whose_expansion_reaches_its_limits_warn():
    with pytest.warns(gc.InexactWarning, match="l1: bounds"):
        exact = gc.exact_cone_quality(EQUATOR, -EQUATOR, mu=2.0)
    lo, hi = exact.bounds
    assert exact.closed and 0 < lo < hi == exact.value and hi - lo > 1e-4 * hi
    coarse = gc.contact_wrenches(EQUATOR, -EQUATOR, model="friction", mu=2.0, edges=64)
    inscribed = gc.quality(coarse, "l1")  # exact, and below the exact cones' radius
    assert inscribed.bounds[0] == inscribed.bounds[1] <= hi
    fine = gc.contact_wrenches(EQUATOR, -EQUATOR, model="friction", mu=2.0, edges=128)
    with pytest.warns(gc.InexactWarning, match="l1: bounds"):
        q = gc.quality(fine, "l1")
    assert inscribed.value <= q.value and q.bounds[0] <= hi


def test_a_small_distance_to_a_thin_set_keeps_its_digits():
    # Four points 2.6e-8 of their size from collinear; the origin is 1.66e-9 of the scale
    # outside (rational arithmetic on these doubles). Wolfe's iteration used to stop at a gap
    # measured against the scale squared and report a distance 9x too large.
    w = np.array(
        [
            [-9.77093511189626e-05, -0.00020253666898143097],
            [9.764476250002226e-05, 0.00020240274279390643],
            [0.00019341617824607666, 0.000400922362978729],
            [9.024083964512756e-05, 0.00018705557389666773],
        ]
    )
    scale = np.linalg.norm(w, axis=1).max()
    q = gc.quality(gc.WrenchSystem(w), "l1")
    assert not q.closed and q.value == 0.0
    assert q.signed == pytest.approx(-7.378945892249478e-13, abs=1e-12 * scale)


@pytest.mark.parametrize("metric", ["linf", "hybrid", "l2"])
def test_open_grasps_are_on_the_boundary_of_the_sets_that_hold_the_origin(rng, metric):
    # These sets hold the origin (all forces zero), so an open grasp has r = 0 and a weakest
    # direction u along which the set's support is 0: no wrench has u·w > 0. The closure
    # test's escape gives it (an expansion had to close its bracket on 0: 0.4-1.3 ms).
    seen = 0
    for _ in range(60):
        ws = sphere_grasp(rng, int(rng.integers(2, 5)), int(rng.integers(3, 9)))
        if gc.closure(ws).closed:
            continue
        seen += 1
        q = gc.quality(ws, metric)
        assert (q.value, q.signed, q.closed, q.bounds) == (0.0, 0.0, False, (0.0, 0.0))
        assert np.linalg.norm(q.direction) == pytest.approx(1.0)
        scale = np.linalg.norm(ws.unisense, axis=1).max()
        assert np.max(ws.unisense @ q.direction) <= 1e-9 * scale
        if metric == "linf" and len(ws) <= 16:
            assert gc.quality(ws, metric, method="brute").value == 0.0
    assert seen > 10
