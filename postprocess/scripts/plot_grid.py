#!/usr/bin/python3
"""Draws a segwave grid run as two PNGs.

    /usr/bin/python3 plot_grid.py RUN_DIR [--prefix NAME] [--out DIR] [--title TEXT]
                                          [--zoom XMIN XMAX YMIN YMAX] [--columns N]
                                          [--layout "s:col:row ..."]

RUN_DIR holds grid.xyz (formatted 2D multi-block Plot3D, one block per segment) and
restart.sgw (its deck part gives the topology: side types, matches). Writes
  NAME_physical.png       the physical grid, each segment in its own colour, fixed
                          sides in black, the N-sided cells of irregular junctions
                          (N != 4 segment corners meeting) filled in red;
  NAME_computational.png  the computational region as the INMESH report's Figures 1a-7a sketch
                          it: one rectangle per segment (number, IL x JL), fixed sides
                          solid, matched sides dashed, and each match drawn as a line
                          labelled with the two side numbers (r: reversed order).
NAME defaults to "grid", DIR to RUN_DIR. Needs numpy and matplotlib.
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Polygon, Rectangle  # noqa: E402

SIDE_NAMES = {1: "E", 2: "N", 3: "W", 4: "S"}


def read_plot3d(path):
    with open(path) as f:
        tok = f.read().split()
    k = 0
    nb = int(tok[k]); k += 1
    dims = []
    for _ in range(nb):
        dims.append((int(tok[k]), int(tok[k + 1]))); k += 2
    blocks = []
    for ni, nj in dims:
        n = ni * nj
        x = np.array(tok[k:k + n], dtype=float).reshape(nj, ni); k += n
        y = np.array(tok[k:k + n], dtype=float).reshape(nj, ni); k += n
        blocks.append((x, y))
    return blocks


def read_topology(path):
    """Segments from the deck part of a restart file: list of dicts
    {il, jl, sides: {nsid: (ntyp, mseg, msid, kseg, ksid)}}."""
    with open(path) as f:
        lines = f.read().splitlines()
    assert lines[0].startswith("segwave-restart"), f"{path}: not a segwave restart file"
    tok = []
    for ln in lines[1:]:
        if ln.strip() == "mesh":
            break
        tok += ln.replace(",", " ").split()
    vals = [float(t) for t in tok]
    k = 5  # card (1)
    segs = []
    while k < len(vals):
        il, jl = int(vals[k + 1]), int(vals[k + 2]); k += 3
        sides = {}
        for _ in range(4):
            nsid, ntyp, mseg, msid, kseg, ksid = (int(v) for v in vals[k:k + 6]); k += 6
            sides[nsid] = (ntyp, mseg, msid, kseg, ksid)
            if ntyp != 0:
                k += 2 * (jl if nsid in (1, 3) else il)
        segs.append({"il": il, "jl": jl, "sides": sides})
    return segs


# Corners as (side at i/j end), with the end of each side they sit on.
# East/West sides run south->north, North/South sides west->east.
CORNERS = {"SW": ((3, 0), (4, 0)), "SE": ((1, 0), (4, 1)), "NE": ((1, 1), (2, 1)), "NW": ((3, 1), (2, 0))}


def corner_of(side, end):
    for name, pair in CORNERS.items():
        if (side, end) in pair:
            return name
    raise ValueError((side, end))


def inner_corner(seg, name):
    il, jl = seg["il"], seg["jl"]
    i = 1 if "W" in name else il - 2
    j = 1 if "S" in name else jl - 2
    return i, j


def ghost_corner(seg, name):
    il, jl = seg["il"], seg["jl"]
    return (0 if "W" in name else il - 1), (0 if "S" in name else jl - 1)


def junction_cycles(segs):
    """Cycles of segment corners whose two sides are both matched, walking across
    matches; returns the cycles (lists of (segment 0-based, corner name))."""
    seen, cycles = set(), []
    for s, seg in enumerate(segs):
        for name, pair in CORNERS.items():
            if (s, name) in seen:
                continue
            if any(seg["sides"][side][0] != 0 for side, _ in pair):
                continue
            cycle, cur, via, ok = [], (s, name), pair[0], True
            while True:
                cs, cn = cur
                cycle.append(cur)
                side, end = via
                ntyp, mseg, msid, _, _ = segs[cs]["sides"][side]
                ps, pside = mseg - 1, abs(msid)
                pend = end if msid > 0 else 1 - end
                pname = corner_of(pside, pend)
                other = [p for p in CORNERS[pname] if p[0] != pside][0]
                if segs[ps]["sides"][other[0]][0] != 0:
                    ok = False
                    break
                cur, via = (ps, pname), other
                if cur == (s, name) or len(cycle) > 64:
                    break
            for c in cycle:
                seen.add(c)
            if ok and cur == (s, name):
                cycles.append(cycle)
    return cycles


def colours(n):
    cmap = plt.get_cmap("tab10" if n <= 10 else "tab20")
    return [cmap(k % cmap.N) for k in range(n)]


def plot_physical(blocks, segs, path, title, zoom):
    fig, ax = plt.subplots(figsize=(10, 7))
    cols = colours(len(blocks))
    cycles = junction_cycles(segs) if segs else []
    irregular = [c for c in cycles if len(c) != 4]
    ghosts = {(s, ghost_corner(segs[s], n)) for c in irregular for s, n in c}
    for s, (x, y) in enumerate(blocks):
        nj, ni = x.shape
        ok = np.ones_like(x, dtype=bool)
        for (gs, (gi, gj)) in ghosts:
            if gs == s:
                ok[gj, gi] = False
        for j in range(nj):
            for i in range(ni - 1):
                if ok[j, i] and ok[j, i + 1]:
                    ax.plot(x[j, i:i + 2], y[j, i:i + 2], color=cols[s], lw=0.5)
        for i in range(ni):
            for j in range(nj - 1):
                if ok[j, i] and ok[j + 1, i]:
                    ax.plot(x[j:j + 2, i], y[j:j + 2, i], color=cols[s], lw=0.5)
        ax.plot([], [], color=cols[s], label=f"segment {s + 1}")
        if segs:
            for side, line in ((1, (slice(None), -1)), (2, (-1, slice(None))), (3, (slice(None), 0)),
                               (4, (0, slice(None)))):
                if segs[s]["sides"][side][0] != 0:
                    ax.plot(x[line], y[line], color="black", lw=1.6)
    for c in irregular:
        pts = []
        for s, n in c:
            i, j = inner_corner(segs[s], n)
            pts.append((blocks[s][0][j, i], blocks[s][1][j, i]))
        ax.add_patch(Polygon(pts, closed=True, facecolor=(1, 0.3, 0.3, 0.45), edgecolor="red", lw=1.2))
    if irregular:
        ax.plot([], [], color="red", lw=4, alpha=0.5, label=f"{len(c)}-sided junction cells")
    ax.set_aspect("equal")
    if zoom:
        ax.set_xlim(zoom[0], zoom[1])
        ax.set_ylim(zoom[2], zoom[3])
    ax.set_title(title + ": physical grid")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def side_anchor(rect, side):
    x0, y0, w, h = rect
    return {1: (x0 + w, y0 + h / 2), 2: (x0 + w / 2, y0 + h), 3: (x0, y0 + h / 2), 4: (x0 + w / 2, y0)}[side]


def parse_layout(text):
    """'s:col:row s:col:row ...' -> {segment 0-based: (col, row)} (rows count upwards)."""
    out = {}
    for item in (text or "").split():
        s, c, r = item.split(":")
        out[int(s) - 1] = (float(c), float(r))
    return out


def plot_computational(segs, path, title, columns, layout=None):
    n = len(segs)
    ncol = columns or max(1, math.ceil(math.sqrt(n)))
    scale = 1.0 / max(max(s["il"], s["jl"]) for s in segs)
    cell_w = max(s["il"] for s in segs) * scale * 1.8
    cell_h = max(s["jl"] for s in segs) * scale * 1.8
    rects = []
    layout = layout or {}
    for k, s in enumerate(segs):
        r, c = divmod(k, ncol)
        w, h = max(s["il"] * scale, 0.4), max(s["jl"] * scale, 0.4)  # small segments stay legible
        if k in layout:
            c, r = layout[k][0], -layout[k][1]
        rects.append((c * cell_w, -r * cell_h, w, h))
    ncols_used = max(x for x, _, _, _ in rects) / cell_w + 1
    nrows_used = (max(y for _, y, _, _ in rects) - min(y for _, y, _, _ in rects)) / cell_h + 1
    fig, ax = plt.subplots(figsize=(2.6 * ncols_used + 1, 2.4 * nrows_used + 1))
    cols = colours(n)
    for k, (s, rect) in enumerate(zip(segs, rects)):
        x0, y0, w, h = rect
        ax.add_patch(Rectangle((x0, y0), w, h, facecolor=(*cols[k][:3], 0.18), edgecolor="none"))
        for side in (1, 2, 3, 4):
            ntyp = s["sides"][side][0]
            a = {1: ((x0 + w, y0), (x0 + w, y0 + h)), 2: ((x0, y0 + h), (x0 + w, y0 + h)),
                 3: ((x0, y0), (x0, y0 + h)), 4: ((x0, y0), (x0 + w, y0))}[side]
            ax.plot([a[0][0], a[1][0]], [a[0][1], a[1][1]], color="black" if ntyp else cols[k],
                    lw=2.2 if ntyp else 1.5, ls="-" if ntyp else "--")
            px, py = side_anchor(rect, side)
            off = 0.06
            dx = {1: -off, 2: 0, 3: off, 4: 0}[side]
            dy = {1: 0, 2: -off, 3: 0, 4: off}[side]
            ax.text(px + dx, py + dy, f"{side}{'F' if ntyp else 'M'}", fontsize=7, ha="center", va="center")
        small = w < 0.5  # narrow: keep the number and size clear of the E/W side labels
        ax.text(x0 + w / 2, y0 + h / 2, f"{k + 1}\n{s['il']} x {s['jl']}", ha="center", va="center",
                fontsize=7 if small else 10, weight="bold")
    drawn = set()
    for k, s in enumerate(segs):
        for side in (1, 2, 3, 4):
            ntyp, mseg, msid, _, _ = s["sides"][side]
            if ntyp != 0:
                continue
            key = tuple(sorted(((k, side), (mseg - 1, abs(msid)))))
            if key in drawn:
                continue
            drawn.add(key)
            p = side_anchor(rects[k], side)
            q = side_anchor(rects[mseg - 1], abs(msid))
            rad = 0.0 if (mseg - 1 != k) else 0.6
            if math.hypot(p[0] - q[0], p[1] - q[1]) > 1.5 * cell_w:
                rad = 0.25
            ax.annotate("", xy=q, xytext=p, arrowprops=dict(arrowstyle="<->", color="0.25", lw=1.0,
                                                             connectionstyle=f"arc3,rad={rad}"))
            # midpoint of matplotlib's arc3 quadratic Bezier (control point mid + rad (dy, -dx))
            dx, dy = q[0] - p[0], q[1] - p[1]
            mx, my = (p[0] + q[0]) / 2 + 0.5 * rad * dy, (p[1] + q[1]) / 2 - 0.5 * rad * dx
            lab = f"{k + 1}.{side}-{mseg}.{abs(msid)}" + ("r" if msid < 0 else "")
            ax.text(mx, my, lab, fontsize=7, color="0.1", ha="center", va="center",
                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="0.6", lw=0.5))
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.margins(0.08)
    ax.axis("off")
    ax.set_title(title + ": computational region\n(solid: fixed side F, dashed: matched side M; "
                 "s.n-t.m: side n of segment s matched to side m of t, r = reversed)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--prefix", default="grid")
    ap.add_argument("--out", default=None)
    ap.add_argument("--title", default=None)
    ap.add_argument("--zoom", nargs=4, type=float, default=None)
    ap.add_argument("--columns", type=int, default=0)
    ap.add_argument("--layout", default=None,
                    help="placement of the sketch's rectangles: 's:col:row ...' (rows upwards)")
    a = ap.parse_args(argv)
    out = a.out or a.run_dir
    os.makedirs(out, exist_ok=True)
    blocks = read_plot3d(os.path.join(a.run_dir, "grid.xyz"))
    rs = os.path.join(a.run_dir, "restart.sgw")
    segs = read_topology(rs) if os.path.exists(rs) else []
    title = a.title or a.prefix
    plot_physical(blocks, segs, os.path.join(out, a.prefix + "_physical.png"), title, a.zoom)
    if segs:
        plot_computational(segs, os.path.join(out, a.prefix + "_computational.png"), title, a.columns, parse_layout(a.layout))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
