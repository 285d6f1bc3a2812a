"""graspcore.planar: the sweep (Theorem 6.8, with and without its best-first start) against brute
force on random and degenerate polygons."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from _planar_helpers import check_grasp, comb, convex, random_walk, rotate, split_edges, star
from hypothesis import given, settings
from hypothesis import strategies as st

from graspcore._planar_examples import example, names, regular
from graspcore.planar import PlanarGrasp, optimal_three_finger


def agree(p: np.ndarray, metric: str = "l1") -> float:
    """The sweep with its best-first start and the arrangement sweep alone, against brute."""
    s = optimal_three_finger(p, metric=metric, method="sweep")
    a = optimal_three_finger(p, metric=metric, method="arrangement")
    b = optimal_three_finger(p, metric=metric, method="brute")
    assert abs(s.rho - b.rho) < 1e-9, (s, b, p.tolist())
    assert abs(a.rho - b.rho) < 1e-9, (a, b, p.tolist())
    for g in (s, a, b):
        if g.edges is not None:
            check_grasp(p, g)
        else:
            assert g.rho == 0.0 and g.contacts is None
    return s.rho


@pytest.mark.parametrize("family", [star, convex, random_walk])
def test_sweep_matches_brute_on_random_polygons(family):
    rng = np.random.default_rng(hash(family.__name__) % 2**32)
    done = closed = 0
    while done < 700:
        n = int(rng.integers(3, 14))
        p = family(rng, n)
        if rng.random() < 0.5:
            p = p[::-1].copy()
        try:
            rho = agree(p, metric="l1" if done % 2 else "linf")
        except ValueError:
            continue  # not simple (rare for these families)
        done += 1
        closed += rho > 0
    assert closed > 100


@pytest.mark.parametrize("n", range(3, 25))
@pytest.mark.parametrize("flip", [False, True])
def test_regular_polygons(n, flip):
    p = rotate(regular(n, 2.0), 0.1 * n)
    if flip:
        p = p[::-1].copy()
    rho = agree(p)
    if n == 4:
        assert rho == 0.0
    if n % 3 == 0:
        assert abs(rho - 0.5) < 1e-12


@pytest.mark.parametrize(
    "p",
    [
        np.array([[0, 0], [3, 0], [3, 1], [0, 1]], float),
        rotate(np.array([[0, 0], [3, 0], [3, 1], [0, 1]], float), 0.37, (5, -2)),
        np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], float),
        comb(3),
        comb(6),
        rotate(comb(4), 1.1),
        split_edges(np.array([[0, 0], [3, 0], [3, 1], [0, 1]], float), [3, 1, 2, 4]),
    ],
)
def test_axis_families_have_no_closure(p):
    for q in (p, p[::-1].copy()):
        assert agree(q) == 0.0
        assert agree(q, "linf") == 0.0


@pytest.mark.parametrize("parts", [[1, 2, 3], [2, 2, 2], [4, 1, 5], [3, 3, 1]])
@pytest.mark.parametrize("flip", [False, True])
def test_collinear_split_edges(parts, flip):
    tri = np.array([[0, 0], [6, 0], [2, 5]], float)
    p = split_edges(tri, parts)
    if flip:
        p = p[::-1].copy()
    assert abs(agree(p) - optimal_three_finger(tri).rho) < 1e-12
    hexa = split_edges(regular(6), parts * 2)
    assert abs(agree(hexa) - 0.5) < 1e-12


def test_chamfered_shapes_and_examples():
    for name in names():
        agree(example(name))
    # An L with one corner cut: non-axis normals give closures.
    p = np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0.5, 2], [0, 1.5]], float)
    assert agree(p) > 0


@settings(max_examples=150, deadline=None)
@given(
    st.lists(st.floats(0.3, 1.0), min_size=3, max_size=12),
    st.floats(0, 2 * np.pi),
    st.floats(0.1, 100.0),
    st.booleans(),
)
def test_rigid_motion_and_orientation_invariance(radii, angle, scale, flip):
    n = len(radii)
    t = 2 * np.pi * np.arange(n) / n
    p = np.column_stack([radii * np.cos(t), radii * np.sin(t)])
    base = optimal_three_finger(p)
    q = rotate(p, angle, (3.0, -7.0)) * scale
    if flip:
        q = q[::-1].copy()
    g = optimal_three_finger(q)
    assert abs(g.rho - base.rho) < 1e-9
    b = optimal_three_finger(q, method="brute")
    assert abs(g.rho - b.rho) < 1e-9
    if g.edges is not None:
        check_grasp(q, g)


def test_result_object():
    g = optimal_three_finger(example("triangle"))
    assert isinstance(g, PlanarGrasp) and g.closed
    assert g.contacts.shape == (3, 2) and g.normals.shape == (3, 2) and g.center.shape == (2,)
    assert "rho=0.382683" in repr(g) and len(repr(g)) < 120
    assert pickle.loads(pickle.dumps(g)) == g
    with pytest.raises(AttributeError):
        g.rho = 1.0  # type: ignore[misc]
    none = optimal_three_finger(example("square"))
    assert none.rho == 0.0 and none.edges is None and not none.closed
    assert "no closure" in repr(none)
    assert optimal_three_finger(example("square"), all_optimal=True) == []


@pytest.mark.parametrize(
    "bad, match",
    [
        ([[0, 0], [1, 0]], "polygon"),
        ([[0, 0], [2, 2], [2, 0], [0, 1]], "polygon: is not simple"),
        # A symmetric bow-tie has zero signed area: that alone was the message.
        ([[0, 0], [1, 1], [1, 0], [0, 1]], "^polygon: has zero area and is not simple: edges"),
        ([[0, 0], [1, 0], [1, 0], [0, 1]], "polygon: edge 1 has zero length"),
        ([[0, 0], [np.nan, 0], [0, 1]], "polygon"),
        ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "polygon"),
        ([[0, 0], [1, 0], [2, 0]], "polygon"),
        ("abc", "polygon"),
    ],
)
def test_invalid_polygons(bad, match):
    with pytest.raises(ValueError, match=match):
        optimal_three_finger(bad)


@pytest.mark.parametrize("name", ["chamfered-comb", "triangle"])
def test_a_closed_ring_is_the_same_polygon(name):
    # Files often repeat the first vertex last; that was "edge n has zero length".
    polygon = example(name)
    ring = np.vstack([polygon, polygon[:1]])
    for metric in ("l1", "linf"):
        open_, closed = (optimal_three_finger(p, metric=metric) for p in (polygon, ring))
        assert (closed.rho, closed.edges) == (open_.rho, open_.edges)
    with pytest.raises(ValueError, match="polygon: edge 2 has zero length"):
        optimal_three_finger([[0, 0], [1, 0], [0, 0]])  # a ring of two vertices is no polygon


def test_invalid_options():
    tri = example("triangle")
    with pytest.raises(ValueError, match="metric"):
        optimal_three_finger(tri, metric="l2")
    with pytest.raises(ValueError, match="method"):
        optimal_three_finger(tri, method="fast")
    with pytest.raises(ValueError, match="feasible"):
        optimal_three_finger(tri, feasible=[(5, 0.0, 1.0)])
    with pytest.raises(ValueError, match="feasible"):
        optimal_three_finger(tri, feasible=[(0, 0.6, 0.2)])
    with pytest.raises(ValueError, match="feasible"):
        optimal_three_finger(tri, feasible=[(0, 0.5, float("nan"))])
    with pytest.raises(ValueError, match="feasible"):
        optimal_three_finger(tri, feasible=[(0, -0.1, 0.5)])
    hexagon = np.array([[np.cos(t), np.sin(t)] for t in np.arange(6) * np.pi / 3])
    assert optimal_three_finger(1e307 * hexagon).rho == pytest.approx(0.5)
    with pytest.raises(ValueError, match="polygon: its extent overflows"):  # "all coincide"
        optimal_three_finger(1.7e308 * hexagon)
    for t in (0.0, 1.0):  # a point contact at a vertex (it returned the vertex as a contact)
        with pytest.raises(ValueError, match="feasible: entry 0: a point contact must lie inside"):
            optimal_three_finger(tri, feasible=[(0, t, t), (1, 0.0, 1.0), (2, 0.0, 1.0)])
    with pytest.raises(ValueError, match="center"):
        optimal_three_finger(tri, center=[1.0])
    with pytest.raises(ValueError, match="polygon: is not circular"):
        optimal_three_finger(example("l-shape"), method="circular")
