// segwave plot: PNG pictures of a grid run (physical grid and computational region).
#include "plot_command.hpp"

#include <filesystem>
#include <memory>
#include <sstream>

#include "segwave/postprocess/plot.hpp"

namespace segwave::app {
namespace {

namespace fs = std::filesystem;

struct PlotOptions {
  std::string run_dir;
  std::string out;  // default: the run directory
  std::string prefix = "grid";
  std::string title;
  std::vector<double> zoom;
  int columns = 0;
  std::string layout;
};

int run(const PlotOptions& o, std::ostream& out, std::ostream& err) {
  const fs::path dir(o.run_dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    err << "segwave plot: error: run directory " << dir.string() << " does not exist (run `segwave grid ... --out "
        << dir.string() << "` first)\n";
    return 1;
  }
  for (const char* name : {"grid.xyz", "restart.sgw"}) {
    if (!fs::is_regular_file(dir / name, ec)) {
      err << "segwave plot: error: " << (dir / name).string() << " not found: " << dir.string()
          << " is not the output directory of a `segwave grid` run\n";
      return 1;
    }
  }
  std::string why;
  if (!postprocess::find_matplotlib_python(&why)) {
    err << "segwave plot: error: " << why << "\n";
    return 1;
  }
  const fs::path out_dir = o.out.empty() ? dir : fs::path(o.out);
  std::vector<std::string> args{dir.string(), "--prefix", o.prefix, "--out", out_dir.string()};
  if (!o.title.empty()) args.insert(args.end(), {"--title", o.title});
  if (!o.zoom.empty()) {
    args.emplace_back("--zoom");
    for (double v : o.zoom) {
      std::ostringstream s;
      s.precision(17);
      s << v;
      args.push_back(s.str());
    }
  }
  if (o.columns > 0) args.insert(args.end(), {"--columns", std::to_string(o.columns)});
  if (!o.layout.empty()) args.insert(args.end(), {"--layout", o.layout});
  const auto result = postprocess::run_plot_script("plot_grid.py", args);
  if (!result.made) {
    err << "segwave plot: error: " << result.message << "\n";
    return 1;
  }
  out << result.message << "\n";
  for (const char* kind : {"_physical.png", "_computational.png"})
    out << "wrote " << (out_dir / (o.prefix + kind)).string() << "\n";
  return 0;
}

}  // namespace

Subcommand add_plot_command(CLI::App& parent) {
  CLI::App* sub = parent.add_subcommand(
      "plot", "Draw a grid run as PNGs: PREFIX_physical.png and PREFIX_computational.png (needs matplotlib)");
  auto o = std::make_shared<PlotOptions>();
  sub->add_option("run_dir", o->run_dir, "output directory of `segwave grid` (grid.xyz, restart.sgw)")->required();
  sub->add_option("--out", o->out, "directory for the PNGs (default: the run directory)");
  sub->add_option("--prefix", o->prefix, "file name prefix (default: grid)");
  sub->add_option("--title", o->title, "picture title (default: the prefix)");
  sub->add_option("--zoom", o->zoom, "physical view XMIN XMAX YMIN YMAX")->expected(4);
  sub->add_option("--columns", o->columns, "computational sketch: rectangles per row");
  sub->add_option("--layout", o->layout, "computational sketch: \"s:col:row ...\" (rows count upwards)");
  return {sub, [o](std::ostream& out, std::ostream& err) { return run(*o, out, err); }};
}

}  // namespace segwave::app
