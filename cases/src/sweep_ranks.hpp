#pragma once
/// The message passing of `segwave sweep` under a launcher (mpirun), behind an interface so
/// that the program itself links no MPI library: the implementation is the module
/// libsegwave_mpi.so (cases/src/mpi/sweep_ranks_mpi.cpp, linked against Open MPI), which
/// open_sweep_ranks loads with dlopen only when a sweep runs under a launcher. Every other
/// command, and a sweep without a launcher, starts without the MPI libraries.
#include <memory>
#include <string>
#include <vector>

namespace segwave::app {

/// The ranks of one MPI run (MPI_COMM_WORLD). Constructed by MPI_Init, destroyed by
/// MPI_Finalize; one per process.
class SweepRanks {
 public:
  virtual ~SweepRanks() = default;
  virtual int rank() const = 0;  ///< this process's rank, 0 .. size() - 1
  virtual int size() const = 0;  ///< the number of ranks
  /// Collective: every rank's text, in rank order, at rank 0; the other ranks get an empty vector.
  virtual std::vector<std::string> gather(const std::string& mine) = 0;
  /// Ends every rank with the exit status (MPI_Abort); does not return.
  [[noreturn]] virtual void abort(int status) = 0;
};

/// The interface version the module is built with; the module refuses another.
inline constexpr int sweep_ranks_abi = 1;

/// The module's file name and its one exported function, extern "C":
/// `segwave::app::SweepRanks* segwave_open_sweep_ranks(int abi)` (MPI_Init; null when abi
/// differs from the module's sweep_ranks_abi; the caller owns the object).
inline constexpr const char* sweep_ranks_module = "libsegwave_mpi.so";
inline constexpr const char* sweep_ranks_symbol = "segwave_open_sweep_ranks";

/// Loads the module and initialises MPI. Loads the file the environment variable
/// SEGWAVE_MPI_MODULE names if set; otherwise looks for the module next to the file holding
/// this code (the `segwave` program, or the Python module), then in the build tree's
/// directory it was built into (SEGWAVE_MPI_MODULE_DIR). Throws segwave::Error naming every place looked
/// in and the loader's message when the module is missing or does not match.
std::unique_ptr<SweepRanks> open_sweep_ranks();

}  // namespace segwave::app
