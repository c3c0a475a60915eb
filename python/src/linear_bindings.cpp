// segwave.linear: the linear free-surface reference (Kelvin panels): bodies, solutions, the
// wave train and the elevation as NumPy arrays.
#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "segwave/linear/panel_solver.hpp"

namespace segwave::python {
namespace {

namespace ln = segwave::linear;

ln::SurfaceModel surface_from(const std::string& s) {
  if (s == "kelvin") return ln::SurfaceModel::Kelvin;
  if (s == "unbounded") return ln::SurfaceModel::Unbounded;
  if (s == "rigid_lid") return ln::SurfaceModel::RigidLid;
  if (s == "zero_potential") return ln::SurfaceModel::ZeroPotential;
  throw py::value_error("surface '" + s + "': use 'kelvin', 'unbounded', 'rigid_lid' or 'zero_potential'");
}

ln::PanelMethod method_from(const std::string& s) {
  if (s == "linear_vortex") return ln::PanelMethod::LinearVortex;
  if (s == "source_vortex") return ln::PanelMethod::SourceVortex;
  throw py::value_error("method '" + s + "': use 'linear_vortex' or 'source_vortex'");
}

}  // namespace

void bind_linear(py::module_& m) {
  py::class_<ln::Body>(m, "Body", "A closed polygon: nodes counter-clockwise, the first not repeated, >= 8")
      .def(py::init([](const py::handle& nodes, bool lifting, double chord) {
             return ln::Body{points_from(nodes, "nodes"), lifting, chord};
           }),
           py::arg("nodes"), py::kw_only(), py::arg("lifting") = false, py::arg("chord") = 1.0)
      .def_property_readonly("nodes", [](const ln::Body& b) { return point_array(b.nodes); })
      .def_readonly("lifting", &ln::Body::lifting)
      .def_readonly("chord", &ln::Body::chord);
  m.def("naca_body", &ln::naca_body, py::arg("digits"), py::arg("chord"), py::arg("alpha_deg"), py::arg("depth"),
        py::arg("panels"),
        "NACA section, mid-chord at (0, -depth), incidence alpha_deg nose up, `panels` (even, >= 8) panels; lifting");
  m.def("circle_body", &ln::circle_body, py::arg("radius"), py::arg("depth"), py::arg("panels"),
        "Circle centred at (0, -depth), equal panels; non-lifting, chord = diameter");

  py::class_<ln::LinearSolution>(m, "Solution",
                                 "Steady linear free-surface flow past a body: stream U in +x, gravity -y, still "
                                 "water y = 0; SI units, forces per unit span and density (m^3/s^2)")
      .def_property_readonly("body", [](const ln::LinearSolution& s) { return s.body; })
      .def_property_readonly("speed", [](const ln::LinearSolution& s) { return s.stream.speed; })
      .def_property_readonly("gravity", [](const ln::LinearSolution& s) { return s.stream.gravity; })
      .def_property_readonly("k0", [](const ln::LinearSolution& s) { return s.stream.k0(); }, "g / U^2 (1/m)")
      .def_readonly("circulation", &ln::LinearSolution::circulation, "counter-clockwise (m^2/s)")
      .def_readonly("force_x", &ln::LinearSolution::force_x)
      .def_readonly("force_y", &ln::LinearSolution::force_y)
      .def_readonly("lift_coefficient", &ln::LinearSolution::lift_coefficient, "force_y / (U^2 c / 2)")
      .def_readonly("drag_coefficient", &ln::LinearSolution::drag_coefficient, "force_x / (U^2 c / 2)")
      .def_readonly("circulation_lift_coefficient", &ln::LinearSolution::circulation_lift_coefficient,
                    "-2 Gamma / (U c)")
      .def_readonly("kochin", &ln::LinearSolution::kochin, "K: eta -> (2 / U) Re(K exp(-i k0 x)) far downstream")
      .def_readonly("amplitude", &ln::LinearSolution::amplitude, "of the downstream train, 2 |K| / U (m)")
      .def_readonly("wavelength", &ln::LinearSolution::wavelength, "2 pi / k0 (m)")
      .def_readonly("wave_resistance", &ln::LinearSolution::wave_resistance, "g A^2 / 4 (m^3/s^2)")
      .def_property_readonly("midpoints", [](const ln::LinearSolution& s) { return point_array(s.surface.midpoints); })
      .def_property_readonly("arclength", [](const ln::LinearSolution& s) { return vector_array(s.surface.arclength); })
      .def_property_readonly("tangential_velocity",
                             [](const ln::LinearSolution& s) { return vector_array(s.surface.tangential_velocity); })
      .def_property_readonly("cp", [](const ln::LinearSolution& s) { return vector_array(s.surface.cp); },
                             "1 - (V_t / U)^2 at the panel midpoints")
      .def(
          "elevation",
          [](const ln::LinearSolution& s, const py::handle& x) {
            return vector_array(ln::surface_elevation(s, doubles_from(x, "x")));
          },
          py::arg("x"), "eta(x) = -(U / g) phi_x(x, 0) at the stations x (m)")
      .def(
          "train",
          [](const ln::LinearSolution& s, const py::handle& x) {
            std::vector<double> v;
            for (double xi : doubles_from(x, "x")) v.push_back(ln::train_elevation(s, xi));
            return vector_array(v);
          },
          py::arg("x"), "the downstream train alone, (2 / U) Re(K exp(-i k0 x))")
      .def(
          "velocity",
          [](const ln::LinearSolution& s, double x, double y) {
            const ln::Complex f = ln::perturbation_velocity(s, {x, y});
            return py::make_tuple(f.real(), -f.imag());
          },
          py::arg("x"), py::arg("y"), "perturbation velocity (u, v) at (x, y) in the fluid");
  m.def(
      "solve",
      [](const ln::Body& body, double speed, double gravity, const std::string& surface, const std::string& method) {
        return ln::solve_linear(body, {speed, gravity, surface_from(surface)}, method_from(method));
      },
      py::arg("body"), py::kw_only(), py::arg("speed"), py::arg("gravity") = 9.81, py::arg("surface") = "kelvin",
      py::arg("method") = "linear_vortex",
      "Solves the panel equations: surface 'kelvin' | 'unbounded' | 'rigid_lid' | 'zero_potential', method "
      "'linear_vortex' (second order) | 'source_vortex' (Hess-Smith, first order)");
}

}  // namespace segwave::python
