"""Exact soft-finger cones on parallel-jaw candidates of real objects (a script, not a test).

Usage::

    python benches/antipodal_exact_cones.py
    python benches/antipodal_exact_cones.py --gravity 0.1  # holding the weight 0.1 as well
    python benches/antipodal_exact_cones.py --ball force --count 100 --objects box

Candidates: 400 ``antipodal_pairs`` (seed 3) of the embedded box and of the meshes
``random_501``, ``random_503`` and ``duck_vhacd`` in ``tests/data``, scored by
``exact_cone_quality_batch`` on one worker (mu = 0.5, torsion 0.2 of the object's
characteristic length, torques about its centre of mass over that length). Prints the time a
grasp, the closure rate, how many brackets are wider than 1e-9 of their value (small radii:
the engine's brackets close to about 1e-10 of the set's scale) and the widest.
On the box every pair is a pinch along a jaw line that misses the centre of mass. With
``--gravity g`` each grasp must also hold the object's weight, the wrench ``(0, 0, -g)`` at its
centre of mass (``offset``), and ``closed`` is measured as well. ``--ball`` measures in another
ball (``force``, ``torque``, ``box``, ``cross``), ``--count`` takes fewer pairs and
``--objects`` some of the objects (comma-separated names).
"""

from __future__ import annotations

import argparse
import pathlib
import time
import warnings

import numpy as np

import graspcore as gc

DATA = pathlib.Path(__file__).parents[1] / "tests" / "data"


def objects(names: list[str]) -> list[tuple[str, gc.Object]]:
    return [
        (
            name,
            gc.examples.object("box")
            if name == "box"
            else gc.Object.from_obj(DATA / f"{name}.obj", pieces="union"),
        )
        for name in names
    ]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--gravity", type=float, default=None, help="the weight each grasp holds")
    ap.add_argument("--ball", default=None, help="force, torque, box or cross")
    ap.add_argument("--count", type=int, default=400, help="pairs per object")
    ap.add_argument("--objects", default="box,random_501,random_503,duck_vhacd")
    args = ap.parse_args()
    warnings.simplefilter("ignore", gc.InexactWarning)
    for name, obj in objects(args.objects.split(",")):
        p, n = obj.antipodal_pairs(args.count, seed=3)
        length = obj.characteristic_length
        kw = dict(mu=0.5, torsion=0.2 * length, center=obj.center_of_mass, torque_scale=length)
        if args.gravity is not None:
            kw["offset"] = [0.0, 0.0, -args.gravity, 0.0, 0.0, 0.0]
        if args.ball is not None:
            kw["ball"] = args.ball
        start = time.perf_counter()
        values = gc.exact_cone_quality_batch(p, n, workers=1, **kw)
        per_grasp = (time.perf_counter() - start) / len(p)
        alone = [gc.exact_cone_quality(*g, **kw) for g in zip(p, n)]
        brackets = np.array([q.bounds for q in alone])
        width = brackets[:, 1] - brackets[:, 0]
        relative = width / np.maximum(brackets[:, 1], np.finfo(float).tiny)
        print(
            f"{name}: {len(p)} pairs, {1e3 * per_grasp:.2f} ms a grasp, "
            f"{100 * np.mean(values > 0):.0f} % closure, {np.sum(relative > 1e-9)} brackets "
            f"wider than 1e-9 of their value ({np.sum(relative > 1e-6)} than 1e-6), the widest "
            f"{width.max():.1e} ({relative.max():.1e} of its value)"
            + (f"; {sum(q.closed for q in alone)} force closure" if "offset" in kw else "")
        )


if __name__ == "__main__":
    main()
