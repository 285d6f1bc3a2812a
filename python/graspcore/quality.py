"""Grasp quality: the residual radius of the feasible wrench set (paper, sections 2.3–2.5).

| metric          | paper    | feasible wrench set                                       |
|-----------------|----------|-----------------------------------------------------------|
| ``"l1"``        | chi_con  | conv(±bisense ∪ unisense): sum of finger forces <= 1       |
| ``"linf"``      | chi_max  | the zonotope: every wrench magnitude <= 1                  |
| ``"hybrid"``    | chi_hyb  | sum of magnitudes within each group <= 1 (per finger)      |
| ``"l2"``        | chi_2    | sum of squared magnitudes <= 1, unisense >= 0 (smooth)     |
| ``"sigma_min"`` | chi~_2   | the grip matrix's image of the unit ball: sigma_min(W)     |
| ``"null"``      | r_null   | Trinkle's internal-force LP with chi_con (2.4 (2))         |

The virtual-coefficient metrics mu_con and mu_max of section 2.5 equal the ``"l1"`` and
``"linf"`` radii: the virtual coefficient is the dot product after swapping force and torque
coordinates, an orthogonal map.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _native
from ._batch import (
    chunked,
    dense_arrays,
    ragged_slice,
    ragged_systems,
    system_sequence,
    workers_argument,
)
from ._results import ValueEquality, frozen
from ._validate import (
    GraspError,
    InexactWarning,
    as_choice,
    as_matrix,
    as_scalar,
    as_vector,
    check_row_norms,
)
from .closure import _require_system
from .wrench import WrenchSystem

__all__ = [
    "Quality",
    "quality",
    "quality_batch",
    "residual_radius",
    "exact_cone_quality",
    "exact_cone_quality_batch",
    "null_bound",
    "ray_shoot",
    "METRICS",
    "METHODS",
]

METRICS = ("l1", "linf", "hybrid", "l2", "sigma_min", "null")
METHODS = ("auto", "brute", "expand")


@dataclass(frozen=True, eq=False)
class Quality(ValueEquality):
    """The quality of a grasp under one metric.

    ``value``: the residual radius, 0.0 when the grasp is not force closure. ``signed``: the
    radius when closed, otherwise minus the (Euclidean, whatever the ``ball``) distance from the
    origin to the feasible wrench set (for ``"l1"`` the hull of the wrench points; the sets of
    ``"linf"``, ``"hybrid"`` and ``"l2"`` always hold the origin, so there it is 0.0).
    ``closed``: force closure, as :func:`~graspcore.closure` decides it; the engines agree
    with that test except within 1e-8 of the scale of the boundary of closure, where the test
    decides (a closed grasp's ``value`` can then be 0.0, a radius below the 1e-10 tolerance).
    ``direction``: unit wrench direction in which the grasp is weakest (the limiting facet's
    outer normal; for an open grasp, one along which the set's support is at most 0, such as
    minus the escape direction). ``support``: indices (bisense first) of the wrenches on that facet
    (``hybrid``: the facet is the sum of the groups' faces, so in each group those at its
    support, or at 0 where that is the origin's; ``linf``: the generators parallel to it).
    ``bounds``: ``(lower, upper)`` of ``value``, equal for exact results.
    """

    value: float
    signed: float
    closed: bool
    metric: str
    direction: np.ndarray
    support: np.ndarray
    bounds: tuple[float, float]

    def __post_init__(self) -> None:
        """Nothing to freeze: every quality() call builds one from arrays frozen in place
        (``_as_quality``), and the mixin's check of the array fields would cost as much
        again as the construction."""

    def __float__(self) -> float:
        return self.value

    def __repr__(self) -> str:
        return f"Quality({self.metric}={self.value:.6g}, closed={self.closed})"


def quality(
    ws: WrenchSystem,
    metric: str = "l1",
    *,
    method: str = "auto",
    groups: Any = None,
    offset: Any = None,
    task: Any = None,
    ball: Any = None,
) -> Quality:
    """The quality of the grasp ``ws`` under ``metric`` (see the module table).

    ``method``: ``"auto"`` (the fastest exact engine: the expansion up to dimension 12, the
    enumeration above for ``l1``/``linf``, and for ``linf`` from dimension 8 where the zonotope
    has few generators, its enumeration within 2e6 steps in d = 8–9 and 5e7 above (``hybrid``
    with a group per wrench, the same set, too): the expansion triangulates such a zonotope's
    facets, of 2^(d-1) vertices each; an expansion of a zonotope that stops short is followed
    by the enumeration where that takes at most 1e9 steps), ``"expand"`` (the
    support-function expansion, for wrench dimensions up to 12: a ``ValueError`` above) or
    ``"brute"`` (the paper's enumeration, the reference; ``l1``/``linf``, small inputs
    only). The polytope metrics are
    exact, with equal ``bounds``: their expansion closes within 1e-10 of the largest wrench
    norm (``l1``) or 1e-11 of the summed norms (``linf``, ``hybrid``), and runs again at a
    thousandth of that when the bracket is still wider than 1e-10 of the radius (thin sets).
    An ``l1`` radius within 1e-10 of the largest wrench norm is 0 for every method (``closed``
    is then the closure test's); one below 1e-6 of it (about the origin, an ``offset``'s
    centre or a ``task`` set's nearest wrench, in a p-norm ball) is measured again
    through its facet's points in double-double arithmetic, by both methods, with the facets
    tied with it within rounding, to a few eps of the radius (floating-point offsets carry a
    few eps of the scale: 1e-7 of a radius 1e-9 of it), also where more than d points lie on
    the facet to rounding, as on a friction grasp near the boundary of closure. A ``linf``
    radius below 1e-6 of the summed norms, and a ``hybrid`` one below 1e-6 of the groups'
    summed sizes (about the origin, an ``offset``'s centre or a ``task`` set), are measured
    again as well, along the facet normals near the measured one (normal to d - 1 of the
    summands' edges) solved in double-double. ``groups``: for
    ``"hybrid"``, the group of every wrench (bisense first); default ``ws.contact``, the
    per-finger limit. ``offset``: a wrench ``w`` the grasp must
    also hold (for example gravity): the radius of the largest ball centred at ``-w`` inside G.
    ``task``: ``(t, d)`` task wrenches: the largest ``r`` with ``conv(task) ⊕ r·Ball ⊆ G``, for
    every support-function metric: r is the smallest of the offset radii of the task wrenches
    (one expansion each). With ``task``, ``signed`` is minus the largest distance from a task
    wrench to G when the task leaves G (the Euclidean distance, whatever ``ball``; every
    method) and ``closed`` still reports force closure. ``"l2"`` is a smooth set: ``bounds``
    bracket its radius to 1e-9 relative, or to 1e-12 of its set's scale (the wrenches'
    Frobenius norm) where that is wider (a radius below ~1e-4 of the scale, as near the
    boundary of closure: rounding stops it there).
    ``ball`` (2.4 (3)): measure the largest ``r·A·Ball`` instead of ``r·Ball``, with ``A`` a
    symmetric positive semi-definite ``(d, d)`` matrix (an ellipsoid or a weighted norm),
    ``"force"`` / ``"torque"``: the radius of the force-only or torque-only section (d = 6 or
    3; a singular A is a flat ellipsoid, measured by the expansion for every support-function
    metric, or with ``method="brute"`` by the reference enumeration; an invertible A maps G
    by A⁻¹ to the unit ball, and where the radius's facet lies within 1e-6 of the summed
    wrench norms, which the mapping's rounding would move by 1e-8 relative, the expansion (or
    with ``"brute"`` the enumeration) measures it again in wrench coordinates, as the unit
    ball's; ``r(c·A) = r(A) / c``, to the bit for powers of two), or a ball of another
    norm: ``"box"`` (the largest cube ``r·[-1, 1]^d``, the L∞ ball: every wrench with all
    components ``<= r`` in magnitude), ``"cross"`` (the largest cross-polytope
    ``r·conv{±e_i}``, the L1 ball), or a number ``p >= 1`` (the unit ball of the p-norm;
    ``math.inf`` is ``"box"``), by the expansion for every support-function metric.
    Should the expansion reach its limits (2 000 000 facets, 100 000 support queries: thousands
    of Gaussian wrenches under ``"linf"`` or ``"l2"``, and ``"l2"`` on rare, mostly degenerate
    grasps), or the set be too thin for its tolerances (a few 1e-11 of its size, which for
    ``"linf"`` and ``"hybrid"`` sums the wrenches' or groups' norms: a closure grasp's radius
    below that is bracketed by the paper's chain, ``l1 <= r <= n·l1``, in the same ``ball``),
    ``bounds`` are a wider bracket, ``value`` is its upper bound, and an
    :class:`~graspcore.InexactWarning` says so.
    """
    ws = _require_system(ws)
    metric = as_choice(metric, "metric", METRICS)
    method = as_choice(method, "method", METHODS)
    g = _groups(groups, metric, ws)
    target = _target(metric, ws.dim, offset, task, ball)
    return _as_quality(_native.quality(ws.unisense, ws.bisense, metric, method, g, target), metric)


def _target(
    metric: str, d: int, offset: Any, task: Any, ball: Any
) -> tuple[np.ndarray | None, np.ndarray | None, float]:
    """What a quality call measures beside the wrenches, as the native calls take it: the task
    rows (``offset`` is the task ``{-offset}``), the ellipsoid, and the p of a p-norm ball."""
    if offset is not None and task is not None:
        raise GraspError("offset: give either offset or task, not both")
    t = None
    if offset is not None:
        _takes_a_task(metric, "offset")
        t = -as_vector(offset, "offset", length=d).reshape(1, d)
        check_row_norms(t, "offset")
    elif task is not None:
        _takes_a_task(metric, "task")
        t = as_matrix(task, "task", cols=d, allow_empty=False)
        check_row_norms(t, "task")
    p = _p_norm(ball)
    a = None if p is not None else _ball(ball, d)
    return t, a, 2.0 if p is None else p


def _as_quality(native: tuple, metric: str) -> Quality:
    """The :class:`Quality` of a native result, warned about when its engine stopped short."""
    value, signed, closed, direction, support, bounds, stopped_short = native
    bounds = (float(bounds[0]), float(bounds[1]))
    if stopped_short:
        _warn_inexact(f"{metric}: bounds = {bounds}; value {float(value)!r} is not exact")
    return Quality(
        float(value),
        float(signed),
        bool(closed),
        metric,
        frozen(direction, copy=False),
        frozen(support, copy=False),
        bounds,
    )


def _warn_inexact(what: str) -> None:
    warnings.warn(
        "the engine stopped before its bracket closed (at its limits, or on a set too thin "
        f"for its tolerances): {what}",
        InexactWarning,
        stacklevel=4,
    )


def _p_norm(ball: Any) -> float | None:
    """The p of a p-norm ball (``"box"``: ∞, ``"cross"``: 1, or a number), else ``None``."""
    if isinstance(ball, str) and ball in ("box", "cross"):
        return math.inf if ball == "box" else 1.0
    if isinstance(ball, (int, float, np.integer, np.floating)) and not isinstance(ball, bool):
        try:
            return float(ball)
        except OverflowError:
            raise GraspError("ball: p must be a float, got an integer beyond the floats") from None
    return None


def _ball(ball: Any, d: int) -> np.ndarray | None:
    """The ball's shape matrix: None, a (d, d) array, or the force/torque projector."""
    if ball is None:
        return None
    if isinstance(ball, str):
        split = {6: 3, 3: 2}.get(d)
        if ball not in ("force", "torque") or split is None:
            raise GraspError(
                "ball: must be a (d, d) matrix, 'box', 'cross', or 'force' / 'torque' for "
                f"d = 6 or 3, got {ball!r} with d = {d}"
            )
        diag = np.zeros(d)
        if ball == "force":
            diag[:split] = 1.0
        else:
            diag[split:] = 1.0
        return np.diag(diag)
    return as_matrix(ball, "ball", cols=d)


def _groups(groups: Any, metric: str, ws: WrenchSystem | None, count: int | None = None):
    """The hybrid metric's group labels as a list of ints (``None`` for other metrics)."""
    if metric != "hybrid":
        if groups is not None:
            raise GraspError("groups: only the 'hybrid' metric takes groups")
        return None
    if groups is None:
        return None if ws is None else ws.contact.tolist()
    g = np.asarray(groups)
    n = len(ws) if ws is not None else count
    if g.ndim != 1 or (n is not None and g.shape[0] != n):
        raise GraspError(f"groups: must be a 1-D array with one group per wrench ({n})")
    if g.size and not np.issubdtype(g.dtype, np.integer):
        raise GraspError("groups: must hold integers")
    if g.size and g.min() < 0:
        raise GraspError("groups: must be >= 0")
    return g.tolist()


def residual_radius(points: Any, *, method: str = "auto") -> float:
    """The radius of the largest origin-centred ball inside conv(points); 0.0 when the origin is
    not interior (flat, repeated or one-sided points included) or the radius is within 1e-10
    of the largest point's norm; warned about as in
    :func:`quality` should the engine reach its limits. ``method="auto"`` expands up to
    dimension 12 and enumerates above (``"brute"``, as for :func:`quality`'s ``"l1"``)."""
    pts = as_matrix(points, "points", allow_empty=False)
    method = as_choice(method, "method", METHODS)
    return _as_quality(_native.residual_radius(pts, method), "l1").value


def quality_batch(
    wrenches: Any,
    metric: str = "l1",
    *,
    bisense: Any = None,
    groups: Any = None,
    workers: Any = None,
    progress: bool = False,
    offset: Any = None,
    task: Any = None,
    ball: Any = None,
) -> np.ndarray:
    """Quality values of many grasps, in parallel with the GIL released.

    ``wrenches``: a ``(B, n, d)`` array of unisense wrench sets (with optional ``bisense``
    ``(B, k, d)``; ``groups``, one label per wrench, bisense first, shared by every grasp, for
    ``"hybrid"``: default one group per wrench), or a sequence of :class:`WrenchSystem`
    (ragged sizes allowed; ``"hybrid"`` groups by each system's ``contact``). Returns
    ``(B,)`` float64 values, 0.0 for non-closure. ``workers=None`` uses all cores,
    ``workers=k`` k threads (1 to 1024); results do not depend on it; the thread pool of a
    count is built once per process and kept (the four latest counts), so small batches in a
    loop do not pay for starting threads, and a process forked from one that scored
    (``multiprocessing``) builds its own.
    The batch is scored in chunks of about 0.1 s (or one grasp, when a grasp takes longer),
    the steps of ``progress=True``'s tqdm bar; Ctrl-C stops it (``KeyboardInterrupt``), as it
    stops every long call of the package. ``offset``, ``task`` and ``ball`` serve every
    grasp, as in :func:`quality`: ``offset`` one wrench every grasp must also hold (gravity, a
    constant load), ``task`` ``(t, d)`` task wrenches, ``ball`` an ellipsoid ``(d, d)``,
    ``"force"``, ``"torque"``, ``"box"``, ``"cross"`` or a p; each value is then the largest
    ``r`` with ``conv(task) ⊕ r·Ball ⊆ G`` (0.0 when G does not hold the task or offset; it
    can hold one without being closure), and a sequence of systems must share one dimension.
    One :class:`~graspcore.InexactWarning` lists the grasps whose values are not exact (see
    :func:`quality`). A grasp that cannot be scored (a NaN, a dimension or size beyond a
    metric's limit) is a ``ValueError`` naming the first such grasp, ``(grasp i)``, whatever
    the workers. Memory: an array input is read in place, a sequence of systems copied a
    chunk at a time into flat arrays; beyond that, the batch needs the ``(B,)`` result and one
    wrench system per worker.
    """
    metric = as_choice(metric, "metric", METRICS)
    if groups is not None and metric != "hybrid":
        raise GraspError("groups: only the 'hybrid' metric takes groups")
    w = workers_argument(workers)
    systems = system_sequence(wrenches, bisense)
    if systems is not None:
        if groups is not None:
            raise GraspError("groups: a sequence of WrenchSystem uses each system's contact")
        dims = {x.dim for x in systems}
        for name, given in (("offset", offset), ("task", task), ("ball", ball)):
            if given is not None and len(dims) > 1:
                raise GraspError(f"{name}: the wrench systems have different dimensions")
        if not dims:  # no system, no dimension to check a target against
            return np.zeros(0)
        target = _target(metric, dims.pop(), offset, task, ball)
        chunk = ragged_systems(systems, groups=metric == "hybrid")
        return _warned(
            chunked(
                len(systems),
                lambda a, b: _native.quality_batch_ragged(
                    chunk(a, b), metric, "auto", w, target, first=a
                ),
                progress,
            )
        )
    arr, bi = dense_arrays(wrenches, bisense)
    g = _groups(groups, metric, None, arr.shape[1] + bi.shape[1])
    target = _target(metric, arr.shape[2], offset, task, ball)
    return _warned(
        chunked(
            arr.shape[0],
            lambda a, b: _native.quality_batch_dense(
                arr[a:b], bi[a:b], metric, "auto", w, g, target, first=a
            ),
            progress,
        )
    )


def _warned(scored: tuple[np.ndarray, list[int]], single: str = "quality()") -> np.ndarray:
    """The values of a batch, after one warning listing the grasps whose engine stopped short
    (``single``: the call that gives one grasp's bounds)."""
    values, short = scored
    if short:
        shown = ", ".join(map(str, short[:10])) + (", ..." if len(short) > 10 else "")
        _warn_inexact(
            f"{len(short)} of {len(values)} grasps (at {shown}) have values that are not exact; "
            f"{single} gives each one's bounds"
        )
    return values


def _takes_a_task(metric: str, name: str) -> None:
    """Only the support-function metrics measure a task set (``offset`` is the task {-w})."""
    if metric in ("sigma_min", "null"):
        raise GraspError(f"{name}: is not defined for metric {metric!r}")


def exact_cone_quality(
    points: Any,
    normals: Any,
    *,
    mu: float = 0.5,
    torsion: float = 0.0,
    center: Any = None,
    torque_scale: float = 1.0,
    forces: str = "disc",
    tolerance: float = 1e-9,
    offset: Any = None,
    task: Any = None,
    ball: Any = None,
) -> Quality:
    """The ``l1`` (chi_con) quality of Coulomb point contacts with exact, non-linearised cones.

    ``forces="disc"``: each contact applies the unit-length forces on its cone's surface and
    their convex combinations — the limit of ``contact_wrenches(model="friction", edges=k)`` as
    ``k`` grows, so every linearised value is a lower bound of it (to rounding: one whose cone
    holds the optimal face can be an ulp or two above); its normal component cos(atan
    mu) shrinks as ``mu`` grows, so it is not monotone in ``mu``. ``forces="cap"``: every cone
    force of magnitude at most 1, the zero force included (monotone in ``mu``; an open grasp's
    origin is on G, so its ``signed`` is 0, and G can hold a ball about a wrench near it).
    ``torsion > 0`` makes the contacts soft fingers (3-D only): each also resists a moment
    about its normal up to ``torsion`` times its normal force, the limit of
    ``contact_wrenches(model="soft", torsion=torsion, edges=k)``.
    ``bounds`` bracket the radius to ``tolerance`` (relative; no closer than a few 1e-10 of the
    scale, which torques more than 8 times larger or smaller than the forces would dominate:
    they are scaled by a power of two to the forces' size first, the radius measured in the
    matching ellipsoid); ``value`` is the upper end, a support value the set attains.
    ``support`` is empty.
    When the expansion stops on a rounding failure (dense, nearly coplanar support points; rare),
    it runs again at a hundredth of the geometric tolerance; when that stops too, inscribed
    linearisations of 64, 256 and 1024 edges complete the bracket, to about 5e-6 of the scale
    (``"cap"``: 16, 32 and 64 edges and as many rings, about 1e-3). Circumscribed ones prove
    an open grasp open; closure still undecided at the finest (a radius below its gap) raises
    ``RuntimeError``. A bracket wider than that (the expansion
    reached its limits, as on contacts in one plane with wide cones, or on contacts within 1e-5
    of a pinch, about 5e-5 relative) comes with an :class:`~graspcore.InexactWarning`. A pinch
    (contacts on one line, normals along it) is invariant under the rotations about that line
    (when it misses ``center``, up to the shear that moves the torque origin onto it); it is
    measured in a hyperplane that every orbit of those rotations crosses, and is exact (near
    one, that bracket widened by the contacts' deviation tightens the other).
    ``offset``: a wrench ``w`` (6 numbers, 3 for planar contacts) the grasp must also hold, as
    in :func:`quality`: the value is the radius of the largest ball about ``-w`` inside G (0.0
    when G does not hold it; a grasp can hold one without being closure), ``signed`` minus
    the distance from ``-w`` to G when it is outside. ``task``: ``(t, 6)`` (or ``(t, 3)``)
    task wrenches, the largest ``r`` with ``conv(task) ⊕ r·B ⊆ G``: the least of the radii
    about the task wrenches, one expansion each (an offset ``w`` is the task ``[-w]``). With
    either, ``closed`` is still force closure (decided by inscribed and circumscribed
    linearisations of 64 edges, 16 for the cap, or the expansion between them), and a pinch,
    whose symmetry they break, is measured in full (more slowly, and to a few 1e-6 of the
    scale where linearisations complete it). ``ball``: as in :func:`quality` (an ellipsoid,
    ``"force"``, ``"torque"``, ``"box"``, ``"cross"`` or a p), the largest ``r·Ball`` instead
    of ``r`` times the Euclidean ball, bracketed alike. A pinch keeps its slice in a section
    (or another flat ellipsoid), whose turns about the line the slice's orbit norm follows;
    one that does not close there within 64 support queries (a torque section, often), and a
    pinch in an invertible ellipsoid or another ball, is measured in full (in a torque
    section slowly, about 0.5 s, and to 1e-5–1e-4 relative).
    """
    from .wrench import _contacts

    pts, nrm, c = _contacts(points, normals, center)
    model = _cone_model(mu, torsion, c, torque_scale, forces)
    tolerance = as_scalar(tolerance, "tolerance", minimum=0.0, strict=True)
    target = _target("l1", 6 if pts.shape[1] == 3 else 3, offset, task, ball)
    return _as_quality(_native.exact_cone_quality(pts, nrm, model, tolerance, target), "l1")


def exact_cone_quality_batch(
    points: Any,
    normals: Any,
    *,
    mu: float = 0.5,
    torsion: float = 0.0,
    center: Any = None,
    torque_scale: float = 1.0,
    forces: str = "disc",
    tolerance: float = 1e-9,
    workers: Any = None,
    progress: bool = False,
    offset: Any = None,
    task: Any = None,
    ball: Any = None,
) -> np.ndarray:
    """:func:`exact_cone_quality` of many grasps, in parallel with the GIL released.

    ``points`` and ``normals``: ``(B, m, 3)`` (or ``(B, m, 2)``) contacts of ``B`` grasps, or
    sequences of ``B`` arrays ``(m_b, 3)`` (or ``(m_b, 2)``) for grasps of different sizes;
    the other arguments are :func:`exact_cone_quality`'s, shared by every grasp, and
    ``workers`` and ``progress`` are :func:`quality_batch`'s. Returns the ``(B,)`` values, 0.0
    for non-closure (with ``offset`` or ``task``, where G does not hold it): grasp ``b``'s is
    ``exact_cone_quality(points[b], normals[b], ...).value``,
    the upper end of its bracket, whatever the workers. One
    :class:`~graspcore.InexactWarning` lists the grasps whose bracket is wider than promised.
    """
    from .wrench import _grasp_contacts, _ragged_grasp_contacts

    ragged = _ragged_grasp_contacts(points, normals)
    if ragged is None:
        pts, nrm = _grasp_contacts(points, normals)
        count, s = pts.shape[0], pts.shape[2]
    else:
        pts, nrm, ends = ragged
        count, s = len(ends), pts.shape[1]
    c = np.zeros(s) if center is None else as_vector(center, "center", length=s)
    model = _cone_model(mu, torsion, c, torque_scale, forces)
    tolerance = as_scalar(tolerance, "tolerance", minimum=0.0, strict=True)
    w = workers_argument(workers)
    target = _target("l1", 6 if s == 3 else 3, offset, task, ball)

    def score(a: int, b: int) -> tuple[np.ndarray, list[int]]:
        if ragged is None:
            return _native.exact_cone_quality_batch(
                pts[a:b], nrm[a:b], model, tolerance, w, target, first=a
            )
        rows, chunk = ragged_slice(pts, ends, a, b)
        normals_rows, _ = ragged_slice(nrm, ends, a, b)
        return _native.exact_cone_quality_ragged(
            rows, normals_rows, chunk, model, tolerance, w, target, first=a
        )

    return _warned(
        chunked(count, score, progress),
        "exact_cone_quality()",
    )


def _cone_model(
    mu: Any, torsion: Any, center: np.ndarray, torque_scale: Any, forces: Any
) -> tuple[float, float, list[float], float, bool]:
    """The validated exact-cone model the native calls take: ``(mu, torsion, center,
    torque_scale, cap)``."""
    return (
        as_scalar(mu, "mu", minimum=0.0),
        as_scalar(torsion, "torsion", minimum=0.0),
        [float(x) for x in center],
        as_scalar(torque_scale, "torque_scale", minimum=0.0, strict=True),
        as_choice(forces, "forces", ("disc", "cap")) == "cap",
    )


def null_bound(ws: WrenchSystem) -> tuple[float, float]:
    """``(d(W*), bound)``: the best-basis measure of section 2.4 (2),
    ``d(W) = |det W| · min |w| / prod |w|`` maximised over the bases drawn from the wrenches,
    and the paper's lower bound ``r_con >= d(W*) · r_null / (1 + d · r_null)`` (the paper writes
    6 for d). Enumerates every basis: for small systems."""
    ws = _require_system(ws)
    dstar, bound = _native.null_bound(ws.unisense, ws.bisense)
    return float(dstar), float(bound)


def ray_shoot(points: Any, direction: Any) -> tuple[float, np.ndarray]:
    """Ray shooting (section 7.2): the largest ``lam`` with ``lam * direction`` in conv(points),
    and the indices of the (at most d) points whose hull holds that point. Solved as the
    d-variable dual LP; ``lam`` may be negative when the origin is outside the hull, and is
    ``-inf`` (with no support) when the line through the origin misses the hull. On a hull
    thin across the line, ``t`` of its size, ``lam`` is only as determined as rounding over
    that thickness allows: within about 1e-14 / t of the points' scale (at most 2e-5 of it
    for t = 1e-9, against ``lam`` of the same floats in exact arithmetic). A hull thin along
    the line itself (a small ``lam``) is stretched along it first: ``lam`` then has the
    relative accuracy of the points' coordinates along the line (to rounding, 1e-16, for a
    slab 1e-13 thin shot across). ``lam`` is ``inf`` (with its support) when it exceeds the
    floats: points 1e300 away shot along a direction of length 1e-300."""
    pts = as_matrix(points, "points", allow_empty=False)
    b = as_vector(direction, "direction", length=pts.shape[1])
    if not np.any(b):
        raise GraspError("direction: must not be zero")
    lam, support, _weights = _native.ray_shoot(pts, [float(x) for x in b])
    return float(lam), frozen(support, copy=False)
