"""Test-case generators and independent oracles (scipy) shared by the test modules."""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import numpy as np
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, QhullError

import graspcore as gc


def hull_radius(points: np.ndarray) -> float:
    """Residual radius of conv(points) by Qhull: min facet offset (0 if the origin is not
    interior or the set is flat)."""
    try:
        hull = ConvexHull(points)
    except QhullError:
        return 0.0
    r = float(np.min(-hull.equations[:, -1]))
    return max(r, 0.0)


def sphere_grasp(rng: np.random.Generator, m: int, edges: int, mu: float = 0.5, planar=False):
    """``m`` random contacts on the unit sphere (circle when planar), inward normals."""
    s = 2 if planar else 3
    p = rng.normal(size=(m, s))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    return gc.contact_wrenches(p, -p, model="friction", mu=mu, edges=edges)


def near_closure_boundary(
    rng: np.random.Generator, m: int, edges: int, dim: int = 3
) -> gc.WrenchSystem | None:
    """A thin set: a Coulomb grasp of ``m`` contacts at random points of the unit sphere
    (``dim`` 3) or circle (2) with inward normals, ``edges``-edge cones and a random torque
    origin, its mu bisected until its ``l1`` radius is 1e-9.5 to 1e-7 of its largest wrench
    norm. None when the grasp is not closure at mu = 2."""
    points = rng.normal(size=(m, dim))
    points /= np.linalg.norm(points, axis=1, keepdims=True)
    center = 0.3 * rng.normal(size=dim)

    def grasp(mu):
        return gc.contact_wrenches(
            points, -points, model="friction", mu=mu, edges=edges, center=center
        )

    if not gc.quality(grasp(2.0), "l1").closed:
        return None
    target = 10.0 ** rng.uniform(-9.5, -7)
    open_mu, closed_mu = 0.0, 2.0
    for _ in range(80):
        mu = 0.5 * (open_mu + closed_mu)
        ws = grasp(mu)
        v = gc.quality(ws, "l1").value
        if v <= 0:
            open_mu = mu
            continue
        closed_mu = mu
        if v < target * np.linalg.norm(ws.unisense, axis=1).max():
            break
    return grasp(closed_mu)


def slab(n: int, t: float) -> np.ndarray:
    """``(n, 6)`` Gaussian wrenches (seeded by n) in the hyperplane x6 = 0, but for two at
    x6 = t and two at -t: the t = 1 set under diag(1, ..., 1, t), exactly, so every radius and
    ray length along e6 scales with t, and the zonotope's nearest facets are the slab's sides
    (r_linf = r_hyb = 2t)."""
    w = np.random.default_rng(n).normal(size=(n, 6))
    w[:, 5] = 0.0
    w[:2, 5] = t
    w[2:4, 5] = -t
    return w


def lp_closure(uni: np.ndarray, bi: np.ndarray) -> bool:
    """Closure by scipy's LP: max s with W f = 0, s <= f_uni <= 1, |f_bi| <= 1, plus rank."""
    d = uni.shape[1] if uni.size else bi.shape[1]
    w = np.concatenate([bi, uni]).T
    if w.shape[1] == 0 or np.linalg.matrix_rank(w, tol=1e-9 * max(1.0, np.abs(w).max())) < d:
        return False
    k, n = bi.shape[0], uni.shape[0]
    if n == 0:
        return True
    # variables: f (k + n), s ; maximise s
    c = np.zeros(k + n + 1)
    c[-1] = -1.0
    a_eq = np.hstack([w, np.zeros((d, 1))])
    a_ub = np.zeros((n, k + n + 1))
    a_ub[:, k : k + n] = -np.eye(n)
    a_ub[:, -1] = 1.0
    bounds = [(-1, 1)] * k + [(0, 1)] * n + [(None, 1)]
    res = linprog(
        c, A_ub=a_ub, b_ub=np.zeros(n), A_eq=a_eq, b_eq=np.zeros(d), bounds=bounds, method="highs"
    )
    assert res.status == 0, res.message
    return bool(-res.fun > 1e-9)


