#!/usr/bin/env python3
"""Writes bench/data/bump_channel.toml: the 350 x 100 bump channel of bench_grid as a
`segwave grid` case (floor y = 0.1 sin^2(pi (x - 1)) for 1 < x < 2 on [0, 3] x [0, 1],
350 points along floor and top uniform in x, 100 up the sides with a geometric
progression of 1.05 from the floor). bench/bump_channel.geo is the same channel for Gmsh."""
import math
import sys

NI, NJ, RATIO = 350, 100, 1.05


def floor(x):
    return 0.1 * math.sin(math.pi * (x - 1.0)) ** 2 if 1.0 < x < 2.0 else 0.0


def points(pts):
    return "[" + ", ".join(f"[{x!r}, {y!r}]" for x, y in pts) + "]"


def main(path):
    xs = [3.0 * i / (NI - 1) for i in range(NI)]
    with open(path, "w") as f:
        f.write("# The 350 x 100 bump channel (written by bench/make_bump_channel.py).\n")
        f.write(f"[[segment]]\nil = {NI}\njl = {NJ}\n")
        f.write(f'[segment.south]\ntype = "fixed"\npoints = {points([(x, floor(x)) for x in xs])}\n')
        f.write(f'[segment.north]\ntype = "fixed"\npoints = {points([(x, 1.0) for x in xs])}\n')
        f.write(f'[segment.west]\ntype = "fixed"\nline = {{ from = [0, 0], to = [0, 1], ratio = {RATIO} }}\n')
        f.write(f'[segment.east]\ntype = "fixed"\nline = {{ from = [3, 0], to = [3, 1], ratio = {RATIO} }}\n')


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "bench/data/bump_channel.toml")
