// segwave.richardson: Richardson extrapolation and the grid convergence index of three
// levels, the same function the C++ commands use.
#include "bindings.hpp"
#include "segwave/postprocess/richardson.hpp"

namespace segwave::python {

void bind_study(py::module_& m) {
  py::class_<postprocess::Richardson>(m, "Richardson",
                                      "Three levels refined by a constant ratio: observed order, extrapolated "
                                      "value and the fine level's GCI (absolute, same unit as the values)")
      .def_readonly("converging", &postprocess::Richardson::converging,
                    "(coarse - medium) / (medium - fine) > 1: monotone, shrinking differences")
      .def_readonly("order", &postprocess::Richardson::order,
                    "observed order when converging, otherwise the formal order given")
      .def_readonly("extrapolated", &postprocess::Richardson::extrapolated,
                    "Richardson value when converging, otherwise the fine value")
      .def_readonly("error_bar", &postprocess::Richardson::error_bar,
                    "fine-level GCI: Fs |fine - medium| / (r^p - 1), Fs 1.25 when converging, else 3")
      .def("__repr__", [](const postprocess::Richardson& r) {
        return "Richardson(converging=" + std::string(r.converging ? "True" : "False") +
               ", order=" + std::to_string(r.order) + ", extrapolated=" + std::to_string(r.extrapolated) +
               ", error_bar=" + std::to_string(r.error_bar) + ")";
      });
  m.def("richardson", &postprocess::richardson, py::arg("coarse"), py::arg("medium"), py::arg("fine"),
        py::arg("ratio") = 2.0, py::arg("formal_order") = 2.0,
        "Richardson extrapolation and Roache's GCI of one quantity on three levels (coarse to fine) refined by "
        "`ratio`; segwave.Error for a ratio <= 1, a formal order <= 0 or a non-finite value");
}

}  // namespace segwave::python
