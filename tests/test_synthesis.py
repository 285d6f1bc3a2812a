"""Synthesis: the wrench map, exceptional objects, Steinitz selection, closure grasps on real
meshes (verified by scipy's linprog) and the paper's Q.S.T. bounds."""

from __future__ import annotations

import math
import pathlib

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import graspcore as gc
from graspcore import examples, qst, synthesis
from oracles import lp_closure

DATA = pathlib.Path(__file__).with_name("data")
MESHES = sorted(p.name for p in DATA.glob("random_*.obj")) + ["duck_vhacd.obj"]


def _on_surface(obj, pts, tol=1e-6):
    """Each point lies on the boundary of some convex piece and inside no other (scipy)."""
    hulls = [ConvexHull(v) for v, _ in obj.pieces]
    off = np.stack([np.max(pts @ h.equations[:, :3].T + h.equations[:, 3], axis=1) for h in hulls])
    scale = obj.characteristic_length
    return bool(
        np.all(np.min(np.abs(off), axis=0) < tol * scale)
        and np.all(np.max(off, axis=0) > -tol * scale)
    )


def test_wrench_map_is_n_and_p_cross_n_over_l():
    obj = examples.object("l_block")
    wm = synthesis.wrench_map(obj, 50, seed=1)
    r = wm.points - obj.center_of_mass
    np.testing.assert_allclose(wm.wrenches[:, :3], wm.normals)
    np.testing.assert_allclose(
        wm.wrenches[:, 3:], np.cross(r, wm.normals) / obj.characteristic_length, atol=1e-15
    )
    # Gauss: the area-weighted mean of Γ over ∂B tends to 0 (paper 2.7, Step 1)
    big = synthesis.wrench_map(obj, 20000, seed=2)
    assert np.linalg.norm(big.wrenches.mean(axis=0)) < 0.03


def test_cylinder_of_revolution_is_exceptional_with_the_axial_twist():
    cyl = examples.primitive("cylinder")
    e = synthesis.is_exceptional(cyl)
    assert e.exceptional and bool(e) and e.radius == 0.0
    # a faceted cylinder is not exceptional, only nearly so
    faceted = synthesis.is_exceptional(examples.object("cylinder"))
    box = synthesis.is_exceptional(examples.object("box"))
    assert not faceted and 0 < faceted.radius < box.radius / 5
    t = e.escape_twist
    np.testing.assert_allclose(np.abs(t), [0, 0, 1, 0, 0, 0], atol=1e-9)
    g = synthesis.closure_grasp(cyl)
    assert not g.closed and g.fingers == 0
    np.testing.assert_allclose(np.abs(g.escape_twist), [0, 0, 1, 0, 0, 0], atol=1e-9)
    # the twist is resisted by no sampled wrench: virtual coefficient >= 0 for all
    wm = synthesis.wrench_map(cyl, 500, seed=4)
    vc = gc.screw.wrench_on_twist(wm.wrenches, t)
    assert np.all(vc >= -1e-12)


@pytest.mark.parametrize("name", ["box", "l_block", "torus", "cylinder"])
def test_exact_wrench_map_of_a_mesh_holds_every_sample(name):
    """conv Γ(∂B) of one closed mesh is the hull of Γ at the face corners: every sample's
    support value is at most the corners' (Γ is affine on a face), and the decision is exact."""
    obj = examples.object(name)
    e = synthesis.is_exceptional(obj)
    assert e.exact and not e.exceptional
    corners = obj._native.face_corner_wrenches()
    assert corners.shape == (e.samples, 6) and len(np.unique(corners, axis=0)) == e.samples
    wm = synthesis.wrench_map(obj, 3000, seed=1)
    u = np.random.default_rng(0).normal(size=(200, 6))
    assert np.all((wm.wrenches @ u.T).max(axis=0) <= (corners @ u.T).max(axis=0) + 1e-12)
    sampled = gc.residual_radius(wm.wrenches)
    assert sampled <= e.radius + 1e-12 and sampled > 0.5 * e.radius
    union = gc.Object.from_obj(DATA / "duck_vhacd.obj", pieces="union")
    assert not synthesis.is_exceptional(union).exact


