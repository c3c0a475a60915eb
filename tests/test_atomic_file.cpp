// Atomic file output: a file is its previous content or its complete new content; a failed
// write (full disk, read-only directory, target a directory) is an error naming the file and
// the reason, and leaves neither a truncated file nor a temporary behind.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "grid_fixtures.hpp"
#include "mount_namespace.hpp"
#include "segwave/core/atomic_file.hpp"
#include "segwave/core/error.hpp"
#include "segwave/grid/coordinates.hpp"
#include "segwave/grid/linking.hpp"
#include "segwave/grid/restart.hpp"

using namespace segwave;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(SEGWAVE_BINARY_DIR) / "test_output" / ("atomic_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The message of the segwave::Error `write` throws ("" if it throws none).
std::string error_of(const std::function<void()>& write) {
  try {
    write();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Checks collected in a child process, reported to the parent as text ("" = all passed).
struct Report {
  std::ostringstream text;
  void check(bool ok, const std::string& what) {
    if (!ok) text << what << "\n";
  }
};

// Writes a good file, then lets `fail` write the same file where the write must fail;
// checks the error names the file and `reason`, the good file is intact and nothing else
// is left in the directory.
void check_failed_write(Report& r, const fs::path& dir, const std::string& reason,
                        const std::function<void(const fs::path&)>& fail) {
  const fs::path file = dir / "result.txt";
  const std::string good(1000, 'g');
  write_file_atomically(file, [&](std::ostream& out) { out << good; });
  const std::string e = error_of([&] { fail(file); });
  r.check(e.find(file.string()) != std::string::npos, "error does not name the file: '" + e + "'");
  r.check(e.find(reason) != std::string::npos, "error does not say '" + reason + "': '" + e + "'");
  r.check(slurp(file) == good, "the previous file did not survive (" + std::to_string(slurp(file).size()) + " bytes)");
  const auto names = listing(dir);
  r.check(names == std::vector<std::string>{"result.txt"}, "left behind: " + std::to_string(names.size()) + " files");
}

// Runs body in a child process. With `mount_options`, the child has a private mount
// namespace (root, or an unprivileged user namespace) with a tmpfs mounted on dir; if that
// cannot be set up the child reports "no tmpfs: ..." and the caller chooses a fallback.
std::string in_child(const fs::path& dir, const std::string& mount_options, const std::function<void(Report&)>& body) {
  int fds[2];
  if (::pipe(fds) != 0) return "pipe failed";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    Report r;
    std::string setup;
    if (!mount_options.empty()) {
      const bool ok = segwave::test::enter_private_mount_namespace() &&
                      ::mount("tmpfs", dir.c_str(), "tmpfs", 0, mount_options.c_str()) == 0;
      if (!ok) setup = std::string("no tmpfs: ") + std::strerror(errno);
    }
    if (setup.empty()) {
      try {
        body(r);
      } catch (const std::exception& e) {
        r.text << "exception: " << e.what() << "\n";
      }
    }
    const std::string text = setup.empty() ? r.text.str() : setup;
    [[maybe_unused]] const ssize_t n = ::write(fds[1], text.data(), text.size());
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) text += "child did not exit normally";
  return text;
}

void write_megabyte(const fs::path& file, Durability d) {
  write_file_atomically(
      file, [](std::ostream& out) { out << std::string(1 << 20, 'x'); }, d);
}

}  // namespace

TEST(AtomicFile, WritesThenReplacesLeavingOnlyTheTarget) {
  const fs::path dir = fresh_dir("replace");
  const fs::path file = dir / "a.txt";
  write_file_atomically(file, [](std::ostream& out) { out << "first\n"; });
  EXPECT_EQ(slurp(file), "first\n");
  // Larger than the stream's buffer, durable.
  const std::string big(200000, 'b');
  write_file_atomically(
      file, [&](std::ostream& out) { out << big; }, Durability::Durable);
  EXPECT_EQ(slurp(file), big);
  EXPECT_EQ(listing(dir), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, TheTargetKeepsItsOldContentUntilCommit) {
  const fs::path dir = fresh_dir("commit");
  const fs::path file = dir / "a.txt";
  write_file_atomically(file, [](std::ostream& out) { out << "old"; });
  AtomicFile f(file);
  f.stream() << std::string(100000, 'n');
  EXPECT_EQ(slurp(file), "old");
  EXPECT_TRUE(fs::exists(f.temporary()));
  EXPECT_EQ(f.temporary().parent_path(), dir);
  f.commit();
  EXPECT_EQ(slurp(file).size(), 100000u);
  EXPECT_FALSE(fs::exists(f.temporary()));
}

TEST(AtomicFile, AnExceptionWhileWritingLeavesThePreviousFile) {
  Report r;
  check_failed_write(r, fresh_dir("throw"), "formatting failed", [](const fs::path& file) {
    write_file_atomically(file, [&file](std::ostream& out) {
      out << std::string(100000, 'p');  // partly written to the temporary already
      throw Error(file.string() + ": formatting failed");
    });
  });
  EXPECT_EQ(r.text.str(), "");
}

TEST(AtomicFile, AnUncommittedFileIsDiscarded) {
  Report r;
  check_failed_write(r, fresh_dir("discard"), "nothing committed", [](const fs::path& file) {
    {
      AtomicFile f(file);
      f.stream() << "half";
    }
    throw Error(file.string() + ": nothing committed");
  });
  EXPECT_EQ(r.text.str(), "");
}

TEST(AtomicFile, ATargetThatIsADirectoryIsAnErrorAndLeavesNoTemporary) {
  const fs::path dir = fresh_dir("isdir");
  fs::create_directories(dir / "out.txt");
  const std::string e = error_of([&] { write_file_atomically(dir / "out.txt", [](std::ostream& out) { out << 1; }); });
  EXPECT_NE(e.find((dir / "out.txt").string()), std::string::npos) << e;
  EXPECT_NE(e.find("Is a directory"), std::string::npos) << e;
  EXPECT_EQ(listing(dir), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, AMissingDirectoryIsAnError) {
  const fs::path file = fresh_dir("missing") / "no" / "such" / "dir" / "f.txt";
  const std::string e = error_of([&] { write_file_atomically(file, [](std::ostream& out) { out << 1; }); });
  EXPECT_NE(e.find(file.string()), std::string::npos) << e;
  EXPECT_NE(e.find("No such file or directory"), std::string::npos) << e;
}

// A full disk: a 64 KiB tmpfs (in a private mount namespace of a child process). Where no
// tmpfs can be mounted, a file-size limit (RLIMIT_FSIZE) makes the same write fail (EFBIG).
TEST(AtomicFile, AFullDiskIsAnErrorAndThePreviousFileSurvives) {
  const fs::path dir = fresh_dir("full");
  auto body = [&](const std::string& reason) {
    return [&dir, reason](Report& r) {
      const fs::path restart = dir / "restart.sgw";
      for (Durability d : {Durability::Atomic, Durability::Durable})
        check_failed_write(r, dir, reason, [d](const fs::path& file) { write_megabyte(file, d); });
      // The same through a grid writer: restart.sgw keeps the last good restart file.
      auto write = [&](int n) {
        const auto spec = segwave::test::partition(n, n,
                                                   [](int i, int j) {
                                                     return grid::Point{0.1 * i, 0.1 * j};
                                                   },
                                                   {{0, n - 1, 0, n - 1, 0}})
                              .spec;
        const auto linking = grid::Linking::build(spec);
        grid::write_restart(restart, spec, linking, grid::initial_coordinates(spec, linking));
      };
      write(9);
      const std::string before = slurp(restart);
      const std::string e = error_of([&] { write(120); });  // about 600 kB
      r.check(e.find(restart.string()) != std::string::npos && e.find(reason) != std::string::npos,
              "restart error: '" + e + "'");
      r.check(slurp(restart) == before, "restart.sgw did not survive");
    };
  };
  std::string report = in_child(dir, "size=64k", body("No space left on device"));
  RecordProperty("full_disk", report.rfind("no tmpfs", 0) == 0 ? "RLIMIT_FSIZE" : "tmpfs");
  if (report.rfind("no tmpfs", 0) == 0) {
    report = in_child(dir, "", [&](Report& r) {
      ::signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{64 * 1024, 64 * 1024};
      ::setrlimit(RLIMIT_FSIZE, &limit);
      body("File too large")(r);
    });
  }
  EXPECT_EQ(report, "");
}

// A read-only directory: the tmpfs remounted read-only; without mounts (not root), a
// directory without write permission.
TEST(AtomicFile, AReadOnlyDirectoryIsAnErrorAndThePreviousFileSurvives) {
  const fs::path dir = fresh_dir("readonly");
  std::string report = in_child(dir, "size=1m", [&](Report& r) {
    check_failed_write(r, dir, "Read-only file system", [&dir](const fs::path& file) {
      if (::mount("tmpfs", dir.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr) != 0)
        throw std::runtime_error(std::string("remount: ") + std::strerror(errno));
      write_megabyte(file, Durability::Durable);
    });
  });
  RecordProperty("read_only", report.rfind("no tmpfs", 0) == 0 ? "permissions" : "tmpfs");
  if (report.rfind("no tmpfs", 0) == 0 && ::getuid() != 0) {
    Report r;
    check_failed_write(r, dir, "Permission denied", [&dir](const fs::path& file) {
      fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
      write_megabyte(file, Durability::Durable);
    });
    fs::permissions(dir, fs::perms::owner_all);
    report = r.text.str();
  }
  EXPECT_EQ(report, "");
}
