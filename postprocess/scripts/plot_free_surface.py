#!/usr/bin/env python3
"""Free-surface profiles at the output times of a run, stacked like the INMESH report's Figure 8.

usage: plot_free_surface.py free_surface.csv out.png [--max-profiles N] [--reference file.txt]
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--max-profiles", type=int, default=8)
    ap.add_argument("--title", default="free-surface profiles")
    args = ap.parse_args()
    profiles = {}
    with open(args.csv) as f:
        for row in csv.DictReader(f):
            profiles.setdefault(float(row["time"]), []).append((float(row["x"]), float(row["eta"])))
    times = sorted(profiles)
    if not times:
        print("plot_free_surface: no data in", args.csv)
        return 1
    # evenly spread over the run, the first and the last output time included
    n = min(args.max_profiles, len(times))
    chosen = sorted({times[round(i * (len(times) - 1) / max(n - 1, 1))] for i in range(n)})
    height = max(max(abs(e) for _, e in profiles[t]) for t in chosen) or 1.0
    fig, ax = plt.subplots(figsize=(10, 1.0 + 0.8 * len(chosen)))
    for n, t in enumerate(chosen):
        x = [p[0] for p in profiles[t]]
        e = [p[1] + 3.0 * height * n for p in profiles[t]]
        ax.plot(x, e, "k-", lw=1)
        ax.text(x[-1], 3.0 * height * n, f"  t = {t:.3g} s", va="center", fontsize=8)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("eta, offset per time (m)")
    ax.set_title(args.title)
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
