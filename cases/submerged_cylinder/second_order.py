#!/usr/bin/env python3
"""Linear and second-order steady theory of the downstream waves of the submerged cylinder
(deep water, body frame, stream U in +x, dipole U a^2 at depth h). Needs numpy.

Usage: python3 second_order.py [a=0.05] [depth=0.4] [speed=0.8] [gravity=9.81]

First order (the dipole and its free-surface images, k0 = g / U^2):
  eta1(x) = -2 a^2 [ PV int_0^inf k e^{-kh} cos(kx) / (k0 - k) dk + pi k0 e^{-k0 h} sin(k0 x) ]
  downstream: -4 pi k0 a^2 e^{-k0 h} sin(k0 x).
Second order, expanding the exact steady conditions about the uniform stream at y = 0:
  U^2 phi2_xx + g phi2_y = F2 = -U dG/dx,
  G = (g/U)^2 [ (eta1 eta1'' + eta1'^2 / 2) / k0^2 + 3/2 eta1^2 ].
A surface forcing F gives the downstream wave Re[c e^{i k0 x}], c = -(2 / (g U)) F^(k0),
F^(k) = int F e^{-ikx} dx; the first order in this form is the forcing of the rigid-lid
double body, F1^(k0) = -2 i pi U^3 k0^2 a^2 e^{-k0 h}. The second-order potential's body
condition is left out (a relative correction of order (a / 2h)^2 to the second-order term).
Prints the linear amplitude, |F2^ / F1^|, their phase difference and the amplitude ratio
|F1^ + F2^| / |F1^| (linear + second order over linear).
"""
import math
import sys

import numpy as np

cfg = dict(a=0.05, depth=0.4, speed=0.8, gravity=9.81)
for arg in sys.argv[1:]:
    k_, v_ = arg.split("=")
    cfg[k_] = float(v_)
a, h, U, g = cfg["a"], cfg["depth"], cfg["speed"], cfg["gravity"]
k0 = g / U**2


def eta1(xs):
    """First-order profile at the points xs: the principal value by subtracting the pole."""
    nk = 8001
    k = np.linspace(0, 2 * k0, nk)
    wk = np.full(nk, k[1] - k[0])
    wk[0] = wk[-1] = wk[0] / 2
    kt = np.linspace(2 * k0, 2 * k0 + 50 / h, 4001)
    wt = np.full(kt.size, kt[1] - kt[0])
    wt[0] = wt[-1] = wt[0] / 2
    out = np.empty_like(xs)
    for i0 in range(0, xs.size, 500):
        xx = xs[i0:i0 + 500, None]
        f = k * np.exp(-k * h) * np.cos(k * xx)
        f0 = k0 * math.exp(-k0 * h) * np.cos(k0 * xx)
        with np.errstate(invalid="ignore", divide="ignore"):
            q = (f - f0) / (k0 - k)
        df0 = math.exp(-k0 * h) * ((1 - k0 * h) * np.cos(k0 * xx) - k0 * xx * np.sin(k0 * xx))
        q[:, nk // 2] = -df0[:, 0]  # the limit at k = k0
        tail = (kt * np.exp(-kt * h) * np.cos(kt * xx) / (k0 - kt)) @ wt
        out[i0:i0 + 500] = -2 * a * a * (q @ wk + tail + math.pi * k0 * math.exp(-k0 * h) * np.sin(k0 * xx[:, 0]))
    return out


L, dx = 12.0, 0.004
x = np.arange(-L, L + dx / 2, dx)
e = eta1(x)
e1 = np.gradient(e, dx)
e2 = np.gradient(e1, dx)
G = (g / U) ** 2 * ((e * e2 + 0.5 * e1**2) / k0**2 + 1.5 * e**2)
taper = np.cos(0.5 * math.pi * np.clip((np.abs(x) - (L - 2)) / 2, 0, 1)) ** 2
F2 = -1j * U * k0 * np.sum(G * taper * np.exp(-1j * k0 * x)) * dx
F1 = -2j * math.pi * U**3 * k0**2 * a * a * math.exp(-k0 * h)
A1 = 2 * abs(F1) / (g * U)
print(f"k0 h = {k0 * h:.3f}, a/h = {a / h:.4f}, linear wavelength = {2 * math.pi / k0:.4f} m")
print(f"linear amplitude 4 pi k0 a^2 exp(-k0 h) = {A1 * 1e3:.4f} mm, eta1(0) = {e[np.argmin(abs(x))] * 1e3:.3f} mm")
print(f"|F2/F1| = {abs(F2 / F1):.4f}, arg(F2/F1) = {np.angle(F2 / F1, deg=True):.1f} deg")
print(f"linear + second order: {abs(F1 + F2) / abs(F1):.4f} x linear = {A1 * abs(F1 + F2) / abs(F1) * 1e3:.4f} mm")
