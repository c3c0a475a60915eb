#include "segwave/core/input_file.hpp"

#include <cerrno>
#include <sstream>
#include <system_error>

#include "segwave/core/error.hpp"

namespace segwave {

std::ifstream open_input_file(const std::filesystem::path& file, std::string_view what) {
  namespace fs = std::filesystem;
  const std::string name = file.string();
  auto fail = [&](const std::string& message) -> std::ifstream { throw InputError(name, {name + ": " + message}); };
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st))
    return fail("cannot read the " + std::string(what) + ": " +
                (ec ? ec.message() : std::generic_category().message(ENOENT)));
  if (fs::is_directory(st)) return fail("is a directory, not a " + std::string(what));
  if (!fs::is_regular_file(st)) return fail("is not a regular file, so not a " + std::string(what));
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in)
    return fail("cannot read the " + std::string(what) + ": " +
                std::generic_category().message(errno != 0 ? errno : EACCES));
  return in;
}

std::string read_input_file(const std::filesystem::path& file, std::string_view what) {
  std::ifstream in = open_input_file(file, what);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file.string(), {file.string() + ": reading the " + std::string(what) + " failed"});
  return text.str();
}

}  // namespace segwave
