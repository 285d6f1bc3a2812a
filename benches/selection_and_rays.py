"""Ray shooting against scipy's linprog, and the Q.S.T. selection methods side by side.

Usage: ``python benches/selection_and_rays.py`` (prints a Markdown table for BENCHMARKS.md).
"""

from __future__ import annotations

import pathlib
import sys
import time

import numpy as np

import graspcore as gc

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))
from oracles import linprog_ray  # noqa: E402


def best_of(f, repeat: int = 5, number: int = 20) -> float:
    f()
    t = []
    for _ in range(repeat):
        s = time.perf_counter()
        for _ in range(number):
            f()
        t.append((time.perf_counter() - s) / number)
    return min(t)


def main() -> None:
    rng = np.random.default_rng(0)
    print("| ray shooting | graspcore | scipy linprog | ratio |")
    print("|---|---|---|---|")
    for n, d in [(32, 6), (320, 6), (10_000, 6)]:
        pts = rng.normal(size=(n, d))
        b = rng.normal(size=d)
        g = best_of(lambda pts=pts, b=b: gc.ray_shoot(pts, b), number=50 if n < 1000 else 5)
        s = best_of(lambda pts=pts, b=b: linprog_ray(pts, b), number=5 if n < 1000 else 1, repeat=3)
        print(f"| n = {n}, d = {d} | {g * 1e6:.1f} µs | {s * 1e6:.0f} µs | {s / g:.0f}× |")
    print()
    print("| selection | d | n | m | radius ratio r(Y)/r(X) | guaranteed | time |")
    print("|---|---|---|---|---|---|---|")
    for d, n, m, methods in [
        (3, 16, 6, ("exhaustive", "greedy", "bkp")),
        (3, 400, 72, ("kmy", "greedy")),
        (6, 400, 12, ("greedy", "bkp")),
        (6, 5000, 2304, ("kmy", "greedy")),
    ]:
        pts = rng.normal(size=(n, d))
        for method in methods:
            sel = gc.qst.select(pts, m, method=method)
            t = best_of(
                lambda pts=pts, m=m, method=method: gc.qst.select(pts, m, method=method),
                repeat=3,
                number=1,
            )
            print(
                f"| {method} | {d} | {n} | {m} | {sel.ratio:.3f} ({len(sel.indices)} points) "
                f"| {sel.bound:.3g} | {t * 1e3:.1f} ms |"
            )


if __name__ == "__main__":
    main()
