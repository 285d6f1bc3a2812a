"""The README's usage example runs as written, and says what it computes."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

import graspcore as gc

README = Path(__file__).resolve().parent.parent / "README.md"


def test_the_usage_example_runs_and_its_comments_hold():
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), re.S)
    assert len(blocks) == 1, "README.md should hold one python example"
    scope: dict = {}
    exec(compile(blocks[0], str(README), "exec"), scope)
    c, ws, values = scope["c"], scope["ws"], scope["values"]
    assert c.closed
    np.testing.assert_allclose(ws.grip_matrix() @ c.internal_force, 0.0, atol=1e-12)
    assert np.all(c.internal_force > 0)
    assert scope["q"].closed and scope["q"].value > 0
    assert values.shape == (1000,)
    closed = scope["closed"]
    assert closed.dtype == bool and np.array_equal(values > 0, closed)  # r_hyb > 0 iff closure
    held, wrenches = scope["held"], scope["wrenches"]  # lifting, in the force section
    gravity = [0, 0, -0.1, 0, 0, 0]
    alone = [
        gc.quality(gc.WrenchSystem(w), offset=gravity, ball="force").value for w in wrenches[:50]
    ]
    assert held.shape == (1000,) and np.array_equal(held[:50], alone) and held[closed].max() > 0
