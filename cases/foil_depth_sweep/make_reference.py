#!/usr/bin/env python3
"""Linear theory for the depth sweep: `segwave linear` (docs/linear_reference.md) for
Duncan's foil (NACA 0012, 5 deg, chord 0.203 m, U = 0.8 m/s) at mid-chord depths h/c = 0.5
to 2.1, written as linear_depth.csv with the column names of the sweep's table, so that the
sweep's [[plot]] draws it: body_grid.depth (m), train.mean_height (crest to trough, 2 A),
train.wave_resistance_per_rho (g A^2 / 4), train.wave_resistance_coefficient,
last_quarter_mean.lift_coefficient (pressure).

usage: make_reference.py [--segwave build/release/cases/segwave]   (about 2 min)
"""
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "linear_reference"))
from linear_runs import arguments, run_case  # noqa: E402

CHORD, U, G = 0.203, 0.8, 9.81


def main():
    args = arguments(__doc__.split("\n")[0], "linear_depth")
    rows = []
    for k in range(17):
        hc = 0.5 + 0.1 * k
        depth = hc * CHORD
        text = (f'[body]\nsection = "naca"\ndigits = "0012"\nchord = {CHORD}\nalpha_deg = 5.0\ndepth = {depth!r}\n\n'
                f"[stream]\nspeed = {U}\ngravity = {G}\n\n[panels]\ncount = {args.panels}\n")
        j, _ = run_case(args.segwave, args.out, f"h{hc:.2f}", text)
        r = j["results"]
        a = r["amplitude"]["value"]
        rows.append({"body_grid.depth": depth, "train.mean_height": 2 * a,
                     "train.wave_resistance_per_rho": r["wave_resistance"]["value"],
                     "train.wave_resistance_coefficient": r["wave_resistance_coefficient"]["value"],
                     "last_quarter_mean.lift_coefficient": r["lift_coefficient"]["value"]})
        print(f"h/c = {hc:.2f}: A = {1e3 * a:.4f} mm, C_L = {rows[-1]['last_quarter_mean.lift_coefficient']:.4f}")
    path = os.path.join(HERE, "linear_depth.csv")
    with open(path, "w", newline="") as fh:
        fh.write(f"# segwave linear, {args.panels} panels: NACA 0012, 5 deg, chord {CHORD} m, U = {U} m/s, g = {G}; "
                 "written by cases/foil_depth_sweep/make_reference.py\n")
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print("wrote", path)


if __name__ == "__main__":
    main()
