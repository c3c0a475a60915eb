#!/usr/bin/env python3
"""Picture of a DPAC point distribution: the curve with its points, and the same
distribution on [0, 1] (as DPAC displayed it), plus the spacing along the curve.

usage: plot_distribution.py POINTS CURVE_SAMPLE OUT.png [TITLE]
  POINTS:       columns i t s x y (CSV with a header, or text with '#' comments)
  CURVE_SAMPLE: columns x y (the curve drawn densely)
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def load(path):
    with open(path) as f:
        first = f.readline()
    if first.startswith("i,"):
        return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return np.loadtxt(path, comments="#", ndmin=2)


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    pts = load(sys.argv[1])
    curve = np.loadtxt(sys.argv[2], comments="#", ndmin=2)
    title = sys.argv[4] if len(sys.argv) > 4 else "point distribution"
    t, s, x, y = pts[:, 1], pts[:, 2], pts[:, 3], pts[:, 4]
    fig = plt.figure(figsize=(9, 7))
    grid = fig.add_gridspec(3, 1, height_ratios=[4, 0.6, 1.6])
    ax = fig.add_subplot(grid[0])
    ax.plot(curve[:, 0], curve[:, 1], "-", color="0.6", lw=1, label="curve")
    ax.plot(x, y, "o", ms=3, color="C0", label=f"{len(x)} points")
    ax.plot(x[:1], y[:1], "s", ms=6, color="C3", label="first point")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title)
    ax1 = fig.add_subplot(grid[1])
    ax1.plot([0, 1], [0, 0], "-", color="0.6")
    ax1.plot(t, np.zeros_like(t), "|", ms=14, color="C0")
    ax1.set_xlim(-0.02, 1.02)
    ax1.set_yticks([])
    ax1.set_xlabel("distribution on [0, 1]")
    ax2 = fig.add_subplot(grid[2])
    ds = np.diff(s)
    ax2.plot(np.arange(1, len(ds) + 1), ds, ".-", color="C2")
    ax2.set_xlabel("interval")
    ax2.set_ylabel("spacing (curve length)")
    ax2.set_yscale("log" if ds.max() > 20 * ds.min() else "linear")
    fig.tight_layout()
    fig.savefig(sys.argv[3], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
