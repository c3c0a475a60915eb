#!/usr/bin/env python3
"""Linear theory for the Froude sweep: cases/linear_reference/wave_resistance.csv (segwave
linear, 512 panels, NACA 0012 at 5 deg, h/c = 1.034, F = 0.30 .. 1.00) with the column names
of the sweep's table, as linear_froude.csv: free_surface.speed (m/s), train.mean_height
(2 A), train.wave_resistance_per_rho, train.wave_resistance_coefficient,
last_quarter_mean.lift_coefficient.

usage: make_reference.py
"""
import csv
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    src = os.path.join(HERE, "..", "linear_reference", "wave_resistance.csv")
    with open(src) as fh:
        rows = list(csv.DictReader(r for r in fh if not r.startswith("#")))
    out = os.path.join(HERE, "linear_froude.csv")
    with open(out, "w", newline="") as fh:
        fh.write("# from cases/linear_reference/wave_resistance.csv (segwave linear, 512 panels); "
                 "written by cases/foil_froude_sweep/make_reference.py\n")
        w = csv.writer(fh)
        w.writerow(["froude", "free_surface.speed", "train.mean_height", "train.wave_resistance_per_rho",
                    "train.wave_resistance_coefficient", "last_quarter_mean.lift_coefficient"])
        for r in rows:
            w.writerow([r["froude"], r["speed"], repr(2 * float(r["amplitude"])), r["wave_resistance_per_rho"], r["cw"], r["cl"]])
    print("wrote", out)


if __name__ == "__main__":
    main()
