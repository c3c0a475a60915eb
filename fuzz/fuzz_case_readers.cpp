// The case readers on arbitrary bytes, each reaching its own checks: the input is written
// as case/case.toml in a directory of this process beside fixed valid files the cases refer
// to, and read by is_free_surface_case, the free-surface reader (with case_id), the steady reader (with the grid
// check of a [grid] file case), the linear and the algebraic reader, one after the other.
// segwave::Error (InputError, NumericalError) is a rejection; anything else is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "algebraic_command.hpp"
#include "free_surface_case.hpp"
#include "fuzz_input.hpp"
#include "linear_command.hpp"
#include "run_command.hpp"
#include "segwave/core/error.hpp"

namespace {

namespace fs = std::filesystem;

// The per-process directory: case/ holds the input and the files a case names by a plain
// name (the tank's grid, mesh1's deck as grid.inp, Duncan's profile); the others are where
// the cases' relative paths (../quarter_annulus/..., ../duncan1983_h21cm.txt) lead.
const fs::path& work_dir() {
  static const fs::path dir = fs::temp_directory_path() / ("segwave_fuzz_case_readers_" + std::to_string(::getpid()));
  return dir;
}

void remove_work_dir() {
  std::error_code ec;
  fs::remove_all(work_dir(), ec);
}

void make_work_dir() {
  const fs::path src = SEGWAVE_FUZZ_SOURCE_DIR;
  const fs::path& dir = work_dir();
  fs::create_directories(dir / "case");
  fs::create_directories(dir / "quarter_annulus");
  const fs::copy_options over = fs::copy_options::overwrite_existing;
  fs::copy_file(src / "cases/standing_wave_tank/tank_grid.toml", dir / "case/tank_grid.toml", over);
  fs::copy_file(src / "cases/mesh1/mesh1.inp", dir / "case/grid.inp", over);
  fs::copy_file(src / "cases/duncan1983/duncan1983_h21cm.txt", dir / "case/duncan1983_h21cm.txt", over);
  fs::copy_file(src / "cases/duncan1983/duncan1983_h21cm.txt", dir / "duncan1983_h21cm.txt", over);
  fs::copy_file(src / "cases/quarter_annulus/quarter_annulus.toml", dir / "quarter_annulus/quarter_annulus.toml", over);
  std::atexit(remove_work_dir);
}

template <class Read>
void rejecting_errors(Read&& read) {
  try {
    read();
  } catch (const segwave::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::limit_memory();
  make_work_dir();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path file = work_dir() / "case/case.toml";
  fuzz::write_file(file, data, size);
  rejecting_errors([&] { (void)segwave::app::is_free_surface_case(file); });
  rejecting_errors([&] {
    const segwave::app::FreeSurfaceCase c = segwave::app::read_free_surface_case({file, {}});
    (void)segwave::app::case_id(c);
  });
  rejecting_errors([&] { segwave::app::check_steady_case(file); });
  rejecting_errors([&] { segwave::app::check_linear_case(file); });
  rejecting_errors([&] { segwave::app::check_algebraic_case(file); });
  return 0;
}
