"""``graspcore synth``: a closure grasp (Theorem 2.1) or the best m-finger grasp among sampled
candidates (7.2) of a mesh file or an embedded object."""

from __future__ import annotations

import argparse
import time

import numpy as np

from . import examples, synthesis
from ._validate import GraspError, cli_count, renamed
from .objects import Object
from .quality import METRICS


def add_parser(sub) -> argparse.ArgumentParser:
    p = sub.add_parser(
        "synth",
        help="synthesise a grasp on a mesh (OBJ file) or an embedded object",
        description="Without --fingers: a force-closure grasp with at most 12 frictionless "
        "contacts (or fewer with --model friction), or the proof that none exists. With "
        "--fingers m: the best m-contact grasp among --candidates sampled contacts. Embedded "
        "objects: " + ", ".join(examples.names()),
    )
    p.add_argument("mesh", nargs="?", help="a Wavefront OBJ file")
    p.add_argument("--example", help="an embedded object instead of a file")
    p.add_argument("--pieces", default="single", choices=("single", "union", "hull"))
    p.add_argument("--fingers", type=cli_count(1), default=None)
    p.add_argument("--metric", default="l1", choices=METRICS)
    p.add_argument("--method", default="greedy", choices=("greedy", "exhaustive", "kmy"))
    p.add_argument("--model", default="frictionless", choices=("frictionless", "friction"))
    p.add_argument("--mu", type=float, default=0.5)
    p.add_argument("--candidates", type=cli_count(1), default=None)
    p.add_argument("--seed", type=cli_count(0), default=0)
    return p


def run(args: argparse.Namespace) -> int:
    if (args.mesh is None) == (args.example is None):
        raise GraspError("mesh: give either a mesh file or --example NAME")
    if args.example is None:
        obj = Object.from_obj(args.mesh, pieces=args.pieces)
    else:
        try:
            obj = examples.object(args.example)
        except ValueError as exc:  # the object's name is the option --example here
            raise renamed(exc, "name", "--example") from None
        if args.pieces != "single":  # --pieces was ignored for embedded objects
            obj = Object(obj.vertices, obj.faces, pieces=args.pieces)
    name = args.example or args.mesh
    print(f"object: {name}: {obj!r}, centre of mass {np.round(obj.center_of_mass, 5)}")
    start = time.perf_counter()
    if args.fingers is None:
        g = synthesis.closure_grasp(
            obj,
            model=args.model,
            mu=args.mu,
            seed=args.seed,
            candidates=args.candidates or 2000,
        )
        took = time.perf_counter() - start
        if not g.closed:
            twist = np.array2string(g.escape_twist, precision=4, suppress_small=True)
            print(f"no closure grasp ({args.model}); escape twist {twist} ({1e3 * took:.1f} ms)")
            return 1
        print(f"closure grasp: {g.fingers} {args.model} contacts ({1e3 * took:.1f} ms)")
        contacts, normals = g.contacts, g.normals
    else:
        try:
            g = synthesis.optimal_grasp(
                obj,
                args.fingers,
                metric=args.metric,
                method=args.method,
                model=args.model,
                mu=args.mu,
                seed=args.seed,
                candidates=args.candidates or 200,
            )
        except ValueError as exc:  # the finger count is the option --fingers here
            raise renamed(exc, "fingers", "--fingers") from None
        took = time.perf_counter() - start
        print(
            f"best {g.fingers}-finger grasp ({args.method}, {args.model}): "
            f"{args.metric} = {g.value:.6g} ({1e3 * took:.1f} ms)"
        )
        contacts, normals = g.contacts, g.normals
    for i, (p, n) in enumerate(zip(contacts, normals), 1):
        pt = ", ".join(f"{x:+.4f}" for x in p)
        nv = ", ".join(f"{x:+.3f}" for x in n)
        print(f"  {i:2d}. point ({pt})  inward normal ({nv})")
    return 0
