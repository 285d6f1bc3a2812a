"""Closure test on random Coulomb grasps, closed and open ones timed apart (a script, not a test).

Usage::

    python benches/closure_random.py

Grasps: m = 3, 4, 6, 10 contacts (mu = 0.5, 8-edge cones) at uniform random points of the unit
sphere with inward normals, 2000 per m. Prints the mean time of one ``gc.closure`` call over
the closure grasps and over the others (best of 5 passes).
"""

from __future__ import annotations

import time

import numpy as np

import graspcore as gc


def random_grasps(m: int, count: int, rng: np.random.Generator) -> list[gc.WrenchSystem]:
    out = []
    for _ in range(count):
        p = rng.normal(size=(m, 3))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        out.append(gc.contact_wrenches(p, -p, model="friction", mu=0.5, edges=8))
    return out


def mean_call_us(group: list[gc.WrenchSystem], passes: int = 5) -> float:
    best = float("inf")
    for _ in range(passes):
        start = time.perf_counter()
        for ws in group:
            gc.closure(ws)
        best = min(best, (time.perf_counter() - start) / len(group))
    return best * 1e6


def main() -> None:
    rng = np.random.default_rng(1)
    print("contacts  closure grasps  closed (us)  open (us)")
    for m in (3, 4, 6, 10):
        grasps = random_grasps(m, 2000, rng)
        closed = [ws for ws in grasps if gc.closure(ws).closed]
        opened = [ws for ws in grasps if not gc.closure(ws).closed]
        times = f"{mean_call_us(closed):11.2f}  {mean_call_us(opened):9.2f}"
        print(f"{m:8d}  {len(closed):14d}  {times}")


if __name__ == "__main__":
    main()
