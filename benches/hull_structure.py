"""How many facets the hulls of the benchmark grasps have (a script, not a test).

Usage::

    python benches/hull_structure.py

For the Fibonacci grasps of the benchmarks: Qhull's simplicial facets of conv(W), how many
distinct hyperplanes they lie on (a non-simplicial complex would have one facet per
hyperplane), and how many of each lie within 1.5 r of the origin (the region the expansion's
inner polytope must match before its nearest facet is certified). Then the same for the
zonotope of ``linf`` on the 4 x 8 grasp, whose facets are enumerated directly: every
hyperplane spanned by d - 1 wrenches, with h(±normal) = sum of max(0, ±normal·w_i). Last, the
set of ``hybrid`` (per contact) on that grasp, the Minkowski sum of the contacts' conv({0} ∪
W_c): Qhull on the sums of one point per contact (9⁴ = 6561 points, about 10 s).
"""

from __future__ import annotations

import itertools

import numpy as np
from scipy.spatial import ConvexHull

from bench_grasps import fibonacci_grasp


def distinct(equations: np.ndarray) -> int:
    return len({tuple(row) for row in np.round(equations, 7)})


def main() -> None:
    print("grasp    points  simplicial  hyperplanes  within 1.5r: simplicial  hyperplanes")
    for m, edges in [(4, 8), (4, 16), (10, 8), (20, 16)]:
        w = fibonacci_grasp(m, edges).unisense
        eq = ConvexHull(w).equations
        offsets = -eq[:, -1]
        near = eq[offsets < 1.5 * offsets.min()]
        print(
            f"{m:2d} x {edges:2d}  {len(w):6d}  {len(eq):10d}  {distinct(eq):11d}"
            f"  {len(near):22d}  {distinct(near):11d}"
        )


def zonotope_facets(w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Outer unit normals and offsets of the facets of sum_i [0, w_i] (with repeats)."""
    n, d = w.shape
    subsets = np.array(list(itertools.combinations(range(n), d - 1)))
    _, sing, vt = np.linalg.svd(w[subsets])
    nu = vt[sing[:, -1] > 1e-9 * sing[:, 0], -1, :]
    proj = nu @ w.T
    offsets = np.concatenate([np.maximum(proj, 0).sum(1), np.maximum(-proj, 0).sum(1)])
    return np.concatenate([nu, -nu]), offsets


def near_counts(normals: np.ndarray, offsets: np.ndarray) -> str:
    r = offsets.min()
    return "  ".join(
        f"{distinct(normals[offsets < f * r]):7d}" for f in (1.01, 1.05, 1.1, 1.25, 1.5)
    )


def main_linf() -> None:
    print("\nfacets within 1.01 / 1.05 / 1.1 / 1.25 / 1.5 r (distinct hyperplanes), 4 x 8")
    w = fibonacci_grasp(4, 8).unisense
    eq = ConvexHull(w).equations
    print(f"l1   (hull, {distinct(eq)} facets):      {near_counts(eq[:, :-1], -eq[:, -1])}")
    normals, offsets = zonotope_facets(w)
    print(f"linf (zonotope, {distinct(normals)} facets): {near_counts(normals, offsets)}")


def main_hybrid() -> None:
    ws = fibonacci_grasp(4, 8)
    contact = np.asarray(ws.contact)
    summands = [
        np.vstack([np.zeros(ws.dim), ws.unisense[contact == c]]) for c in np.unique(contact)
    ]
    sums = np.array([np.sum(p, axis=0) for p in itertools.product(*summands)])
    eq = ConvexHull(sums).equations
    print(
        f"hybrid (Minkowski sum, {len(eq)} simplicial, {distinct(eq)} facets): "
        f"{near_counts(eq[:, :-1], -eq[:, -1])}"
    )


if __name__ == "__main__":
    main()
    main_linf()
    main_hybrid()
