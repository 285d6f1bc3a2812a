"""Batch scoring, the CLI, and the native module's stubs."""

from __future__ import annotations

import ast
import multiprocessing
import pathlib
import signal
import subprocess
import sys
import time
import warnings

import numpy as np
import pytest

import graspcore as gc
from graspcore import _native
from graspcore.cli import main
from oracles import sphere_grasp


def _parallel_scores(arr, ws):
    """What a forked child computes in parallel: batches on every kind of pool, an enumeration."""
    return [
        gc.quality_batch(arr).tolist(),
        gc.quality_batch(arr, workers=2).tolist(),
        gc.quality(ws, "l1", method="brute").value,
    ]


def _score_in_child(queue, arr, ws):
    queue.put(_parallel_scores(arr, ws))


@pytest.mark.skipif(
    "fork" not in multiprocessing.get_all_start_methods(), reason="needs the fork start method"
)
def test_parallel_work_in_a_forked_child_does_not_hang(rng):
    # A child forked after the parent's pools started inherits no threads (multiprocessing's
    # default on Linux before Python 3.14): rayon's global pool waited forever there.
    arr = rng.normal(size=(200, 9, 3))
    ws = sphere_grasp(rng, 3, 3)
    parent = _parallel_scores(arr, ws)
    ctx = multiprocessing.get_context("fork")
    queue = ctx.Queue()
    child = ctx.Process(target=_score_in_child, args=(queue, arr, ws))
    child.start()
    child.join(60)
    if child.is_alive():
        child.kill()
        pytest.fail("parallel scoring hung in a forked child")
    assert child.exitcode == 0
    assert queue.get(timeout=5) == parent


_LONG_BATCH = """
import numpy as np, graspcore as gc
from oracles import sphere_grasp
ws = sphere_grasp(np.random.default_rng(1), 6, 8)
arr = np.repeat(ws.unisense[None], 4000, axis=0)  # l2: minutes of work in one native call
print("scoring", flush=True)
gc.quality_batch(arr, "l2")
print("finished", flush=True)
"""


