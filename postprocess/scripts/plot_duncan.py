#!/usr/bin/env python3
"""Computed steady wave profile behind the hydrofoil against Duncan's (1983) measurement.

usage: plot_duncan.py [LABEL=]duncan_profile.csv measured.txt out.png data_unit [LABEL=other.csv ...]
  duncan_profile.csv (optionally labelled): x_shifted (m, computed x plus the shift that aligns the first
  troughs), eta (m); measured.txt: x, eta in data_unit metres (comment lines '#');
  further LABEL=file.csv profiles (e.g. other resolutions) are drawn beside it.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) < 5:
        print(__doc__)
        return 2
    unit = float(sys.argv[4])

    def profile(path):
        xs, es = [], []
        with open(path) as f:
            for row in csv.DictReader(f):
                xs.append(float(row["x_shifted"]) * 100)
                es.append(float(row["eta"]) * 100)
        return xs, es

    main_label, main_file = "segwave", sys.argv[1]
    if "=" in main_file:
        main_label, main_file = main_file.split("=", 1)
    xc, ec = profile(main_file)
    others = [(a.split("=", 1)[0], profile(a.split("=", 1)[1])) for a in sys.argv[5:]]
    xm, em = [], []
    with open(sys.argv[2]) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                a, b = line.split()[:2]
                xm.append(float(a) * unit * 100)
                em.append(float(b) * unit * 100)
    fig, ax = plt.subplots(figsize=(10, 3.5))
    lo, hi = min(xm) - 20, max(xm) + 20
    sel = [(x, e) for x, e in zip(xc, ec) if lo <= x <= hi]
    ax.plot([p[0] for p in sel], [p[1] for p in sel], "k-", lw=1.2, label=main_label + " (aligned on the first trough)")
    for (label, (xo, eo)), style in zip(others, ["--", ":", "-."]):
        sel_o = [(x, e) for x, e in zip(xo, eo) if lo <= x <= hi]
        ax.plot([p[0] for p in sel_o], [p[1] for p in sel_o], style, color="0.4", lw=1, label=label)
    ax.plot(xm, em, "o", ms=3, mfc="none", color="tab:red", label="Duncan (1983), measured")
    ax.axhline(0, color="0.7", lw=0.5)
    ax.set_xlabel("x (cm, measurement's origin)")
    ax.set_ylabel("eta (cm)")
    ax.set_title("NACA 0012, c = 20.3 cm, 5 deg, U = 0.8 m/s, h = 21 cm")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(sys.argv[3], dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
