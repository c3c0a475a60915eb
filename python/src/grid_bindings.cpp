// segwave.Grid and the grid-level functions: specs from decks and TOML cases, generation,
// the points per segment as NumPy arrays, quality, CGNS and Plot3D output, O-grids, sections.
#include <pybind11/complex.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>

#include "bindings.hpp"
#include "grid_generation.hpp"
#include "grid_input.hpp"
#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/o_grid.hpp"
#include "segwave/grid/plot3d.hpp"
#include "segwave/grid/quality.hpp"
#include "segwave/grid/section.hpp"
#include "segwave/postprocess/cgns.hpp"

namespace segwave::python {
namespace {

namespace fs = std::filesystem;
using grid::GeneratedGrid;

int checked_segment(const grid::Linking& L, int s) {
  if (s < 0 || s >= L.n_segments())
    throw py::index_error("segment " + std::to_string(s) + ": the grid has segments 0.." +
                          std::to_string(L.n_segments() - 1));
  return s;
}

// The segment's points as ni x nj arrays (ghost corners completed as in Plot3D output).
py::tuple segment_points(const GeneratedGrid& g, int s) {
  checked_segment(g.linking, s);
  std::vector<double> x, y;
  grid::segment_coordinates(g.linking, g.xy, s, x, y);
  return py::make_tuple(block_array(x, g.linking.il(s), g.linking.jl(s)), block_array(y, g.linking.il(s), g.linking.jl(s)));
}

// One coordinate (0: x, 1: y) of a segment's points.
py::array_t<double> segment_array(const GeneratedGrid& g, int s, int coordinate) {
  checked_segment(g.linking, s);
  std::vector<double> x, y;
  grid::segment_coordinates(g.linking, g.xy, s, x, y);
  return block_array(coordinate == 0 ? x : y, g.linking.il(s), g.linking.jl(s));
}

py::array_t<int> segment_ints(const GeneratedGrid& g, int s, bool kinds) {
  checked_segment(g.linking, s);
  const auto pts = g.linking.segment_points(s);
  py::array_t<int, py::array::f_style> a({static_cast<py::ssize_t>(g.linking.il(s)), static_cast<py::ssize_t>(g.linking.jl(s))});
  int* out = a.mutable_data();
  for (std::size_t k = 0; k < pts.size(); ++k)
    out[k] = !kinds ? pts[k] : (pts[k] < 0 ? -1 : static_cast<int>(g.linking.kind(pts[k])));
  return a;
}

grid::GenerationOptions generation_options(const GeneratedGrid& g, const std::string& solver, double tolerance,
                                           int max_iterations) {
  if (solver != "auto" && solver != "fast" && solver != "newton" && solver != "sor")
    throw py::value_error("solver '" + solver + "': use 'auto', 'fast', 'newton' or 'sor'");
  if (!(tolerance > 0)) throw py::value_error("tolerance " + std::to_string(tolerance) + ": must be > 0");
  if (max_iterations < 1) throw py::value_error("max_iterations " + std::to_string(max_iterations) + ": must be >= 1");
  grid::GenerationOptions o;
  o.solver = solver == "sor"      ? grid::SolverKind::Sor
             : solver == "newton" ? grid::SolverKind::NewtonKrylov
             : solver == "auto"   ? grid::SolverKind::Automatic
                                  : grid::SolverKind::PicardLu;
  o.tolerance = tolerance;
  o.max_iterations = max_iterations;
  o.sor = g.spec.sor;
  return o;
}

// Generates g from its current grid; progress(info) after every iteration.
const grid::GenerationResult& run_generation(GeneratedGrid& g, const std::string& solver, double tolerance,
                                             int max_iterations, bool laplace, py::object progress) {
  grid::GenerationOptions o = generation_options(g, solver, tolerance, max_iterations);
  const Progress hook(std::move(progress));
  o.progress = [&hook](const grid::IterationRecord& r) {
    py::dict info;
    info["iteration"] = r.iteration;
    info["max_change"] = r.max_change;
    info["max_relative_change"] = r.max_relative_change;
    info["refactorised"] = r.refactorised;
    hook(info);
  };
  return app::generate_grid(g, o, laplace);
}

grid::GridSpec spec_from(const py::handle& input) {
  if (py::isinstance<grid::GridSpec>(input)) return input.cast<grid::GridSpec>();
  return app::read_grid_input(input.cast<fs::path>());
}

// roles: {role: [(segment, side), ...]} or [(role, segment, side), ...]; walls: [(segment, side), ...].
postprocess::CgnsContent cgns_content(const GeneratedGrid& g, const py::object& roles, const py::object& walls,
                                      const py::object& fields, bool point_kinds) {
  postprocess::CgnsContent c;
  auto side_ref = [](const py::handle& pair) {
    const auto t = pair.cast<py::sequence>();
    if (t.size() != 2) throw py::value_error("a side is (segment, side), e.g. (0, 'north')");
    return grid::SideRef{t[0].cast<int>(), side_from(t[1])};
  };
  if (py::isinstance<py::dict>(roles)) {
    for (const auto& [role, sides] : roles.cast<py::dict>())
      for (const auto& s : sides.cast<py::sequence>()) c.roles.push_back({role.cast<std::string>(), side_ref(s)});
  } else if (!roles.is_none()) {
    for (const auto& r : roles.cast<py::sequence>()) {
      const auto t = r.cast<py::sequence>();
      if (t.size() != 3) throw py::value_error("a role is (role, segment, side), e.g. ('body', 1, 'south')");
      c.roles.push_back({t[0].cast<std::string>(), {t[1].cast<int>(), side_from(t[2])}});
    }
  }
  if (!walls.is_none())
    for (const auto& w : walls.cast<py::sequence>()) c.walls.push_back(side_ref(w));
  if (!fields.is_none())
    for (const auto& [name, per_segment] : fields.cast<py::dict>()) {
      postprocess::PointField f{name.cast<std::string>(), {}};
      const auto arrays = per_segment.cast<py::sequence>();
      for (std::size_t s = 0; s < arrays.size(); ++s) {
        // ni x nj arrays, a[i, j] at local point (i, j): stored i fastest.
        const auto a = py::array_t<double, py::array::f_style | py::array::forcecast>::ensure(arrays[s]);
        if (!a) throw py::value_error("field " + f.name + ", segment " + std::to_string(s) + ": not an array of numbers");
        f.segments.emplace_back(a.data(), a.data() + a.size());
        const int seg = static_cast<int>(s);
        if (seg < g.linking.n_segments() &&
            (a.ndim() != 2 || a.shape(0) != g.linking.il(seg) || a.shape(1) != g.linking.jl(seg)))
          throw py::value_error("field " + f.name + ", segment " + std::to_string(s) + ": give a " +
                                std::to_string(g.linking.il(seg)) + " x " + std::to_string(g.linking.jl(seg)) +
                                " array");
      }
      c.fields.push_back(std::move(f));
    }
  if (point_kinds) c.fields.push_back(postprocess::point_kind_field(g.linking));
  return c;
}

py::dict side_dict(const grid::SideSpec& sd) {
  py::dict d;
  d["type"] = sd.fixed() ? "fixed" : "match";
  d["ntyp"] = sd.ntyp;
  if (sd.fixed()) {
    d["initialisation"] = sd.initialisation();
    d["points"] = point_array(sd.points);
  } else {
    d["segment"] = sd.mseg - 1;
    d["side"] = side_key(grid::side_from_number(std::abs(sd.msid)));
    d["reversed"] = sd.msid < 0;
  }
  if (sd.kseg != 0) d["control"] = py::make_tuple(sd.kseg - 1, side_key(grid::side_from_number(std::abs(sd.ksid))), sd.ksid < 0);
  return d;
}

void bind_quality(py::module_& m) {
  py::class_<grid::QualityFigures>(m, "QualityFigures", "Quality figures of a segment or of the whole grid (docs/grid.md)")
      .def_readonly("min_jacobian", &grid::QualityFigures::min_jacobian)
      .def_readonly("min_scaled_jacobian", &grid::QualityFigures::min_scaled_jacobian)
      .def_readonly("max_skew_deg", &grid::QualityFigures::max_skew_deg)
      .def_readonly("max_aspect_ratio", &grid::QualityFigures::max_aspect_ratio)
      .def_readonly("max_growth_ratio", &grid::QualityFigures::max_growth_ratio)
      .def_readonly("max_boundary_skew_deg", &grid::QualityFigures::max_boundary_skew_deg)
      .def_readonly("cells", &grid::QualityFigures::n_cells)
      .def_readonly("folded_cells", &grid::QualityFigures::n_folded)
      .def_readonly("worst_cell", &grid::QualityFigures::worst_cell)
      .def("__str__", &grid::quality_summary);
  py::class_<grid::GridQuality>(m, "GridQuality")
      .def_readonly("segments", &grid::GridQuality::segments, "per segment, over its own cells")
      .def_readonly("overall", &grid::GridQuality::overall, "over the unique physical cells and junction polygons")
      .def_readonly("orientation", &grid::GridQuality::orientation, "+1 counter-clockwise (i, j), -1 clockwise")
      .def_property_readonly("folded", &grid::GridQuality::folded);
}

// One figure of every iteration record as an array.
py::array_t<double> history(const grid::GenerationResult& r, double grid::IterationRecord::*figure) {
  std::vector<double> v;
  v.reserve(r.history.size());
  for (const auto& h : r.history) v.push_back(h.*figure);
  return vector_array(v);
}

void bind_generation(py::module_& m) {
  py::class_<grid::GenerationResult>(m, "GenerationResult", "The elliptic generator's last call on a grid")
      .def_readonly("converged", &grid::GenerationResult::converged)
      .def_readonly("iterations", &grid::GenerationResult::iterations)
      .def_readonly("factorisations", &grid::GenerationResult::n_factorisations)
      .def_readonly("seconds", &grid::GenerationResult::seconds)
      .def_property_readonly(
          "max_change", [](const grid::GenerationResult& r) { return history(r, &grid::IterationRecord::max_change); },
          "max point change per iteration (length)")
      .def_property_readonly("max_relative_change", [](const grid::GenerationResult& r) {
        return history(r, &grid::IterationRecord::max_relative_change);
      });
}

void bind_spec(py::module_& m) {
  py::class_<grid::GridSpec>(m, "GridSpec", "A segmented-grid problem as read from a deck or a TOML case")
      .def_property_readonly("n_segments", &grid::GridSpec::n_segments)
      .def_readonly("source", &grid::GridSpec::source)
      .def_property_readonly("sizes",
                             [](const grid::GridSpec& s) {
                               std::vector<std::pair<int, int>> out;
                               for (const auto& seg : s.segments) out.emplace_back(seg.il, seg.jl);
                               return out;
                             },
                             "(IL, JL) per segment")
      .def(
          "side",
          [](const grid::GridSpec& s, int segment, const py::handle& side) {
            if (segment < 0 || segment >= s.n_segments())
              throw py::index_error("segment " + std::to_string(segment) + ": the spec has segments 0.." +
                                    std::to_string(s.n_segments() - 1));
            return side_dict(s.segments[static_cast<std::size_t>(segment)].side(side_from(side)));
          },
          py::arg("segment"), py::arg("side"),
          "A side's card: type 'fixed' (ntyp, initialisation, points) or 'match' (segment, side, reversed), and "
          "control (segment, side, reversed) if any; segments 0-based")
      .def("__repr__", [](const grid::GridSpec& s) {
        return "<segwave.GridSpec " + s.source + ": " + std::to_string(s.n_segments()) + " segments>";
      });
}

void bind_grid_class(py::module_& m) {
  py::class_<GeneratedGrid>(m, "Grid",
                            "A linked segmented grid and its points. Arrays are ni x nj per segment: a[i, j] is "
                            "local point (i, j), 0-based (INMESH's (i + 1, j + 1)).")
      .def_readonly("spec", &GeneratedGrid::spec)
      .def_readonly("generation", &GeneratedGrid::generation, "the generator's last call")
      .def_property_readonly("n_segments", [](const GeneratedGrid& g) { return g.linking.n_segments(); })
      .def_property_readonly("n_points", [](const GeneratedGrid& g) { return g.linking.n_points(); },
                             "physical points (overlap copies counted once)")
      .def_property_readonly("n_free", [](const GeneratedGrid& g) { return g.linking.n_free(); })
      .def(
          "shape",
          [](const GeneratedGrid& g, int s) {
            checked_segment(g.linking, s);
            return py::make_tuple(g.linking.il(s), g.linking.jl(s));
          },
          py::arg("segment"), "(ni, nj) = (IL, JL) of a segment")
      .def("points", &segment_points, py::arg("segment"), "(x, y), each an ni x nj array")
      .def(
          "x", [](const GeneratedGrid& g, int s) { return segment_array(g, s, 0); }, py::arg("segment"))
      .def(
          "y", [](const GeneratedGrid& g, int s) { return segment_array(g, s, 1); }, py::arg("segment"))
      .def(
          "point_kinds", [](const GeneratedGrid& g, int s) { return segment_ints(g, s, true); }, py::arg("segment"),
          "ni x nj: 0 fixed, 1 interior, 2 irregular, -1 ghost corner")
      .def(
          "global_indices", [](const GeneratedGrid& g, int s) { return segment_ints(g, s, false); },
          py::arg("segment"), "ni x nj global point numbers (overlap copies share one), -1 at ghost corners")
      .def("quality", [](const GeneratedGrid& g) { return grid::grid_quality(g.spec, g.linking, g.xy); })
      .def(
          "generate",
          [](GeneratedGrid& g, const std::string& solver, double tolerance, int max_iterations, bool laplace,
             py::object progress) { return run_generation(g, solver, tolerance, max_iterations, laplace, std::move(progress)); },
          py::arg("solver") = "fast", py::arg("tolerance") = 1e-9, py::arg("max_iterations") = 200,
          py::arg("laplace") = false, py::arg("progress") = py::none(),
          "Iterates the elliptic generator from the current points (a warm start); see generate_grid")
      .def(
          "write_cgns",
          [](const GeneratedGrid& g, const fs::path& file, const py::object& roles, const py::object& walls,
             const py::object& fields, bool point_kinds) {
            postprocess::write_cgns(file, g.spec, g.linking, g.xy, cgns_content(g, roles, walls, fields, point_kinds));
          },
          py::arg("file"), py::kw_only(), py::arg("roles") = py::none(), py::arg("walls") = py::none(),
          py::arg("fields") = py::none(), py::arg("point_kinds") = true,
          "CGNS file (docs/interop.md): roles {'body': [(segment, side)], ...} name and type the fixed sides, "
          "walls [(segment, side)] type the others; fields {name: [ni x nj array per segment]}")
      .def(
          "write_plot3d",
          [](const GeneratedGrid& g, const fs::path& file) { grid::write_plot3d(file, grid::grid_blocks(g.linking, g.xy)); },
          py::arg("file"), "Plot3D 2D multi-block, formatted (as grid.xyz of segwave grid)")
      .def("__repr__", [](const GeneratedGrid& g) {
        return "<segwave.Grid " + std::to_string(g.linking.n_segments()) + " segments, " +
               std::to_string(g.linking.n_points()) + " points>";
      });

  py::class_<grid::OGrid>(m, "OGrid", "The O-grid about a closed body (segwave/grid/o_grid.hpp)")
      .def_readonly("grid", &grid::OGrid::grid)
      .def_readonly("layer_rings", &grid::OGrid::layer_rings, "j < layer_rings: the body and the held near-body layers")
      .def_readonly("generated_rings", &grid::OGrid::generated_rings,
                    "j < generated_rings: from the layers and the elliptic generator; log-polar rings beyond");
}

void bind_section(py::module_& m) {
  py::class_<grid::PlacedSection>(m, "Section",
                                  "A body section placed by chord, incidence (degrees, nose up) and mid-chord; sigma is "
                                  "the arc length clockwise from the trailing edge")
      .def(py::init([](const std::string& kind, const std::string& naca, double chord, double incidence_deg,
                       std::pair<double, double> mid_chord, double eps, double delta, double trailing_edge_angle_deg,
                       const fs::path& file) {
             grid::SectionShape shape;
             if (kind == "naca") shape.kind = grid::SectionShape::Kind::Naca;
             else if (kind == "joukowski") shape.kind = grid::SectionShape::Kind::Joukowski;
             else if (kind == "karman_trefftz") shape.kind = grid::SectionShape::Kind::KarmanTrefftz;
             else if (kind == "circle") shape.kind = grid::SectionShape::Kind::Circle;
             else if (kind == "points") shape.kind = grid::SectionShape::Kind::PointFile;
             else
               throw py::value_error("section kind '" + kind +
                                     "': use 'naca', 'joukowski', 'karman_trefftz', 'circle' or 'points'");
             shape.naca = naca;
             shape.eps = eps;
             shape.delta = delta;
             shape.trailing_edge_angle_deg = trailing_edge_angle_deg;
             shape.file = file;
             return grid::PlacedSection(shape, chord, incidence_deg, {mid_chord.first, mid_chord.second});
           }),
           py::arg("kind") = "naca", py::kw_only(), py::arg("naca") = "0012", py::arg("chord") = 1.0,
           py::arg("incidence_deg") = 0.0, py::arg("mid_chord") = std::pair<double, double>{0.0, 0.0},
           py::arg("eps") = 0.1, py::arg("delta") = 0.0, py::arg("trailing_edge_angle_deg") = 10.0,
           py::arg("file") = fs::path())
      .def_property_readonly("label", &grid::PlacedSection::label)
      .def_property_readonly("length", &grid::PlacedSection::length, "perimeter")
      .def_property_readonly("chord", &grid::PlacedSection::chord)
      .def_property_readonly("leading_edge", &grid::PlacedSection::leading_edge, "sigma of the leading edge")
      .def_property_readonly("lifting", &grid::PlacedSection::lifting)
      .def(
          "at", [](const grid::PlacedSection& s, double sigma) { const auto p = s.at(sigma); return py::make_tuple(p.x, p.y); },
          py::arg("sigma"))
      .def(
          "polyline", [](const grid::PlacedSection& s, int n) { return point_array(s.polyline(n)); }, py::arg("n"),
          "(n, 2) points at equal steps of sigma from the trailing edge (clockwise)");
}

}  // namespace

void bind_grid(py::module_& m) {
  bind_spec(m);
  bind_quality(m);
  bind_generation(m);
  bind_grid_class(m);
  bind_section(m);

  m.def(
      "read_grid", [](const fs::path& file) { return app::read_grid_input(file); }, py::arg("file"),
      "GridSpec from an INMESH deck or a TOML grid case (.toml); InputError lists every problem");
  m.def("parse_grid_toml", &app::parse_grid_toml, py::arg("text"), py::arg("source") = "<string>",
        "GridSpec from the text of a TOML grid case");
  m.def(
      "prepare_grid", [](const py::handle& input) { return app::prepare_grid(spec_from(input)); }, py::arg("input"),
      "The linked, initialised grid of a GridSpec or a file, not generated");
  m.def(
      "generate_grid",
      [](const py::handle& input, const std::string& solver, double tolerance, int max_iterations, bool laplace,
         py::object progress) {
        GeneratedGrid g = app::prepare_grid(spec_from(input));
        run_generation(g, solver, tolerance, max_iterations, laplace, std::move(progress));
        return g;
      },
      py::arg("input"), py::kw_only(), py::arg("solver") = "auto", py::arg("tolerance") = 1e-9,
      py::arg("max_iterations") = 200, py::arg("laplace") = false, py::arg("progress") = py::none(),
      "Generates the grid of a GridSpec or a file as `segwave grid` does (same points): solver 'auto' (the "
      "default: Newton-Krylov, PicardLu from the starting grid where it stalls), 'fast' (PicardLu), 'newton' "
      "(converged when the max point change < tolerance, at most max_iterations) or 'sor' (card (1)); laplace: "
      "ignore KSEG/KSID. progress(info) is called after every iteration with a dict (iteration, max_change, "
      "max_relative_change, refactorised); an exception it raises (or Ctrl-C) stops the generation");
  m.def(
      "o_grid",
      [](const py::handle& body, std::pair<double, double> centre, double radius, int n_radial, bool generate,
         double generated_ratio) {
        return grid::make_o_grid(points_from(body, "body"), {centre.first, centre.second}, radius, n_radial,
                                 generate ? grid::OGridAnnulus::Generated : grid::OGridAnnulus::BarycentricFill,
                                 generated_ratio);
      },
      py::arg("body"), py::kw_only(), py::arg("centre") = std::pair<double, double>{0.0, 0.0}, py::arg("radius"),
      py::arg("n_radial"), py::arg("generate") = true, py::arg("generated_ratio") = 2.5,
      "O-grid about a closed body ((n, 2) points from its trailing edge, n >= 8): body on South, a far-field "
      "circle of `radius` about `centre` on North, East matched to West (the cut); n_radial >= 5 points out");
}

}  // namespace segwave::python
