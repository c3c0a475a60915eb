#!/usr/bin/python3
"""Figures of a long free-surface run (scripts/long_run.sh) and a scan of every file it
wrote for non-finite numbers.

    long_run_check.py OUT_DIR [--plot FILE.png]

Prints the steps, the discrete energy (history.csv: 1/2 int (g eta^2 + phi_s W) dx) at the
start, its change at the end and its largest deviation, relative to the energy at step 0
(or, for a run that starts from rest, to its mean over the second half), the wave height
and, when forces.csv exists, the lift coefficient's range per tenth of the run; then every
number of every CSV, JSON and checkpoint file, every array of the VTK files listed in
grid.pvd (points and fields) and the CGNS file, and says how many values are not finite.
Exit status 1 if any is not finite. --plot draws the energy, the wave height and C_L
against time.
"""
import csv
import json
import math
import os
import re
import sys

import numpy as np


def columns(path):
    """The columns of a CSV file by name (None if it has no rows)."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def scan_text(path):
    """Non-finite numbers in a text file (nan, inf, in any case, as a word)."""
    bad = 0
    with open(path, errors="replace") as f:
        for line in f:
            bad += len(re.findall(r"(?i)(?<![a-z_])[-+]?(nan|inf|infinity)(?![a-z_])", line))
    return bad


def scan_vtk(out):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    files = re.findall(r'file="([^"]+)"', open(os.path.join(out, "grid.pvd")).read())
    values = bad = 0
    for name in files:
        reader = vtk.vtkXMLMultiBlockDataReader()
        reader.SetFileName(os.path.join(out, name))
        reader.Update()
        it = reader.GetOutput().NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            block = it.GetCurrentDataObject()
            arrays = [block.GetPoints().GetData()]
            pd = block.GetPointData()
            arrays += [pd.GetArray(k) for k in range(pd.GetNumberOfArrays())]
            for a in arrays:
                v = vtk_to_numpy(a)
                values += v.size
                bad += int(np.count_nonzero(~np.isfinite(v)))
            it.GoToNextItem()
    return len(files), values, bad


def scan_cgns(path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkCGNSReader()
    reader.SetFileName(path)
    reader.UpdateInformation()
    reader.EnableAllPointArrays()
    reader.EnableAllCellArrays()
    reader.Update()
    values = bad = 0
    it = reader.GetOutput().NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        block = it.GetCurrentDataObject()
        arrays = [block.GetPoints().GetData()] if block.GetPoints() else []
        for data in (block.GetPointData(), block.GetCellData()):
            arrays += [data.GetArray(k) for k in range(data.GetNumberOfArrays())]
        for a in arrays:
            if a is None:
                continue
            v = vtk_to_numpy(a)
            values += v.size
            bad += int(np.count_nonzero(~np.isfinite(v)))
        it.GoToNextItem()
    return values, bad


def plot(png, h, e, e_ref, ref, f):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = 3 if f is not None else 2
    fig, ax = plt.subplots(rows, 1, figsize=(8, 2.4 * rows), sharex=True)
    ax[0].plot(h["time"], (e - e_ref) / e_ref, lw=0.5)
    ax[0].set_ylabel("(E - E_ref) / E_ref")
    ax[0].set_title(f"discrete energy, E_ref = energy {ref}", fontsize=9)
    ax[1].plot(h["time"], h["wave_height"], lw=0.5)
    ax[1].set_ylabel("wave height (m)")
    if f is not None:
        ax[2].plot(f["time"], f["lift_coefficient"], lw=0.5)
        ax[2].set_ylabel("C_L")
        lo, hi = np.percentile(f["lift_coefficient"][len(f["time"]) // 10:], [0, 100])
        ax[2].set_ylim(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo))
    ax[-1].set_xlabel("t (s)")
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")


def main():
    out = sys.argv[1]
    s = json.load(open(os.path.join(out, "summary.json")))
    h = columns(os.path.join(out, "history.csv"))
    n = len(h["step"]) - 1
    print(f"status {s['status']}, {s['steps']} steps of dt = {s['dt']:.6g} s to t = {s['time']:.6g} s, "
          f"{s['runtime_seconds']:.0f} s run time")
    e = h["energy"]
    half = h["time"] >= 0.5 * h["time"][-1]
    e_ref = e[0] if e[0] > 0 else float(np.mean(e[half]))
    ref = "at step 0" if e[0] > 0 else "mean over the second half"
    print(f"energy {ref}: {e_ref:.9g} J/(rho m); at the end {e[-1]:.9g}: change {(e[-1] - e_ref) / e_ref:+.3e}; "
          f"max deviation {np.max(np.abs(e[half if e[0] == 0 else slice(None)] - e_ref)) / e_ref:.3e}")
    tenths = np.array_split(np.arange(1, n + 1), 10)
    print("energy per tenth of the run, relative to the reference: mean " +
          " ".join(f"{(np.mean(e[k]) - e_ref) / e_ref:+.2e}" for k in tenths))
    print("  largest deviation " + " ".join(f"{np.max(np.abs(e[k] - e_ref)) / e_ref:.2e}" for k in tenths))
    if "probe_period" in s:
        print(f"probe period {s['probe_period']:.6f} s, linear {s['linear_period']:.6f} s: "
              f"{100 * s['period_relative_error']:+.3f} %")
    print(f"wave height: max {np.max(h['wave_height']):.6g} m, last tenth {np.min(h['wave_height'][tenths[-1]]):.6g}"
          f" to {np.max(h['wave_height'][tenths[-1]]):.6g} m")
    forces = os.path.join(out, "forces.csv")
    f = columns(forces) if os.path.exists(forces) else None
    if f is not None:
        t10 = np.array_split(np.arange(1, len(f["step"])), 10)
        print("C_L per tenth (min..max): " +
              " ".join(f"{np.min(f['lift_coefficient'][k]):.4f}..{np.max(f['lift_coefficient'][k]):.4f}" for k in t10))
        print("circulation per tenth (mean): " + " ".join(f"{np.mean(f['circulation'][k]):.5f}" for k in t10))
    if "--plot" in sys.argv:
        plot(sys.argv[sys.argv.index("--plot") + 1], h, e, e_ref, ref, f)
    bad = 0
    texts = [os.path.join(d, x) for d, _, fs in os.walk(out) for x in fs
             if x.endswith((".csv", ".json", ".txt", ".toml", ".inp"))]
    for p in texts:
        k = scan_text(p)
        if k:
            print(f"  {p}: {k} non-finite numbers")
        bad += k
    print(f"text files: {len(texts)}, non-finite numbers: {bad}")
    nv, values, b = scan_vtk(out)
    print(f"VTK outputs in grid.pvd: {nv}, {values} values (points and fields), non-finite: {b}")
    bad += b
    cgns = os.path.join(out, "grid.cgns")
    if os.path.exists(cgns):
        values, b = scan_cgns(cgns)
        print(f"grid.cgns: {values} values, non-finite: {b}")
        bad += b
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
