#!/usr/bin/env python3
"""The tables of docs/linear_reference.md from `segwave linear` runs.

Usage: python3 cases/linear_reference/tables.py [--segwave build/release/cases/segwave]
                                                [--out out/linear_tables] [--panels 512]

Writes one case file and output directory per run under --out, prints the Markdown tables
(value +- the fine level's GCI, observed order in the panel count), writes the wave
resistance sweep to cases/linear_reference/wave_resistance.csv and, with matplotlib, its
plot to docs/figures/linear_wave_resistance.png. Every figure is the finest level's value
with the error bar of the three levels count/4, count/2, count.
"""
import csv
import math
import os

from linear_runs import ROOT, arguments, run_case, save_figure

G = 9.81
CHORD = 0.203  # Duncan's chord (m)
U_DUNCAN = 0.8


def case_text(body, speed, panels, surface="kelvin"):
    lines = ["[body]"]
    for k, v in body.items():
        lines.append(f'{k} = "{v}"' if isinstance(v, str) else f"{k} = {v!r}")
    lines += ["", "[stream]", f"speed = {speed!r}", f"gravity = {G!r}", f'surface = "{surface}"',
              "", "[panels]", f"count = {panels}", ""]
    return "\n".join(lines)


def run(args, name, body, speed, surface="kelvin"):
    return run_case(args.segwave, args.out, name, case_text(body, speed, args.panels, surface))[0]


def fmt(q, scale=1.0, digits=4):
    """value +- error bar (observed order)."""
    v, e = q["value"] * scale, q["error_bar"] * scale
    p = f"{q['observed_order']:.2f}" if q["converging"] else "n/c"
    return f"{v:.{digits}g} +- {e:.1g} ({p})"


def naca(digits, alpha, depth):
    return dict(section="naca", digits=digits, chord=CHORD, alpha_deg=alpha, depth=depth)


