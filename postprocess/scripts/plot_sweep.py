#!/usr/bin/env python3
"""Figures of a sweep against a swept parameter: one panel per figure, the points of
sweep.csv (failed points left out) and, optionally, a reference curve (e.g. linear theory)
from a CSV with columns of the same names.

usage: plot_sweep.py sweep.csv out.png --x KEY --y FIGURE [FIGURE ...]
                     [--x-scale S] [--x-label TEXT] [--title TEXT]
                     [--reference ref.csv] [--reference-label TEXT] [--log-y FIGURE ...]
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return math.nan
    return v


def read(path):
    with open(path) as f:
        return list(csv.DictReader(row for row in f if not row.startswith("#")))


def main():
    p = argparse.ArgumentParser(description="sweep figures against a swept parameter")
    p.add_argument("table")
    p.add_argument("png")
    p.add_argument("--x", required=True)
    p.add_argument("--y", nargs="+", required=True)
    p.add_argument("--x-scale", type=float, default=1.0)
    p.add_argument("--x-label", default="")
    p.add_argument("--title", default="")
    p.add_argument("--reference", default="")
    p.add_argument("--reference-label", default="reference")
    p.add_argument("--log-y", nargs="+", default=[], help="figures drawn on a logarithmic axis")
    a = p.parse_args()
    rows = [r for r in read(a.table) if r.get("exit") == "0"]
    if not rows:
        print("plot_sweep: no completed point in", a.table)
        return 1
    if a.x not in rows[0]:
        print("plot_sweep: no column", a.x, "in", a.table)
        return 1
    ref = read(a.reference) if a.reference else []
    fig, axes = plt.subplots(len(a.y), 1, figsize=(7, 2.6 * len(a.y) + 0.6), sharex=True, squeeze=False)
    for ax, name in zip(axes[:, 0], a.y):
        pts = sorted((number(r[a.x]) * a.x_scale, number(r.get(name))) for r in rows)
        pts = [(x, y) for x, y in pts if math.isfinite(x) and math.isfinite(y)]
        if ref and name in ref[0] and a.x in ref[0]:
            line = sorted((number(r[a.x]) * a.x_scale, number(r[name])) for r in ref)
            line = [(x, y) for x, y in line if math.isfinite(x) and math.isfinite(y)]
            ax.plot([x for x, _ in line], [y for _, y in line], "b-", lw=1, label=a.reference_label)
        ax.plot([x for x, _ in pts], [y for _, y in pts], "ko-", ms=4, lw=0.8, label="segwave")
        ax.set_ylabel(name)
        if name in a.log_y:
            ax.set_yscale("log")
        ax.grid(alpha=0.3)
        if ref:
            ax.legend(fontsize=8)
    axes[-1, 0].set_xlabel(a.x_label or a.x)
    if a.title:
        axes[0, 0].set_title(a.title)
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
