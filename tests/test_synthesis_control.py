"""Force targets (paper 2.1): grip · f = w with unisense entries >= 0 for random w."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest

import graspcore as gc
from graspcore import examples, synthesis
from oracles import sphere_grasp


def _systems(rng):
    box = synthesis.closure_grasp(examples.object("box")).wrench_system
    fr = synthesis.closure_grasp(examples.object("l_block"), model="friction").wrench_system
    sph = sphere_grasp(rng, 4, 6)
    # a mixed system: sticky contacts give bisense wrenches (planar, d = 3)
    mixed = gc.WrenchSystem(rng.normal(size=(5, 3)) + [0, 0, 0], bisense=rng.normal(size=(1, 3)))
    return [box, fr, sph, mixed]


def test_force_targets_generate_w_with_nonnegative_unisense(rng):
    for ws in _systems(rng):
        if not gc.closure(ws).closed:
            with pytest.raises(ValueError, match="ws"):
                gc.ForceTargets(ws)
            continue
        ft = gc.ForceTargets(ws)
        grip = ws.grip_matrix()
        k = ws.bisense.shape[0]
        fh = ft.internal_force
        np.testing.assert_allclose(grip @ fh, 0, atol=1e-9)
        assert np.all(fh[k:] > 0)
        for i in range(50):
            w = rng.normal(size=ws.dim) * 10.0 ** rng.uniform(-3, 3)
            f = ft.solve(w) if i % 2 else ft.update(w)
            scale = max(1.0, float(np.abs(f).max()))
            np.testing.assert_allclose(grip @ f, w, atol=1e-9 * scale)
            assert np.all(f[k:] >= 0)
            basis, cp, lam = ft.coefficients(w)
            assert lam >= 0 and len(basis) == ws.dim
            g = lam * fh
            g[basis] += cp
            np.testing.assert_allclose(g, f, atol=1e-9 * scale)
        np.testing.assert_allclose(ft.solve(np.zeros(ws.dim)), 0, atol=1e-15)


def test_force_targets_errors_and_pickle(rng):
    open_ws = gc.WrenchSystem(np.eye(3))
    with pytest.raises(ValueError, match="ws"):
        gc.ForceTargets(open_ws)
    with pytest.raises(ValueError, match="ws"):
        gc.ForceTargets(np.eye(3))
    ws = synthesis.closure_grasp(examples.object("box")).wrench_system
    ft = gc.ForceTargets(ws)
    with pytest.raises(ValueError, match="w"):
        ft.solve(np.zeros(5))
    with pytest.raises(ValueError, match="w"):
        ft.update([np.nan] * 6)
    again = pickle.loads(pickle.dumps(ft))
    w = rng.normal(size=6)
    np.testing.assert_allclose(again.solve(w), ft.solve(w))
    assert "ForceTargets(" in repr(ft)


def test_minimal_force_distribution_equals_linprog(rng):
    from scipy.optimize import linprog

    systems = [
        synthesis.closure_grasp(examples.object("box")).wrench_system,
        sphere_grasp(rng, 4, 6),
        gc.WrenchSystem(
            np.vstack([np.eye(3), -np.ones((1, 3))]) + 0.1 * rng.normal(size=(4, 3)),
            bisense=rng.normal(size=(1, 3)),
        ),
    ]
    for ws in systems:
        if not gc.closure(ws).closed:
            continue
        ft = gc.ForceTargets(ws)
        grip = ws.grip_matrix()
        k = ws.bisense.shape[0]
        n = grip.shape[1]
        for _ in range(10):
            w = rng.normal(size=ws.dim)
            f = ft.minimal(w)
            np.testing.assert_allclose(grip @ f, w, atol=1e-9)
            assert np.all(f[k:] >= -1e-12)
            # oracle: min Σ|f| with f = f+ - f- on bisense (split), f >= 0 on unisense
            a_eq = np.hstack([grip[:, :k], -grip[:, :k], grip[:, k:]])
            res = linprog(np.ones(n + k), A_eq=a_eq, b_eq=w, bounds=[(0, None)] * (n + k))
            assert res.status == 0
            assert np.abs(f).sum() == pytest.approx(res.fun, rel=1e-7)
        np.testing.assert_array_equal(ft.minimal(np.zeros(ws.dim)), 0.0)


def test_least_max_force_distribution_equals_linprog():
    from scipy.optimize import linprog

    rng = np.random.default_rng(77)
    checked = 0
    for _ in range(30):
        p = rng.normal(size=(4, 3))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        ws = gc.contact_wrenches(p, -p, model="friction", mu=0.6, edges=4)
        if not gc.closure(ws).closed:
            continue
        checked += 1
        ft = gc.ForceTargets(ws)
        w = rng.normal(size=6)
        f = ft.minimal(w, metric="linf")
        grip = ws.grip_matrix()
        np.testing.assert_allclose(grip @ f, w, atol=1e-7 * np.abs(f).max())
        assert np.all(f >= 0)
        n = grip.shape[1]
        c = np.zeros(n + 1)
        c[-1] = 1.0  # min t
        a_ub = np.hstack([np.eye(n), -np.ones((n, 1))])  # f_i <= t
        res = linprog(
            c,
            A_ub=a_ub,
            b_ub=np.zeros(n),
            A_eq=np.hstack([grip, np.zeros((6, 1))]),
            b_eq=w,
            bounds=[(0, None)] * (n + 1),
            method="highs",
        )
        assert res.status == 0
        assert np.abs(f).max() == pytest.approx(res.fun, rel=1e-7)
        # The l1-minimal distribution has no larger total force.
        assert np.abs(ft.minimal(w)).sum() <= np.abs(f).sum() * (1 + 1e-9)
    assert checked > 5


def test_least_max_forces_far_above_the_wrench():
    # Barely closure: (1, 0), (-1, e), (-1, -e). Generating (0, 1) needs f = (1/e, 1/e, 0), far
    # beyond the LP's first box of 1e3; that box used to read as "cannot be generated".
    e = 1e-4
    ws = gc.WrenchSystem(np.array([[1.0, 0.0], [-1.0, e], [-1.0, -e]]))
    ft = gc.ForceTargets(ws)
    f = ft.minimal([0.0, 1.0], metric="linf")
    np.testing.assert_allclose(f, [1 / e, 1 / e, 0.0], rtol=1e-9, atol=1e-9 / e)
    np.testing.assert_allclose(ft.minimal([0.0, 1.0]), [1 / e, 1 / e, 0.0], rtol=1e-9)


def test_a_stalled_least_max_lp_finishes():
    # A fuzzed closure system whose least-max LP stalls the simplex. Its Seidel fallback in 26
    # variables (d!-like cost) used to run for good; now a verified answer or a RuntimeError.
    data = np.load(Path(__file__).parent / "data" / "stalled_least_max.npz")
    ws = gc.WrenchSystem(data["unisense"], data["bisense"])
    assert gc.closure(ws).closed
    ft = gc.ForceTargets(ws)
    try:
        f = ft.minimal(data["w"], metric="linf")
    except RuntimeError as exc:
        assert "did not finish" in str(exc)
    else:
        np.testing.assert_allclose(ws.grip_matrix() @ f, data["w"], atol=1e-7 * np.abs(f).max())
