"""Steinitz selection and the quantitative Steinitz bounds (paper, sections 2.7 and 3).

* :func:`steinitz` (Theorem 2.2): from X ⊆ R^d with 0 ∈ int conv X, at most 2d points of X that
  keep 0 interior. Two ray shootings from the origin along ±u for a random unit u (the Rust
  core's ``qst`` module documents the proof): the far ends lie in the relative interiors of two
  boundary facets, and the two sets of at most d points holding them contain 0 in the interior
  of their joint hull. Expected linear time in |X| for fixed d (two fixed-dimension LPs and one
  closure LP), verified by the exact closure LP before it is returned.
* :func:`bounds` (section 3): the paper's bounds on r_d(m), the worst case over X with
  r(X) >= 1 of the best residual radius of m points of X.
* :func:`select` (sections 3 and 7.2): at most m points of X with a large residual radius
  r(Y), each method in the Rust core's ``selection`` module (which documents the proofs):
  ``"kmy"`` (Lemma 3.4's construction: one ray-shooting LP through each point of a k^(d-1)
  grid on every face of the cube [-1, 1]^d, keeping the at most d points holding each far end;
  needs m >= 2 d² 2^(d-1), 2304 for d = 6), ``"bkp"`` (Theorem 3.3's construction: at most
  2d points from d + 1 simplex rays, the facet of their hull with the largest inscribed cap and
  one more ray), ``"greedy"`` (the Steinitz set, then repeatedly the point of X farthest along
  the normal of the facet of conv Y nearest the origin) and ``"exhaustive"`` (every m-subset,
  scored in parallel: the exact optimum r_d(m, X), small inputs only).

``Selection.bound`` is the ratio r(Y) >= bound · r(X) guaranteed for the returned Y:
``"kmy"`` 1/√d for every admissible m (its grid holds the 2^d cube vertices, whose far ends
span a cube of inradius r(X)/√d; the core's docs prove it) or Lemma 3.4's bound where that is
larger (m >= 13^d d^((d+3)/2), about 1.5e10 for d = 6, far beyond any grasp); ``"bkp"``
Theorem 3.3's d^(-2d) (4.6e-10 for d = 6); ``"exhaustive"`` the largest of these that applies to
m, as the optimum beats every construction (with :func:`bounds`' lower bound on r_d(m));
``"greedy"`` 0.0 (no guarantee beyond keeping 0 interior). For grasp-sized m the paper's
bounds say little, which is its own conclusion ("highly pessimistic for moderately small
number of fingers"); the measured ratios are in BENCHMARKS.md.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _native
from ._results import ValueEquality
from ._validate import GraspError, as_choice, as_matrix, as_positive_int, as_seed

__all__ = [
    "steinitz",
    "bounds",
    "lemma_3_4",
    "lemma_3_5",
    "lemma_3_5_all_m",
    "bkp_bound",
    "axis_bound",
    "kmy_threshold",
    "kmy_minimum",
    "guaranteed_ratio",
    "Selection",
    "select",
]


def steinitz(points: Any, *, seed: int = 0) -> np.ndarray:
    """Sorted indices (at most ``2 d``) of rows of ``points`` ``(n, d)`` whose convex hull has the
    origin in its interior. ``ValueError`` naming ``points`` when conv(points) does not."""
    p = as_matrix(points, "points", allow_empty=False)
    seed = as_seed(seed)
    return _native.qst_steinitz(p, seed)


def _check(d: Any, m: Any) -> tuple[int, int]:
    return as_positive_int(d, "d"), as_positive_int(m, "m")


def lemma_3_4(d: int, m: int) -> float | None:
    """Lemma 3.4 (K.M.Y. lower bound): r_d(m) >= 1 - 3d (2d²/m)^(2/(d-1)) for
    m >= 13^d d^((d+3)/2); ``None`` outside that range (or for d = 1)."""
    d, m = _check(d, m)
    if d < 2 or not _above_kmy_threshold(d, m):
        return None
    return 1.0 - 3 * d * _ratio_power(2 * d * d, m, d)


def _at_least(m: int, log_threshold: float, exactly: Callable[[], bool]) -> bool:
    """m >= a threshold of natural log ``log_threshold``: by the logs, so that a large d costs
    no huge power (3^d alone took minutes at d = 10^8), unless they agree to 1e-9, where
    ``exactly()`` decides in integers (then no larger than m itself)."""
    if log_threshold == math.inf:
        return False  # no int m has a log beyond the floats
    log_m = math.log(m)
    if abs(log_m - log_threshold) > 1e-9 * max(1.0, log_threshold):
        return log_m > log_threshold
    return exactly()


def _real(n: int) -> float:
    """The int n as a float, inf beyond the floats (Python's ints have no bound; the thresholds'
    logs need d in floats)."""
    return float(n) if n <= sys.float_info.max else math.inf


def _ratio_power(num: int, m: int, d: int) -> float:
    """``(num / m)^(2 / (d - 1))``, by the logs where ``num / m`` is beyond the floats (its
    power need not be: at d = 300, m = 10^400, (2d² / m) underflows, its power is 0.002)."""
    try:
        base = num / m
    except OverflowError:
        base = math.inf
    if 0.0 < base < math.inf:
        return base ** (2 / (d - 1))
    return math.exp(2 * (math.log(num) - math.log(m)) / _real(d - 1))


def _above_kmy_threshold(d: int, m: int) -> bool:
    """m >= 13^d d^((d+3)/2) (squared in the exact test: the exponent is a half integer for
    even d)."""
    log_threshold = _real(d) * math.log(13) + (_real(d) + 3) / 2 * math.log(d)
    return _at_least(m, log_threshold, lambda: m * m >= 13 ** (2 * d) * d ** (d + 3))


def lemma_3_5(d: int, m: int) -> float | None:
    """Lemma 3.5 (K.M.Y. upper bound, Θ = 4π/53): r_d(m) <= 1 - (1/17)(2d²/m)^(2/(d-1)) for
    m >= 3^d d²; ``None`` outside that range (or for d = 1)."""
    d, m = _check(d, m)
    log_threshold = _real(d) * math.log(3) + 2 * math.log(d)
    if d < 2 or not _at_least(m, log_threshold, lambda: m >= 3**d * d * d):
        return None
    return 1.0 - _ratio_power(2 * d * d, m, d) / 17


def lemma_3_5_all_m(d: int, m: int) -> float | None:
    """The variant after Lemma 3.5 (Θ = π/5): r_d(m) <= 1 - (15/512)(d/m)^(2/(d-1)) for all
    m > 0 (for m <= d it holds trivially: r = 0); ``None`` for d = 1."""
    d, m = _check(d, m)
    if d < 2:
        return None
    return 1.0 - 15 / 512 * _ratio_power(d, m, d)


def bkp_bound(d: int) -> float:
    """Theorem 3.3 (Bárány, Katchalski and Pach): r_d(2d) > d^(-2d)."""
    d = as_positive_int(d, "d")
    # d^(-2d) is below the smallest float from d = 200 on (and -2d beyond the floats later).
    return 0.0 if d > 1000 else float(d ** (-2.0 * d))


def axis_bound(d: int) -> float:
    """1/√d: r_d(m) >= 1/√d for m >= 2d² (a remark of graspcore, not of the paper). Shoot the
    2d rays ±e_i from 0: each far end ±λ_i e_i (λ_i >= r(X)) is held by at most d points of X,
    so at most 2d² points Y hold all of them; conv Y contains 0 (the midpoints of opposite
    ends' segments) and hence every ±r(X) e_i, i.e. the cross-polytope of circumradius r(X),
    whose inradius is r(X)/√d. The K.M.Y. grid's 2^d cube-vertex rays give the same 1/√d."""
    d = as_positive_int(d, "d")
    return 1.0 / math.sqrt(d) if d <= sys.float_info.max else math.exp(-0.5 * math.log(d))


def bounds(d: int, m: int) -> tuple[float, float]:
    """``(lower, upper)`` bounds on r_d(m) from the paper.

    * m < 2d: r_d(m) = 0 (the cross-polytope {±e_i} loses its interior point with any point
      removed, so Steinitz's 2d is tight); d = 1: r_1(m) = 1 for m >= 2 (the two extreme points);
    * lower: Theorem 3.3's d^(-2d) for m >= 2d, Lemma 3.4 where it applies (r_d is monotone in m),
      and 1/√d for m >= 2d² (not in the paper; :func:`axis_bound` has the construction);
    * upper: 1, Lemma 3.5 where it applies and the all-m variant with Θ = π/5.

    Theorem 3.6 is Lemmas 3.4 and 3.5 together for m > 13^d d^((d+3)/2).
    """
    d, m = _check(d, m)
    if m < 2 * d:
        return 0.0, 0.0
    if d == 1:
        return 1.0, 1.0
    lower = bkp_bound(d)
    if m >= 2 * d * d:
        lower = max(lower, axis_bound(d))
    upper = 1.0
    for lo in (lemma_3_4(d, m),):
        if lo is not None:
            lower = max(lower, lo)
    for hi in (lemma_3_5(d, m), lemma_3_5_all_m(d, m)):
        if hi is not None:
            upper = min(upper, hi)
    return float(lower), float(upper)


def kmy_threshold(d: int) -> float:
    """13^d d^((d+3)/2), the m above which Lemma 3.4 (and Theorem 3.6) applies (``inf`` where
    it exceeds the largest float, from d = 140 on)."""
    d = as_positive_int(d, "d")
    if _real(d) * math.log(13) + (_real(d) + 3) / 2 * math.log(d) > math.log(sys.float_info.max):
        return math.inf
    return float(13**d * math.pow(d, (d + 3) / 2))


@dataclass(frozen=True, eq=False)
class Selection(ValueEquality):
    """Result of :func:`select`: sorted ``indices`` of the chosen points, their residual
    ``radius`` r(Y), ``ratio`` r(Y) / r(X) and the guaranteed ratio ``bound`` of the method
    (:func:`guaranteed_ratio`: r(Y) >= bound · r(X); ``0.0`` where nothing is guaranteed)."""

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

METHODS = ("kmy", "bkp", "greedy", "exhaustive")


def kmy_minimum(d: int) -> int:
    """The smallest m the K.M.Y. grid accepts: 2 d² 2^(d-1) (2 for d = 1)."""
    d = as_positive_int(d, "d")
    return 2 if d == 1 else 2 * d * d << (d - 1)


def guaranteed_ratio(method: str, d: int, m: int) -> float:
    """The ratio r(Y) / r(X) that ``select(points, m, method=method)`` guarantees in d
    dimensions (module docs); 0.0 where nothing is guaranteed."""
    method = as_choice(method, "method", METHODS)
    d, m = _check(d, m)
    fits_the_grid = _at_least(
        m, math.log(2 * d * d) + (_real(d) - 1) * math.log(2), lambda: m >= kmy_minimum(d)
    )
    kmy = max(axis_bound(d), lemma_3_4(d, m) or 0.0) if fits_the_grid else 0.0
    if method == "kmy":
        return kmy
    if method == "bkp":
        return bkp_bound(d)
    if method == "exhaustive":
        return max(kmy, bounds(d, m)[0])
    return 0.0


def select(points: Any, m: int, *, method: str = "kmy", seed: int = 0) -> Selection:
    """At most ``m`` points of ``points`` ``(n, d)`` (0 interior to their hull) with a large
    residual radius; see the module docs for the methods. ``"kmy"`` (the default, as in the
    paper's section 7.2) uses the largest grid with 2 d² k^(d-1) <= m, so it never returns more
    than m points; it needs k >= 2, i.e. m >= :func:`kmy_minimum` (``ValueError`` naming ``m``
    below it: use ``"greedy"`` or ``"bkp"`` for fewer points). ``"bkp"`` returns at most 2d
    points whatever ``m`` is and needs m >= 2d. ``seed`` drives the Steinitz start of
    ``"greedy"``."""
    p = as_matrix(points, "points", allow_empty=False)
    m = as_positive_int(m, "m")
    method = as_choice(method, "method", METHODS)
    seed = as_seed(seed)
    d = p.shape[1]
    if method == "bkp" and m < 2 * d:
        raise GraspError(f"m: the B.K.P. construction chooses up to 2d = {2 * d} points")
    r_x = _radius(p)
    if r_x <= 0.0:
        raise GraspError("points: the origin is not in the interior of their convex hull")
    # Every method treats an m beyond 2^63 as the largest native count (the K.M.Y. grid is
    # then too large, the others choose among all n points).
    idx, _alpha = _native.qst_select(p, min(m, sys.maxsize), method, seed)
    idx_arr = np.asarray(idx, dtype=np.int64)
    r_y = _radius(p[idx_arr])
    return Selection(idx_arr, r_y, r_y / r_x, guaranteed_ratio(method, d, m), method)


def _radius(points: np.ndarray) -> float:
    from .quality import residual_radius

    return residual_radius(points) if points.shape[0] else 0.0
