"""Every bad input is a ValueError naming the argument; nothing panics."""

from __future__ import annotations

import numpy as np
import pytest

import graspcore as gc

P = np.array([[0, 0, 1.0], [0, 0, -1.0], [1.0, 0, 0]])
N = -P


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"points": [[np.nan, 0, 0]], "normals": [[1.0, 0, 0]]}, "points"),
        ({"points": [[np.inf, 0, 0]], "normals": [[1.0, 0, 0]]}, "points"),
        ({"points": [[0, 0, 0]], "normals": [[0.0, 0, 0]]}, "normals"),
        ({"points": [[0, 0, 0]], "normals": [[1.0, 0]]}, "normals"),
        ({"points": [[0, 0, 0, 0]], "normals": [[1.0, 0, 0, 0]]}, "points"),
        ({"points": np.zeros((0, 3)), "normals": np.zeros((0, 3))}, "points"),
        ({"points": P, "normals": N, "model": "friction", "mu": -0.1}, "mu"),
        ({"points": P, "normals": N, "model": "friction", "edges": 2}, "edges"),
        ({"points": P, "normals": N, "model": "sticky"}, "model"),
        ({"points": P, "normals": N, "model": "soft", "torsion": -1.0}, "torsion"),
        ({"points": P, "normals": N, "torque_scale": 0.0}, "torque_scale"),
        # torques overflowing to inf were reported as "unisense: contains NaN or inf"
        (
            {"points": [[1.0, 2.0, 0]], "normals": [[1.0, 0, 0]], "torque_scale": 1e-308},
            "^torque_scale",
        ),
        (
            {"points": [[1e308, -1e308, 0]], "normals": [[1.0, 1.0, 0]], "center": [-1e308, 0, 0]},
            "^torque_scale",
        ),
        ({"points": P, "normals": N, "center": [0, 0]}, "center"),
        ({"points": [[1.0, 0.0]], "normals": [[-1.0, 0.0]], "model": "soft"}, "model"),
        # text and bools were numbers: mu="0.5" scored with 0.5, mu=True with 1
        ({"points": P, "normals": N, "mu": "0.5"}, "^mu: must be a number, got '0.5'"),
        ({"points": P, "normals": N, "mu": True}, "^mu: must be a number, got True"),
        ({"points": P, "normals": N, "torque_scale": b"1"}, "^torque_scale: must be a number"),
    ],
)
def test_contact_wrenches_rejects(kwargs, name):
    with pytest.raises(ValueError, match=name):
        gc.contact_wrenches(**kwargs)


def test_wrench_system_rejects():
    with pytest.raises(ValueError, match="unisense"):
        gc.WrenchSystem([[np.nan, 1.0]])
    with pytest.raises(ValueError, match="unisense"):
        gc.WrenchSystem(np.zeros(3))
    with pytest.raises(ValueError, match="bisense"):
        gc.WrenchSystem(np.eye(3), np.ones((1, 2)))
    with pytest.raises(ValueError, match="contact"):
        gc.WrenchSystem(np.eye(3), contact=[0, 1])
    # text and None were numpy's TypeError; 1e30 overflowed the cast to "must be >= 0"
    for labels in (["a", "b", "c"], [None, 0, 1], [0.5, 0, 1], [1e30, 0, 1], [2**63, 0, 1]):
        with pytest.raises(ValueError, match="^contact: "):
            gc.WrenchSystem(np.eye(3), contact=labels)
    assert gc.WrenchSystem(np.eye(3), contact=[2.0, 0, 2]).contact.tolist() == [2, 0, 2]
    with pytest.raises(ValueError, match="unisense"):
        gc.WrenchSystem("abc")


def test_quality_rejects():
    ws = gc.WrenchSystem(np.vstack([np.eye(3), -np.eye(3)]))
    with pytest.raises(ValueError, match="metric"):
        gc.quality(ws, "l3")
    with pytest.raises(ValueError, match="method"):
        gc.quality(ws, method="fast")
    with pytest.raises(ValueError, match="ws"):
        gc.quality(np.eye(3))
    with pytest.raises(ValueError, match="offset"):
        gc.quality(ws, offset=[1.0, 2.0])
    with pytest.raises(ValueError, match="task"):
        gc.quality(ws, task=[[np.nan, 0, 0]])
    with pytest.raises(ValueError, match="task"):
        gc.quality(ws, "sigma_min", task=[[0, 0, 0.0]])
    for metric in ("sigma_min", "null"):
        # offset is a task of one wrench inside, but the message names what the caller gave.
        with pytest.raises(ValueError, match="^offset: is not defined"):
            gc.quality(ws, metric, offset=[0, 0, 0.0])
        with pytest.raises(ValueError, match="^offset: is not defined"):
            gc.quality_batch(ws.unisense[None], metric, offset=[0, 0, 0.0])
        with pytest.raises(ValueError, match="^offset: is not defined"):
            gc.quality_batch([ws], metric, offset=[0, 0, 0.0])
    with pytest.raises(ValueError, match="points"):
        gc.residual_radius([[1.0, np.inf]])
    with pytest.raises(ValueError, match="ws"):
        gc.closure([[1.0]])


