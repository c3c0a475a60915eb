#!/usr/bin/env python3
"""The lift part of a thin section's wave train against the linear reference in the limit of
small incidence (README.md; needs numpy: /usr/bin/python3 on this machine).

NACA 0004 (foil.toml) at a fixed depth, at 0 deg and at the incidences given: for each
incidence, depth and builder level it runs `segwave run foil.toml` under nice (the incidence,
depth, level, end time and output interval set with --set), subtracts the 0 deg profile from
the incidence's (the same stations) and fits the train and the local field to that lift part
over the window (fit_train): its amplitude per degree, its steadiness over the last two wave
periods (the range of the same fit over the outputs in them over their mean) and its
wavelength (the fit's 2 pi / k and the zero-crossing measure of the profile less the fitted
local field). The reference is `segwave linear` for the same section, depth and incidences
(512 panels): its lift part per degree (2 |K(alpha) - K(0)| / U, summary.json) and the same
window fit of the difference of its profiles (within 1e-4 of it). Per depth and level the
per-degree amplitude is extrapolated to zero incidence by a straight line in alpha (least
squares), the same for the linear reference.

Usage:
  /usr/bin/python3 cases/lifting_linear_limit/lifting_linear_limit.py [--out out/lifting_linear_limit]
      [--depths 2.0] [--alphas 0.5,1,2] [--digits 0004] [--levels 0] [--end-time 16] [--window 0.6,2.2] [--set KEY=VALUE ...]
      [--at-time T] [--case FILE] [--linear-only] [--history] [--results NAME]
(h/c in --depths, chord 0.203 m; --set is passed to every run, and names the run directories.)
Writes OUT/results.json (or --results NAME) and prints the tables of the README. A finished run (its summary.json
present) is not run again, so levels can be run as separate processes and the table assembled
by a last call with all of them.
"""
import argparse
import json
import math
import os
import sys
import tomllib

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BIN = os.path.join(ROOT, "build", "release", "cases")
sys.path.insert(0, os.path.join(ROOT, "cases", "linear_limit"))
from linear_limit import run, segwave_linear, zero_crossing_wavelength  # noqa: E402

CHORD, U, G = 0.203, 0.8, 9.81
K0 = G / U**2
PERIOD = 2 * math.pi * U / G  # lambda / U
CASE = os.path.join(HERE, "foil.toml")


def linear_profile(out, hc, alpha, digits):
    """`segwave linear` for the NACA section at (h/c, alpha): (lift part per degree (m/deg), circulation, x, eta)."""
    d = os.path.join(out, f"linear_h{hc}_a{alpha}" + ("" if digits == "0004" else f"_naca{digits}"))
    s, p = segwave_linear(d, f'[body]\nsection = "naca"\ndigits = "{digits}"\nchord = {CHORD}\nalpha_deg = {alpha}\n'
                          f"depth = {hc * CHORD}\n\n[stream]\nspeed = {U}\ngravity = {G}\n\n[panels]\ncount = 512\n\n"
                          "[elevation]\nx_from = -1.0\nx_to = 3.0\npoints = 1601\n")
    per_degree = s["lift_part_amplitude_per_degree"] if alpha else None
    return per_degree, s["circulation"]["value"], p[:, 0], p[:, 1]


