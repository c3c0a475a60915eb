#!/usr/bin/env python3
"""The README tables of the foil sweeps: each point's figures from sweep.csv, the linear
reference at its parameter, and how steady the run ended: the train's mean crest-to-trough
height over 0.5 < x < 2.0 m (behind the depression over the foil, ahead of the train's front;
extrema at least 0.2 lambda0 apart, as postprocess::train_height) at the last output level
and about 2 s earlier, and the spread (max - min) of C_L over the last quarter of the run
(forces.csv).

usage: sweep_tables.py SWEEP_DIR --x KEY [--x-scale S] [--x-name NAME] [--reference ref.csv]
"""
import argparse
import csv
import json
import math
import os

G = 9.81


def rows_of(path):
    with open(path) as f:
        return list(csv.DictReader(r for r in f if not r.startswith("#")))


def mean_height(x, eta, lo, hi, sep):
    pts = [(a, b) for a, b in zip(x, eta) if lo <= a <= hi]
    ext = []  # (x, eta, is_max)
    for k in range(1, len(pts) - 1):
        a, b = pts[k][1] - pts[k - 1][1], pts[k + 1][1] - pts[k][1]
        if not a * b < 0:
            continue
        mx = a > 0
        xv, fv = pts[k]
        if ext and (xv - ext[-1][0] < sep or ext[-1][2] == mx):
            if ext[-1][2] == mx:
                if (fv > ext[-1][1]) if mx else (fv < ext[-1][1]):
                    ext[-1] = (xv, fv, mx)
            else:
                ext.pop()
            continue
        ext.append((xv, fv, mx))
    if len(ext) < 2:
        return math.nan
    return sum(abs(ext[k + 1][1] - ext[k][1]) for k in range(len(ext) - 1)) / (len(ext) - 1)


def steadiness(point_dir, speed, window=(0.5, 2.0), back=2.0):
    prof = {}
    with open(os.path.join(point_dir, "free_surface.csv")) as f:
        for r in csv.DictReader(f):
            prof.setdefault(float(r["time"]), []).append((float(r["x"]), float(r["eta"])))
    times = sorted(prof)
    sep = 0.2 * 2 * math.pi * speed**2 / G
    t1 = times[-1]
    t0 = min(times, key=lambda t: abs(t - (t1 - back)))

    def h(t):
        xs, es = zip(*sorted(prof[t]))
        return mean_height(xs, es, window[0], window[1], sep)

    h1, h0 = h(t1), h(t0)
    cl = []
    with open(os.path.join(point_dir, "forces.csv")) as f:
        for r in csv.DictReader(f):
            if float(r["time"]) >= 0.75 * t1:
                cl.append(float(r["lift_coefficient"]))
    return t0, t1, h0, h1, (max(cl) - min(cl)) if cl else math.nan


def interpolate(ref, key, name, x):
    pts = sorted((float(r[key]), float(r[name])) for r in ref)
    for (a, fa), (b, fb) in zip(pts, pts[1:]):
        if a <= x <= b:
            return fa + (fb - fa) * (x - a) / (b - a)
    return math.nan


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--x", required=True)
    ap.add_argument("--x-scale", type=float, default=1.0)
    ap.add_argument("--x-name", default="")
    ap.add_argument("--reference", default="")
    a = ap.parse_args()
    ref = rows_of(a.reference) if a.reference else []
    print(f"| {a.x_name or a.x} | status | t_end (s) | H (mm) | H linear (mm) | R/rho x 1e4 (m^3/s^2) | R/rho linear x 1e4 | "
          "C_L (last quarter) | C_L linear | H, 0.5 < x < 2 m, at t_end (mm) | the same 2 s earlier | C_L spread, last quarter |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows_of(os.path.join(a.dir, "sweep.csv")):
        x = float(r[a.x])
        d = os.path.join(a.dir, r["dir"])
        with open(os.path.join(d, "log.txt")) as f:
            log = f.read()
        status = "completed" if r["exit"] == "0" else "stopped: slope > 0.6" if "exceeds the limit" in log else "failed"
        speed = float(r["free_surface.speed"]) if "free_surface.speed" in r else 0.8
        try:
            t0, t1, h0, h1, spread = steadiness(d, speed)
        except (OSError, ValueError, KeyError):
            t0 = t1 = h0 = h1 = spread = math.nan
        with open(os.path.join(d, "summary.json")) as fh:
            t_end = json.load(fh)["time"]  # where a stopped run stopped

        def f(v, scale=1.0, digits=3):
            try:
                v = float(v) * scale
            except (TypeError, ValueError):
                return "-"
            return "-" if not math.isfinite(v) else f"{v:.{digits}g}"

        lin = lambda name: interpolate(ref, a.x, name, x) if ref else math.nan  # noqa: E731
        H = r.get("train.mean_height") if r["exit"] == "0" else None
        R = r.get("train.wave_resistance_per_rho") if r["exit"] == "0" else None
        CL = r.get("last_quarter_mean.lift_coefficient") if r["exit"] == "0" else None
        print(f"| {x * a.x_scale:.3g} | {status} | {t_end:.2f} | {f(H, 1e3)} | {f(lin('train.mean_height'), 1e3)} | "
              f"{f(R, 1e4)} | {f(lin('train.wave_resistance_per_rho'), 1e4)} | {f(CL)} | "
              f"{f(lin('last_quarter_mean.lift_coefficient'))} | "
              f"{f(h1, 1e3) if r['exit'] == '0' else '-'} | {f'{f(h0, 1e3)} (t = {t0:.1f} s)' if r['exit'] == '0' else '-'} | "
              f"{f(spread if r['exit'] == '0' else None, 1, 2)} |")


if __name__ == "__main__":
    main()
