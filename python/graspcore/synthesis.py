"""Grasp synthesis (paper, section 2.7): the wrench map Γ(∂B), exceptional objects and
closure grasps with at most 2d = 12 frictionless fingers (Theorem 2.1).

* :func:`wrench_map` samples Γ(p) = (n(p), p × n(p) / L) at area-weighted surface points, with
  inward unit normals n, torques about the centre of mass and L the characteristic length
  (section 2.6's force/torque scaling; closure does not depend on either choice).
* :func:`is_exceptional` decides whether the origin is interior to conv of the sampled
  Γ(∂B) by the exact closure LP. When it is not, the LP's certificate is a twist that no
  frictionless contact resists (Step 1 of Theorem 2.1's proof: (F + τ × p)·n(p) ≡ 0 on ∂B, a
  surface of revolution, e.g. the rotation about a cylinder's axis). The decision is about the
  samples: a true surface of revolution is exceptional for every sample; a faceted cylinder
  mesh is not exceptional (only nearly so).
* :func:`optimal_grasp` (7.2): the best m-finger grasp among sampled candidates under any
  metric of :func:`graspcore.quality`: ``"exhaustive"`` (every m-subset, batch scored: the exact
  optimum over the candidates), ``"greedy"`` (Steinitz seed, then the contact that raises the
  metric most, one batch per step) or ``"kmy"`` (``l1`` frictionless only: the K.M.Y. grid on
  the candidate wrenches, :func:`graspcore.qst.select`).
* :func:`closure_grasp`: sample candidates, Steinitz-select at most 12 of their wrenches
  (Theorem 2.2, :func:`graspcore.qst.steinitz`), verify closure with the core's closure LP and
  optionally drop contacts while closure holds. With friction, the selection runs on the cone
  edge wrenches and keeps every edge of each contact it touches, so fewer fingers result.

Objects are :class:`graspcore.Object` meshes or anything with ``sample_surface(n, seed)``,
``center_of_mass`` and ``characteristic_length`` (the analytic ``examples.primitive`` solids).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _native
from ._results import ValueEquality
from ._validate import (
    GraspError,
    as_choice,
    as_float_array,
    as_positive_int,
    as_sample_count,
    as_scalar,
    as_seed,
    renamed,
)
from .closure import closure
from .qst import steinitz
from .wrench import WrenchSystem, contact_wrenches

__all__ = [
    "nasty",
    "WrenchMap",
    "Exceptional",
    "ClosureGrasp",
    "wrench_map",
    "is_exceptional",
    "closure_grasp",
    "OptimalGrasp",
    "optimal_grasp",
]


def _require_object(obj: Any) -> None:
    for attr in ("sample_surface", "center_of_mass", "characteristic_length"):
        if not hasattr(obj, attr):
            raise GraspError(
                f"obj: must be a graspcore.Object (or have {attr}), got {type(obj).__name__}"
            )


@dataclass(frozen=True, eq=False)
class WrenchMap(ValueEquality):
    """Samples of Γ(∂B): ``points`` and inward ``normals`` ``(n, 3)``, ``wrenches`` ``(n, 6)``
    about ``center`` with torques divided by ``torque_scale``."""

    points: np.ndarray
    normals: np.ndarray
    wrenches: np.ndarray
    center: np.ndarray
    torque_scale: float

    def __repr__(self) -> str:
        return f"WrenchMap(n={self.wrenches.shape[0]})"


@dataclass(frozen=True, eq=False)
class Exceptional(ValueEquality):
    """Result of :func:`is_exceptional`: ``exceptional`` when 0 is not interior to conv Γ(∂B)
    (no frictionless closure grasp exists); then ``escape_twist`` is a unit twist
    ``(omega, v)`` about the centre of mass, in the scaled wrench coordinates, with
    ``Γ(p) ⊙ t >= 0`` for every wrench used. ``radius``: the residual radius of conv Γ(∂B)
    (torques scaled by the characteristic length): how far from exceptional the object is (a
    faceted cylinder is not exceptional but has a small radius). ``exact``: decided on the
    exact conv Γ(∂B) (one closed mesh) rather than on ``samples`` samples."""

    exceptional: bool
    escape_twist: np.ndarray | None
    samples: int
    radius: float = 0.0
    exact: bool = False

    def __bool__(self) -> bool:
        return self.exceptional

    def __repr__(self) -> str:
        return (
            f"Exceptional(exceptional={self.exceptional}, radius={self.radius:.4g}, "
            f"samples={self.samples})"
        )


@dataclass(frozen=True, eq=False)
class ClosureGrasp(ValueEquality):
    """Result of :func:`closure_grasp`: ``contacts`` and inward ``normals`` ``(m, 3)`` on the
    surface, their ``wrench_system`` (about the centre of mass, torques / characteristic length),
    ``closed`` and, when no closure grasp exists among the candidates, ``escape_twist``."""

    contacts: np.ndarray
    normals: np.ndarray
    wrench_system: WrenchSystem | None
    closed: bool
    escape_twist: np.ndarray | None
    model: str

    @property
    def fingers(self) -> int:
        return int(self.contacts.shape[0])

    def __bool__(self) -> bool:
        return self.closed

    def __repr__(self) -> str:
        return f"ClosureGrasp(fingers={self.fingers}, closed={self.closed}, model={self.model!r})"


def wrench_map(obj: Any, n: int = 2000, seed: int = 0) -> WrenchMap:
    """``n`` seeded samples of the frictionless wrench map Γ(∂B) of ``obj``."""
    _require_object(obj)
    n = as_sample_count(n)
    pts, nrm = obj.sample_surface(n, seed=seed)
    center = np.asarray(obj.center_of_mass, dtype=float)
    scale = float(obj.characteristic_length)
    ws = contact_wrenches(pts, nrm, model="frictionless", center=center, torque_scale=scale)
    return WrenchMap(pts, nrm, ws.unisense, center, scale)


def is_exceptional(obj: Any, *, samples: int = 2000, seed: int = 0) -> Exceptional:
    """Whether the origin fails to be interior to conv Γ(∂B) (paper 2.7).

    For an :class:`~graspcore.Object` of one closed mesh the answer is exact: Γ is affine on
    each face, so conv Γ(∂B) is the hull of Γ at the face corners (``exact=True``,
    ``samples`` = the number of distinct corner wrenches). For a union of convex pieces and for
    analytic objects (:func:`graspcore.examples.primitive`) it is decided on ``samples`` seeded
    samples of Γ(∂B) (``exact=False``)."""
    from .quality import residual_radius

    samples = as_sample_count(samples, "samples")
    native = getattr(obj, "_native", None)
    corners = native.face_corner_wrenches() if native is not None else None
    if corners is not None:
        wrenches, exact = corners, True
    else:
        wrenches, exact = wrench_map(obj, samples, seed).wrenches, False
    c = closure(WrenchSystem(wrenches))
    radius = residual_radius(wrenches) if c.closed else 0.0
    return Exceptional(not c.closed, c.escape_twist, wrenches.shape[0], radius, exact)


def _prune(keep: list[int], limit: int, build) -> list[int]:
    """Greedily drops contacts while the rest stays closure (least-needed first)."""
    order = list(keep)
    for c in list(order):
        if len(order) <= 1:
            break
        trial = [i for i in order if i != c]
        if closure(build(trial)).closed:
            order = trial
    return order if len(order) <= limit else order[:limit]


def closure_grasp(
    obj: Any,
    *,
    model: str = "frictionless",
    max_fingers: int = 12,
    seed: int = 0,
    candidates: int = 2000,
    mu: float = 0.5,
    edges: int = 8,
    prune: bool | None = None,
) -> ClosureGrasp:
    """A force-closure grasp of ``obj`` with at most ``max_fingers`` contacts.

    ``model``: ``"frictionless"`` (Theorem 2.1: at most 12 fingers unless ``obj`` is
    exceptional) or ``"friction"`` (Coulomb cones with ``mu`` and ``edges``). ``prune``: drop
    contacts while closure holds (default: only with friction, or when the Steinitz selection
    exceeds ``max_fingers``). When the candidates admit no closure grasp, ``closed`` is False,
    the contacts are empty and ``escape_twist`` certifies it. When they do but pruning cannot
    bring one down to ``max_fingers`` contacts (fewer than the object needs: a frictionless
    grasp in 3-D needs 7 at least), ``closed`` is False and the contacts are the first
    ``max_fingers`` of the pruned grasp, with their own ``escape_twist``.
    """
    _require_object(obj)
    model = as_choice(model, "model", ("frictionless", "friction"))
    max_fingers = as_positive_int(max_fingers, "max_fingers")
    candidates = as_sample_count(candidates, "candidates")
    seed = as_seed(seed)
    mu = as_scalar(mu, "mu", minimum=0.0)
    if prune is not None and not isinstance(prune, bool):
        raise GraspError(f"prune: must be True, False or None, got {prune!r}")
    pts, nrm = obj.sample_surface(candidates, seed=seed)
    center = np.asarray(obj.center_of_mass, dtype=float)
    scale = float(obj.characteristic_length)

    def build(idx: list[int]) -> WrenchSystem:
        return contact_wrenches(
            pts[idx], nrm[idx], model=model, mu=mu, edges=edges, center=center, torque_scale=scale
        )

    everything = contact_wrenches(
        pts, nrm, model=model, mu=mu, edges=edges, center=center, torque_scale=scale
    )
    full = closure(everything)
    empty = np.zeros((0, 3))
    if not full.closed:
        return ClosureGrasp(empty, empty, None, False, full.escape_twist, model)
    chosen = steinitz(everything.unisense, seed=seed)
    owner = everything.contact[everything.bisense.shape[0] :]
    keep = sorted({int(c) for c in owner[chosen]})
    if prune or (prune is None and model == "friction") or len(keep) > max_fingers:
        keep = _prune(keep, max_fingers, build)
    ws = build(keep)
    c = closure(ws)
    return ClosureGrasp(pts[keep], nrm[keep], ws, c.closed, c.escape_twist, model)


def nasty(ws: WrenchSystem, boundary_wrenches: Any) -> float:
    """The nasty-finger metric (paper, 2.4 (5) and 5): the largest λ with
    λ · conv Γ(∂B) ⊆ G, G = conv(±bisense ∪ unisense) (the χ_con feasible set), i.e. the
    weakest ratio between what the grasp resists and what an adversarial frictionless finger
    anywhere on ∂B can push. ``boundary_wrenches`` ``(t, d)``: samples of Γ(∂B), e.g.
    :func:`wrench_map`'s ``wrenches`` (with the grasp built about the same centre and scale).
    Each sample costs one ray-shooting LP; 0.0 when ``ws`` is not closure. Zero rows push
    nothing and are skipped; a ``ValueError`` when every row is zero (every λ fits)."""
    if not isinstance(ws, WrenchSystem):
        raise GraspError(f"ws: must be a WrenchSystem, got {type(ws).__name__}")
    given = boundary_wrenches is not None
    b = as_float_array(boundary_wrenches, "boundary_wrenches") if given else None
    if b is None or b.ndim != 2 or b.shape[1] != ws.dim or b.shape[0] == 0:
        shape = None if b is None else b.shape
        raise GraspError(f"boundary_wrenches: must have shape (t, {ws.dim}), got {shape}")
    if not np.all(np.isfinite(b)):
        raise GraspError("boundary_wrenches: contains NaN or inf")
    if not closure(ws).closed:
        return 0.0
    pts = np.vstack([ws.unisense, ws.bisense, -ws.bisense])
    return float(_native.nasty(pts, np.ascontiguousarray(b)))


@dataclass(frozen=True, eq=False)
class OptimalGrasp(ValueEquality):
    """Result of :func:`optimal_grasp`: ``contacts``/``normals`` ``(m, 3)``, their
    ``wrench_system``, the metric ``value`` (0.0 when no candidate subset is closure) and the
    ``indices`` of the chosen candidates."""

    contacts: np.ndarray
    normals: np.ndarray
    wrench_system: WrenchSystem
    value: float
    metric: str
    method: str
    indices: np.ndarray

    @property
    def fingers(self) -> int:
        return int(self.contacts.shape[0])

    def __repr__(self) -> str:
        return (
            f"OptimalGrasp(fingers={self.fingers}, {self.metric}={self.value:.6g}, "
            f"method={self.method!r})"
        )


def optimal_grasp(
    obj: Any,
    fingers: int,
    *,
    metric: str = "l1",
    method: str = "exhaustive",
    candidates: int = 200,
    seed: int = 0,
    model: str = "frictionless",
    mu: float = 0.5,
    edges: int = 8,
) -> OptimalGrasp:
    """The best ``fingers``-contact grasp of ``obj`` among ``candidates`` sampled contacts."""
    from .qst import select
    from .quality import METRICS, quality_batch

    _require_object(obj)
    fingers = as_positive_int(fingers, "fingers")
    candidates = as_sample_count(candidates, "candidates")
    metric = as_choice(metric, "metric", METRICS)
    method = as_choice(method, "method", ("exhaustive", "greedy", "kmy"))
    model = as_choice(model, "model", ("frictionless", "friction"))
    seed = as_seed(seed)
    if fingers > candidates and method != "kmy":
        raise GraspError(f"fingers: {fingers} exceeds the {candidates} candidates")
    pts, nrm = obj.sample_surface(candidates, seed=seed)
    center = np.asarray(obj.center_of_mass, dtype=float)
    scale = float(obj.characteristic_length)
    ws_all = contact_wrenches(
        pts, nrm, model=model, mu=mu, edges=edges, center=center, torque_scale=scale
    )
    per = ws_all.unisense.shape[0] // candidates
    blocks = ws_all.unisense.reshape(candidates, per, ws_all.dim)

    def score(subsets: np.ndarray) -> np.ndarray:
        b, m = subsets.shape
        w = blocks[subsets].reshape(b, m * per, ws_all.dim)
        groups = np.repeat(np.arange(m), per) if metric == "hybrid" else None
        return quality_batch(w, metric, groups=groups)

    if method == "kmy":
        if metric != "l1" or model != "frictionless":
            raise GraspError("method: 'kmy' needs metric='l1' and model='frictionless'")
        try:
            chosen = select(blocks[:, 0, :], fingers, method="kmy").indices.tolist()
        except ValueError as exc:  # `select` calls the count m
            raise renamed(exc, "m", "fingers") from None
    elif method == "exhaustive":
        chosen = _exhaustive(score, candidates, fingers)
    else:
        chosen = _greedy_contacts(score, blocks, fingers)
    idx = np.asarray(sorted(chosen), dtype=np.int64)
    value = float(score(idx[None, :])[0])
    ws = contact_wrenches(
        pts[idx], nrm[idx], model=model, mu=mu, edges=edges, center=center, torque_scale=scale
    )
    return OptimalGrasp(pts[idx], nrm[idx], ws, value, metric, method, idx)


def _exhaustive(score, n: int, m: int) -> list[int]:
    import itertools
    import math

    from .qst import EXHAUSTIVE_LIMIT

    count = math.comb(n, m)
    if count > EXHAUSTIVE_LIMIT:
        raise GraspError(
            f"fingers: {count} subsets exceed the exhaustive limit {EXHAUSTIVE_LIMIT}; "
            "use fewer candidates or method='greedy'"
        )
    combos = itertools.combinations(range(n), m)
    best, best_v = list(range(m)), -1.0
    while True:
        chunk = list(itertools.islice(combos, 4096))
        if not chunk:
            return best
        vals = score(np.asarray(chunk))
        j = int(np.argmax(vals))
        if vals[j] > best_v:
            best, best_v = list(chunk[j]), float(vals[j])


def _greedy_contacts(score, blocks: np.ndarray, m: int) -> list[int]:
    n = blocks.shape[0]
    flat = blocks.reshape(-1, blocks.shape[2])
    owner = np.repeat(np.arange(n), blocks.shape[1])
    try:
        seed_set = sorted({int(c) for c in owner[steinitz(flat)]})
    except ValueError:
        seed_set = []
    if len(seed_set) > m:
        pool = np.asarray(seed_set, dtype=np.int64)
        best = _exhaustive(lambda sub: score(pool[sub]), len(pool), m)
        seed_set = pool[best].tolist()
    chosen = list(seed_set)
    while len(chosen) < m:
        rest = np.setdiff1d(np.arange(n), chosen)
        trial = np.hstack([np.tile(chosen, (rest.size, 1)), rest[:, None]]).astype(np.int64)
        vals = score(trial)
        chosen.append(int(rest[int(np.argmax(vals))]))
    return chosen