def fit_train(x, e, w):
    """The train in the window: eta ~ a cos kx + b sin kx + c0 + c2 / x^2 + c3 / x^3, k scanned over
    0.7 .. 1.3 k0 and refined. The powers are the local (non-wave) field's decay behind the body:
    at h/c = 2 that field exceeds the train in the whole window (0.07 mm against 0.036 mm per degree
    at x = 1 m), and on linear theory's profile this fit recovers its far-field train within 1e-4
    where a sinusoid with offset and slope is 2 to 14 % off. Returns (amplitude, 2 pi / k, the
    zero-crossing wavelength of the profile less the fitted local field)."""
    m = (x >= w[0]) & (x <= w[1])
    x, e = x[m], e[m]

    def solve(k):
        M = np.stack([np.cos(k * x), np.sin(k * x), np.ones_like(x), x**-2, x**-3], 1)
        c = np.linalg.lstsq(M, e, rcond=None)[0]
        return float(np.sum((M @ c - e) ** 2)), c

    ks = np.linspace(0.7 * K0, 1.3 * K0, 601)
    for _ in range(3):  # scan, then twice a finer scan around the best
        j = int(np.argmin([solve(k)[0] for k in ks]))
        step = ks[1] - ks[0]
        ks = np.linspace(ks[j] - step, ks[j] + step, 41)
    k = ks[20]
    c = solve(k)[1]
    local = c[2] + c[3] * x**-2 + c[4] * x**-3
    return math.hypot(c[0], c[1]), 2 * math.pi / k, zero_crossing_wavelength(x, e - local)


def out_dir(out, hc, level, alpha, args):
    """The run's directory, named by its depth, level, incidence, --set overrides, section and case file."""
    tag = "".join(f"_{s.replace('=', '').replace('.', '')}" for s in args.set)
    tag += "" if args.digits == "0004" else f"_naca{args.digits}"
    tag += "" if args.case == CASE else "_" + os.path.splitext(os.path.basename(args.case))[0]
    return os.path.join(out, f"h{hc}_k{level}_a{alpha}{tag}")


def one_run(out, hc, level, alpha, args):
    """Runs (if not done); returns {time: (x, eta)} for the outputs of the last two periods, the summary
    and the mean circulation over those periods."""
    d = out_dir(out, hc, level, alpha, args)
    if not os.path.exists(os.path.join(d, "run", "summary.json")):
        os.makedirs(d, exist_ok=True)
        spacing = next((float(v.split("=", 1)[1]) for v in reversed(args.set) if v.startswith("body_grid.surface_spacing=")),
                       0.02)  # the case's level-0 surface spacing unless set
        every = max(1, round(11 * 0.02 / spacing * 2**level))  # about 4 outputs per period (the step goes with the spacing)
        cmd = [os.path.join(BIN, "segwave"), "run", args.case, "--out", os.path.join(d, "run"),
               "--set", f"body_grid.incidence={alpha}", "--set", f"body_grid.depth={hc * CHORD}",
               "--set", f"body_grid.level={level}", "--set", f'body_grid.digits="{args.digits}"', "--set", f"free_surface.end_time={args.end_time}",
               "--set", f"free_surface.output_every={every}"]
        for s in args.set:
            cmd += ["--set", s]
        run(cmd, os.path.join(d, "run.log"))
    s = json.load(open(os.path.join(d, "run", "summary.json")))
    if s["status"] != "completed":
        sys.exit(f"{d}: {s['status']}")
    fs = np.loadtxt(os.path.join(d, "run", "free_surface.csv"), delimiter=",", skiprows=1)
    times = np.unique(fs[:, 0])
    if args.at_time:  # a longer run read as the run to that time (the stepping is causal)
        times = times[times <= args.at_time + 1e-9]
    if not args.history:
        last = times[times >= times[-1] - 2 * PERIOD - 1e-9]
    else:  # every output from the end of the ramp (the steadiness history)
        with open(os.path.join(d, "run", "case.toml"), "rb") as f:
            last = times[times >= tomllib.load(f)["free_surface"]["ramp"] - 1e-9]
    fo = np.genfromtxt(os.path.join(d, "run", "forces.csv"), delimiter=",", names=True)
    m = (fo["time"] >= times[-1] - 2 * PERIOD - 1e-9) & (fo["time"] <= times[-1] + 1e-9)
    return {round(t, 9): (fs[fs[:, 0] == t, 1], fs[fs[:, 0] == t, 2]) for t in last}, s, float(fo["circulation"][m].mean())


