// segwave.run_case: a steady or free-surface case run as `segwave run` does it (with --set
// overrides), its outputs back as Python objects: the summary as a dict, the CSV outputs
// (free-surface profile, force history, step history, body surface) as dicts of NumPy
// columns, and the run's progress lines through a callback.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <streambuf>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "commands.hpp"
#include "segwave/core/error.hpp"

namespace segwave::python {
namespace {
namespace fs = std::filesystem;

// A CSV file with a header line as {column: 1D array}; None if the file is absent.
py::object csv_columns(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return py::none();
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::vector<std::vector<double>> columns(names.size());
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t c = 0;
    for (std::string cell; std::getline(row, cell, ',') && c < columns.size(); ++c)
      columns[c].push_back(cell.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(cell));
  }
  py::dict d;
  for (std::size_t c = 0; c < names.size(); ++c) d[py::str(names[c])] = vector_array(columns[c]);
  return d;
}

// The run's standard error: kept whole, and each progress line ('\r' or '\n' ended) handed
// to the callback as {"text": line}, with "time" (s), "step" and "steps" for a free-surface
// run's line ("t = 0.123 s  step 4/100 ...").
class ProgressBuffer : public std::streambuf {
 public:
  explicit ProgressBuffer(const Progress& progress) : progress_(progress) {}
  const std::string& text() const { return all_; }

 protected:
  int_type overflow(int_type c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    all_ += ch;
    if (ch == '\r' || ch == '\n') {
      if (!line_.empty()) {
        py::dict info;
        info["text"] = line_;
        double time = 0.0;
        long step = 0, steps = 0;
        if (std::sscanf(line_.c_str(), "t = %lf s step %ld/%ld", &time, &step, &steps) == 3) {
          info["time"] = time;
          info["step"] = step;
          info["steps"] = steps;
        }
        line_.clear();
        progress_(info);
      }
    } else {
      line_ += ch;
    }
    return c;
  }

 private:
  const Progress& progress_;
  std::string line_, all_;
};

py::dict run_case(const std::string& case_file, const std::string& out, const std::vector<std::string>& set,
                  bool vtk, const std::string& resume, const py::object& progress_callback, double progress_every) {
  std::vector<std::string> args{"run", case_file, "--out", out};
  for (const std::string& s : set) {
    args.push_back("--set");
    args.push_back(s);
  }
  if (!vtk) args.push_back("--no-vtk");
  if (!resume.empty()) args.insert(args.end(), {"--resume", resume});
  std::ostringstream every;
  every << std::setprecision(17) << progress_every;
  args.insert(args.end(), {"--progress-every", every.str()});
  const Progress progress(progress_callback);
  ProgressBuffer buffer(progress);
  std::ostream err(&buffer);
  err.exceptions(std::ios::badbit);  // an exception of the callback (or Ctrl-C) ends the run
  std::ostringstream log;
  const int status = app::run_segwave(args, log, err);
  if (status != 0) throw Error("segwave run " + case_file + " (exit " + std::to_string(status) + "):\n" + buffer.text());
  const fs::path dir(out);
  py::dict r;
  std::ifstream summary(dir / "summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  r["summary"] = py::module_::import("json").attr("loads")(text.str());
  r["profile"] = csv_columns(dir / "free_surface.csv");
  r["forces"] = csv_columns(dir / "forces.csv");
  r["history"] = csv_columns(dir / "history.csv");
  r["surface"] = csv_columns(dir / "surface.csv");
  r["log"] = log.str();
  return r;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run_case", &run_case, py::arg("case_file"), py::arg("out"), py::arg("set") = std::vector<std::string>{},
        py::arg("vtk") = true, py::arg("resume") = std::string(), py::arg("progress") = py::none(),
        py::arg("progress_every") = 1.0,
        "Runs a steady or free-surface case as `segwave run case_file --out out --set ...` does\n"
        "(set: overrides 'dotted.key=value', checked as the file is; the effective case goes to\n"
        "out/case.toml). Returns a dict: summary (summary.json), profile (free_surface.csv: time,\n"
        "x, eta, phi_s), forces (forces.csv), history (history.csv), surface (surface.csv of a\n"
        "steady body), each a dict of NumPy columns or None, and log (the run's output).\n"
        "progress(info) gets each progress line as info['text'] (a free-surface run's also as\n"
        "info['time'], info['step'], info['steps']), at most every progress_every seconds (0: after\n"
        "every step) and at the end; raises segwave.Error with the messages if the run fails.");
}

}  // namespace segwave::python
