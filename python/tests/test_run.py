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


def test_progress_callback_sees_every_step_in_order(out_dir):
    # progress_every=0: one progress line per step, so the callback's count is the run's
    # step count, the steps 1..N in order with increasing times, the last one N/N.
    seen = []
    tank = SOURCE_DIR / "cases" / "standing_wave_tank" / "standing_wave_tank.toml"
    r = segwave.run_case(str(tank), str(out_dir / "tank"), set=["free_surface.end_time=0.1"], vtk=False,
                         progress=seen.append, progress_every=0)
    steps = r["summary"]["steps"]
    assert steps == 9  # ceil(0.1 / 0.0113)
    assert len(seen) == steps
    assert [info["step"] for info in seen] == list(range(1, steps + 1))
    assert all(info["steps"] == steps for info in seen)
    times = [info["time"] for info in seen]
    assert all(b > a for a, b in zip(times, times[1:]))
    assert math.isclose(times[-1], r["summary"]["time"], abs_tol=5e-4)  # printed to 1 ms
    assert seen[-1]["text"].startswith("t = 0.102 s  step 9/9")
    # The default (at most once a second, and at the end): the last line, 9/9, comes once.
    seen.clear()
    segwave.run_case(str(tank), str(out_dir / "tank_default"), set=["free_surface.end_time=0.1"], vtk=False,
                     progress=seen.append)
    assert 1 <= len(seen) <= steps
    assert seen[-1]["step"] == steps
    assert [info["step"] for info in seen] == sorted({info["step"] for info in seen})