def test_brute_refuses_huge_inputs_instead_of_hanging():
    big = gc.WrenchSystem(np.random.default_rng(0).normal(size=(400, 6)))
    with pytest.raises(ValueError, match="brute"):
        gc.quality(big, "l1", method="brute")


def test_counts_beyond_the_limits_are_value_errors():
    """Absurd counts are refused at once: 10^9 cone edges aborted the process (a failed 12 GB
    allocation in the core), a million workers took over a minute to fail with a
    RuntimeError, and m = 2^70 in select was an OverflowError."""
    for edges in (10**9, 2**70):
        with pytest.raises(ValueError, match="^edges: .* above the limit"):
            gc.contact_wrenches(P, N, model="friction", edges=edges)
        with pytest.raises(ValueError, match="^edges: .* above the limit"):
            gc.contact_wrenches_batch(P[None], N[None], model="soft", edges=edges)
    # Each contact's edges are within the limit, all of them together are not.
    many = np.tile(P, (10, 1))
    with pytest.raises(ValueError, match="^edges: 30 contacts would make .* wrenches"):
        gc.contact_wrenches(many, -many, model="friction", edges=gc._native.MAX_WRENCHES // 10)
    grasps = np.zeros((2, 6, 3))
    for workers in (gc._native.MAX_WORKERS + 1, 10**6, 2**40):
        with pytest.raises(ValueError, match="^workers: .* above the limit"):
            gc.quality_batch(grasps, workers=workers)
        with pytest.raises(ValueError, match="^workers: .* above the limit"):
            gc.closure_batch(grasps, workers=workers)
    points = np.random.default_rng(0).normal(size=(50, 3))
    with pytest.raises(ValueError, match="^m: the K.M.Y. grid would shoot more than"):
        gc.qst.select(points, 2**70)
    assert len(gc.qst.select(points, 2**70, method="greedy").indices) <= 50
    with pytest.raises(ValueError, match="samples"):
        gc.synthesis.is_exceptional(gc.examples.object("box"), samples=0)


def test_batch_rejects():
    with pytest.raises(ValueError, match="wrenches"):
        gc.quality_batch(np.zeros((3, 4)))
    with pytest.raises(ValueError, match="workers"):
        gc.quality_batch(np.zeros((1, 4, 3)), workers=0)
    with pytest.raises(ValueError, match="bisense"):
        gc.quality_batch(np.zeros((2, 4, 3)), bisense=np.zeros((1, 1, 3)))
    with pytest.raises(ValueError, match="^wrenches: contains NaN"):
        gc.quality_batch(np.full((1, 4, 3), np.nan))
    # The message says which grasp: the first bad one, whatever the workers (it said none).
    late = np.ones((300, 4, 3))
    late[[37, 120, 250], 2, 1] = np.inf
    for workers in (1, 2, None):
        for call in (gc.quality_batch, gc.closure_batch):
            with pytest.raises(ValueError, match=r"^wrenches: contains NaN or inf \(grasp 37\)$"):
                call(late, workers=workers)
        points = np.ones((300, 4, 3))
        points[[37, 120], 1] = np.nan
        with pytest.raises(ValueError, match=r"^points: contains NaN or inf \(grasp 37\)$"):
            gc.exact_cone_quality_batch(points, -points, workers=workers)
    with pytest.raises(ValueError, match=r"^points: contains NaN or inf \(grasp 37\)$"):
        gc.contact_wrenches_batch(points, -points)
        systems = [gc.WrenchSystem(np.eye(3))] * 60 + [gc.WrenchSystem(np.ones((20, 13)))] * 2
        with pytest.raises(ValueError, match=r"^wrenches: wrench dimension 13 .* \(grasp 60\)$"):
            gc.quality_batch(systems, "l2", workers=workers)
    with pytest.raises(ValueError, match="^bisense: contains NaN or inf"):
        gc.quality_batch(np.ones((2, 4, 3)), bisense=np.full((2, 1, 3), np.nan))
    # A grasp's own errors are reported under the batch's argument, not the single call's.
    with pytest.raises(ValueError, match="^wrenches: wrench dimension must be at least 1"):
        gc.quality_batch(np.zeros((2, 4, 0)))
    with pytest.raises(ValueError, match="^wrenches: wrench dimension 13 is above"):
        gc.quality_batch(np.ones((2, 20, 13)), "hybrid", groups=np.arange(20) // 2)
    systems = [gc.WrenchSystem(np.ones((20, 13)))]
    with pytest.raises(ValueError, match="^wrenches: wrench dimension 13 is above"):
        gc.quality_batch(systems, "l2")


@pytest.mark.parametrize(
    "call",
    [
        lambda: gc.planar.optimal_three_finger([[0, 0], [1, 0]]),
        lambda: gc.planar.optimal_three_finger(gc.examples.polygon("star"), metric="l2"),
        lambda: gc.contact_wrenches([[1.0, 0], [-1, 0]], [[-1.0, 0], [1, 0]], model="soft"),
        lambda: gc.quality(
            gc.WrenchSystem(np.eye(3)), "l1", ball=[[1, 2, 0], [0, 1, 0], [0, 0, 1]]
        ),
        lambda: gc.quality(gc.WrenchSystem(np.eye(3)), "l1", ball=0.5),
        lambda: gc.quality_batch(np.full((2, 4, 3), np.nan)),
        lambda: gc.Object(gc.examples.object("box").vertices, gc.examples.object("box").faces[:-1]),
        lambda: gc.qst.select(np.vstack([np.eye(3), -np.eye(3)]), 10),
        lambda: gc.quality(np.eye(3)),
        lambda: gc.screw.pitch(np.zeros(5)),
    ],
)
def test_every_input_error_is_a_grasp_error(call):
    """The core's checks (and the planar module's) raised plain ValueError, which
    `except graspcore.GraspError` missed; the native module defines GraspError now."""
    with pytest.raises(gc.GraspError):
        call()


def test_flags_are_bools():
    """`progress="no"` showed a progress bar (any truthy value did), `all_optimal=1` listed."""
    grasps = np.ones((2, 4, 3))
    for call in (gc.quality_batch, gc.closure_batch):
        with pytest.raises(ValueError, match="^progress: must be True or False, got 'no'$"):
            call(grasps, progress="no")
        assert len(call(grasps, progress=np.False_)) == 2
    with pytest.raises(ValueError, match="^progress: must be True or False"):
        gc.exact_cone_quality_batch(grasps, -grasps, progress=None)
    triangle = np.array([[0, 0], [1, 0], [0.5, 0.75**0.5]])
    with pytest.raises(ValueError, match="^all_optimal: must be True or False, got 1$"):
        gc.planar.optimal_three_finger(triangle, all_optimal=1)
    assert len(gc.planar.optimal_three_finger(triangle, all_optimal=True)) >= 1


def test_expansion_dimension_limit_names_the_argument():
    ws = gc.WrenchSystem(np.random.default_rng(0).normal(size=(30, 13)))
    for metric in ("hybrid", "l2"):  # no other engine
        with pytest.raises(ValueError, match=f"^ws: wrench dimension 13 .*computes '{metric}'"):
            gc.quality(ws, metric)
    for metric in ("l1", "linf"):  # "auto" enumerates there
        with pytest.raises(ValueError, match='^ws: wrench dimension 13 .*"auto" or "brute"'):
            gc.quality(ws, metric, method="expand")
    with pytest.raises(ValueError, match='^points: dimension 13 .*"auto" or "brute"'):
        gc.residual_radius(ws.unisense, method="expand")
    # 40 points, and 30 (2.4e10 steps: a 281 s run under the former limit of 4e10)
    for n in (40, 30):
        big = gc.WrenchSystem(np.random.default_rng(0).normal(size=(n, 13)))
        with pytest.raises(
            ValueError, match=r"enumeration \(method='brute'\) needs about .* only exact"
        ):
            gc.quality(big, "l1")
        with pytest.raises(ValueError, match=r"needs about .* steps \(limit 5e9\)"):
            gc.residual_radius(big.unisense)
    assert gc.quality(ws, "sigma_min").value > 0  # not an expansion metric


HUGE = 10**400  # a Python int no float holds: float() raises OverflowError on it
SQUARE = np.array([[0, 0], [1, 0], [1, 1], [0, 1.0]])


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda ws: gc.exact_cone_quality(P, N, mu=HUGE), "mu"),
        (lambda ws: gc.contact_wrenches(P, N, torque_scale=HUGE), "torque_scale"),
        (lambda ws: gc.quality(ws, ball=HUGE), "ball"),
        (lambda ws: gc.quality(ws, offset=[HUGE] * 6), "offset"),
        (lambda ws: gc.quality_batch([[[HUGE] * 6]]), "wrenches"),
        (lambda ws: gc.closure_batch([[[HUGE] * 6]]), "wrenches"),
        (lambda ws: gc.closure_batch(object()), "wrenches"),
        (lambda ws: gc.closure_batch(np.zeros((1, 3, 6)), bisense=[[[HUGE] * 6]]), "bisense"),
        (lambda ws: gc.nasty(ws, [[HUGE] * 6]), "boundary_wrenches"),
        (lambda ws: gc.planar.optimal_three_finger(SQUARE, center=[HUGE, 0]), "center"),
        (lambda ws: gc.planar.optimal_three_finger(SQUARE, feasible=[(0, "x", 1)]), "feasible"),
        (lambda ws: gc.planar.optimal_three_finger(SQUARE, feasible=[(0, HUGE, 1)]), "feasible"),
    ],
)
def test_numbers_no_float_holds_are_value_errors(call, name):
    # They raised OverflowError or TypeError, or a ValueError naming nothing.
    with pytest.raises(ValueError, match=name):
        call(gc.contact_wrenches(P, N, model="friction"))


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: gc.screw.pitch([HUGE] * 6), "s"),
        (lambda: gc.screw.plucker(object()), "s"),
        (lambda: gc.screw.virtual_coefficient([HUGE] * 6, np.ones(6)), "a"),
        (lambda: gc.screw.wrench_on_twist(np.ones(6), [[HUGE] * 6]), "twists"),
        (lambda: gc.screw.classify([HUGE] * 6, np.ones(6)), "wrench"),
        (lambda: gc.screw.classify(np.ones(6), np.ones(6), tol="abc"), "tol"),
        (lambda: gc.screw.classify(np.ones(6), np.ones(6), tol=HUGE), "tol"),
        (lambda: gc.planar.read_polygon(0), "polygon"),  # open(0) would read standard input
        (lambda: gc.planar.read_polygon(None), "polygon"),
        (lambda: gc.Object.from_obj(3), "path"),
    ],
)
def test_screws_and_paths_reject_what_they_cannot_read(call, name):
    with pytest.raises(ValueError, match=name):
        call()


