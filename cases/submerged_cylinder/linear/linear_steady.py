#!/usr/bin/env python3
"""Linear steady state of the discrete free-surface equations of a case (needs numpy).

Usage: python3 linear_steady.py CASE.toml DUMP.txt [--no-filter] [--profile OUT.csv]
DUMP.txt from `segwave_dtn_dump CASE.toml DUMP.txt` (build/release/cases/). The
equations are those the time stepping of coupling/free_surface.cpp integrates, with the
quadratic terms dropped and the grid at eta = 0:
    0 = S phi + U w_b - U D eta - nu eta + F eta
    0 = -U D phi - g eta - nu phi + F phi,         ends held at 0,
D the stations' three-point derivative, nu the beaches, F = (smooth5 - I) / (filter_every dt)
the 5- or 7-point filter (filter_points) as a damping rate (dt from the case's courant number as segwave run
computes it). Its solution is what a linear run of the same grid tends to; the ratio of
a `segwave run` result to it is the nonlinear effect on that grid. Prints the sinusoid
fit over the case's [reference] window (as summary.json's downstream_amplitude) and its
ratio to 4 pi k0 a^2 exp(-k0 h).
"""
import math
import sys
import tomllib

import numpy as np


def fit_sinusoid(x, e, k_lo, k_hi):
    """eta ~ c0 + c1 (x - xm) + A sin(k x + p), k scanned (as postprocess::fit_sinusoid)."""
    xm = 0.5 * (x[0] + x[-1])
    best = None
    for k in np.linspace(k_lo, k_hi, 2001):
        M = np.stack([np.cos(k * x), np.sin(k * x), np.ones_like(x), x - xm], 1)
        c = np.linalg.lstsq(M, e, rcond=None)[0]
        r = float(np.sum((M @ c - e) ** 2))
        if best is None or r < best[0]:
            best = (r, k, math.hypot(c[0], c[1]))
    return best[2], best[1], math.sqrt(best[0] / len(x))


def main():
    args = sys.argv[1:]
    case = tomllib.load(open(args[0], "rb"))
    fs, ref = case["free_surface"], case["reference"]
    g, U = fs.get("gravity", 9.81), fs["speed"]
    with open(args[1]) as f:
        n = int(f.readline())
        x = np.array(f.readline().split(), float)
        wb = np.array(f.readline().split(), float)
        S = np.array([f.readline().split() for _ in range(n)], float).T  # S[:, j]: W for phi = e_j
    nu = np.zeros(n)
    for b in case.get("beach", []):
        t = (x - b["start"]) / (b["end"] - b["start"])
        nu += np.where((t > 0) & (t <= 1), b["strength"] * t * t, 0.0)
    N = np.diag(nu)
    every = fs.get("filter_every", 0)
    if every and "--no-filter" not in args:
        dx = np.min(np.diff(x))
        dt = fs.get("courant", 0.5) * min(2.8 / math.sqrt(g * math.pi / dx), 2.8 * dx / (math.pi * U))
        if fs.get("dt", 0.0) > 0:
            dt = fs["dt"]
        Fm = np.eye(n)
        if fs.get("filter_points", 5) == 7:  # smooth7: 1 - ((1 - cos k dx) / 2)^3
            for j in range(3, n - 3):
                Fm[j, j - 3:j + 4] = np.array([1, -6, 15, 44, 15, -6, 1]) / 64.0
            for j in (2, n - 3):  # the 5-point formula next to the ends
                Fm[j, :] = 0
                Fm[j, j - 2:j + 3] = np.array([-1, 4, 10, 4, -1]) / 16.0
        else:  # smooth5: 1 - ((1 - cos k dx) / 2)^2
            for j in range(2, n - 2):
                Fm[j, j - 2:j + 3] = np.array([-1, 4, 10, 4, -1]) / 16.0
        N = N - (Fm - np.eye(n)) / (every * dt)
    D = np.zeros((n, n))
    for j in range(1, n - 1):
        h0, h1 = x[j] - x[j - 1], x[j + 1] - x[j]
        den = h0 * h1 * (h0 + h1)
        D[j, j - 1], D[j, j], D[j, j + 1] = -h1 * h1 / den, (h1 * h1 - h0 * h0) / den, h0 * h0 / den
    Z = np.zeros((2 * n, 2 * n))
    rhs = np.zeros(2 * n)
    Z[:n, :n], Z[:n, n:], rhs[:n] = S, -(U * D + N), -U * wb
    Z[n:, :n], Z[n:, n:] = -(U * D + N), -g * np.eye(n)
    for r in (0, n - 1):  # the end stations are held at rest
        Z[r, :], Z[r, n + r], rhs[r] = 0, 1, 0
        Z[n + r, :], Z[n + r, r], rhs[n + r] = 0, 1, 0
    sol = np.linalg.solve(Z, rhs)
    phi, eta = sol[:n], sol[n:]
    if "--profile" in args:
        out = args[args.index("--profile") + 1]
        np.savetxt(out, np.stack([x, eta, phi], 1), delimiter=",", header="x,eta,phi_s", comments="")
    k0 = g / U**2
    a, h = ref["radius"], ref["depth"]
    linear = 4 * math.pi * k0 * a * a * math.exp(-k0 * h)
    w0, w1 = ref["window"]
    m = (x >= w0) & (x <= w1)
    A, k, rms = fit_sinusoid(x[m], eta[m], 0.7 * k0, 1.3 * k0)
    print(f"{n} stations; linear steady of the discrete equations{' (no filter)' if '--no-filter' in args else ''}: "
          f"amplitude {A * 1e3:.4f} mm = {A / linear:.4f} x linear theory ({linear * 1e3:.4f} mm), "
          f"k/k0 = {k / k0:.4f}, wavelength {2 * math.pi / k:.4f} m, fit rms residual {rms * 1e3:.4f} mm")


if __name__ == "__main__":
    main()
