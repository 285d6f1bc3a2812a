"""Benchmark fixtures: friction-cone grasps on a sphere, as a user would generate them."""

from __future__ import annotations

import numpy as np

import graspcore as gc


def fibonacci_grasp(m: int, edges: int, mu: float = 0.5) -> gc.WrenchSystem:
    """``m`` contacts spread over the unit sphere (a Fibonacci lattice), inward normals."""
    i = np.arange(m) + 0.5
    z = 1 - 2 * i / m
    r = np.sqrt(1 - z * z)
    phi = np.pi * (3 - np.sqrt(5)) * np.arange(m)
    p = np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)
    return gc.contact_wrenches(p, -p, model="friction", mu=mu, edges=edges)