def trapped_mode_excitation(ramp, k=K0 / 4):
    """The start-up wave that stays with the body: k0 / 4, whose group velocity is U, at the body-frame
    frequency Omega = sqrt(g k) - k U = g / (4 U) (period 2.05 s). A half-cosine ramp of the speed over `ramp`
    seconds excites it in proportion to |int U'(t) / U Omega / (omega - k U(t)) exp(i (omega t - k X(t))) dt|,
    X the distance travelled (the integral of the source's history by parts); only its ratios between ramps
    are meant (the mode's spatial amplitude is not computed)."""
    if ramp <= 0:
        return math.nan
    omega = math.sqrt(G * k)
    t = np.linspace(0.0, ramp, 20001)
    u = U * (1 - np.cos(math.pi * t / ramp)) / 2
    du = U * math.pi / (2 * ramp) * np.sin(math.pi * t / ramp)
    x = np.concatenate([[0.0], np.cumsum((u[1:] + u[:-1]) / 2 * np.diff(t))])
    f = du / U * (omega - k * U) / (omega - k * u) * np.exp(1j * (omega * t - k * x))
    return float(abs(np.sum((f[1:] + f[:-1]) / 2 * np.diff(t))))


def steadiness_history(amplitudes):
    """{time: amplitude} -> [(t, range over [t - 2 periods, t] over its mean)] for every t at least two periods
    after the first output, and the earliest time from which that range stays below 0.5 % to the end (None if
    it does not)."""
    ts = sorted(amplitudes)
    rows = []
    for t in ts:
        if t < ts[0] + 2 * PERIOD - 1e-9:
            continue
        v = np.array([amplitudes[u] for u in ts if t - 2 * PERIOD - 1e-9 <= u <= t])
        rows.append((t, float(np.ptp(v) / v.mean())))
    first = None
    for t, r in reversed(rows):
        if r >= 0.005:
            break
        first = t
    return rows, first