@pytest.mark.parametrize("name", ["box", "skinny_box", "l_block", "tetrahedron", "torus"])
def test_examples_are_not_exceptional_and_have_closure_grasps(name):
    obj = examples.object(name)
    assert not synthesis.is_exceptional(obj)
    g = synthesis.closure_grasp(obj, seed=3)
    assert g.closed and 7 <= g.fingers <= 12
    ws = g.wrench_system
    assert lp_closure(ws.unisense, ws.bisense)
    gf = synthesis.closure_grasp(obj, model="friction", seed=3)
    assert gf.closed and gf.fingers <= 4
    assert lp_closure(gf.wrench_system.unisense, gf.wrench_system.bisense)


@pytest.mark.parametrize("name", MESHES + ["cube.obj"])
def test_closure_grasp_on_real_meshes(name):
    pieces = "single" if name == "cube.obj" else "union"
    obj = gc.Object.from_obj(DATA / name, pieces=pieces)
    g = synthesis.closure_grasp(obj, seed=0)
    assert g.closed and g.fingers <= 12
    assert _on_surface(obj, g.contacts)
    ws = gc.contact_wrenches(
        g.contacts,
        g.normals,
        center=obj.center_of_mass,
        torque_scale=obj.characteristic_length,
    )
    np.testing.assert_allclose(ws.unisense, g.wrench_system.unisense)
    assert lp_closure(ws.unisense, ws.bisense)  # independent LP (scipy highs)
    # closure does not depend on the torque origin or scale (paper 2.6)
    raw = gc.contact_wrenches(g.contacts, g.normals)
    assert lp_closure(raw.unisense, raw.bisense)
    gf = synthesis.closure_grasp(obj, model="friction", mu=0.5, seed=0, candidates=500)
    assert gf.closed and gf.fingers < g.fingers
    assert lp_closure(gf.wrench_system.unisense, gf.wrench_system.bisense)


def test_closure_grasp_pruning_and_arguments():
    obj = examples.object("box")
    g = synthesis.closure_grasp(obj, prune=True)
    assert g.closed and g.fingers == 7  # Reuleaux/Somoff: seven frictionless fingers in 3-D
    small = synthesis.closure_grasp(obj, max_fingers=5)
    assert small.fingers <= 5 and not small.closed
    for bad in (
        {"model": "sticky"},
        {"max_fingers": 0},
        {"candidates": -1},
        {"mu": -0.1},
        {"prune": "yes"},
    ):
        with pytest.raises(ValueError, match=next(iter(bad))):
            synthesis.closure_grasp(obj, **bad)
    with pytest.raises(ValueError, match="obj"):
        synthesis.closure_grasp(np.zeros(3))
    assert "ClosureGrasp(" in repr(g)


@pytest.mark.parametrize("d", [3, 6])
def test_steinitz_on_random_sets(d):
    rng = np.random.default_rng(d)
    done = 0
    for trial in range(25):
        n = int(rng.integers(2 * d + 1, 400))
        x = rng.normal(size=(n, d)) + rng.uniform(-0.4, 0.4, size=d)
        if not lp_closure(x, np.zeros((0, d))):
            with pytest.raises(ValueError, match="points"):
                qst.steinitz(x)
            continue
        idx = qst.steinitz(x, seed=trial)
        assert len(idx) <= 2 * d and len(set(idx.tolist())) == len(idx)
        assert lp_closure(x[idx], np.zeros((0, d)))
        done += 1
    assert done >= 10