def linprog_ray(points: np.ndarray, b: np.ndarray) -> float:
    """max lam s.t. sum alpha_i x_i = lam b, alpha >= 0, sum alpha = 1."""
    n, d = points.shape
    c = np.zeros(n + 1)
    c[-1] = -1.0
    a_eq = np.zeros((d + 1, n + 1))
    a_eq[:d, :n] = points.T
    a_eq[:d, -1] = -b
    a_eq[d, :n] = 1.0
    b_eq = np.zeros(d + 1)
    b_eq[d] = 1.0
    res = linprog(c, A_eq=a_eq, b_eq=b_eq, bounds=[(0, None)] * n + [(None, None)], method="highs")
    return float(-res.fun) if res.status == 0 else -np.inf


def exact_ray(points: np.ndarray, b: np.ndarray) -> Fraction | None:
    """λ* of the given floats in exact arithmetic: the largest λ over the d-subsets of points
    whose hull holds λ·b (None when the line misses every one)."""
    n, d = points.shape
    p = [[Fraction(float(x)) for x in row] for row in points]
    direction = [Fraction(float(x)) for x in b]
    best = None
    for subset in itertools.combinations(range(n), d):
        # Unknowns: the d weights and λ; rows: Σ α_i p_i - λ b = 0 and Σ α_i = 1.
        rows = [[p[i][r] for i in subset] + [-direction[r], Fraction(0)] for r in range(d)]
        rows.append([Fraction(1)] * d + [Fraction(0), Fraction(1)])
        solution = _solve_exactly(rows)
        if solution is not None and all(w >= 0 for w in solution[:d]):
            best = solution[d] if best is None else max(best, solution[d])
    return best


def exact_residual_radius(
    points: np.ndarray, center: np.ndarray | None = None, shape: np.ndarray | None = None
) -> float:
    """The residual radius of conv(points) about ``center`` (default the origin) for a hull
    that holds it in its interior (the caller checks), to the rounding of its last square
    root (the points less the centre exactly, not rounded); in the ellipsoid A·B of a
    symmetric ``shape`` A, a facet a·x = 1 is 1/|A a| away. The hyperplanes
    through d of the points, nearest first by float arithmetic, are checked in exact
    arithmetic until one is a facet (every point on or below it), and the facets within 1e-6
    of it decide. Unlike Qhull or the tolerant enumeration, a plane that misses a point by a
    hair is no facet, which thin sets need."""
    n, d = points.shape
    center = np.zeros(d) if center is None else np.asarray(center, dtype=float)
    exact = [
        [Fraction(float(x)) - Fraction(float(c)) for x, c in zip(row, center)] for row in points
    ]
    points = points - center
    subsets = np.array(list(itertools.combinations(range(n), d)))
    rows = points[subsets]
    regular = np.abs(np.linalg.det(rows)) > 0
    subsets, rows = subsets[regular], rows[regular]
    normals = np.linalg.solve(rows, np.ones((len(rows), d, 1)))[..., 0]  # n·x = 1 on the plane
    shape = np.eye(d) if shape is None else np.asarray(shape, dtype=float)
    exact_shape = [[Fraction(float(x)) for x in row] for row in shape]
    distance = 1.0 / np.maximum(np.linalg.norm(normals @ shape, axis=1), 1e-300)
    beyond = (normals @ points.T).max(axis=1) - 1.0
    # The float test only passes planes on: its rounding grows with the normal's length (the
    # inverse of the plane's distance), which a set thin against its size makes large.
    rounding = 1e-12 * np.abs(normals).sum(axis=1) * np.abs(points).max()
    found = None
    for k in np.argsort(distance):
        if beyond[k] > 1e-6 + rounding[k] or (
            found is not None and distance[k] > found * (1 + 1e-6)
        ):
            if found is not None and distance[k] > found * (1 + 1e-6):
                break
            continue
        normal = _solve_exactly([exact[i][:] + [Fraction(1)] for i in subsets[k]])
        if normal is None:
            continue  # singular in exact arithmetic (a plane through the origin)
        if max(sum(a * x for a, x in zip(normal, row)) for row in exact) <= 1:
            stretched = [sum(x * a for x, a in zip(row, normal)) for row in exact_shape]
            r = 1.0 / math.sqrt(float(sum(x * x for x in stretched)))
            found = r if found is None else min(found, r)
    assert found is not None, "no facet: the origin is not interior"
    return found


