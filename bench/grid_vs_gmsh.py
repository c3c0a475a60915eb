#!/usr/bin/env python3
"""The bump channel as whole processes, outputs included: `segwave grid` (auto, the default:
Newton-Krylov with a fall back to Picard-LU; fast: Picard-LU; newton: Newton-Krylov with
algebraic multigrid) to a max point change of 1e-9 against
Gmsh's transfinite surface with 20 000 Winslow smoothing sweeps (bench/bump_channel.geo),
in one run, alternating, each REPEATS times; prints every wall and CPU time, the medians
and the speed-up factors of the medians.

    /usr/bin/python3 bench/grid_vs_gmsh.py [--build build/release] [--repeats 3] [--before OTHER_BUILD]

--before adds the default and the newton runs of another build (e.g. of an earlier commit)
to the same alternation, for before/after tables measured in one run. --warm runs each
segwave command once untimed right before each timed run: the first segwave process after
another program (Gmsh, the other build) was measured up to 20 % slower than the same
process run twice (the exec, the page cache, the huge pages the kernel has free).
"""
import argparse
import os
import resource
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def timed(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build", "release"))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--before", help="another build directory, run alongside (its default and newton)")
    ap.add_argument("--warm", action="store_true",
                    help="run each segwave command once, untimed, right before each of its timed runs (the timed "
                         "run then does not depend on which program ran before it)")
    a = ap.parse_args()
    segwave = os.path.join(a.build, "cases", "segwave")
    deck = os.path.join(ROOT, "bench", "data", "bump_channel.toml")
    geo = os.path.join(ROOT, "bench", "bump_channel.geo")
    with tempfile.TemporaryDirectory() as out:
        runs = {
            "segwave auto": [segwave, "grid", deck, "--out", os.path.join(out, "auto"), "--tolerance", "1e-9"],
            "segwave fast": [segwave, "grid", deck, "--out", os.path.join(out, "fast"), "--tolerance", "1e-9",
                             "--solver", "fast"],
            "segwave newton": [segwave, "grid", deck, "--out", os.path.join(out, "newton"), "--tolerance", "1e-9",
                               "--solver", "newton"],
            "gmsh": ["gmsh", geo, "-2", "-o", os.path.join(out, "bump_channel.msh")],
        }
        if a.before:
            old = os.path.join(a.before, "cases", "segwave")
            runs["before default"] = [old, "grid", deck, "--out", os.path.join(out, "b0"), "--tolerance", "1e-9"]
            runs["before newton"] = [old, "grid", deck, "--out", os.path.join(out, "b1"), "--tolerance", "1e-9",
                                     "--solver", "newton"]
        times = {k: [] for k in runs}
        for _ in range(a.repeats):
            for k, cmd in runs.items():
                if a.warm and k != "gmsh":
                    timed(cmd)
                times[k].append(timed(cmd))
    med = {}
    for k, t in times.items():
        med[k] = (statistics.median(w for w, _ in t), statistics.median(c for _, c in t))
        print(f"{k:15s} wall " + " ".join(f"{w:.3f}" for w, _ in t) + f" s (median {med[k][0]:.3f}); CPU " +
              " ".join(f"{c:.3f}" for _, c in t) + f" s (median {med[k][1]:.3f})")
    for k in [k for k in runs if k != "gmsh"]:
        print(f"gmsh / {k}: {med['gmsh'][0] / med[k][0]:.1f} times (wall), {med['gmsh'][1] / med[k][1]:.1f} times (CPU)")


if __name__ == "__main__":
    main()
