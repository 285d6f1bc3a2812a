"""Force/torque closure against scipy's LP, with both certificates verified."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import graspcore as gc
from graspcore.screw import wrench_on_twist
from oracles import lp_closure, slab, sphere_grasp


def check_certificate(ws: gc.WrenchSystem, c: gc.Closure) -> None:
    scale = max(1.0, float(np.abs(np.concatenate([ws.unisense, ws.bisense])).max(initial=0)))
    if c.closed:
        assert c.escape_twist is None
        f = c.internal_force
        assert f.shape == (len(ws),)
        k = ws.bisense.shape[0]
        assert np.all(f[k:] > 0)
        assert np.linalg.norm(ws.grip_matrix() @ f) <= 1e-9 * scale * np.abs(f).sum()
    else:
        assert c.internal_force is None
        t = c.escape_twist
        assert t.shape == (ws.dim,)
        assert np.linalg.norm(t) == pytest.approx(1.0)
        if ws.unisense.shape[0]:
            assert np.all(wrench_on_twist(ws.unisense, t) >= -1e-9 * scale)
        if ws.bisense.shape[0]:
            assert np.all(np.abs(wrench_on_twist(ws.bisense, t)) <= 1e-9 * scale)


def random_cases(seed: int, count: int):
    rng = np.random.default_rng(seed)
    for i in range(count):
        kind = i % 5
        d = int(rng.choice([2, 3, 6]))
        if kind == 0:  # near the closure threshold: d+1 .. 2d+2 Gaussian wrenches
            yield gc.WrenchSystem(rng.normal(size=(int(rng.integers(d, 2 * d + 3)), d)))
        elif kind == 1:  # one-sided sets (never closure) and their perturbations
            uni = rng.normal(size=(int(rng.integers(d, 3 * d)), d))
            uni[:, 0] = np.abs(uni[:, 0])
            if rng.random() < 0.5:
                uni = np.vstack([uni, -uni[0]])
            yield gc.WrenchSystem(uni)
        elif kind == 2:  # bisense mixes
            k = int(rng.integers(1, d + 1))
            yield gc.WrenchSystem(
                rng.normal(size=(int(rng.integers(0, 2 * d)), d)), rng.normal(size=(k, d))
            )
        elif kind == 3:  # rank-deficient sets: every wrench in a hyperplane
            uni = rng.normal(size=(int(rng.integers(d + 1, 3 * d)), d))
            uni[:, -1] = 0.0
            yield gc.WrenchSystem(uni @ np.linalg.qr(rng.normal(size=(d, d)))[0])
        else:  # friction-cone grasps
            planar = bool(rng.random() < 0.5)
            yield sphere_grasp(
                rng,
                int(rng.integers(1, 5)),
                2 if planar else 4,
                mu=float(rng.uniform(0, 1)),
                planar=planar,
            )


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_closure_agrees_with_linprog(seed):
    n = 0
    closed = 0
    for ws in random_cases(seed, 200):
        c = gc.closure(ws)
        assert c.closed == lp_closure(ws.unisense, ws.bisense), ws
        check_certificate(ws, c)
        n += 1
        closed += c.closed
    assert n == 200
    assert 30 < closed < 170


def test_closure_agrees_with_l1_quality(rng):
    for ws in random_cases(7, 100):
        if len(ws) > 18:
            continue
        assert gc.closure(ws).closed == (gc.quality(ws, "l1").value > 0)


def test_antipodal_two_finger_friction_grasp_of_a_sphere():
    # Two opposite Coulomb contacts cannot resist rotation about their common axis.
    ws = gc.contact_wrenches(
        [[0, 0, 1.0], [0, 0, -1.0]], [[0, 0, -1.0], [0, 0, 1.0]], model="friction", mu=0.5, edges=8
    )
    c = gc.closure(ws)
    assert not c.closed
    omega = c.escape_twist[:3]
    assert abs(abs(omega[2]) - 1.0) < 1e-9  # the escape is the rotation about z
    # Soft fingers add torsional friction: the same grasp becomes closure.
    soft = gc.contact_wrenches(
        [[0, 0, 1.0], [0, 0, -1.0]],
        [[0, 0, -1.0], [0, 0, 1.0]],
        model="soft",
        mu=0.5,
        edges=8,
        torsion=0.1,
    )
    sc = gc.closure(soft)
    assert sc.closed
    check_certificate(soft, sc)


def test_empty_and_trivial_systems():
    c = gc.closure(gc.WrenchSystem(np.zeros((0, 3))))
    assert not c.closed and c.escape_twist.shape == (3,)
    c = gc.closure(gc.WrenchSystem(np.zeros((0, 3)), np.eye(3)))
    assert c.closed
    c = gc.closure(gc.WrenchSystem(np.zeros((2, 3))))
    assert not c.closed


def test_closure_batch_equals_closure_grasp_by_grasp(rng):
    """Dense batches with and without bisense wrenches, near the closure threshold (d + 1 to
    2d + 2 Gaussian wrenches), whatever the worker count."""
    for d, k in [(3, 0), (6, 0), (6, 2)]:
        n = rng.integers(d + 1, 2 * d + 3)
        uni = rng.normal(size=(300, n, d))
        bi = rng.normal(size=(300, k, d)) if k else None
        expected = [
            gc.closure(gc.WrenchSystem(u, None if bi is None else bi[b])).closed
            for b, u in enumerate(uni)
        ]
        assert 0 < sum(expected) < len(expected)
        for workers in (1, 2, None):
            closed = gc.closure_batch(uni, bisense=bi, workers=workers)
            assert closed.dtype == bool and closed.tolist() == expected
    assert gc.closure_batch(np.zeros((0, 4, 6))).shape == (0,)
    with pytest.raises(ValueError, match="^wrenches: must be a"):
        gc.closure_batch(np.zeros((4, 6)))
    bad = rng.normal(size=(3, 8, 6))
    bad[2, 1, 1] = np.inf
    with pytest.raises(ValueError, match="^wrenches: contains NaN or inf"):
        gc.closure_batch(bad)
    with pytest.raises(ValueError, match="^workers:"):
        gc.closure_batch(bad, workers=0)


def test_closure_batch_of_wrench_systems_of_any_sizes(rng):
    """A sequence of WrenchSystem, as quality_batch takes one (it was refused as an array that
    would not convert): mixed dimensions, sizes and bisense wrenches, one by one."""
    systems = []
    for _ in range(120):
        d = int(rng.choice([2, 3, 6]))
        n, k = int(rng.integers(1, 2 * d + 3)), int(rng.integers(0, 2))
        bi = rng.normal(size=(k, d)) if k else None
        systems.append(gc.WrenchSystem(rng.normal(size=(n, d)), bi))
    expected = [gc.closure(ws).closed for ws in systems]
    assert 0 < sum(expected) < len(expected)
    for workers in (1, 2):
        assert gc.closure_batch(systems, workers=workers).tolist() == expected
    assert gc.closure_batch([]).shape == (0,)
    with pytest.raises(ValueError, match="^wrenches: pass a"):
        gc.closure_batch(systems[0])
    with pytest.raises(ValueError, match="^bisense: not used"):
        gc.closure_batch(systems, bisense=np.zeros((120, 1, 3)))


def test_closure_and_l1_agree_on_a_thin_set_just_inside():
    # Ten points within ~1e-9 of their size of a line, the origin 8.13e-10 of the scale inside
    # their hull (rational arithmetic on these doubles). Closure took an escape that ten
    # wrenches opposed by that much, as good to its former 1e-9 tolerance; l1 called it closed.
    w = np.array(
        [
            [1.0840116785944094, -2.186515989442688],
            [1.2917563038644417, -2.6055492578116093],
            [0.09797787483478537, -0.1976271902333208],
            [-0.7225212020091254, 1.4573682089531745],
            [0.13212269705245203, -0.26649933824840616],
            [-0.9301229430358685, 1.8761132575410702],
            [1.457827773687375, -2.940525305256667],
            [0.23834841119400052, -0.4807629293452068],
            [1.3148042102348259, -2.6520382590700815],
            [0.40450458020757624, -0.8159097958215218],
        ]
    )
    ws = gc.WrenchSystem(w)
    scale = np.linalg.norm(w, axis=1).max()
    q = gc.quality(ws, "l1")
    assert q.closed and q.value == pytest.approx(8.128297069168789e-10 * scale, abs=1e-10 * scale)
    c = gc.closure(ws)
    assert c.closed
    assert np.all(c.internal_force > 0)
    assert (
        np.linalg.norm(ws.grip_matrix() @ c.internal_force)
        <= 1e-12 * scale * np.abs(c.internal_force).sum()
    )


def _near_the_boundary_of_closure(rng):
    """Gaussian wrenches moved so that one facet of their hull passes within 1e-13 to 1e-9 of
    their scale of the origin, on either side."""
    d = int(rng.integers(2, 6))
    w = rng.normal(size=(int(rng.integers(d + 1, 3 * d + 2)), d))
    hull = ConvexHull(w)
    facet = hull.equations[rng.integers(len(hull.equations))]
    normal, offset = facet[:d], facet[d]
    off = np.abs(w).max() * rng.choice([-1.0, 1.0]) * 10.0 ** rng.uniform(-13, -9)
    return w + (offset + off) * normal


@pytest.mark.parametrize(
    "metric, method, ball",
    [
        ("l1", "auto", None),
        ("linf", "auto", None),
        ("hybrid", "auto", None),
        ("l1", "brute", None),
        ("linf", "brute", None),
        ("l1", "auto", "ellipsoid"),
        ("hybrid", "auto", "ellipsoid"),
        ("linf", "auto", "box"),
    ],
)
def test_quality_takes_the_closure_verdict_near_the_boundary_of_closure(metric, method, ball):
    # The expansion and the closure test each decide with a tolerance of ~1e-10 of the scale;
    # before quality took closure's verdict there, they disagreed on a third of these sets
    # (l1) and more (linf, hybrid: an expansion that cannot enclose the origin), and an
    # ellipsoid's closure test on the mapped wrenches disagreed with the one on the given.
    rng = np.random.default_rng(7)
    for _ in range(150):
        ws = gc.WrenchSystem(_near_the_boundary_of_closure(rng))
        c = gc.closure(ws)
        shape = ball
        if ball == "ellipsoid":
            rotation, _ = np.linalg.qr(rng.normal(size=(ws.dim, ws.dim)))
            shape = rotation @ np.diag(10.0 ** rng.uniform(-2, 2, ws.dim)) @ rotation.T
            shape = (shape + shape.T) / 2
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", gc.InexactWarning)  # an unproven radius
            q = gc.quality(ws, metric, method=method, ball=shape)
            if method == "auto" and ball is None:
                (v,) = gc.quality_batch(ws.unisense[None], metric)
                assert v == q.value
        assert q.closed == c.closed
        assert q.value >= 0.0 and (q.closed or q.value == 0.0)
        assert (q.signed >= 0.0) == q.closed or q.signed == 0.0


def test_a_set_thin_but_not_flat_across_a_direction_is_closure():
    # 3000 wrenches in a slab 2e-8 thick: the smallest singular value (2e-8) is below the
    # rank's cutoff (1e-10 of the scale times sqrt(n)), yet four wrenches resist the escape
    # ±e6 by 1e-8, beyond the radius tolerance (1e-10 of the scale, ~6e-10). The rank test
    # alone reported such sets open, and l1 0.
    w = slab(3000, 1e-8)
    ws = gc.WrenchSystem(w)
    assert lp_closure(w, np.zeros((0, 6)))
    c = gc.closure(ws)
    assert c.closed
    check_certificate(ws, c)
    q = gc.quality(ws, "l1")
    assert q.closed and 0 < q.value <= 1e-8  # the support along ±e6
