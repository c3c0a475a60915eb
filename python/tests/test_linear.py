# segwave.linear: the linear free-surface reference through Python, against closed forms
# (the point vortex's and the dipole's trains), its own convergence order, the kinematic
# surface condition, and the `segwave linear` command's figures.
import json
import math

import numpy as np
import pytest

import segwave
from conftest import SOURCE_DIR, run_segwave

U, G = 0.8, 9.81
K0 = G / U**2


def test_shrinking_foil_tends_to_the_point_vortex_train():
    # A NACA 0004 at 5 degrees, mid-chord h = 0.3 m deep: as its chord shrinks the train
    # tends to the point vortex's, A = 2 |Gamma| exp(-k0 h) / U, at first order in k0 c.
    h = 0.3
    deviation = []
    for k0c in (0.2, 0.1, 0.05):
        s = segwave.linear.solve(segwave.linear.naca_body("0004", k0c / K0, 5.0, h, 128), speed=U, gravity=G)
        deviation.append(s.amplitude / (2 * abs(s.circulation) * math.exp(-K0 * h) / U) - 1)
    orders = [math.log(deviation[k] / deviation[k + 1]) / math.log(2) for k in range(2)]
    assert orders == pytest.approx([1.0, 1.0], abs=0.1)
    assert abs(deviation[-1]) < 7e-3


def test_shrinking_cylinder_tends_to_the_dipole_train():
    # A circle of radius a at depth h: A -> 4 pi k0 a^2 exp(-k0 h) as a / h -> 0.
    h = 0.5
    ratio = []
    for a in (0.1, 0.05, 0.025):
        s = segwave.linear.solve(segwave.linear.circle_body(a, h, 128), speed=U, gravity=G)
        assert abs(s.circulation) < 1e-14  # non-lifting: zero circulation to round-off
        ratio.append(s.amplitude / (4 * math.pi * K0 * a * a * math.exp(-K0 * h)) - 1)
    assert abs(ratio[2]) < abs(ratio[1]) < abs(ratio[0])
    assert abs(ratio[2]) < 0.01


def test_elevation_satisfies_the_kinematic_condition_and_ends_in_the_train():
    s = segwave.linear.solve(segwave.linear.naca_body("0012", 0.203, 5.0, 0.21, 128), speed=U, gravity=G)
    assert s.wavelength == pytest.approx(2 * math.pi / K0, rel=1e-15)
    dx = 1e-4
    for x in (-0.5, 0.0, 0.3, 1.0):
        e = s.elevation(np.array([x - 2 * dx, x - dx, x + dx, x + 2 * dx]))
        eta_x = (8 * (e[2] - e[1]) - (e[3] - e[0])) / (12 * dx)
        assert U * eta_x == pytest.approx(s.velocity(x, 0.0)[1], abs=1e-8 * U)
    far = 40 * s.wavelength + np.linspace(0, s.wavelength, 9)
    assert np.allclose(s.elevation(far), s.train(far), atol=1e-3 * s.amplitude)
    assert np.max(np.abs(s.train(far))) == pytest.approx(s.amplitude, rel=0.05)
    assert s.wave_resistance == pytest.approx(G * s.amplitude**2 / 4, rel=1e-12)
    assert s.cp.shape == (128,) and s.midpoints.shape == (128, 2)


def test_figures_equal_the_segwave_linear_command(out_dir):
    case = SOURCE_DIR / "cases" / "linear_reference" / "duncan_naca0012.toml"
    run_segwave("linear", case, "--out", out_dir)
    summary = json.loads((out_dir / "summary.json").read_text())
    levels = summary["panels"]["levels"]
    assert levels == [128, 256, 512]
    solutions = [segwave.linear.solve(segwave.linear.naca_body("0012", 0.203, 5.0, 0.21, n), speed=U, gravity=G)
                 for n in levels]
    results = summary["results"]
    for key in ("amplitude", "circulation", "lift_coefficient", "force_x"):
        assert [getattr(s, key) for s in solutions] == results[key]["levels"], key
    # Second order in the panel count, as the command reports.
    a = [s.amplitude for s in solutions]
    order = math.log((a[0] - a[1]) / (a[1] - a[2])) / math.log(2)
    assert order == pytest.approx(results["amplitude"]["observed_order"], rel=1e-12)
    assert order == pytest.approx(2.0, abs=0.1)
