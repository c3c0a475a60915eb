#!/usr/bin/env python3
"""The two-grid error bar of the lift part (README.md): reads two results files of
lifting_linear_limit.py (--results NAME), the coarse grid's and the fine grid's (surface
spacing, body points and time step halved), and prints per depth and incidence the lift part
per degree over linear theory's on both grids, the difference and the grid convergence index
GCI = Fs |f_fine - f_coarse| / (r^p - 1) with Fs = 3, r = 2 and the formal order p = 2
(Roache's two-grid form: two grids give no observed order), the same for the straight-line
extrapolation to alpha = 0 and for the thickness-only train at 0 deg; and the linear
reference's own panel error bar (its GCI over 128, 256, 512 panels, summary.json).

Usage:
  /usr/bin/python3 cases/lifting_linear_limit/lift_part_gci.py COARSE.json FINE.json
"""
import json
import sys

FS, R, P = 3.0, 2.0, 2.0


def gci(fine, coarse):
    return FS * abs(fine - coarse) / (R**P - 1)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    coarse, fine = (json.load(open(f)) for f in sys.argv[1:])
    for hc, fh in fine["depths"].items():
        ch = coarse["depths"].get(hc)
        if ch is None:
            continue
        for level, fl in fh["levels"].items():
            cl = ch["levels"].get(level)
            if cl is None:
                continue
            print(f"h/c = {hc}, t = {fl['time']:.2f} s (coarse {cl['time']:.2f} s): run / linear of the lift part per degree")
            print("| alpha (deg) | coarse | fine | fine - coarse | GCI (Fs = 3, p = 2) | steady, coarse / fine | "
                  "linear (mm/deg) | linear's panel GCI |")
            print("|---|---|---|---|---|---|---|---|")
            cr = {r["alpha"]: r for r in cl["runs"]}
            for r in fl["runs"]:
                c = cr.get(r["alpha"])
                if c is None:
                    continue
                lin = fh["linear"][str(r["alpha"])]
                print(f"| {r['alpha']:g} | {c['ratio']:.4f} | {r['ratio']:.4f} | {r['ratio'] - c['ratio']:+.4f} | "
                      f"{gci(r['ratio'], c['ratio']):.4f} ({gci(r['ratio'], c['ratio']) / r['ratio']:.1%}) | "
                      f"{c['steady_range']:.2%} / {r['steady_range']:.2%} | {1e3 * lin['per_degree']:.5f} | "
                      f"{lin['error_bar'] / lin['per_degree']:.1e} |")
            if "ratio_at_zero" in fl and "ratio_at_zero" in cl:
                f0, c0 = fl["ratio_at_zero"], cl["ratio_at_zero"]
                print(f"| alpha -> 0 (line) | {c0:.4f} | {f0:.4f} | {f0 - c0:+.4f} | {gci(f0, c0):.4f} "
                      f"({gci(f0, c0) / f0:.1%}) | | {1e3 * fh['linear_at_zero']:.5f} | |")
            ft, ct = (lv["thickness_train"] / lv["thickness_train_linear"] for lv in (fl, cl))
            print(f"| 0 (thickness-only train) | {ct:.4f} | {ft:.4f} | {ft - ct:+.4f} | {gci(ft, ct):.4f} | | "
                  f"{1e3 * fl['thickness_train_linear']:.5f} mm | |")


if __name__ == "__main__":
    main()
