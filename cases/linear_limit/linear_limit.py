#!/usr/bin/env python3
"""The time-domain solver against the linear reference in the limit of small disturbance
(cases/linear_limit/README.md; needs numpy: /usr/bin/python3 on this machine).

A circular cylinder at a fixed depth with its radius shrinking: for each radius, surface
spacing and body resolution it writes a case (cases/submerged_cylinder/submerged_cylinder.toml
with the radius, depth, surface spacing, body points, level, speed, ramp and end time given
here; the grid from its [body_grid] table: the builder's circle, docs/grid.md), runs
`segwave run` under nice, and compares the downstream train with `segwave linear` for the
same circle (256 panels; the finite-radius linear solution, not the dipole formula; its
profile fitted over the same window as the run's, so that the near field's bias of the window
fit cancels). Per run: the amplitude (the sinusoid fit of summary.json over the [reference]
window), its steadiness over the last two wave periods (the same fit at every output time),
the wavelength measures, and optionally (--counterpart) the steady state of the same
discrete equations without the quadratic terms (cases/submerged_cylinder/linear/
linear_steady.py). --counterpart-only computes that alone (seconds to minutes per grid, no
run). Per grid: the ratio A_run / A_linear and the wavelength extrapolated to a = 0 as
r0 + r2 a^2 (least squares).

A grid is (dx, n, level): the builder's surface_spacing dx and body_points n at level 0, and
the refinement level k (every spacing / 2^k, body points n 2^k).

Usage:
  /usr/bin/python3 cases/linear_limit/linear_limit.py [--out out/linear_limit] [--radii 0.05,0.035]
      [--dx 0.02] [--body-points 96] [--levels 0] [--speed 1.0] [--depth 0.4] [--ramp 6]
      [--end-time 24] [--counterpart | --counterpart-only] [--upstream 6.0]
(--dx, --body-points and --levels take lists: every combination is a grid.) Writes
OUT/results.json and prints the tables of the README. A finished run (its summary.json
present) or counterpart (its counterpart.csv) is not computed again.
"""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CYL = os.path.join(ROOT, "cases", "submerged_cylinder")
BIN = os.path.join(ROOT, "build", "release", "cases")
sys.path.insert(0, os.path.join(CYL, "linear"))
from linear_steady import fit_sinusoid  # noqa: E402


def run(cmd, log):
    with open(log, "w") as f:
        r = subprocess.run(["nice", "-n", "10"] + cmd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)}; see {log}")


def case_text(a, dx, n, level, args, output_every):
    """The committed cylinder case with the builder's parameters, speed, ramp, end time and radius replaced."""
    out = []
    rep = {"radius": f"radius = {a}", "depth": f"depth = {args.depth}", "surface_spacing": f"surface_spacing = {dx}",
           "body_points": f"body_points = {n}", "level": f"level = {level}", "speed": f"speed = {args.speed}",
           "ramp": f"ramp = {args.ramp}", "end_time": f"end_time = {args.end_time}",
           "output_every": f"output_every = {output_every}"}
    if args.upstream:  # the inflow, and the upstream beach's end with it
        rep["upstream"] = f"upstream = {args.upstream}"
    for line in open(os.path.join(CYL, "submerged_cylinder.toml")):
        key = line.split("=")[0].strip()
        if args.upstream and line.startswith("end = -"):
            out.append(f"end = {-args.upstream}\n")
        else:
            out.append(rep[key] + "\n" if key in rep else line)
    return "".join(out)


def zero_crossing_wavelength(x, e):
    """Mean spacing of the crossings of the first one's sense (postprocess::wavelength_measures)."""
    s = np.sign(e)
    idx = np.nonzero(s[1:] != s[:-1])[0]
    xc = x[idx] + (x[idx + 1] - x[idx]) * e[idx] / (e[idx] - e[idx + 1])
    up = e[idx + 1] > e[idx]
    same = xc[up == up[0]]
    return (same[-1] - same[0]) / (len(same) - 1) if len(same) >= 2 else float("nan")


def segwave_linear(d, case_text):
    """`segwave linear` on the case `case_text` into d, unless d holds its summary already:
    (the summary's results, the eta.csv profile as columns x, eta)."""
    if not os.path.exists(os.path.join(d, "summary.json")):
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, "case.toml"), "w") as f:
            f.write(case_text)
        run([os.path.join(BIN, "segwave"), "linear", os.path.join(d, "case.toml"), "--out", d], os.path.join(d, "log.txt"))
    s = json.load(open(os.path.join(d, "summary.json")))
    return s["results"], np.loadtxt(os.path.join(d, "eta.csv"), delimiter=",", skiprows=1)


def linear_reference(out, a, depth, speed):
    results, prof = segwave_linear(os.path.join(out, f"linear_a{a}"),
                                   f'[body]\nsection = "circle"\nradius = {a}\ndepth = {depth}\n\n'
                                   f"[stream]\nspeed = {speed}\ngravity = 9.81\n\n[panels]\ncount = 256\n")
    return results["amplitude"], prof


