"""Batch scoring throughput and memory (issue 3 targets), as a script, not a test.

Usage::

    python benches/batch_throughput.py            # 100 000 grasps of 4 x 8, 1 and 2 workers
    python benches/batch_throughput.py --repeat 5 # the best of 5 runs each (default 3)
    python benches/batch_throughput.py --memory   # peak RSS of a 1 000 000-grasp batch

Grasps: 4 Coulomb contacts (mu = 0.5, 8-edge cones) at random points of the unit sphere with
inward normals, torques about the centre: about 75 % are force closure.
"""

from __future__ import annotations

import argparse
import resource
import time

import numpy as np

import graspcore as gc


def random_grasps(count: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(count, 4, 3))
    p /= np.linalg.norm(p, axis=2, keepdims=True)
    one = gc.contact_wrenches(p[0], -p[0], model="friction", mu=0.5, edges=8)
    out = np.empty((count, one.unisense.shape[0], 6))
    for i in range(count):  # wrench construction is not what is measured
        out[i] = gc.contact_wrenches(p[i], -p[i], model="friction", mu=0.5, edges=8).unisense
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=100_000)
    ap.add_argument("--memory", action="store_true")
    ap.add_argument("--repeat", type=int, default=3, help="runs per worker count; best shown")
    args = ap.parse_args()
    if args.memory:
        base = random_grasps(10_000)
        arr = np.concatenate([base] * 100)  # 1 000 000 grasps, 1.5 GB of input
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        t = time.perf_counter()
        v = gc.quality_batch(arr, "l1")
        after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        print(
            f"1e6 grasps: {time.perf_counter() - t:.1f} s, peak RSS {before:.0f} MB -> "
            f"{after:.0f} MB (+{after - before:.0f} MB above the input), "
            f"closed {int((v > 0).sum())}"
        )
        return
    arr = random_grasps(args.count)
    best = {}
    for workers in (1, 2):
        gc.quality_batch(arr[:1000], "l1", workers=workers)
        times = []
        for _ in range(args.repeat):
            t = time.perf_counter()
            v = gc.quality_batch(arr, "l1", workers=workers)
            times.append(time.perf_counter() - t)
        best[workers] = dt = min(times)
        print(
            f"l1, {args.count} grasps of 4x8, workers={workers}: {dt:.2f} s "
            f"({args.count / dt:,.0f} grasps/s; runs {', '.join(f'{x:.2f}' for x in times)}), "
            f"closed {int((v > 0).sum())}"
        )
    print(f"speed-up from 1 to 2 workers (best runs): {best[1] / best[2]:.2f}x")


if __name__ == "__main__":
    main()
