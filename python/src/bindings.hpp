#pragma once
// Shared pieces of the Python module: NumPy conversions, side names, the progress
// callback, and the functions that add each part of the module. A part of the module is
// one bind_* function in its own source file, called from module.cpp.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <string>
#include <vector>

#include "segwave/grid/spec.hpp"

namespace segwave::python {

namespace py = pybind11;

/// The ni x nj array of an i-fastest block (Fortran order: a[i, j] is local point (i, j)).
py::array_t<double> block_array(const std::vector<double>& values, int ni, int nj);
/// A one-dimensional copy.
py::array_t<double> vector_array(const std::vector<double>& values);
/// (n, 2) array of points.
py::array_t<double> point_array(const std::vector<grid::Point>& points);
/// Points from an (n, 2) array-like; throws ValueError naming `what` for another shape.
std::vector<grid::Point> points_from(const py::handle& array, const std::string& what);
/// A one-dimensional array-like as doubles.
std::vector<double> doubles_from(const py::handle& array, const std::string& what);

/// A side from "east" / "north" / "west" / "south" (any case) or 1..4; ValueError otherwise.
grid::Side side_from(const py::handle& side);
/// "east", "north", ...
std::string side_key(grid::Side side);

/// The per-iteration hook of a C++ loop for a Python callback: calls callback(info) with
/// the dict `info` made by the loop (nothing when the callback is None) and checks for
/// Ctrl-C every time, so that KeyboardInterrupt (or any exception the callback raises)
/// stops the loop and reaches the caller. The convention of every long call of the module:
/// a `progress` keyword taking a callable of one dict.
class Progress {
 public:
  explicit Progress(py::object callback) : callback_(std::move(callback)) {}
  void operator()(const py::dict& info) const;
  bool active() const { return !callback_.is_none(); }

 private:
  py::object callback_;
};

void bind_grid(py::module_& m);
void bind_distribution(py::module_& m);
void bind_linear(py::module_& m);
void bind_run(py::module_& m);
void bind_study(py::module_& m);

}  // namespace segwave::python
