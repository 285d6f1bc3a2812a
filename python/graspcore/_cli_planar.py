"""``graspcore planar``: the optimal three-finger grasp of a polygon (section 6)."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from . import _planar_examples
from .planar import optimal_three_finger, read_polygon

__all__ = ["add_parser", "run"]


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Adds the ``planar`` sub-command to an ``argparse`` sub-parser collection."""
    p = subparsers.add_parser(
        "planar",
        help="optimal frictionless three-finger grasp of a polygon",
        description=(
            "Optimal frictionless three-finger grasp of a simple polygon (Mishra, section 6). "
            "The polygon file has one vertex 'x y' per line (whitespace or comma separated, "
            "'#' comments). Examples: " + ", ".join(_planar_examples.names())
        ),
    )
    p.add_argument("polygon", nargs="?", help="polygon file")
    p.add_argument("--example", metavar="NAME", help="use an embedded example polygon")
    p.add_argument("--metric", choices=["l1", "linf"], default="l1")
    p.add_argument(
        "--method", choices=["sweep", "arrangement", "brute", "circular"], default="sweep"
    )
    p.add_argument("--all", action="store_true", help="list every optimal grasp")
    p.add_argument("--plot", metavar="OUT.png", help="save a plot of the grasp")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)
    return p


def _describe(g: Any) -> dict[str, Any]:
    if g.edges is None:
        return {"rho": 0.0, "edges": None}
    return {
        "rho": g.rho,
        "alpha_max": g.alpha_max,
        "edges": list(g.edges),
        "contacts": g.contacts.tolist(),
        "normals": g.normals.tolist(),
        "center": g.center.tolist(),
    }


def run(args: argparse.Namespace) -> int:
    """Runs the sub-command; returns the exit status (0, or 2 on bad input)."""
    if (args.polygon is None) == (args.example is None):
        print(
            "graspcore: error: polygon: give a polygon file or --example NAME (not both)",
            file=sys.stderr,
        )
        return 2
    try:
        poly = (
            _planar_examples.example(args.example)
            if args.example is not None
            else read_polygon(args.polygon)
        )
        res = optimal_three_finger(
            poly, metric=args.metric, method=args.method, all_optimal=args.all
        )
    except ValueError as exc:
        print(f"graspcore: error: {exc}", file=sys.stderr)
        return 2
    grasps = res if isinstance(res, list) else [res]
    if args.json:
        print(json.dumps([_describe(g) for g in grasps] if args.all else _describe(grasps[0])))
    else:
        if not grasps or grasps[0].edges is None:
            print("no frictionless three-finger force closure (rho = 0)")
        for g in grasps:
            if g.edges is not None:
                d = _describe(g)
                print(f"rho = {g.rho:.12g}  edges = {d['edges']}  center = {d['center']}")
                for e, c, n in zip(d["edges"], d["contacts"], d["normals"]):
                    print(f"  edge {e:>4}: contact {c}  normal {n}")
    if args.plot:
        from .plot import plot_planar_grasp

        best = grasps[0] if grasps else optimal_three_finger(poly, metric=args.metric)
        try:
            plot_planar_grasp(poly, best, args.plot)
        except (OSError, ValueError) as exc:  # a directory that is not there, a bad format
            print(f"graspcore: error: --plot: cannot write {args.plot}: {exc}", file=sys.stderr)
            return 2
        print(f"plot written to {args.plot}")
    return 0
