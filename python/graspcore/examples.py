"""Embedded example objects, made in code: analytic primitives with exact area-weighted surface
sampling and inward normals, for demos and tests."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._validate import GraspError, as_positive_int

__all__ = ["Primitive", "primitive", "primitive_names"]


@dataclass(frozen=True)
class Primitive:
    """An analytic solid centred at the origin: ``"box"`` with half extents ``size`` or
    ``"cylinder"`` with ``size = (radius, half_height, unused)``."""

    name: str
    kind: str
    size: tuple[float, float, float]

    @property
    def center_of_mass(self) -> np.ndarray:
        return np.zeros(3)

    @property
    def characteristic_length(self) -> float:
        """The largest distance from the centre of mass to the surface (torque scale)."""
        a, b, c = self.size
        if self.kind == "box":
            return float(np.sqrt(a * a + b * b + c * c))
        return float(np.hypot(a, b))

    def sample_surface(self, n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """``n`` points uniform by area on the surface and their inward unit normals."""
        n = as_positive_int(n, "n")
        rng = np.random.default_rng(seed)
        if self.kind == "box":
            return _box(np.asarray(self.size), n, rng)
        return _cylinder(self.size[0], self.size[1], n, rng)


def _box(h: np.ndarray, n: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    # Face pairs orthogonal to axis i have area 4 h_j h_k each.
    areas = np.array([h[1] * h[2], h[0] * h[2], h[0] * h[1]])
    axis = rng.choice(3, size=n, p=areas / areas.sum())
    sign = rng.choice([-1.0, 1.0], size=n)
    pts = rng.uniform(-1.0, 1.0, size=(n, 3)) * h
    rows = np.arange(n)
    pts[rows, axis] = sign * h[axis]
    normals = np.zeros((n, 3))
    normals[rows, axis] = -sign
    return pts, normals


def _cylinder(
    r: float, hh: float, n: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray]:
    side, cap = 2 * np.pi * r * 2 * hh, np.pi * r * r
    kind = rng.choice(3, size=n, p=np.array([side, cap, cap]) / (side + 2 * cap))
    theta = rng.uniform(0, 2 * np.pi, size=n)
    rad = r * np.sqrt(rng.uniform(0, 1, size=n))
    z = rng.uniform(-hh, hh, size=n)
    on_side = kind == 0
    rr = np.where(on_side, r, rad)
    zz = np.where(on_side, z, np.where(kind == 1, hh, -hh))
    pts = np.stack([rr * np.cos(theta), rr * np.sin(theta), zz], axis=1)
    normals = np.where(
        on_side[:, None],
        np.stack([-np.cos(theta), -np.sin(theta), np.zeros(n)], axis=1),
        np.stack([np.zeros(n), np.zeros(n), np.where(kind == 1, -1.0, 1.0)], axis=1),
    )
    return pts, normals


_PRIMITIVES = {
    "box": Primitive("box", "box", (0.05, 0.03, 0.02)),
    "cube": Primitive("cube", "box", (0.03, 0.03, 0.03)),
    "cylinder": Primitive("cylinder", "cylinder", (0.03, 0.06, 0.0)),
}


def primitive_names() -> list[str]:
    """Names of the embedded analytic objects."""
    return sorted(_PRIMITIVES)


def primitive(name: str) -> Primitive:
    """The embedded analytic object ``name`` (see :func:`primitive_names`)."""
    if name not in _PRIMITIVES:
        raise GraspError(f"name: unknown object {name!r}; expected one of {primitive_names()}")
    return _PRIMITIVES[name]
