// `segwave distribute`: DPAC (INMESH Appendix B) as a command. Verbs:
//   even    --np N                         equally spaced points along the curve (EVEN)
//   evalf   --file F | --values "0,..,1"   a given distribution on [0, 1] (EVALF)
//   zones   --file F --np N                expanding / contracting / constant zones (ZONES)
//   stretch --kind vinokur|geometric|exponential --np N [--first ds] [--last ds] [--ratio q] [--k k]
// Common: --curve SPEC (see curve_help), --fit bspline:NB | tension:SIGMA (DEF, for file curves),
// --out FILE (points: i t s x y; .csv -> CSV), --png FILE (default: --out with .png), --no-png.
// Everything is computed and checked before any file is written.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <unistd.h>

#include "commands.hpp"
#include "segwave/core/atomic_file.hpp"
#include "segwave/grid/curve.hpp"
#include "segwave/grid/distribution.hpp"
#include "segwave/core/error.hpp"
#include "segwave/grid/spline.hpp"
#include "segwave/postprocess/plot.hpp"

namespace segwave::app {
namespace {

namespace fs = std::filesystem;
using grid::Curve;
using grid::Point;

constexpr const char* curve_help =
    "Curve: unit (the segment (0,0)-(1,0), default) | line:x0,y0,x1,y1 | arc:cx,cy,r,deg0,deg1 | "
    "circle:cx,cy,r | naca:DIGITS[:sharp|blunt] (with --chord, --alpha, --le) | joukowski:eps,delta | "
    "karman-trefftz:mu_x,mu_y,tau_deg | file:PATH (two columns x y; --closed; --fit)";

struct Options {
  std::string curve = "unit";
  double chord = 1.0;
  double alpha = 0.0;
  std::vector<double> le{0.0, 0.0};
  bool closed = false;
  std::string fit;
  std::string out;
  std::string png;
  bool no_png = false;
  bool help = false;
  int np = 0;
  std::string file;
  std::string values;
  std::string kind;
  std::optional<double> first, last, ratio, k;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) parts.push_back(cur);
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

std::vector<double> numbers(const std::string& text, std::size_t count, const std::string& spec) {
  const auto parts = split(text, ',');
  SEGWAVE_REQUIRE(parts.size() == count, "curve '" << spec << "': expected " << count << " comma-separated numbers, got '"
                                                   << text << "'");
  std::vector<double> v;
  for (const auto& p : parts) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(p, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    SEGWAVE_REQUIRE(used == p.size() && !p.empty(), "curve '" << spec << "': '" << p << "' is not a number");
    v.push_back(x);
  }
  return v;
}

Curve make_curve(const Options& o) {
  const std::string& spec = o.curve;
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  constexpr double deg = std::numbers::pi / 180.0;
  if (kind == "unit") return Curve::analytic("[0, 1]", [](double u) { return Point{u, 0.0}; },
                                             [](double) { return Point{1.0, 0.0}; }, grid::Closure::Open, 1);
  if (kind == "line") {
    const auto v = numbers(rest, 4, spec);
    return grid::make_line({v[0], v[1]}, {v[2], v[3]});
  }
  if (kind == "arc") {
    const auto v = numbers(rest, 5, spec);
    return grid::make_arc({v[0], v[1]}, v[2], v[3] * deg, v[4] * deg);
  }
  if (kind == "circle") {
    const auto v = numbers(rest, 3, spec);
    return grid::make_circle({v[0], v[1]}, v[2]);
  }
  if (kind == "naca") {
    const auto parts = split(rest, ':');
    SEGWAVE_REQUIRE(!parts.empty() && parts.size() <= 2, "curve '" << spec << "': expected naca:DIGITS[:sharp|blunt]");
    const std::string te = parts.size() == 2 ? parts[1] : "sharp";
    SEGWAVE_REQUIRE(te == "sharp" || te == "blunt", "curve '" << spec << "': trailing edge '" << te << "' (sharp or blunt)");
    SEGWAVE_REQUIRE(o.le.size() == 2, "--le needs two numbers x,y");
    return grid::make_naca(parts[0], te == "sharp" ? grid::TrailingEdge::Sharp : grid::TrailingEdge::Blunt,
                           {o.chord, o.alpha, {o.le[0], o.le[1]}});
  }
  if (kind == "joukowski") {
    const auto v = numbers(rest, 2, spec);
    return grid::make_conformal_section(grid::joukowski(v[0], v[1]));
  }
  if (kind == "karman-trefftz") {
    const auto v = numbers(rest, 3, spec);
    return grid::make_conformal_section({{v[0], v[1]}, 1.0, v[2] * deg});
  }
  if (kind == "file") {
    SEGWAVE_REQUIRE(!rest.empty(), "curve '" << spec << "': expected file:PATH");
    auto points = grid::read_point_file(rest);
    const grid::Closure closure = o.closed ? grid::Closure::Closed : grid::Closure::Open;
    if (o.fit.empty()) return Curve::polyline(fs::path(rest).filename().string(), std::move(points), closure);
    const auto fit = split(o.fit, ':');
    SEGWAVE_REQUIRE(fit.size() == 2, "--fit '" << o.fit << "': expected bspline:NB or tension:SIGMA");
    if (fit[0] == "bspline") {
      if (o.closed) points.push_back(points.front());
      int nb = 0;
      try {
        nb = std::stoi(fit[1]);
      } catch (const std::exception&) {
        SEGWAVE_REQUIRE(false, "--fit '" << o.fit << "': '" << fit[1] << "' is not an integer");
      }
      return grid::make_bspline_curve(points, nb);
    }
    if (fit[0] == "tension") return grid::make_tension_spline_curve(std::move(points), numbers(fit[1], 1, o.fit)[0], closure);
    SEGWAVE_REQUIRE(false, "--fit '" << o.fit << "': unknown fit '" << fit[0] << "' (bspline or tension)");
  }
  SEGWAVE_REQUIRE(false, "curve '" << spec << "': unknown kind '" << kind << "'. " << curve_help);
  return grid::make_line({0, 0}, {1, 0});  // not reached
}

void add_common(CLI::App* verb, Options& o) {
  verb->set_help_flag();
  verb->add_flag("-h,--help", o.help, "Print this help message and exit");
  verb->add_option("--curve", o.curve, curve_help);
  verb->add_option("--chord", o.chord, "NACA chord (length units)");
  verb->add_option("--alpha", o.alpha, "NACA angle of attack, degrees, positive nose up");
  verb->add_option("--le", o.le, "NACA leading-edge position x y")->expected(2)->delimiter(',');
  verb->add_flag("--closed", o.closed, "file curves: the polyline is closed");
  verb->add_option("--fit", o.fit, "file curves: bspline:NB (least squares, NB basis functions; DPAC DEF) or tension:SIGMA");
  verb->add_option("--out", o.out, "points file (columns i t s x y; .csv gives CSV)");
  verb->add_option("--png", o.png, "picture of curve and distribution (default: --out with .png)");
  verb->add_flag("--no-png", o.no_png, "do not make the picture");
}

std::vector<double> make_distribution(const std::string& verb, const Options& o, double length) {
  using namespace grid;
  if (verb == "even") return even_distribution(o.np);
  if (verb == "evalf") {
    SEGWAVE_REQUIRE(o.file.empty() != o.values.empty(), "evalf: give exactly one of --file and --values");
    return o.file.empty() ? parse_distribution(o.values) : read_distribution_file(o.file);
  }
  if (verb == "zones") {
    SEGWAVE_REQUIRE(!o.file.empty(), "zones: --file is required");
    return zones_distribution(read_zones_file(o.file), o.np);
  }
  // stretch: spacings are in curve-length units.
  const auto unit = [&](std::optional<double> ds, const char* name) -> std::optional<double> {
    if (!ds) return std::nullopt;
    SEGWAVE_REQUIRE(*ds > 0.0, "stretch: --" << name << " " << *ds << " (need > 0)");
    SEGWAVE_REQUIRE(*ds < length, "stretch: --" << name << " " << *ds << " is not smaller than the curve length " << length);
    return *ds / length;
  };
  const auto first = unit(o.first, "first"), last = unit(o.last, "last");
  const auto mirror = [](std::vector<double> t) {
    std::vector<double> m(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) m[k] = 1.0 - t[t.size() - 1 - k];
    m.front() = 0.0;
    m.back() = 1.0;
    return m;
  };
  if (o.kind == "vinokur") {
    SEGWAVE_REQUIRE(first || last, "stretch --kind vinokur: give --first and/or --last");
    if (first && last) return vinokur_two_sided(o.np, *first, *last);
    return first ? vinokur_one_sided(o.np, *first) : mirror(vinokur_one_sided(o.np, *last));
  }
  if (o.kind == "geometric") {
    SEGWAVE_REQUIRE((first ? 1 : 0) + (last ? 1 : 0) + (o.ratio ? 1 : 0) == 1,
                    "stretch --kind geometric: give exactly one of --first, --last, --ratio");
    if (o.ratio) return geometric_by_ratio(o.np, *o.ratio);
    return first ? geometric_by_first(o.np, *first) : mirror(geometric_by_first(o.np, *last));
  }
  if (o.kind == "exponential") {
    SEGWAVE_REQUIRE((first ? 1 : 0) + (o.k ? 1 : 0) == 1 && !last,
                    "stretch --kind exponential: give exactly one of --first and --k "
                    "(the algebraic mesh generation report, eq 50)");
    return exponential_contraction(o.np, o.k ? *o.k : exponential_k_for_first(o.np, *first));
  }
  SEGWAVE_REQUIRE(false, "stretch: --kind '" << o.kind << "' (need vinokur, geometric or exponential)");
  return {};
}

void echo_verb(const CLI::App& verb, std::ostream& out) {
  out << "segwave distribute " << verb.get_name();
  for (const CLI::Option* opt : verb.get_options()) {
    if (opt->count() == 0 || opt->get_lnames().empty()) continue;
    out << " --" << opt->get_lnames().front();
    for (const auto& r : opt->results()) out << ' ' << r;
  }
  out << '\n';
}

int run_verb(const CLI::App& verb, const Options& o, std::ostream& out, std::ostream& err) {
  if (o.help) {
    out << verb.help();
    return 0;
  }
  echo_verb(verb, out);
  SEGWAVE_REQUIRE(!o.out.empty(), "distribute " << verb.get_name() << ": --out FILE is required");
  const Curve curve = make_curve(o);
  const auto t = make_distribution(verb.get_name(), o, curve.length());
  const auto points = grid::distribute_on_curve(curve, t);
  // All input is valid: write.
  const fs::path out_file(o.out);
  const bool csv = out_file.extension() == ".csv";
  if (out_file.has_parent_path()) fs::create_directories(out_file.parent_path());
  write_file_atomically(out_file, [&](std::ostream& f) {
    f << std::setprecision(15);
    if (csv) f << "i,t,s,x,y\n";
    else f << "# segwave distribute " << verb.get_name() << ": " << curve.name() << ", length " << curve.length()
           << "\n# i t s x y\n";
    for (std::size_t k = 0; k < t.size(); ++k) {
      const char sep = csv ? ',' : ' ';
      f << k << sep << t[k] << sep << t[k] * curve.length() << sep << points[k].x << sep << points[k].y << '\n';
    }
  });
  const auto ds = grid::spacings(t);
  double max_ratio = 1.0;
  for (std::size_t k = 1; k < ds.size(); ++k) max_ratio = std::max({max_ratio, ds[k] / ds[k - 1], ds[k - 1] / ds[k]});
  out << std::setprecision(8) << "curve: " << curve.name() << ", length " << curve.length() << "\n"
      << "points: " << t.size() << ", first spacing " << ds.front() * curve.length() << ", last spacing "
      << ds.back() * curve.length() << ", min " << *std::min_element(ds.begin(), ds.end()) * curve.length()
      << ", max " << *std::max_element(ds.begin(), ds.end()) * curve.length() << ", max adjacent ratio "
      << max_ratio << "\n"
      << "wrote " << out_file.string() << "\n";
  if (o.no_png) return 0;
  const fs::path png = o.png.empty() ? fs::path(out_file).replace_extension(".png") : fs::path(o.png);
  const fs::path sample = fs::temp_directory_path() / ("segwave_curve_" + std::to_string(::getpid()) + ".txt");
  {
    std::ofstream f(sample);
    f << std::setprecision(15);
    const int n = 801;
    for (int k = 0; k < n; ++k) {
      const Point p = curve.point_at(static_cast<double>(k) / (n - 1));
      f << p.x << ' ' << p.y << '\n';
    }
  }
  const std::string title = verb.get_name() + ": " + std::to_string(t.size()) + " points on " + curve.name();
  const auto result = postprocess::run_plot_script("plot_distribution.py", {out_file.string(), sample.string(), png.string(), title});
  std::error_code ec;
  fs::remove(sample, ec);
  if (result.made) out << "wrote " << png.string() << "\n";
  else err << "segwave distribute: " << result.message << "\n";
  return 0;
}

}  // namespace

Subcommand add_distribute_command(CLI::App& parent) {
  CLI::App* sub = parent.add_subcommand("distribute", "Distribute points on a curve (DPAC, INMESH Appendix B)");
  sub->require_subcommand(1, 1);
  auto options = std::make_shared<Options>();
  struct Verb {
    const char* name;
    const char* help;
  };
  const Verb verbs[] = {{"even", "EVEN: np equally spaced points along the curve"},
                        {"evalf", "EVALF: points placed by a given distribution on [0, 1]"},
                        {"zones", "ZONES: np points from zones of expanding, contracting or constant spacing"},
                        {"stretch", "Stretching by end spacings: Vinokur tanh/sinh, geometric, exponential "
                                    "(the algebraic mesh generation report, eq 50)"}};
  std::vector<CLI::App*> apps;
  for (const Verb& v : verbs) {
    CLI::App* verb = sub->add_subcommand(v.name, v.help);
    add_common(verb, *options);
    const std::string name = v.name;
    if (name == "even" || name == "zones" || name == "stretch") verb->add_option("--np", options->np, "number of points (>= 2)");
    if (name == "evalf" || name == "zones")
      verb->add_option("--file", options->file,
                       name == "evalf" ? "distribution file: increasing values 0 .. 1 ('#' comments)"
                                       : "zones file: lines 'start end constant|expand|contract [ratio]' tiling [0, 1]");
    if (name == "evalf") verb->add_option("--values", options->values, "inline distribution, e.g. \"0,0.1,0.3,1\"");
    if (name == "stretch") {
      verb->add_option("--kind", options->kind, "vinokur | geometric | exponential");
      verb->add_option("--first", options->first, "first spacing (curve length units)");
      verb->add_option("--last", options->last, "last spacing (curve length units)");
      verb->add_option("--ratio", options->ratio, "geometric: ratio of consecutive spacings");
      verb->add_option("--k", options->k, "exponential: k of t = (e^{k r} - 1)/(e^k - 1)");
    }
    apps.push_back(verb);
  }
  return {sub, [options, apps](std::ostream& out, std::ostream& err) {
            for (CLI::App* verb : apps)
              if (verb->parsed()) return run_verb(*verb, *options, out, err);
            err << "segwave distribute: give a verb (even, evalf, zones, stretch)\n";
            return 1;
          }};
}

}  // namespace segwave::app
