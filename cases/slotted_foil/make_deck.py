#!/usr/bin/env python3
"""Writes slotted_foil.inp: the INMESH report's Example 2 (Figures 3 and 4), rebuilt.

A C-type grid about a foil with a notch (slot) in its upper surface, "a model of the
cross section of an aircraft wing that has a slot on the upper surface from which air is
exhausted". The INMESH report gives only the figures: the foil, the slot and the deck are ours.
Foil: NACA 0012, chord 1, closed trailing edge, with a trapezoidal slot cut into the upper
surface between the lips x = XS0 and XS1: walls at 45 degrees (x run WDX) down to a flat
floor DEPTH below the front lip. Vertical walls (WDX = 0) fold the first cell below the
front lip (a 270-degree fluid corner) with and without control, for every far-field
distribution tried; 45-degree walls halve the turn at the lips. The slot is part of the fixed foil side of segment 2: the topology, the far field,
the wake, the cut segment and the spacing control are those of Example 1
(../c_grid_foil/make_deck.py, with its two documented compromises at the trailing edge):
  1: lower wake, 2: about the foil (South fixed: W1, TE, lower surface, LE, upper surface
  with the slot, TE, W1), 3: upper wake, 4: the cut (IL = ITE+1, JL = 3).

Usage: python3 make_deck.py [NJ ITE]   (defaults 21 12)
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from deck_tools import piecewise, write_deck  # noqa: E402

NJ, ITE = (int(v) for v in (sys.argv[1:3] if len(sys.argv) >= 3 else (21, 12)))
XS0, XS1 = 0.55, 0.70          # the slot: front and rear lips on the upper surface
DEPTH = 0.03                   # slot depth below the front lip (floor parallel to the chord)
BLEND = 1.0                    # far-field angles: 1 = by arc length along the foil, 0 = by point index
WDX = 0.03                     # x run of each wall: 45-degree walls (vertical walls, WDX = 0, fold at the front lip)
NL, NU0, NW, NS, NU1 = 20, 14, 3, 8, 10   # intervals: lower surface, LE..front lip, wall, floor, rear lip..TE
NF = NL + NU0 + NW + NS + NW + NU1 + 1      # points on the foil, TE to TE
NI = NF + 2 * ITE             # I = ITE is the TE (lower), NI-1-ITE the TE (upper)
XOUT, RFAR = 4.0, 3.0         # outflow line x; far-field semicircle radius about (1, 0)
Y1 = 0.01                     # first spacing off the cut at the outflow
DW = 0.04                     # W1: wake point at (1 + DW, 0)
D = 0.02                      # segment 4 East: (1, +D), TE, (1, -D)


def naca0012(x):
    t = 0.12
    return 5 * t * (0.2969 * math.sqrt(max(x, 0.0)) - 0.1260 * x - 0.3516 * x ** 2
                    + 0.2843 * x ** 3 - 0.1036 * x ** 4)


def cos_spacing(n):
    """n + 1 parameters 0..1 clustered at both ends (full cosine)."""
    return [(1 - math.cos(math.pi * k / n)) / 2 for k in range(n + 1)]


def foil_points():
    """NF points from the TE along the lower surface, round the LE, along the upper
    surface with the slot (front lip, front wall down, floor, rear wall up, rear lip),
    back to the TE. The floor is the line y = y(XS0) - DEPTH."""
    pts = [(1.0, 0.0)]
    for u in cos_spacing(NL)[1:]:                        # lower surface TE -> LE
        x = 1 - u
        pts.append((x, -naca0012(x)))
    for u in cos_spacing(NU0)[1:]:                       # upper surface LE -> front lip
        x = XS0 * u
        pts.append((x, naca0012(x)))
    y0, y1 = naca0012(XS0), naca0012(XS1)
    yf = y0 - DEPTH
    for k in range(1, NW + 1):                           # front wall, down
        pts.append((XS0 + WDX * k / NW, y0 + (yf - y0) * k / NW))
    for u in cos_spacing(NS)[1:]:                        # floor
        pts.append((XS0 + WDX + (XS1 - XS0 - 2 * WDX) * u, yf))
    for k in range(1, NW + 1):                           # rear wall, up
        pts.append((XS1 - WDX + WDX * k / NW, yf + (y1 - yf) * k / NW))
    for u in cos_spacing(NU1)[1:]:                       # upper surface rear lip -> TE
        x = XS1 + (1 - XS1) * u
        pts.append((x, naca0012(x)))
    pts[-1] = (1.0, 0.0)
    assert len(pts) == NF, (len(pts), NF)
    return pts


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
    # The far-field point k faces foil point k: on each half (TE -> LE, LE -> TE) its
    # angle follows a blend of the arc-length and the index fractions of the foil points,
    # so that the leading edge faces the leftmost far-field point and the lines leaving
    # the clustered slot points stay near-normal to the body (a uniform-in-angle arc, as in
    # Example 1, makes them lean steeply upstream).
    south2 = [(1 + DW, 0.0)] + foil_points() + [(1 + DW, 0.0)]
    kle = 1 + NL
    arc = [None] * n_arc
    for ks, ke, th0 in ((0, kle, -0.5 * math.pi), (n_arc - 1, kle, -1.5 * math.pi)):
        step = 1 if ke > ks else -1
        ks_list = list(range(ks, ke + step, step))
        s = [0.0]
        for a, b in zip(ks_list[:-1], ks_list[1:]):
            s.append(s[-1] + math.dist(south2[a], south2[b]))
        for m, k in enumerate(ks_list):
            f = BLEND * s[m] / s[-1] + (1 - BLEND) * m / (len(ks_list) - 1)
            th = th0 - 0.5 * math.pi * f if step > 0 else th0 + 0.5 * math.pi * f
            arc[k] = (1 + RFAR * math.cos(th), RFAR * math.sin(th))
    lower_line = [(XOUT + (1.0 - XOUT) * k / (ITE - 1), -RFAR) for k in range(ITE)]
    far = lower_line[:-1] + arc + [(x, -y) for x, y in reversed(lower_line[:-1])]
    assert len(far) == NI
    w1 = (1 + DW, 0.0)
    south2 = [w1] + foil_points() + [w1]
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
    write_deck("slotted_foil.inp", segs, fixed_ntyp=lambda nsid: 1 if nsid in (2, 4) else 2)


if __name__ == "__main__":
    main()
