# segwave.richardson and postprocess/scripts/convergence.py: observed orders, Richardson
# values and GCIs against levels made from an exact power law; the error messages.
import json
import math
import os
import subprocess
import sys

import pytest

import segwave
from conftest import SOURCE_DIR

SCRIPT = SOURCE_DIR / "postprocess" / "scripts" / "convergence.py"


def power_law(limit, constant, order, level, ratio=2.0):
    return limit + constant * ratio ** (-order * level)


def test_richardson_recovers_an_exact_power_law():
    f = [power_law(0.4, 0.08, 1.7, k) for k in range(3)]
    r = segwave.richardson(*f)
    assert r.converging
    assert math.isclose(r.order, 1.7, rel_tol=1e-12)
    assert math.isclose(r.extrapolated, 0.4, rel_tol=1e-12)
    assert math.isclose(r.error_bar, 1.25 * abs(f[2] - f[1]) / (2**1.7 - 1), rel_tol=1e-12)


def test_richardson_oscillating_levels_use_the_formal_order_and_safety_factor_3():
    r = segwave.richardson(1.0, 1.2, 1.1, ratio=2.0, formal_order=2.0)
    assert not r.converging
    assert r.order == 2.0 and r.extrapolated == 1.1
    assert math.isclose(r.error_bar, 3 * 0.1 / 3, rel_tol=1e-12)


def test_richardson_rejects_a_ratio_not_above_one():
    with pytest.raises(segwave.Error, match="ratio 1"):
        segwave.richardson(1.0, 2.0, 3.0, ratio=1.0)


def write_run(directory, summary):
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "summary.json").write_text(json.dumps(summary))


def run_script(*args):
    env = dict(os.environ)
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True, env=env)


def test_script_table_of_four_levels(out_dir):
    dirs = []
    for k in range(4):
        trough = power_law(-0.0200, 0.0040, 2.0, k)
        crest = power_law(0.0210, -0.0030, 1.5, k)
        d = out_dir / f"level{k}"
        write_run(d, {"status": "completed", "grid_points": 1000 * 4**k,
                      "duncan": {"computed": {"first_trough": trough, "first_crest": crest}}})
        dirs.append(d)
    csv_file = out_dir / "convergence.csv"
    r = run_script("--figure", "trough=duncan.computed.first_trough",
                   "--figure", "height=duncan.computed.first_crest-duncan.computed.first_trough",
                   "--csv", csv_file, "--markdown", out_dir / "convergence.md", *dirs)
    assert r.returncode == 0, r.stderr
    assert "1000 / 4000 / 16000 / 64000" in r.stdout
    rows = list(__import__("csv").DictReader(open(csv_file)))
    assert [row["levels"] for row in rows] == ["0/1/2", "1/2/3", "0/1/2", "1/2/3"]
    trough = [row for row in rows if row["figure"] == "trough"]
    for row in trough:
        assert row["converging"] == "1"
        assert math.isclose(float(row["order"]), 2.0, rel_tol=1e-9)
        assert math.isclose(float(row["extrapolated"]), -0.0200, rel_tol=1e-9)
    # crest - trough mixes orders 1.5 and 2: the observed order lies between them and moves
    # towards 1.5 (the slower term) on the finer levels.
    height = [float(row["order"]) for row in rows if row["figure"] == "height"]
    assert 1.5 < height[1] < height[0] < 2.0
    assert not (out_dir / "convergence.csv.tmp").exists()
    assert (out_dir / "convergence.md").read_text().count("\n") == 2 + 4


def test_script_two_levels_give_the_two_level_gci(out_dir):
    dirs = []
    for k, v in enumerate((0.60, 0.615)):
        write_run(out_dir / f"l{k}", {"lift_coefficient": v})
        dirs.append(out_dir / f"l{k}")
    r = run_script("--figure", "CL=lift_coefficient", *dirs)
    assert r.returncode == 0, r.stderr
    assert "not monotone (formal 2)" in r.stdout
    assert "0.015" in r.stdout  # 3 * 0.015 / 3


def test_script_names_the_file_and_key_of_a_missing_figure(out_dir):
    dirs = []
    for k in range(3):
        write_run(out_dir / f"l{k}", {"lift_coefficient": 0.6 + 0.01 / 4**k})
        dirs.append(out_dir / f"l{k}")
    r = run_script("--figure", "CD=drag_coefficient", *dirs)
    assert r.returncode == 1
    assert "l0/summary.json: no key 'drag_coefficient'" in r.stderr
    write_run(out_dir / "l2", {"status": "failed", "lift_coefficient": 0.6})
    r = run_script("--figure", "CL=lift_coefficient", *dirs)
    assert r.returncode == 1 and "did not complete (status 'failed')" in r.stderr
    r = run_script("--figure", "CL=lift_coefficient", dirs[0], out_dir / "absent")
    assert r.returncode == 1 and "absent/summary.json: cannot read" in r.stderr
