"""Contact models, wrench systems and screw theory."""

from __future__ import annotations

import pickle
import warnings

import numpy as np
import pytest

import graspcore as gc
from graspcore import screw


def test_frictionless_wrench_is_normal_and_moment():
    p = np.array([[0.1, 0.2, 0.3]])
    n = np.array([[0.0, 0.0, -2.0]])
    ws = gc.contact_wrenches(p, n, center=[0.1, 0.0, 0.0], torque_scale=0.5)
    nn = np.array([0.0, 0.0, -1.0])
    expected = np.concatenate([nn, np.cross(p[0] - [0.1, 0, 0], nn) / 0.5])
    np.testing.assert_allclose(ws.unisense[0], expected, atol=1e-15)
    assert ws.contact.tolist() == [0]
    assert ws.dim == 6


@pytest.mark.parametrize("edges", [3, 4, 8, 16])
def test_friction_cone_edges(edges):
    mu = 0.7
    ws = gc.contact_wrenches(
        [[0, 0, 1.0], [1.0, 0, 0]],
        [[0, 0, -1.0], [-1.0, 0, 0]],
        model="friction",
        mu=mu,
        edges=edges,
    )
    assert ws.unisense.shape == (2 * edges, 6)
    assert ws.contact.tolist() == [0] * edges + [1] * edges
    forces = ws.unisense[:, :3]
    np.testing.assert_allclose(np.linalg.norm(forces, axis=1), 1.0)
    cos = np.concatenate([forces[:edges] @ [0, 0, -1.0], forces[edges:] @ [-1.0, 0, 0]])
    np.testing.assert_allclose(cos, np.cos(np.arctan(mu)))
    # Edges are spread evenly: their tangential parts sum to zero.
    np.testing.assert_allclose(forces[:edges].sum(axis=0)[:2], 0.0, atol=1e-12)


def test_planar_contacts():
    ws = gc.contact_wrenches(
        [[1.0, 0.0], [-1.0, 0.0]], [[-1.0, 0.0], [1.0, 0.0]], model="friction", mu=1.0
    )
    assert ws.unisense.shape == (4, 3)
    np.testing.assert_allclose(np.abs(ws.unisense[:, 2]), np.sin(np.pi / 4))
    fl = gc.contact_wrenches([[1.0, 0.0]], [[-1.0, 0.0]])
    np.testing.assert_allclose(fl.unisense, [[-1.0, 0.0, 0.0]])


def test_soft_finger_torsion():
    ws = gc.contact_wrenches(
        [[0, 0, 1.0]], [[0, 0, -1.0]], model="soft", mu=0.5, edges=4, torsion=0.2
    )
    assert ws.unisense.shape == (8, 6)
    # Torque about the normal is +-torsion * normal force component.
    tz = ws.unisense[:, 5] - np.cross([0, 0, 1.0], ws.unisense[:, :3])[:, 2]
    np.testing.assert_allclose(np.abs(tz), 0.2 * np.cos(np.arctan(0.5)))


def test_wrench_system_is_frozen_and_picklable():
    ws = gc.WrenchSystem(np.eye(3), np.ones((1, 3)), contact=[0, 1, 1, 2])
    assert ws.grip_matrix().shape == (3, 4)
    np.testing.assert_array_equal(ws.grip_matrix()[:, 0], [1, 1, 1])
    with pytest.raises(AttributeError):
        ws.dim = 4
    with pytest.raises(ValueError):
        ws.unisense[0, 0] = 5.0
    assert pickle.loads(pickle.dumps(ws)) == ws
    assert repr(ws) == "WrenchSystem(d=3, unisense=3, bisense=1)"
    q = gc.quality(gc.WrenchSystem(np.vstack([np.eye(3), -np.eye(3)])))
    q2 = pickle.loads(pickle.dumps(q))
    assert q2.value == q.value and q2.metric == "l1"
    assert repr(q).startswith("Quality(l1=0.57735")
    c = pickle.loads(pickle.dumps(gc.closure(ws)))
    assert isinstance(c.closed, bool)
    with pytest.raises(AttributeError):
        q.value = 1.0


