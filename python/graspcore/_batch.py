"""What the batch calls share (:func:`~graspcore.quality_batch`,
:func:`~graspcore.closure_batch`): their array and ``workers`` arguments, and scoring in
chunks, the steps of a progress bar."""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any, Callable

import numpy as np

from . import _native
from ._validate import GraspError, as_flag, as_float_array

#: Each native call of a batch scores a chunk of about this many seconds: the progress bar's
#: step. (The native calls see Ctrl-C themselves, within ~50 ms.)
_CHUNK_SECONDS = 0.1


def workers_argument(workers: Any) -> int | None:
    """``None`` (every core) or a validated worker count."""
    if workers is None:
        return None
    if isinstance(workers, bool) or not isinstance(workers, (int, np.integer)) or workers < 1:
        raise GraspError(f"workers: must be None or an integer >= 1, got {workers!r}")
    if workers > _native.MAX_WORKERS:
        raise GraspError(f"workers: {workers} is above the limit of {_native.MAX_WORKERS} threads")
    return int(workers)


def dense_arrays(wrenches: Any, bisense: Any) -> tuple[np.ndarray, np.ndarray]:
    """C-contiguous float64 ``(B, n, d)`` unisense and ``(B, k, d)`` bisense arrays (``k = 0``
    when ``bisense`` is None). Their entries are checked by the native call, grasp by grasp."""
    arr = as_float_array(wrenches, "wrenches")
    if arr.ndim != 3:
        raise GraspError(f"wrenches: must be a (B, n, d) array, got shape {arr.shape}")
    arr = np.ascontiguousarray(arr)
    if bisense is None:
        return arr, np.zeros((arr.shape[0], 0, arr.shape[2]))
    bi = np.ascontiguousarray(as_float_array(bisense, "bisense"))
    if bi.ndim != 3 or bi.shape[0] != arr.shape[0] or bi.shape[2] != arr.shape[2]:
        raise GraspError(
            f"bisense: must be a (B, k, d) array matching wrenches {arr.shape}, got {bi.shape}"
        )
    return arr, bi


def chunked(
    count: int,
    score: Callable[[int, int], tuple[np.ndarray, list[int]]],
    progress: bool,
    dtype: Any = np.float64,
) -> tuple[np.ndarray, list[int]]:
    """The results of ``score(a, b)`` (results, positions stopped short) over ``0..count``, in
    chunks sized to take about ``_CHUNK_SECONDS`` (doubled from 16 grasps while they take less
    than half of it, halved above twice it; at most 1 % of the batch each with a progress bar),
    with the positions of every grasp stopped short. Grasps are scored independently, so the
    chunks do not change the results; an error names its grasp in the whole batch (the native
    calls take the chunk's start, ``first=a``)."""
    progress = as_flag(progress, "progress")
    if count == 0:
        return np.asarray(score(0, 0)[0], dtype=dtype), []
    bar = None
    if progress:
        try:
            from tqdm import tqdm
        except ImportError:  # pragma: no cover - depends on the environment
            raise GraspError("progress: needs tqdm (pip install 'graspcore[progress]')") from None
        bar = tqdm(total=count, unit="grasp")
    largest = max(1, count // 100) if progress else count
    out = np.empty(count, dtype=dtype)
    short: list[int] = []
    size, a = 16, 0
    try:
        while a < count:
            b = min(count, a + min(size, largest))
            start = time.perf_counter()
            out[a:b], chunk_short = score(a, b)
            short.extend(a + i for i in chunk_short)
            took = time.perf_counter() - start
            if took < _CHUNK_SECONDS / 2:
                size *= 2
            elif took > 2 * _CHUNK_SECONDS:
                size = max(1, size // 2)
            if bar is not None:
                bar.update(b - a)
            a = b
    finally:
        if bar is not None:
            bar.close()
    return out, short


def ragged_slice(
    flat: np.ndarray, ends: np.ndarray, a: int, b: int
) -> tuple[np.ndarray, list[int]]:
    """Items ``a..b`` of a ragged batch stored flat (item i's entries or rows ending at
    ``ends[i]``): their entries, and their ends counted from the first one's start."""
    start = int(ends[a - 1]) if a else 0
    stop = int(ends[b - 1]) if b > a else start
    return flat[start:stop], (ends[a:b] - start).tolist()


def system_sequence(wrenches: Any, bisense: Any) -> list | None:
    """``wrenches`` as a list of :class:`~graspcore.WrenchSystem` when it is a sequence of them
    (``None`` for an array); a lone system, or ``bisense`` beside systems, is an error."""
    from .wrench import WrenchSystem

    if isinstance(wrenches, WrenchSystem):
        raise GraspError("wrenches: pass a (B, n, d) array or a sequence of WrenchSystem")
    if not (isinstance(wrenches, Sequence) and all(isinstance(x, WrenchSystem) for x in wrenches)):
        return None
    if bisense is not None:
        raise GraspError("bisense: not used with a sequence of WrenchSystem")
    return list(wrenches)


def ragged_systems(systems: Sequence[Any], groups: bool) -> Callable[[int, int], tuple]:
    """``chunk(a, b)``: systems ``a..b`` of a sequence of :class:`~graspcore.WrenchSystem` as
    the native ragged batch takes them, copied chunk by chunk: their unisense and bisense
    entries in one flat array each with where each system's end, their dimensions, and, when
    ``groups`` (the hybrid metric), their ``contact`` labels one after the other."""

    def flat(arrays: list[np.ndarray]) -> tuple[np.ndarray, list[int]]:
        ends = np.cumsum([x.size for x in arrays], dtype=np.int64)
        entries = np.concatenate([x.ravel() for x in arrays]) if arrays else np.zeros(0)
        return entries, ends.tolist()

    def chunk(a: int, b: int) -> tuple:
        part = systems[a:b]
        labels = np.concatenate([s.contact for s in part]).tolist() if groups and part else None
        return (
            *flat([s.unisense for s in part]),
            *flat([s.bisense for s in part]),
            [s.dim for s in part],
            labels,
        )

    return chunk
