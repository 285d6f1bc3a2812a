"""Ctrl-C stops a long native call (the core's `interrupt` module)."""

from __future__ import annotations

import signal
import sys
import time

import numpy as np
import pytest
from _planar_helpers import star

import graspcore as gc

pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="needs SIGALRM")


def _interrupted_after(seconds, call):
    """Runs `call` with a SIGALRM after `seconds` whose handler raises KeyboardInterrupt, as
    Python's SIGINT handler does; the time until the call raised."""

    def ctrl_c(signum, frame):
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGALRM, ctrl_c)
    started = time.perf_counter()
    try:
        signal.setitimer(signal.ITIMER_REAL, seconds)
        with pytest.raises(KeyboardInterrupt):
            call()
        return time.perf_counter() - started
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def test_ctrl_c_stops_a_reference_enumeration():
    # 60 wrenches in R⁶: about 4.8e9 steps (just below the limit) on the worker pool, ~15 s.
    rng = np.random.default_rng(0)
    p = rng.normal(size=(6, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    ws = gc.contact_wrenches(p, -p, model="friction", mu=0.5, edges=10)
    elapsed = _interrupted_after(0.3, lambda: gc.quality(ws, "l1", method="brute"))
    assert elapsed < 10.0
    # The next call runs normally.
    assert gc.closure(ws).closed


@pytest.mark.parametrize(("method", "n"), [("brute", 2000), ("arrangement", 6000)])
def test_ctrl_c_stops_the_planar_searches(method, n):
    # The O(n³) reference of section 6 on a 2000-gon and the arrangement sweep (O(n² log n))
    # on a 6000-gon: ~15 s each.
    polygon = star(np.random.default_rng(1), n)
    elapsed = _interrupted_after(
        0.2, lambda: gc.planar.optimal_three_finger(polygon, method=method)
    )
    assert elapsed < 3.0


def test_ctrl_c_stops_an_expansion():
    # Thousands of Gaussian wrenches under linf: the expansion runs to its limits on the
    # calling thread (~2 s). Without the hook the interrupt would be raised after the call.
    ws = gc.WrenchSystem(np.random.default_rng(1).normal(size=(3000, 6)))
    started = time.perf_counter()
    with pytest.warns(gc.InexactWarning):
        gc.quality(ws, "linf")
    whole = time.perf_counter() - started
    assert _interrupted_after(0.1, lambda: gc.quality(ws, "linf")) < 0.1 + 0.5 * whole


def test_ctrl_c_stops_the_basis_enumeration_and_the_antipodal_rays():
    # d(W*) over C(42, 6) bases and 1e6 rays cast on the torus: ~1.5 s each, which ran to the
    # end (they did not poll); each is timed whole first, as the expansion above.
    ws = gc.WrenchSystem(np.random.default_rng(0).normal(size=(42, 6)))
    torus = gc.examples.object("torus")
    for call in (lambda: gc.null_bound(ws), lambda: torus.antipodal_pairs(1_000_000)):
        started = time.perf_counter()
        call()
        whole = time.perf_counter() - started
        assert _interrupted_after(0.2, call) < 0.2 + 0.5 * whole


def test_ctrl_c_stops_the_lps_of_closure_null_and_steinitz():
    # 2·10⁶ wrenches in R⁶: the closure test's and Steinitz's ray-shooting LPs and the null
    # metric's LP (~1-2 s each) ran to the end (the LP solvers did not poll).
    points = np.random.default_rng(0).normal(size=(2_000_000, 6))
    ws = gc.WrenchSystem(points)
    for call in (
        lambda: gc.closure(ws),
        lambda: gc.quality(ws, "null"),
        lambda: gc.qst.steinitz(points),
    ):
        started = time.perf_counter()
        call()
        whole = time.perf_counter() - started
        assert _interrupted_after(0.2, call) < 0.2 + 0.5 * whole


def test_calls_from_other_threads_are_not_watched_and_agree():
    # Only the main thread runs signal handlers, so other threads' calls skip the watch.
    import threading

    ws = gc.contact_wrenches(
        np.vstack([np.eye(3), -np.eye(3)]), -np.vstack([np.eye(3), -np.eye(3)]), mu=0.5, edges=8
    )
    here = [gc.quality(ws, m).value for m in ("l1", "linf")]
    there = []
    worker = threading.Thread(
        target=lambda: there.extend(gc.quality(ws, m).value for m in ("l1", "linf"))
    )
    worker.start()
    worker.join()
    assert there == here
