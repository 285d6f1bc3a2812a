"""The variants of section 6.2 against brute force restricted the same way: circular polygons,
a prescribed centre, forbidden regions (feasible sub-segments) and all optimal grasps."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from _planar_helpers import check_grasp, convex, star

from graspcore._planar_examples import example, regular
from graspcore.planar import optimal_three_finger


def _segment_data(p, segs):
    """Per contact segment ``(edge, t0, t1)``: unit edge direction u, the strip ``lo < u·x < hi``
    and the inner normal's angle in [0, 2π)."""
    n = len(p)
    area = 0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])
    data = []
    for e, t0, t1 in segs:
        a, b = p[e], p[(e + 1) % n]
        u = (b - a) / np.linalg.norm(b - a)
        nrm = np.array([-u[1], u[0]]) * np.sign(area)
        pa, pb = a + t0 * (b - a), a + t1 * (b - a)
        data.append((u, u @ pa, u @ pb, np.arctan2(nrm[1], nrm[0]) % (2 * np.pi)))
    return data


def _alpha_max(*angles):
    ang = np.sort(angles)
    return np.diff(np.append(ang, ang[0] + 2 * np.pi)).max()


def brute_reference(p, feasible=None, center=None, metric="l1"):
    """Independent O(n³) reference in numpy: every triple of contact segments whose slabs
    contain a common point (a point of the centre, or a grid-free LP-free test: the Chebyshev
    value of the three strips by enumeration of constraint triples)."""
    segs = feasible if feasible is not None else [(e, 0.0, 1.0) for e in range(len(p))]
    data = _segment_data(p, segs)
    scale = np.ptp(p, axis=0).max()
    best = np.inf
    for i, j, k in itertools.combinations(range(len(data)), 3):
        amax = _alpha_max(data[i][3], data[j][3], data[k][3])
        if amax > np.pi - 1e-10 or amax >= best:
            continue
        if center is not None:
            ok = all(
                d[1] + 1e-10 * scale < d[0] @ center < d[2] - 1e-10 * scale
                for d in (data[i], data[j], data[k])
            )
        else:
            ok = _chebyshev(data[i], data[j], data[k]) > 1e-10 * scale
        if ok:
            best = amax
    if not np.isfinite(best):
        return 0.0
    return np.cos(best / 2) if metric == "l1" else np.sin(best)


def _chebyshev(*ds):
    rows = []
    for u, lo, hi, _ in ds:
        rows.append((np.array([u[0], u[1], -1.0]), lo))
        rows.append((np.array([-u[0], -u[1], -1.0]), -hi))
    best = -np.inf
    for r in itertools.combinations(rows, 3):
        m = np.array([x[0] for x in r])
        if abs(np.linalg.det(m)) < 1e-12:
            continue
        sol = np.linalg.solve(m, np.array([x[1] for x in r]))
        if all(a @ sol >= b - 1e-9 for a, b in rows):
            best = max(best, sol[2])
    return best


def some_polygon(rng, n):
    """A random simple star-shaped or convex polygon."""
    while True:
        p = star(rng, n) if rng.random() < 0.5 else convex(rng, n)
        try:
            optimal_three_finger(p, method="brute", center=(0.0, 0.0))
            return p
        except ValueError:
            continue


def circular_polygon(rng, n):
    """Vertices on a circle: every slab contains the centre."""
    t = np.sort(rng.uniform(0, 2 * np.pi, n))
    return np.column_stack([np.cos(t), np.sin(t)]) * 3.0 + np.array([1.0, -2.0])


def test_circular_matches_brute():
    rng = np.random.default_rng(7)
    for trial in range(150):
        n = int(rng.integers(3, 30))
        p = circular_polygon(rng, n)
        if trial % 2:
            p = p[::-1].copy()
        try:
            c = optimal_three_finger(p, method="circular")
        except ValueError as exc:
            assert "circular" in str(exc)  # a tiny edge can leave the slabs without margin
            continue
        b = optimal_three_finger(p, method="brute")
        assert abs(c.rho - b.rho) < 1e-9
        if c.edges is not None:
            check_grasp(p, c)


def test_circular_regular_and_linf():
    for n in (3, 5, 6, 7, 12, 100):
        p = regular(n, 1.0, 0.2)
        for metric in ("l1", "linf"):
            c = optimal_three_finger(p, method="circular", metric=metric)
            s = optimal_three_finger(p, method="sweep", metric=metric)
            assert abs(c.rho - s.rho) < 1e-12


def test_circular_rejects_noncircular():
    with pytest.raises(ValueError, match="polygon: is not circular"):
        optimal_three_finger(example("star"), method="circular")


