"""Plots (matplotlib, an optional extra: ``pip install graspcore[plot]``)."""

from __future__ import annotations

import os
from typing import Any

import numpy as np

__all__ = ["plot_planar_grasp"]


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError:  # pragma: no cover - depends on the environment
        raise ImportError(
            "graspcore.plot needs matplotlib: pip install 'graspcore[plot]'"
        ) from None
    return plt


def plot_planar_grasp(polygon: Any, grasp: Any, path: str | None = None, *, title: str = "") -> Any:
    """Draws a :class:`graspcore.planar.PlanarGrasp`: left, the polygon, the three contacts and
    their normal lines meeting at the centre; right, the unit circle with the three inner
    normals, their triangle (l1) or hexagon (linf) and the residual disk of radius ``rho``.

    Saves to ``path`` when given; returns the matplotlib figure.
    """
    plt = _pyplot()
    p = np.asarray(polygon, dtype=np.float64)
    fig, (ax, axc) = plt.subplots(1, 2, figsize=(10, 4.8))
    closed = np.vstack([p, p[:1]])
    ax.fill(closed[:, 0], closed[:, 1], color="0.9", zorder=0)
    ax.plot(closed[:, 0], closed[:, 1], color="0.2", lw=1.2)
    ax.set_aspect("equal")
    ax.set_title(title or f"rho = {grasp.rho:.4g} ({grasp.metric})")
    t = np.linspace(0.0, 2.0 * np.pi, 200)
    axc.plot(np.cos(t), np.sin(t), color="0.6", lw=1.0)
    axc.set_aspect("equal")
    axc.set_xlim(-1.3, 1.3)
    axc.set_ylim(-1.3, 1.3)
    axc.set_title("normals and residual disk")
    if grasp.edges is not None:
        colors = ["tab:red", "tab:green", "tab:blue"]
        c = grasp.center
        for i in range(3):
            q = grasp.contacts[i]
            ax.plot([q[0], c[0]], [q[1], c[1]], "--", color=colors[i], lw=1.0)
            ax.plot(*q, "o", color=colors[i], ms=7)
            size = 0.08 * float(np.ptp(p, axis=0).max())
            ax.arrow(
                q[0],
                q[1],
                size * grasp.normals[i][0],
                size * grasp.normals[i][1],
                color=colors[i],
                width=size * 0.05,
                length_includes_head=True,
            )
        ax.plot(*c, "k*", ms=10)
        n = grasp.normals
        if grasp.metric == "linf":
            # The zonotope sum_i [0, 1] n_i: its vertices are the n_i and the n_i + n_j
            # (0 and n_1 + n_2 + n_3 are interior when the normals positively span).
            pts = np.vstack([n, n + np.roll(n, -1, axis=0)])
            hull = pts[np.argsort(np.arctan2(pts[:, 1], pts[:, 0]))]
            hull = np.vstack([hull, hull[:1]])
            axc.plot(hull[:, 0], hull[:, 1], color="0.3", lw=1.0)
            axc.set_xlim(-2.2, 2.2)
            axc.set_ylim(-2.2, 2.2)
        else:
            tri = np.vstack([n, n[:1]])
            axc.plot(tri[:, 0], tri[:, 1], color="0.3", lw=1.0)
        for i in range(3):
            axc.annotate(
                "", xy=n[i], xytext=(0, 0), arrowprops={"arrowstyle": "->", "color": colors[i]}
            )
        r = grasp.rho
        axc.fill(r * np.cos(t), r * np.sin(t), color="tab:orange", alpha=0.4)
    else:
        ax.text(0.5, 0.02, "no three-finger closure", transform=ax.transAxes, ha="center")
    fig.tight_layout()
    if path is not None:
        # A path without an extension is written as PNG under that very name (matplotlib
        # would append ".png").
        has_suffix = bool(os.path.splitext(os.fspath(path))[1])
        fig.savefig(path, dpi=100, **({} if has_suffix else {"format": "png"}))
    return fig
