"""What measuring small radii again costs, as a script, not a test.

Usage::

    python benches/thin_sets.py            # 20 grasps of 4 x 8, 10 of 10 x 8, 6 of 20 x 16
    python benches/thin_sets.py --scale 2  # twice as many of each

Grasps: Coulomb contacts (8- or 16-edge cones) at random points of the unit sphere with
inward normals and a random torque origin, mu bisected until the ``l1`` radius is 1e-9.5 to
1e-7 of the largest wrench norm: thin sets, whose ``l1`` (and mostly ``linf``) radii are
measured again in double-double, and so are their ``hybrid`` (per contact) radii. Each grasp
is timed as the mean of three warm calls.
"""

from __future__ import annotations

import argparse
import pathlib
import sys
import time
import warnings

import numpy as np

import graspcore as gc

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests"))
from oracles import near_closure_boundary  # noqa: E402


def thin_grasps(rng: np.random.Generator, m: int, edges: int, count: int) -> list:
    found = []
    while len(found) < count:
        ws = near_closure_boundary(rng, m, edges)
        if ws is None:
            continue
        if 0 < gc.quality(ws).value <= 1e-6 * np.linalg.norm(ws.unisense, axis=1).max():
            found.append(ws)
    return found


def mean_time(ws, metric: str) -> float:
    gc.quality(ws, metric)
    t = time.perf_counter()
    for _ in range(3):
        gc.quality(ws, metric)
    return (time.perf_counter() - t) / 3


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scale", type=int, default=1)
    args = ap.parse_args()
    warnings.simplefilter("ignore", gc.InexactWarning)
    rng = np.random.default_rng(1)
    for m, edges, count in [(4, 8, 20), (10, 8, 10), (20, 16, 6)]:
        grasps = thin_grasps(rng, m, edges, count * args.scale)
        for metric in ("l1", "linf", "hybrid"):
            ms = 1e3 * np.array([mean_time(ws, metric) for ws in grasps])
            print(
                f"{m} x {edges}, {len(grasps)} thin grasps, {metric}: "
                f"median {np.median(ms):.2f} ms, max {ms.max():.2f} ms"
            )


if __name__ == "__main__":
    main()
