// The Python module `segwave`: the grid level (grids from decks and TOML cases, the elliptic
// generator, quality, CGNS and Plot3D output, O-grids and sections), point distributions
// (segwave.distribution) and the linear free-surface reference (segwave.linear).
// Segments are 0-based here, as Python lists are; files and messages number them from 1.
#include <algorithm>
#include <cctype>
#include <cstring>

#include "bindings.hpp"
#include "segwave/core/error.hpp"
#include "segwave_version.hpp"

namespace segwave::python {

py::array_t<double> block_array(const std::vector<double>& values, int ni, int nj) {
  SEGWAVE_ASSERT(values.size() == static_cast<std::size_t>(ni) * static_cast<std::size_t>(nj));
  py::array_t<double, py::array::f_style> a({static_cast<py::ssize_t>(ni), static_cast<py::ssize_t>(nj)});
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<double> vector_array(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<double> point_array(const std::vector<grid::Point>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(2)});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < points.size(); ++k) {
    r(static_cast<py::ssize_t>(k), 0) = points[k].x;
    r(static_cast<py::ssize_t>(k), 1) = points[k].y;
  }
  return a;
}

std::vector<grid::Point> points_from(const py::handle& array, const std::string& what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!a || a.ndim() != 2 || a.shape(1) != 2)
    throw py::value_error(what + ": give an (n, 2) array of points (x, y)");
  const auto r = a.unchecked<2>();
  std::vector<grid::Point> out(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t k = 0; k < a.shape(0); ++k) out[static_cast<std::size_t>(k)] = {r(k, 0), r(k, 1)};
  return out;
}

std::vector<double> doubles_from(const py::handle& array, const std::string& what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!a || a.ndim() != 1) throw py::value_error(what + ": give a one-dimensional array of numbers");
  return {a.data(), a.data() + a.size()};
}

grid::Side side_from(const py::handle& side) {
  if (py::isinstance<py::int_>(side)) {
    const int n = side.cast<int>();
    if (n >= 1 && n <= 4) return static_cast<grid::Side>(n);
  } else if (py::isinstance<py::str>(side)) {
    std::string s = side.cast<std::string>();
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (grid::Side candidate : grid::all_sides)
      if (s == side_key(candidate)) return candidate;
  }
  throw py::value_error("side " + py::repr(side).cast<std::string>() +
                        ": use 'east', 'north', 'west', 'south' or 1..4");
}

std::string side_key(grid::Side side) {
  std::string s(grid::side_name(side));
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

void Progress::operator()(const py::dict& info) const {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  if (active()) callback_(info);
}

}  // namespace segwave::python

PYBIND11_MODULE(segwave, m) {
  namespace py = pybind11;
  m.doc() =
      "segwave: segmented boundary-fitted grids, point distributions and the linear free-surface reference.\n"
      "Segments are 0-based (grid.x(0) is segment 1 of the deck); docs/interop.md describes the API.";
  m.attr("__version__") = segwave::app::version;
  m.attr("git_commit") = segwave::app::git_commit;

  // segwave::Error and its kinds, with the message the command line prints. Translators are
  // tried last-registered first, so the base class goes first.
  static py::exception<segwave::Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<segwave::InputError> input_error(m, "InputError", error.ptr());
  static py::exception<segwave::NumericalError> numerical_error(m, "NumericalError", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const segwave::InputError& e) {
      input_error(e.what());
    } catch (const segwave::NumericalError& e) {
      numerical_error(e.what());
    } catch (const segwave::Error& e) {
      error(e.what());
    }
  });

  segwave::python::bind_grid(m);
  segwave::python::bind_run(m);
  segwave::python::bind_study(m);
  py::module_ distribution = m.def_submodule("distribution", "DPAC point distributions on [0, 1] (docs/curves.md)");
  segwave::python::bind_distribution(distribution);
  py::module_ linear = m.def_submodule("linear", "The linear free-surface reference (docs/linear_reference.md)");
  segwave::python::bind_linear(linear);
}
