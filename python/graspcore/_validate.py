"""Input validation shared by the public API: every bad input becomes a ``ValueError`` (a
:class:`GraspError`) whose message names the argument."""

from __future__ import annotations

import argparse
import math
import os
from typing import Any

import numpy as np

from . import _native

__all__ = ["GraspError", "as_matrix", "as_vector", "as_choice", "as_positive_int"]


#: Invalid input to graspcore (a ``ValueError``); the message names the offending argument.
#: The native module defines it, so that the core's own checks raise it too.
GraspError = _native.GraspError


class InexactWarning(RuntimeWarning):
    """An engine stopped before its bracket closed, at its limits (2 000 000 facets, 100 000
    support queries) or on a set too thin for its tolerances: the result is not exact, and its
    ``bounds`` say how far it is."""


def as_path(path: Any, name: str) -> str:
    """A file path as a string. Only paths are taken: ``open`` reads an integer as a file
    descriptor (0 is standard input, which would wait for it)."""
    text = os.fspath(path) if isinstance(path, (str, os.PathLike)) else None
    if not isinstance(text, str):
        raise GraspError(f"{name}: must be a file path, got {type(path).__name__}")
    return text


def text_lines(path: str, name: str) -> list[str]:
    """The lines of a UTF-8 text file (:func:`as_path`; a byte-order mark, as some editors
    write, is skipped); a file that cannot be read or decoded is a :class:`GraspError`
    naming ``name``."""
    path = as_path(path, name)
    try:
        with open(path, encoding="utf-8-sig") as handle:
            return handle.readlines()
    except OSError as exc:
        raise GraspError(f"{name}: cannot read {path!r} ({exc.strerror or exc})") from None
    except UnicodeDecodeError:
        raise GraspError(f"{name}: {path!r} is not a UTF-8 text file") from None


def as_float_array(x: Any, name: str) -> np.ndarray:
    """``x`` as a float64 array of any shape, or a :class:`GraspError` naming ``name``."""
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError, OverflowError) as exc:  # overflow: an int beyond 1.8e308
        raise GraspError(f"{name}: cannot be converted to a float64 array ({exc})") from None
    return a


def _check_finite(a: np.ndarray, name: str) -> None:
    if not np.isfinite(a).all():  # the method skips numpy's dispatch: ~1.5 us a call
        raise GraspError(f"{name}: contains NaN or inf")


def check_row_norms(a: np.ndarray, name: str) -> None:
    """Rejects rows whose Euclidean norm exceeds the largest float (finite entries near
    1.8e308), as the core does: every measure of them would overflow."""
    big = float(np.abs(a).max(initial=0.0))
    if big <= 1e150:
        return
    with np.errstate(over="ignore"):
        overflows = not np.isfinite(big * np.linalg.norm(a / big, axis=1).max())
    if overflows:
        raise GraspError(
            f"{name}: a row's norm overflows (entries up to {big:.3e}): "
            "divide the rows by a common factor"
        )


def as_matrix(
    x: Any,
    name: str,
    *,
    cols: int | tuple[int, ...] | None = None,
    allow_empty: bool = True,
    min_cols: int = 1,
) -> np.ndarray:
    """A C-contiguous float64 ``(rows, cols)`` array, finite, with the requested column count."""
    a = as_float_array(x, name)
    if a.ndim == 1 and a.size == 0:
        a = a.reshape(0, cols if isinstance(cols, int) else 0)
    if a.ndim != 2:
        raise GraspError(f"{name}: must be a 2-D array, got shape {a.shape}")
    if cols is not None:
        allowed = (cols,) if isinstance(cols, int) else cols
        if a.shape[1] not in allowed and not (a.shape[0] == 0 and a.shape[1] == 0):
            want = " or ".join(str(c) for c in allowed)
            raise GraspError(f"{name}: must have {want} columns, got shape {a.shape}")
    elif a.shape[1] < min_cols and a.shape[0] > 0:
        raise GraspError(f"{name}: must have at least {min_cols} column(s), got shape {a.shape}")
    if not allow_empty and a.shape[0] == 0:
        raise GraspError(f"{name}: must not be empty")
    _check_finite(a, name)
    return np.ascontiguousarray(a)


