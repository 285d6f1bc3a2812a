"""Meyer's theorem (paper, Theorem 5.7): every seven-finger positive grip of the skinny box
1 × ε × ε has r_nasty <= 5√2 ε; and a nine-finger grip escapes the bound."""

from __future__ import annotations

import numpy as np
import pytest

import graspcore as gc
from oracles import lp_closure


def _face_corners(h):
    """Γ at the 4 corners of each face: Γ is affine on a face, so these 24 wrenches span
    conv Γ(∂B) exactly (torques about the centre, unscaled as in the paper)."""
    pts, nrm = [], []
    for axis in range(3):
        i, j = (axis + 1) % 3, (axis + 2) % 3
        for side in (-1.0, 1.0):
            for si in (-1.0, 1.0):
                for sj in (-1.0, 1.0):
                    p = np.zeros(3)
                    p[axis], p[i], p[j] = side * h[axis], si * h[i], sj * h[j]
                    n = np.zeros(3)
                    n[axis] = -side
                    pts.append(p)
                    nrm.append(n)
    return gc.contact_wrenches(np.array(pts), np.array(nrm)).unisense


def _on_face(rng, h, axis, side):
    p = rng.uniform(-1, 1, size=3) * h
    p[axis] = side * h[axis]
    n = np.zeros(3)
    n[axis] = -side
    return p, n


@pytest.mark.parametrize("eps", [0.05, 0.1, 0.3])
def test_seven_finger_grips_of_skinny_boxes_are_weak(eps):
    rng = np.random.default_rng(int(100 * eps))
    h = np.array([0.5, eps / 2, eps / 2])
    boundary = _face_corners(h)
    faces = [(a, s) for a in range(3) for s in (-1.0, 1.0)]
    tested = 0
    for _ in range(150):
        chosen = faces + [faces[rng.integers(6)]]
        pts, nrm = zip(*(_on_face(rng, h, a, s) for a, s in chosen))
        ws = gc.contact_wrenches(np.array(pts), np.array(nrm))
        if not lp_closure(ws.unisense, ws.bisense):
            continue
        lam = gc.nasty(ws, boundary)
        assert 0 < lam <= 5 * np.sqrt(2) * eps + 1e-12
        tested += 1
    assert tested >= 10


def test_nine_fingers_escape_the_bound():
    # two fingers on one face of each opposing pair, one on the other (paper, after 5.7): the
    # best such grip found by random search does not shrink with ε, so for small ε it beats
    # the seven-finger bound
    rng = np.random.default_rng(0)
    best = {}
    for eps in (0.005, 0.05):
        h = np.array([0.5, eps / 2, eps / 2])
        boundary = _face_corners(h)
        top = 0.0
        for _ in range(400):
            chosen = []
            for axis in range(3):
                s = float(rng.choice([-1.0, 1.0]))
                chosen += [(axis, s), (axis, s), (axis, -s)]
            pts, nrm = zip(*(_on_face(rng, h, a, s) for a, s in chosen))
            ws = gc.contact_wrenches(np.array(pts), np.array(nrm))
            top = max(top, gc.nasty(ws, boundary))
        best[eps] = top
    assert best[0.005] > 5 * np.sqrt(2) * 0.005
    assert best[0.005] == pytest.approx(best[0.05], rel=0.5)
