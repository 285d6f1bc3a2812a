"""The paper's theorems and desiderata (2.2, 2.3) as property tests."""

from __future__ import annotations

import warnings

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import graspcore as gc

finite = st.floats(-10, 10, allow_nan=False, allow_infinity=False, width=64)


def wrench_sets(min_n=4, max_n=10, d=3):
    return st.integers(min_n, max_n).flatmap(lambda n: arrays(np.float64, (n, d), elements=finite))


def engine_tolerance(w, metric):
    """How far from the truth an exact result may be by its engine's guarantee (README, "Use"):
    1e-10 of the largest wrench norm for l1, 1e-11 of the summed norms for linf and hybrid,
    1e-12 of the Frobenius norm for l2's bracket. The refining run usually does far better: a
    randomised run had met linf 1.8e-9 relative off (5e-12 of the summed norms) on a radius
    1/300 of them, which it now scores exactly (test_engine's thin hulls)."""
    norms = np.linalg.norm(w, axis=1)
    return {"l1": 1e-10 * norms.max(), "l2": 1e-12 * np.linalg.norm(norms)}.get(
        metric, 1e-11 * norms.sum()
    )


@settings(max_examples=150, deadline=None)
@given(wrench_sets(), st.floats(1e-3, 1e3))
def test_scaling(w, lam):
    """Scaling: r(λW) = λ r(W)."""
    for metric in ("l1", "linf", "hybrid", "l2"):
        r = gc.quality(gc.WrenchSystem(w), metric).value
        rs = gc.quality(gc.WrenchSystem(lam * w), metric).value
        slack = 2 * engine_tolerance(lam * w, metric)  # one for each run
        assert abs(rs - lam * r) <= 1e-9 * max(1.0, lam * r) + slack


@settings(max_examples=150, deadline=None)
@given(wrench_sets(max_n=9), arrays(np.float64, (3,), elements=finite))
def test_monotonicity(w, extra):
    """Monotonicity: adding a wrench never lowers the quality (r_null excepted, 2.4 (2))."""
    for metric in ("l1", "linf", "hybrid", "l2"):
        r = gc.quality(gc.WrenchSystem(w), metric).value
        r2 = gc.quality(gc.WrenchSystem(np.vstack([w, extra])), metric).value
        assert r2 >= r - 1e-9 * max(1.0, np.abs(w).max())


@settings(max_examples=150, deadline=None)
@given(wrench_sets())
def test_positivity_and_chain(w):
    """Positivity (r > 0 iff closure) and r_con <= r_max <= n r_con (2.3)."""
    ws = gc.WrenchSystem(w)
    r1 = gc.quality(ws, "l1")
    rinf = gc.quality(ws, "linf")
    closed = gc.closure(ws).closed
    scale = max(1.0, np.abs(w).max())
    if closed:
        assert r1.value > 0 or r1.value == 0 and abs(r1.signed) < 1e-9 * scale
    else:
        assert r1.value == 0.0 and rinf.value == 0.0
    assert r1.value <= rinf.value * (1 + 1e-9) + 1e-12 * scale
    assert rinf.value <= len(w) * r1.value * (1 + 1e-9) + 1e-9 * scale


@settings(max_examples=100, deadline=None)
@given(
    wrench_sets(min_n=4, max_n=8),
    st.lists(st.integers(0, 2), min_size=8, max_size=8),
    st.sampled_from([None, "box", "cross", 3.0]),
    st.one_of(st.just(1.0), st.floats(1e-13, 1e-8)),
)
def test_the_papers_chain_in_every_ball(w, labels, ball, thickness):
    """2.3: r_con <= r_hyb <= r_max <= n r_con and r_hyb <= k r_con (k groups), nested sets,
    so in every ball; 2.4 (1): r_con <= r_chi2 <= sigma_min in the Euclidean one. Some sets
    are flattened along the last axis by `thickness`, to below the summed sets' tolerance; a
    radius the engine brackets there is checked by its bounds."""
    w = w * np.array([1.0, 1.0, thickness])
    groups = np.array(labels[: len(w)])
    ws = gc.WrenchSystem(w, contact=groups)
    kw = {} if ball is None else {"ball": ball}
    metrics = ("l1", "hybrid", "linf") + (("l2", "sigma_min") if ball is None else ())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", gc.InexactWarning)
        q = {m: gc.quality(ws, m, **kw) for m in metrics}
    lo = {m: r.bounds[0] if r.bounds[1] > 0 else r.value for m, r in q.items()}
    hi = {m: r.value for m, r in q.items()}
    slack = {m: engine_tolerance(w, m) + 1e-9 * hi[m] for m in metrics}
    n, k = len(w), len(set(groups.tolist()))
    assert lo["l1"] <= hi["hybrid"] + slack["l1"] + slack["hybrid"]
    assert lo["hybrid"] <= hi["linf"] + slack["hybrid"] + slack["linf"]
    assert lo["linf"] <= n * hi["l1"] + slack["linf"] + n * slack["l1"]
    assert lo["hybrid"] <= k * hi["l1"] + slack["hybrid"] + k * slack["l1"]
    if ball is None:
        assert lo["l1"] <= hi["l2"] + slack["l1"] + slack["l2"]
        assert lo["l2"] <= q["sigma_min"].value * (1 + 1e-9) + slack["l2"]


