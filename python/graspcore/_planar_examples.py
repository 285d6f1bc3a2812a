"""Example polygons for ``graspcore.planar`` and ``graspcore planar --example NAME``, built in
code (counter-clockwise unless the name says otherwise)."""

from __future__ import annotations

from typing import Callable

import numpy as np

from ._validate import GraspError

__all__ = ["EXAMPLES", "example", "names", "regular"]


def regular(n: int, radius: float = 1.0, phase: float = 0.0) -> np.ndarray:
    """A regular n-gon centred at the origin."""
    t = phase + 2.0 * np.pi * np.arange(n) / n
    return np.column_stack([radius * np.cos(t), radius * np.sin(t)])


def _triangle() -> np.ndarray:
    return np.array([[0.0, 0.0], [4.0, 0.0], [1.0, 3.0]])


def _square() -> np.ndarray:
    return np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])


def _rectangle() -> np.ndarray:
    return np.array([[0.0, 0.0], [3.0, 0.0], [3.0, 1.0], [0.0, 1.0]])


def _l_shape() -> np.ndarray:
    return np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]])


def _comb(teeth: int = 4) -> np.ndarray:
    """A comb: a bar along the bottom with ``teeth`` upward teeth (axis-parallel edges only)."""
    w = 2 * teeth - 1
    pts = [[0.0, 0.0], [float(w), 0.0]]
    for k in range(teeth - 1, -1, -1):
        x = 2.0 * k
        pts += [[x + 1.0, 3.0], [x, 3.0]]
        if k > 0:
            pts += [[x, 1.0], [x - 1.0, 1.0]]
    return np.array(pts)


def _chamfered_comb() -> np.ndarray:
    """A comb whose right end is cut at 45 degrees: non-axis normals, so closures exist."""
    return np.array(
        [
            [0.0, 0.0],
            [5.0, 0.0],
            [7.0, 2.0],
            [7.0, 3.0],
            [6.0, 3.0],
            [6.0, 1.2],
            [4.0, 1.0],
            [4.0, 3.0],
            [3.0, 3.0],
            [3.0, 1.0],
            [1.0, 1.0],
            [1.0, 3.0],
            [0.0, 3.0],
        ]
    )


def _star(points: int = 5, inner: float = 0.45) -> np.ndarray:
    t = np.pi / 2 + np.pi * np.arange(2 * points) / points
    r = np.where(np.arange(2 * points) % 2 == 0, 1.0, inner)
    return np.column_stack([r * np.cos(t), r * np.sin(t)])


def _split_triangle() -> np.ndarray:
    """The triangle with its sides split into 1, 2 and 3 collinear edges."""
    tri = _triangle()
    pts = []
    for i in range(3):
        a, b = tri[i], tri[(i + 1) % 3]
        for k in range(i + 1):
            pts.append(a + (b - a) * k / (i + 1))
    return np.array(pts)


EXAMPLES: dict[str, Callable[[], np.ndarray]] = {
    "triangle": _triangle,
    "square": _square,
    "rectangle": _rectangle,
    "hexagon": lambda: regular(6),
    "octagon-cw": lambda: regular(8)[::-1].copy(),
    "l-shape": _l_shape,
    "comb": _comb,
    "chamfered-comb": _chamfered_comb,
    "star": _star,
    "split-triangle": _split_triangle,
}


def names() -> list[str]:
    """The example names."""
    return sorted(EXAMPLES)


def example(name: str) -> np.ndarray:
    """The vertices ``(n, 2)`` of example ``name``."""
    try:
        return EXAMPLES[name]()
    except KeyError:
        raise GraspError(f"example: unknown {name!r}; choose from {', '.join(names())}") from None
