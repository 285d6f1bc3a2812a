"""graspcore: exact, fast grasp analysis with a Rust core.

Wrench systems from contacts, force/torque closure with certificates, and the grasp metrics of
B. Mishra, "Grasp Metrics: Optimality and Complexity" (1995). See ``graspcore demo``.
"""

from __future__ import annotations

from . import examples, planar, qst, screw, synthesis
from ._native import __version__
from ._validate import GraspError, InexactWarning
from .closure import Closure, closure, closure_batch
from .control import ForceTargets
from .objects import Object
from .quality import (
    Quality,
    exact_cone_quality,
    exact_cone_quality_batch,
    null_bound,
    quality,
    quality_batch,
    ray_shoot,
    residual_radius,
)
from .synthesis import nasty
from .wrench import WrenchSystem, contact_wrenches, contact_wrenches_batch

__all__ = [
    "__version__",
    "GraspError",
    "InexactWarning",
    "WrenchSystem",
    "contact_wrenches",
    "contact_wrenches_batch",
    "Closure",
    "closure",
    "closure_batch",
    "Quality",
    "quality",
    "quality_batch",
    "residual_radius",
    "exact_cone_quality",
    "exact_cone_quality_batch",
    "null_bound",
    "ray_shoot",
    "screw",
    "examples",
    "planar",
    "Object",
    "ForceTargets",
    "nasty",
    "qst",
    "synthesis",
]