def test_steinitz_on_the_cross_polytope_needs_all_2d():
    for d in (2, 3, 6):
        x = np.vstack([np.eye(d), -np.eye(d), 0.1 * np.ones((1, d))])
        idx = qst.steinitz(x)
        assert lp_closure(x[idx], np.zeros((0, d)))
        assert len(idx) <= 2 * d
    with pytest.raises(ValueError, match="points"):
        qst.steinitz(np.array([[1.0, 0.0], [2.0, 1.0], [1.0, 2.0]]))
    with pytest.raises(ValueError, match="points"):
        qst.steinitz(np.array([[np.nan, 0.0]]))


def test_bounds_at_any_dimension():
    """The lemmas' ranges are decided exactly at their edges and without huge powers far from
    them: from d = 300 a float power overflowed (OverflowError from bounds, lemma_3_4,
    guaranteed_ratio and kmy_threshold), and at d = 10^8, 3^d alone took minutes. Beyond the
    floats (d = 10^400) d itself overflowed them."""
    for d in range(2, 30):
        edge = math.isqrt(13 ** (2 * d) * d ** (d + 3) - 1) + 1  # ceil(13^d d^((d+3)/2))
        assert qst.lemma_3_4(d, edge) is not None and qst.lemma_3_4(d, edge - 1) is None
        edge = 3**d * d * d
        assert qst.lemma_3_5(d, edge) is not None and qst.lemma_3_5(d, edge - 1) is None
        edge = qst.kmy_minimum(d)
        assert edge == 2 * d * d * 2 ** (d - 1)
        assert qst.guaranteed_ratio("kmy", d, edge) > 0 == qst.guaranteed_ratio("kmy", d, edge - 1)
    for d in (300, 10**8, 10**400):
        for m in (2 * d, 10**6, 10**400, 10**401):
            lo, hi = qst.bounds(d, m)
            assert 0 <= lo <= hi <= 1
            assert qst.lemma_3_4(d, m) is None
            assert qst.lemma_3_5(d, m) is None or 0 < qst.lemma_3_5(d, m) <= 1
            assert 0 <= qst.guaranteed_ratio("exhaustive", d, m) <= 1
            assert 0 < qst.lemma_3_5_all_m(d, m) < 1
        assert qst.kmy_threshold(d) == math.inf
        assert qst.bkp_bound(d) == 0.0 and 0 < qst.axis_bound(d) < 1e-1
    assert qst.kmy_threshold(139) < math.inf
    # A ratio 2d²/m below the floats has a power that is not: 1.0 came back before.
    power = math.exp(2 / 299 * (math.log(2 * 300**2) - math.log(10**400)))
    assert qst.lemma_3_5(300, 10**400) == pytest.approx(1 - power / 17, rel=1e-12)
    assert qst.lemma_3_5(300, 10**400) < 1 - 1e-4


def test_bounds_match_the_paper():
    # Lemma 3.4, Lemma 3.5 and the Θ = π/5 variant, as written
    for d in (2, 3, 6):
        m_low = math.ceil(13**d * d ** ((d + 3) / 2))
        for m in (m_low, 10 * m_low):
            e = (2 * d * d / m) ** (2 / (d - 1))
            assert qst.lemma_3_4(d, m) == pytest.approx(1 - 3 * d * e)
            assert qst.lemma_3_5(d, m) == pytest.approx(1 - e / 17)
            lo, hi = qst.bounds(d, m)
            assert lo == pytest.approx(1 - 3 * d * e) and lo < hi
            assert hi == pytest.approx(min(1 - e / 17, 1 - 15 / 512 * (d / m) ** (2 / (d - 1))))
            # Theorem 3.6: 1/17 e <= 1 - r_d(m) <= 3 d e
            assert e / 17 <= 1 - hi + 1e-15 and 1 - lo <= 3 * d * e + 1e-15
        assert qst.lemma_3_4(d, m_low - 1) is None
        assert qst.lemma_3_5(d, 3**d * d * d - 1) is None
        assert qst.bounds(d, 2 * d - 1) == (0.0, 0.0)
        lo, hi = qst.bounds(d, 2 * d)
        assert lo == pytest.approx(d ** (-2 * d)) and hi < 1
    assert qst.bounds(1, 2) == (1.0, 1.0)
    # the paper's numeric claims in the proof of Lemma 3.5
    assert math.cos(2 * math.pi / 53) < 1 - 1 / (17 * 9)
    assert 1 - math.tan(4 * math.pi / 53) ** 2 > 16 / 17
    assert math.cos(math.pi / 10) < 1 - 15 / 512 and 1 - math.tan(math.pi / 5) ** 2 > 15 / 32
    # Lemma 3.4's proof: 1 - 97d/(48(k-1)^2) > 1 - 3d/(k+1)^2 once k > 11 sqrt(d)
    for d in (2, 3, 6):
        k = math.ceil(11 * math.sqrt(d)) + 1
        assert 97 / (48 * (k - 1) ** 2) < 3 / (k + 1) ** 2
    with pytest.raises(ValueError, match="d"):
        qst.bounds(0, 5)
    with pytest.raises(ValueError, match="m"):
        qst.bounds(3, 0)