def test_center_matches_brute():
    rng = np.random.default_rng(11)
    for _ in range(120):
        n = int(rng.integers(3, 12))
        p = some_polygon(rng, n)
        c = rng.uniform(-0.5, 0.5, 2)
        g = optimal_three_finger(p, center=c)
        gb = optimal_three_finger(p, center=c, method="brute")
        want = brute_reference(p, center=c)
        assert abs(g.rho - want) < 1e-9 and abs(gb.rho - want) < 1e-9
        if g.edges is not None:
            check_grasp(p, g, center=c)


def test_point_contacts_just_off_concurrency_agree_across_methods():
    """Three point contacts on a regular hexagon, one normal line moved off the others' common
    point by a fraction of the documented tolerance (1e-9 of the polygon's size): every method
    accepts the grasp below it and refuses it above (the arrangement refused from 0.15 of it)."""
    hexagon = np.array([[np.cos(t), np.sin(t)] for t in np.arange(6) * np.pi / 3])
    for scale in (1e-3, 1.0, 1e3):
        p = scale * hexagon
        side = np.linalg.norm(p[1] - p[0])
        for fraction, rho in ((0.15, 0.5), (0.5, 0.5), (0.95, 0.5), (1.5, 0.0)):
            t = 0.5 + fraction * 1e-9 * 2 * scale / side
            feas = [(0, t, t), (2, 0.5, 0.5), (4, 0.5, 0.5)]
            for method in ("sweep", "arrangement", "brute"):
                got = optimal_three_finger(p, feasible=feas, method=method).rho
                assert got == pytest.approx(rho), (scale, fraction, method)


def test_point_contacts_near_concurrency_agree_across_methods_on_any_edge():
    """A triangle's three midpoint contacts, one normal line moved `fraction` of the tolerance
    (1e-9 of the size) off the other two's crossing: the sweep and the brute force tried the
    crossing of the first two lines only, whose distance to the third is the moved one's over
    a sine, so from 0.9 of the tolerance they refused what the arrangement accepted."""
    tri = np.array([[0.0, 0], [4, 0], [1, 3]])
    size = np.ptp(tri, axis=0).max()
    for edge in range(3):
        length = np.linalg.norm(tri[(edge + 1) % 3] - tri[edge])
        for fraction in (0.5, 0.9, 1.2, 2.0, 4.0, 10.0):
            t = 0.5 + fraction * 1e-9 * size / length
            feas = [(e, t, t) if e == edge else (e, 0.5, 0.5) for e in range(3)]
            rhos = {
                method: optimal_three_finger(tri, feasible=feas, method=method).rho
                for method in ("sweep", "arrangement", "brute")
            }
            assert len(set(rhos.values())) == 1, (edge, fraction, rhos)
            if fraction < 1:
                assert rhos["sweep"] == pytest.approx(np.cos(3 * np.pi / 8)), (edge, fraction)
            if fraction == 10.0:
                assert rhos["sweep"] == 0.0, edge


def test_feasible_matches_brute():
    rng = np.random.default_rng(5)
    closed = 0
    for _ in range(120):
        n = int(rng.integers(3, 9))
        p = some_polygon(rng, n)
        feas = []
        for e in range(len(p)):
            for _ in range(int(rng.integers(0, 3))):
                t0, t1 = np.sort(rng.uniform(0, 1, 2))
                if t1 - t0 > 1e-3:
                    feas.append((e, float(t0), float(t1)))
        if not feas:
            continue
        for metric in ("l1", "linf"):
            g = optimal_three_finger(p, feasible=feas, metric=metric)
            ga = optimal_three_finger(p, feasible=feas, metric=metric, method="arrangement")
            gb = optimal_three_finger(p, feasible=feas, metric=metric, method="brute")
            want = brute_reference(p, feasible=feas, metric=metric)
            for got in (g, ga, gb):
                assert abs(got.rho - want) < 1e-9
            if g.edges is not None:
                check_grasp(p, g, feasible=feas)
                closed += 1
    assert closed > 20


def _linprog_reference(p, feasible, metric="l1"):
    """Point contacts (``t0 == t1``) and sub-segments by scipy's LP: a triple is feasible when
    some point lies on every point contact's normal line and inside every open strip by more
    than 1e-10 of the size (max s over x, with equalities for the lines)."""
    from scipy.optimize import linprog

    scale = np.ptp(p, axis=0).max()
    data = _segment_data(p, feasible)
    best = np.inf
    for tri in itertools.combinations(data, 3):
        amax = _alpha_max(*(d[3] for d in tri))
        if amax > np.pi - 1e-10 or amax >= best:
            continue
        a_ub, b_ub, a_eq, b_eq = [], [], [], []
        for u, lo, hi, _ in tri:
            if lo == hi:
                a_eq.append([u[0], u[1], 0.0])
                b_eq.append(lo)
            else:
                a_ub += [[-u[0], -u[1], 1.0], [u[0], u[1], 1.0]]
                b_ub += [-lo, hi]
        res = linprog(
            [0.0, 0.0, -1.0],
            A_ub=np.array(a_ub) if a_ub else None,
            b_ub=b_ub or None,
            A_eq=np.array(a_eq) if a_eq else None,
            b_eq=b_eq or None,
            bounds=[(None, None), (None, None), (None, scale)],
            method="highs",
        )
        if res.status == 0 and -res.fun > 1e-10 * scale:
            best = amax
    if not np.isfinite(best):
        return 0.0
    return np.cos(best / 2) if metric == "l1" else np.sin(best)


