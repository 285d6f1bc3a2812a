"""Wrench systems and contact models (paper, section 2).

A wrench system holds ``k`` bisense wrenches (applicable in either sense: sticky contacts) and
``n`` unisense wrenches (applicable only positively: frictionless contacts, friction-cone edges).
The grip matrix has the bisense wrenches as its first ``k`` columns.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from . import _native
from ._results import frozen
from ._validate import (
    GraspError,
    as_choice,
    as_float_array,
    as_matrix,
    as_positive_int,
    as_scalar,
    as_vector,
    check_row_norms,
)

__all__ = ["WrenchSystem", "contact_wrenches", "contact_wrenches_batch"]


def _contact_labels(con: np.ndarray) -> np.ndarray:
    """The contact labels as int64: integers (or integral floats) from 0 up to 2^63 - 1; any
    other entry (text, None, a fraction, a float no int64 holds) is a ``ValueError``."""
    if not con.size:
        return con.astype(np.int64)
    if np.issubdtype(con.dtype, np.integer):
        if con.min() < 0 or (con.dtype == np.uint64 and con.max() > np.iinfo(np.int64).max):
            raise GraspError("contact: indices must be integers in 0 .. 2^63 - 1")
        return con.astype(np.int64)
    try:
        values = con.astype(np.float64)
    except (TypeError, ValueError):
        raise GraspError(f"contact: must hold integers, got {con.dtype} entries") from None
    if not np.all(np.isfinite(values) & (np.mod(values, 1) == 0)):
        raise GraspError("contact: must hold integers")
    if values.min() < 0 or values.max() >= 2.0**63:
        raise GraspError("contact: indices must be integers in 0 .. 2^63 - 1")
    return values.astype(np.int64)


class WrenchSystem:
    """A grasp's wrenches: ``unisense`` ``(n, d)``, ``bisense`` ``(k, d)`` and the ``contact``
    index of every wrench (bisense first, then unisense, as in the grip matrix).

    Instances are immutable and picklable.
    """

    __slots__ = ("_unisense", "_bisense", "_contact")

    def __init__(self, unisense: Any, bisense: Any = None, contact: Any = None) -> None:
        uni = as_matrix(unisense, "unisense")
        if uni.shape[1] == 0 and bisense is None:
            raise GraspError("unisense: wrench dimension d must be at least 1")
        d = uni.shape[1]
        if bisense is None:
            bi = np.zeros((0, d))
        else:
            bi = as_matrix(bisense, "bisense")
            if uni.shape[0] == 0 and uni.shape[1] == 0:
                d = bi.shape[1]
                uni = np.zeros((0, d))
            if bi.shape[0] == 0:
                bi = np.zeros((0, d))
            if bi.shape[1] != d:
                raise GraspError(
                    f"bisense: must have {d} columns like unisense, got shape {bi.shape}"
                )
        if d < 1:
            raise GraspError("unisense: wrench dimension d must be at least 1")
        check_row_norms(uni, "unisense")
        check_row_norms(bi, "bisense")
        total = bi.shape[0] + uni.shape[0]
        if contact is None:
            con = np.arange(total, dtype=np.int64)
        else:
            con = np.asarray(contact)
            if con.ndim != 1 or con.shape[0] != total:
                raise GraspError(
                    f"contact: must be a 1-D array of length k + n = {total}, got shape {con.shape}"
                )
            con = _contact_labels(con)
        object.__setattr__(self, "_unisense", frozen(uni))
        object.__setattr__(self, "_bisense", frozen(bi))
        object.__setattr__(self, "_contact", frozen(con))

    @property
    def unisense(self) -> np.ndarray:
        """``(n, d)`` unisense wrenches (read-only)."""
        return self._unisense

    @property
    def bisense(self) -> np.ndarray:
        """``(k, d)`` bisense wrenches (read-only)."""
        return self._bisense

    @property
    def contact(self) -> np.ndarray:
        """``(k + n,)`` contact index of each wrench, bisense first (read-only)."""
        return self._contact

    @property
    def dim(self) -> int:
        """The wrench dimension d."""
        return int(self._unisense.shape[1])

    def __len__(self) -> int:
        return int(self._bisense.shape[0] + self._unisense.shape[0])

    def grip_matrix(self) -> np.ndarray:
        """The ``(d, k + n)`` grip matrix: bisense columns first."""
        return np.concatenate([self._bisense, self._unisense], axis=0).T.copy()

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("WrenchSystem is immutable")

    def __reduce__(self) -> tuple[Any, ...]:
        return (WrenchSystem, (self._unisense, self._bisense, self._contact))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, WrenchSystem):
            return NotImplemented
        return (
            np.array_equal(self._unisense, other._unisense)
            and np.array_equal(self._bisense, other._bisense)
            and np.array_equal(self._contact, other._contact)
        )

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return (
            f"WrenchSystem(d={self.dim}, unisense={self._unisense.shape[0]}, "
            f"bisense={self._bisense.shape[0]})"
        )


def _contacts(points: Any, normals: Any, center: Any) -> tuple[np.ndarray, ...]:
    """Validated ``(m, s)`` points, non-zero normals of the same shape, and the torque origin."""
    pts = as_matrix(points, "points", cols=(2, 3), allow_empty=False)
    nrm = as_matrix(normals, "normals", cols=(2, 3))
    if nrm.shape != pts.shape:
        raise GraspError(f"normals: must have the shape of points {pts.shape}, got {nrm.shape}")
    zero = ~nrm.any(axis=1)  # exact zeros: the core normalises at any magnitude
    if zero.any():
        raise GraspError(f"normals: normal {int(np.argmax(zero))} is zero")
    s = pts.shape[1]
    c = np.zeros(s) if center is None else as_vector(center, "center", length=s)
    return pts, nrm, c


def contact_wrenches(
    points: Any,
    normals: Any,
    *,
    model: str = "frictionless",
    mu: float = 0.5,
    edges: int = 8,
    torsion: float = 0.0,
    center: Any = None,
    torque_scale: float = 1.0,
) -> WrenchSystem:
    """The wrench system of point contacts.

    Parameters
    ----------
    points, normals:
        ``(m, 3)`` contact points and inward normals of a 3-D object (wrenches in R^6), or
        ``(m, 2)`` for a planar object (wrenches ``(fx, fy, tz)`` in R^3). Normals are
        normalised; a zero normal is an error.
    model:
        ``"frictionless"``: one unisense wrench per contact. ``"friction"``: Coulomb point
        contact, the cone of half-angle ``atan(mu)`` linearised by ``edges`` unit edge forces
        (planar: the cone's two edges). ``"soft"``: friction plus torsional friction
        ``|tau_n| <= torsion * f_n`` about the normal, linearised as ``2 * edges`` unisense
        wrenches (3-D only). At most 50 000 000 wrenches in all (``ValueError`` naming
        ``edges`` beyond).
    center:
        Torque origin (default: the coordinate origin; pass the centre of mass).
    torque_scale:
        Torques are divided by it (a characteristic length of the object).
    """
    pts, nrm, c = _contacts(points, normals, center)
    bi, uni, contact = _native.contact_wrenches(
        pts, nrm, *_contact_model(model, mu, edges, torsion, torque_scale, c)
    )
    return WrenchSystem(uni, bi if bi.shape[0] else None, contact)


def contact_wrenches_batch(
    points: Any,
    normals: Any,
    *,
    model: str = "frictionless",
    mu: float = 0.5,
    edges: int = 8,
    torsion: float = 0.0,
    center: Any = None,
    torque_scale: float = 1.0,
) -> tuple[np.ndarray, np.ndarray]:
    """The wrenches of ``B`` grasps of ``m`` contacts each, for :func:`quality_batch`.

    ``points`` and ``normals`` are ``(B, m, 3)`` (or ``(B, m, 2)`` for planar objects); the
    other arguments are those of :func:`contact_wrenches`, shared by every grasp. Returns
    ``(wrenches, contact)``: the ``(B, n, d)`` unisense wrenches, grasp ``b``'s rows equal to
    ``contact_wrenches(points[b], normals[b], ...).unisense``, and the ``(n,)`` contact of
    every row, the same for every grasp (pass it as ``groups=`` for the per-finger
    ``"hybrid"`` metric). The whole batch is validated once and built by one native call,
    where :func:`contact_wrenches` costs tens of µs of Python a grasp.
    """
    pts, nrm = _grasp_contacts(points, normals)
    batch, m, s = pts.shape
    c = np.zeros(s) if center is None else as_vector(center, "center", length=s)
    arguments = _contact_model(model, mu, edges, torsion, torque_scale, c)
    # Every contact's wrenches depend on that contact alone: one call for all B·m of them
    # (and for one placeholder grasp when B = 0, for the layout).
    flat = (max(batch, 1) * m, s)
    _, uni, contact = _native.contact_wrenches(
        pts.reshape(flat) if batch else np.ones(flat),
        nrm.reshape(flat) if batch else np.ones(flat),
        *arguments,
    )
    per_grasp = uni.shape[0] // max(batch, 1)
    return uni.reshape(-1, per_grasp, uni.shape[1])[:batch], np.asarray(contact[:per_grasp])


def _grasp_contacts(points: Any, normals: Any) -> tuple[np.ndarray, np.ndarray]:
    """The ``(B, m, s)`` points and normals of a batch of grasps, checked: the same shape,
    finite, no zero normal."""
    pts = _as_grasps(points, "points")
    nrm = _as_grasps(normals, "normals")
    if nrm.shape != pts.shape:
        raise GraspError(f"normals: must have the shape of points {pts.shape}, got {nrm.shape}")
    zero = ~nrm.any(axis=2)  # not the norm, which underflows below 1e-162
    if zero.any():
        b, i = np.argwhere(zero)[0]
        raise GraspError(f"normals: normal {int(i)} of grasp {int(b)} is zero")
    return pts, nrm


def _ragged_grasp_contacts(
    points: Any, normals: Any
) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """Grasps of different sizes, sequences of ``(m_i, s)`` points and normals: the rows of all,
    checked as :func:`contact_wrenches` checks a grasp's (in one pass over all rows, errors
    naming the grasp), and where each grasp ends. ``None`` when the grasps are one
    ``(B, m, s)`` array (all of one size)."""
    if isinstance(points, np.ndarray) or not isinstance(points, Sequence) or not points:
        return None
    try:
        sizes = {np.shape(p) for p in points}
    except ValueError:
        raise GraspError("points: every grasp must be an (m, 3) or (m, 2) array") from None
    if len(sizes) == 1:
        return None
    if not isinstance(normals, Sequence) or len(normals) != len(points):
        raise GraspError(f"normals: must be a sequence of {len(points)} grasps, as points is")
    pts = [as_float_array(p, "points") for p in points]
    nrm = [as_float_array(n, "normals") for n in normals]
    for b, (p, n) in enumerate(zip(pts, nrm)):
        if p.ndim != 2 or p.shape[0] == 0 or p.shape[1] not in (2, 3):
            raise GraspError(f"points: must be a non-empty (m, 3) or (m, 2) array (grasp {b})")
        if n.shape != p.shape:
            raise GraspError(f"normals: must have the shape of points {p.shape} (grasp {b})")
    if len({p.shape[1] for p in pts}) > 1:
        raise GraspError("points: every grasp's contacts must have the same 2 or 3 columns")
    ends = np.cumsum([p.shape[0] for p in pts])
    pts, nrm = np.concatenate(pts), np.concatenate(nrm)

    def first(rows: np.ndarray) -> tuple[int, int] | None:
        """The grasp and contact of the first flagged row, if any."""
        if not rows.any():
            return None
        row = int(np.argmax(rows))
        b = int(np.searchsorted(ends, row, side="right"))
        return b, row - (int(ends[b - 1]) if b else 0)

    for a, name in ((pts, "points"), (nrm, "normals")):
        if bad := first(~np.isfinite(a).all(axis=1)):
            raise GraspError(f"{name}: contains NaN or inf (grasp {bad[0]})")
    if bad := first(~nrm.any(axis=1)):
        raise GraspError(f"normals: normal {bad[1]} is zero (grasp {bad[0]})")
    return pts, nrm, ends


def _as_grasps(x: Any, name: str) -> np.ndarray:
    """A finite float64 ``(B, m, s)`` array of contacts: s = 2 or 3, m >= 1."""
    a = as_float_array(x, name)
    if a.ndim != 3 or a.shape[1] == 0 or a.shape[2] not in (2, 3):
        raise GraspError(f"{name}: must be a (B, m, 3) or (B, m, 2) array, got shape {a.shape}")
    finite = np.isfinite(a)
    if not finite.all():
        bad = int(np.argmax(~finite.all(axis=(1, 2))))
        raise GraspError(f"{name}: contains NaN or inf (grasp {bad})")
    return np.ascontiguousarray(a)


def _contact_model(
    model: str, mu: Any, edges: Any, torsion: Any, torque_scale: Any, center: np.ndarray
) -> tuple[Any, ...]:
    """The validated arguments of the native contact builder after the contacts themselves:
    ``(model, mu, edges, torsion, center, torque_scale)``."""
    model = as_choice(model, "model", ("frictionless", "friction", "soft"))
    mu = as_scalar(mu, "mu", minimum=0.0)
    edges = as_positive_int(edges, "edges", minimum=1)
    if edges > _native.MAX_WRENCHES:
        raise GraspError(f"edges: {edges} is above the limit of {_native.MAX_WRENCHES} wrenches")
    if model != "frictionless" and center.shape[0] == 3 and edges < 3:
        raise GraspError(f"edges: must be at least 3 for a 3-D friction cone, got {edges}")
    torsion = as_scalar(torsion, "torsion", minimum=0.0)
    torque_scale = as_scalar(torque_scale, "torque_scale", minimum=0.0, strict=True)
    return model, mu, edges, torsion, [float(x) for x in center], torque_scale
