#!/usr/bin/env python3
"""Writes the INMESH deck of a lifting foil beneath a free surface (the cases
translating_hydrofoil and duncan1983).

The topology is the INMESH report's Example 4 (cases/foil_in_rectangle/make_deck.py) with the wake
cut added: the rear ring segment and the block behind it are split along the line from the
trailing edge to the downstream boundary, so that the cut lies on M connections, as the
flow solver's cuts must (docs/flow.md). 14 segments:
  ring (i clockwise, j outward): 1 front (LE), 2 upper surface, 3 rear above the cut,
    4 rear below the cut, 5 lower surface;
  blocks (i to the right, j up): 6 lower-left, 7 bottom, 8 lower-right, 9 right below the
    cut, 10 right above the cut, 11 upper-right, 12 top, 13 upper-left, 14 left.
Five-sided junction cells sit at the ring's four corners, as in Example 4. The wake cut is
(segment 3, East) then (segment 10, South): both B sides (the owning segments) lie above
the cut. The body loop from the trailing edge: South of 4, 5, 1, 2, 3. The rectangle is
[X0, X1] x [Y0, 0]; its upper side (North of 13, 12, 11) is the still free surface y = 0.

Geometry: NACA 4-digit symmetric section with the closed trailing-edge coefficient
(-0.1036: a sharp edge for the Kutta condition), chord c, angle of attack alpha (nose up),
mid-chord at (0, -depth).

Usage: python3 make_deck.py OUT.inp [key=value ...]
  c (chord, m), t (thickness / chord), alpha (deg), depth (of the mid-chord, m),
  x0, x1, y0 (domain, m), dx (surface spacing, m), ymid (half height of the middle row
  about the mid-chord, m), q (points across the top row), p (across the bottom row),
  h (points of the front ring segment and of the rear pair together, odd),
  m (points of the upper/lower surface ring segments; default from dx), r (across the ring).
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from deck_tools import piecewise, write_deck  # noqa: E402

REALS = ("c", "t", "alpha", "depth", "x0", "x1", "y0", "dx", "ymid")
cfg = dict(c=0.203, t=0.12, alpha=5.0, depth=0.21, x0=-2.0, x1=4.0, y0=-1.5, dx=0.02, ymid=0.12,
           q=9, p=16, h=7, m=21, r=7)
for arg in sys.argv[2:]:
    k, v = arg.split("=")
    if k not in cfg:
        sys.exit(f"make_deck.py: unknown parameter {k}")
    cfg[k] = float(v) if k in REALS else int(v)
CH, ALPHA, YC = cfg["c"], math.radians(cfg["alpha"]), -cfg["depth"]
X0, X1, Y0, Y1 = cfg["x0"], cfg["x1"], cfg["y0"], 0.0
H, R, P, Q = cfg["h"], cfg["r"], cfg["p"], cfg["q"]
if H % 2 == 0 or H < 5:
    sys.exit("make_deck.py: h must be odd and >= 5")
# Upper-surface segment: its span on the surface row should have the surface spacing dx.
M = cfg["m"] if cfg["m"] > 0 else max(5, round((CH * math.cos(ALPHA) + 2 * cfg["ymid"]) / cfg["dx"]) + 2)
N = 2 * H + 2 * M - 8  # points around the foil (periodic, 2-line overlaps)


def half_thickness(x):
    t = cfg["t"]
    return 5 * t * (0.2969 * math.sqrt(max(x, 0.0)) - 0.1260 * x - 0.3516 * x ** 2
                    + 0.2843 * x ** 3 - 0.1036 * x ** 4)


def foil(k):
    """Point k (periodic in N) clockwise from the LE: upper LE->TE, lower TE->LE."""
    u = (k % N) / N
    xi = 2 * u if u <= 0.5 else 2 - 2 * u  # 0 at the LE, 1 at the TE
    # half cosine (clustered at both ends) blended with a quarter cosine (LE only): the
    # trailing-edge cells stay large enough for the grid lines to turn round the sharp edge
    xc = 0.5 * (1 - math.cos(math.pi * xi)) / 2 + 0.5 * (1 - math.cos(math.pi * xi / 2))
    yc = half_thickness(xc) if u <= 0.5 else -half_thickness(xc)
    x, y = CH * (xc - 0.5), CH * yc  # mid-chord at the origin
    # nose up: the leading edge rises by (c/2) sin(alpha)
    return (x * math.cos(ALPHA) + y * math.sin(ALPHA), YC - x * math.sin(ALPHA) + y * math.cos(ALPHA))


S_FRONT = -(H - 1) // 2
S_TOP = S_FRONT + H - 2
S_REAR = S_TOP + M - 2
TE = N // 2
HA = TE - S_REAR + 2          # rear segment above the cut: its line i = HA - 1 is the cut
HB = S_REAR + H - 1 - TE + 1  # rear segment below: its West side i = 1 is the cut
S_BOT = S_REAR + H - 2


def geometric(v0, v1, n, d_end):
    """n + 1 points from v0 to v1 whose spacing grows geometrically towards v0, the last
    interval (at v1) being d_end: the deep rows stay coarse, the box keeps its spacing."""
    L = abs(v1 - v0)
    lo, hi = 1.0 + 1e-12, 10.0
    if d_end * n >= L:
        return [v0 + (v1 - v0) * k / n for k in range(n + 1)]
    for _ in range(200):  # ratio q: d_end (q^n - 1) / (q - 1) = L
        q = 0.5 * (lo + hi)
        lo, hi = (q, hi) if d_end * (q ** n - 1) / (q - 1) < L else (lo, q)
    d = [d_end * q ** (n - 1 - k) for k in range(n)]
    out, v = [v0], v0
    for dk in d:
        v += dk * (1 if v1 > v0 else -1)
        out.append(v)
    out[-1] = v1
    return out


def main():
    assert TE == S_REAR + (H - 1) // 2 and HA + HB - 2 == H
    # the ring's box: the foil's x extent plus the middle row's half height on both ends
    xa, xb = foil(0)[0] - cfg["ymid"], foil(TE)[0] + cfg["ymid"]
    A = max(4, round((xa - X0) / cfg["dx"]) + 2)
    C = max(4, round((X1 - xb) / cfg["dx"]) + 1)
    top, st = piecewise(X0, xa, xb, X1, A, M, C)
    # vertical sides: geometric below the box (deep, coarse), uniform in and above it
    d_mid = 2 * cfg["ymid"] / (H - 2)
    # The middle band is centred where the chord line, continued behind the trailing edge,
    # meets the box: the cut then leaves the edge along the bisector of its wedge (a cut
    # pulled towards the mid-chord depth leaves at 4 deg against the 3 deg of the lower
    # surface's extension at 5 deg incidence, and the trailing-edge cell folds).
    YB = foil(TE)[1] - cfg["ymid"] * math.tan(ALPHA)
    side = geometric(Y0, YB - cfg["ymid"], P - 2, d_mid)[:-1]
    side += [YB - cfg["ymid"] + d_mid * k for k in range(H - 2)]
    side += geometric(Y1, YB + cfg["ymid"], Q - 1, d_mid)[::-1]  # uniform when the gap is small
    sl = (0, P - 2, P + H - 4)
    segs = {}
    ring = {1: (H, S_FRONT, ("M", 14, 1)), 2: (M, S_TOP, ("M", 12, 4)), 3: (HA, S_REAR, ("M", 10, -3)),
            4: (HB, TE, ("M", 9, -3)), 5: (M, S_BOT, ("M", 7, -2))}
    for s, (il, start, north) in ring.items():
        segs[s] = (il, R, {1: ("M", s % 5 + 1, 3), 3: ("M", (s - 2) % 5 + 1, 1),
                           4: ("F", [foil(start + i) for i in range(il)]), 2: north})
    row = lambda y, xs: [(x, y) for x in xs]
    col = lambda x, ys: [(x, y) for y in ys]
    st_ = [top[st[0]:st[0] + A], top[st[1]:st[1] + M], top[st[2]:st[2] + C]]
    mid = side[sl[1]:sl[1] + H]
    sd_ = [side[sl[0]:sl[0] + P], mid, side[sl[2]:sl[2] + Q]]
    # Spacing control (KSEG, KSID) on the East and West sides of the blocks below and
    # behind the ring: every eta line keeps the outer sides' vertical distribution, so
    # the deep coarse rows do not drag the ring's lower corners down (Laplace would space
    # the rows evenly from the bottom to the foil and fold the trailing-edge cell).
    K6, K8 = (6, 3), (8, 1)
    segs[6] = (A, P, {3: ("F", col(X0, sd_[0])) + K6, 4: ("F", row(Y0, st_[0])), 1: ("M", 7, 3) + K8,
                      2: ("M", 14, 4)})
    segs[7] = (M, P, {4: ("F", row(Y0, st_[1])), 3: ("M", 6, 1) + K6, 1: ("M", 8, 3) + K8, 2: ("M", 5, -2)})
    segs[8] = (C, P, {4: ("F", row(Y0, st_[2])), 1: ("F", col(X1, sd_[0])) + K8, 3: ("M", 7, 1) + K6,
                      2: ("M", 9, 4)})
    segs[9] = (C, HB, {1: ("F", col(X1, mid[:HB])) + (9, 1), 4: ("M", 8, 2), 2: ("M", 10, 4), 3: ("M", 4, -2, 9, 1)})
    segs[10] = (C, HA, {1: ("F", col(X1, mid[HB - 2:])) + (10, 1), 4: ("M", 9, 2), 2: ("M", 11, 4),
                        3: ("M", 3, -2, 10, 1)})
    K11, K13 = (11, 1), (13, 3)  # the rows above the ring, likewise
    segs[11] = (C, Q, {1: ("F", col(X1, sd_[2])) + K11, 2: ("F", row(Y1, st_[2])), 4: ("M", 10, 2),
                       3: ("M", 12, 1) + K13})
    segs[12] = (M, Q, {2: ("F", row(Y1, st_[1])), 1: ("M", 11, 3) + K11, 3: ("M", 13, 1) + K13, 4: ("M", 2, 2)})
    segs[13] = (A, Q, {2: ("F", row(Y1, st_[0])), 3: ("F", col(X0, sd_[2])) + K13, 1: ("M", 12, 3) + K11,
                       4: ("M", 14, 2)})
    segs[14] = (A, H, {3: ("F", col(X0, sd_[1])), 2: ("M", 13, 4), 4: ("M", 6, 2), 1: ("M", 1, 2)})
    write_deck(sys.argv[1], segs)
    n_pts = sum(il * jl for il, jl, _ in segs.values())
    print(f"{sys.argv[1]}: 14 segments, {n_pts} segment points, {A + M + C - 4} surface stations, "
          f"{N} points around the foil")


if __name__ == "__main__":
    main()