def test_results_compare_by_value():
    """Every result kind equals its pickled copy, field by field (arrays element-wise), and
    differs from a result with another value; results hold arrays, so they are unhashable."""
    from graspcore import examples, planar, qst, synthesis

    octa = np.vstack([np.eye(3), -np.eye(3)])
    ws = gc.WrenchSystem(octa)
    box = examples.object("box")
    results = [
        gc.quality(ws, "l1"),
        gc.closure(ws),
        gc.closure(gc.WrenchSystem(np.eye(3))),  # open: an escape twist, no force
        planar.optimal_three_finger(examples.polygon("star")),
        qst.select(np.vstack([octa, 0.5 * octa]), 6, method="greedy"),
        synthesis.wrench_map(box, 50, seed=0),
        synthesis.is_exceptional(box),
        synthesis.closure_grasp(box),
    ]
    results.append(synthesis.optimal_grasp(box, 3, candidates=10))
    for r in results:
        copy = pickle.loads(pickle.dumps(r))
        assert copy == r and not (copy != r), r
        with pytest.raises(TypeError):
            hash(r)
        # frozen through and through: no array field can be written in place (the planar
        # grasp's contacts, a selection's and an optimal grasp's indices could), nor in the
        # pickled copy (unpickling left its arrays writable)
        for held in (r, copy):
            for a in (v for v in vars(held).values() if isinstance(v, np.ndarray) and v.size):
                with pytest.raises(ValueError, match="read-only"):
                    a.flat[0] = a.flat[0]
    assert gc.quality(ws, "l1") != gc.quality(gc.WrenchSystem(2 * octa), "l1")
    assert gc.quality(ws, "l1") != gc.quality(ws, "linf")
    assert gc.closure(ws) != gc.closure(gc.WrenchSystem(np.eye(3)))
    assert results[0] != results[1]


def test_pitch_and_axis_of_screws_whose_halves_differ_by_hundreds_of_orders():
    """The force and moment halves are scaled apart: the pitch of (1e-100 e1, 1e100 e1) was
    inf (the scaled force's square underflowed) and its axis the line at infinity."""
    for a, b in ((1e-80, 1e80), (1e-100, 1e100), (1e-300, 1.0), (1e150, 1e-150)):
        s = np.array([a, 0, 0, b, 0, 0])
        assert screw.pitch(s) == pytest.approx(b / a, rel=1e-15)
        np.testing.assert_array_equal(screw.plucker(s), [a, 0, 0, 0, 0, 0])
    s = np.array([1e-100, 2e-100, 0, 3e90, -1e90, 5e90])
    assert screw.pitch(s) == pytest.approx(2e189, rel=1e-14)
    # A moment nearly orthogonal to a force 1e600 below it: the pitch 1e300 was inf (the
    # halves' ratio of scales, 2^1993, overflowed before the tiny cosine scaled it back).
    assert screw.pitch([1e-300, 0, 0, 1, 1e300, 0]) == pytest.approx(1e300, rel=1e-15)
    # (The moment's 1e-10 is subnormal once the moment is scaled to its 1e300: 13 digits.)
    assert screw.pitch([1e-300, 0, 0, 1e-10, 1e300, 0]) == pytest.approx(1e290, rel=1e-13)
    assert screw.pitch([1e-300, 0, 0, 1e10, 1e300, 0]) == np.inf
    np.testing.assert_allclose(screw.plucker(s), [1e-100, 2e-100, 0, 2.8e90, -1.4e90, 5e90])


def test_screw_basics():
    w = np.array([0.0, 0.0, 1.0, 2.0, 0.0, 0.5])
    assert screw.pitch(w) == pytest.approx(0.5)
    assert screw.magnitude(w) == pytest.approx(1.0)
    assert screw.pitch([0, 0, 0, 0, 0, 1.0]) == np.inf
    np.testing.assert_allclose(screw.plucker(w), [0, 0, 1.0, 2.0, 0.0, 0.0])
    a, b = np.arange(6.0), np.arange(6.0)[::-1]
    assert screw.virtual_coefficient(a, b) == pytest.approx(a[:3] @ b[3:] + a[3:] @ b[:3])
    assert screw.virtual_coefficient(a, b) == screw.virtual_coefficient(b, a)
    force = np.array([0, 0, 1.0, 0, 0, 0])
    assert screw.classify(force, [0, 0, 0, 0, 0, 1.0]) == "repelling"
    assert screw.classify(force, [0, 0, 0, 0, 0, -1.0]) == "contrary"
    assert screw.classify(force, [0, 0, 1.0, 0, 0, 0]) == "reciprocal"
    # The tolerance is relative: a tiny wrench still does work, a rounding error does not.
    assert screw.classify(1e-20 * force, [0, 0, 0, 0, 0, 1.0]) == "repelling"
    assert screw.classify(1e20 * force, [0, 0, 0, 0, 1e-30, 1.0]) == "repelling"
    assert screw.classify(1e20 * force, [1.0, 0, 0, 0, 0, 1e-13]) == "reciprocal"
    # One screw each: many used to be classified by their first rows alone.
    with pytest.raises(ValueError, match="^wrench: classify takes one screw"):
        screw.classify(np.stack([force, -force]), [0, 0, 0, 0, 0, 1.0])
    with pytest.raises(ValueError, match="^twist: classify takes one screw"):
        screw.classify(force, np.zeros((2, 6)))
    many = screw.pitch(np.tile(w, (4, 1)))
    assert many.shape == (4,)


