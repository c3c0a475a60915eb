#!/usr/bin/python3
"""The NACA 0012 case over incidence from Python: segwave.run_case with overrides, the lift
coefficient against thin-airfoil theory, plotted with matplotlib.

    PYTHONPATH=build/release/python /usr/bin/python3 cases/naca0012_steady/incidence_from_python.py out/alpha_py
"""
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import segwave

here = pathlib.Path(__file__).resolve().parent
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/alpha_py")
alphas = [0.0, 2.0, 4.0, 6.0, 8.0]
cl = []
for alpha in alphas:
    r = segwave.run_case(str(here / "input.toml"), str(out / f"alpha_{alpha:g}"), vtk=False,
                         set=["body.points=192", "grid.radial_points=155", f"body.alpha_deg={alpha}"])
    cl.append(r["summary"]["lift_coefficient"])
    print(f"alpha {alpha:4.1f} deg: C_L {cl[-1]:.5f}  (2 pi alpha {2 * math.pi * math.radians(alpha):.5f})")

fig, ax = plt.subplots(figsize=(5, 4))
ax.plot(alphas, cl, "o-", label="segwave (192 x 155 O-grid)")
ax.plot(alphas, [2 * math.pi * math.radians(a) for a in alphas], "--", label="thin airfoil, 2 pi alpha")
ax.set_xlabel("incidence (deg)")
ax.set_ylabel("lift coefficient")
ax.set_title("NACA 0012, steady potential flow")
ax.legend()
ax.grid(True, alpha=0.3)
fig.tight_layout()
fig.savefig(out / "lift.png", dpi=120)
print("wrote", out / "lift.png")
