# The grid level of `import segwave`: generation gives the points of `segwave grid`
# exactly, the arrays are ni x nj in the segments' (i, j), the overlap is visible in the
# global indices, progress callbacks, quality, distributions, O-grids, errors.
import json
import math

import numpy as np
import pytest

import segwave
from conftest import SOURCE_DIR, read_plot3d, run_segwave

QUARTER_ANNULUS = SOURCE_DIR / "cases" / "quarter_annulus" / "quarter_annulus.toml"
MESH1 = SOURCE_DIR / "cases" / "mesh1" / "mesh1.inp"


@pytest.mark.parametrize("case", [QUARTER_ANNULUS, MESH1], ids=["toml", "deck"])
def test_points_equal_the_segwave_grid_command(case, out_dir):
    run_segwave("grid", case, "--out", out_dir)
    blocks = read_plot3d(out_dir / "grid.xyz")
    grid = segwave.generate_grid(str(case))
    assert grid.generation.converged
    assert grid.n_segments == len(blocks)
    for s, (x, y) in enumerate(blocks):
        assert grid.shape(s) == x.shape
        assert np.array_equal(grid.x(s), x)
        assert np.array_equal(grid.y(s), y)
    quality = json.loads((out_dir / "quality.json").read_text())
    q = grid.quality()
    assert quality["iterations"] == grid.generation.iterations
    assert quality["overall"]["min_jacobian"] == q.overall.min_jacobian
    assert quality["overall"]["max_skew_deg"] == q.overall.max_skew_deg
    assert quality["overall"]["cells"] == q.overall.cells
    for s, figures in enumerate(quality["segments"]):
        assert figures["min_scaled_jacobian"] == q.segments[s].min_scaled_jacobian
    assert not q.folded and q.overall.folded_cells == 0


def test_arrays_are_ni_by_nj_in_the_segments_i_j():
    spec = segwave.read_grid(QUARTER_ANNULUS)
    assert spec.n_segments == 2 and spec.sizes == [(13, 17), (8, 17)]
    grid = segwave.generate_grid(spec)
    for s in range(2):
        x, y = grid.points(s)
        south = spec.side(s, "south")
        assert south["type"] == "fixed"
        # The inner arc r = 1 is j = 0, the outer arc r = 2 is j = nj - 1, in normal order
        # (a corner takes its value from one of its two sides: 6e-17 or 0 at 90 degrees).
        assert np.allclose(x[:, 0], south["points"][:, 0], rtol=0, atol=1e-15)
        assert np.allclose(y[:, 0], south["points"][:, 1], rtol=0, atol=1e-15)
        assert np.allclose(np.hypot(x[:, 0], y[:, 0]), 1.0, atol=1e-14)
        assert np.allclose(np.hypot(x[:, -1], y[:, -1]), 2.0, atol=1e-14)
    # Segment 1 ends at 60 degrees, segment 2 starts at 55: its side at 55 degrees lies
    # one line inside segment 1.
    x1, y1 = grid.points(0)
    assert math.degrees(math.atan2(y1[-1, 0], x1[-1, 0])) == pytest.approx(60.0, abs=1e-12)
    x2, y2 = grid.points(1)
    assert math.degrees(math.atan2(y2[0, 0], x2[0, 0])) == pytest.approx(55.0, abs=1e-12)


def test_matched_side_is_the_partners_first_interior_line():
    grid = segwave.generate_grid(MESH1)
    spec = grid.spec
    for s in range(grid.n_segments):
        east = spec.side(s, "east")
        assert east["type"] == "match" and east["side"] == "west"
        t = east["segment"]
        g_s, g_t = grid.global_indices(s), grid.global_indices(t)
        assert np.array_equal(g_s[-1, :], g_t[1, :])  # East of s = line i = 1 of t
        assert np.array_equal(g_s[-2, :], g_t[0, :])  # and the other way round
        assert np.array_equal(grid.x(s)[-1, :], grid.x(t)[1, :])
    kinds = grid.point_kinds(0)
    assert kinds.shape == grid.shape(0)
    assert set(np.unique(kinds)) == {0, 1}
    assert np.all(kinds[:, 0] == 0) and np.all(kinds[1:-1, 1:-1] == 1)


