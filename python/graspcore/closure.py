"""Force/torque closure with a certificate either way (paper, sections 2.1 and 2.5)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _native
from ._batch import chunked, dense_arrays, ragged_systems, system_sequence, workers_argument
from ._results import ValueEquality, frozen
from ._validate import GraspError
from .wrench import WrenchSystem

__all__ = ["Closure", "closure"]


@dataclass(frozen=True, eq=False)
class Closure(ValueEquality):
    """Result of :func:`closure`.

    ``internal_force``: when closed, ``f`` with ``ws.grip_matrix() @ f == 0`` and every unisense
    entry ``> 0`` (normalised to ``sum(|f|) == 1``). ``escape_twist``: when not closed, a unit
    twist ``t = (omega, v)`` (planar: ``(omega_z, v_x, v_y)``) with virtual coefficient
    ``w ⊙ t >= 0`` for every unisense and ``== 0`` for every bisense wrench: a motion that no
    wrench of the grasp can resist.
    """

    closed: bool
    internal_force: np.ndarray | None
    escape_twist: np.ndarray | None

    def __bool__(self) -> bool:
        return self.closed

    def __repr__(self) -> str:
        return f"Closure(closed={self.closed})"


def _require_system(ws: object) -> WrenchSystem:
    if not isinstance(ws, WrenchSystem):
        raise GraspError(f"ws: must be a WrenchSystem, got {type(ws).__name__}")
    return ws


def closure(ws: WrenchSystem) -> Closure:
    """Decides force/torque closure of ``ws`` exactly. Alternating projections between the
    internal forces and ``{f >= 1}`` certify most clearly closed grasps (when the force they
    find proves the origin at least 1e-6 of the scale inside), and Wolfe's nearest point of the
    (projected) unisense wrenches' hull, when it is clearly away from the origin, most open
    ones; otherwise one fixed-dimension LP decides: ray shooting from the origin along minus
    the sum of the (projected) unisense wrenches.

    An escape twist is accepted when no unisense wrench opposes it by more than 1e-10 of the
    scale, the tolerance below which ``quality`` calls a radius zero. Within about that
    tolerance of the boundary of closure (a few times it on sets thinner than 1e-8 of their
    size) either verdict can come, each with its certificate; ``quality`` takes its ``closed``
    from this test there (within 1e-8 of the scale), so ``quality(ws, m).closed ==
    closure(ws).closed`` for every metric without a task."""
    ws = _require_system(ws)
    closed, force, twist = _native.closure(ws.unisense, ws.bisense)
    force, twist = (None if a is None else frozen(a, copy=False) for a in (force, twist))
    return Closure(bool(closed), force, twist)


def closure_batch(
    wrenches: Any, *, bisense: Any = None, workers: Any = None, progress: bool = False
) -> np.ndarray:
    """Force/torque closure of many grasps, in parallel with the GIL released: a ``(B,)`` bool
    array, entry ``b`` equal to ``closure(WrenchSystem(wrenches[b], bisense[b])).closed``.

    ``wrenches``: ``(B, n, d)`` unisense wrenches (``bisense`` ``(B, k, d)``), or a sequence
    of :class:`~graspcore.WrenchSystem` of any sizes and dimensions (entry ``b`` then
    ``closure(wrenches[b]).closed``), as for :func:`~graspcore.quality_batch`, whose
    ``workers`` and ``progress`` this shares; the certificates are not returned
    (:func:`closure` gives them for one grasp).
    """
    w = workers_argument(workers)
    systems = system_sequence(wrenches, bisense)
    if systems is not None:
        chunk = ragged_systems(systems, groups=False)
        closed, _ = chunked(
            len(systems),
            lambda a, b: (_native.closure_batch_ragged(chunk(a, b), w, first=a), []),
            progress,
            dtype=bool,
        )
        return closed
    arr, bi = dense_arrays(wrenches, bisense)
    closed, _ = chunked(
        arr.shape[0],
        lambda a, b: (_native.closure_batch_dense(arr[a:b], bi[a:b], w, first=a), []),
        progress,
        dtype=bool,
    )
    return closed