def counterpart(d, toml, k0, w0=0.6, w1=2.2):
    """The linear steady state of the case's discrete equations: (window amplitude, wavelength, stations, points)."""
    prof = os.path.join(d, "counterpart.csv")
    if not os.path.exists(prof):
        dump = os.path.join(d, "dtn_dump.txt")
        run([os.path.join(BIN, "segwave_dtn_dump"), toml, dump], os.path.join(d, "dump.log"))
        run([sys.executable, os.path.join(CYL, "linear", "linear_steady.py"), toml, dump, "--profile", prof],
            os.path.join(d, "counterpart.log"))
        os.remove(dump)
    p = np.loadtxt(prof, delimiter=",", skiprows=1)
    win = (p[:, 0] >= w0) & (p[:, 0] <= w1)
    A, k, _ = fit_sinusoid(p[win, 0], p[win, 1], 0.7 * k0, 1.3 * k0)
    log = open(os.path.join(d, "dump.log")).read().split()
    return A, 2 * math.pi / k, int(log[0]), int(log[2])


def one_run(out, a, grid, args):
    dx, n, level = grid
    h = dx / 2**level  # the surface spacing of the grid
    d = os.path.join(out, f"dx{dx}_n{n}_k{level}_a{a}" + (f"_up{args.upstream}" if args.upstream else ""))
    os.makedirs(d, exist_ok=True)
    toml = os.path.join(d, "case.toml")
    period = 2 * math.pi * args.speed / 9.81  # lambda / U
    every = max(1, round(period / 4 / (0.5 * 2.8 * h / (math.pi * args.speed))))  # about 4 outputs per period
    with open(toml, "w") as f:
        f.write(case_text(a, dx, n, level, args, every))
    g, U = 9.81, args.speed
    k0 = g / U**2
    w0, w1 = 0.6, 2.2
    res = dict(radius=a, dx=dx, body_points=n, level=level, spacing=h, body_points_level=n * 2**level)
    if args.counterpart or args.counterpart_only:
        A, lam, stations, points = counterpart(d, toml, k0, w0, w1)
        res.update(counterpart_amplitude=A, counterpart_wavelength_fit=lam, stations=stations, points=points)
    if args.counterpart_only:
        return res
    if not os.path.exists(os.path.join(d, "run", "summary.json")):
        run([os.path.join(BIN, "segwave"), "run", toml, "--out", os.path.join(d, "run")], os.path.join(d, "run.log"))
    s = json.load(open(os.path.join(d, "run", "summary.json")))
    fs = np.loadtxt(os.path.join(d, "run", "free_surface.csv"), delimiter=",", skiprows=1)
    times = np.unique(fs[:, 0])
    t_end = times[-1]
    hist = []
    for t in times[times >= t_end - 2 * period - 1e-9]:
        r = fs[(fs[:, 0] == t) & (fs[:, 1] >= w0) & (fs[:, 1] <= w1)]
        hist.append(fit_sinusoid(r[:, 1], r[:, 2], 0.7 * k0, 1.3 * k0)[0])
    hist = np.array(hist)
    res.update(output_every=every, status=s["status"], time=s["time"], steps=s["steps"], stations=s["stations"],
               runtime_seconds=s["runtime_seconds"], amplitude=s["downstream_amplitude"],
               wavelength_fit=s["wavelength"], wavelengths=s.get("wavelengths"),
               steady_range=float((hist.max() - hist.min()) / hist.mean()), steady_outputs=len(hist))
    return res


