"""Embedded example objects, made in code.

* :func:`primitive`: analytic primitives (box, cube, cylinder) with exact area-weighted surface
  sampling and inward normals, for demos and tests; the analytic cylinder is a true surface of
  revolution (exceptional in the sense of the paper's 2.7).
* :func:`object`: closed triangle meshes as :class:`graspcore.Object` (box, skinny box, faceted
  cylinder, L-block, tetrahedron, torus). A faceted cylinder or torus is *not* a surface of
  revolution, only close to one.
* :func:`polygon`: the planar example polygons of :mod:`graspcore.planar`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._validate import GraspError, as_sample_count, as_seed

__all__ = [
    "Primitive",
    "primitive",
    "primitive_names",
    "object",
    "names",
    "polygon",
    "polygon_names",
]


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
        n = as_sample_count(n)
        rng = np.random.default_rng(as_seed(seed))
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
    if not isinstance(name, str) or name not in _PRIMITIVES:
        raise GraspError(f"name: unknown object {name!r}; expected one of {primitive_names()}")
    return _PRIMITIVES[name]


# -- meshes made in code ------------------------------------------------------------------


def _voxels(cells: list[tuple[int, int, int]], scale, offset) -> tuple[np.ndarray, np.ndarray]:
    """The boundary of a union of unit cubes, as outward triangles (shared grid vertices)."""
    filled = set(cells)
    index: dict[tuple[int, int, int], int] = {}
    faces: list[tuple[int, int, int]] = []

    def vid(p: tuple[int, int, int]) -> int:
        return index.setdefault(p, len(index))

    for c in cells:
        for k in range(3):
            i, j = (k + 1) % 3, (k + 2) % 3
            for side in (0, 1):
                nb = list(c)
                nb[k] += 1 if side else -1
                if tuple(nb) in filled:
                    continue
                base = list(c)
                base[k] += side
                corners = []
                for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    q = list(base)
                    q[i] += di
                    q[j] += dj
                    corners.append(vid(tuple(q)))
                if not side:
                    corners.reverse()
                a, b, cc, d = corners
                faces += [(a, b, cc), (a, cc, d)]
    grid = np.array(sorted(index, key=index.get), dtype=float)
    return grid * np.asarray(scale) + np.asarray(offset), np.array(faces)


def _box_mesh(h) -> tuple[np.ndarray, np.ndarray]:
    h = np.asarray(h, dtype=float)
    return _voxels([(0, 0, 0)], 2 * h, -h)


def _cylinder_mesh(r: float, hh: float, segments: int = 48) -> tuple[np.ndarray, np.ndarray]:
    t = 2 * np.pi * np.arange(segments) / segments
    ring = np.stack([r * np.cos(t), r * np.sin(t)], axis=1)
    bottom = np.hstack([ring, np.full((segments, 1), -hh)])
    top = np.hstack([ring, np.full((segments, 1), hh)])
    v = np.vstack([bottom, top, [[0, 0, -hh], [0, 0, hh]]])
    cb, ct = 2 * segments, 2 * segments + 1
    faces = []
    for i in range(segments):
        j = (i + 1) % segments
        faces += [(i, j, segments + j), (i, segments + j, segments + i)]
        faces += [(cb, j, i), (ct, segments + i, segments + j)]
    return v, np.array(faces)


def _torus_mesh(big: float, small: float, nu: int = 32, nv: int = 16):
    u = 2 * np.pi * np.arange(nu) / nu
    w = 2 * np.pi * np.arange(nv) / nv
    uu, ww = np.meshgrid(u, w, indexing="ij")
    rad = big + small * np.cos(ww)
    v = np.stack([rad * np.cos(uu), rad * np.sin(uu), small * np.sin(ww)], axis=-1).reshape(-1, 3)
    faces = []
    for i in range(nu):
        for j in range(nv):
            a, b = i * nv + j, ((i + 1) % nu) * nv + j
            c, d = ((i + 1) % nu) * nv + (j + 1) % nv, i * nv + (j + 1) % nv
            faces += [(a, b, c), (a, c, d)]
    return v, np.array(faces)


def _tetrahedron_mesh(s: float) -> tuple[np.ndarray, np.ndarray]:
    v = s * np.array([[1.0, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]])
    return v, np.array([(0, 1, 2), (0, 3, 1), (0, 2, 3), (1, 3, 2)])


_OBJECTS = {
    "box": lambda: _box_mesh((0.05, 0.03, 0.02)),
    "skinny_box": lambda: _box_mesh((0.06, 0.004, 0.004)),
    "cylinder": lambda: _cylinder_mesh(0.03, 0.06),
    "l_block": lambda: _voxels([(0, 0, 0), (1, 0, 0), (2, 0, 0), (0, 1, 0)], (0.02,) * 3, (0,) * 3),
    "tetrahedron": lambda: _tetrahedron_mesh(0.03),
    "torus": lambda: _torus_mesh(0.04, 0.012),
}


def names() -> list[str]:
    """Names of the embedded mesh objects (see :func:`object`)."""
    return sorted(_OBJECTS)


def object(name: str):  # noqa: A001 - the API's name
    """The embedded mesh object ``name`` as a :class:`graspcore.Object`."""
    from .objects import Object

    if not isinstance(name, str) or name not in _OBJECTS:
        raise GraspError(f"name: unknown object {name!r}; expected one of {names()}")
    v, f = _OBJECTS[name]()
    return Object(v, f)


def polygon_names() -> list[str]:
    """Names of the embedded planar polygons."""
    from . import _planar_examples

    return _planar_examples.names()


def polygon(name: str) -> np.ndarray:
    """The vertices ``(n, 2)`` of the embedded polygon ``name``."""
    from . import _planar_examples

    if not isinstance(name, str) or name not in _planar_examples.EXAMPLES:
        raise GraspError(f"name: unknown polygon {name!r}; expected one of {polygon_names()}")
    return _planar_examples.example(name)
