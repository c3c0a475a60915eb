# segwave.run_case: cases run from Python as `segwave run` runs them, with overrides; the
# summary, the CSV outputs as NumPy columns, errors.
import json
import math

import numpy as np
import pytest

import segwave
from conftest import SOURCE_DIR, run_segwave

NACA = SOURCE_DIR / "cases" / "naca0012_steady" / "input.toml"
SMALL = ["body.points=48", "grid.radial_points=31"]
TRANSLATING = SOURCE_DIR / "cases" / "translating_hydrofoil" / "translating_hydrofoil.toml"
COARSE_DECK = SOURCE_DIR / "cases" / "duncan1983" / "resolution" / "coarse.inp"


def test_steady_case_with_overrides_equals_the_command(out_dir):
    r = segwave.run_case(str(NACA), str(out_dir / "py"), set=SMALL + ["stream.speed=2.0"])
    run_segwave("run", NACA, "--out", out_dir / "cli", *sum((["--set", s] for s in SMALL + ["stream.speed=2.0"]), []))
    cli = json.loads((out_dir / "cli" / "summary.json").read_text())
    for key in ("lift_coefficient", "drag_coefficient", "circulation"):
        assert r["summary"][key] == cli[key]
    assert r["summary"]["speed"] == 2.0
    unit = segwave.run_case(str(NACA), str(out_dir / "unit"), set=SMALL, vtk=False)
    assert math.isclose(r["summary"]["circulation"] / unit["summary"]["circulation"], 2.0, rel_tol=1e-10)
    surface = r["surface"]
    assert set(surface) >= {"x", "y", "cp"}
    assert surface["x"].shape == surface["cp"].shape and surface["x"].size > 40
    assert np.all(np.isfinite(surface["cp"]))
    assert r["profile"] is None and r["forces"] is None  # no free surface
    assert (out_dir / "py" / "case.toml").exists()
    assert not (out_dir / "unit" / "flow.vtm").exists()


def test_free_surface_case_gives_profile_and_force_history(out_dir):
    lines = []
    r = segwave.run_case(str(TRANSLATING), str(out_dir / "run"),
                         set=["body_grid.level=0", "free_surface.end_time=0.05",
                              "free_surface.output_every=2"],
                         progress=lambda info: lines.append(info["text"]))
    assert r["summary"]["status"] == "completed"
    forces = r["forces"]
    steps = r["summary"]["steps"]
    assert forces["time"].size == steps + 1
    assert forces["circulation"][0] == 0.0            # impulsive start
    assert np.all(np.diff(forces["time"]) > 0)
    profile = r["profile"]
    times = np.unique(profile["time"])
    assert times[0] == 0.0 and times[-1] >= 0.05 - 1e-12
    assert np.all(np.isfinite(profile["eta"]))
    assert all(isinstance(t, str) for t in lines)


def test_a_bad_override_raises_with_the_message(out_dir):
    with pytest.raises(segwave.Error, match=r"--set:1: stream\.speed = \"fast\": expected a number"):
        segwave.run_case(str(NACA), str(out_dir / "bad"), set=['stream.speed="fast"'])
    assert not (out_dir / "bad").exists()
