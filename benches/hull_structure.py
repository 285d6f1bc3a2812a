"""How many facets the hulls of the benchmark grasps have (a script, not a test).

Usage::

    python benches/hull_structure.py

For the Fibonacci grasps of the benchmarks: Qhull's simplicial facets of conv(W), how many
distinct hyperplanes they lie on (a non-simplicial complex would have one facet per
hyperplane), and how many of each lie within 1.5 r of the origin (the region the expansion's
inner polytope must match before its nearest facet is certified).
"""

from __future__ import annotations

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


if __name__ == "__main__":
    main()
