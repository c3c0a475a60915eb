#!/usr/bin/env python3
"""What the shared libraries cost a process at start: an empty C++ program linked (every
library kept, --no-as-needed) against each group of the libraries segwave can use (Open MPI,
CGNS with Debian's shared HDF5, CGNS and HDF5 from their static archives, VTK's XML writer,
SuiteSparse's UMFPACK and CHOLMOD with OpenBLAS, toml++) and their combinations, each run
REPEATS times, alternating; prints per program the shared libraries loaded (ldd), the symbol
relocations of the dynamic loader (LD_DEBUG=statistics) and the median and lower quartile of
the CPU time (user + system of the child, started by posix_spawn, from wait4). --program adds `PROGRAM --version` of
segwave builds to the same alternation.

    /usr/bin/python3 bench/process_start.py [--repeats 60] [--program build/release/cases/segwave ...]
"""
import argparse
import os
import statistics
import subprocess
import tempfile

LIB = "/usr/lib/x86_64-linux-gnu"
VTK = [f"{LIB}/libvtk{m}-9.1.so.1" for m in ("IOXML", "IOXMLParser", "CommonDataModel", "CommonCore")]
MPI = ["-lmpi"]
CGNS = ["-lcgns"]
CGNS_STATIC = ["-Wl,-Bstatic", "-lcgns", f"-L{LIB}/hdf5/serial", "-lhdf5", "-Wl,-Bdynamic", "-lsz", "-lz", "-ldl", "-lm"]
SUITESPARSE = ["-lcholmod", "-lumfpack"]
TOML = ["-ltomlplusplus"]
GROUPS = {
    "nothing (libc)": [],
    "toml++ (and libstdc++)": TOML,
    "Open MPI": MPI,
    "CGNS + shared HDF5": CGNS,
    "CGNS + HDF5, static archives": CGNS_STATIC,
    "VTK (IOXML)": VTK,
    "SuiteSparse (UMFPACK, CHOLMOD, OpenBLAS)": SUITESPARSE,
    "all: the program before": MPI + CGNS + VTK + SUITESPARSE + TOML,
    "all but MPI": CGNS + VTK + SUITESPARSE + TOML,
    "all but MPI, CGNS + HDF5 static": CGNS_STATIC + VTK + SUITESPARSE + TOML,
    "VTK, toml++, CGNS + HDF5 static: the program now": CGNS_STATIC + VTK + TOML,
}
# With CGNS, calls of it, so that the static archives' objects are linked (never run: argc is 1).
SOURCE = """#ifdef WITH_CGNS
#include <cgnslib.h>
#endif
int main(int argc, char**) {
#ifdef WITH_CGNS
  if (argc > 5) { int f = 0, b = 0; cg_open("x.cgns", CG_MODE_WRITE, &f); cg_base_write(f, "B", 2, 2, &b); cg_close(f); }
#endif
  return argc > 5;
}
"""


def cpu_ms(cmd):
    # posix_spawn (vfork-like): the child does not copy this interpreter's page tables, so
    # its CPU time is the program's own.
    actions = [(os.POSIX_SPAWN_OPEN, 1, os.devnull, os.O_WRONLY, 0), (os.POSIX_SPAWN_OPEN, 2, os.devnull, os.O_WRONLY, 0)]
    pid = os.posix_spawn(cmd[0], cmd, os.environ, file_actions=actions)
    _, status, usage = os.wait4(pid, 0)
    if status != 0:
        raise SystemExit(f"{cmd}: exit status {status}")
    return (usage.ru_utime + usage.ru_stime) * 1000


def relocations(cmd):
    env = dict(os.environ, LD_DEBUG="statistics")
    err = subprocess.run(cmd, env=env, capture_output=True, text=True).stderr
    for line in err.splitlines():
        if "final number of relocations:" in line:
            return int(line.split()[-1])
    return 0


def libraries(path):
    return sum(1 for line in subprocess.run(["ldd", path], capture_output=True, text=True).stdout.splitlines() if line.strip())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=60)
    ap.add_argument("--program", action="append", default=[], help="a segwave program, run as PROGRAM --version")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "empty.cpp")
        with open(src, "w") as f:
            f.write(SOURCE)
        runs = {}
        for k, (name, libs) in enumerate(GROUPS.items()):
            exe = os.path.join(tmp, f"p{k}")
            cgns = ["-DWITH_CGNS"] if "-lcgns" in libs else []
            subprocess.run(["g++", "-O2"] + cgns + [src, "-o", exe, "-Wl,--no-as-needed"] + libs, check=True)
            runs[name] = [exe]
        for p in a.program:
            runs[f"{p} --version"] = [os.path.abspath(p), "--version"]
        times = {k: [] for k in runs}
        for _ in range(a.repeats):
            for k, cmd in runs.items():
                times[k].append(cpu_ms(cmd))
        print(f"{'program':58s} {'libraries':>9s} {'relocations':>11s} {'median CPU':>10s} {'lower quartile':>14s}")
        for k, cmd in runs.items():
            t = sorted(times[k])
            print(f"{k:58s} {libraries(cmd[0]):9d} {relocations(cmd):11d} {statistics.median(t):8.1f} ms {t[len(t) // 4]:11.1f} ms")


if __name__ == "__main__":
    main()
