#!/usr/bin/env python3
"""Writes foil_in_rectangle.inp: the INMESH report's Example 4 (Figure 7), rebuilt.

A NACA 0012 foil (chord 1, closed trailing edge) in the rectangle [-1, 2] x [-1, 1].
Coordinate lines wrap the body in an O-ring of 4 segments (1 front/LE, 2 upper surface,
3 rear/TE, 4 lower surface; i clockwise, j outward) and are rectangular near the outer
boundary: 8 segments arranged as a 3 x 3 block layout around the ring (5 LL, 6 B,
7 LR, 8 R, 9 UR, 10 T, 11 UL, 12 L; i to the right, j up). At each of the four
corners of the ring five segment corners meet (two ring segments, a corner segment and
two side segments): the linking turns each into a five-sided cell (the report's
"irregular five-sided cells above and below the foil"). The upper side of the
rectangle (North of 11, 10, 9) is where the free-surface case will put its surface.

Usage: python3 make_deck.py [H M R A]   (defaults 9 17 7 7)
  H points of the LE/TE ring segments along the foil (odd), M along the upper/lower
  surface, R across the ring, A across each outer column/row.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from deck_tools import piecewise, write_deck  # noqa: E402

H, M, R, A = (int(v) for v in (sys.argv[1:5] if len(sys.argv) >= 5 else (9, 17, 7, 7)))
P = Q = C = A
X0, X1, Y0, Y1 = -1.0, 2.0, -1.0, 1.0
YMID = 0.35                      # the L/R segments span -YMID..YMID on the outer sides
N = 2 * H + 2 * M - 8            # points around the foil (periodic, 2-line overlaps)


def naca0012(x):
    """Half thickness, standard 4-digit formula with the closed-TE coefficient -0.1036."""
    t = 0.12
    return 5 * t * (0.2969 * math.sqrt(max(x, 0.0)) - 0.1260 * x - 0.3516 * x ** 2
                    + 0.2843 * x ** 3 - 0.1036 * x ** 4)


def foil(k):
    """Point k (any integer, periodic in N) clockwise from the LE: upper LE->TE, lower TE->LE."""
    u = (k % N) / N
    x = (1 - math.cos(2 * math.pi * u)) / 2
    y = naca0012(x)
    return (x, y) if u <= 0.5 else (x, -y)


S_FRONT = -(H - 1) // 2
S_TOP = S_FRONT + H - 2
S_REAR = S_TOP + M - 2
S_BOT = S_REAR + H - 2


def main():
    xa = foil(S_TOP)[0]               # x range of the upper-surface segment
    xb = foil(S_TOP + M - 1)[0]
    top, st = piecewise(X0, xa, xb, X1, A, M, C)
    left, sl = piecewise(Y0, -YMID, YMID, Y1, P, H, Q)
    # segment: (IL, JL, {side: card}) ; card = ("F", points) or ("M", mseg, msid)
    segs = {}
    ring = {1: (H, S_FRONT), 2: (M, S_TOP), 3: (H, S_REAR), 4: (M, S_BOT)}
    north_match = {1: (12, 1), 2: (10, 4), 3: (8, -3), 4: (6, -2)}
    for s, (il, start) in ring.items():
        segs[s] = (il, R, {1: ("M", s % 4 + 1, 3), 3: ("M", (s - 2) % 4 + 1, 1),
                           4: ("F", [foil(start + i) for i in range(il)]), 2: ("M",) + north_match[s]})
    row = lambda y, xs: [(x, y) for x in xs]
    col = lambda x, ys: [(x, y) for y in ys]
    seg_top = [top[st[0]:st[0] + A], top[st[1]:st[1] + M], top[st[2]:st[2] + C]]
    seg_side = [left[sl[0]:sl[0] + P], left[sl[1]:sl[1] + H], left[sl[2]:sl[2] + Q]]
    segs[5] = (A, P, {3: ("F", col(X0, seg_side[0])), 4: ("F", row(Y0, seg_top[0])), 1: ("M", 6, 3), 2: ("M", 12, 4)})
    segs[6] = (M, P, {4: ("F", row(Y0, seg_top[1])), 3: ("M", 5, 1), 1: ("M", 7, 3), 2: ("M", 4, -2)})
    segs[7] = (C, P, {4: ("F", row(Y0, seg_top[2])), 1: ("F", col(X1, seg_side[0])), 3: ("M", 6, 1), 2: ("M", 8, 4)})
    segs[8] = (C, H, {1: ("F", col(X1, seg_side[1])), 4: ("M", 7, 2), 2: ("M", 9, 4), 3: ("M", 3, -2)})
    segs[9] = (C, Q, {1: ("F", col(X1, seg_side[2])), 2: ("F", row(Y1, seg_top[2])), 4: ("M", 8, 2), 3: ("M", 10, 1)})
    segs[10] = (M, Q, {2: ("F", row(Y1, seg_top[1])), 1: ("M", 9, 3), 3: ("M", 11, 1), 4: ("M", 2, 2)})
    segs[11] = (A, Q, {2: ("F", row(Y1, seg_top[0])), 3: ("F", col(X0, seg_side[2])), 1: ("M", 10, 3), 4: ("M", 12, 2)})
    segs[12] = (A, H, {3: ("F", col(X0, seg_side[1])), 2: ("M", 11, 4), 4: ("M", 5, 2), 1: ("M", 1, 2)})
    write_deck("foil_in_rectangle.inp", segs)


if __name__ == "__main__":
    main()
