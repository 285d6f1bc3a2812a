"""The ``graspcore`` command line: ``graspcore demo`` scores sampled grasps on an embedded
object; ``graspcore --help`` lists every command."""

from __future__ import annotations

import argparse
import os
import sys
import time
import warnings
from collections.abc import Sequence

import numpy as np

import graspcore as gc

from . import __version__, _cli_planar, _cli_synth, examples
from ._validate import MAX_SAMPLES, GraspError, cli_count, cli_vector, text_lines
from .closure import closure_batch
from .quality import quality_batch
from .wrench import contact_wrenches_batch


def _progress(count: int) -> bool:
    """Long runs show a progress bar when tqdm is installed (the 'progress' extra)."""
    if count < 20_000:
        return False
    try:
        import tqdm  # noqa: F401
    except ImportError:
        return False
    return True


def _demo(args: argparse.Namespace) -> int:
    obj = examples.primitive(args.object)
    rng = np.random.default_rng(args.seed)
    m = args.fingers
    if args.grasps * m > MAX_SAMPLES:  # sample_surface would name its own `n`
        raise GraspError(
            f"--grasps: {args.grasps} grasps of {m} contacts exceed the {MAX_SAMPLES} "
            "surface samples a run may take"
        )
    pts, nrm = obj.sample_surface(args.grasps * m, seed=args.seed)
    pts = pts.reshape(args.grasps, m, 3)
    nrm = nrm.reshape(args.grasps, m, 3)
    del rng
    start = time.perf_counter()
    wrenches, _ = contact_wrenches_batch(
        pts,
        nrm,
        model="friction",
        mu=args.mu,
        edges=args.edges,
        center=obj.center_of_mass,
        torque_scale=obj.characteristic_length,
    )
    built = time.perf_counter()
    closed = closure_batch(wrenches, workers=args.workers)
    closed_t = time.perf_counter()
    values = quality_batch(wrenches, "l1", workers=args.workers, progress=_progress(args.grasps))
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


def _load_rows(path: str) -> np.ndarray:
    """A 2-D float array from a .npy file or a text file (whitespace or commas, '#' comments)."""
    if path.lower().endswith(".npy"):  # x.NPY was read as text
        try:
            rows = np.load(path, allow_pickle=False)
        except OSError as exc:
            raise GraspError(f"file: cannot read {path!r} ({exc.strerror or exc})") from None
        except ValueError:
            raise GraspError(f"file: {path!r} is not a numeric .npy array") from None
        if not (np.issubdtype(rows.dtype, np.integer) or np.issubdtype(rows.dtype, np.floating)):
            # A complex array lost its imaginary part with a numpy warning only.
            raise GraspError(f"file: {path!r} holds {rows.dtype} numbers, not real ones")
        return rows
    lines = [ln.split("#", 1)[0].replace(",", " ").split() for ln in text_lines(path, "file")]
    rows = [ln for ln in lines if ln]
    if not rows:
        raise GraspError(f"file: {path} holds no rows")
    try:
        numbers = [[float(x) for x in r] for r in rows]
    except ValueError:
        raise GraspError(f"file: {path} has a row that is not all numbers") from None
    short = next((i for i, r in enumerate(numbers) if len(r) != len(numbers[0])), None)
    if short is not None:  # numpy's "inhomogeneous shape" was reported as "not all numbers"
        raise GraspError(
            f"file: {path}: row {short + 1} has {len(numbers[short])} numbers, "
            f"row 1 has {len(numbers[0])}"
        )
    return np.array(numbers)


def _exact_cones(args: argparse.Namespace, data: np.ndarray, center: list[float] | None):
    """``--metric exact``: the ``l1`` quality of the contacts' exact (non-linearised) friction
    cones, soft fingers for ``--model soft``."""
    if args.wrenches:
        raise GraspError("metric: 'exact' needs contacts, not wrenches")
    if args.model == "frictionless":
        raise GraspError("metric: 'exact' needs --model friction or soft, not frictionless")
    s = data.shape[1] // 2
    torsion = args.torsion if args.model == "soft" else 0.0
    return gc.exact_cone_quality(
        data[:, :s],
        data[:, s:],
        mu=args.mu,
        torsion=torsion,
        center=center,
        torque_scale=args.torque_scale,
    )


