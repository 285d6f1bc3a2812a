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

from . import _native
from ._validate import GraspError, as_choice, as_vector
from .wrench import WrenchSystem

__all__ = ["ForceTargets"]


class ForceTargets:
    """Force targets of a force-closure wrench system ``ws`` (paper 2.1)."""

    __slots__ = ("_ws", "_native", "_basis", "_fh")

    def __init__(self, ws: WrenchSystem) -> None:
        if not isinstance(ws, WrenchSystem):
            raise GraspError(f"ws: must be a WrenchSystem, got {type(ws).__name__}")
        try:
            native = _native.NativeForceTargets(ws.unisense, ws.bisense)
        except ValueError as exc:
            raise GraspError(str(exc)) from None
        self._ws = ws
        self._native = native
        self._basis = native.basis()
        self._fh = native.internal_force()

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
        """``(basis, f_p at the basis, λ)`` with ``f = f_p + λ f_h``; O(d²), independent of n;
        a ``ValueError`` naming ``w`` when they would overflow."""
        cp, lam = self._native.coefficients(as_vector(w, "w", length=self._ws.dim))
        return self.basis, cp, lam

    def solve(self, w: Any) -> np.ndarray:
        """Forces ``f`` (grip-matrix order, bisense first) with ``grip · f = w`` and every
        unisense entry ``>= 0``; a ``ValueError`` naming ``w`` when they would overflow."""
        return self._native.solve(as_vector(w, "w", length=self._ws.dim))

    def update(self, w: Any) -> np.ndarray:
        """:meth:`solve` for a new wrench: the factored basis and f_h are reused, so the cost
        beyond writing f out is a d × d product and a scan of d entries."""
        return self._native.solve(as_vector(w, "w", length=self._ws.dim))

    def minimal(self, w: Any, metric: str = "l1") -> np.ndarray:
        """Forces ``f`` with ``grip · f = w`` and unisense entries ``>= 0`` of least norm:
        ``metric="l1"``, the total magnitude ``Σ|f_i|`` (χ_con; at most d non-zero entries, by
        one ray-shooting LP); ``metric="linf"``, the largest finger force ``max |f_i|``
        (χ_max; an LP over the grip matrix's null space, n + k - d + 1 variables, by the
        core's simplex, its objective tilted by 1e-10 so that the optimum is one vertex: the
        largest force is within 1e-10 of the least, relative to the wrenches' scale). Should
        that simplex not finish on a degenerate program, it raises ``RuntimeError``; forces
        that would overflow, a ``ValueError`` naming ``w``."""
        metric = as_choice(metric, "metric", ("l1", "linf"))
        w = as_vector(w, "w", length=self._ws.dim)
        ws = self._ws
        if metric == "linf":
            f, _ = _native.min_max_forces(ws.unisense, ws.bisense, w.tolist())
            return f
        return _native.min_sum_forces(ws.unisense, ws.bisense, w.tolist())