@pytest.mark.parametrize(
    "space, model",
    [(3, "frictionless"), (3, "friction"), (3, "soft"), (2, "frictionless"), (2, "friction")],
)
def test_contact_wrenches_batch_equals_one_grasp_at_a_time(rng, space, model):
    points, normals = rng.normal(size=(2, 40, 4, space))
    kw = dict(model=model, mu=0.7, edges=5, center=rng.normal(size=space), torque_scale=0.3)
    if model == "soft":
        kw["torsion"] = 0.2
    wrenches, contact = gc.contact_wrenches_batch(points, normals, **kw)
    for b in range(len(points)):
        ws = gc.contact_wrenches(points[b], normals[b], **kw)
        np.testing.assert_array_equal(wrenches[b], ws.unisense)
        np.testing.assert_array_equal(contact, ws.contact)
    systems = [gc.WrenchSystem(w, contact=contact) for w in wrenches]
    np.testing.assert_array_equal(
        gc.quality_batch(wrenches, "hybrid", groups=contact), gc.quality_batch(systems, "hybrid")
    )


def test_contact_wrenches_batch_rejects_bad_input_by_name(rng):
    points = rng.normal(size=(3, 4, 3))
    assert gc.contact_wrenches_batch(points[:0], points[:0], model="friction")[0].shape == (
        0,
        32,
        6,
    )
    for bad in [points[0], points[:, :0], np.zeros((3, 4, 4))]:
        with pytest.raises(ValueError, match="^points: must be a"):
            gc.contact_wrenches_batch(bad, bad)
    with pytest.raises(ValueError, match="^normals: must have the shape"):
        gc.contact_wrenches_batch(points, points[:, :3])
    normals = points.copy()
    normals[2, 1] = 0.0
    with pytest.raises(ValueError, match="^normals: normal 1 of grasp 2 is zero"):
        gc.contact_wrenches_batch(points, normals)
    points[1, 0, 0] = np.nan
    with pytest.raises(ValueError, match="^points: contains NaN"):
        gc.contact_wrenches_batch(points, points)
    with pytest.raises(ValueError, match="^edges:"):
        gc.contact_wrenches_batch(normals, normals + 1, model="friction", edges=2)


def test_normals_of_any_magnitude_build_the_same_grasps_alone_or_in_a_batch():
    """Normals are directions: 1e-200 and subnormal ones build what unit ones build, in the
    batch calls too (their check took a norm, which underflows below 1e-162, and called them
    zero; a single grasp called subnormal ones zero)."""
    p = np.array([[0, 0, 1.0], [0, 0, -1.0], [1.0, 0, 0], [-1.0, 0, 0]])
    unit = gc.contact_wrenches(p, -p, model="friction")
    value = gc.exact_cone_quality(p, -p).value
    for size in (1e-200, 1e-310, 1e200):
        n = -p * size
        assert gc.contact_wrenches(p, n, model="friction") == unit
        wrenches, _ = gc.contact_wrenches_batch(p[None], n[None], model="friction")
        assert np.array_equal(wrenches[0], unit.unisense)
        assert gc.exact_cone_quality(p, n).value == value
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # no numpy overflow from the check
            assert gc.exact_cone_quality_batch(p[None], n[None])[0] == value
    with pytest.raises(ValueError, match="normals: normal 1 of grasp 0 is zero"):
        gc.contact_wrenches_batch(p[None], (-p * [[1], [0], [1], [1]])[None])


@pytest.mark.parametrize("size", [1.0, 1e160, 1e-170, 1e300])
def test_classify_tells_work_at_any_size(size):
    """`w ⊙ t` and `|w|·|t|` overflowed (1e160) or underflowed (1e-170) and called every pair
    reciprocal."""
    w = size * np.array([1.0, 0, 0, 0, 0, 0])
    t = size * np.array([0, 0, 0, 1.0, 0, 0])
    assert screw.classify(w, t) == "repelling"
    assert screw.classify(-w, t) == "contrary"
    assert screw.classify(w, np.roll(t, 1)) == "reciprocal"