def test_select_radii_equal_an_independent_hull():
    from itertools import combinations

    from oracles import hull_radius

    rng = np.random.default_rng(3)
    x = rng.normal(size=(11, 3))
    x /= np.linalg.norm(x, axis=1, keepdims=True)
    r_x = hull_radius(x)
    assert r_x > 0
    brute = max(hull_radius(x[list(c)]) for c in combinations(range(11), 6))
    ex = qst.select(x, 6, method="exhaustive")
    assert len(ex.indices) == 6
    assert ex.radius == pytest.approx(brute, rel=1e-9)
    assert ex.radius == pytest.approx(hull_radius(x[ex.indices]), rel=1e-9)
    assert ex.ratio == pytest.approx(ex.radius / r_x, rel=1e-9)
    gr = qst.select(x, 6, method="greedy")
    assert len(gr.indices) <= 6 and gr.radius <= ex.radius + 1e-12
    assert gr.radius == pytest.approx(hull_radius(x[gr.indices]), abs=1e-12)
    big = rng.normal(size=(400, 3))
    big /= np.linalg.norm(big, axis=1, keepdims=True)
    for method, m in (("greedy", 40), ("kmy", 72), ("kmy", 500), ("bkp", 6), ("bkp", 40)):
        s = qst.select(big, m, method=method)
        assert len(s.indices) <= (6 if method == "bkp" else m) and 0 < s.ratio <= 1 + 1e-12
        assert s.radius == pytest.approx(hull_radius(big[s.indices]), rel=1e-9)
        assert s.bound == qst.guaranteed_ratio(method, 3, m)
        assert s.ratio >= s.bound * (1 - 1e-9)
    assert qst.select(big, 72).method == "kmy"
    assert qst.guaranteed_ratio("kmy", 3, 72) == pytest.approx(3**-0.5)
    assert qst.guaranteed_ratio("greedy", 3, 72) == 0.0
    with pytest.raises(ValueError, match="m"):
        qst.select(big, 5, method="bkp")
    with pytest.raises(ValueError, match="m"):
        qst.select(big, 20, method="kmy")
    with pytest.raises(ValueError, match="m"):
        qst.select(big, 10**12, method="kmy")
    with pytest.raises(ValueError, match="m"):
        qst.select(big, 7, method="exhaustive")
    with pytest.raises(ValueError, match="points"):
        qst.select(np.abs(big), 7)
    with pytest.raises(ValueError, match="method"):
        qst.select(big, 7, method="magic")


