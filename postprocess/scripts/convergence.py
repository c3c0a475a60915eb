#!/usr/bin/env python3
"""Grid convergence of run figures: observed order, Richardson value and GCI (Roache).

usage: convergence.py [--ratio R] [--formal-order P] [--figure NAME=KEY ...]
                      [--csv FILE] [--markdown FILE] DIR DIR DIR [DIR ...]

DIR: the output directories of one case on successive refinement levels, coarsest first,
each refined by R (default 2) from the one before; each holds the summary.json of its run.
KEY: a dotted summary.json key (duncan.computed.first_trough), or KEY1-KEY2 for the
difference of two (first wave height: duncan.computed.first_crest-duncan.computed.first_trough).
Without --figure, the Duncan figures (DUNCAN_FIGURES below) are used.

For every figure and every three consecutive levels: the observed order
p = ln((f1 - f2) / (f2 - f3)) / ln R, the Richardson value f3 + (f3 - f2) / (R^p - 1) and the
fine level's grid convergence index Fs |f3 - f2| / (R^p - 1) with Fs = 1.25; when the
differences do not shrink monotonically the formal order P (default 2) and Fs = 3 are used
and the row says so. With two levels only, the two-level GCI with the formal order and Fs = 3.
The Richardson part is the module's segwave.richardson (PYTHONPATH=build/release/python).
Writes a table on standard output, and CSV / Markdown files when asked.
"""
import argparse
import csv
import json
import math
import pathlib
import sys

import segwave

DUNCAN_FIGURES = [
    ("wavelength, zero-crossing (m)", "duncan.computed.wavelengths.zero_crossing"),
    ("wavelength, crest-to-crest (m)", "duncan.computed.wavelengths.crest_to_crest"),
    ("wavelength, fitted (m)", "duncan.computed.wavelengths.fitted"),
    ("first trough (m)", "duncan.computed.first_trough"),
    ("first crest (m)", "duncan.computed.first_crest"),
    ("first wave height (m)", "duncan.computed.first_crest-duncan.computed.first_trough"),
    ("C_L, last-quarter mean", "last_quarter_mean.lift_coefficient"),
    ("C_D from pressure, last-quarter mean", "last_quarter_mean.drag_coefficient"),
    ("C_W from the train's energy flux", "train.wave_resistance_coefficient"),
]


class FigureError(Exception):
    pass


def lookup(summary, key, source):
    value = summary
    for part in key.split("."):
        if not isinstance(value, dict) or part not in value:
            raise FigureError(f"{source}: no key '{key}' (missing '{part}')")
        value = value[part]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise FigureError(f"{source}: key '{key}' is not a number ({value!r})")
    return float(value)


def figure_value(summary, expression, source):
    parts = expression.split("-")
    if len(parts) == 1:
        return lookup(summary, parts[0], source)
    if len(parts) == 2:
        return lookup(summary, parts[0], source) - lookup(summary, parts[1], source)
    raise FigureError(f"figure '{expression}': a key or KEY1-KEY2")


def read_summary(directory):
    path = pathlib.Path(directory) / "summary.json"
    try:
        with open(path) as f:
            summary = json.load(f)
    except OSError as e:
        raise FigureError(f"{path}: cannot read ({e.strerror})")
    except json.JSONDecodeError as e:
        raise FigureError(f"{path}: line {e.lineno}: not JSON ({e.msg})")
    if summary.get("status", "completed") != "completed":
        raise FigureError(f"{path}: the run did not complete (status '{summary.get('status')}')")
    return summary


def study(values, ratio, formal_order):
    """Rows for one figure's level values (coarsest first): one per three consecutive levels
    (or one two-level row when there are two)."""
    rows = []
    if len(values) == 2:
        bar = 3.0 * abs(values[1] - values[0]) / (ratio**formal_order - 1.0)
        rows.append({"levels": (0, 1), "converging": False, "order": formal_order,
                     "extrapolated": values[1], "gci": bar})
        return rows
    for k in range(len(values) - 2):
        r = segwave.richardson(values[k], values[k + 1], values[k + 2], ratio, formal_order)
        rows.append({"levels": (k, k + 1, k + 2), "converging": r.converging, "order": r.order,
                     "extrapolated": r.extrapolated, "gci": r.error_bar})
    return rows


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dirs", nargs="+", help="run directories, coarsest first")
    p.add_argument("--ratio", type=float, default=2.0)
    p.add_argument("--formal-order", type=float, default=2.0)
    p.add_argument("--figure", action="append", default=[], metavar="NAME=KEY")
    p.add_argument("--csv")
    p.add_argument("--markdown")
    a = p.parse_args(argv)
    if len(a.dirs) < 2:
        p.error("give at least two run directories (three for an observed order)")
    figures = []
    for f in a.figure:
        if "=" not in f or not f.split("=", 1)[0] or not f.split("=", 1)[1]:
            p.error(f"--figure '{f}': NAME=KEY")
        figures.append(tuple(f.split("=", 1)))
    a.figures = figures or DUNCAN_FIGURES
    return a


def main(argv):
    a = parse(argv)
    try:
        summaries = [(d, read_summary(d)) for d in a.dirs]
        table = []
        for name, key in a.figures:
            values = [figure_value(s, key, str(pathlib.Path(d) / "summary.json")) for d, s in summaries]
            for row in study(values, a.ratio, a.formal_order):
                row.update(figure=name, key=key, values=values)
                table.append(row)
        points = [s.get("grid_points") for _, s in summaries]
    except (FigureError, segwave.Error) as e:
        print(f"convergence.py: {e}", file=sys.stderr)
        return 1

    def level_names(row):
        return "/".join(str(k) for k in row["levels"])

    def fmt(v):
        return f"{v:.6g}"

    header = (["figure"] + [f"level {k}" for k in range(len(a.dirs))] +
              ["levels", "observed order", "extrapolated", "GCI", "GCI / |extrapolated|"])
    lines = []
    for row in table:
        rel = row["gci"] / abs(row["extrapolated"]) if row["extrapolated"] != 0 else math.inf
        order = fmt(row["order"]) if row["converging"] else f"not monotone (formal {fmt(row['order'])})"
        lines.append([row["figure"]] + [fmt(v) for v in row["values"]] +
                     [level_names(row), order, fmt(row["extrapolated"]), fmt(row["gci"]), f"{100 * rel:.2f} %"])
    widths = [max(len(str(x)) for x in col) for col in zip(header, *lines)]
    print("grid points: " + " / ".join(str(n) for n in points))
    for line in [header] + lines:
        print("  ".join(str(x).ljust(w) for x, w in zip(line, widths)))

    if a.csv:
        tmp = pathlib.Path(a.csv + ".tmp")
        with open(tmp, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["figure", "key"] + [f"level_{k}" for k in range(len(a.dirs))] +
                       ["levels", "converging", "order", "extrapolated", "gci"])
            for row in table:
                w.writerow([row["figure"], row["key"]] + [repr(v) for v in row["values"]] +
                           [level_names(row), int(row["converging"]), repr(row["order"]),
                            repr(row["extrapolated"]), repr(row["gci"])])
        tmp.replace(a.csv)
    if a.markdown:
        tmp = pathlib.Path(a.markdown + ".tmp")
        with open(tmp, "w") as f:
            f.write("| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n")
            for line in lines:
                f.write("| " + " | ".join(line) + " |\n")
        tmp.replace(a.markdown)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
