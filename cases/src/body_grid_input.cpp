#include "body_grid_input.hpp"

namespace segwave::app {

grid::BodyGridParameters read_body_grid_parameters(TomlTable t, const std::filesystem::path& base_dir) {
  using Kind = grid::SectionShape::Kind;
  grid::BodyGridParameters p;
  std::string kind = "naca";
  t.read("section", kind, {"naca", "joukowski", "karman_trefftz", "circle", "points"});
  if (kind == "joukowski") p.section.kind = Kind::Joukowski;
  else if (kind == "karman_trefftz") p.section.kind = Kind::KarmanTrefftz;
  else if (kind == "circle") p.section.kind = Kind::Circle;
  else if (kind == "points") p.section.kind = Kind::PointFile;
  const bool conformal = p.section.kind == Kind::Joukowski || p.section.kind == Kind::KarmanTrefftz;
  if (t.has("digits") && p.section.kind != Kind::Naca) t.problem("digits", "only for section = \"naca\"");
  t.read("digits", p.section.naca);
  for (const char* key : {"eps", "delta"})
    if (t.has(key) && !conformal) t.problem(key, "only for section = \"joukowski\" or \"karman_trefftz\"");
  t.read("eps", p.section.eps, Bounds::any());
  t.read("delta", p.section.delta, Bounds::any());
  if (t.has("tau_deg") && p.section.kind != Kind::KarmanTrefftz)
    t.problem("tau_deg", "only for section = \"karman_trefftz\"");
  t.read("tau_deg", p.section.trailing_edge_angle_deg, Bounds::right_open(0, 180));
  std::string file;
  if (p.section.kind == Kind::PointFile) {
    if (t.require("file", file)) {
      const std::filesystem::path f(file);
      p.section.file = f.is_absolute() ? f : base_dir / f;
    }
  } else if (t.has("file")) {
    t.problem("file", "only for section = \"points\"");
  }
  if (t.has("radius")) {
    double r = 0;
    if (p.section.kind != Kind::Circle) t.problem("radius", "only for section = \"circle\" (give chord)");
    else if (t.has("chord")) t.problem("radius", "give radius or chord (the diameter), not both");
    else if (t.read("radius", r, Bounds::positive())) p.chord = 2 * r;
  }
  if (!t.has("radius") || t.has("chord")) t.read("chord", p.chord, Bounds::positive());
  t.read("incidence", p.incidence_deg, Bounds::open(-90, 90));
  t.read("depth", p.depth, Bounds::positive());
  t.read("upstream", p.upstream, Bounds::positive());
  t.read("downstream", p.downstream, Bounds::positive());
  t.read("bottom", p.bottom, Bounds::positive());
  t.read("surface_spacing", p.surface_spacing, Bounds::positive());
  t.read("body_points", p.body_points, IntBounds::closed(24, 100000));
  t.read("level", p.level, IntBounds::closed(0, 6));
  t.read("layer_thickness", p.layer_thickness, Bounds::non_negative());
  return p;
}

}  // namespace segwave::app
