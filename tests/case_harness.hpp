#pragma once
// Runs a case through the `segwave grid` command in-process and checks the figures its
// README records: shared by the case regression tests.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "segwave/grid/plot3d.hpp"

namespace case_harness {

namespace fs = std::filesystem;

inline fs::path case_file(const std::string& rel) { return fs::path(SEGWAVE_SOURCE_DIR) / "cases" / rel; }

/// An empty (removed) directory under the system temporary directory, unique per name.
inline fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("segwave_test_cases_" + name);
  fs::remove_all(d);
  return d;
}

/// An empty directory build/test_output/<name> (removed and recreated).
inline fs::path test_output_dir(const std::string& name) {
  const fs::path d = fs::path(SEGWAVE_BINARY_DIR) / "test_output" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct CaseRun {
  int status = -1;
  std::string out, err;
  nlohmann::json quality;
  std::vector<segwave::grid::Plot3dBlock> blocks;
};

/// `segwave <args> --out out_dir`; on success reads quality.json and grid.xyz.
inline CaseRun run_grid(const std::vector<std::string>& args, const fs::path& out_dir) {
  CaseRun r;
  std::ostringstream out, err;
  std::vector<std::string> a = args;
  a.push_back("--out");
  a.push_back(out_dir.string());
  r.status = segwave::app::run_segwave(a, out, err);
  r.out = out.str();
  r.err = err.str();
  if (r.status == 0) {
    std::ifstream q(out_dir / "quality.json");
    r.quality = nlohmann::json::parse(q);
    r.blocks = segwave::grid::read_plot3d(out_dir / "grid.xyz");
  }
  return r;
}

/// Exit 0, converged, no folded cell, and the overall figures within rel_tol of the README.
inline void expect_case(const CaseRun& r, double min_jacobian, double max_skew_deg, double max_growth,
                        double rel_tol) {
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(r.quality["converged"].get<bool>());
  const auto& o = r.quality["overall"];
  EXPECT_EQ(o["folded_cells"].get<int>(), 0);
  EXPECT_NEAR(o["min_jacobian"].get<double>(), min_jacobian, rel_tol * min_jacobian);
  EXPECT_NEAR(o["max_skew_deg"].get<double>(), max_skew_deg, rel_tol * max_skew_deg);
  EXPECT_NEAR(o["max_growth_ratio"].get<double>(), max_growth, rel_tol * max_growth);
}

/// A copy of a committed case file in dir with some lines replaced: each pair is the
/// beginning of a line ("end_time = ") and the whole new line. Fails the test if a key
/// is missing.
inline fs::path case_variant(const fs::path& source, const fs::path& dir, const std::string& name,
                             const std::vector<std::pair<std::string, std::string>>& lines) {
  std::ifstream in(source);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = "\n" + ss.str();
  for (const auto& [key, line] : lines) {
    const std::size_t a = text.find("\n" + key);
    EXPECT_NE(a, std::string::npos) << source << ": no line starting with " << key;
    if (a == std::string::npos) continue;
    const std::size_t b = text.find('\n', a + 1);
    text.replace(a + 1, b - a - 1, line);
  }
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text.substr(1);
  return file;
}

/// summary.json of a run directory.
inline nlohmann::json read_summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

/// A row of a free-surface run's forces.csv (time,step,U,circulation,lift,drag,
/// lift_coefficient,drag_coefficient).
struct ForceRow {
  double time, circulation, cl, cd;
};
/// The rows of forces.csv; rows without its 8 columns are skipped.
inline std::vector<ForceRow> read_forces(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<ForceRow> rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    if (v.size() == 8) rows.push_back({v[0], v[3], v[6], v[7]});
  }
  return rows;
}

}  // namespace case_harness
