"""Helpers shared by tables.py and figures.py: run `segwave linear` on a case text, save a figure."""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SEGWAVE = os.path.join(ROOT, "build", "release", "cases", "segwave")


def arguments(description, out_name):
    """The options every linear-reference script takes (--segwave, --out under out/, --panels), parsed."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--segwave", default=SEGWAVE)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", out_name))
    ap.add_argument("--panels", type=int, default=512)
    return ap.parse_args()


def run_case(segwave, out, name, text):
    """Writes out/name/case.toml, runs `segwave linear` into out/name; returns (summary, directory)."""
    d = os.path.join(out, name)
    os.makedirs(d, exist_ok=True)
    f = os.path.join(d, "case.toml")
    with open(f, "w") as fh:
        fh.write(text)
    res = subprocess.run([segwave, "linear", f, "--out", d], capture_output=True, text=True)
    if res.returncode != 0:
        sys.exit(f"segwave linear failed for {name}:\n{res.stderr}")
    with open(os.path.join(d, "summary.json")) as fh:
        return json.load(fh), d


def save_figure(fig, name):
    """Lays out and writes docs/figures/<name>."""
    fig.tight_layout()
    png = os.path.join(ROOT, "docs", "figures", name)
    fig.savefig(png, dpi=110)
    print(f"wrote {png}")