def _solve_exactly(rows: list[list[Fraction]]) -> list[Fraction] | None:
    """The solution of a square system given as augmented rows, or None when singular."""
    k = len(rows)
    for c in range(k):
        pivot = next((r for r in range(c, k) if rows[r][c] != 0), None)
        if pivot is None:
            return None
        rows[c], rows[pivot] = rows[pivot], rows[c]
        for r in range(k):
            if r != c and rows[r][c] != 0:
                f = rows[r][c] / rows[c][c]
                rows[r] = [a - f * e for a, e in zip(rows[r], rows[c])]
    return [rows[i][k] / rows[i][i] for i in range(k)]


def exact_linf_radius(unisense: np.ndarray, bisense: np.ndarray | None = None) -> float:
    """chi_max's radius min_u h(u) / |u|, h(u) = sum |u.b| + sum max(0, u.w), for a zonotope
    that holds the origin in its interior (the caller checks), to the rounding of its last
    square root: the normals to d - 1 of the generators, nearest first by float arithmetic,
    are solved in exact arithmetic (cofactors), and h summed exactly along those within 1e-6
    of the float minimum (plus the float error of h)."""
    unisense = np.asarray(unisense, dtype=float)
    d = unisense.shape[1]
    bisense = np.zeros((0, d)) if bisense is None else np.asarray(bisense, dtype=float)
    gens = np.vstack([bisense, unisense])
    n_bi = len(bisense)
    exact = [[Fraction(float(x)) for x in row] for row in gens]

    def support(u):
        t = gens @ u
        return np.abs(t[:n_bi]).sum() + np.maximum(t[n_bi:], 0.0).sum()

    candidates = []
    for s in itertools.combinations(range(len(gens)), d - 1):
        rows = gens[list(s)]
        if np.linalg.matrix_rank(rows) < d - 1:
            continue
        u = np.linalg.svd(rows)[2][-1]
        candidates += [(support(u), s, 1), (support(-u), s, -1)]
    candidates.sort(key=lambda c: c[0])
    limit = candidates[0][0] * (1 + 1e-6) + 1e-13 * np.abs(gens).sum()
    best = None
    for h, s, sign in candidates:
        if h > limit:
            break
        normal = _cofactor_normal([exact[i] for i in s])
        if normal is None:
            continue
        u = sign * np.linalg.svd(gens[list(s)])[2][-1]
        if np.dot([float(x) for x in normal], u) < 0:
            normal = [-x for x in normal]
        terms = [sum(a * x for a, x in zip(normal, row)) for row in exact]
        h_exact = sum(abs(t) for t in terms[:n_bi]) + sum(t for t in terms[n_bi:] if t > 0)
        r2 = h_exact * h_exact / sum(x * x for x in normal)
        best = r2 if best is None else min(best, r2)
    assert best is not None and best > 0, "the origin is not interior"
    return math.sqrt(float(best))


