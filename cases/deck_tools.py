"""Shared helpers of the cases' make_deck.py scripts: INMESH deck writing and the
piecewise point spacing of outer block edges. Imported by the scripts next to it."""


def piecewise(v0, v1, v2, v3, n0, n1, n2):
    """Points of three overlapping sides (n0, n1, n2 points, 2-point overlaps) along one
    outer edge: v0, v1, v2 are the first points of the three sides, v3 the last point.
    Returns the values and the start index of each side."""
    out = [v0 + (v1 - v0) * k / (n0 - 2) for k in range(n0 - 2)]
    out += [v1 + (v2 - v1) * k / (n1 - 2) for k in range(n1 - 2)]
    out += [v2 + (v3 - v2) * k / (n2 - 1) for k in range(n2)]
    assert len(out) == n0 + n1 + n2 - 4
    return out, (0, n0 - 2, n0 + n1 - 4)


def write_deck(path, segs, fixed_ntyp=lambda nsid: 1, card1="1.0E-3 1.0E-6 2000 1.5 0"):
    """Writes an initial-run deck. segs: {NSEG: (IL, JL, {NSID: card})} with a card
    ("F", points[, KSEG, KSID]) for a fixed side (data in normal order, NTYP from
    fixed_ntyp(NSID)) or ("M", MSEG, MSID[, KSEG, KSID]) for a matched side."""
    lines = [card1]  # card (1): E1 E2 MAX RF INT
    for s in sorted(segs):
        il, jl, sides = segs[s]
        lines.append(f"{s} {il} {jl}")
        for nsid in (1, 2, 3, 4):
            c = sides[nsid]
            if c[0] == "F":
                kseg, ksid = (c[2], c[3]) if len(c) > 2 else (0, 0)
                n = jl if nsid in (1, 3) else il
                assert len(c[1]) == n, (s, nsid, len(c[1]), n)
                lines.append(f"{nsid} {fixed_ntyp(nsid)} 0 0 {kseg} {ksid}")
                lines += [f"{x:.10f} {y:.10f}" for x, y in c[1]]
            else:
                kseg, ksid = (c[3], c[4]) if len(c) > 3 else (0, 0)
                lines.append(f"{nsid} 0 {c[1]} {c[2]} {kseg} {ksid}")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
