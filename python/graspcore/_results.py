"""Value equality for the frozen result objects: two results are equal when every field is,
arrays compared element by element (a pickled and reloaded result equals the original)."""

from __future__ import annotations

import dataclasses
import functools

import numpy as np


def frozen(a: np.ndarray, copy: bool = True) -> np.ndarray:
    """A read-only C-contiguous copy of ``a`` (the caller's array stays theirs), or with
    ``copy=False`` ``a`` itself made read-only (an array nobody else holds)."""
    if copy or not a.flags.c_contiguous:
        a = np.array(a, copy=True, order="C")
    a.setflags(write=False)
    return a


class ValueEquality:
    """Mixin for ``@dataclass(frozen=True, eq=False)`` results holding numpy arrays, which the
    generated ``__eq__`` cannot compare. Unhashable, as the arrays are. Their array fields are
    made read-only, as the rest of a frozen result is."""

    def __post_init__(self) -> None:
        for name in _array_fields(type(self)):
            value = getattr(self, name)
            if value is not None and value.flags.writeable:
                object.__setattr__(self, name, frozen(value))

    def __setstate__(self, state: dict) -> None:
        # Unpickling fills the fields without __post_init__: its arrays would be writable.
        for name, value in state.items():
            if isinstance(value, np.ndarray) and value.flags.writeable:
                value = frozen(value, copy=False)
            object.__setattr__(self, name, value)

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return all(
            _same(getattr(self, f.name), getattr(other, f.name))
            for f in dataclasses.fields(self)  # type: ignore[arg-type]
        )

    __hash__ = None  # type: ignore[assignment]


@functools.cache
def _array_fields(cls: type) -> tuple[str, ...]:
    """The fields of a result class annotated as arrays (every quality() call builds a result:
    scanning all its fields each time cost more than the rest of the construction)."""
    return tuple(f.name for f in dataclasses.fields(cls) if "np.ndarray" in str(f.type))


def _same(a: object, b: object) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return isinstance(a, np.ndarray) and isinstance(b, np.ndarray) and np.array_equal(a, b)
    return bool(a == b)