def as_vector(x: Any, name: str, *, length: int | None = None) -> np.ndarray:
    """A finite float64 vector, optionally of a given length."""
    a = as_float_array(x, name)
    if a.ndim != 1:
        raise GraspError(f"{name}: must be a 1-D array, got shape {a.shape}")
    if length is not None and a.shape[0] != length:
        raise GraspError(f"{name}: must have length {length}, got {a.shape[0]}")
    _check_finite(a, name)
    return np.ascontiguousarray(a)


def as_scalar(x: Any, name: str, *, minimum: float | None = None, strict: bool = False) -> float:
    """A finite float, optionally bounded below (strictly or not). Text and bools are not
    numbers here (``mu="0.5"`` and ``mu=True`` were read as 0.5 and 1)."""
    if isinstance(x, (str, bytes, bool, np.bool_)):
        raise GraspError(f"{name}: must be a number, got {x!r}")
    try:
        v = float(x)
    except OverflowError:
        raise GraspError(f"{name}: must be finite, got an integer beyond the floats") from None
    except (TypeError, ValueError):
        raise GraspError(f"{name}: must be a number, got {x!r}") from None
    if not math.isfinite(v):
        raise GraspError(f"{name}: must be finite, got {v}")
    if minimum is not None and (v < minimum or (strict and v == minimum)):
        op = ">" if strict else ">="
        raise GraspError(f"{name}: must be {op} {minimum}, got {v}")
    return v


def as_flag(x: Any, name: str) -> bool:
    """A bool (``progress="no"`` was true)."""
    if not isinstance(x, (bool, np.bool_)):
        raise GraspError(f"{name}: must be True or False, got {x!r}")
    return bool(x)


def as_positive_int(x: Any, name: str, *, minimum: int = 1) -> int:
    """An integer >= ``minimum`` (bools are rejected)."""
    if isinstance(x, bool) or not isinstance(x, (int, np.integer)):
        raise GraspError(f"{name}: must be an integer, got {x!r}")
    if x < minimum:
        raise GraspError(f"{name}: must be at least {minimum}, got {x}")
    return int(x)


def renamed(exc: ValueError, old: str, new: str) -> ValueError:
    """``exc`` naming the argument ``new`` where it names ``old`` (a caller's own name for
    the argument it passed on), else ``exc`` itself."""
    message = str(exc)
    if message.startswith(f"{old}: "):
        return GraspError(f"{new}: {message[len(old) + 2 :]}")
    return exc


def as_seed(x: Any) -> int:
    """A random seed: an integer in 0..2**64 (the core's generator takes 64 bits; larger seeds
    were reduced modulo 2**64, so that 2**64 drew the samples of 0)."""
    seed = as_positive_int(x, "seed", minimum=0)
    if seed >= 1 << 64:
        raise GraspError(f"seed: must be below 2**64, got {seed}")
    return seed


# The most surface samples one call draws (2.4 GB of points and normals): more are a mistake,
# and their allocation could exhaust memory instead of failing.
MAX_SAMPLES = 50_000_000


def as_sample_count(n: Any, name: str = "n") -> int:
    """A number of surface samples, 1..:data:`MAX_SAMPLES`."""
    n = as_positive_int(n, name)
    if n > MAX_SAMPLES:
        raise GraspError(f"{name}: {n} samples exceed the limit of {MAX_SAMPLES}")
    return n


def as_choice(x: Any, name: str, choices: tuple[str, ...]) -> str:
    """One of the given strings."""
    if not isinstance(x, str) or x not in choices:
        listed = ", ".join(repr(c) for c in choices)
        raise GraspError(f"{name}: must be one of {listed}, got {x!r}")
    return x


def cli_count(minimum: int):
    """An argparse ``type``: an integer of at least ``minimum``, so that a bad count is
    reported under its option's name (``argument --grasps: ...``)."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be an integer, got {text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"must be at least {minimum}, got {value}")
        return value

    return parse


def cli_vector(text: str) -> list[float]:
    """An argparse ``type``: comma-separated numbers (``x,y,z``), reported under the option's
    name when they are not."""
    try:
        return [float(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be comma-separated numbers, got {text!r}") from None
