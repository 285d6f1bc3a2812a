"""Batch scoring throughput and memory (issue 3 targets), as a script, not a test.

Usage::

    python benches/batch_throughput.py            # 100 000 grasps of 4 x 8, 1 and 2 workers
    python benches/batch_throughput.py --repeat 5 # the best of 5 runs each (default 3)
    python benches/batch_throughput.py --memory   # peak RSS of a 1 000 000-grasp batch
    python benches/batch_throughput.py --closure  # building the wrenches, and closure_batch
    python benches/batch_throughput.py --systems  # the same grasps as a list of WrenchSystem
    python benches/batch_throughput.py --targets  # in other balls, about offsets and tasks

Grasps: 4 Coulomb contacts (mu = 0.5, 8-edge cones) at random points of the unit sphere with
inward normals, torques about the centre: about 75 % are force closure. ``--closure`` also
takes ``graspcore demo``'s candidates on the embedded box (about 30 % closure).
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
    return gc.contact_wrenches_batch(p, -p, model="friction", mu=0.5, edges=8)[0]


def best_of(repeat: int, run) -> tuple[float, list[float]]:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        run()
        times.append(time.perf_counter() - t)
    return min(times), times


def closure_throughput(count: int, repeat: int) -> None:
    box = gc.examples.primitive("box")
    pts, nrm = box.sample_surface(4 * count, seed=0)
    kw = dict(
        model="friction",
        mu=0.5,
        edges=8,
        center=box.center_of_mass,
        torque_scale=box.characteristic_length,
    )
    shape = (count, 4, 3)
    dt, _ = best_of(
        repeat, lambda: gc.contact_wrenches_batch(*(a.reshape(shape) for a in (pts, nrm)), **kw)
    )
    print(
        f"contact_wrenches_batch, {count} box grasps: {dt:.3f} s "
        f"({1e6 * dt / count:.1f} us a grasp)"
    )
    loop = min(count, 10_000)
    dt, _ = best_of(
        1,
        lambda: [
            gc.contact_wrenches(pts[4 * b : 4 * b + 4], nrm[4 * b : 4 * b + 4], **kw)
            for b in range(loop)
        ],
    )
    print(f"contact_wrenches in a loop, {loop} grasps: {1e6 * dt / loop:.1f} us a grasp")
    boxes = gc.contact_wrenches_batch(pts.reshape(shape), nrm.reshape(shape), **kw)[0]
    for name, arr in [("box", boxes), ("sphere", random_grasps(count))]:
        for workers in (1, 2):
            dt, times = best_of(repeat, lambda a=arr, w=workers: gc.closure_batch(a, workers=w))
            closed = gc.closure_batch(arr).mean()
            print(
                f"closure_batch, {count} {name} grasps ({100 * closed:.0f} % closure), "
                f"workers={workers}: {dt:.3f} s (runs {', '.join(f'{x:.3f}' for x in times)})"
            )


def systems_throughput(count: int, repeat: int) -> None:
    """The same grasps as a (B, n, d) array and as a list of WrenchSystem (with their contact
    labels), one worker, under l1 and hybrid."""
    arr = random_grasps(count)
    labels = np.repeat(np.arange(4), 8)  # contact_wrenches_batch's contact of 4 x 8 grasps
    systems = [gc.WrenchSystem(w, contact=labels) for w in arr]
    for metric, n in (("l1", count), ("hybrid", max(1, count // 10))):
        groups = labels if metric == "hybrid" else None
        for name, batch, kw in (
            ("array", arr[:n], dict(groups=groups)),
            ("list of WrenchSystem", systems[:n], {}),
        ):
            dt, _ = best_of(
                repeat, lambda b=batch, k=kw, m=metric: gc.quality_batch(b, m, workers=1, **k)
            )
            print(
                f"{metric}, {n} grasps of 4x8 as {name}, workers=1: {1e6 * dt / n:.1f} us a grasp"
            )


def targets_throughput(count: int, repeat: int) -> None:
    """l1 of the same grasps, one worker, in the balls and about the task sets a batch takes."""
    arr = random_grasps(count)
    rng = np.random.default_rng(1)
    m = rng.normal(size=(6, 6))
    gravity = [0.0, 0.0, -0.1, 0.0, 0.0, 0.0]
    for name, kw in (
        ("the Euclidean ball", {}),
        ("a diagonal ellipsoid", dict(ball=np.diag([1.0, 1, 1, 2, 2, 2]))),
        ("a full ellipsoid", dict(ball=m @ m.T / 6 + 0.1 * np.eye(6))),
        ("the box", dict(ball="box")),
        ("the force section", dict(ball="force")),
        ("the torque section", dict(ball="torque")),
        ("an offset (gravity)", dict(offset=gravity)),
        ("gravity in the force section", dict(offset=gravity, ball="force")),
        ("a task of two wrenches", dict(task=[gravity, [0.0, 0.05, 0, 0, 0, 0]])),
    ):
        dt, _ = best_of(repeat, lambda k=kw: gc.quality_batch(arr, "l1", workers=1, **k))
        print(f"l1, {count} grasps of 4x8, {name}, workers=1: {1e6 * dt / count:.1f} us a grasp")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=100_000)
    ap.add_argument("--memory", action="store_true")
    ap.add_argument("--closure", action="store_true")
    ap.add_argument("--systems", action="store_true")
    ap.add_argument("--targets", action="store_true")
    ap.add_argument("--repeat", type=int, default=3, help="runs per worker count; best shown")
    args = ap.parse_args()
    if args.closure:
        closure_throughput(args.count, args.repeat)
        return
    if args.systems:
        systems_throughput(args.count, args.repeat)
        return
    if args.targets:
        targets_throughput(args.count, args.repeat)
        return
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
