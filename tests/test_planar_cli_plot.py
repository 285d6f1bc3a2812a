"""The planar plot (rendered to PNG with Agg) and the ``graspcore planar`` sub-command."""

from __future__ import annotations

import argparse
import json

import matplotlib
import pytest

matplotlib.use("Agg")

from graspcore import _cli_planar  # noqa: E402
from graspcore._planar_examples import example, names  # noqa: E402
from graspcore.planar import optimal_three_finger, read_polygon  # noqa: E402
from graspcore.plot import plot_planar_grasp  # noqa: E402


def _parse(argv):
    parser = argparse.ArgumentParser(prog="graspcore")
    _cli_planar.add_parser(parser.add_subparsers())
    return parser.parse_args(["planar", *argv])


@pytest.mark.parametrize("metric", ["l1", "linf"])
def test_plot_renders_png(tmp_path, metric):
    p = example("star")
    out = tmp_path / "g.png"
    fig = plot_planar_grasp(p, optimal_three_finger(p, metric=metric), str(out))
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 5000
    assert len(fig.axes) == 2
    plot_planar_grasp(example("square"), optimal_three_finger(example("square")), str(out))


def test_cli_example(capsys, tmp_path):
    out = tmp_path / "t.png"
    assert _cli_planar.run(_parse(["--example", "triangle", "--plot", str(out)])) == 0
    text = capsys.readouterr().out
    assert "rho = 0.38268343" in text and out.exists()
    assert _cli_planar.run(_parse(["--example", "hexagon", "--all", "--json"])) == 0
    assert len(json.loads(capsys.readouterr().out)) == 2


def test_cli_plot_path_is_written_as_given_or_refused(capsys, tmp_path):
    """An extension-less path is written as PNG under that name (matplotlib wrote name.png,
    and the command reported the name); a path that cannot be written is an error naming
    --plot (it was a FileNotFoundError traceback)."""
    out = tmp_path / "noext"
    assert _cli_planar.run(_parse(["--example", "triangle", "--plot", str(out)])) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and not (tmp_path / "noext.png").exists()
    for bad in (tmp_path / "missing" / "x.png", tmp_path / "x.xyz"):
        assert _cli_planar.run(_parse(["--example", "triangle", "--plot", str(bad)])) == 2
        assert f"error: --plot: cannot write {bad}" in capsys.readouterr().err


def test_cli_file(capsys, tmp_path):
    f = tmp_path / "poly.txt"
    f.write_text("# a triangle\n0 0\n4, 0   # comma separated\n\n1 3\n")
    assert (read_polygon(str(f)) == example("triangle")).all()
    assert _cli_planar.run(_parse([str(f), "--json", "--metric", "linf"])) == 0
    d = json.loads(capsys.readouterr().out)
    assert abs(d["rho"] - 2**-0.5) < 1e-12 and len(d["contacts"]) == 3
    f.write_bytes(b"\xef\xbb\xbf0 0\n4 0\n1 3\n")  # a byte-order mark first (it was refused)
    assert (read_polygon(str(f)) == example("triangle")).all()
    f.write_text("0 0\n1 x\n")
    assert _cli_planar.run(_parse([str(f)])) == 2
    assert "polygon" in capsys.readouterr().err
    assert _cli_planar.run(_parse([])) == 2
    assert _cli_planar.run(_parse(["--example", "nope"])) == 2


def test_cli_no_closure(capsys):
    for name in names():
        assert _cli_planar.run(_parse(["--example", name])) == 0
    assert "no frictionless" in capsys.readouterr().out
