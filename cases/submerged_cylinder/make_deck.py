#!/usr/bin/env python3
"""Writes the INMESH deck of a circular cylinder under a free surface (cases/submerged_cylinder).

The topology is the INMESH report's Example 4 (cases/foil_in_rectangle/make_deck.py): an O-ring of
4 segments around the body (1 front, 2 top, 3 rear, 4 bottom; i clockwise, j outward)
inside a 3 x 3 block layout (5 lower-left, 6 bottom, 7 lower-right, 8 right, 9 upper-right,
10 top, 11 upper-left, 12 left), five-sided cells at the ring's corners. The rectangle is
[X0, X1] x [Y0, 0]; the upper side (North of 11, 10, 9) is the still free surface y = 0.

Usage: python3 make_deck.py OUT.inp [key=value ...]
  a (radius, m), depth (of the centre, m), x0, x1, y0 (domain, m), dx (surface spacing, m),
  ymid (half height of the middle row about the centre, m), q (points across the top row),
  p (points across the bottom row), h, m (points of the front/rear and top/bottom ring
  segments), r (points across the ring).
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from deck_tools import piecewise, write_deck  # noqa: E402

cfg = dict(a=0.05, depth=0.4, x0=-1.0, x1=4.0, y0=-1.2, dx=0.02, ymid=0.12, q=16, p=8, h=9, m=9, r=5)
for arg in sys.argv[2:]:
    k, v = arg.split("=")
    cfg[k] = float(v) if k in ("a", "depth", "x0", "x1", "y0", "dx", "ymid") else int(v)
A_R, YC = cfg["a"], -cfg["depth"]
X0, X1, Y0, Y1 = cfg["x0"], cfg["x1"], cfg["y0"], 0.0
H, M, R, P, Q = cfg["h"], cfg["m"], cfg["r"], cfg["p"], cfg["q"]
N = 2 * H + 2 * M - 8  # points around the body (periodic, 2-line overlaps)


def body(k):
    """Point k clockwise from the leftmost point of the circle."""
    t = math.pi - 2 * math.pi * (k % N) / N
    return (A_R * math.cos(t), YC + A_R * math.sin(t))


S_FRONT = -(H - 1) // 2
S_TOP = S_FRONT + H - 2
S_REAR = S_TOP + M - 2
S_BOT = S_REAR + H - 2


def main():
    xa, xb = -1.5 * A_R, 1.5 * A_R  # the top block spans the ring's width
    # columns: left and right point counts from the surface spacing
    A = max(4, round((xa - X0) / cfg["dx"]) + 2)
    C = max(4, round((X1 - xb) / cfg["dx"]) + 1)
    top, st = piecewise(X0, xa, xb, X1, A, M, C)
    side, sl = piecewise(Y0, YC - cfg["ymid"], YC + cfg["ymid"], Y1, P, H, Q)
    segs = {}
    ring = {1: (H, S_FRONT), 2: (M, S_TOP), 3: (H, S_REAR), 4: (M, S_BOT)}
    north_match = {1: (12, 1), 2: (10, 4), 3: (8, -3), 4: (6, -2)}
    for s, (il, start) in ring.items():
        segs[s] = (il, R, {1: ("M", s % 4 + 1, 3), 3: ("M", (s - 2) % 4 + 1, 1),
                           4: ("F", [body(start + i) for i in range(il)]), 2: ("M",) + north_match[s]})
    row = lambda y, xs: [(x, y) for x in xs]
    col = lambda x, ys: [(x, y) for y in ys]
    st_ = [top[st[0]:st[0] + A], top[st[1]:st[1] + M], top[st[2]:st[2] + C]]
    sd_ = [side[sl[0]:sl[0] + P], side[sl[1]:sl[1] + H], side[sl[2]:sl[2] + Q]]
    segs[5] = (A, P, {3: ("F", col(X0, sd_[0])), 4: ("F", row(Y0, st_[0])), 1: ("M", 6, 3), 2: ("M", 12, 4)})
    segs[6] = (M, P, {4: ("F", row(Y0, st_[1])), 3: ("M", 5, 1), 1: ("M", 7, 3), 2: ("M", 4, -2)})
    segs[7] = (C, P, {4: ("F", row(Y0, st_[2])), 1: ("F", col(X1, sd_[0])), 3: ("M", 6, 1), 2: ("M", 8, 4)})
    segs[8] = (C, H, {1: ("F", col(X1, sd_[1])), 4: ("M", 7, 2), 2: ("M", 9, 4), 3: ("M", 3, -2)})
    segs[9] = (C, Q, {1: ("F", col(X1, sd_[2])), 2: ("F", row(Y1, st_[2])), 4: ("M", 8, 2), 3: ("M", 10, 1)})
    segs[10] = (M, Q, {2: ("F", row(Y1, st_[1])), 1: ("M", 9, 3), 3: ("M", 11, 1), 4: ("M", 2, 2)})
    segs[11] = (A, Q, {2: ("F", row(Y1, st_[0])), 3: ("F", col(X0, sd_[2])), 1: ("M", 10, 3), 4: ("M", 12, 2)})
    segs[12] = (A, H, {3: ("F", col(X0, sd_[1])), 2: ("M", 11, 4), 4: ("M", 5, 2), 1: ("M", 1, 2)})
    write_deck(sys.argv[1], segs)


if __name__ == "__main__":
    main()