def test_nasty_finger_equals_linprog():
    from scipy.optimize import linprog

    obj = examples.object("box")
    g = synthesis.closure_grasp(obj, seed=1)
    wm = synthesis.wrench_map(obj, 15, seed=9)
    lam = gc.nasty(g.wrench_system, wm.wrenches)
    w = g.wrench_system.unisense
    want = np.inf
    for b in wm.wrenches:
        # max λ : Σ α_i w_i = λ b, α >= 0, Σ α = 1
        n = w.shape[0]
        c = np.zeros(n + 1)
        c[-1] = -1.0
        a_eq = np.vstack([np.hstack([w.T, -b[:, None]]), np.append(np.ones(n), 0.0)])
        b_eq = np.append(np.zeros(6), 1.0)
        res = linprog(c, A_eq=a_eq, b_eq=b_eq, bounds=[(0, None)] * n + [(None, None)])
        assert res.status == 0
        want = min(want, -res.fun)
    assert lam == pytest.approx(want, rel=1e-7)
    assert 0 < lam < 1
    open_ws = gc.WrenchSystem(np.eye(6))
    assert gc.nasty(open_ws, wm.wrenches) == 0.0
    with pytest.raises(ValueError, match="boundary_wrenches"):
        gc.nasty(g.wrench_system, np.zeros((3, 5)))
    # a zero row pushes nothing; only zero rows: every λ fits (it scored 0.0)
    with_zero = np.vstack([wm.wrenches, np.zeros((1, 6))])
    assert gc.nasty(g.wrench_system, with_zero) == lam
    with pytest.raises(ValueError, match="boundary_wrenches: every row is zero"):
        gc.nasty(g.wrench_system, np.zeros((2, 6)))
    with pytest.raises(ValueError, match="ws"):
        gc.nasty(np.eye(6), wm.wrenches)


def test_optimal_grasp_exhaustive_is_the_optimum():
    from itertools import combinations

    from oracles import hull_radius

    obj = examples.object("box")
    ex = synthesis.optimal_grasp(obj, 7, method="exhaustive", candidates=18, seed=5)
    wm = synthesis.wrench_map(obj, 18, seed=5)  # the same seeded candidates
    np.testing.assert_allclose(ex.contacts, wm.points[ex.indices])
    assert ex.value == pytest.approx(hull_radius(wm.wrenches[ex.indices]), rel=1e-9)
    rng = np.random.default_rng(0)
    sample = [sorted(rng.choice(18, 7, replace=False)) for _ in range(300)]
    assert all(hull_radius(wm.wrenches[s]) <= ex.value + 1e-12 for s in sample)
    small = synthesis.optimal_grasp(obj, 7, method="exhaustive", candidates=11, seed=5)
    wm11 = synthesis.wrench_map(obj, 11, seed=5)
    brute = max(hull_radius(wm11.wrenches[list(c)]) for c in combinations(range(11), 7))
    assert small.value == pytest.approx(brute, rel=1e-9, abs=1e-12)
    gr = synthesis.optimal_grasp(obj, 7, method="greedy", candidates=18, seed=5)
    assert gr.fingers == 7 and gr.value <= ex.value + 1e-12
    assert gr.value == pytest.approx(gc.quality(gr.wrench_system).value, rel=1e-9)
    fr = synthesis.optimal_grasp(obj, 2, model="friction", metric="linf", candidates=12)
    assert fr.value == pytest.approx(gc.quality(fr.wrench_system, "linf").value, rel=1e-9)
    with pytest.raises(ValueError, match="fingers"):
        synthesis.optimal_grasp(obj, 7, candidates=200)
    with pytest.raises(ValueError, match="method"):
        synthesis.optimal_grasp(obj, 7, method="kmy", metric="linf")
    assert "OptimalGrasp(" in repr(ex)


def test_synth_command(capsys):
    from graspcore.cli import main

    assert main(["synth", "--example", "box"]) == 0
    assert "closure grasp: 12 frictionless contacts" in capsys.readouterr().out
    duck = str(DATA / "duck_vhacd.obj")
    assert main(["synth", duck, "--pieces", "union", "--model", "friction"]) == 0
    assert "friction contacts" in capsys.readouterr().out
    assert main(["synth", "--example", "l_block", "--fingers", "7", "--candidates", "60"]) == 0
    assert "best 7-finger grasp" in capsys.readouterr().out
    assert main(["synth", duck]) == 2
    assert "pieces" in capsys.readouterr().err
    assert main(["synth"]) == 2
    assert "mesh" in capsys.readouterr().err
