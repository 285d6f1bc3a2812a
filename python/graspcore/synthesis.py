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

from ._validate import GraspError, as_choice, as_positive_int, as_scalar
from .closure import closure
from .qst import steinitz
from .wrench import WrenchSystem, contact_wrenches

__all__ = [
    "WrenchMap",
    "Exceptional",
    "ClosureGrasp",
    "wrench_map",
    "is_exceptional",
    "closure_grasp",
]


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a)
    a.setflags(write=False)
    return a


def _require_object(obj: Any) -> None:
    for attr in ("sample_surface", "center_of_mass", "characteristic_length"):
        if not hasattr(obj, attr):
            raise GraspError(
                f"obj: must be a graspcore.Object (or have {attr}), got {type(obj).__name__}"
            )


@dataclass(frozen=True, eq=False)
class WrenchMap:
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
class Exceptional:
    """Result of :func:`is_exceptional`: ``exceptional`` when 0 is not interior to conv Γ(∂B)
    (no frictionless closure grasp exists); then ``escape_twist`` is a unit twist
    ``(omega, v)`` about the centre of mass, in the scaled wrench coordinates, with
    ``Γ(p) ⊙ t >= 0`` for every sample."""

    exceptional: bool
    escape_twist: np.ndarray | None
    samples: int

    def __bool__(self) -> bool:
        return self.exceptional

    def __repr__(self) -> str:
        return f"Exceptional(exceptional={self.exceptional}, samples={self.samples})"


@dataclass(frozen=True, eq=False)
class ClosureGrasp:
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
    n = as_positive_int(n, "n")
    pts, nrm = obj.sample_surface(n, seed=seed)
    center = np.asarray(obj.center_of_mass, dtype=float)
    scale = float(obj.characteristic_length)
    ws = contact_wrenches(pts, nrm, model="frictionless", center=center, torque_scale=scale)
    return WrenchMap(_frozen(pts), _frozen(nrm), ws.unisense, _frozen(center), scale)


def is_exceptional(obj: Any, *, samples: int = 2000, seed: int = 0) -> Exceptional:
    """Whether the origin fails to be interior to conv of ``samples`` sampled Γ(∂B) points."""
    wm = wrench_map(obj, samples, seed)
    c = closure(WrenchSystem(wm.wrenches))
    return Exceptional(not c.closed, c.escape_twist, wm.wrenches.shape[0])


def _prune(pts, nrm, keep: list[int], limit: int, build) -> list[int]:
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
    the contacts are empty and ``escape_twist`` certifies it.
    """
    _require_object(obj)
    model = as_choice(model, "model", ("frictionless", "friction"))
    max_fingers = as_positive_int(max_fingers, "max_fingers")
    candidates = as_positive_int(candidates, "candidates")
    seed = as_positive_int(seed, "seed", minimum=0)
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
        return ClosureGrasp(_frozen(empty), _frozen(empty), None, False, full.escape_twist, model)
    chosen = steinitz(everything.unisense, seed=seed)
    owner = everything.contact[everything.bisense.shape[0] :]
    keep = sorted({int(c) for c in owner[chosen]})
    if prune or (prune is None and model == "friction") or len(keep) > max_fingers:
        keep = _prune(pts, nrm, keep, max_fingers, build)
    ws = build(keep)
    c = closure(ws)
    return ClosureGrasp(_frozen(pts[keep]), _frozen(nrm[keep]), ws, c.closed, c.escape_twist, model)