def test_no_screws_against_one_are_no_values():
    # A panic across the FFI boundary before (an index below zero rows).
    for f in (gc.screw.virtual_coefficient, gc.screw.wrench_on_twist):
        assert f(np.zeros((0, 6)), np.ones(6)).shape == (0,)
        assert f(np.ones((1, 6)), np.zeros((0, 6))).shape == (0,)


@pytest.mark.parametrize(
    ("call", "name"),
    [
        (lambda: gc.examples.primitive("box").sample_surface(10**12), "n"),
        (lambda: gc.synthesis.wrench_map(gc.examples.primitive("box"), 10**12), "n"),
        (
            lambda: gc.synthesis.closure_grasp(gc.examples.object("box"), candidates=10**12),
            "candidates",
        ),
        (
            lambda: gc.synthesis.optimal_grasp(gc.examples.primitive("box"), 3, candidates=10**12),
            "candidates",
        ),
        (
            lambda: gc.synthesis.is_exceptional(gc.examples.primitive("box"), samples=10**12),
            "samples",
        ),
    ],
)
def test_sample_counts_beyond_the_limit_are_value_errors(call, name):
    # The analytic primitives took any count, and would have tried to allocate it.
    with pytest.raises(ValueError, match=f"{name}: .* exceed the limit"):
        call()


def test_analytic_examples_name_their_arguments():
    """A seed numpy rejected came out as its TypeError or an unnamed ValueError, and a list as
    the primitive's name as "unhashable type"."""
    box = gc.examples.primitive("box")
    for seed in (-1, 1.5, "a"):
        with pytest.raises(ValueError, match="^seed: "):
            box.sample_surface(5, seed=seed)
        with pytest.raises(ValueError, match="^seed: "):
            gc.synthesis.wrench_map(box, 5, seed=seed)
    with pytest.raises(ValueError, match="^name: unknown object"):
        gc.examples.primitive(["box"])


def test_classify_names_its_own_arguments():
    """classify's checks named wrench_on_twist's arguments, "wrenches" and "twists"."""
    with pytest.raises(ValueError, match="^wrench: contains NaN"):
        gc.screw.classify([np.nan, 0, 0, 0, 0, 1], [0, 0, 0, 1, 0, 0])
    with pytest.raises(ValueError, match="^twist: must have length 3"):
        gc.screw.classify([1, 0, 0], [0, 0, 0, 1, 0, 0])
