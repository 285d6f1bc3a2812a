"""The ``graspcore`` command line: ``graspcore demo`` scores sampled grasps on an embedded
object; ``graspcore --help`` lists every command."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence

import numpy as np

from . import __version__, _cli_planar, _cli_synth, examples
from .closure import closure
from .quality import quality_batch
from .wrench import contact_wrenches


def _demo(args: argparse.Namespace) -> int:
    obj = examples.primitive(args.object)
    rng = np.random.default_rng(args.seed)
    m = args.fingers
    pts, nrm = obj.sample_surface(args.grasps * m, seed=args.seed)
    pts = pts.reshape(args.grasps, m, 3)
    nrm = nrm.reshape(args.grasps, m, 3)
    del rng
    start = time.perf_counter()
    systems = [
        contact_wrenches(
            p,
            n,
            model="friction",
            mu=args.mu,
            edges=args.edges,
            center=obj.center_of_mass,
            torque_scale=obj.characteristic_length,
        )
        for p, n in zip(pts, nrm)
    ]
    built = time.perf_counter()
    closed = np.array([closure(ws).closed for ws in systems])
    closed_t = time.perf_counter()
    values = quality_batch(systems, "l1", workers=args.workers)
    end = time.perf_counter()
    print(f"graspcore {__version__} demo")
    print(
        f"object: {obj.name} {obj.kind} size {obj.size}; {args.grasps} candidate grasps of "
        f"{m} Coulomb contacts (mu={args.mu}, {args.edges}-edge cones)"
    )
    print(
        f"force closure: {int(closed.sum())} of {args.grasps} "
        f"({100.0 * closed.mean():.1f}%); l1 quality > 0: {int((values > 0).sum())}"
    )
    print(
        f"time: wrenches {1e3 * (built - start):.1f} ms, closure {1e3 * (closed_t - built):.1f} ms"
        f", l1 quality {1e3 * (end - closed_t):.1f} ms "
        f"({1e6 * (end - closed_t) / max(1, args.grasps):.1f} us/grasp)"
    )
    order = np.argsort(-values, kind="stable")[: args.top]
    print(
        f"best {len(order)} grasps (l1 = Ferrari-Canny epsilon, torque scale "
        f"{obj.characteristic_length:.4f} m):"
    )
    for rank, i in enumerate(order, 1):
        contacts = "  ".join("(" + ", ".join(f"{x:+.3f}" for x in p) + ")" for p in pts[i])
        print(f"  {rank}. grasp {i:4d}  l1 = {values[i]:.5f}  contacts {contacts}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="graspcore", description="Exact, fast grasp analysis (closure and grasp metrics)."
    )
    parser.add_argument("--version", action="version", version=f"graspcore {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="score sampled grasps on an embedded object")
    demo.add_argument("--object", default="box", choices=examples.primitive_names())
    demo.add_argument("--grasps", type=int, default=2000, help="candidate grasps (default 2000)")
    demo.add_argument("--fingers", type=int, default=4, help="contacts per grasp (default 4)")
    demo.add_argument("--mu", type=float, default=0.5, help="friction coefficient")
    demo.add_argument("--edges", type=int, default=8, help="friction-cone edges")
    demo.add_argument("--top", type=int, default=5, help="how many best grasps to print")
    demo.add_argument("--seed", type=int, default=0)
    demo.add_argument("--workers", type=int, default=None)
    demo.set_defaults(run=_demo)
    _cli_planar.add_parser(sub).set_defaults(run=_cli_planar.run)
    _cli_synth.add_parser(sub).set_defaults(run=_cli_synth.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args))
    except ValueError as exc:
        print(f"graspcore: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
