"""Steinitz selection and the quantitative Steinitz bounds (paper, sections 2.7 and 3).

* :func:`steinitz` (Theorem 2.2): from X ⊆ R^d with 0 ∈ int conv X, at most 2d points of X that
  keep 0 interior. Two ray shootings from the origin along ±u for a random unit u (the Rust
  core's ``qst`` module documents the proof): the far ends lie in the relative interiors of two
  boundary facets, and the two sets of at most d points holding them contain 0 in the interior
  of their joint hull. Expected linear time in |X| for fixed d (two fixed-dimension LPs and one
  closure LP), verified by the exact closure LP before it is returned.
* :func:`bounds` (section 3): the paper's bounds on r_d(m), the worst case over X with
  r(X) >= 1 of the best residual radius of m points of X.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from . import _native
from ._validate import as_matrix, as_positive_int

__all__ = [
    "steinitz",
    "bounds",
    "lemma_3_4",
    "lemma_3_5",
    "lemma_3_5_all_m",
    "bkp_bound",
    "kmy_threshold",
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
