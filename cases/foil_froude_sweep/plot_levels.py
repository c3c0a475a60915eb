#!/usr/bin/env python3
"""froude_levels.png: R / rho and C_L of Duncan's foil against F from both sweeps, a marker
per level of the body grid (level 0: level0_figures.csv, from sweep.toml's run; levels 1 and 2:
SWEEP_DIR/sweep.csv of sweep_low.toml), with linear theory (linear_froude.csv).

usage: plot_levels.py LOW_SWEEP_DIR|sweep_low.csv [OUT.png]
"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
F_OF_U = 0.7086261557  # 1 / sqrt(9.81 x 0.203)


def rows_of(path):
    with open(path) as f:
        return list(csv.DictReader(r for r in f if not r.startswith("#")))


def main():
    low = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "froude_levels.png")
    pts = [(float(r["froude"]), int(r["level"]), float(r["train.wave_resistance_per_rho"]),
            float(r["last_quarter_mean.lift_coefficient"]))
           for r in rows_of(os.path.join(HERE, "level0_figures.csv"))]
    table = low if os.path.isfile(low) else os.path.join(low, "sweep.csv")
    for r in rows_of(table):
        if int(float(r["exit"])) != 0:
            continue
        pts.append((float(r["free_surface.speed"]) * F_OF_U, int(float(r["body_grid.level"])),
                    float(r["train.wave_resistance_per_rho"]),
                    float(r["last_quarter_mean.lift_coefficient"])))
    lin = rows_of(os.path.join(HERE, "linear_froude.csv"))
    lf = [float(r["froude"]) for r in lin]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, col, k, label, logy in ((axes[0], "train.wave_resistance_per_rho", 2,
                                     "R / rho (m^3/s^2)", True),
                                    (axes[1], "last_quarter_mean.lift_coefficient", 3,
                                     "C_L (last quarter)", False)):
        ax.plot(lf, [float(r[col]) for r in lin], "k-", label="linear theory (segwave linear)")
        for level, marker in ((0, "o"), (1, "s"), (2, "^")):
            sel = sorted(p for p in pts if p[1] == level)
            if sel:
                ax.plot([p[0] for p in sel], [p[k] for p in sel], marker, ms=7,
                        label="level %d" % level)
        ax.axvspan(0.625, 0.85, color="0.9", label="stopped: max_slope (0.65 to 0.8)")
        ax.set_xlabel("F = U / sqrt(g c)")
        ax.set_ylabel(label)
        if logy:
            ax.set_yscale("log")
            ax.set_ylim(1e-12, 1e-2)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("NACA 0012, 5 deg, h/c = 1.034, t = 12 s: against the Froude number")
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    print("wrote", out)


if __name__ == "__main__":
    main()
