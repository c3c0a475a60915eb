#!/usr/bin/env python3
"""The time-domain solver against the linear reference in the limit of small disturbance
(cases/linear_limit/README.md; needs numpy: /usr/bin/python3 on this machine).

A circular cylinder at a fixed depth with its radius shrinking: for each radius and
surface spacing it writes the deck (cases/submerged_cylinder/make_deck.py, uniform
stations over the body) and a case (cases/submerged_cylinder/submerged_cylinder.toml
with the speed, ramp, end time and radius given here), runs `segwave run` under nice,
and compares the downstream train with `segwave linear` for the same circle (256 panels;
the finite-radius linear solution, not the dipole formula; its profile fitted over the
same window as the run's, so that the near field's bias of the window fit cancels). Per run: the amplitude (the
sinusoid fit of summary.json over the [reference] window), its steadiness over the last
two wave periods (the same fit at every output time), the three wavelength measures, and
optionally (--counterpart) the steady state of the same discrete equations without the
quadratic terms (cases/submerged_cylinder/linear/linear_steady.py). Per spacing: the ratio
A_run / A_linear and the wavelength extrapolated to a = 0 as r0 + r2 a^2 (least squares).

Usage:
  /usr/bin/python3 cases/linear_limit/linear_limit.py [--out out/linear_limit] [--radii 0.05,0.035]
      [--dx 0.02] [--speed 1.0] [--depth 0.4] [--ramp 6] [--end-time 24] [--counterpart]
Writes OUT/results.json and prints the tables of the README. A finished run (its
summary.json present) is not run again.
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


def case_text(deck, a, depth, speed, ramp, end_time, output_every):
    """The committed cylinder case with the grid, speed, ramp, end time and radius replaced."""
    out = []
    for line in open(os.path.join(CYL, "submerged_cylinder.toml")):
        key = line.split("=")[0].strip()
        rep = {"input": f'input = "{deck}"', "speed": f"speed = {speed}", "ramp": f"ramp = {ramp}",
               "end_time": f"end_time = {end_time}", "output_every": f"output_every = {output_every}",
               "radius": f"radius = {a}", "depth": f"depth = {depth}"}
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


def linear_reference(out, a, depth, speed):
    d = os.path.join(out, f"linear_a{a}")
    if not os.path.exists(os.path.join(d, "summary.json")):
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, "case.toml"), "w") as f:
            f.write(f'[body]\nsection = "circle"\nradius = {a}\ndepth = {depth}\n\n'
                    f"[stream]\nspeed = {speed}\ngravity = 9.81\n\n[panels]\ncount = 256\n")
        run([os.path.join(BIN, "segwave"), "linear", os.path.join(d, "case.toml"), "--out", d], os.path.join(d, "log.txt"))
    s = json.load(open(os.path.join(d, "summary.json")))
    prof = np.loadtxt(os.path.join(d, "eta.csv"), delimiter=",", skiprows=1)
    return s["results"]["amplitude"], prof


def one_run(out, a, dx, args):
    name = f"dx{dx}_a{a}"
    d = os.path.join(out, name)
    os.makedirs(d, exist_ok=True)
    deck = os.path.join(d, "deck.inp")
    m = max(5, round(3 * a / dx) + 2)  # stations over the body at the surface spacing
    ymid = round(0.02 + 2 * a, 4)
    toml = os.path.join(d, "case.toml")
    period = 2 * math.pi * args.speed / 9.81  # lambda / U
    every = max(1, round(period / 4 / (0.5 * 2.8 * dx / (math.pi * args.speed))))  # about 4 outputs per period
    if not os.path.exists(os.path.join(d, "run", "summary.json")):
        run([sys.executable, os.path.join(CYL, "make_deck.py"), deck, f"a={a}", f"ymid={ymid}", f"m={m}",
             f"dx={dx}", "x0=-2.5"], os.path.join(d, "deck.log"))
        with open(toml, "w") as f:
            f.write(case_text("deck.inp", a, args.depth, args.speed, args.ramp, args.end_time, every))
        run([os.path.join(BIN, "segwave"), "run", toml, "--out", os.path.join(d, "run")], os.path.join(d, "run.log"))
    s = json.load(open(os.path.join(d, "run", "summary.json")))
    g, U = 9.81, args.speed
    k0 = g / U**2
    w0, w1 = 0.6, 2.2
    fs = np.loadtxt(os.path.join(d, "run", "free_surface.csv"), delimiter=",", skiprows=1)
    times = np.unique(fs[:, 0])
    t_end = times[-1]
    hist = []
    for t in times[times >= t_end - 2 * period - 1e-9]:
        r = fs[(fs[:, 0] == t) & (fs[:, 1] >= w0) & (fs[:, 1] <= w1)]
        hist.append(fit_sinusoid(r[:, 1], r[:, 2], 0.7 * k0, 1.3 * k0)[0])
    hist = np.array(hist)
    res = dict(radius=a, dx=dx, deck=f"a={a} ymid={ymid} m={m} dx={dx} x0=-2.5", output_every=every,
               status=s["status"], time=s["time"], steps=s["steps"], stations=s["stations"],
               runtime_seconds=s["runtime_seconds"], amplitude=s["downstream_amplitude"],
               wavelength_fit=s["wavelength"], wavelengths=s.get("wavelengths"),
               steady_range=float((hist.max() - hist.min()) / hist.mean()), steady_outputs=len(hist))
    if args.counterpart:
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
        res["counterpart_amplitude"] = A
        res["counterpart_wavelength_fit"] = 2 * math.pi / k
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
    ap.add_argument("--speed", type=float, default=1.0)
    ap.add_argument("--depth", type=float, default=0.4)
    ap.add_argument("--ramp", type=float, default=6.0)
    ap.add_argument("--end-time", type=float, default=24.0)
    ap.add_argument("--counterpart", action="store_true")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    radii = [float(v) for v in args.radii.split(",")]
    U, g = args.speed, 9.81
    k0 = g / U**2
    lam0 = 2 * math.pi / k0
    results = {"speed": U, "depth": args.depth, "ramp": args.ramp, "end_time": args.end_time,
               "linear_wavelength": lam0, "window": [0.6, 2.2], "levels": {}}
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
    for dx in [float(v) for v in args.dx.split(",")]:
        rows = [one_run(args.out, a, dx, args) for a in radii]
        print(f"\ndx = {dx} m")
        print("| a (m) | a/h | A run (mm) | A linear (mm) | run / linear | steady (range, last 2 periods) | "
              "wavelength: fit / zero-crossing / crest / fitted, vs 2 pi U^2/g | counterpart / linear | wall (s) |")
        print("|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            w = r["wavelengths"] or {}
            rel = lambda v: f"{v / lam0 - 1:+.2%}" if v else "-"
            cp = f"{r['counterpart_amplitude'] / lin[r['radius']]:.4f}" if "counterpart_amplitude" in r else "-"
            r["ratio"] = r["amplitude"] / lin[r["radius"]]
            print(f"| {r['radius']} | {r['radius'] / args.depth:.4f} | {1e3 * r['amplitude']:.4f} | "
                  f"{1e3 * lin[r['radius']]:.4f} | {r['ratio']:.4f} | {r['steady_range']:.2%} ({r['steady_outputs']}) | "
                  f"{rel(r['wavelength_fit'])} / {rel(w.get('zero_crossing'))} / {rel(w.get('crest_to_crest'))} / "
                  f"{rel(w.get('fitted'))} | {cp} | {r['runtime_seconds']:.0f} |")
        a = [r["radius"] for r in rows]
        level = {"runs": rows}
        if len(rows) >= 2:
            r0, r2, res = extrapolate(a, [r["ratio"] for r in rows])
            l0, l2, lres = extrapolate(a, [r["wavelength_fit"] for r in rows])
            level.update(ratio_at_zero=r0, ratio_a2=r2, wavelength_at_zero=l0, wavelength_a2=l2)
            print(f"extrapolated to a = 0 (r0 + r2 a^2): run / linear = {r0:.4f} ({r0 - 1:+.2%}), r2 = {r2:.1f} 1/m^2; "
                  f"wavelength (fit) {l0:.5f} m ({l0 / lam0 - 1:+.2%})" + (f"; residuals {res:.1e}, {lres:.1e}" if len(a) > 2 else ""))
            if all("counterpart_amplitude" in r for r in rows):
                c = [r["counterpart_amplitude"] / lin[r["radius"]] for r in rows]
                q = [r["amplitude"] / r["counterpart_amplitude"] for r in rows]
                q0, q2, qres = extrapolate(a, q)
                level.update(counterpart_ratio=c, run_over_counterpart=q, run_over_counterpart_at_zero=q0,
                             run_over_counterpart_a2=q2)
                print(f"the linear counterpart / linear: {', '.join(f'{v:.4f}' for v in c)}; run / counterpart: "
                      f"{', '.join(f'{v:.4f}' for v in q)}, extrapolated to a = 0: {q0:.4f} ({q0 - 1:+.2%}), "
                      f"q2 = {q2:.1f} 1/m^2" + (f", residual {qres:.1e}" if len(a) > 2 else ""))
        results["levels"][str(dx)] = level
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump(results, f, indent=2)
    print(f"\nwrote {os.path.join(args.out, 'results.json')}")


if __name__ == "__main__":
    main()
