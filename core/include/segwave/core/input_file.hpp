#pragma once
/// Opening input files with a clear error for every way it can fail: a missing file, a
/// directory, something that is not a regular file (a FIFO or a device would block or
/// never end), no permission. The messages name the file and what it was read as.
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace segwave {

/// Opens `file` for reading (binary). `what` names its role in messages ("deck",
/// "restart file"). Throws InputError:
///   "case/deck.inp: cannot read the deck: No such file or directory"
///   "case: is a directory, not a deck"
std::ifstream open_input_file(const std::filesystem::path& file, std::string_view what);

/// The whole content of an input file, checked as open_input_file() does; a read error is
/// an InputError too.
std::string read_input_file(const std::filesystem::path& file, std::string_view what);

}  // namespace segwave
