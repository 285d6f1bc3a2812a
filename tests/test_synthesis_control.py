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


def test_minimal_forces_of_targets_at_the_ends_of_the_float_range():
    """Forces are homogeneous in the target: at 8e307 (finite entries, an overflowing norm)
    `linf` returned zeros and `l1` an error naming `direction`; at 1e-310 `l1` failed."""
    ws = gc.WrenchSystem(np.vstack([np.eye(6), -np.eye(6)]))
    ft, grip = gc.ForceTargets(ws), ws.grip_matrix()
    for size in (8e307, 1.7e308, 1e-310, 1.0):
        w = size * np.array([1.0, -0.5, 1.0, 1.0, 0.25, -1.0])
        for metric in ("l1", "linf"):
            f = ft.minimal(w, metric=metric)
            np.testing.assert_allclose(grip @ f, w, rtol=1e-12, atol=0.0)
            assert np.abs(f).max() == pytest.approx(size, rel=1e-12)


def test_forces_beyond_the_float_range_are_an_error_naming_the_target():
    """A target near the largest float that only larger forces generate: `solve` returned
    inf entries (and the minimal distributions could), `coefficients` inf and λ = inf."""
    p = np.array([[0, 0, 1.0], [0, 0, -1.0], [1.0, 0, 0], [-1.0, 0, 0]])
    ft = gc.ForceTargets(gc.contact_wrenches(p, -p, model="friction", mu=0.5, edges=8))
    w = np.array([1.0, 0.5, -0.3, 0.1, 0.2, 0.3])
    assert np.isfinite(ft.solve(1e307 * w)).all()
    for call in (ft.solve, ft.update, lambda t: ft.minimal(t, metric="l1")):
        with pytest.raises(ValueError, match="w: the forces that generate it exceed"):
            call(1.79e308 * w)
    p = np.array([[1.0, 0.2, 0.1], [-1, -0.1, 0.2], [0.1, 1, 0.3], [-0.2, -1, -0.1]])
    p = np.vstack([p, [[0.3, 0.1, 1.0], [-0.1, 0.2, -1.0]]])
    ft = gc.ForceTargets(
        gc.contact_wrenches(p, -np.sign(p) * (np.abs(p) == 1), mu=0.5, edges=4, model="friction")
    )
    with pytest.raises(ValueError, match="w: the forces that generate it exceed"):
        ft.coefficients(np.full(6, 1e308))


def test_coefficients_do_not_share_the_targets_basis():
    """Writing into the returned basis changed `ForceTargets.basis` and later results."""
    p = np.array([[0, 0, 1.0], [0, 0, -1.0], [1.0, 0, 0], [-1.0, 0, 0]])
    ft = gc.ForceTargets(gc.contact_wrenches(p, -p, model="friction", mu=0.5, edges=8))
    before = ft.basis
    basis, cp, lam = ft.coefficients(np.full(6, 0.1))
    basis[:] = 0
    np.testing.assert_array_equal(ft.basis, before)
    np.testing.assert_array_equal(ft.coefficients(np.full(6, 0.1))[0], before)


def _least_max_by_linprog(ws, w):
    """min max_i |f_i| with grip · f = w and unisense f >= 0 (bisense g = g⁺ - g⁻), by HiGHS."""
    from scipy.optimize import linprog

    bisense, unisense = ws.bisense, ws.unisense
    k, n, d = len(bisense), len(unisense), ws.dim
    nv = 2 * k + n  # g⁺, g⁻, f, then t
    a_eq = np.hstack([bisense.T, -bisense.T, unisense.T, np.zeros((d, 1))])
    # g⁺ + g⁻ <= t and f <= t (an optimum has g⁺ g⁻ = 0, so g⁺ + g⁻ = |g|).
    a_ub = np.hstack([np.eye(nv)[:k] + np.eye(nv)[k : 2 * k], -np.ones((k, 1))])
    a_ub = np.vstack([a_ub, np.hstack([np.eye(nv)[2 * k :], -np.ones((n, 1))])])
    res = linprog(
        np.r_[np.zeros(nv), 1.0],
        A_ub=a_ub,
        b_ub=np.zeros(len(a_ub)),
        A_eq=a_eq,
        b_eq=w,
        bounds=[(0, None)] * (nv + 1),
        method="highs",
    )
    assert res.status == 0
    return res.fun


def _assert_least_max(ws, w):
    f = gc.ForceTargets(ws).minimal(w, metric="linf")
    np.testing.assert_allclose(ws.grip_matrix() @ f, w, atol=1e-7 * np.abs(f).max())
    assert np.all(f[len(ws.bisense) :] >= 0)
    assert np.abs(f).max() == pytest.approx(_least_max_by_linprog(ws, w), rel=1e-7)
    return f


