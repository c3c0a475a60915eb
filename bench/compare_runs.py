#!/usr/bin/env python3
"""Compares two `segwave run` output directories: every number of summary.json (timings
left out) relative to its reference value, and every column of the CSV files relative
to that column's largest magnitude in the reference. Prints the largest differences and
exits 1 if any exceeds the bound (default 1e-6).

    bench/compare_runs.py REFERENCE_DIR OTHER_DIR [--bound 1e-6]
"""
import argparse
import csv
import json
import os
import sys

SKIP = ("runtime_seconds", "timing", "case")


def leaves(node, path=""):
    if isinstance(node, dict):
        for k, v in node.items():
            if k not in SKIP:
                yield from leaves(v, f"{path}.{k}" if path else k)
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, f"{path}[{i}]")
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield path, float(node)


def compare_summary(ref, other):
    a, b = dict(leaves(json.load(open(ref)))), dict(leaves(json.load(open(other))))
    worst = []
    for key, va in a.items():
        if key not in b:
            worst.append((float("inf"), f"summary.json {key}: missing"))
            continue
        vb = b[key]
        d = abs(va - vb) / abs(va) if va != 0 else abs(vb)
        worst.append((d, f"summary.json {key}: {va!r} vs {vb!r}"))
    return worst


def compare_csv(ref, other, name):
    ra, rb = list(csv.reader(open(ref))), list(csv.reader(open(other)))
    if len(ra) != len(rb):
        return [(float("inf"), f"{name}: {len(ra)} lines vs {len(rb)}")]
    header = ra[0]
    cols = len(header)
    scale = [0.0] * cols
    for row in ra[1:]:
        for c in range(cols):
            scale[c] = max(scale[c], abs(float(row[c])))
    worst = [0.0] * cols
    where = [""] * cols
    for line, (x, y) in enumerate(zip(ra[1:], rb[1:]), start=2):
        for c in range(cols):
            d = abs(float(x[c]) - float(y[c])) / scale[c] if scale[c] > 0 else abs(float(y[c]))
            if d > worst[c]:
                worst[c], where[c] = d, f"line {line}: {x[c]} vs {y[c]}"
    return [(worst[c], f"{name} {header[c]} (relative to max {scale[c]:.3g}) {where[c]}") for c in range(cols)]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("reference")
    p.add_argument("other")
    p.add_argument("--bound", type=float, default=1e-6)
    o = p.parse_args()
    results = compare_summary(os.path.join(o.reference, "summary.json"), os.path.join(o.other, "summary.json"))
    for f in sorted(os.listdir(o.reference)):
        if f.endswith(".csv") and os.path.exists(os.path.join(o.other, f)):
            results += compare_csv(os.path.join(o.reference, f), os.path.join(o.other, f), f)
    results.sort(key=lambda r: -r[0])
    for d, text in results[:8]:
        print(f"{d:.3e}  {text}")
    worst = results[0][0] if results else 0.0
    print(f"largest relative difference {worst:.3e} (bound {o.bound:g}): {'ok' if worst <= o.bound else 'EXCEEDED'}")
    return 0 if worst <= o.bound else 1


if __name__ == "__main__":
    sys.exit(main())