@settings(max_examples=100, deadline=None)
@given(wrench_sets(), st.randoms(use_true_random=False))
def test_order_invariance(w, rnd):
    perm = list(range(len(w)))
    rnd.shuffle(perm)
    a = gc.quality(gc.WrenchSystem(w)).value
    b = gc.quality(gc.WrenchSystem(w[perm])).value
    assert abs(a - b) <= 1e-12 * max(1.0, np.abs(w).max())


@settings(max_examples=100, deadline=None)
@given(wrench_sets(min_n=2, max_n=8), arrays(np.float64, (2, 3), elements=finite))
def test_bisense_is_both_senses(w, b):
    """A bisense wrench is the pair ±b of unisense wrenches (2.3: G_con = conv(±b ∪ u))."""
    with_bi = gc.quality(gc.WrenchSystem(w, b)).value
    pairs = gc.WrenchSystem(np.vstack([w, b, -b]))
    as_pairs = gc.quality(pairs)
    size = max(1.0, np.abs(w).max(), np.abs(b).max())
    assert abs(with_bi - as_pairs.value) <= 1e-9 * size
    # Within the closure band of the boundary either verdict may come (closure's docs): a
    # randomised run met an origin on a face of the hull (three wrenches 6e-8 off one plane)
    # that the bisense form called closed and the pairs open, both with valid certificates.
    scale = np.linalg.norm(pairs.unisense, axis=1).max()
    if abs(as_pairs.signed) > 1e-8 * scale:
        assert gc.closure(gc.WrenchSystem(w, b)).closed == gc.closure(pairs).closed


@settings(max_examples=100, deadline=None)
@given(
    wrench_sets(max_n=8),
    arrays(np.float64, (3,), elements=st.floats(-3, 3)),
    arrays(np.float64, (3,), elements=st.floats(-3, 3)),
)
def test_an_offsets_signed_value_is_lipschitz_in_the_offset(w, a, b):
    """About an offset w, ``signed`` is min over unit u of h_G(u) + u·w: the signed distance
    from -w to G's boundary (the radius of the largest ball about -w inside, minus the
    distance outside), a 1-Lipschitz function of w for every support-function metric; its
    positive part is the value, in one grasp or a batch."""
    ws = gc.WrenchSystem(w)
    gap = np.linalg.norm(a - b)
    for metric in ("l1", "linf", "hybrid"):
        qa, qb = (gc.quality(ws, metric, offset=o) for o in (a, b))
        slack = 2 * engine_tolerance(np.vstack([w, a, b]), metric) + 1e-9 * (1 + gap)
        assert abs(qa.signed - qb.signed) <= gap + slack, metric
        for q in (qa, qb):
            assert q.value == max(q.signed, 0.0) or abs(q.value - q.signed) <= slack
        batch = gc.quality_batch(np.stack([w, w]), metric, offset=a)
        assert batch.tolist() == [qa.value, qa.value]


unit_points = arrays(np.float64, (3,), elements=st.floats(-1, 1, width=64)).filter(
    lambda p: np.linalg.norm(p) > 0.1
)