def extrapolate(a, v):
    """v = v0 + v2 a^2 by least squares: (v0, v2, max residual)."""
    M = np.stack([np.ones(len(a)), np.array(a) ** 2], 1)
    c = np.linalg.lstsq(M, np.array(v), rcond=None)[0]
    return float(c[0]), float(c[1]), float(np.max(np.abs(M @ c - v))) if len(a) > 2 else 0.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "linear_limit"))
    ap.add_argument("--radii", default="0.05,0.035")
    ap.add_argument("--dx", default="0.02")
    ap.add_argument("--body-points", default="96")
    ap.add_argument("--levels", default="0")
    ap.add_argument("--speed", type=float, default=1.0)
    ap.add_argument("--depth", type=float, default=0.4)
    ap.add_argument("--ramp", type=float, default=6.0)
    ap.add_argument("--end-time", type=float, default=24.0)
    ap.add_argument("--counterpart", action="store_true")
    ap.add_argument("--counterpart-only", action="store_true")
    ap.add_argument("--upstream", type=float, default=0.0,
                    help="inflow at x = -UPSTREAM (m) with the upstream beach over -1 .. -UPSTREAM; 0: the case's")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    radii = [float(v) for v in args.radii.split(",")]
    U, g = args.speed, 9.81
    k0 = g / U**2
    lam0 = 2 * math.pi / k0
    results = {"speed": U, "depth": args.depth, "ramp": args.ramp, "end_time": args.end_time,
               "linear_wavelength": lam0, "window": [0.6, 2.2], "grids": {}}
    print(f"U = {U} m/s, h = {args.depth} m, k0 h = {k0 * args.depth:.3f}, 2 pi U^2 / g = {lam0:.5f} m")
    lin = {}
    for a in radii:
        amp, prof = linear_reference(args.out, a, args.depth, U)
        win = (prof[:, 0] >= 0.6) & (prof[:, 0] <= 2.2)
        A_win = fit_sinusoid(prof[win, 0], prof[win, 1], 0.7 * k0, 1.3 * k0)[0]
        # The reference is the same window fit of the linear profile: its near field
        # still biases the window's fit by a few 1e-3 (printed), which cancels this way.
        lin[a] = A_win
        results.setdefault("linear", {})[str(a)] = dict(amplitude=amp, window_fit=A_win)
        print(f"linear a = {a}: A = {1e3 * amp['value']:.5f} +- {1e3 * amp['error_bar']:.1e} mm "
              f"(order {amp.get('observed_order', float('nan')):.2f}); the window fit of its profile "
              f"{A_win / amp['value'] - 1:+.2e}")
    rel = lambda v: f"{v / lam0 - 1:+.2%}" if v else "-"
    grids = [(float(dx), int(n), int(k)) for dx in args.dx.split(",") for n in args.body_points.split(",")
             for k in args.levels.split(",")]
    if args.counterpart_only:
        print("\n| a (m) | surface spacing (m) | body points | stations / grid points | counterpart / linear | "
              "counterpart wavelength vs 2 pi U^2/g |")
        print("|---|---|---|---|---|---|")
    for grid in grids:
        rows = [one_run(args.out, a, grid, args) for a in radii]
        for r in rows:
            if "counterpart_amplitude" in r:
                r["counterpart_ratio"] = r["counterpart_amplitude"] / lin[r["radius"]]
        key = f"dx{grid[0]}_n{grid[1]}_k{grid[2]}"
        results["grids"][key] = {"runs": rows}
        if args.counterpart_only:
            for r in rows:
                print(f"| {r['radius']} | {r['spacing']:.4g} | {r['body_points_level']} | {r['stations']} / "
                      f"{r['points']} | {r['counterpart_ratio']:.4f} | {rel(r['counterpart_wavelength_fit'])} |")
            continue
        print(f"\ngrid {key}: surface spacing {rows[0]['spacing']:.4g} m, {rows[0]['body_points_level']} body points")
        print("| a (m) | a/h | A run (mm) | A linear (mm) | run / linear | steady (range, last 2 periods) | "
              "wavelength: fit / zero-crossing / crest / fitted, vs 2 pi U^2/g | counterpart / linear | wall (s) |")
        print("|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            w = r["wavelengths"] or {}
            cp = f"{r['counterpart_ratio']:.4f}" if "counterpart_ratio" in r else "-"
            r["ratio"] = r["amplitude"] / lin[r["radius"]]
            print(f"| {r['radius']} | {r['radius'] / args.depth:.4f} | {1e3 * r['amplitude']:.4f} | "
                  f"{1e3 * lin[r['radius']]:.4f} | {r['ratio']:.4f} | {r['steady_range']:.2%} ({r['steady_outputs']}) | "
                  f"{rel(r['wavelength_fit'])} / {rel(w.get('zero_crossing'))} / {rel(w.get('crest_to_crest'))} / "
                  f"{rel(w.get('fitted'))} | {cp} | {r['runtime_seconds']:.0f} |")
        a = [r["radius"] for r in rows]
        level = results["grids"][key]
        if len(rows) >= 2:
            r0, r2, res = extrapolate(a, [r["ratio"] for r in rows])
            l0, l2, lres = extrapolate(a, [r["wavelength_fit"] for r in rows])
            level.update(ratio_at_zero=r0, ratio_a2=r2, wavelength_at_zero=l0, wavelength_a2=l2)
            print(f"extrapolated to a = 0 (r0 + r2 a^2): run / linear = {r0:.4f} ({r0 - 1:+.2%}), r2 = {r2:.1f} 1/m^2; "
                  f"wavelength (fit) {l0:.5f} m ({l0 / lam0 - 1:+.2%})" + (f"; residuals {res:.1e}, {lres:.1e}" if len(a) > 2 else ""))
            if all("counterpart_amplitude" in r for r in rows):
                c = [r["counterpart_ratio"] for r in rows]
                q = [r["amplitude"] / r["counterpart_amplitude"] for r in rows]
                q0, q2, qres = extrapolate(a, q)
                level.update(run_over_counterpart=q, run_over_counterpart_at_zero=q0, run_over_counterpart_a2=q2)
                print(f"the linear counterpart / linear: {', '.join(f'{v:.4f}' for v in c)}; run / counterpart: "
                      f"{', '.join(f'{v:.4f}' for v in q)}, extrapolated to a = 0: {q0:.4f} ({q0 - 1:+.2%}), "
                      f"q2 = {q2:.1f} 1/m^2" + (f", residual {qres:.1e}" if len(a) > 2 else ""))
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump(results, f, indent=2)
    print(f"\nwrote {os.path.join(args.out, 'results.json')}")


if __name__ == "__main__":
    main()
