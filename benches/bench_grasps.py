"""Benchmark fixtures: friction-cone grasps on a sphere, as a user would generate them."""

from __future__ import annotations

import numpy as np

import graspcore as gc


def fibonacci_contacts(m: int) -> np.ndarray:
    """``m`` points spread over the unit sphere (a Fibonacci lattice); ``-p`` are the inward
    normals."""
    i = np.arange(m) + 0.5
    z = 1 - 2 * i / m
    r = np.sqrt(1 - z * z)
    phi = np.pi * (3 - np.sqrt(5)) * np.arange(m)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def fibonacci_grasp(m: int, edges: int, mu: float = 0.5, **model) -> gc.WrenchSystem:
    """``m`` contacts spread over the unit sphere (a Fibonacci lattice), inward normals;
    ``model`` defaults to Coulomb friction (pass ``model="soft", torsion=...``)."""
    p = fibonacci_contacts(m)
    return gc.contact_wrenches(p, -p, **{"model": "friction", **model}, mu=mu, edges=edges)