def line_fit(a, v):
    """v = v0 + v1 alpha by least squares: (v0, v1, max residual)."""
    v1, v0 = np.polyfit(a, v, 1)
    return float(v0), float(v1), float(np.max(np.abs(v0 + v1 * np.array(a) - np.array(v))))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "lifting_linear_limit"))
    ap.add_argument("--depths", default="2.0")
    ap.add_argument("--alphas", default="0.5,1,2")
    ap.add_argument("--digits", default="0004", help="the NACA 4-digit section (the thickness)")
    ap.add_argument("--case", default=CASE, help="the case file (another domain; names the run directories)")
    ap.add_argument("--levels", default="0")
    ap.add_argument("--end-time", type=float, default=16.0)
    ap.add_argument("--window", default="0.6,2.2")
    ap.add_argument("--set", action="append", default=[], help="KEY=VALUE passed to every run")
    ap.add_argument("--at-time", type=float, default=0.0, help="read the runs to this time (s); 0: to their end")
    ap.add_argument("--linear-only", action="store_true")
    ap.add_argument("--results", default="results.json", help="the results file's name in OUT (lift_part_gci.py reads two)")
    ap.add_argument("--history", action="store_true",
                    help="print the steadiness (range over the preceding two periods) at every output after the ramp")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    w = [float(v) for v in args.window.split(",")]
    alphas = [float(v) for v in args.alphas.split(",")]
    lam0 = 2 * math.pi / K0
    rel = lambda v: f"{v / lam0 - 1:+.2%}"  # noqa: E731
    results = {"speed": U, "chord": CHORD, "window": w, "end_time": args.end_time, "set": args.set,
               "linear_wavelength": lam0, "depths": {}}
    print(f"NACA {args.digits}, c = {CHORD} m, U = {U} m/s, 2 pi U^2 / g = {lam0:.5f} m, window {w[0]} .. {w[1]} m")
    for hc in [float(v) for v in args.depths.split(",")]:
        _, c0, x0, e0 = linear_profile(args.out, hc, 0.0, args.digits)
        T_lin = fit_train(x0, e0, w)[0]  # the thickness-only train at 0 deg
        lin = {}
        for a in alphas:
            pd, c, x, e = linear_profile(args.out, hc, a, args.digits)
            A, lw, lz = fit_train(x, e - e0, w)
            lin[a] = dict(per_degree=pd["value"], error_bar=pd["error_bar"], order=pd.get("observed_order"),
                          window_per_degree=A / a, window_wavelength_fit=lw, window_zero_crossing=lz,
                          circulation_per_degree=(c - c0) / a)
        l0, l1, _ = line_fit(alphas, [lin[a]["per_degree"] for a in alphas]) if len(alphas) > 1 else (math.nan,) * 3
        lw0, _, _ = line_fit(alphas, [lin[a]["window_per_degree"] for a in alphas]) if len(alphas) > 1 else (math.nan,) * 3
        res_h = results["depths"][str(hc)] = {"linear": {str(a): v for a, v in lin.items()},
                                              "linear_at_zero": l0, "linear_window_at_zero": lw0, "levels": {}}
        print(f"\nh/c = {hc} (k0 h = {K0 * hc * CHORD:.3f}); linear lift part per degree (mm/deg): "
              + ", ".join(f"{a:g} deg {1e3 * lin[a]['per_degree']:.5f} (window fit {1e3 * lin[a]['window_per_degree']:.5f}, "
                          f"wavelength {rel(lin[a]['window_wavelength_fit'])} / {rel(lin[a]['window_zero_crossing'])})"
                          for a in alphas)
              + f"; at alpha -> 0: {1e3 * l0:.5f} (window {1e3 * lw0:.5f})")
        if args.linear_only:
            continue
        for level in [int(v) for v in args.levels.split(",")]:
            base, s0, g0 = one_run(args.out, hc, level, 0.0, args)
            t_base = max(base)
            if args.history:
                with open(os.path.join(out_dir(args.out, hc, level, 0.0, args), "run", "case.toml"), "rb") as f:
                    ramp = tomllib.load(f)["free_surface"]["ramp"]
                print(f"\nthe k0 / 4 start-up mode's excitation by the ramp ({ramp:g} s): {trapped_mode_excitation(ramp):.4f} "
                      f"(3 s: {trapped_mode_excitation(3.0):.4f}, 6 s: {trapped_mode_excitation(6.0):.4f}, "
                      f"10 s: {trapped_mode_excitation(10.0):.4f})")
            T = np.array([fit_train(x, e, w)[0] for t, (x, e) in base.items() if t >= t_base - 2 * PERIOD - 1e-9])
            if args.history:
                hrows, first = steadiness_history({t: fit_train(x, e, w)[0] for t, (x, e) in base.items()})
                print(f"\nlevel {level}, 0 deg: the thickness-only train's steadiness history (range over the preceding "
                      f"2 periods / mean): " + ", ".join(f"{t:.2f} s {r:.2%}" for i, (t, r) in enumerate(hrows)
                                                         if i == 0 or math.floor(t) != math.floor(hrows[i - 1][0]))
                      + (f"; below 0.5 % from t = {first} s" if first else "; not below 0.5 % at the end"))
            print(f"\nlevel {level}: the thickness-only train at 0 deg, run {1e3 * T[-1]:.5f} mm against linear "
                  f"{1e3 * T_lin:.5f} mm: {T[-1] / T_lin:.4f} (range over the last two periods {np.ptp(T) / T.mean():.2%})")
            rows = []
            for a in alphas:
                outs, s, ga = one_run(args.out, hc, level, a, args)
                t_end = max(outs)
                hist, amp = [], {}
                for t, (x, e) in outs.items():
                    if t in base:
                        assert np.allclose(x, base[t][0]), "the stations differ between incidences"
                        f = fit_train(x, e - base[t][1], w)
                        amp[t] = f[0]
                        if t >= t_end - 2 * PERIOD - 1e-9:
                            hist.append(f)
                if args.history:
                    hrows, first = steadiness_history(amp)
                    print(f"\nlevel {level}, {a:g} deg: steadiness history (range over the preceding 2 periods / mean; "
                          f"lift part per degree / linear)")
                    for i, (t, r) in enumerate(hrows):  # the first output of every second, and the last
                        if i == 0 or math.floor(t) != math.floor(hrows[i - 1][0]) or i == len(hrows) - 1:
                            print(f"  t = {t:6.2f} s: {r:.2%}  ({amp[t] / a / lin[a]['window_per_degree']:.4f})")
                    print(f"  below 0.5 % from t = {first} s to the end" if first else "  not below 0.5 % at the end")
                x, e = outs[t_end]
                A, lw, lz = fit_train(x, e - base[t_end][1], w)
                hist = np.array(hist)  # rows: amplitude, 2 pi / k, zero-crossing wavelength
                rows.append(dict(alpha=a, per_degree=A / a, ratio=A / a / lin[a]["window_per_degree"],
                                 mean_ratio=hist[:, 0].mean() / a / lin[a]["window_per_degree"],
                                 mean_wavelength_fit=hist[:, 1].mean(), mean_zero_crossing=hist[:, 2].mean(),
                                 wavelength_fit=lw, zero_crossing=lz, steady_range=float(np.ptp(hist[:, 0]) / hist[:, 0].mean()),
                                 steady_outputs=len(hist), time=t_end, steps=s["steps"],
                                 stations=s["stations"], runtime_seconds=s["runtime_seconds"],
                                 circulation_ratio=(ga - g0) / a / lin[a]["circulation_per_degree"]))
            res_h["levels"][str(level)] = dict(runs=rows, stations=s0["stations"], time=max(base),
                                               thickness_train=float(T[-1]), thickness_train_linear=T_lin)
            print(f"\nlevel {level} ({s0['stations']} stations), t = {max(base):.2f} s")
            print("| alpha (deg) | lift part per degree, run (mm/deg) | linear, window fit (mm/deg) | run / linear | "
                  "steady over the last 2 periods | run / linear, mean over them | wavelength: fit / zero-crossing, "
                  "vs 2 pi U^2 / g (mean over them) | circulation part, run / linear | wall (s) |")
            print("|---|---|---|---|---|---|---|---|---|")
            for r in rows:
                print(f"| {r['alpha']:g} | {1e3 * r['per_degree']:.5f} | {1e3 * lin[r['alpha']]['window_per_degree']:.5f} | "
                      f"{r['ratio']:.4f} | {r['steady_range']:.2%} ({r['steady_outputs']}) | {r['mean_ratio']:.4f} | "
                      f"{rel(r['wavelength_fit'])} / {rel(r['zero_crossing'])} ({rel(r['mean_wavelength_fit'])} / "
                      f"{rel(r['mean_zero_crossing'])}) | {r['circulation_ratio']:.4f} | {r['runtime_seconds']:.0f} |")
            if len(alphas) < 2:
                continue
            q0, q1, qres = line_fit(alphas, [r["per_degree"] for r in rows])
            r0, r1, rres = line_fit(alphas, [r["ratio"] for r in rows])
            z0, _, _ = line_fit(alphas, [r["zero_crossing"] for r in rows])
            f0, _, _ = line_fit(alphas, [r["wavelength_fit"] for r in rows])
            res_h["levels"][str(level)].update(per_degree_at_zero=q0, per_degree_slope=q1, residual=qres,
                                               ratio_at_zero=r0, ratio_slope=r1, ratio_residual=rres,
                                               zero_crossing_at_zero=z0, wavelength_fit_at_zero=f0)
            print(f"extrapolated to alpha = 0 (v0 + v1 alpha): {1e3 * q0:.5f} mm/deg against linear {1e3 * lw0:.5f} "
                  f"(window; far field {1e3 * l0:.5f}): {q0 / lw0 - 1:+.2%}; slope {q1 / q0:+.4f} 1/deg, residual "
                  f"{qres / q0:.1e}; run / linear {r0:.4f} + {r1:.4f} alpha; wavelength at alpha = 0: fit "
                  f"{rel(f0)}, zero-crossing {rel(z0)}")
    with open(os.path.join(args.out, args.results), "w") as f:
        json.dump(results, f, indent=2)
    print(f"\nwrote {os.path.join(args.out, args.results)}")


if __name__ == "__main__":
    main()