def test_least_max_force_distribution_equals_linprog():
    rng = np.random.default_rng(77)
    checked = 0
    for _ in range(30):
        p = rng.normal(size=(4, 3))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        ws = gc.contact_wrenches(p, -p, model="friction", mu=0.6, edges=4)
        if not gc.closure(ws).closed:
            continue
        checked += 1
        w = rng.normal(size=6)
        f = _assert_least_max(ws, w)
        # The l1-minimal distribution has no larger total force.
        assert np.abs(gc.ForceTargets(ws).minimal(w)).sum() <= np.abs(f).sum() * (1 + 1e-9)
    assert checked > 5


@pytest.mark.parametrize("s", [1e-200, 1e-50, 1e50, 1e200])
def test_minimal_force_distributions_do_not_depend_on_the_scale(s):
    """Scaling the wrenches and w alike leaves the optimal forces' size unchanged. Below unit
    scale the least-max distribution used to fail its own check ("did not verify"): its sign
    tolerance was a wrench, 1e-8 of |w|, against forces of order 1."""
    rng = np.random.default_rng(5)
    rng.normal(size=(40, 3))
    wrenches, w = rng.normal(size=(12, 6)), 0.1 * rng.normal(size=6)
    ws, scaled = gc.WrenchSystem(wrenches), gc.WrenchSystem(wrenches * s)
    assert gc.closure(scaled).closed
    for metric, size in (("l1", np.sum), ("linf", np.max)):
        f = gc.ForceTargets(scaled).minimal(w * s, metric=metric)
        assert np.all(f >= 0)
        np.testing.assert_allclose(scaled.grip_matrix() @ f / s, w, atol=1e-9)
        assert size(f) == pytest.approx(size(gc.ForceTargets(ws).minimal(w, metric=metric)))
    assert np.max(f) == pytest.approx(_least_max_by_linprog(ws, w), rel=1e-7)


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
    # variables (d!-like cost) used to run for good.
    data = np.load(Path(__file__).parent / "data" / "stalled_least_max.npz")
    ws = gc.WrenchSystem(data["unisense"], data["bisense"])
    assert gc.closure(ws).closed
    _assert_least_max(ws, data["w"])


def test_degenerate_least_max_lps_finish():
    # 35 fuzzed closure systems (d = 2..6, up to 24 wrenches, repeated and rounded rows) whose
    # least-max LP raised "did not finish": the ratio test took pivots of 1e-12, rounding of a
    # zero, and the next basis was singular; the last one raised "w is outside the span" (a
    # wrong SVD of its wide grip matrix).
    data = np.load(Path(__file__).parent / "data" / "degenerate_least_max.npz")
    for i in range(len(data.files) // 3):
        ws = gc.WrenchSystem(data[f"unisense_{i}"], data[f"bisense_{i}"])
        assert gc.closure(ws).closed
        _assert_least_max(ws, data[f"w_{i}"])


def test_least_max_forces_of_many_soft_fingers():
    """With z free of cost the least-max LP is dual degenerate: on most grasps of 7-8 soft
    fingers its simplex stalled to the pivot cap (14 s here, then RuntimeError). Now its
    objective is tilted by 1e-10; the optimum is HiGHS's."""
    p = np.array(
        [
            [0.10946133598171867, 0.3608911027234759, 0.8898387369384937],
            [-0.5210351112459856, 0.45879697847004847, -0.1419076675797852],
            [-0.5210351112459856, -0.5648442698814328, 0.02159424644481698],
            [-0.2822584032652382, 0.8229914346350469, 0.6799229565604483],
            [0.2081493621740712, 0.06495809852304099, 0.8898387369384937],
            [-0.5210351112459856, -0.17376747990996289, 0.3301428265350017],
            [0.11336477194958954, -0.479791088773987, -0.8898387369384937],
            [0.0635537059023463, 0.8229914346350469, 0.7419171465244715],
        ]
    )
    n = np.array(
        [[0, 0, -1], [1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 0, -1], [1, 0, 0], [0, 0, 1], [0, -1, 0]]
    )
    w = np.array([-1.1634948, -2.3856257, -0.6484718, -1.8821362, -1.0931752, -0.1822740])
    ws = gc.contact_wrenches(p, n, model="soft", mu=0.45813219116201015, edges=12, torsion=0.2)
    f = gc.ForceTargets(ws).minimal(w, metric="linf")
    np.testing.assert_allclose(ws.grip_matrix() @ f, w, rtol=1e-9, atol=1e-9)
    assert f.min() >= 0.0
    assert np.abs(f).max() == pytest.approx(_least_max_by_linprog(ws, w), rel=1e-7)
