#pragma once
/// Checkpoints of a free-surface run: everything a run needs to continue from a step as if
/// it had not stopped there, so that a resumed run's outputs equal an uninterrupted run's.
///
/// Besides the state (time, step, eta, phi_s, circulation, wake) a checkpoint holds the
/// grid the next step is regenerated from (the warm start of MovingGrid), the pressure
/// history of PressureForces (phi_t of the next force evaluation) and named series of
/// numbers that the runner records over the run (its history for the summary, its output
/// list, the sizes of its CSV files), and an identifier of the inputs it was written for
/// (case_id; the runner refuses a checkpoint of another case).
///
/// The file is text, every real in hexadecimal floating point (exact):
///
///   segwave-checkpoint 2
///   case <id>                              (- when none)
///   time <t> step <n> circulation <Gamma>
///   stations <N>          then N lines  x eta phi_s
///   wake <M>              then M lines  jump
///   grid <P>              then P lines  x y
///   pressure <K>          then per sample: sample <time> <count>, then count lines
///   series <S>            then per series: <name> <count>, then count lines
///   end
///
/// write_checkpoint writes it durably and atomically (segwave/core/atomic_file.hpp): a
/// checkpoint file is the complete previous one or the complete new one, also when the
/// process is killed or the disk fills during the write. read_checkpoint checks every
/// line: counts are integers that the rest of the file can hold, reals are finite, the
/// step is >= 0; a problem is an InputError naming file:line.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "segwave/coupling/flow_surface.hpp"
#include "segwave/coupling/free_surface.hpp"
#include "segwave/grid/coordinates.hpp"

namespace segwave::coupling {

struct Checkpoint {
  /// Names the inputs the checkpoint belongs to (letters, digits, '-', '_'); empty: none.
  std::string case_id;
  FreeSurfaceState state;
  /// The grid the next step starts from (empty: none recorded).
  grid::Coordinates grid;
  /// PressureForces' history (PressureForces::history()).
  std::vector<PressureForces::Sample> pressure;
  /// The runner's records, by name (names: letters, digits, '_').
  std::map<std::string, std::vector<double>> series;
};

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace segwave::coupling