def main():
    args = arguments(__doc__.split("\n")[0], "linear_tables")
    print(f"panels: {args.panels // 4}, {args.panels // 2}, {args.panels} (value +- GCI (observed order))\n")

    # Duncan's foil, and three chords deep.
    print("### NACA 0012 at 5 deg, U = 0.8 m/s, chord 0.203 m\n")
    print("| mid-chord depth | C_L (pressure) | C_L (-2 Gamma / U c) | train amplitude A (mm) | R / rho g c^2 x 1e3 | first trough (mm) | first crest (mm) |")
    print("|---|---|---|---|---|---|---|")
    for label, h in (("0.21 m (h/c = 1.034)", 0.21), ("3 chords (0.609 m)", 3 * CHORD)):
        j = run(args, f"duncan_h{h:.3f}", naca("0012", 5.0, h), U_DUNCAN)
        r, p = j["results"], j.get("profile", {})
        trough = f"{1e3 * p['first_trough']:.3f} at x = {p['first_trough_x']:.3f} m" if "first_trough" in p else "-"
        crest = f"{1e3 * p['first_crest']:.3f} at x = {p['first_crest_x']:.3f} m" if "first_crest" in p else "-"
        print(f"| {label} | {fmt(r['lift_coefficient'])} | {fmt(r['circulation_lift_coefficient'])} | "
              f"{fmt(r['amplitude'], 1e3)} | {fmt(r['wave_resistance'], 1e3 / (G * CHORD**2))} | {trough} | {crest} |")
    j = run(args, "duncan_unbounded", naca("0012", 5.0, 0.21), U_DUNCAN, "unbounded")
    r = j["results"]
    print(f"| unbounded | {fmt(r['lift_coefficient'])} | {fmt(r['circulation_lift_coefficient'])} | - | - | - | - |\n")

    # The lift part of the train per degree, NACA 0004.
    print("### Lift part of the train, NACA 0004 (A(alpha) - A(0) as |K(alpha) - K(0)|), U = 0.8 m/s\n")
    print("| h/c | alpha (deg) | lift part per degree (mm/deg) | total A (mm) | A at alpha = 0 (mm) | C_L |")
    print("|---|---|---|---|---|---|")
    for hc in (1.034, 2.0):
        for alpha in (0.5, 1.0, 2.0):
            j = run(args, f"naca0004_h{hc}_a{alpha}", naca("0004", alpha, hc * CHORD), U_DUNCAN)
            r = j["results"]
            print(f"| {hc} | {alpha} | {fmt(r['lift_part_amplitude_per_degree'], 1e3)} | {fmt(r['amplitude'], 1e3)} | "
                  f"{fmt(r['zero_incidence_amplitude'], 1e3)} | {fmt(r['lift_coefficient'])} |")
    print()

    # Thickness alone: NACA 00xx at zero incidence.
    print("### Thickness-only train, NACA 00xx at alpha = 0, U = 0.8 m/s\n")
    print("| h/c | section | A (mm) | A / t (mm) | C_L (induced by the surface) |")
    print("|---|---|---|---|---|")
    for hc in (1.034, 2.0):
        for xx in ("12", "08", "04", "02", "01"):
            j = run(args, f"naca00{xx}_h{hc}", naca("00" + xx, 0.0, hc * CHORD), U_DUNCAN)
            r = j["results"]
            t = int(xx) / 100.0
            print(f"| {hc} | NACA 00{xx} | {fmt(r['amplitude'], 1e3)} | {fmt(r['amplitude'], 1e3 / t)} | "
                  f"{fmt(r['lift_coefficient'])} |")
    print()

    # The cylinder at a shrinking radius (the project's case: h = 0.4 m, U = 0.8 m/s).
    print("### Circular cylinder, centre 0.4 m deep, U = 0.8 m/s (k0 h = 6.13)\n")
    print("| a/h | a (m) | A (mm) | dipole 4 pi k0 a^2 exp(-k0 h) (mm) | A / dipole - 1 |")
    print("|---|---|---|---|---|")
    k0 = G / U_DUNCAN**2
    for ah in (0.25, 0.125, 0.0625, 0.03125):
        a = ah * 0.4
        j = run(args, f"cylinder_{ah}", dict(section="circle", radius=a, depth=0.4), U_DUNCAN)
        q = j["results"]["amplitude"]
        dip = 4 * math.pi * k0 * a * a * math.exp(-k0 * 0.4)
        print(f"| {ah} | {a:.5f} | {fmt(q, 1e3)} | {1e3 * dip:.5g} | {q['value'] / dip - 1:.3e} +- {q['error_bar'] / dip:.1e} |")
    print()

    # Wave resistance against the Froude number at h/c = 1.034.
    print("### Wave resistance of NACA 0012 at 5 deg, h/c = 1.034, against F = U / sqrt(g c)\n")
    print("| F | U (m/s) | k0 c | A / c x 1e3 | C_w = R / (rho U^2 c / 2) x 1e3 | R / (rho g c^2) x 1e3 | C_L | C_D (pressure) x 1e3 |")
    print("|---|---|---|---|---|---|---|---|")
    rows = []
    for k in range(15):
        fr = 0.30 + 0.05 * k
        U = fr * math.sqrt(G * CHORD)
        j = run(args, f"sweep_F{fr:.2f}", naca("0012", 5.0, 1.034 * CHORD), U)
        r = j["results"]
        cw = r["wave_resistance_coefficient"]
        rg = r["wave_resistance"]
        print(f"| {fr:.2f} | {U:.4f} | {1 / fr**2:.3f} | {fmt(r['amplitude'], 1e3 / CHORD)} | {fmt(cw, 1e3)} | "
              f"{fmt(rg, 1e3 / (G * CHORD**2))} | {fmt(r['lift_coefficient'])} | {fmt(r['drag_coefficient'], 1e3)} |")
        rows.append(dict(froude=fr, speed=U, amplitude=r["amplitude"]["value"], amplitude_error=r["amplitude"]["error_bar"],
                         wave_resistance_per_rho=rg["value"], wave_resistance_error=rg["error_bar"],
                         cw=cw["value"], cw_error=cw["error_bar"], cl=r["lift_coefficient"]["value"],
                         cd_pressure=r["drag_coefficient"]["value"]))
    path = os.path.join(ROOT, "cases", "linear_reference", "wave_resistance.csv")
    with open(path, "w", newline="") as fh:
        fh.write("# NACA 0012, 5 deg, chord 0.203 m, mid-chord 0.2099 m deep (h/c = 1.034), g = 9.81; "
                 f"segwave linear, {args.panels} panels (error: GCI of count/4, count/2, count); "
                 "written by cases/linear_reference/tables.py\n")
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for row in rows:
            w.writerow({k: (f"{v:.10g}" if isinstance(v, float) else v) for k, v in row.items()})
    print(f"\nwrote {path}")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found: no plot (use Debian's /usr/bin/python3)")
        return
    fig, ax = plt.subplots(1, 3, figsize=(14, 4))
    F = [r["froude"] for r in rows]
    fd = U_DUNCAN / math.sqrt(G * CHORD)
    for a, log in ((ax[0], False), (ax[1], True)):
        a.errorbar(F, [1e3 * r["cw"] for r in rows], yerr=[1e3 * r["cw_error"] for r in rows], marker="o")
        a.set_xlabel("F = U / sqrt(g c)")
        a.set_ylabel("C_w = R / (rho U^2 c / 2)  x 1e3")
        a.axvline(fd, color="grey", ls=":", label=f"Duncan (F = {fd:.3f})")
        if log:
            a.set_yscale("log")
        a.legend()
    ax[0].set_title("NACA 0012, 5 deg, h/c = 1.034: wave resistance")
    ax[1].set_title("the same, logarithmic")
    ax[2].plot(F, [1e3 * r["amplitude"] / CHORD for r in rows], marker="o", color="C0")
    ax[2].set_ylabel("train amplitude A / c  x 1e3", color="C0")
    ax[2].set_xlabel("F = U / sqrt(g c)")
    twin = ax[2].twinx()
    twin.plot(F, [r["cl"] for r in rows], marker="s", color="C1")
    twin.set_ylabel("C_L (pressure)", color="C1")
    ax[2].set_title("train amplitude and lift")
    save_figure(fig, "linear_wave_resistance.png")


if __name__ == "__main__":
    main()