def _score(args: argparse.Namespace) -> int:
    data = _load_rows(args.file)
    center = args.center
    if args.wrenches:
        ws = gc.WrenchSystem(data)
        what = f"{data.shape[0]} unisense wrenches in R^{data.shape[1]}"
    else:
        if data.ndim != 2 or data.shape[1] not in (4, 6):
            raise GraspError(
                "file: contact rows must be 'x y z nx ny nz' (or 'x y nx ny' for planar parts)"
            )
        s = data.shape[1] // 2
        ws = gc.contact_wrenches(
            data[:, :s],
            data[:, s:],
            model=args.model,
            mu=args.mu,
            edges=args.edges,
            torsion=args.torsion,
            center=center,
            torque_scale=args.torque_scale,
        )
        what = f"{data.shape[0]} {args.model} contacts ({len(ws)} wrenches in R^{ws.dim})"
    c = gc.closure(ws)
    metrics = args.metric.split(",")
    results = {m: gc.quality(ws, m) for m in metrics if m != "exact"}
    if "exact" in metrics:
        results["exact"] = _exact_cones(args, data, center)
    if args.json:
        import json

        out = {
            "closed": c.closed,
            "escape_twist": None if c.escape_twist is None else c.escape_twist.tolist(),
        }
        for m, q in results.items():
            out[m] = {
                "value": q.value,
                "signed": q.signed,
                "bounds": list(q.bounds),
                "direction": q.direction.tolist(),
            }
        print(json.dumps(out))
        return 0
    print(f"{what}: force closure {'yes' if c.closed else 'no'}")
    if not c.closed:
        print("  escape twist (omega, v): " + " ".join(f"{x:+.4f}" for x in c.escape_twist))
    for m, q in results.items():
        lo, hi = q.bounds
        bracket = "" if lo == hi else f"  bounds [{lo:.6g}, {hi:.6g}]"
        print(f"  {m:>9} = {q.value:.6g}  (signed {q.signed:+.6g}){bracket}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="graspcore", description="Exact, fast grasp analysis (closure and grasp metrics)."
    )
    parser.add_argument("--version", action="version", version=f"graspcore {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="score sampled grasps on an embedded object")
    demo.add_argument("--object", default="box", choices=examples.primitive_names())
    demo.add_argument(
        "--grasps", type=cli_count(1), default=2000, help="candidate grasps (default 2000)"
    )
    demo.add_argument(
        "--fingers", type=cli_count(1), default=4, help="contacts per grasp (default 4)"
    )
    demo.add_argument("--mu", type=float, default=0.5, help="friction coefficient")
    demo.add_argument("--edges", type=cli_count(1), default=8, help="friction-cone edges")
    demo.add_argument("--top", type=cli_count(0), default=5, help="how many best grasps to print")
    demo.add_argument("--seed", type=cli_count(0), default=0)
    demo.add_argument("--workers", type=int, default=None)
    demo.set_defaults(run=_demo)
    score = sub.add_parser(
        "score",
        help="closure and quality of one grasp from a file",
        description=(
            "Score one grasp. The file (text or .npy) has one contact per row, 'x y z nx ny nz' "
            "(inward normals; 'x y nx ny' for planar parts), or with --wrenches one unisense "
            "wrench per row."
        ),
    )
    score.add_argument("file")
    score.add_argument("--wrenches", action="store_true", help="rows are wrenches, not contacts")
    score.add_argument(
        "--metric",
        default="l1",
        help=(
            "comma-separated metrics (l1, linf, hybrid, l2, sigma_min, null; exact: l1 of the "
            "contacts' exact friction cones, soft fingers with --model soft)"
        ),
    )
    score.add_argument("--model", default="friction", choices=["frictionless", "friction", "soft"])
    score.add_argument("--mu", type=float, default=0.5)
    score.add_argument("--edges", type=int, default=8)
    score.add_argument("--torsion", type=float, default=0.0)
    score.add_argument("--center", type=cli_vector, default=None, help="torque origin 'x,y,z'")
    score.add_argument("--torque-scale", type=float, default=1.0)
    score.add_argument("--json", action="store_true")
    score.set_defaults(run=_score)
    _cli_planar.add_parser(sub).set_defaults(run=_cli_planar.run)
    _cli_synth.add_parser(sub).set_defaults(run=_cli_synth.run)
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Warnings as a command reports them: one line, without Python's source location."""
    print(f"graspcore: warning: {message}", file=sys.stderr if file is None else file)


def _negative_vectors(argv: Sequence[str]) -> list[str]:
    """``argv`` with ``--center -0.5,0,0`` written ``--center=-0.5,0,0``: argparse takes a
    value that starts with '-' and is not a lone number for an option, and rejected it."""
    out: list[str] = []
    for arg in argv:
        if out and out[-1] == "--center" and arg[:1] == "-" and arg[1:2] in set(".0123456789"):
            out[-1] = f"--center={arg}"
        else:
            out.append(arg)
    return out


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(_negative_vectors(sys.argv[1:] if argv is None else argv))
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _show_warning
            return int(args.run(args))
    except ValueError as exc:
        print(f"graspcore: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # The reader left (`graspcore demo | head`): no traceback, and none at exit either,
        # when Python flushes the dead stdout.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
