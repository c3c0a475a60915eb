#!/usr/bin/env python3
"""The downstream amplitude of a run over time (needs numpy): the sinusoid fit of
summary.json (postprocess::fit_sinusoid: level + slope + A sin(k x + p), k within
0.7 to 1.3 k0) over the case's [reference] window, at every output time of
free_surface.csv from t_from on, and the mean and range over them.

Usage: python3 fit_history.py CASE.toml OUT_DIR/free_surface.csv [t_from=12]
"""
import math
import os
import sys
import tomllib

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "linear"))
from linear_steady import fit_sinusoid  # noqa: E402


def main():
    case = tomllib.load(open(sys.argv[1], "rb"))
    t_from = float(sys.argv[3]) if len(sys.argv) > 3 else 12.0
    fs, ref = case["free_surface"], case["reference"]
    g, U = fs.get("gravity", 9.81), fs["speed"]
    k0 = g / U**2
    linear = 4 * math.pi * k0 * ref["radius"] ** 2 * math.exp(-k0 * ref["depth"])
    w0, w1 = ref["window"]
    d = np.loadtxt(sys.argv[2], delimiter=",", skiprows=1)
    amps = []
    print(" time (s)  amplitude (mm)  vs linear  wavelength (m)  rms residual (mm)")
    for t in np.unique(d[:, 0]):
        if t < t_from - 1e-9:
            continue
        r = d[(d[:, 0] == t) & (d[:, 1] >= w0) & (d[:, 1] <= w1)]
        A, k, rms = fit_sinusoid(r[:, 1], r[:, 2], 0.7 * k0, 1.3 * k0)
        amps.append(A)
        print(f"{t:8.3f}  {A * 1e3:14.4f}  {A / linear - 1:+9.3f}  {2 * math.pi / k:14.4f}  {rms * 1e3:17.4f}")
    a = np.array(amps)
    print(f"mean {a.mean() * 1e3:.4f} mm ({a.mean() / linear - 1:+.3f} vs linear {linear * 1e3:.4f} mm), "
          f"range {a.min() * 1e3:.4f} to {a.max() * 1e3:.4f} mm over {len(a)} outputs from t = {t_from} s")


if __name__ == "__main__":
    main()
