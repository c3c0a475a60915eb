#!/usr/bin/python3
"""The wave resistance of a steady train of finite height behind a body (deep water).

The body's drag equals the momentum-flux difference between a section upstream (uniform
stream U, still surface y = 0) and one in the train, at equal mass flux:

    R / rho = mean over a wavelength of [g eta^2 / 2 - int_{-inf}^{eta} (phi_x^2 - phi_y^2) / 2 dy]

with phi the train's perturbation potential in the body's frame (the train stands still
in the stream U at depth). Linear theory gives g H^2 / 16. This script computes the exact
(nonlinear) value for a Stokes wave of height H: the wave by Fourier collocation in the
stream-function form (Fenton 1988, deep water: phi = sum B_j exp(j k y) sin(j k x)), N
modes, continued in height from the linear wave by Newton's method; then, for the height H
of a computed train, the wavenumber at which the Stokes wave of that height stands in the
stream U (its phase speed equals U) and the ratio R / (g H^2 / 16) there.

Checks printed first: the phase speed against Stokes' c = sqrt(g / k) (1 + (k a)^2 / 2)
with a = H / 2, the Bernoulli constant (0: the train's mean level is the still level).

Usage: stokes_resistance.py [--speed U] SUMMARY.json ...   (the runs' summary.json, "train"
figures; U the case's stream, m/s, Duncan's 0.8 by default)
"""
import argparse
import json

import numpy as np
from scipy.optimize import brentq

g = 9.81


def stokes_wave(kH, N=20, k=1.0):
    """Stokes wave of height H = kH / k steady in the stream at depth; its R and the linear value."""
    H = kH / k
    x = np.arange(N + 1) * np.pi / (k * N)  # crest (x = 0) to trough
    j = np.arange(1, N + 1)
    w = np.ones(N + 1)
    w[0] = w[-1] = 0.5

    def residual(z, height):
        B, eta, U, Q, Rb = z[:N], z[N:2 * N + 1], z[2 * N + 1], z[2 * N + 2], z[2 * N + 3]
        E = np.exp(np.outer(eta, j) * k)
        C, S = np.cos(np.outer(x, j) * k), np.sin(np.outer(x, j) * k)
        psi = U * eta + (E * C) @ B  # the surface is a streamline
        px, py = (E * C * j * k) @ B, (E * S * j * k) @ B
        bernoulli = 0.5 * ((U + px) ** 2 + py ** 2) + g * eta - Rb
        return np.concatenate([psi - Q, bernoulli, [np.sum(w * eta) / N, eta[0] - eta[-1] - height]])

    U0 = np.sqrt(g / k)
    z = np.concatenate([np.zeros(N), 0.5 * H * np.cos(k * x), [U0, 0.0, U0 ** 2 / 2]])
    z[0] = -U0 * 0.5 * H  # the linear wave: phi = -U a exp(k y) sin(k x)
    for height in np.linspace(H / 10, H, 10):
        for _ in range(30):
            f = residual(z, height)
            if np.max(np.abs(f)) < 1e-13:
                break
            J = np.array([(residual(z + 1e-8 * e, height) - f) / 1e-8 for e in np.eye(len(z))]).T
            z = z - np.linalg.solve(J, f)
        assert np.max(np.abs(residual(z, height))) < 1e-11, "Newton did not converge"
    B, eta, U, Rb = z[:N], z[N:2 * N + 1], z[2 * N + 1], z[2 * N + 3]
    # eta as its cosine series; the mean of the momentum-flux integrand on a fine grid
    a = np.array([2.0 / N * np.sum(w * eta * np.cos(n * k * x)) for n in range(N + 1)])
    a[0] /= 2
    a[-1] /= 2
    xf = np.linspace(0, np.pi / k, 2001)
    ef = sum(a[n] * np.cos(n * k * xf) for n in range(N + 1))
    jl, jj, bb = np.add.outer(j, j), np.outer(j, j), np.outer(B, B)
    integral = np.array([0.5 * np.sum(bb * jj * k * np.cos(jl * k * xx) * np.exp(jl * k * ee) / jl)
                         for xx, ee in zip(xf, ef)])
    f = g * ef ** 2 / 2 - integral
    wf = np.ones_like(xf)
    wf[0] = wf[-1] = 0.5
    R = np.sum(wf * f) / (len(xf) - 1)
    return {"R": R, "linear": g * H ** 2 / 16, "c": U, "c_linear": U0, "bernoulli": Rb - U ** 2 / 2,
            "last_mode": abs(B[-1] / B[0])}


def main():
    print("Stokes waves (deep water): R / (g H^2 / 16), phase speed c / sqrt(g/k) against 1 + (k a)^2 / 2")
    for kH in (0.1, 0.3, 0.5, 0.6, 0.65):
        s = stokes_wave(kH)
        print(f"  k H {kH:.2f}: R / linear {s['R'] / s['linear']:.5f}, c / c_linear {s['c'] / s['c_linear']:.5f} "
              f"(Stokes {1 + (kH / 2) ** 2 / 2:.5f}), Bernoulli constant {s['bernoulli']:.1e}, "
              f"last mode {s['last_mode']:.0e}")
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speed", type=float, default=0.8)
    ap.add_argument("summaries", nargs="*")
    args = ap.parse_args()
    U = args.speed
    for path in args.summaries:
        with open(path) as f:
            j = json.load(f)
        chord = j["chord"]
        H = j["train"]["mean_height"]
        cw_linear = j["train"]["wave_resistance_coefficient"]
        # the Stokes wave of height H standing in the stream U: sqrt(g / k) (c / c_linear)(k H) = U
        k = brentq(lambda k: np.sqrt(g / k) * (lambda s: s["c"] / s["c_linear"])(stokes_wave(k * H)) - U,
                   0.8 * g / U ** 2, 1.3 * g / U ** 2, xtol=1e-10)
        s = stokes_wave(k * H)
        ratio = s["R"] / s["linear"]
        print(f"{path}: H {100 * H:.3f} cm, k H {k * H:.4f}, Stokes wavelength {100 * 2 * np.pi / k:.2f} cm, "
              f"R / linear {ratio:.4f}: C_W linear {cw_linear:.5f}, Stokes {ratio * cw_linear:.5f} "
              f"(chord {chord} m, U {U} m/s)")


if __name__ == "__main__":
    main()
