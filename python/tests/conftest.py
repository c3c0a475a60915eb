# Shared fixtures of the Python tests: the module under test, the segwave program and the
# source tree (paths from ctest's environment; python/CMakeLists.txt sets them).
import os
import pathlib
import subprocess

import numpy as np
import pytest

import segwave

SOURCE_DIR = pathlib.Path(os.environ["SEGWAVE_SOURCE_DIR"])
SEGWAVE_EXE = os.environ["SEGWAVE_EXE"]
OUTPUT_DIR = pathlib.Path(os.environ["SEGWAVE_TEST_OUTPUT"])


@pytest.fixture
def out_dir(request):
    d = OUTPUT_DIR / request.node.name
    if d.exists():
        for p in sorted(d.rglob("*"), reverse=True):
            p.rmdir() if p.is_dir() else p.unlink()
    d.mkdir(parents=True, exist_ok=True)
    return d


def run_segwave(*args):
    """Runs the segwave program; returns its stdout, failing the test on a non-zero status."""
    r = subprocess.run([SEGWAVE_EXE, *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def read_plot3d(path):
    """Blocks (x, y) of a formatted 2D multi-block Plot3D file, each an ni x nj array."""
    words = pathlib.Path(path).read_text().split()
    n = int(words[0])
    dims = [(int(words[1 + 2 * b]), int(words[2 + 2 * b])) for b in range(n)]
    values = np.array(words[1 + 2 * n:], dtype=float)
    blocks, at = [], 0
    for ni, nj in dims:
        x = values[at:at + ni * nj].reshape((ni, nj), order="F")
        y = values[at + ni * nj:at + 2 * ni * nj].reshape((ni, nj), order="F")
        blocks.append((x, y))
        at += 2 * ni * nj
    assert at == values.size
    return blocks
