// segwave sweep: a base case over lists of parameter values, each point its own `segwave run`
// process, N at a time, resumable, with a table of the summaries; across MPI ranks when
// launched by mpirun (sweep_command.hpp).
#include "sweep_command.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"
#include "segwave/postprocess/plot.hpp"
#include "sweep_ranks.hpp"
#include "toml_input.hpp"

extern char** environ;

namespace segwave::app {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct SweepOptions {
  std::string file;
  std::string out;
  int jobs = 1;
  std::string program;  ///< the segwave executable the points run with; empty: this program
};

bool valid_key(const std::string& key) {
  return !key.empty() && key.front() != '.' && key.back() != '.' && key.find("..") == std::string::npos &&
         std::all_of(key.begin(), key.end(), [](char c) {
           return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
                  c == '.';
         });
}

std::string point_name(std::size_t k) {
  std::ostringstream s;
  s << "point_" << std::setw(3) << std::setfill('0') << k;
  return s.str();
}

std::vector<std::string> point_overrides(const SweepPlan& plan, std::size_t k) {
  std::vector<std::string> o = plan.fixed;
  for (std::size_t p = 0; p < plan.keys.size(); ++p) o.push_back(plan.keys[p] + "=" + plan.points[k][p]);
  return o;
}

// A parameter value (TOML text) as JSON: numbers, booleans and basic strings are JSON too.
json value_json(const std::string& text) {
  const json j = json::parse(text, nullptr, false);
  return j.is_discarded() ? json(text) : j;
}

// The status a previous run of the point left, if it finished with these overrides.
bool finished(const fs::path& dir, const std::vector<std::string>& overrides) {
  std::ifstream in(dir / "status.json");
  if (!in) return false;
  const json s = json::parse(in, nullptr, false);
  return !s.is_discarded() && s.value("exit", -1) == 0 && s.value("overrides", json::array()) == json(overrides) &&
         fs::exists(dir / "summary.json");
}

// Starts `program run base --out dir --set ...` with its output in dir/log.txt.
pid_t spawn_point(const std::string& program, const fs::path& base, const fs::path& dir,
                  const std::vector<std::string>& overrides) {
  std::vector<std::string> args{program, "run", base.string(), "--out", dir.string()};
  for (const std::string& o : overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (dir / "log.txt").string();
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  SEGWAVE_REQUIRE(rc == 0, "cannot start " << program << " for " << dir.string() << ": " << std::strerror(rc));
  return pid;
}

// Every number of a summary, keys dotted into objects; timings (keys with "seconds") left out.
void numbers_of(const json& j, const std::string& prefix, json& out) {
  for (const auto& [k, v] : j.items()) {
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    if (v.is_object()) numbers_of(v, key, out);
    else if (v.is_number() && key.find("seconds") == std::string::npos) out[key] = v;
  }
}

json figure_values(const SweepPlan& plan, const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  const json summary = in ? json::parse(in, nullptr, false) : json();
  json figures = json::object();
  if (summary.is_discarded() || !summary.is_object()) return figures;
  if (plan.figures.empty()) {
    numbers_of(summary, "", figures);
    return figures;
  }
  for (const std::string& name : plan.figures) {
    const json* at = &summary;
    std::stringstream parts(name);
    for (std::string part; at && std::getline(parts, part, '.');)
      at = at->is_object() && at->contains(part) ? &(*at)[part] : nullptr;
    figures[name] = at ? *at : json();
  }
  return figures;
}

// Runs the points this process owns (k mod ranks = rank), `jobs` at a time; one row per point.
json run_points(const SweepPlan& plan, const SweepOptions& opt, int rank, int ranks, std::ostream& out) {
  std::vector<std::size_t> todo;
  json rows = json::array();
  std::map<std::size_t, json> by_point;
  const auto row = [&](std::size_t k, int exit_code) {
    json r;
    r["point"] = k;
    r["dir"] = point_name(k);
    json parameters = json::object();
    for (std::size_t p = 0; p < plan.keys.size(); ++p) parameters[plan.keys[p]] = value_json(plan.points[k][p]);
    r["parameters"] = parameters;
    r["exit"] = exit_code;
    r["figures"] = exit_code == 0 ? figure_values(plan, fs::path(opt.out) / point_name(k)) : json::object();
    by_point[k] = r;
  };
  for (std::size_t k = static_cast<std::size_t>(rank); k < plan.points.size(); k += static_cast<std::size_t>(ranks)) {
    if (finished(fs::path(opt.out) / point_name(k), point_overrides(plan, k))) {
      out << point_name(k) << ": finished earlier, skipped\n";
      row(k, 0);
    } else {
      todo.push_back(k);
    }
  }
  const std::string program = opt.program.empty() ? fs::read_symlink("/proc/self/exe").string() : opt.program;
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < opt.jobs) {
      const std::size_t k = todo[next++];
      const fs::path dir = fs::path(opt.out) / point_name(k);
      fs::create_directories(dir);
      fs::remove(dir / "status.json");
      running[spawn_point(program, plan.base, dir, point_overrides(plan, k))] = k;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    SEGWAVE_REQUIRE(pid > 0, "waiting for the sweep's runs: " << std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const std::size_t k = it->second;
    running.erase(it);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    const fs::path dir = fs::path(opt.out) / point_name(k);
    write_file_atomically(dir / "status.json", [&](std::ostream& s) {
      s << json{{"exit", code}, {"overrides", point_overrides(plan, k)}}.dump(2) << "\n";
    });
    out << point_name(k) << ": " << (code == 0 ? "completed" : "FAILED (exit " + std::to_string(code) + ", see " +
                                                                   (dir / "log.txt").string() + ")")
        << "\n";
    row(k, code);
  }
  for (auto& [k, r] : by_point) rows.push_back(std::move(r));
  return rows;
}

std::string csv_cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_number_float()) {
    std::ostringstream s;
    s << std::setprecision(17) << v.get<double>();
    return s.str();
  }
  if (v.is_string()) {
    const std::string t = v.get<std::string>();
    if (t.find_first_of(",\"\n") == std::string::npos) return t;
    std::string q = "\"";
    for (char c : t) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  return v.dump();
}

// sweep.csv and sweep.json of every point's row (sorted by point).
void write_table(const SweepPlan& plan, const fs::path& dir, json rows, std::ostream& out) {
  std::sort(rows.begin(), rows.end(), [](const json& a, const json& b) { return a["point"] < b["point"]; });
  std::vector<std::string> figures = plan.figures;
  if (figures.empty())  // every figure any point has, in the order they first appear
    for (const json& r : rows)
      for (const auto& [name, v] : r["figures"].items())
        if (std::find(figures.begin(), figures.end(), name) == figures.end()) figures.push_back(name);
  write_file_atomically(dir / "sweep.json", [&](std::ostream& s) {
    s << json{{"base", plan.base.string()}, {"parameters", plan.keys}, {"figures", figures}, {"points", rows}}.dump(2)
      << "\n";
  });
  write_file_atomically(dir / "sweep.csv", [&](std::ostream& s) {
    s << "point,dir";
    for (const std::string& k : plan.keys) s << ',' << k;
    s << ",exit";
    for (const std::string& f : figures) s << ',' << f;
    s << '\n';
    for (const json& r : rows) {
      s << r["point"].get<std::size_t>() << ',' << r["dir"].get<std::string>();
      for (const std::string& k : plan.keys) s << ',' << csv_cell(r["parameters"][k]);
      s << ',' << r["exit"].get<int>();
      for (const std::string& f : figures) s << ',' << csv_cell(r["figures"].value(f, json()));
      s << '\n';
    }
  });
  std::size_t failed = 0;
  for (const json& r : rows) failed += r["exit"].get<int>() != 0;
  out << "sweep: " << rows.size() << " points, " << failed << " failed; wrote " << (dir / "sweep.csv").string()
      << ", " << (dir / "sweep.json").string() << "\n";
}

// The [[plot]] pictures of the written table.
void make_plots(const SweepPlan& plan, const fs::path& dir, std::ostream& out) {
  for (const SweepPlot& p : plan.plots) {
    std::vector<std::string> args{(dir / "sweep.csv").string(), (dir / p.file).string(), "--x", p.x, "--y"};
    args.insert(args.end(), p.y.begin(), p.y.end());
    std::ostringstream scale;
    scale << std::setprecision(17) << p.x_scale;
    args.insert(args.end(), {"--x-scale", scale.str()});
    if (!p.x_label.empty()) args.insert(args.end(), {"--x-label", p.x_label});
    if (!p.title.empty()) args.insert(args.end(), {"--title", p.title});
    if (!p.reference.empty())
      args.insert(args.end(), {"--reference", p.reference.string(), "--reference-label", p.reference_label});
    if (!p.log_y.empty()) {
      args.push_back("--log-y");
      args.insert(args.end(), p.log_y.begin(), p.log_y.end());
    }
    out << postprocess::run_plot_script("plot_sweep.py", args).message << "\n";
  }
}

// Launched by mpirun (Open MPI's or a PMI launcher's environment)?
bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

// The rows of every rank at rank 0 (the others get an empty array).
json gather_rows(const json& mine, SweepRanks& ranks) {
  json rows = json::array();
  for (const std::string& part : ranks.gather(mine.dump()))
    for (json& row : json::parse(part)) rows.push_back(std::move(row));
  return rows;
}

int run_sweep(const SweepOptions& opt, std::ostream& out, std::ostream& err) {
  const SweepPlan plan = read_sweep(opt.file);  // every problem before anything is written
  SEGWAVE_REQUIRE(opt.jobs >= 1, "-j " << opt.jobs << ": give at least 1");
  if (!launched_by_mpi()) {
    out << "sweep: " << plan.points.size() << " points of " << plan.base.string() << ", " << opt.jobs
        << " at a time\n";
    fs::create_directories(opt.out);
    json rows = run_points(plan, opt, 0, 1, out);
    write_table(plan, opt.out, std::move(rows), out);
    make_plots(plan, opt.out, out);
    return 0;
  }
  const std::unique_ptr<SweepRanks> ranks = open_sweep_ranks();  // MPI_Init; MPI_Finalize when it goes
  const int rank = ranks->rank();
  try {
    if (rank == 0)
      out << "sweep: " << plan.points.size() << " points of " << plan.base.string() << " over " << ranks->size()
          << " MPI ranks, " << opt.jobs << " at a time on each\n";
    fs::create_directories(opt.out);
    std::ostringstream log;
    json mine = run_points(plan, opt, rank, ranks->size(), log);
    out << log.str();
    json rows = gather_rows(mine, *ranks);
    if (rank == 0) {
      write_table(plan, opt.out, std::move(rows), out);
      make_plots(plan, opt.out, out);
    }
  } catch (const std::exception& e) {
    err << "segwave sweep (rank " << rank << "): error: " << e.what() << "\n";
    ranks->abort(1);
  }
  return 0;
}

}  // namespace

