"""Screw theory (paper, Appendix A.2).

Wrenches are ``(f, tau)``, twists ``(omega, v)``; the virtual coefficient of a wrench and a
twist is ``w ⊙ t = f·v + tau·omega`` (planar: wrench ``(fx, fy, tz)``, twist
``(omega_z, vx, vy)``). Functions take one screw ``(6,)`` or many ``(N, 6)``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _native
from ._validate import GraspError, as_float_array, as_matrix, as_scalar, as_vector

__all__ = [
    "pitch",
    "magnitude",
    "plucker",
    "virtual_coefficient",
    "wrench_on_twist",
    "classify",
]


def _rows(x: Any, name: str, cols: int | tuple[int, ...] = 6) -> tuple[np.ndarray, bool]:
    a = as_float_array(x, name)
    single = a.ndim == 1
    return as_matrix(a.reshape(1, -1) if single else a, name, cols=cols), single


def _out(v: np.ndarray, single: bool) -> Any:
    return v[0] if single else v


def pitch(s: Any) -> Any:
    """Pitch ``(S1 S4 + S2 S5 + S3 S6) / (S1² + S2² + S3²)``; inf for a pure moment, NaN for
    the zero screw. Finite wherever the true pitch is a float (the two halves are scaled
    separately)."""
    a, single = _rows(s, "s")
    return _out(_native.screw_pitch(a), single)


def magnitude(s: Any) -> Any:
    """Magnitude: ``|(S1, S2, S3)|`` for finite pitch, ``|(S4, S5, S6)|`` for infinite."""
    a, single = _rows(s, "s")
    return _out(_native.screw_magnitude(a), single)


def plucker(s: Any) -> np.ndarray:
    """Plücker coordinates ``(L, M, N, P, Q, R)`` of the screw axis."""
    a, single = _rows(s, "s")
    return _out(_native.screw_plucker(a), single)


def virtual_coefficient(a: Any, b: Any) -> Any:
    """``S'1 S''4 + S'2 S''5 + S'3 S''6 + S'4 S''1 + S'5 S''2 + S'6 S''3`` (symmetric)."""
    x, sx = _rows(a, "a")
    y, sy = _rows(b, "b")
    return _out(_native.screw_virtual_coefficient(x, y), sx and sy)


def wrench_on_twist(wrenches: Any, twists: Any) -> Any:
    """``w ⊙ t``, the rate of work of wrench ``w`` on twist ``t`` (d = 6 or 3; else the dot)."""
    w, sw = _rows(wrenches, "wrenches", cols=tuple(range(1, 64)))
    t, st = _rows(twists, "twists", cols=tuple(range(1, 64)))
    return _out(_native.wrench_on_twist(w, t), sw and st)


def classify(wrench: Any, twist: Any, *, tol: float = 1e-12) -> str:
    """``"reciprocal"`` (no work), ``"repelling"`` (positive work: the contact breaks) or
    ``"contrary"`` (negative work: impossible for rigid bodies) for one wrench and one twist.
    ``tol`` is relative: ``|w ⊙ t| <= tol · |w| · |t|`` is reciprocal, at any scale."""
    tol = as_scalar(tol, "tol", minimum=0.0)
    w, t = as_float_array(wrench, "wrench"), as_float_array(twist, "twist")
    for a, name in ((w, "wrench"), (t, "twist")):
        if a.ndim != 1:
            raise GraspError(
                f"{name}: classify takes one screw, got shape {a.shape} "
                "(wrench_on_twist takes many)"
            )
    w = as_vector(w, "wrench")
    t = as_vector(t, "twist", length=w.shape[0])
    # Each screw at unit size first (a power of two, exactly): w ⊙ t and |w|·|t| overflowed
    # or underflowed at sizes 1e160 and 1e-170, calling every pair reciprocal.
    w, t = (np.ldexp(a, -np.frexp(np.abs(a).max(initial=0.0))[1]) for a in (w, t))
    vc = float(wrench_on_twist(w, t))
    scale = float(np.linalg.norm(w)) * float(np.linalg.norm(t))
    if vc > tol * scale:
        return "repelling"
    if vc < -tol * scale:
        return "contrary"
    return "reciprocal"