@pytest.mark.skipif(sys.platform == "win32", reason="needs SIGINT")
def test_ctrl_c_stops_a_long_batch():
    # A real SIGINT to a child process: the native call runs Python's signal handlers
    # (graspcore's `interrupt` module), and the batch is scored in chunks of ~0.1 s besides.
    # Uninterrupted, it would run for minutes.
    child = subprocess.Popen(
        [sys.executable, "-c", _LONG_BATCH],
        cwd=pathlib.Path(__file__).parent,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        assert child.stdout.readline().strip() == "scoring"
        time.sleep(0.5)
        child.send_signal(signal.SIGINT)
        _, err = child.communicate(timeout=30)
    finally:
        child.kill()
    assert "KeyboardInterrupt" in err
    assert child.returncode != 0


def test_batch_equals_single_and_ignores_workers(rng):
    arr = rng.normal(size=(40, 9, 3))
    one = np.array([gc.quality(gc.WrenchSystem(a)).value for a in arr])
    for workers in (1, 2, None):
        np.testing.assert_array_equal(gc.quality_batch(arr, workers=workers), one)
    ragged = [sphere_grasp(rng, int(rng.integers(2, 4)), 3) for _ in range(10)]
    vals = gc.quality_batch(ragged, "linf")
    np.testing.assert_array_equal(vals, [gc.quality(w, "linf").value for w in ragged])
    np.testing.assert_array_equal(gc.quality_batch(arr, progress=True), one)
    bi = rng.normal(size=(40, 1, 3))
    with_bi = gc.quality_batch(arr, bisense=bi)
    np.testing.assert_array_equal(
        with_bi, [gc.quality(gc.WrenchSystem(a, b)).value for a, b in zip(arr, bi)]
    )
    # a shared offset (gravity) in both batch forms equals quality(offset=) grasp by grasp
    g = np.array([0.0, 0.0, -0.2])
    np.testing.assert_array_equal(
        gc.quality_batch(arr, offset=g, workers=2),
        [gc.quality(gc.WrenchSystem(a), offset=g).value for a in arr],
    )
    g6 = np.array([0.0, 0.0, -0.2, 0.01, 0.0, 0.0])
    np.testing.assert_array_equal(
        gc.quality_batch(ragged, "hybrid", offset=g6),
        [gc.quality(w, "hybrid", offset=g6).value for w in ragged],
    )
    with pytest.raises(ValueError, match="offset"):
        gc.quality_batch(arr, offset=[1.0, 2.0])


def test_batch_targets_and_balls_equal_single_calls(rng):
    """A task set, an offset, an ellipsoid, a force or torque section, another norm's ball:
    each serves every grasp of both batch forms, which score as quality() does grasp by
    grasp, whatever the workers."""
    systems = [sphere_grasp(rng, 4, 4) for _ in range(24)]
    arr = np.stack([s.unisense for s in systems])
    contacts = np.repeat(np.arange(4), 4)
    m = rng.normal(size=(6, 6))
    ellipsoid = m @ m.T / 6 + 0.1 * np.eye(6)
    task = 0.02 * rng.normal(size=(2, 6))
    targets = [
        dict(ball=ellipsoid),
        dict(ball="force"),
        dict(ball="torque"),
        dict(ball="box"),
        dict(ball=3.0),
        dict(task=task),
        dict(task=task, ball="cross"),
        dict(offset=task[0], ball=ellipsoid),
    ]
    for metric in ("l1", "linf", "hybrid", "l2"):
        for kw in targets:
            if metric == "l2" and "task" in kw:
                continue  # l2 about a task set expands once per task wrench: slow, not new
            groups = contacts if metric == "hybrid" else None
            alone = [gc.quality(s, metric, groups=groups, **kw).value for s in systems]
            assert sum(v > 0 for v in alone) >= 6, (metric, kw, alone)
            for workers in (1, 2):
                dense = gc.quality_batch(arr, metric, groups=groups, workers=workers, **kw)
                np.testing.assert_array_equal(dense, alone, err_msg=f"{metric} {list(kw)}")
            labelled = [gc.WrenchSystem(s.unisense, contact=contacts) for s in systems]
            ragged = gc.quality_batch(labelled if groups is not None else systems, metric, **kw)
            np.testing.assert_array_equal(ragged, alone, err_msg=f"{metric} {list(kw)}")
    # The target is checked once for the whole batch, so an empty batch reports it too.
    empty = np.zeros((0, 16, 6))
    for metric, kw, name in [
        ("l1", dict(ball=np.arange(36.0).reshape(6, 6)), "ball: must be symmetric"),
        ("l1", dict(ball=-np.eye(6)), "ball: must be positive semi-definite"),
        ("sigma_min", dict(ball="box"), "ball: is not defined"),
        ("null", dict(ball=np.eye(6)), "ball: is not defined"),
        ("l1", dict(task=[[np.nan] * 6]), "task: contains NaN"),
        ("l1", dict(task=np.zeros((1, 5))), "task: must have 6 columns"),
        ("l1", dict(task=task, offset=task[0]), "offset: give either"),
    ]:
        for batch in (empty, arr[:2]):
            with pytest.raises(ValueError, match=f"^{name}"):
                gc.quality_batch(batch, metric, **kw)
    mixed = [systems[0], gc.WrenchSystem(rng.normal(size=(8, 3)))]
    with pytest.raises(ValueError, match="^ball: the wrench systems have different dimensions"):
        gc.quality_batch(mixed, ball="box")


def test_ragged_systems_of_mixed_sizes_score_each_as_alone(rng):
    """Systems of 3 and 6 dimensions, with and without bisense wrenches, each with its own
    contact labels: a batch of them (in chunks of 16 and 29) scores each as alone."""
    systems = []
    for i in range(45):
        d = (3, 6)[i % 2]
        n, k = int(rng.integers(d + 1, 3 * d)), int(rng.integers(0, 3))
        bi = rng.normal(size=(k, d)) if k else None
        systems.append(gc.WrenchSystem(rng.normal(size=(n, d)), bi, rng.integers(0, 3, n + k)))
    for metric in ("l1", "linf", "hybrid", "sigma_min"):
        alone = [gc.quality(s, metric).value for s in systems]
        assert min(alone) < max(alone)
        for workers in (1, 2):
            np.testing.assert_array_equal(gc.quality_batch(systems, metric, workers=workers), alone)
    np.testing.assert_array_equal(
        gc.quality_batch(tuple(systems[:5]), "hybrid"),
        [gc.quality(s, "hybrid").value for s in systems[:5]],
    )
    assert gc.quality_batch([], "hybrid").shape == (0,)


def test_demo_runs(capsys):
    assert main(["demo", "--grasps", "60", "--top", "3"]) == 0
    out = capsys.readouterr().out
    assert "force closure" in out and "best 3 grasps" in out
    assert main(["demo", "--object", "cylinder", "--grasps", "20"]) == 0


def test_cli_reports_bad_arguments(capsys):
    assert main(["demo", "--grasps", "10", "--mu", "-1"]) == 2
    assert "mu" in capsys.readouterr().err
    # Counts are checked under their options' names: a negative count of grasps used to be
    # reported as "n: must be at least 1, got -20" (grasps times fingers), a negative --top
    # printed every grasp, and --candidates 0 silently fell back to the default.
    for argv, option in (
        (["demo", "--grasps", "-5"], "--grasps"),
        (["demo", "--fingers", "0"], "--fingers"),
        (["demo", "--top", "-1"], "--top"),
        (["demo", "--edges", "x"], "--edges"),
        (["synth", "--example", "box", "--candidates", "0"], "--candidates"),
        (["synth", "--example", "box", "--fingers", "0"], "--fingers"),
        (["demo", "--seed", "-1"], "--seed"),  # was numpy's "expected non-negative integer"
        (["synth", "--example", "box", "--seed", "-1"], "--seed"),
        (["score", "--center", "a,b", "grasp.txt"], "--center"),  # was "could not convert"
    ):
        with pytest.raises(SystemExit) as exc:
            main(argv)
        assert exc.value.code == 2
        assert f"argument {option}: must be" in capsys.readouterr().err, argv


def test_demo_names_its_grasp_option(capsys):
    """Too many grasps named sample_surface's `n`."""
    assert main(["demo", "--grasps", "100000000000"]) == 2
    assert "graspcore: error: --grasps: 100000000000 grasps of 4 contacts exceed" in (
        capsys.readouterr().err
    )


def test_synth_names_its_finger_option(capsys):
    """optimal_grasp's `fingers` (select's `m`, which the error named) is the command's
    --fingers (K.M.Y. needs 2304 candidates in R⁶)."""
    assert main(["synth", "--example", "box", "--method", "kmy", "--fingers", "3"]) == 2
    assert "graspcore: error: --fingers: the K.M.Y. grid needs" in capsys.readouterr().err
    box = gc.examples.object("box")
    with pytest.raises(ValueError, match="^fingers: the K.M.Y. grid needs"):
        gc.synthesis.optimal_grasp(box, 3, method="kmy")


def test_synth_applies_pieces_to_embedded_objects_and_names_its_example_option(capsys):
    """`synth --example torus --pieces hull` scored the torus itself (--pieces was ignored for
    embedded objects); an unknown example was reported as the argument `name`."""
    assert main(["synth", "--example", "torus", "--pieces", "hull"]) == 0
    torus = gc.examples.object("torus")
    hull = gc.Object(torus.vertices, torus.faces, pieces="hull")
    assert f"object: torus: {hull!r}" in capsys.readouterr().out
    assert main(["synth", "--example", "nope"]) == 2
    assert capsys.readouterr().err.startswith("graspcore: error: --example: unknown object 'nope'")


def test_stubs_match_native_module():
    stub = pathlib.Path(gc.__file__).with_name("_native.pyi")
    tree = ast.parse(stub.read_text())
    stubbed = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    native = {n for n in dir(_native) if not n.startswith("_") and callable(getattr(_native, n))}
    assert stubbed == native


def test_native_errors_are_value_errors():
    with pytest.raises(ValueError):
        _native.quality(np.zeros((3, 2)), np.zeros((1, 5)), "l1", "auto", None)


def test_commands_report_warnings_in_one_line(tmp_path, capsys, monkeypatch):
    """An InexactWarning reaches the user as `graspcore: warning: ...` (it was Python's
    `file:line: InexactWarning: ...` and the source line)."""
    f = tmp_path / "grasp.txt"
    f.write_text("0 0 1 0 0 -1\n0 0 -1 0 0 1\n1 0 0 -1 0 0\n-1 0 0 1 0 0\n")
    quality = gc.quality

    def inexact(*args, **kwargs):
        warnings.warn("a bracket wider than promised", gc.InexactWarning, stacklevel=2)
        return quality(*args, **kwargs)

    monkeypatch.setattr(gc, "quality", inexact)
    with warnings.catch_warnings():
        warnings.simplefilter("always")  # as outside pytest, which makes warnings errors
        assert main(["score", str(f), "--metric", "l2"]) == 0
    err = capsys.readouterr().err
    assert "graspcore: warning: a bracket wider than promised" in err and ".py:" not in err


def test_score_contacts_and_wrenches(tmp_path, capsys):
    f = tmp_path / "grasp.txt"
    f.write_text("# x y z nx ny nz\n0 0 1 0 0 -1\n0 0 -1 0 0 1\n1 0 0 -1 0 0\n-1 0 0 1 0 0\n")
    assert main(["score", str(f), "--metric", "l1,linf,null"]) == 0
    out = capsys.readouterr().out
    assert "force closure yes" in out and "null" in out
    assert main(["score", str(f), "--model", "frictionless", "--json"]) == 0
    import json

    data = json.loads(capsys.readouterr().out)
    assert data["closed"] is False and len(data["escape_twist"]) == 6
    w = tmp_path / "w.npy"
    np.save(w, np.vstack([np.eye(3), -np.eye(3)]))
    assert main(["score", str(w), "--wrenches"]) == 0
    assert "0.57735" in capsys.readouterr().out
    # An upper-case suffix was read as text; a complex array lost its imaginary part.
    upper = tmp_path / "W.NPY"
    upper.write_bytes(w.read_bytes())
    assert main(["score", str(upper), "--wrenches"]) == 0
    assert "0.57735" in capsys.readouterr().out
    complex_rows = tmp_path / "complex.npy"
    np.save(complex_rows, np.vstack([np.eye(3), -np.eye(3)]) * (1 + 1j))
    assert main(["score", str(complex_rows), "--wrenches"]) == 2
    assert "holds complex128 numbers, not real ones" in capsys.readouterr().err
    bad = tmp_path / "bad.txt"
    bad.write_text("1 2 x\n")
    assert main(["score", str(bad)]) == 2
    # Exact cones of the same contacts: above every linearisation, soft fingers above those.
    assert main(["score", str(f), "--metric", "l1,exact", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert 0 < data["l1"]["value"] <= data["exact"]["value"]
    soft = ["--model", "soft", "--torsion", "0.3"]
    assert main(["score", str(f), "--metric", "exact", "--json", *soft]) == 0
    assert json.loads(capsys.readouterr().out)["exact"]["value"] > data["exact"]["value"]
    assert main(["score", str(w), "--wrenches", "--metric", "exact"]) == 2
    assert "metric: 'exact' needs contacts, not wrenches" in capsys.readouterr().err
    # Frictionless contacts were reported as wrenches.
    assert main(["score", str(f), "--metric", "exact", "--model", "frictionless"]) == 2
    assert "needs --model friction or soft, not frictionless" in capsys.readouterr().err
    # Rows of different lengths were "not all numbers".
    ragged = tmp_path / "ragged.txt"
    ragged.write_text("0 0 1 0 0 -1\n0 0 -1 0 0\n")
    assert main(["score", str(ragged)]) == 2
    assert "row 2 has 5 numbers, row 1 has 6" in capsys.readouterr().err
    # A torque origin whose first coordinate is negative was taken for an option (exit 2,
    # "expected one argument"); it scores as the same origin written with '='.
    scores = []
    for center in (["--center", "-0.5,0,0"], ["--center=-0.5,0,0"], ["--center", "-.5,0,0"]):
        assert main(["score", str(f), "--json", *center]) == 0
        scores.append(json.loads(capsys.readouterr().out)["l1"]["value"])
    assert scores[0] == scores[1] == scores[2]
    assert main(["score", str(f), "--json", "--center", "0.5,0,0"]) == 0
    assert json.loads(capsys.readouterr().out)["l1"]["value"] != scores[0]


@pytest.mark.parametrize("command", ["score", "planar"])
def test_unreadable_files_are_named_errors(tmp_path, capsys, command):
    """A missing file, a directory, binary text and a pickled .npy: exit status 2 and one line
    naming the argument, not a traceback."""
    binary = tmp_path / "binary.txt"
    binary.write_bytes(bytes(range(128, 256)))
    pickled = tmp_path / "objects.npy"
    np.save(pickled, np.array([{"a": 1}], dtype=object), allow_pickle=True)
    name = "file" if command == "score" else "polygon"
    for path in [tmp_path / "missing.txt", tmp_path, binary, pickled]:
        assert main([command, str(path)]) == 2, path
        err = capsys.readouterr().err
        assert err.startswith(f"graspcore: error: {name}: ") and err.count("\n") == 1, err


def test_a_reader_that_leaves_early_gets_no_traceback():
    """`graspcore demo | head -1`: the demo's 3000 lines outgrow the pipe's buffer, so the
    process writes into a closed pipe."""
    import subprocess
    import sys

    args = [sys.executable, "-m", "graspcore", "demo", "--grasps", "3000", "--top", "3000"]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert proc.stdout.readline().startswith(b"graspcore")
    proc.stdout.close()
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 141
    assert "Traceback" not in err and "BrokenPipe" not in err, err
