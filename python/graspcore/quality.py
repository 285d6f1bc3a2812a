"""Grasp quality: the residual radius of the feasible wrench set (paper, sections 2.3–2.5).

| metric        | paper    | feasible wrench set                                       |
|---------------|----------|-----------------------------------------------------------|
| ``"l1"``      | chi_con  | conv(±bisense ∪ unisense): sum of finger forces <= 1       |
| ``"linf"``    | chi_max  | the zonotope: every wrench magnitude <= 1                  |
| ``"sigma_min"`` | chi~_2 | the grip matrix's image of the unit ball: sigma_min(W)     |

The virtual-coefficient metrics mu_con and mu_max of section 2.5 equal the ``"l1"`` and
``"linf"`` radii: the virtual coefficient is the dot product after swapping force and torque
coordinates, an orthogonal map.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _native
from ._validate import GraspError, as_choice, as_matrix, as_vector
from .closure import _require_system
from .wrench import WrenchSystem

__all__ = ["Quality", "quality", "quality_batch", "residual_radius", "METRICS", "METHODS"]

METRICS = ("l1", "linf", "sigma_min")
METHODS = ("auto", "brute")


@dataclass(frozen=True, eq=False)
class Quality:
    """The quality of a grasp under one metric.

    ``value``: the residual radius, 0.0 when the grasp is not force closure. ``signed``: the
    radius when closed, otherwise minus the distance from the origin to the feasible wrench set
    (for ``"l1"`` the hull of the wrench points; the ``"linf"`` zonotope always holds the origin,
    so there it is 0.0). ``direction``: unit wrench direction in which the grasp is weakest (the
    limiting facet's outer normal). ``support``: indices (bisense first) of the wrenches on that
    facet. ``bounds``: ``(lower, upper)`` of ``value``, equal for exact results.
    """

    value: float
    signed: float
    closed: bool
    metric: str
    direction: np.ndarray
    support: np.ndarray
    bounds: tuple[float, float]

    def __float__(self) -> float:
        return self.value

    def __repr__(self) -> str:
        return f"Quality({self.metric}={self.value:.6g}, closed={self.closed})"


def _frozen(a: np.ndarray) -> np.ndarray:
    a.setflags(write=False)
    return a


def quality(
    ws: WrenchSystem,
    metric: str = "l1",
    *,
    method: str = "auto",
    groups: Any = None,
    offset: Any = None,
    task: Any = None,
) -> Quality:
    """The quality of the grasp ``ws`` under ``metric`` (see the module table).

    ``method``: ``"auto"`` (the fastest exact engine) or ``"brute"`` (the paper's enumeration,
    the reference; small inputs only). ``offset``: a wrench ``w`` the grasp must also hold (for
    example gravity): the radius of the largest ball centred at ``-w`` inside G. ``task``:
    ``(t, d)`` task wrenches: the largest ``r`` with ``task ⊕ r·Ball ⊆ G``. With ``offset`` or
    ``task``, ``signed`` is the smallest facet margin (negative when the task leaves G) and
    ``closed`` still reports force closure.
    """
    ws = _require_system(ws)
    metric = as_choice(metric, "metric", METRICS)
    method = as_choice(method, "method", METHODS)
    if groups is not None:
        raise GraspError(
            "groups: only the 'hybrid' metric takes groups, which is not available yet"
        )
    d = ws.dim
    if offset is not None and task is not None:
        raise GraspError("offset: give either offset or task, not both")
    t = None
    if offset is not None:
        t = -as_vector(offset, "offset", length=d).reshape(1, d)
    elif task is not None:
        t = as_matrix(task, "task", cols=d, allow_empty=False)
    value, signed, closed, direction, support, bounds = _native.quality(
        ws.unisense, ws.bisense, metric, method, t
    )
    return Quality(
        float(value),
        float(signed),
        bool(closed),
        metric,
        _frozen(direction),
        _frozen(support),
        (float(bounds[0]), float(bounds[1])),
    )


def residual_radius(points: Any, *, method: str = "auto") -> float:
    """The radius of the largest origin-centred ball inside conv(points); 0.0 when the origin is
    not interior (flat, repeated or one-sided points included)."""
    pts = as_matrix(points, "points", allow_empty=False)
    method = as_choice(method, "method", METHODS)
    empty = np.zeros((0, pts.shape[1]))
    return float(_native.quality(pts, empty, "l1", method, None)[0])


def _workers(workers: Any) -> int | None:
    if workers is None:
        return None
    if isinstance(workers, bool) or not isinstance(workers, (int, np.integer)) or workers < 1:
        raise GraspError(f"workers: must be None or an integer >= 1, got {workers!r}")
    return int(workers)


def quality_batch(
    wrenches: Any,
    metric: str = "l1",
    *,
    bisense: Any = None,
    groups: Any = None,
    workers: Any = None,
    progress: bool = False,
) -> np.ndarray:
    """Quality values of many grasps, in parallel with the GIL released.

    ``wrenches``: a ``(B, n, d)`` array of unisense wrench sets (with optional ``bisense``
    ``(B, k, d)``), or a sequence of :class:`WrenchSystem` (ragged sizes allowed). Returns
    ``(B,)`` float64 values, 0.0 for non-closure. ``workers=None`` uses all cores; results do
    not depend on it. ``progress=True`` shows a tqdm bar (scored in chunks).
    """
    metric = as_choice(metric, "metric", METRICS)
    if groups is not None:
        raise GraspError(
            "groups: only the 'hybrid' metric takes groups, which is not available yet"
        )
    w = _workers(workers)
    if isinstance(wrenches, WrenchSystem):
        raise GraspError("wrenches: pass a (B, n, d) array or a sequence of WrenchSystem")
    if isinstance(wrenches, Sequence) and all(isinstance(x, WrenchSystem) for x in wrenches):
        if bisense is not None:
            raise GraspError("bisense: not used with a sequence of WrenchSystem")
        systems = [(x.unisense, x.bisense) for x in wrenches]
        return _chunked(
            len(systems),
            lambda a, b: _native.quality_batch_ragged(systems[a:b], metric, "auto", w),
            progress,
        )
    arr = np.asarray(wrenches, dtype=np.float64)
    if arr.ndim != 3:
        raise GraspError(f"wrenches: must be a (B, n, d) array, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise GraspError("wrenches: contains NaN or inf")
    arr = np.ascontiguousarray(arr)
    if bisense is None:
        bi = np.zeros((arr.shape[0], 0, arr.shape[2]))
    else:
        bi = np.ascontiguousarray(np.asarray(bisense, dtype=np.float64))
        if bi.ndim != 3 or bi.shape[0] != arr.shape[0] or bi.shape[2] != arr.shape[2]:
            raise GraspError(
                f"bisense: must be a (B, k, d) array matching wrenches {arr.shape}, got {bi.shape}"
            )
        if not np.all(np.isfinite(bi)):
            raise GraspError("bisense: contains NaN or inf")
    return _chunked(
        arr.shape[0],
        lambda a, b: _native.quality_batch_dense(arr[a:b], bi[a:b], metric, "auto", w),
        progress,
    )


def _chunked(count: int, score: Any, progress: bool) -> np.ndarray:
    if not progress or count == 0:
        return score(0, count)
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - depends on the environment
        raise GraspError("progress: needs tqdm (pip install 'graspcore[progress]')") from None
    chunk = max(1, min(10_000, count // 100 or 1))
    out = np.empty(count)
    with tqdm(total=count, unit="grasp") as bar:
        for a in range(0, count, chunk):
            b = min(count, a + chunk)
            out[a:b] = score(a, b)
            bar.update(b - a)
    return out