SweepPlan read_sweep(const fs::path& file) {
  TomlDocument doc = TomlDocument::parse_file(file);
  TomlTable root = doc.root();
  SweepPlan plan;
  plan.file = file;
  std::string base, combine = "product";
  if (root.require("base", base)) {
    plan.base = (fs::absolute(file).parent_path() / base).lexically_normal();
    if (!fs::is_regular_file(plan.base)) root.problem("base", "no case file " + plan.base.string());
  }
  root.read("set", plan.fixed);
  root.read("combine", combine, {"product", "zip"});
  if (root.read("figures", plan.figures))
    for (const std::string& f : plan.figures)
      if (!valid_key(f)) root.problem("figures", "\"" + f + "\" is not a (dotted) summary key");
  std::vector<std::vector<std::string>> lists;
  std::vector<TomlTable> parameters = root.tables("parameter");
  if (parameters.empty()) root.problem("no [[parameter]] tables: give at least one, with key and values");
  for (TomlTable t : parameters) {
    std::string key;
    std::vector<std::string> values;
    if (t.require("key", key)) {
      if (!valid_key(key)) t.problem("key", "not a dotted case key");
      else if (std::find(plan.keys.begin(), plan.keys.end(), key) != plan.keys.end())
        t.problem("key", "swept twice");
    }
    if (!t.has("values")) t.problem("needs values = [ ... ]");
    else if (t.read_values("values", values) && values.empty()) t.problem("values", "no values");
    plan.keys.push_back(key);
    lists.push_back(values);
  }
  for (TomlTable t : root.tables("plot")) {
    SweepPlot p;
    if (t.require("file", p.file) &&
        (p.file.find('/') != std::string::npos || p.file.size() < 5 || p.file.substr(p.file.size() - 4) != ".png"))
      t.problem("file", "a PNG file name in the sweep's output directory (name.png)");
    if (t.require("x", p.x) && std::find(plan.keys.begin(), plan.keys.end(), p.x) == plan.keys.end()) {
      std::string swept;
      for (const std::string& k : plan.keys) swept += (swept.empty() ? "" : ", ") + k;
      t.problem("x", "not a swept key (swept: " + swept + ")");
    }
    if (t.require("y", p.y)) {
      if (p.y.empty()) t.problem("y", "no figures");
      for (const std::string& f : p.y)
        if (!valid_key(f)) t.problem("y", "\"" + f + "\" is not a (dotted) summary key");
        else if (!plan.figures.empty() && std::find(plan.figures.begin(), plan.figures.end(), f) == plan.figures.end())
          t.problem("y", "\"" + f + "\" is not one of the sweep's figures");
    }
    t.read("x_scale", p.x_scale, Bounds::any());
    if (p.x_scale == 0) t.problem("x_scale", "must not be 0");
    t.read("x_label", p.x_label);
    t.read("title", p.title);
    std::string reference;
    if (t.read("reference", reference)) {
      p.reference = (fs::absolute(file).parent_path() / reference).lexically_normal();
      if (!fs::is_regular_file(p.reference)) t.problem("reference", "no file " + p.reference.string());
    }
    t.read("reference_label", p.reference_label);
    if (t.read("log_y", p.log_y))
      for (const std::string& f : p.log_y)
        if (std::find(p.y.begin(), p.y.end(), f) == p.y.end()) t.problem("log_y", "\"" + f + "\" is not one of y");
    plan.plots.push_back(std::move(p));
  }
  if (combine == "zip")
    for (std::size_t p = 1; p < lists.size(); ++p)
      if (!lists[p].empty() && !lists[0].empty() && lists[p].size() != lists[0].size())
        parameters[p].problem("values", "combine = \"zip\" needs lists of one length: " + std::to_string(lists[p].size()) +
                                            " values here, " + std::to_string(lists[0].size()) + " for " +
                                            plan.keys[0]);
  doc.finish();
  if (combine == "zip") {
    for (std::size_t k = 0; k < lists[0].size(); ++k) {
      std::vector<std::string> point;
      for (const auto& list : lists) point.push_back(list[k]);
      plan.points.push_back(point);
    }
  } else {  // the product, the last parameter fastest
    std::vector<std::size_t> at(lists.size(), 0);
    while (true) {
      std::vector<std::string> point;
      for (std::size_t p = 0; p < lists.size(); ++p) point.push_back(lists[p][at[p]]);
      plan.points.push_back(point);
      std::size_t p = lists.size();
      while (p > 0 && ++at[p - 1] == lists[p - 1].size()) at[--p] = 0;
      if (p == 0) break;
    }
  }
  return plan;
}

