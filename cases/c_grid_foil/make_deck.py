#!/usr/bin/env python3
"""Writes c_grid_foil.inp: the INMESH report's Example 1 (Figures 1 and 2), rebuilt.

A 4-segment C-type grid about a NACA 0012 foil (chord 1, 0 <= x <= 1, closed trailing
edge, standard 4-digit formula with -0.1036). Global C indices I = 0..NI-1 (from the
lower outflow, upstream under the wake cut, clockwise round the foil, downstream above
the cut), J = 0..NJ-1 outward.
  1: lower wake, I = 0..ITE          South = the cut (matched to segment 4)
  2: about the foil, I = ITE-1..NI-ITE, South fixed: W1, TE, lower surface, LE, upper
     surface, TE, W1 (W1: the first wake point behind the TE, fixed on the wake line)
  3: upper wake, I = NI-1-ITE..NI-1  South = the cut (matched to segment 4, reversed)
  4: the cut: IL = ITE+1, JL = 3: j = 0 the row J = 1 above the cut, j = 1 the cut,
     j = 2 the row J = 1 below it. "Segment 4 is used to link Segment 1 with Segment 3
     to form a cut" (INMESH report, Example 1). Its West side is on the outflow line, its East
     side is a short fixed line through the TE, (1, +D), TE, (1, -D): a matched side
     cannot end at the TE (a fixed point), so segment 4 ends on fixed data there.
Control (cards (3) KSEG KSID): eta lines of 1 and 2 from the lower outflow line
(segment 1 West), of 3 from the upper one (segment 3 East), clustered at the cut with
first spacing Y1; xi lines from the fixed North/South sides.

Usage: python3 make_deck.py [NF NJ ITE]   (defaults 41 21 12): NF points on the foil
(TE to TE, odd), NJ across, ITE + 1 along the wake.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from deck_tools import piecewise, write_deck  # noqa: E402

NF, NJ, ITE = (int(v) for v in (sys.argv[1:4] if len(sys.argv) >= 4 else (41, 21, 12)))
NI = NF + 2 * ITE             # I = ITE is the TE (lower), NI-1-ITE the TE (upper)
XOUT, RFAR = 4.0, 3.0         # outflow line x; far-field semicircle radius about (1, 0)
Y1 = 0.01                     # first spacing off the cut at the outflow
DW = 0.04                     # W1: wake point at (1 + DW, 0)
D = 0.02                      # segment 4 East: (1, +D), TE, (1, -D)


def naca0012(x):
    t = 0.12
    return 5 * t * (0.2969 * math.sqrt(max(x, 0.0)) - 0.1260 * x - 0.3516 * x ** 2
                    + 0.2843 * x ** 3 - 0.1036 * x ** 4)


def foil(k):
    """k = 0..NF-1 from the TE along the lower surface, round the LE, back to the TE."""
    u = k / (NF - 1)
    x = (1 + math.cos(2 * math.pi * u)) / 2
    y = naca0012(x)
    if k == 0 or k == NF - 1:
        return 1.0, 0.0
    return (x, -y) if u < 0.5 else (x, y)


def geometric(first, total, n):
    """n points 0..total with first spacing `first` (ratio by bisection)."""
    lo, hi = 1.0 + 1e-12, 2.0
    for _ in range(200):
        r = (lo + hi) / 2
        if first * (r ** (n - 1) - 1) / (r - 1) > total:
            hi = r
        else:
            lo = r
    out, s, h = [0.0], 0.0, first
    for _ in range(n - 1):
        s += h
        out.append(s)
        h *= r
    out[-1] = total
    return out


def main():
    ys = geometric(Y1, RFAR, NJ)
    # far field: lower straight line (I = 0..ITE-1), arc (ITE-1..NI-ITE), upper line
    n_arc = NI - 2 * ITE + 2
    arc = []
    for k in range(n_arc):
        th = -math.pi / 2 - math.pi * k / (n_arc - 1)
        arc.append((1 + RFAR * math.cos(th), RFAR * math.sin(th)))
    lower_line = [(XOUT + (1.0 - XOUT) * k / (ITE - 1), -RFAR) for k in range(ITE)]
    far = lower_line[:-1] + arc + [(x, -y) for x, y in reversed(lower_line[:-1])]
    assert len(far) == NI
    w1 = (1 + DW, 0.0)
    south2 = [w1] + [foil(k) for k in range(NF)] + [w1]
    segs = {
        1: (ITE + 1, NJ, {1: ("M", 2, 3, 1, 3), 2: ("F", far[0:ITE + 1], 1, 2),
                          3: ("F", [(XOUT, -y) for y in ys], 1, 3), 4: ("M", 4, 2, 1, 2)}),
        2: (n_arc, NJ, {1: ("M", 3, 3, 1, 3), 2: ("F", far[ITE - 1:NI - ITE + 1], 2, 2),
                        3: ("M", 1, 1, 1, 3), 4: ("F", south2, 2, 4)}),
        3: (ITE + 1, NJ, {1: ("F", [(XOUT, y) for y in ys], 3, 1), 2: ("F", far[NI - 1 - ITE:], 3, 2),
                          3: ("M", 2, 1, 3, 1), 4: ("M", 4, -4, 3, 2)}),
        4: (ITE + 1, 3, {1: ("F", [(1.0, D), (1.0, 0.0), (1.0, -D)], 4, 1), 2: ("M", 1, 4, 1, 2),
                         3: ("F", [(XOUT, ys[1]), (XOUT, 0.0), (XOUT, -ys[1])], 4, 3), 4: ("M", 3, -4, 1, 2)}),
    }
    write_deck("c_grid_foil.inp", segs, fixed_ntyp=lambda nsid: 1 if nsid in (2, 4) else 2)


if __name__ == "__main__":
    main()
