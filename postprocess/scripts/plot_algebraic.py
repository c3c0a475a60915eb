#!/usr/bin/env python3
"""Picture of a multi-surface (algebraic) grid: grid lines and, dashed, the control surfaces
(the algebraic mesh generation report, Figures 8 and 9).

usage: plot_algebraic.py GRID.csv SURFACES.csv OUT.png
  GRID.csv:     i,j,r,x,y      SURFACES.csv: surface,i,x,y
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    g = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1, ndmin=2)
    s = np.loadtxt(sys.argv[2], delimiter=",", skiprows=1, ndmin=2)
    ni, nj = int(g[:, 0].max()) + 1, int(g[:, 1].max()) + 1
    x = g[:, 3].reshape(nj, ni)
    y = g[:, 4].reshape(nj, ni)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 6.5))
    for k in np.unique(s[:, 0]):
        m = s[:, 0] == k
        a1.plot(s[m, 2], s[m, 3], "--", lw=1.2, label=f"P{int(k)}")
        a1.text(s[m, 2][0] - 0.05, s[m, 3][0], f"P{int(k)}", ha="right", va="center", fontsize=8)
    a1.set_title("control surfaces (Fig. 8)")
    a1.set_aspect("equal")
    a1.legend(fontsize=7, loc="lower right")
    for j in range(nj):
        a2.plot(x[j], y[j], "-", color="C0", lw=0.8)
    for i in range(ni):
        a2.plot(x[:, i], y[:, i], "-", color="C1", lw=0.8)
    if nj == 21:
        a2.plot([x[14, 0]], [y[14, 0]], "o", color="C3", ms=6)
        a2.annotate(f"P(4.5, 0) = ({x[14, 0]:.3f}, {y[14, 0]:.3f})", (x[14, 0], y[14, 0]),
                    xytext=(10, -20), textcoords="offset points", fontsize=8, color="C3")
    a2.set_title(f"{ni} x {nj} grid, local piecewise-linear blending (Fig. 9)")
    a2.set_aspect("equal")
    for a in (a1, a2):
        a.set_xlabel("x")
        a.set_ylabel("y")
        a.grid(alpha=0.2)
    fig.tight_layout()
    fig.savefig(sys.argv[3], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
