#!/usr/bin/env python3
"""Force history of a free-surface run: lift and drag coefficients and the circulation.

usage: plot_forces.py forces.csv out.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    t, cl, cd, g = [], [], [], []
    with open(sys.argv[1]) as f:
        for row in csv.DictReader(f):
            t.append(float(row["time"]))
            cl.append(float(row["lift_coefficient"]))
            cd.append(float(row["drag_coefficient"]))
            g.append(float(row["circulation"]))
    if not t:
        print("plot_forces: no data in", sys.argv[1])
        return 1
    fig, ax = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    ax[0].plot(t, cl, "k-", lw=1)
    ax[0].set_ylabel("C_L")
    ax[1].plot(t, cd, "k-", lw=1)
    ax[1].set_ylabel("C_D (wave)")
    ax[2].plot(t, g, "k-", lw=1)
    ax[2].set_ylabel("Gamma (m^2/s, ccw)")
    ax[2].set_xlabel("t (s)")
    for a in ax:
        a.grid(alpha=0.3)
    # the first samples after an impulsive start carry the added-mass spike: scale to the rest
    if len(cl) > 20:
        for a, v in ((ax[0], cl), (ax[1], cd)):
            tail = v[len(v) // 10:]
            lo, hi = min(tail), max(tail)
            pad = 0.1 * (hi - lo or 1.0)
            a.set_ylim(lo - pad, hi + pad)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
