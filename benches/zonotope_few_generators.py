"""Where ``auto`` enumerates a zonotope (``linf``) instead of expanding it (a script, not a test).

Usage::

    python benches/zonotope_few_generators.py

For each dimension d and generator count n: two random Gaussian sets of n unisense wrenches
in R^d (a few more than d, so that most are closure; for d = 11, n = 12 the simplex
[I; -1/sqrt(11)]), timed with ``method="expand"`` and ``method="brute"`` (the enumeration, on
every core). Prints the enumeration's steps ``C(n, d - 1)·(2n + d²)``, the slower run of each
method, whether the expansion stopped short (warned) or missed the enumeration's value, and
which engine ``auto`` picks (by its result on the last set; ``?`` when both agree to the bit).
"""

from __future__ import annotations

import time
import warnings
from math import comb

import numpy as np

import graspcore as gc

CASES = [(6, 14), (7, 20), (8, 16), (8, 20), (8, 24), (9, 17), (9, 22), (10, 18), (10, 20)]
CASES += [(11, 12), (11, 19), (12, 20)]


def slowest(run, count: int = 2) -> tuple[float, object]:
    worst, out = 0.0, None
    for _ in range(count):
        start = time.perf_counter()
        out = run()
        worst = max(worst, time.perf_counter() - start)
    return worst, out


def main() -> None:
    rng = np.random.default_rng(1)
    for d, n in CASES:
        times = {"expand": 0.0, "brute": 0.0}
        warned = missed = 0
        for _ in range(2):
            ws = gc.WrenchSystem(rng.normal(size=(n, d)))
            if (d, n) == (11, 12):
                ws = gc.WrenchSystem(np.vstack([np.eye(d), -np.ones(d) / np.sqrt(d)]))
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always", gc.InexactWarning)
                t, q = slowest(lambda ws=ws: gc.quality(ws, "linf", method="expand"), 1)
            times["expand"] = max(times["expand"], t)
            t, b = slowest(lambda ws=ws: gc.quality(ws, "linf", method="brute"))
            times["brute"] = max(times["brute"], t)
            warned += bool(caught)
            missed += abs(q.value - b.value) > 1e-9 * b.value
        work = comb(n, d - 1) * (2 * n + d * d)
        auto = gc.quality(ws, "linf")
        picks = {(True, False): "brute", (False, True): "expand"}.get((auto == b, auto == q), "?")
        print(
            f"d={d:2d} n={n:2d}: {work:.1e} steps; expand {1e3 * times['expand']:8.1f} ms, "
            f"brute {1e3 * times['brute']:7.1f} ms; expansion warned {warned}/2, missed "
            f"{missed}/2; auto picks {picks}"
        )


if __name__ == "__main__":
    main()
