"""Rigid objects as closed triangle meshes: the body B of the paper's section 2.7, whose
boundary ∂B carries the contacts and whose wrench map Γ(∂B) drives grasp synthesis.

Validation, mass properties and sampling run in the Rust core (``object`` module, on parry).
A mesh must be one closed solid: finite vertices, at least 4, indices in range, every edge shared
by exactly two faces traversing it in opposite directions, one connected piece, non-zero
volume. Vertices at identical positions are welded first; an inward-oriented mesh is flipped.

Collision meshes are often convex decompositions (V-HACD): several closed convex pieces that
overlap. Such a mesh is *not* one solid, and its summed volume would count each overlap twice, so
it is rejected by default. With ``pieces="union"`` it is accepted as the union of its pieces:
surface samples on one piece that lie inside or on another are discarded (so every sample lies
on the true boundary of the union; where faces of two pieces overlap in one plane facing the
same way, which is the union's boundary, the first piece keeps its samples), and the mass
properties are integrated numerically
(columns along z, exact along each column; approximate, ``exact == False``).
``pieces="hull"`` replaces the mesh by its convex hull.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from . import _native
from ._obj import read_obj
from ._validate import GraspError, as_choice, as_matrix, as_sample_count, as_seed

__all__ = ["Object"]

_PIECES = ("single", "union", "hull")


def _as_faces(faces: Any, n_vertices: int) -> np.ndarray:
    """``faces`` as ``(m, 3)`` int64 vertex indices, each in ``0..n_vertices``; checked even where
    only the vertices are used (``pieces="hull"``)."""
    a = _as_indices(faces)
    if a.size and (a.min() < 0 or a.max() >= n_vertices):
        bad = int(a.min()) if a.min() < 0 else int(a.max())
        raise GraspError(f"faces: vertex index {bad} outside 0 to {n_vertices - 1}")
    return a


def _as_indices(faces: Any) -> np.ndarray:
    try:
        a = np.asarray(faces)
    except (TypeError, ValueError) as exc:
        raise GraspError(f"faces: cannot be converted to an array ({exc})") from None
    if a.ndim != 2 or a.shape[1] != 3:
        raise GraspError(f"faces: must have shape (m, 3), got {a.shape}")
    if a.dtype.kind in "iu":
        return np.ascontiguousarray(a, dtype=np.int64)
    if a.dtype.kind == "f" and np.all(np.isfinite(a)) and np.all(a == np.round(a)):
        return np.ascontiguousarray(a, dtype=np.int64)
    raise GraspError("faces: must hold integer vertex indices")


def _rebuild(vertices: np.ndarray, faces: np.ndarray, pieces: str) -> Object:
    return Object(vertices, faces, pieces=pieces)


class Object:
    """A rigid object bounded by a closed triangle mesh.

    ``vertices``: ``(n, 3)`` floats; ``faces``: ``(m, 3)`` vertex indices (0-based).
    ``pieces``: ``"single"`` (one closed solid, exact mass properties), ``"union"`` (the union of
    closed convex pieces that may overlap) or ``"hull"`` (the convex hull of the vertices).
    Mass properties assume unit density (mass = volume). The coordinates and the mesh's size
    must lie within 1e-30 to 1e30 (the inertia grows as the fifth power of the size): outside,
    ``ValueError`` naming ``vertices`` asks to rescale.
    """

    __slots__ = ("_native", "_args", "_props")

    def __init__(self, vertices: Any, faces: Any, *, pieces: str = "single") -> None:
        v = as_matrix(vertices, "vertices", cols=3, allow_empty=False)
        f = _as_faces(faces, v.shape[0])
        pieces = as_choice(pieces, "pieces", _PIECES)
        if pieces == "single":
            native = _native.NativeBody(v, f)
        elif pieces == "union":
            native = _native.NativeBody.union(v, f)
        else:
            native = _native.NativeBody.convex_hull(v)
        self._native = native
        # Copies: `as_matrix` passes the caller's own C-order float64 array through, and a
        # pickle must rebuild the mesh given, not what the caller wrote into it since.
        self._args = (v.copy(), f.copy(), pieces)
        self._props = native.properties()

    @classmethod
    def from_obj(cls, path: str | os.PathLike, *, pieces: str = "single") -> Object:
        """An object from a Wavefront OBJ file (``v`` and ``f`` records; polygons are
        fan-triangulated)."""
        v, f = read_obj(path)
        return cls(v, f, pieces=pieces)

    @classmethod
    def from_trimesh(cls, mesh: Any, *, pieces: str = "single") -> Object:
        """An object from a ``trimesh.Trimesh`` (trimesh is an optional extra: ``mesh``)."""
        try:
            import trimesh  # noqa: F401
        except ImportError:  # pragma: no cover - depends on the environment
            raise ImportError(
                "Object.from_trimesh needs trimesh: pip install 'graspcore[mesh]'"
            ) from None
        if not hasattr(mesh, "vertices") or not hasattr(mesh, "faces"):
            raise GraspError(f"mesh: must be a trimesh.Trimesh, got {type(mesh).__name__}")
        return cls(np.asarray(mesh.vertices), np.asarray(mesh.faces), pieces=pieces)

    def __reduce__(self):
        return (_rebuild, self._args)

    def __repr__(self) -> str:
        n = len(self.pieces)
        kind = f"{n} pieces" if n > 1 else f"{self.faces.shape[0]} triangles"
        return f"Object({kind}, volume={self.volume:.4g})"

    # -- geometry -------------------------------------------------------------------------
    @property
    def pieces(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """Per piece: ``(vertices, faces)`` with welded vertices and outward faces."""
        return self._native.pieces()

    @property
    def vertices(self) -> np.ndarray:
        """Welded vertices of all pieces, stacked (faces index into this)."""
        return np.concatenate([v for v, _ in self.pieces])

    @property
    def faces(self) -> np.ndarray:
        """Outward-oriented triangles indexing :attr:`vertices`."""
        out, offset = [], 0
        for v, f in self.pieces:
            out.append(f + offset)
            offset += v.shape[0]
        return np.concatenate(out)

    @property
    def volume(self) -> float:
        return float(self._props[0])

    @property
    def area(self) -> float:
        """Total surface area of the pieces (for a union, including hidden parts)."""
        return float(self._props[1])

    @property
    def center_of_mass(self) -> np.ndarray:
        return np.array(self._props[2])

    @property
    def inertia(self) -> np.ndarray:
        """``(3, 3)`` inertia tensor about the centre of mass, unit density."""
        return np.array(self._props[3]).reshape(3, 3)

    @property
    def characteristic_length(self) -> float:
        """The largest distance from the centre of mass to a vertex: the torque scale (2.6)."""
        return float(self._props[4])

    @property
    def flipped(self) -> bool:
        """Whether the input faces were oriented inward and have been flipped."""
        return bool(self._props[5])

    @property
    def exact(self) -> bool:
        """Whether the mass properties are exact (one mesh) or grid estimates (a union)."""
        return bool(self._props[6])

    def sample_surface(self, n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """``n`` seeded points uniform by area on the boundary and their inward unit normals."""
        n = as_sample_count(n)
        seed = as_seed(seed)
        pts, nrm, _ = self._native.sample_surface(n, seed)
        return pts, nrm

    def antipodal_pairs(self, n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """Antipodal candidate pairs by ray casting (parry for a single mesh, exact convex
        intervals for a union): from each of ``n`` seeded surface samples, the ray along its
        inward normal to the point where it leaves the solid. Returns ``points`` and inward
        ``normals`` ``(k, 2, 3)``, ``k <= n`` (rays grazing an edge are dropped)."""
        n = as_sample_count(n)
        seed = as_seed(seed)
        return self._native.antipodal_pairs(n, seed)
