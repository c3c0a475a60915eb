#!/usr/bin/env python3
"""Writes mesh1.inp (INMESH initial-run deck) and mesh2_mods.inp (restart deck,
cards (5)) for the report's Appendix A example, rebuilt: Tables A.1/A.2 of the OCR are
illegible, so the body, the boundary data and the modification cards are our own.

Topology: an O-type ring about an elliptic body (semi-axes 1.0, 0.4) inside the
rectangle [-3, 3] x [-2, 2], cut into 8 segments around the body. Segment k covers
global tangential indices k*W .. k*W + W + 1 (two-line INMESH overlap with its
neighbours), i clockwise, j from the body (South, side 4) to the rectangle (North,
side 2). East of segment k is matched to West of segment k+1 (MSID > 0).
Usage: python3 make_deck.py [W] [JL]   (defaults 8 17)
"""
import math
import sys

W = int(sys.argv[1]) if len(sys.argv) > 1 else 8
JL = int(sys.argv[2]) if len(sys.argv) > 2 else 17
NSEG = 8
N = NSEG * W  # points around the ring (periodic)
A, B = 1.0, 0.4       # body semi-axes
XR, YR = 3.0, 2.0     # rectangle half-sizes


def rect_point(g):
    """Point g (0..N-1) of the rectangle, clockwise from (XR, 0); corners at points."""
    q = 2 * W  # points per full rectangle side (right side split in two halves)
    t = g % N
    if t < W:                       # right side, going down from (XR, 0)
        return XR, -YR * t / W
    t -= W
    if t < q:                       # bottom, right to left
        return XR - 2 * XR * t / q, -YR
    t -= q
    if t < q:                       # left, bottom to top
        return -XR, -YR + 2 * YR * t / q
    t -= q
    if t < q:                       # top, left to right
        return -XR + 2 * XR * t / q, YR
    t -= q
    return XR, YR - YR * t / W      # right side, down to (XR, 0)


def body_point(g):
    """Ellipse point on the ray through rect_point(g) (clusters points at the tips)."""
    x, y = rect_point(g)
    th = math.atan2(y, x)
    return A * math.cos(th), B * math.sin(th)


def fmt(p):
    return f"{p[0]:.10f} {p[1]:.10f}"


def write_mesh1(path):
    il = W + 2
    lines = ["1.0E-3 1.0E-6 2000 1.5 0"]  # card (1): E1 E2 MAX RF INT
    for k in range(NSEG):
        s = k + 1
        east = s % NSEG + 1
        west = (s - 2) % NSEG + 1
        lines.append(f"{s} {il} {JL}")
        lines.append(f"1 0 {east} 3 0 0")              # East: matched to West of next segment
        lines.append("2 1 0 0 0 0")                    # North: the rectangle, fixed, initialisation
        lines += [fmt(rect_point(k * W + i)) for i in range(il)]
        lines.append(f"3 0 {west} 1 0 0")              # West: matched to East of previous segment
        lines.append("4 1 0 0 0 0")                    # South: the body, fixed, initialisation
        lines += [fmt(body_point(k * W + i)) for i in range(il)]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_mesh2(path):
    # Card (1) with INT = 1, then cards (5) NSEG NSID KSEG KSID: the xi lines of every
    # segment are controlled by its own body (South) and rectangle (North) distributions.
    lines = ["1.0E-3 1.0E-6 2000 1.5 1"]
    for s in range(1, NSEG + 1):
        lines.append(f"{s} 2 {s} 2")
        lines.append(f"{s} 4 {s} 4")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    write_mesh1("mesh1.inp")
    write_mesh2("mesh2_mods.inp")
