// `segwave plot`: draws a `segwave grid` run as two PNGs through
// postprocess/scripts/plot_grid.py; clear errors for a directory that is not a run.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "segwave/postprocess/plot.hpp"

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("segwave_test_plot_" + name);
  fs::remove_all(d);
  return d;
}

int segwave_run(const std::vector<std::string>& args, std::string& out, std::string& err) {
  std::ostringstream o, e;
  const int status = segwave::app::run_segwave(args, o, e);
  out = o.str();
  err = e.str();
  return status;
}

/// True if the file starts with the 8-byte PNG signature and an IHDR chunk.
bool is_png(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::array<unsigned char, 16> head{};
  f.read(reinterpret_cast<char*>(head.data()), head.size());
  if (f.gcount() != static_cast<std::streamsize>(head.size())) return false;
  constexpr std::array<unsigned char, 8> sig{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (std::size_t k = 0; k < sig.size(); ++k)
    if (head[k] != sig[k]) return false;
  return head[12] == 'I' && head[13] == 'H' && head[14] == 'D' && head[15] == 'R';
}

}  // namespace

TEST(PlotCommand, DrawsAGridRunAsTwoPngs) {
  if (!segwave::postprocess::find_matplotlib_python()) GTEST_SKIP() << "no Python with matplotlib";
  const fs::path run = fresh_dir("qa_run"), pics = fresh_dir("qa_pics");
  const std::string toml = (fs::path(SEGWAVE_SOURCE_DIR) / "cases/quarter_annulus/quarter_annulus.toml").string();
  std::string out, err;
  ASSERT_EQ(segwave_run({"grid", toml, "--out", run.string()}, out, err), 0) << out << err;
  ASSERT_EQ(segwave_run({"plot", run.string(), "--out", pics.string(), "--prefix", "qa", "--title", "quarter annulus",
                         "--zoom", "-0.1", "2.1", "-0.1", "2.1"},
                        out, err),
            0)
      << out << err;
  for (const char* name : {"qa_physical.png", "qa_computational.png"}) {
    const fs::path png = pics / name;
    ASSERT_TRUE(fs::exists(png)) << png << "\n" << out << err;
    EXPECT_TRUE(is_png(png)) << png;
    // A 10 x 7 inch figure at 130 dpi with a grid drawn in it: tens of kB, never a stub.
    EXPECT_GT(fs::file_size(png), 10000u) << png;
    EXPECT_NE(out.find(png.string()), std::string::npos) << out;  // the command says where it wrote
  }
  // Default: the PNGs go into the run directory with the prefix "grid".
  ASSERT_EQ(segwave_run({"plot", run.string()}, out, err), 0) << out << err;
  EXPECT_TRUE(is_png(run / "grid_physical.png"));
  EXPECT_TRUE(is_png(run / "grid_computational.png"));
}

TEST(PlotCommand, MissingRunDirectoryOrFileIsAnErrorNamingThePath) {
  const fs::path missing = fresh_dir("no_such_run");
  std::string out, err;
  EXPECT_EQ(segwave_run({"plot", missing.string()}, out, err), 1);
  EXPECT_NE(err.find(missing.string()), std::string::npos) << err;
  EXPECT_NE(err.find("does not exist"), std::string::npos) << err;

  // A directory without grid.xyz: the message names the missing file.
  const fs::path empty = fresh_dir("empty_run");
  fs::create_directories(empty);
  EXPECT_EQ(segwave_run({"plot", empty.string()}, out, err), 1);
  EXPECT_NE(err.find((empty / "grid.xyz").string()), std::string::npos) << err;

  // grid.xyz but no restart.sgw.
  std::ofstream(empty / "grid.xyz") << "1\n2 2\n0 1 0 1\n0 0 1 1\n";
  EXPECT_EQ(segwave_run({"plot", empty.string()}, out, err), 1);
  EXPECT_NE(err.find((empty / "restart.sgw").string()), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(empty / "grid_physical.png"));
}

TEST(PlotCommand, NoPythonWithMatplotlibIsAClearErrorAndNonZeroExit) {
  // Simulate a machine without matplotlib: with PYTHONHOME pointing nowhere no Python
  // interpreter can start, so none of the candidates imports matplotlib.
  const fs::path run = fresh_dir("qa_run_nompl");
  const std::string toml = (fs::path(SEGWAVE_SOURCE_DIR) / "cases/quarter_annulus/quarter_annulus.toml").string();
  std::string out, err;
  ASSERT_EQ(segwave_run({"grid", toml, "--out", run.string()}, out, err), 0) << out << err;
  const char* old_home = std::getenv("PYTHONHOME");
  const std::string saved = old_home != nullptr ? old_home : "";
  const char* old_python = std::getenv("SEGWAVE_PYTHON");
  const std::string saved_python = old_python != nullptr ? old_python : "";
  ::setenv("PYTHONHOME", "/nonexistent/segwave-test", 1);
  ::unsetenv("SEGWAVE_PYTHON");
  const int status = segwave_run({"plot", run.string()}, out, err);
  if (old_home != nullptr) ::setenv("PYTHONHOME", saved.c_str(), 1);
  else ::unsetenv("PYTHONHOME");
  if (old_python != nullptr) ::setenv("SEGWAVE_PYTHON", saved_python.c_str(), 1);
  EXPECT_EQ(status, 1);
  EXPECT_NE(err.find("no Python interpreter with matplotlib found"), std::string::npos) << err;
  EXPECT_NE(err.find("SEGWAVE_PYTHON"), std::string::npos) << err;  // says how to fix it
  EXPECT_FALSE(fs::exists(run / "grid_physical.png"));
}