def test_progress_callback_sees_every_iteration_and_can_stop_it():
    seen = []
    grid = segwave.generate_grid(QUARTER_ANNULUS, progress=seen.append)
    assert [i["iteration"] for i in seen] == list(range(1, grid.generation.iterations + 1))
    assert np.array_equal([i["max_change"] for i in seen], grid.generation.max_change)
    assert seen[-1]["max_change"] < 1e-9 <= seen[-2]["max_change"]

    class Stop(Exception):
        pass

    def stop_at_third(info):
        if info["iteration"] == 3:
            raise Stop()

    with pytest.raises(Stop):
        segwave.generate_grid(QUARTER_ANNULUS, progress=stop_at_third)


def test_warm_start_and_sor_reach_the_same_grid():
    fast = segwave.generate_grid(QUARTER_ANNULUS, tolerance=1e-12)
    sor = segwave.generate_grid(QUARTER_ANNULUS, solver="sor", tolerance=1e-12)
    for s in range(2):
        assert np.max(np.abs(fast.x(s) - sor.x(s))) < 1e-5  # SOR's relative test E2 = 1e-6
    again = fast.generate(tolerance=1e-12)
    assert again.converged and again.iterations <= 2


def test_bad_input_raises_input_error_with_file_line_and_key(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[[segment]]\nil = 1\njl = 5\n")
    with pytest.raises(segwave.InputError) as e:
        segwave.read_grid(bad)
    assert str(bad) in str(e.value)
    assert issubclass(segwave.InputError, segwave.Error)
    assert issubclass(segwave.NumericalError, segwave.Error)
    with pytest.raises(ValueError, match="solver 'multigrid'"):
        segwave.generate_grid(QUARTER_ANNULUS, solver="multigrid")
    with pytest.raises(IndexError):
        segwave.generate_grid(QUARTER_ANNULUS).x(2)


def test_distributions_reproduce_their_end_spacings():
    t = segwave.distribution.vinokur(41, 0.002, 0.05)
    assert t[0] == 0.0 and t[-1] == 1.0 and np.all(np.diff(t) > 0)
    assert t[1] - t[0] == pytest.approx(0.002, rel=1e-12)
    assert t[-1] - t[-2] == pytest.approx(0.05, rel=1e-12)
    fine = segwave.distribution.vinokur(41, 0.002, 0.05, level=2)
    assert fine.size == 161 and np.allclose(fine[::4], t, atol=1e-13)
    g = segwave.distribution.geometric(11, ratio=1.2)
    d = segwave.distribution.spacings(g)
    assert np.allclose(d[1:] / d[:-1], 1.2, rtol=1e-12)
    assert np.array_equal(segwave.distribution.even(5), [0, 0.25, 0.5, 0.75, 1])
    e = segwave.distribution.exponential(21, first=0.01)
    assert e[1] == pytest.approx(0.01, rel=1e-10)
    with pytest.raises(segwave.Error):
        segwave.distribution.vinokur(41, 0.6, 0.5)


def test_o_grid_about_a_naca_section():
    section = segwave.Section("naca", naca="0012", chord=1.0, incidence_deg=5.0)
    assert section.lifting and section.chord == pytest.approx(1.0)
    body = section.polyline(96)
    og = segwave.o_grid(body, radius=20.0, n_radial=41)
    g = og.grid
    assert g.generation.converged and g.n_segments == 1
    x, y = g.points(0)
    assert x.shape == (98, 41)  # the cut's two-line overlap repeats the first two points: IL = n + 2
    assert np.array_equal(x[:-2, 0], body[:, 0]) and np.array_equal(y[:-2, 0], body[:, 1])
    assert np.array_equal(x[-2:, :], x[:2, :]) and np.array_equal(y[-2:, :], y[:2, :])
    assert np.allclose(np.hypot(x[:, -1], y[:, -1]), 20.0, rtol=1e-12)
    assert not g.quality().folded
    assert 0 < og.layer_rings <= og.generated_rings <= 41
