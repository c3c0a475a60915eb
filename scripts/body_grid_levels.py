#!/usr/bin/env python3
"""Draws levels of a body grid near the body, one panel per level (docs/grid.md).

Usage: body_grid_levels.py OUT.png DIR0 DIR1 ...  (each DIR written by
`segwave body-grid CASE.toml --out DIR --level K`: grid.xyz and quality.json)
Runs with Debian's /usr/bin/python3 (python3-matplotlib, python3-numpy).
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_plot3d(path):
    with open(path) as f:
        tokens = f.read().split()
    n = int(tokens[0])
    dims = [(int(tokens[1 + 2 * b]), int(tokens[2 + 2 * b])) for b in range(n)]
    k = 1 + 2 * n
    blocks = []
    for ni, nj in dims:
        m = ni * nj
        x = np.array(tokens[k:k + m], dtype=float).reshape(nj, ni)
        y = np.array(tokens[k + m:k + 2 * m], dtype=float).reshape(nj, ni)
        k += 2 * m
        blocks.append((x, y))
    return blocks


def main():
    out, dirs = sys.argv[1], sys.argv[2:]
    cols = min(len(dirs), 2)
    rows = (len(dirs) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(6.5 * cols, 3.6 * rows), squeeze=False)
    for ax, d in zip(axes.flat, dirs):
        q = json.load(open(os.path.join(d, "quality.json")))
        for s, (x, y) in enumerate(read_plot3d(os.path.join(d, "grid.xyz"))):
            colour = "tab:blue" if s < 5 else "0.45"  # the ring about the body, the blocks
            ax.plot(x, y, color=colour, lw=0.25)
            ax.plot(x.T, y.T, color=colour, lw=0.25)
        ax.set_xlim(-0.17, 0.17)
        ax.set_ylim(-0.30, -0.13)
        ax.set_aspect("equal")
        ax.set_title(f"level {q['level']}: {q['points']} points, {q['body_points']} on the body, "
                     f"min scaled J at the body {q['body_cells']['min_scaled_jacobian']:.3f}", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(dirs):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(out, dpi=150)


if __name__ == "__main__":
    main()
