// segwave.distribution: the DPAC point distributions on [0, 1] as NumPy arrays.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "segwave/grid/distribution.hpp"

namespace segwave::python {

void bind_distribution(py::module_& m) {
  namespace g = segwave::grid;
  auto wrap = [](std::vector<double> v) { return vector_array(v); };
  m.def(
      "even", [wrap](int np) { return wrap(g::even_distribution(np)); }, py::arg("np"), "t_k = k / (np - 1)");
  m.def(
      "geometric",
      [wrap](int np, py::object first, py::object ratio) {
        if (first.is_none() == ratio.is_none()) throw py::value_error("geometric: give exactly one of first, ratio");
        return wrap(first.is_none() ? g::geometric_by_ratio(np, ratio.cast<double>())
                                    : g::geometric_by_first(np, first.cast<double>()));
      },
      py::arg("np"), py::kw_only(), py::arg("first") = py::none(), py::arg("ratio") = py::none(),
      "Geometric progression by its first spacing (a fraction of [0, 1]) or its ratio of consecutive spacings");
  m.def(
      "exponential",
      [wrap](int np, py::object k, py::object first) {
        if (k.is_none() == first.is_none()) throw py::value_error("exponential: give exactly one of k, first");
        return wrap(g::exponential_contraction(np, k.is_none() ? g::exponential_k_for_first(np, first.cast<double>())
                                                               : k.cast<double>()));
      },
      py::arg("np"), py::kw_only(), py::arg("k") = py::none(), py::arg("first") = py::none(),
      "t = (e^(k r) - 1) / (e^k - 1), by k or by its first spacing");
  m.def(
      "vinokur",
      [wrap](int np, double first, py::object last, int level) {
        if (last.is_none()) {
          if (level != 0) throw py::value_error("vinokur: refinement levels need the two-sided form (give last)");
          return wrap(g::vinokur_one_sided(np, first));
        }
        return wrap(g::vinokur_two_sided_refined(np, first, last.cast<double>(), level));
      },
      py::arg("np"), py::arg("first"), py::arg("last") = py::none(), py::kw_only(), py::arg("level") = 0,
      "Vinokur's stretching with the discrete first (and last) spacing exact; level > 0: the two-sided "
      "distribution refined level times ((np - 1) 2^level + 1 points)");
  m.def(
      "zones",
      [wrap](int np, const std::vector<std::tuple<double, double, std::string, double>>& zones) {
        std::vector<g::Zone> z;
        for (const auto& [start, end, kind, ratio] : zones) {
          g::Zone zone{start, end, g::Zone::Kind::Constant, ratio, 0};
          if (kind == "expand") zone.kind = g::Zone::Kind::Expanding;
          else if (kind == "contract") zone.kind = g::Zone::Kind::Contracting;
          else if (kind != "constant") throw py::value_error("zone kind '" + kind + "': use constant, expand or contract");
          z.push_back(zone);
        }
        return wrap(g::zones_distribution(z, np));
      },
      py::arg("np"), py::arg("zones"), "ZONES: [(start, end, 'constant' | 'expand' | 'contract', ratio), ...]");
  m.def(
      "spacings", [wrap](const py::handle& t) { return wrap(g::spacings(doubles_from(t, "t"))); }, py::arg("t"),
      "t[k + 1] - t[k]");
  m.def(
      "validate", [wrap](const py::handle& t) { return wrap(g::validate_distribution(doubles_from(t, "t"), "python")); },
      py::arg("t"), "EVALF check: >= 2 values from 0 to 1, strictly increasing (ends within 1e-12 set exactly)");
}

}  // namespace segwave::python
