"""Exact soft-finger cones on parallel-jaw candidates of real objects (a script, not a test).

Usage::

    python benches/antipodal_exact_cones.py
    python benches/antipodal_exact_cones.py --gravity 0.1  # holding the weight 0.1 as well

Candidates: 400 ``antipodal_pairs`` (seed 3) of the embedded box and of the meshes
``random_501``, ``random_503`` and ``duck_vhacd`` in ``tests/data``, scored by
``exact_cone_quality_batch`` on one worker (mu = 0.5, torsion 0.2 of the object's
characteristic length, torques about its centre of mass over that length). Prints the time a
grasp, the closure rate, how many brackets are wider than 1e-9 of their value (small radii:
the engine's brackets close to about 1e-10 of the set's scale) and the widest.
On the box every pair is a pinch along a jaw line that misses the centre of mass. With
``--gravity g`` each grasp must also hold the object's weight, the wrench ``(0, 0, -g)`` at its
centre of mass (``offset``), and ``closed`` is measured as well.
"""

from __future__ import annotations

import argparse
import pathlib
import time
import warnings

import numpy as np

import graspcore as gc

DATA = pathlib.Path(__file__).parents[1] / "tests" / "data"


def objects() -> list[tuple[str, gc.Object]]:
    meshes = ("random_501", "random_503", "duck_vhacd")
    return [("box", gc.examples.object("box"))] + [
        (name, gc.Object.from_obj(DATA / f"{name}.obj", pieces="union")) for name in meshes
    ]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--gravity", type=float, default=None, help="the weight each grasp holds")
    args = ap.parse_args()
    warnings.simplefilter("ignore", gc.InexactWarning)
    for name, obj in objects():
        p, n = obj.antipodal_pairs(400, seed=3)
        length = obj.characteristic_length
        kw = dict(mu=0.5, torsion=0.2 * length, center=obj.center_of_mass, torque_scale=length)
        if args.gravity is not None:
            kw["offset"] = [0.0, 0.0, -args.gravity, 0.0, 0.0, 0.0]
        start = time.perf_counter()
        values = gc.exact_cone_quality_batch(p, n, workers=1, **kw)
        per_grasp = (time.perf_counter() - start) / len(p)
        alone = [gc.exact_cone_quality(*g, **kw) for g in zip(p, n)]
        brackets = np.array([q.bounds for q in alone])
        width = brackets[:, 1] - brackets[:, 0]
        wide = np.sum(width > 1e-9 * brackets[:, 1])
        print(
            f"{name}: {len(p)} pairs, {1e3 * per_grasp:.2f} ms a grasp, "
            f"{100 * np.mean(values > 0):.0f} % closure, {wide} brackets wider than 1e-9 "
            f"of their value, the widest {width.max():.1e}"
            + (f"; {sum(q.closed for q in alone)} force closure" if "offset" in kw else "")
        )


if __name__ == "__main__":
    main()
