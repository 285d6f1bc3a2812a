"""Type stubs of the compiled module ``graspcore._native`` (PyO3 bindings of graspcore-core)."""

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

__version__: str
MAX_WRENCHES: int
MAX_WORKERS: int

class GraspError(ValueError): ...

Array = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
# (task rows, ellipsoid, p of a p-norm ball): what a quality call measures beside the wrenches.
Target = tuple[Array | None, Array | None, float]
# Wrench systems of any sizes, flat: unisense entries and their ends per system, bisense
# likewise, the dimensions, and every system's contact labels (the hybrid metric) or None.
Ragged = tuple[Array, Sequence[int], Array, Sequence[int], Sequence[int], Sequence[int] | None]

def contact_wrenches(
    points: Array,
    normals: Array,
    model: str,
    mu: float,
    edges: int,
    torsion: float,
    center: Sequence[float],
    torque_scale: float,
) -> tuple[Array, Array, IntArray]: ...
def closure(unisense: Array, bisense: Array) -> tuple[bool, Array | None, Array | None]: ...
def quality(
    unisense: Array,
    bisense: Array,
    metric: str,
    method: str,
    groups: Sequence[int] | None = None,
    target: Target = (None, None, 2.0),
) -> tuple[float, float, bool, Array, IntArray, tuple[float, float], bool]: ...
def residual_radius(
    points: Array, method: str
) -> tuple[float, float, bool, Array, IntArray, tuple[float, float], bool]: ...

# (mu, torsion, center, torque_scale, cap): the exact cones' model.
ConeModel = tuple[float, float, Sequence[float], float, bool]

def exact_cone_quality(
    points: Array,
    normals: Array,
    model: ConeModel,
    tolerance: float,
    target: Target = (None, None, 2.0),
) -> tuple[float, float, bool, Array, IntArray, tuple[float, float], bool]: ...
def exact_cone_quality_batch(
    points: Array,
    normals: Array,
    model: ConeModel,
    tolerance: float,
    workers: int | None = None,
    target: Target = (None, None, 2.0),
    first: int = 0,
) -> tuple[Array, list[int]]: ...
def exact_cone_quality_ragged(
    points: Array,
    normals: Array,
    ends: Sequence[int],
    model: ConeModel,
    tolerance: float,
    workers: int | None = None,
    target: Target = (None, None, 2.0),
    first: int = 0,
) -> tuple[Array, list[int]]: ...
def null_bound(unisense: Array, bisense: Array) -> tuple[float, float]: ...
def ray_shoot(points: Array, direction: Sequence[float]) -> tuple[float, IntArray, Array]: ...
def nasty(points: Array, boundary: Array) -> float: ...
def min_max_forces(unisense: Array, bisense: Array, w: Sequence[float]) -> tuple[Array, float]: ...
def min_sum_forces(unisense: Array, bisense: Array, w: Sequence[float]) -> Array: ...
def quality_batch_dense(
    wrenches: Array,
    bisense: Array,
    metric: str,
    method: str,
    workers: int | None = None,
    groups: Sequence[int] | None = None,
    target: Target = (None, None, 2.0),
    first: int = 0,
) -> tuple[Array, list[int]]: ...
def closure_batch_dense(
    wrenches: Array, bisense: Array, workers: int | None = None, first: int = 0
) -> npt.NDArray[np.bool_]: ...
def closure_batch_ragged(
    systems: Ragged, workers: int | None = None, first: int = 0
) -> npt.NDArray[np.bool_]: ...
def quality_batch_ragged(
    systems: Ragged,
    metric: str,
    method: str,
    workers: int | None = None,
    target: Target = (None, None, 2.0),
    first: int = 0,
) -> tuple[Array, list[int]]: ...
def screw_pitch(s: Array) -> Array: ...
def screw_magnitude(s: Array) -> Array: ...
def screw_plucker(s: Array) -> Array: ...
def screw_virtual_coefficient(a: Array, b: Array) -> Array: ...
def wrench_on_twist(w: Array, t: Array) -> Array: ...
def planar_optimal(
    polygon: Array,
    metric: str,
    method: str,
    feasible: Sequence[tuple[int, float, float]] | None,
    center: tuple[float, float] | None,
    all_optimal: bool,
) -> list[
    tuple[float, float, tuple[int, int, int], list[float], list[float], tuple[float, float]]
]: ...

class NativeBody:
    def __init__(self, vertices: Array, faces: IntArray) -> None: ...
    @staticmethod
    def union(vertices: Array, faces: IntArray) -> NativeBody: ...
    @staticmethod
    def convex_hull(points: Array) -> NativeBody: ...
    def pieces(self) -> list[tuple[Array, IntArray]]: ...
    def properties(
        self,
    ) -> tuple[float, float, list[float], list[float], float, bool, bool]: ...
    def sample_surface(self, n: int, seed: int) -> tuple[Array, Array, IntArray]: ...
    def antipodal_pairs(self, n: int, seed: int) -> tuple[Array, Array]: ...
    def face_corner_wrenches(self) -> Array | None: ...

def qst_steinitz(points: Array, seed: int = 0) -> IntArray: ...
def qst_select(
    points: Array, m: int, method: str, seed: int = 0
) -> tuple[IntArray, float | None]: ...

class NativeForceTargets:
    def __init__(self, unisense: Array, bisense: Array) -> None: ...
    def basis(self) -> IntArray: ...
    def internal_force(self) -> Array: ...
    def coefficients(self, w: Array) -> tuple[Array, float]: ...
    def solve(self, w: Array) -> Array: ...
