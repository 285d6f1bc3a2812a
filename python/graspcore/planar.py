"""Optimal three-finger frictionless planar grasps (Mishra, section 6 and 6.1–6.2).

For a simple polygon, choose three contacts on its edges whose inner normals positively span
the plane and whose normal lines meet at one point (torque equilibrium), maximising the residual
radius of the three normals: ``cos(alpha_max / 2)`` under ``metric="l1"`` (chi_con) and
``sin(alpha_max)`` under ``metric="linf"`` (chi_max), where ``alpha_max`` is the largest angular
gap between the normals.

Methods: ``"sweep"`` (the arrangement sweep of Theorem 6.8, O(n² log n)), ``"brute"`` (every
edge triple, O(n³)), ``"circular"`` (circular convex polygons, all slabs sharing a point, O(n)).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _native
from ._results import ValueEquality
from ._validate import GraspError, as_choice, as_flag, as_vector, text_lines

__all__ = ["PlanarGrasp", "optimal_three_finger", "read_polygon"]

_METRICS = ("l1", "linf")
_METHODS = ("sweep", "arrangement", "brute", "circular")


@dataclass(frozen=True, repr=False, eq=False)
class PlanarGrasp(ValueEquality):
    """A three-finger frictionless grasp of a polygon.

    ``rho`` is the residual radius (0.0 when no three-finger closure exists, and then every
    other field but ``metric`` is ``None``); ``edges`` the three edge indices (edge ``i``
    joins vertices ``i`` and ``i + 1``), in counter-clockwise order of their normals;
    ``contacts`` ``(3, 2)``; ``normals`` ``(3, 2)`` inner unit normals; ``center`` ``(2,)``
    the point where the three normal lines meet; ``alpha_max`` the largest angular gap
    between the normals (radians).
    """

    rho: float
    edges: tuple[int, int, int] | None
    contacts: np.ndarray | None
    normals: np.ndarray | None
    center: np.ndarray | None
    alpha_max: float | None = None
    metric: str = "l1"

    @property
    def closed(self) -> bool:
        """Whether this is a force-closure grasp (``rho > 0``)."""
        return self.edges is not None

    def __repr__(self) -> str:
        if self.edges is None:
            return f"PlanarGrasp(rho=0.0, no closure, metric={self.metric!r})"
        c = self.center
        return (
            f"PlanarGrasp(rho={self.rho:.6g}, edges={self.edges}, "
            f"center=({c[0]:.4g}, {c[1]:.4g}), metric={self.metric!r})"
        )


def _none(metric: str) -> PlanarGrasp:
    return PlanarGrasp(0.0, None, None, None, None, None, metric)


def _as_polygon(polygon: Any) -> np.ndarray:
    try:
        p = np.asarray(polygon, dtype=np.float64)
    except (TypeError, ValueError, OverflowError) as exc:
        raise GraspError(f"polygon: cannot be converted to a float array ({exc})") from None
    if p.ndim != 2 or p.shape[1] != 2:
        raise GraspError(f"polygon: must have shape (n, 2), got {p.shape}")
    if p.shape[0] < 3:
        raise GraspError(f"polygon: needs at least 3 vertices, got {p.shape[0]}")
    if not np.all(np.isfinite(p)):
        raise GraspError("polygon: contains NaN or inf")
    if p.shape[0] > 3 and np.array_equal(p[0], p[-1]):
        p = p[:-1]  # a closed ring: the same polygon, and the same edge indices
    return np.ascontiguousarray(p)


def _as_feasible(feasible: Any, n: int) -> list[tuple[int, float, float]] | None:
    if feasible is None:
        return None
    out = []
    try:
        items = list(feasible)
    except TypeError:
        raise GraspError("feasible: must be a list of (edge, t0, t1)") from None
    for k, item in enumerate(items):
        try:
            e, t0, t1 = item
        except (TypeError, ValueError):
            raise GraspError(f"feasible: entry {k} is not an (edge, t0, t1) triple") from None
        if isinstance(e, bool) or not isinstance(e, (int, np.integer)) or not 0 <= e < n:
            raise GraspError(f"feasible: entry {k}: edge must be an integer in 0..{n - 1}")
        try:
            t0, t1 = float(t0), float(t1)
        except (TypeError, ValueError, OverflowError):
            raise GraspError(f"feasible: entry {k}: t0 and t1 must be numbers") from None
        if not (np.isfinite(t0) and np.isfinite(t1) and 0.0 <= t0 <= t1 <= 1.0):
            raise GraspError(f"feasible: entry {k}: need 0 <= t0 <= t1 <= 1, got ({t0}, {t1})")
        if t0 == t1 and t0 in (0.0, 1.0):
            # A sub-segment's ends are open (contacts lie inside edges, section 6); a point
            # contact at one would be a vertex, whose normal is undefined.
            raise GraspError(
                f"feasible: entry {k}: a point contact must lie inside its edge "
                f"(0 < t < 1), got t = {t0}"
            )
        out.append((int(e), t0, t1))
    return out


def _as_center(center: Any) -> tuple[float, float] | None:
    if center is None:
        return None
    c = as_vector(center, "center", length=2)
    return float(c[0]), float(c[1])


def optimal_three_finger(
    polygon: Any,
    *,
    metric: str = "l1",
    method: str = "sweep",
    feasible: Any = None,
    center: Any = None,
    all_optimal: bool = False,
) -> PlanarGrasp | list[PlanarGrasp]:
    """The optimal frictionless three-finger grasp of a simple polygon.

    Parameters
    ----------
    polygon : (n, 2) array
        Vertices of a simple polygon, either orientation; a closed ring (the first vertex
        repeated last, as many file formats write it) is the same polygon.
    metric : ``"l1"`` or ``"linf"``
        Finger-force constraint: rho = cos(alpha_max/2) (sum of forces <= 1) or
        sin(alpha_max) (each force <= 1).
    method : ``"sweep"``, ``"arrangement"``, ``"brute"`` or ``"circular"``
        ``"sweep"``: candidate triples in increasing ``alpha_max`` are tested until one is
        feasible (this settles most polygons after a few hundred tests); when a budget of 64
        per edge runs out, the O(n² log n) arrangement sweep of Theorem 6.8 decides.
        ``"arrangement"``: that sweep alone. ``"brute"``: every edge triple, O(n³).
        ``"circular"``: circular convex polygons, O(n).
    feasible : list of ``(edge, t0, t1)``, optional
        Fingers only on these sub-segments of edges (0 <= t0 <= t1 <= 1, from vertex
        ``edge``), open as the paper's slabs are (``t0 < t < t1``: a grasp that needs a
        finger at an end of a sub-segment is not in it, though it is the limit of grasps in
        it, so widening a point contact into a sub-segment that starts there can lose it).
        ``t0 == t1`` is a point contact (inside the edge: ``0 < t0 < 1``), the one closed
        case: its normal line must pass through the centre (within 1e-9 of the polygon's
        size; with several, some crossing of two of their lines that near the others).
    center : (2,) point, optional
        The three normal lines must meet at this point.
    all_optimal : bool
        Return a list of every optimal grasp (empty when there is no closure).

    Returns
    -------
    PlanarGrasp, or a list of them with ``all_optimal=True``.
    """
    p = _as_polygon(polygon)
    metric = as_choice(metric, "metric", _METRICS)
    method = as_choice(method, "method", _METHODS)
    feas = _as_feasible(feasible, p.shape[0])
    c = _as_center(center)
    all_optimal = as_flag(all_optimal, "all_optimal")
    raw = _native.planar_optimal(p, metric, method, feas, c, all_optimal)
    grasps = [
        PlanarGrasp(
            float(rho),
            tuple(int(e) for e in edges),  # type: ignore[arg-type]
            np.asarray(contacts, dtype=np.float64).reshape(3, 2),
            np.asarray(normals, dtype=np.float64).reshape(3, 2),
            np.asarray(cen, dtype=np.float64),
            float(alpha),
            metric,
        )
        for rho, alpha, edges, contacts, normals, cen in raw
    ]
    if all_optimal:
        return grasps
    return grasps[0] if grasps else _none(metric)


def read_polygon(path: str) -> np.ndarray:
    """Reads a polygon file: one vertex ``x y`` per line (whitespace or comma separated),
    ``#`` starts a comment, blank lines are ignored."""
    rows = []
    for lineno, line in enumerate(text_lines(path, "polygon"), 1):
        text = line.split("#", 1)[0].replace(",", " ").split()
        if not text:
            continue
        if len(text) != 2:
            raise GraspError(f"polygon: {path}:{lineno}: expected 'x y', got {line.strip()!r}")
        try:
            rows.append((float(text[0]), float(text[1])))
        except ValueError:
            raise GraspError(f"polygon: {path}:{lineno}: not a number: {line.strip()!r}") from None
    return _as_polygon(rows) if rows else _as_polygon(np.zeros((0, 2)))