Subcommand add_sweep_command(CLI::App& parent) {
  auto opt = std::make_shared<SweepOptions>();
  CLI::App* sub = parent.add_subcommand(
      "sweep",
      "Run a case over lists of parameter values (docs/interop.md): one run directory per point,\n"
      "N at a time, finished points skipped when run again, a table of the summaries.\n"
      "  segwave sweep sweep.toml --out dir -j 2\n"
      "  mpirun -n 4 segwave sweep sweep.toml --out dir     (points spread over the ranks)\n"
      "sweep.toml: base = \"case.toml\", set = [\"key=value\", ...], combine = \"product\" | \"zip\",\n"
      "figures = [\"lift_coefficient\", ...], [[parameter]] key = \"body.alpha_deg\", values = [0.0, 2.0].\n"
      "[[plot]] file = \"cl.png\", x = \"body.alpha_deg\", y = [\"lift_coefficient\"] (optional: reference = \"ref.csv\").\n"
      "Writes dir/point_<k>/ (the run, log.txt, status.json), dir/sweep.csv and dir/sweep.json.");
  sub->add_option("sweep", opt->file, "sweep file (TOML)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", opt->out, "output directory")->required();
  sub->add_option("-j,--jobs", opt->jobs, "runs at a time (on each MPI rank)")->check(CLI::PositiveNumber);
  sub->add_option("--program", opt->program, "the segwave executable the points run with (default: this one)");
  return {sub, [opt](std::ostream& out, std::ostream& err) { return run_sweep(*opt, out, err); }};
}

}  // namespace segwave::app
