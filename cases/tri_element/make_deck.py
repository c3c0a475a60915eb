#!/usr/bin/env python3
"""Writes tri_element.inp: the INMESH report's Example 3 (Figures 5 and 6), rebuilt.

A multibody grid about a tri-element foil modelled on the augmentor wing (the INMESH report's ref. 8,
Sorenson 1982): a main element and, behind its trailing edge, two flaps one above the
other (the upper "shroud" and the lower flap) that form the ejector channel. The INMESH report
gives only the figures; the shapes, positions, layout and sizes are ours.

Layout: a 5 x 5 array of blocks (columns: left, main, gap, flaps, right; rows: bottom,
lower flap, main, upper flap, top) with three holes, one per element: (col 1, row 2) the
main element, (3, 1) the lower flap, (3, 3) the upper shroud. Each hole is an O-ring of 4
segments wrapping its element (LE, upper, TE, lower; i clockwise, j outward; South = the
body), whose North sides match the four blocks around the hole, as the single ring of
Example 4 (../foil_in_rectangle). The 22 blocks (i to the right, j up) are matched to
their neighbours; their outer sides are fixed on the rectangle [X0, X1] x [Y0, Y1]. At
each ring corner five segment corners meet: 12 five-sided junction cells.

Elements: symmetric sections with a ROUND trailing edge. Half thickness
    y = naca(x; THICK) + HTE x,  0 <= x <= 1
(naca: the 4-digit thickness with the closed-TE coefficient -0.1036), closed at the TE by
a semicircle of radius HTE about (1, 0). Points are placed by arc length along each half
(LE to the middle of the TE cap) with spacing blended between uniform and cosine
(CLUSTER), so the LE and the TE cap are both resolved and the TE ring segment wraps a
round end as the LE segment does. Each section is scaled to its chord, rotated about its
LE by DEFLECTION (positive: TE down) and translated. With sharp closed TEs (HTE -> 0) the
same layout folds the first ring cell at the shroud's TE (segment 11, cell (5, 1)).

make_deck.py also writes tri_element_layout.txt: the --layout of `segwave plot` that
draws the computational region in the physical arrangement (rings around their holes).

Usage: python3 make_deck.py [H MMAIN MFLAP R A G]   (defaults 9 21 13 6 7 5)
  H points of each LE/TE ring segment, MMAIN / MFLAP along the upper/lower surfaces of
  the main element / the flaps, R across each ring, A across the outer rows/columns,
  G along the gap column between the main element and the flaps.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from deck_tools import piecewise, write_deck  # noqa: E402

H, MMAIN, MFLAP, R, A, G = (int(v) for v in (sys.argv[1:7] if len(sys.argv) >= 7 else (9, 21, 13, 6, 7, 5)))
X0, X1, Y0, Y1 = -1.5, 3.0, -1.5, 1.5
YROWS = (-0.55, -0.2, 0.2, 0.55)   # outer left/right sides: where rows 1..4 begin
CLUSTER = 0.9     # point spacing along each half: 0 uniform in arc length, 1 cosine

# element: name, (col, row), chord, LE (x, y), deflection (deg, TE down), thickness,
# TE half thickness (both in chord units), M
ELEMENTS = [
    ("main", (1, 2), 1.0, (0.0, 0.0), 0.0, 0.12, 0.015, MMAIN),
    ("lower flap", (3, 1), 0.5, (1.15, -0.20), 20.0, 0.15, 0.03, MFLAP),
    ("upper shroud", (3, 3), 0.4, (1.15, 0.20), 10.0, 0.15, 0.03, MFLAP),
]
NCOL = NROW = 5


def naca_half_thickness(x, t=0.12):
    """4-digit thickness, closed-TE coefficient -0.1036."""
    return 5 * t * (0.2969 * math.sqrt(max(x, 0.0)) - 0.1260 * x - 0.3516 * x ** 2
                    + 0.2843 * x ** 3 - 0.1036 * x ** 4)


def upper_half_outline(thick, hte):
    """Dense polyline of the unit-chord section's upper half, from the LE (0, 0) along the
    upper surface y = naca(x) + HTE x to (1, HTE), then a quarter circle of radius HTE
    about (1, 0) to the middle of the round TE, (1 + HTE, 0)."""
    pts = [((1 - math.cos(math.pi * k / 400)) / 2, 0.0) for k in range(401)]
    pts = [(x, naca_half_thickness(x, thick) + hte * x) for x, _ in pts]
    pts += [(1 + hte * math.sin(math.pi / 2 * k / 40), hte * math.cos(math.pi / 2 * k / 40)) for k in range(1, 41)]
    return pts


def half_points(nh, thick, hte):
    """nh + 1 points LE -> TE middle along the upper half, placed by arc length with a
    blend of uniform and cosine spacing (CLUSTER = 1: cosine, clustered at both ends)."""
    pts = upper_half_outline(thick, hte)
    s = [0.0]
    for a, b in zip(pts[:-1], pts[1:]):
        s.append(s[-1] + math.dist(a, b))
    out, j = [], 0
    for k in range(nh + 1):
        u = k / nh
        target = s[-1] * ((1 - CLUSTER) * u + CLUSTER * (1 - math.cos(math.pi * u)) / 2)
        while j < len(s) - 2 and s[j + 1] < target:
            j += 1
        w = (target - s[j]) / (s[j + 1] - s[j])
        out.append((pts[j][0] + w * (pts[j + 1][0] - pts[j][0]), pts[j][1] + w * (pts[j + 1][1] - pts[j][1])))
    out[0], out[-1] = (0.0, 0.0), (1 + hte, 0.0)
    return out


def element_points(chord, le, deflection, thick, hte, n):
    """Point k (periodic in n, n even) clockwise from the LE: upper LE -> TE, lower TE -> LE.
    The section is symmetric; it is scaled to the chord, rotated by DEFLECTION (TE down)
    about the LE and translated to `le`."""
    half = half_points(n // 2, thick, hte)
    ring = half + [(x, -y) for x, y in reversed(half[1:-1])]
    c, s = math.cos(math.radians(deflection)), math.sin(math.radians(deflection))
    def p(k):
        x, y = ring[k % n]
        x, y = chord * x, chord * y
        return le[0] + c * x + s * y, le[1] - s * x + c * y
    return p


def outer_points(v, counts):
    """Points along one outer edge split into blocks with `counts` points and two-point
    overlaps; block c starts at v[c]; v[-1] is the last point. Returns per-block lists."""
    out, starts = [], []
    for c, n in enumerate(counts):
        starts.append(len(out))
        last = c == len(counts) - 1
        m = n - 1 if last else n - 2
        out += [v[c] + (v[c + 1] - v[c]) * k / m for k in range(m + (1 if last else 0))]
    return [out[s0:s0 + n] for s0, n in zip(starts, counts)]


def sketch_layout(segs, seg_no, ring_no, holes):
    """The --layout string of plot_grid.py that draws the computational region as the
    physical arrangement: blocks in their rows and columns, each ring's four segments
    around its hole (LE left, upper above, TE right, lower below). Mirrors the sizing
    rules of plot_computational() in postprocess/scripts/plot_grid.py."""
    scale = 1.0 / max(max(il, jl) for il, jl, _ in segs.values())
    cell_w = max(il for il, _, _ in segs.values()) * scale * 1.8
    cell_h = max(jl for _, jl, _ in segs.values()) * scale * 1.8
    size = {s: (max(il * scale, 0.4), max(jl * scale, 0.4)) for s, (il, jl, _) in segs.items()}
    gap = 0.25
    xcol, cursor = {}, 0.0
    for c in range(NCOL):
        col_holes = [h for h in holes if h[0] == c]
        if col_holes:
            cursor += max(size[ring_no[h][0]][0] for h in col_holes) + gap
        xcol[c] = cursor
        members = [size[seg_no[(c, r)]][0] for r in range(NROW) if (c, r) in seg_no]
        cursor += max(members) + gap
        if col_holes:
            cursor += max(size[ring_no[h][2]][0] for h in col_holes) + gap
    yrow, cursor = {}, 0.0
    for r in range(NROW):
        yrow[r] = cursor
        cursor += max(size[seg_no[(c, r)]][1] for c in range(NCOL) if (c, r) in seg_no) + gap
        if any(h[1] in (r, r + 1) for h in holes) and r < NROW - 1:
            cursor += 0.4 + gap           # slot for the upper ring segments of row r / lower of row r + 1
    place = {}
    for (c, r), s in seg_no.items():
        place[s] = (xcol[c], yrow[r])
    for (c, r), (le, up, te, lo) in ring_no.items():
        place[le] = (xcol[c] - gap - size[le][0], yrow[r])
        place[up] = (xcol[c], yrow[r + 1] - gap - 0.4)
        place[te] = (xcol[c] + size[up][0] + gap, yrow[r])
        place[lo] = (xcol[c], yrow[r] - gap - 0.4)
    return " ".join(f"{s}:{x / cell_w:.3f}:{y / cell_h:.3f}" for s, (x, y) in sorted(place.items()))


def main():
    holes = {e[1]: e for e in ELEMENTS}
    widths = [A, MMAIN, G, MFLAP, A]           # IL of the blocks in each column
    heights = [A, H, H, H, A]                  # JL of the blocks in each row
    # segment numbers: rings first (4 per element, in ELEMENTS order), then blocks row by row
    seg_no, ring_no = {}, {}
    n = 0
    for e in ELEMENTS:
        ring_no[e[1]] = [n + 1, n + 2, n + 3, n + 4]   # LE, upper, TE, lower
        n += 4
    for r in range(NROW):
        for c in range(NCOL):
            if (c, r) not in holes:
                n += 1
                seg_no[(c, r)] = n
    segs = {}
    # rings
    starts = {}
    for name, (c, r), chord, le, defl, thick, hte, m in ELEMENTS:
        npts = 2 * H + 2 * m - 8
        foil = element_points(chord, le, defl, thick, hte, npts)
        s_front = -(H - 1) // 2
        s_top = s_front + H - 2
        s_rear = s_top + m - 2
        s_bot = s_rear + H - 2
        le_s, up_s, te_s, lo_s = ring_no[(c, r)]
        starts[(c, r)] = (foil, s_top, m)
        for s, il, st, north in ((le_s, H, s_front, (seg_no[(c - 1, r)], 1)),
                                 (up_s, m, s_top, (seg_no[(c, r + 1)], 4)),
                                 (te_s, H, s_rear, (seg_no[(c + 1, r)], -3)),
                                 (lo_s, m, s_bot, (seg_no[(c, r - 1)], -2))):
            ring = ring_no[(c, r)]
            k = ring.index(s)
            segs[s] = (il, R, {1: ("M", ring[(k + 1) % 4], 3), 3: ("M", ring[(k - 1) % 4], 1),
                               4: ("F", [foil(st + i) for i in range(il)]), 2: ("M",) + north})
    # outer edges: column breakpoints from the elements' upper-surface segments
    def col_x(c):
        for (hc, hr), (foil, s_top, m) in starts.items():
            if hc == c:
                return foil(s_top)[0]
        raise ValueError(c)
    def col_end_x(c):  # x of the last point of the upper-surface segments in column c
        return max(f(s_top + m - 1)[0] for (hc, _), (f, s_top, m) in starts.items() if hc == c)
    xs = [X0, col_x(1), col_end_x(1), col_x(3), col_end_x(3), X1]
    ys = [Y0, *YROWS, Y1]
    bottom = outer_points(xs, widths)
    left = outer_points(ys, heights)
    for (c, r), s in seg_no.items():
        il, jl = widths[c], heights[r]
        sides = {}
        # West
        if c == 0:
            sides[3] = ("F", [(X0, y) for y in left[r]])
        elif (c - 1, r) in holes:
            sides[3] = ("M", ring_no[(c - 1, r)][2], -2)
        else:
            sides[3] = ("M", seg_no[(c - 1, r)], 1)
        # East
        if c == NCOL - 1:
            sides[1] = ("F", [(X1, y) for y in left[r]])
        elif (c + 1, r) in holes:
            sides[1] = ("M", ring_no[(c + 1, r)][0], 2)
        else:
            sides[1] = ("M", seg_no[(c + 1, r)], 3)
        # South
        if r == 0:
            sides[4] = ("F", [(x, Y0) for x in bottom[c]])
        elif (c, r - 1) in holes:
            sides[4] = ("M", ring_no[(c, r - 1)][1], 2)
        else:
            sides[4] = ("M", seg_no[(c, r - 1)], 2)
        # North
        if r == NROW - 1:
            sides[2] = ("F", [(x, Y1) for x in bottom[c]])
        elif (c, r + 1) in holes:
            sides[2] = ("M", ring_no[(c, r + 1)][3], -2)
        else:
            sides[2] = ("M", seg_no[(c, r + 1)], 4)
        segs[s] = (il, jl, sides)
    write_deck("tri_element.inp", segs)
    with open("tri_element_layout.txt", "w") as f:
        f.write(sketch_layout(segs, seg_no, ring_no, holes) + "\n")
    print(f"tri_element.inp: {len(segs)} segments")


if __name__ == "__main__":
    main()
