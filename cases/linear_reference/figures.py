#!/usr/bin/env python3
"""The verification figures of docs/linear_reference.md from `segwave linear` runs (needs
matplotlib: Debian's /usr/bin/python3).

Usage: /usr/bin/python3 cases/linear_reference/figures.py [--segwave build/release/cases/segwave]
                                                          [--out out/linear_figures]

docs/figures/linear_convergence.png: Duncan's foil on 32 ... 1024 panels, the distance of each
level from the Richardson value of the three finest (C_L from pressure and from the
circulation, the train amplitude, the pressure drag against g A^2 / 4); the cylinder's train
against the dipole formula as the radius shrinks.
docs/figures/linear_duncan_profile.png: eta(x) of Duncan's foil and the far-field train.
"""
import argparse
import csv
import math
import os

from linear_runs import ROOT, SEGWAVE, run_case, save_figure

G = 9.81


def run(args, name, text):
    return run_case(args.segwave, args.out, name, text)


def duncan(count):
    return ("[body]\nsection = \"naca\"\ndigits = \"0012\"\nchord = 0.203\nalpha_deg = 5.0\ndepth = 0.21\n"
            f"[stream]\nspeed = 0.8\ngravity = 9.81\n[panels]\ncount = {count}\n"
            "[elevation]\nx_from = -1.0\nx_to = 3.0\npoints = 1601\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--segwave", default=SEGWAVE)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "linear_figures"))
    args = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    coarse, _ = run(args, "duncan_128", duncan(128))
    fine, fine_dir = run(args, "duncan_1024", duncan(1024))
    n = [32, 64, 128, 256, 512, 1024]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for key, label in (("lift_coefficient", "C_L (pressure)"), ("circulation_lift_coefficient", "C_L (-2 Gamma / U c)"),
                       ("amplitude", "train amplitude A")):
        levels = coarse["results"][key]["levels"] + fine["results"][key]["levels"]
        ref = fine["results"][key]["extrapolated"]
        ax[0].loglog(n[:-1], [abs(v - ref) / abs(ref) for v in levels[:-1]], marker="o", label=label)
        print(f"{key}: levels {levels}, Richardson {ref:.10g}, order {fine['results'][key]['observed_order']:.3f}")
    fx = coarse["results"]["force_x"]["levels"] + fine["results"]["force_x"]["levels"]
    rr = coarse["results"]["wave_resistance"]["levels"] + fine["results"]["wave_resistance"]["levels"]
    ax[0].loglog(n, [abs(a - b) / b for a, b in zip(fx, rr)], marker="s", label="pressure drag vs g A^2 / 4")
    print("pressure drag / (g A^2 / 4) - 1:", [f"{a / b - 1:.3e}" for a, b in zip(fx, rr)])
    ax[0].loglog(n, [3.0 * (32.0 / k) ** 2 for k in n], "k:", label="slope -2")
    ax[0].set_xlabel("panels")
    ax[0].set_ylabel("relative difference")
    ax[0].set_title("NACA 0012, 5 deg, h/c = 1.034, U = 0.8 m/s")
    ax[0].legend(fontsize=8)

    k0 = G / 0.64
    ratios, ahs = [], [0.4, 0.2, 0.1, 0.05, 0.025]
    for ah in ahs:
        a = ah * 0.4
        j, _ = run(args, f"cylinder_{ah}", f"[body]\nsection = \"circle\"\nradius = {a!r}\ndepth = 0.4\n"
                                          "[stream]\nspeed = 0.8\ngravity = 9.81\n[panels]\ncount = 512\n")
        q = j["results"]["amplitude"]
        dip = 4 * math.pi * k0 * a * a * math.exp(-k0 * 0.4)
        ratios.append(q["extrapolated"] / dip - 1.0)
        print(f"cylinder a/h = {ah}: A = {q['value']:.8g} +- {q['error_bar']:.2g} m, A / dipole - 1 = {ratios[-1]:.4e}")
    ax[1].loglog(ahs, ratios, marker="o", label="panel cylinder (Richardson value)")
    ax[1].loglog(ahs, [ratios[-1] * (x / ahs[-1]) ** 2 for x in ahs], "k:", label="slope 2")
    ax[1].set_xlabel("a / h")
    ax[1].set_ylabel("A / (4 pi k0 a^2 exp(-k0 h)) - 1")
    ax[1].set_title("cylinder, h = 0.4 m, U = 0.8 m/s (k0 h = 6.13)")
    ax[1].legend(fontsize=8)
    save_figure(fig, "linear_convergence.png")

    xs, eta, train = [], [], []
    with open(os.path.join(fine_dir, "eta.csv")) as fh:
        for row in csv.DictReader(fh):
            xs.append(float(row["x"])), eta.append(1e3 * float(row["eta"])), train.append(1e3 * float(row["eta_train"]))
    fig, ax = plt.subplots(figsize=(10, 3.6))
    ax.plot(xs, eta, label="eta(x), linear theory (1024 panels)")
    ax.plot([x for x in xs if x > 0], [t for x, t in zip(xs, train) if x > 0], "--", lw=0.8,
            label="far-field train A cos(k0 x - phase)")
    ax.axvspan(-0.1015, 0.1015, color="grey", alpha=0.2, label="foil (chord 0.203 m)")
    ax.set_xlabel("x (m), mid-chord at 0")
    ax.set_ylabel("eta (mm)")
    ax.set_title("NACA 0012, 5 deg, mid-chord 0.21 m deep, U = 0.8 m/s")
    ax.legend(fontsize=8)
    save_figure(fig, "linear_duncan_profile.png")


if __name__ == "__main__":
    main()