def test_point_contacts_match_linprog():
    """Point contacts (fixture locators) mixed with sub-segments; on regular polygons the
    midpoints, whose normal lines all meet at the centre."""
    rng = np.random.default_rng(11)
    closed = with_point = 0
    for trial in range(80):
        on_regular = trial % 2 == 0
        n = int(rng.integers(3, 9))
        p = regular(n, 1.0, float(rng.uniform(0, 1))) if on_regular else some_polygon(rng, n)
        feas = []
        for e in range(len(p)):
            kind = int(rng.integers(0, 3))
            if kind == 0:
                t = 0.5 if on_regular else float(rng.uniform(0.05, 0.95))
                feas.append((e, t, t))
            elif kind == 1:
                t0, t1 = np.sort(rng.uniform(0, 1, 2))
                if t1 - t0 > 1e-3:
                    feas.append((e, float(t0), float(t1)))
        if len(feas) < 3:
            continue
        for metric in ("l1", "linf"):
            g = optimal_three_finger(p, feasible=feas, metric=metric)
            ga = optimal_three_finger(p, feasible=feas, metric=metric, method="arrangement")
            gb = optimal_three_finger(p, feasible=feas, metric=metric, method="brute")
            want = _linprog_reference(p, feas, metric=metric)
            for got in (g, ga, gb):
                assert abs(got.rho - want) < 1e-9, (p, feas)
            if g.edges is not None:
                check_grasp(p, g, feasible=feas)
                closed += 1
                points = {e for e, t0, t1 in feas if t0 == t1}
                whole = {e for e, t0, t1 in feas if t0 < t1}
                with_point += any(e in points and e not in whole for e in g.edges)
    assert closed > 20 and with_point > 10


def test_point_contacts_at_hexagon_midpoints_with_a_centre():
    p = regular(6, 1.0, 0.0)
    feas = [(0, 0.5, 0.5), (2, 0.5, 0.5), (4, 0.5, 0.5)]
    for method in ("sweep", "brute"):
        g = optimal_three_finger(p, feasible=feas, method=method)
        assert g.rho == pytest.approx(0.5, abs=1e-12)
        check_grasp(p, g, feasible=feas)
    g = optimal_three_finger(p, feasible=feas, center=(0.0, 0.0))
    assert g.rho == pytest.approx(0.5, abs=1e-12)
    assert optimal_three_finger(p, feasible=feas, center=(0.1, 0.0)).edges is None
    with pytest.raises(ValueError, match="feasible"):
        optimal_three_finger(p, feasible=[(0, 0.6, 0.4)])


def test_feasible_whole_edges_is_unrestricted():
    p = example("star")
    feas = [(e, 0.0, 1.0) for e in range(len(p))]
    assert optimal_three_finger(p, feasible=feas).rho == optimal_three_finger(p).rho


def _triples(grasps):
    return sorted(tuple(sorted(g.edges)) for g in grasps)


def test_all_optimal_matches_brute():
    rng = np.random.default_rng(3)
    polys = [regular(n, 1.0, 0.1) for n in range(3, 16)]
    polys += [convex(rng, int(rng.integers(3, 12))) for _ in range(60)]
    for p in polys:
        a = optimal_three_finger(p, all_optimal=True)
        b = optimal_three_finger(p, all_optimal=True, method="brute")
        assert _triples(a) == _triples(b)
        best = optimal_three_finger(p)
        for g in a:
            assert abs(g.rho - best.rho) < 1e-9
            check_grasp(p, g)


def test_all_optimal_counts():
    # Regular 3m-gon: the m equilateral triples... (edges i, i+m, i+2m), i < m.
    for m in (1, 2, 3, 5):
        assert len(optimal_three_finger(regular(3 * m), all_optimal=True)) == m
    assert optimal_three_finger(example("rectangle"), all_optimal=True) == []


def test_all_optimal_with_center():
    p = regular(9)
    a = optimal_three_finger(p, center=(0.0, 0.0), all_optimal=True)
    b = optimal_three_finger(p, center=(0.0, 0.0), all_optimal=True, method="brute")
    assert _triples(a) == _triples(b) and len(a) == 3