def exact_hybrid_radius(
    unisense: np.ndarray,
    groups,
    bisense: np.ndarray | None = None,
    bisense_groups=(),
    ball: str | np.ndarray | None = None,
    centre: np.ndarray | None = None,
) -> float:
    """chi_hyb's radius min_u (h(u) - u.c) / |u|_* about ``centre`` c (default the origin; an
    offset w's ball is centred at -w) in the ball's dual norm (Euclidean, "box", "cross", or
    |A u| for an ellipsoid's symmetric matrix A), h(u) = sum over groups of max(0, u.w, |u.b|)
    over the group's wrenches, for a sum of per-group hulls that holds c in its interior (the
    caller checks), to the rounding of its last operation. With one group per wrench it is
    chi_max's. A facet of the sum is normal to d - 1 edges of its summands
    conv({0} u W_g u +-B_g), and every direction bounds the radius from above: the normals to
    d - 1 of the differences between a group's vertices, nearest first by float arithmetic
    (both orientations), are solved by cofactors
    and measured in exact arithmetic within 1e-6 of the float minimum."""
    unisense = np.asarray(unisense, dtype=float)
    d = unisense.shape[1]
    bisense = np.zeros((0, d)) if bisense is None else np.asarray(bisense, dtype=float)
    vertex_sets = []
    for g in sorted(set(groups) | set(bisense_groups)):
        b = bisense[np.asarray(bisense_groups, dtype=int) == g] if len(bisense) else bisense
        w = unisense[np.asarray(groups) == g]
        vertex_sets.append(np.vstack([np.zeros((1, d)), w, b, -b]))
    exact_sets = [[[Fraction(float(x)) for x in v] for v in vs] for vs in vertex_sets]
    edges, exact_edges = [], []
    for vs, ex in zip(vertex_sets, exact_sets):
        for i, j in itertools.combinations(range(len(vs)), 2):
            edges.append(vs[j] - vs[i])
            exact_edges.append([b - a for a, b in zip(ex[i], ex[j])])
    edges = np.array(edges)
    subsets = np.array(list(itertools.combinations(range(len(edges)), d - 1)))
    normals = np.vstack(
        [
            np.linalg.svd(edges[c])[2][:, -1]
            for c in np.array_split(subsets, len(subsets) // 4096 + 1)
        ]
    )
    shape = None if ball is None or isinstance(ball, str) else np.asarray(ball, dtype=float)
    if shape is not None:
        exact_shape = [[Fraction(float(x)) for x in row] for row in shape]
        ball = "shape"
    dual = {
        None: lambda u: np.linalg.norm(u, axis=-1),
        "box": lambda u: np.abs(u).sum(axis=-1),
        "cross": lambda u: np.abs(u).max(axis=-1),
        "shape": lambda u: np.linalg.norm(u @ shape, axis=-1),
    }[ball]

    c = np.zeros(d) if centre is None else np.asarray(centre, dtype=float)
    exact_centre = [Fraction(float(x)) for x in c]

    def support(u):
        return sum(np.maximum(0.0, (u @ vs.T).max(axis=-1)) for vs in vertex_sets) - u @ c

    ratios = np.minimum(support(normals), support(-normals)) / dual(normals)
    scale = sum(np.linalg.norm(vs, axis=1).max() for vs in vertex_sets)
    best = None
    for k in np.nonzero(ratios <= ratios.min() * (1 + 1e-6) + 1e-13 * scale)[0]:
        normal = _cofactor_normal([exact_edges[i] for i in subsets[k]])
        for n in [] if normal is None else [normal, [-x for x in normal]]:
            h = sum(max(sum(a * x for a, x in zip(n, v)) for v in ex) for ex in exact_sets)
            h -= sum(a * x for a, x in zip(n, exact_centre))
            if h <= 0:
                continue
            if ball is None:
                ratio = h * h / sum(x * x for x in n)  # squared, rooted at the end
            elif ball == "shape":
                stretched = [sum(x * a for x, a in zip(row, n)) for row in exact_shape]
                ratio = h * h / sum(x * x for x in stretched)
            else:
                ratio = h / (sum(map(abs, n)) if ball == "box" else max(map(abs, n)))
            best = ratio if best is None else min(best, ratio)
    assert best is not None and best > 0, "the origin is not interior"
    return math.sqrt(best) if ball in (None, "shape") else float(best)


def _cofactor_normal(rows: list[list[Fraction]]) -> list[Fraction] | None:
    """The normal to d - 1 rows in R^d by signed cofactors, or None when they are dependent."""
    d = len(rows[0])
    normal = [(-1) ** j * _det([r[:j] + r[j + 1 :] for r in rows]) for j in range(d)]
    return None if all(x == 0 for x in normal) else normal


def _det(m: list[list[Fraction]]) -> Fraction:
    m = [r[:] for r in m]
    k, det = len(m), Fraction(1)
    for c in range(k):
        pivot = next((r for r in range(c, k) if m[r][c] != 0), None)
        if pivot is None:
            return Fraction(0)
        if pivot != c:
            m[c], m[pivot] = m[pivot], m[c]
            det = -det
        det *= m[c][c]
        for r in range(c + 1, k):
            f = m[r][c] / m[c][c]
            if f:
                m[r] = [a - f * b for a, b in zip(m[r], m[c])]
    return det
