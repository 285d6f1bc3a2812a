"""A tiny Wavefront OBJ reader: only ``v`` and ``f`` records matter; polygon faces are
fan-triangulated, ``f a/b/c`` and negative (relative) indices are understood."""

from __future__ import annotations

import os

import numpy as np

from ._validate import GraspError, as_path

__all__ = ["read_obj"]


def _index(token: str, count: int, path: str, line: int) -> int:
    head = token.split("/", 1)[0]
    try:
        i = int(head)
    except ValueError:
        raise GraspError(f"path: {path}:{line}: bad face index {token!r}") from None
    if i == 0:
        raise GraspError(f"path: {path}:{line}: face index 0 (OBJ indices start at 1)")
    if abs(i) > count + 2**31:  # past any vertex list, and kept from overflowing int64
        raise GraspError(f"path: {path}:{line}: face index {head} is out of range")
    return i - 1 if i > 0 else count + i


def read_obj(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """``(vertices (n, 3), faces (m, 3))`` of an OBJ file; faces index ``vertices`` from 0."""
    name = as_path(path, "path")
    verts: list[list[float]] = []
    faces: list[tuple[int, int, int]] = []
    try:
        # utf-8-sig: a byte-order mark (as some editors write) made the first record
        # "\ufeffv", skipped, and every face index then named the next vertex.
        handle = open(name, encoding="utf-8-sig", errors="replace")
    except OSError as exc:
        raise GraspError(f"path: cannot read {name!r} ({exc.strerror})") from None
    with handle:
        for line_no, line in enumerate(handle, 1):
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                try:
                    verts.append([float(x) for x in parts[1:4]])
                except ValueError:
                    raise GraspError(
                        f"path: {name}:{line_no}: bad vertex {line.strip()!r}"
                    ) from None
                if len(verts[-1]) != 3:
                    raise GraspError(f"path: {name}:{line_no}: a vertex needs 3 coordinates")
            elif parts[0] == "f":
                idx = [_index(t, len(verts), name, line_no) for t in parts[1:]]
                if len(idx) < 3:
                    raise GraspError(f"path: {name}:{line_no}: a face needs at least 3 vertices")
                faces.extend((idx[0], idx[k], idx[k + 1]) for k in range(1, len(idx) - 1))
    if not verts or not faces:
        raise GraspError(f"path: {name!r} has no vertices or no faces")
    return np.asarray(verts, dtype=np.float64), np.asarray(faces, dtype=np.int64)
