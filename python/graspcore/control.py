"""Force targets (paper, section 2.1): finger forces ``f`` with ``grip · f = w`` and every
unisense entry ``>= 0``, for a closure grasp, updated in O(1) in the number of wrenches.

Construction, as in 2.1: a linear basis Ŵ = W ∪ W' of R^d made of columns of the grip matrix
(bisense columns W first, then unisense W'; chosen once by pivoted Gram–Schmidt, O(n d²)),
factored once (its d × d inverse), and a strictly positive internal force f_h (grip · f_h = 0,
unisense entries > 0) from the closure LP. For a wrench w, ``f_p`` has the coordinates of w in
Ŵ at the basis positions and zeros elsewhere, and

    f = f_p + λ f_h,   λ = max(0, max_{j ∈ W'} -f_p[j] / f_h[j]),

the smallest λ >= 0 making every unisense entry non-negative (only the d basis entries of
f_p can be negative, so λ costs O(d)). Each :meth:`ForceTargets.update` therefore costs a
fixed d × d product and a scan of the d basis entries (O(1) in n), plus O(n) to write f out;
:meth:`ForceTargets.coefficients` returns the O(1) representation without writing f.

:meth:`ForceTargets.minimal` gives instead the force distribution of least norm: with
``metric="linf"`` the least largest finger force (χ_max, an (n + 1)-variable LP in the core),
and by default the least total magnitude (the χ_con norm Σ|f_i|, paper 2.3) by one
ray-shooting LP (7.2): with G = conv(±bisense ∪
unisense), the largest λ with λ w ∈ G gives min Σ|f| = 1/λ, and the convex weights of the at
most d support points, divided by λ, are the forces.

Sign convention: ``w`` is the wrench the fingers must *apply*; to balance an external wrench
``w_ext`` (gravity, a task load), pass ``w = -w_ext``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ._validate import GraspError, as_vector
from .closure import closure
from .wrench import WrenchSystem

__all__ = ["ForceTargets"]


def _pivoted_basis(grip: np.ndarray, k: int) -> list[int]:
    """``d`` column indices of ``grip`` spanning R^d: bisense columns (the first ``k``) first,
    each step taking the column with the largest residual after projecting out the chosen."""
    d, total = grip.shape
    scale = max(float(np.max(np.linalg.norm(grip, axis=0))), np.finfo(float).tiny)
    res = grip.astype(float).copy()
    chosen: list[int] = []
    groups = [np.arange(0, k), np.arange(k, total)]
    for group in groups:
        while len(chosen) < d and group.size:
            norms = np.linalg.norm(res[:, group], axis=0)
            j = int(np.argmax(norms))
            if norms[j] <= 1e-9 * scale:
                break
            col = int(group[j])
            q = res[:, col] / norms[j]
            res -= np.outer(q, q @ res)
            chosen.append(col)
    return chosen


class ForceTargets:
    """Force targets of a force-closure wrench system ``ws`` (paper 2.1)."""

    __slots__ = ("_ws", "_basis", "_inverse", "_fh", "_uni_basis", "_fh_basis", "_k")

    def __init__(self, ws: WrenchSystem) -> None:
        if not isinstance(ws, WrenchSystem):
            raise GraspError(f"ws: must be a WrenchSystem, got {type(ws).__name__}")
        c = closure(ws)
        if not c.closed:
            raise GraspError(
                "ws: not a force-closure grasp, so no internal force with positive unisense "
                "entries exists and some wrenches cannot be generated"
            )
        grip = ws.grip_matrix()
        k = ws.bisense.shape[0]
        basis = _pivoted_basis(grip, k)
        if len(basis) < ws.dim:  # pragma: no cover - closure implies full rank
            raise GraspError("ws: the wrenches do not span the wrench space")
        fh = np.asarray(c.internal_force, dtype=float)
        fh = fh / np.max(np.abs(fh))
        self._ws = ws
        self._k = k
        self._basis = np.asarray(basis, dtype=np.int64)
        self._inverse = np.linalg.inv(grip[:, basis])
        self._fh = fh
        self._uni_basis = self._basis >= k
        self._fh_basis = fh[self._basis]

    def __reduce__(self):
        return (ForceTargets, (self._ws,))

    def __repr__(self) -> str:
        return f"ForceTargets(n={self._fh.shape[0]}, d={self._ws.dim})"

    @property
    def basis(self) -> np.ndarray:
        """The grip-matrix columns of the basis Ŵ (bisense first)."""
        return self._basis.copy()

    @property
    def internal_force(self) -> np.ndarray:
        """The internal force f_h (grip · f_h = 0, unisense entries > 0, max |entry| = 1)."""
        return self._fh.copy()

    def coefficients(self, w: Any) -> tuple[np.ndarray, np.ndarray, float]:
        """``(basis, f_p at the basis, λ)`` with ``f = f_p + λ f_h``; O(d²), independent of n."""
        w = as_vector(w, "w", length=self._ws.dim)
        return self._coefficients(w)

    def _coefficients(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
        cp = self._inverse @ w
        neg = -cp[self._uni_basis] / self._fh_basis[self._uni_basis]
        lam = float(max(0.0, neg.max())) if neg.size else 0.0
        return self._basis, cp, lam

    def solve(self, w: Any) -> np.ndarray:
        """Forces ``f`` (grip-matrix order, bisense first) with ``grip · f = w`` and every
        unisense entry ``>= 0``."""
        w = as_vector(w, "w", length=self._ws.dim)
        return self._assemble(*self._coefficients(w))

    def update(self, w: Any) -> np.ndarray:
        """:meth:`solve` for a new wrench: the factored basis and f_h are reused, so the cost
        beyond writing f out is a d × d product and a scan of d entries."""
        return self.solve(w)

    def _assemble(self, basis: np.ndarray, cp: np.ndarray, lam: float) -> np.ndarray:
        f = lam * self._fh
        f[basis] += cp
        # entries driven to zero by λ may carry rounding of either sign
        uni = basis[self._uni_basis]
        f[uni] = np.maximum(f[uni], 0.0)
        return f

    def minimal(self, w: Any, metric: str = "l1") -> np.ndarray:
        """Forces ``f`` with ``grip · f = w`` and unisense entries ``>= 0`` of least norm:
        ``metric="l1"``, the total magnitude ``Σ|f_i|`` (χ_con; at most d non-zero entries, by
        one ray-shooting LP); ``metric="linf"``, the largest finger force ``max |f_i|``
        (χ_max; an LP in n + 1 variables in the core)."""
        from . import _native
        from ._validate import as_choice

        metric = as_choice(metric, "metric", ("l1", "linf"))
        w = as_vector(w, "w", length=self._ws.dim)
        if metric == "linf":
            f, _ = _native.min_max_forces(self._ws.unisense, self._ws.bisense, w.tolist())
            return f
        n_total = self._fh.shape[0]
        f = np.zeros(n_total)
        if not np.any(w):
            return f
        ws = self._ws
        k = ws.bisense.shape[0]
        pts = np.vstack([ws.bisense, -ws.bisense, ws.unisense])
        lam, support, weights = _ray_with_weights(pts, w)
        if not np.isfinite(lam) or lam <= 0:  # pragma: no cover - closure makes G a body
            raise GraspError("w: cannot be generated by this grasp")
        for i, a in zip(support, weights):
            if i < k:
                f[i] += a / lam
            elif i < 2 * k:
                f[i - k] -= a / lam
            else:
                f[i - k] += a / lam
        return f


def _ray_with_weights(points: np.ndarray, direction: np.ndarray):
    from . import _native

    lam, support, weights = _native.ray_shoot(points, direction.tolist())
    return float(lam), support, weights