@settings(max_examples=60, deadline=None)
@given(
    st.lists(unit_points, min_size=2, max_size=4),
    st.floats(0.0, 1.5),
    st.floats(0.0, 0.5),
    st.floats(0.0, 0.5),
)
def test_exact_cones_grow_with_friction_and_torsion(points, mu, torsion, more):
    """Monotonicity for the exact cones: more torsional friction only adds wrenches (the
    soft-finger set holds the point contacts' set), and so does a wider cone of forces below
    unit length (``"cap"``; the ``"disc"`` of unit surface forces sinks as mu grows, so it is
    not monotone in mu). Inexact brackets (an axisymmetric pinch, README) still hold the radius,
    so the brackets are compared."""
    p = np.array(points) / np.linalg.norm(points, axis=1, keepdims=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", gc.InexactWarning)
        for forces, grown in (("disc", dict(torsion=torsion + more)), ("cap", dict(mu=mu + more))):
            kw = dict(mu=mu, torsion=torsion, forces=forces)
            base = gc.exact_cone_quality(p, -p, **kw)
            bigger = gc.exact_cone_quality(p, -p, **{**kw, **grown})
            slack = 1e-9 * (1 + torsion + more) * (1 + base.value)
            assert bigger.bounds[1] >= base.bounds[0] - slack
            assert bigger.closed or not base.closed or base.value <= slack


@settings(max_examples=40, deadline=None)
@given(
    st.lists(unit_points, min_size=2, max_size=4),
    st.floats(0.1, 1.2),
    st.floats(0.0, 0.4),
    arrays(np.float64, (6,), elements=st.floats(-0.5, 0.5)),
    arrays(np.float64, (6,), elements=st.floats(-0.5, 0.5)),
)
def test_exact_cones_signed_value_is_lipschitz_in_the_offset(points, mu, torsion, a, b):
    """The same for the exact cones: the signed distance from -offset to the exact set's
    boundary moves by at most as much as the offset, up to the two brackets' widths."""
    p = np.array(points) / np.linalg.norm(points, axis=1, keepdims=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", gc.InexactWarning)
        qa, qb = (gc.exact_cone_quality(p, -p, mu=mu, torsion=torsion, offset=o) for o in (a, b))
    widths = sum(q.bounds[1] - q.bounds[0] for q in (qa, qb))
    assert abs(qa.signed - qb.signed) <= np.linalg.norm(a - b) + widths + 1e-9
    assert qa.closed == qb.closed  # force closure does not depend on the offset


@settings(max_examples=40, deadline=None)
@given(
    st.lists(unit_points, min_size=2, max_size=4),
    st.floats(0.2, 1.2),
    st.floats(0.0, 0.4),
    st.booleans(),
    arrays(np.float64, (6,), elements=st.floats(0.25, 4.0)),
)
def test_nested_balls_order_the_exact_cones_radii(points, mu, torsion, offset, axes):
    """Nested balls give ordered radii (2.4 (3)): conv{±e_i} ⊆ the Euclidean ball ⊆ the 3-norm
    ball ⊆ the cube, and the force section's disc is inside the Euclidean ball, so
    r_box <= r_3 <= r_2 <= r_cross and r_2 <= r_force, brackets overlapping the order, about
    the origin or an offset; and an ellipsoid twice as large has half the radius, to the bit."""
    p = np.array(points) / np.linalg.norm(points, axis=1, keepdims=True)
    kw = dict(mu=mu, torsion=torsion, offset=[0, 0, -0.05, 0.01, 0, 0] if offset else None)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", gc.InexactWarning)
        r = {b: gc.exact_cone_quality(p, -p, ball=b, **kw) for b in ("box", None, 3.0, "cross")}
        force = gc.exact_cone_quality(p, -p, ball="force", **kw)
        a = np.diag(axes)
        half, whole = (gc.exact_cone_quality(p, -p, ball=c * a, **kw) for c in (2.0, 1.0))
    order = [r["box"], r[3.0], r[None], r["cross"]]
    for small, large in zip(order, order[1:]):
        assert small.bounds[0] <= large.bounds[1] * (1 + 1e-9) + 1e-12
    assert r[None].bounds[0] <= force.bounds[1] * (1 + 1e-9) + 1e-12
    assert half.value == whole.value / 2 and half.bounds == tuple(b / 2 for b in whole.bounds)


def rotation(axis_angle):
    """The rotation about ``axis_angle`` by its length (Rodrigues)."""
    angle = np.linalg.norm(axis_angle)
    if angle == 0:
        return np.eye(3)
    k = axis_angle / angle
    cross = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * cross + (1 - np.cos(angle)) * cross @ cross


@settings(max_examples=60, deadline=None)
@given(
    unit_points,
    st.lists(st.floats(-1.0, 1.0), min_size=2, max_size=4),
    arrays(np.float64, (3,), elements=st.floats(-1.0, 1.0)),
    arrays(np.float64, (3,), elements=st.floats(-3.0, 3.0)),
    arrays(np.float64, (3,), elements=st.floats(-5.0, 5.0)),
    st.floats(0.1, 1.2),
    st.floats(0.05, 0.5),
    st.sampled_from(["disc", "cap"]),
)
def test_a_pinch_is_invariant_under_rigid_motions(
    axis, spots, offset, turn, shift, mu, torsion, forces
):
    """Rotating a whole grasp about its torque origin turns forces and torques alike, an
    orthogonal map of wrench space, and translating it with its origin changes no wrench:
    r stays. On pinches about lines anywhere (the slice with each orbit's widest point: the
    rotations about the jaw line are not those about the origin), against the same pinch
    moved, whose line meets the origin elsewhere."""
    a = np.asarray(axis) / np.linalg.norm(axis)
    t = np.array(spots + [0.5, -0.5])  # two spots facing each other at least
    p = t[:, None] * a + np.cross(a, offset)
    n = np.where(t[:, None] > 0, -a, a)
    kw = dict(mu=mu, torsion=torsion, forces=forces)
    base = gc.exact_cone_quality(p, n, **kw)
    r = rotation(turn)
    moved = gc.exact_cone_quality(p @ r.T + shift, n @ r.T, center=shift, **kw)
    scale = 1 + np.abs(p).max() + torsion
    for q in (base, moved):
        assert q.bounds[1] - q.bounds[0] <= 1e-9 * q.value + 1e-9 * scale
    assert abs(base.value - moved.value) <= 1e-9 * base.value + 2e-9 * scale
