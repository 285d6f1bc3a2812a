"""Steinitz selection and the quantitative Steinitz bounds (paper, sections 2.7 and 3).

* :func:`steinitz` (Theorem 2.2): from X ⊆ R^d with 0 ∈ int conv X, at most 2d points of X that
  keep 0 interior. Two ray shootings from the origin along ±u for a random unit u (the Rust
  core's ``qst`` module documents the proof): the far ends lie in the relative interiors of two
  boundary facets, and the two sets of at most d points holding them contain 0 in the interior
  of their joint hull. Expected linear time in |X| for fixed d (two fixed-dimension LPs and one
  closure LP), verified by the exact closure LP before it is returned.
* :func:`bounds` (section 3): the paper's bounds on r_d(m), the worst case over X with
  r(X) >= 1 of the best residual radius of m points of X.
* :func:`select` (sections 3 and 7.2): m points of X with a large residual radius r(Y):
  ``"greedy"`` (start from the Steinitz set, repeatedly add the point of X farthest along the
  normal of the facet of conv Y nearest the origin), ``"exhaustive"`` (every m-subset, scored
  in a parallel batch: the exact optimum r_d(m, X), small inputs only) and ``"kmy"`` (the
  K.M.Y. construction of Lemma 3.4: one ray-shooting LP through each point of a k^(d-1) grid on
  every face of the cube [-1, 1]^d, keeping the at most d points holding each hit).

The guarantee ``bound`` is the paper's lower bound on r_d(m) from :func:`bounds` (so
``r(Y) >= bound * r(X)`` holds for the *optimal* Y); it is meaningful only where Lemma 3.4
applies (m >= 13^d d^((d+3)/2): about 1.5e10 for d = 6, far beyond any grasp) or for m >= 2d
through Theorem 3.3's d^(-2d) (2e-10 for d = 6). For grasp-sized m the bounds say little, which
is the paper's own conclusion ("highly pessimistic for moderately small number of fingers").
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _native
from ._validate import GraspError, as_choice, as_matrix, as_positive_int

__all__ = [
    "steinitz",
    "bounds",
    "lemma_3_4",
    "lemma_3_5",
    "lemma_3_5_all_m",
    "bkp_bound",
    "kmy_threshold",
    "Selection",
    "select",
]


def steinitz(points: Any, *, seed: int = 0) -> np.ndarray:
    """Sorted indices (at most ``2 d``) of rows of ``points`` ``(n, d)`` whose convex hull has the
    origin in its interior. ``ValueError`` naming ``points`` when conv(points) does not."""
    p = as_matrix(points, "points", allow_empty=False)
    seed = as_positive_int(seed, "seed", minimum=0)
    return _native.qst_steinitz(p, seed % (1 << 64))


def _check(d: Any, m: Any) -> tuple[int, int]:
    return as_positive_int(d, "d"), as_positive_int(m, "m")


def lemma_3_4(d: int, m: int) -> float | None:
    """Lemma 3.4 (K.M.Y. lower bound): r_d(m) >= 1 - 3d (2d²/m)^(2/(d-1)) for
    m >= 13^d d^((d+3)/2); ``None`` outside that range (or for d = 1)."""
    d, m = _check(d, m)
    if d < 2 or m < 13**d * d ** ((d + 3) / 2):
        return None
    return 1.0 - 3 * d * (2 * d * d / m) ** (2 / (d - 1))


def lemma_3_5(d: int, m: int) -> float | None:
    """Lemma 3.5 (K.M.Y. upper bound, Θ = 4π/53): r_d(m) <= 1 - (1/17)(2d²/m)^(2/(d-1)) for
    m >= 3^d d²; ``None`` outside that range (or for d = 1)."""
    d, m = _check(d, m)
    if d < 2 or m < 3**d * d * d:
        return None
    return 1.0 - (2 * d * d / m) ** (2 / (d - 1)) / 17


def lemma_3_5_all_m(d: int, m: int) -> float | None:
    """The variant after Lemma 3.5 (Θ = π/5): r_d(m) <= 1 - (15/512)(d/m)^(2/(d-1)) for all
    m > 0 (for m <= d it holds trivially: r = 0); ``None`` for d = 1."""
    d, m = _check(d, m)
    if d < 2:
        return None
    return 1.0 - 15 / 512 * (d / m) ** (2 / (d - 1))


def bkp_bound(d: int) -> float:
    """Theorem 3.3 (Bárány, Katchalski and Pach): r_d(2d) > d^(-2d)."""
    d = as_positive_int(d, "d")
    return float(d ** (-2.0 * d))


def bounds(d: int, m: int) -> tuple[float, float]:
    """``(lower, upper)`` bounds on r_d(m) from the paper.

    * m < 2d: r_d(m) = 0 (the cross-polytope {±e_i} loses its interior point with any point
      removed, so Steinitz's 2d is tight); d = 1: r_1(m) = 1 for m >= 2 (the two extreme points);
    * lower: Theorem 3.3's d^(-2d) for m >= 2d, Lemma 3.4 where it applies (r_d is monotone in m);
    * upper: 1, Lemma 3.5 where it applies and the all-m variant with Θ = π/5.

    Theorem 3.6 is Lemmas 3.4 and 3.5 together for m > 13^d d^((d+3)/2).
    """
    d, m = _check(d, m)
    if m < 2 * d:
        return 0.0, 0.0
    if d == 1:
        return 1.0, 1.0
    lower = bkp_bound(d)
    upper = 1.0
    for lo in (lemma_3_4(d, m),):
        if lo is not None:
            lower = max(lower, lo)
    for hi in (lemma_3_5(d, m), lemma_3_5_all_m(d, m)):
        if hi is not None:
            upper = min(upper, hi)
    return float(lower), float(upper)


def kmy_threshold(d: int) -> float:
    """13^d d^((d+3)/2), the m above which Lemma 3.4 (and Theorem 3.6) applies."""
    d = as_positive_int(d, "d")
    return float(13**d * math.pow(d, (d + 3) / 2))


@dataclass(frozen=True, eq=False)
class Selection:
    """Result of :func:`select`: sorted ``indices`` of the chosen points, their residual
    ``radius`` r(Y), ``ratio`` r(Y) / r(X) and the paper's guaranteed ratio ``bound`` (the lower
    bound of :func:`bounds`, ``0.0`` where the paper gives nothing)."""

    indices: np.ndarray
    radius: float
    ratio: float
    bound: float
    method: str

    def __repr__(self) -> str:
        return (
            f"Selection(m={len(self.indices)}, radius={self.radius:.6g}, "
            f"ratio={self.ratio:.4g}, method={self.method!r})"
        )


EXHAUSTIVE_LIMIT = 200_000
KMY_RAY_LIMIT = 200_000


def _radius(points: np.ndarray) -> float:
    from .quality import residual_radius

    return residual_radius(points) if points.shape[0] else 0.0


def _greedy(p: np.ndarray, m: int, seed: int) -> list[int]:
    from .quality import quality
    from .wrench import WrenchSystem

    chosen = steinitz(p, seed=seed).tolist()
    if len(chosen) > m:
        return _best_subset(p, chosen, m)
    while len(chosen) < m:
        q = quality(WrenchSystem(p[chosen]))
        u = np.asarray(q.direction)
        scores = p @ u
        scores[chosen] = -np.inf
        j = int(np.argmax(scores))
        if not np.isfinite(scores[j]) or scores[j] <= q.value * (1 + 1e-12):
            break  # nothing beyond the weakest facet: r(Y) = r(X) already
        chosen.append(j)
    return chosen


def _best_subset(p: np.ndarray, pool: list[int], m: int) -> list[int]:
    from .quality import quality_batch

    count = math.comb(len(pool), m)
    if count > EXHAUSTIVE_LIMIT:
        raise GraspError(
            f"m: {count} subsets of size {m} exceed the exhaustive limit {EXHAUSTIVE_LIMIT}"
        )
    best, best_r = list(pool[:m]), -1.0
    combos = itertools.combinations(pool, m)
    while True:
        chunk = list(itertools.islice(combos, 4096))
        if not chunk:
            break
        idx = np.asarray(chunk)
        vals = quality_batch(p[idx])
        j = int(np.argmax(vals))
        if vals[j] > best_r:
            best, best_r = chunk[j], float(vals[j])
    return list(best)


def _kmy(p: np.ndarray, m: int) -> list[int]:
    from .quality import ray_shoot

    d = p.shape[1]
    k = int(math.floor((m / (2 * d * d)) ** (1 / (d - 1)))) if d > 1 else 1
    if d > 1 and k < 2:
        need = 2 * d * d * 2 ** (d - 1)
        raise GraspError(f"m: the K.M.Y. grid needs m >= 2 d^2 2^(d-1) = {need} for d = {d}")
    rays = 2 * d * max(k, 2) ** (d - 1)
    if rays > KMY_RAY_LIMIT:
        raise GraspError(f"m: the K.M.Y. grid would shoot {rays} rays (limit {KMY_RAY_LIMIT})")
    ticks = np.linspace(-1.0, 1.0, max(k, 2))
    chosen: set[int] = set()
    for axis in range(d):
        others = [ticks] * (d - 1)
        for sign in (-1.0, 1.0):
            for coords in itertools.product(*others):
                b = np.insert(np.asarray(coords, dtype=float), axis, sign)
                lam, support = ray_shoot(p, b)
                chosen.update(int(i) for i in support)
    return sorted(chosen)


def select(points: Any, m: int, *, method: str = "greedy", seed: int = 0) -> Selection:
    """At most ``m`` points of ``points`` ``(n, d)`` (0 interior to their hull) with a large
    residual radius; see the module docs for the methods. ``"kmy"`` uses the largest grid
    with 2 d² k^(d-1) <= m (2d faces, k^(d-1) rays each, at most d points per ray), so it never
    returns more than m points; it needs k >= 2."""
    p = as_matrix(points, "points", allow_empty=False)
    m = as_positive_int(m, "m")
    method = as_choice(method, "method", ("greedy", "exhaustive", "kmy"))
    seed = as_positive_int(seed, "seed", minimum=0)
    n, d = p.shape
    r_x = _radius(p)
    if r_x <= 0.0:
        raise GraspError("points: the origin is not in the interior of their convex hull")
    if method == "exhaustive":
        idx = _best_subset(p, list(range(n)), min(m, n))
    elif method == "kmy":
        idx = _kmy(p, m)
    else:
        idx = _greedy(p, min(m, n), seed)
    idx_arr = np.asarray(sorted(idx), dtype=np.int64)
    r_y = _radius(p[idx_arr])
    return Selection(idx_arr, r_y, r_y / r_x, bounds(d, m)[0], method)
