#pragma once
/// Atomic file output: a file is either its previous content or its complete new content,
/// never a truncated mixture, whatever happens to the process or the disk.
///
/// AtomicFile writes to a temporary file in the target's directory (same file system, so
/// the final rename is atomic), and commit() flushes, checks every write, optionally
/// fsyncs, closes (checked), then renames the temporary over the target. Any failure --
/// cannot create, disk full, read-only file system, a target that is a directory -- throws
/// segwave::Error naming the file and the system's reason (errno text), removes the
/// temporary and leaves the previous file as it was. Destroying an AtomicFile that was not
/// committed (an exception while writing) removes the temporary.
///
///   AtomicFile f(dir / "grid.xyz");
///   f.stream() << ...;
///   f.commit();
///
/// or, for a whole file at once:
///
///   write_file_atomically(dir / "restart.sgw", [&](std::ostream& out) { out << ...; },
///                         Durability::Durable);
///
/// One AtomicFile is used by one thread; distinct targets may be written concurrently.
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>

namespace segwave {

/// How far a committed file is protected.
enum class Durability {
  /// Rename only: survives a killed process (the kernel has the data), not a power loss.
  Atomic,
  /// fsync of the file before the rename and of its directory after it: survives a power
  /// loss too. For files a run resumes from (restart files, checkpoints).
  Durable,
};

class AtomicFile {
 public:
  /// Creates the temporary file next to `target` (exclusively, never following a link).
  /// Throws segwave::Error if it cannot be created (missing or read-only directory, ...).
  explicit AtomicFile(std::filesystem::path target, Durability durability = Durability::Atomic);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The stream to write the content to (binary: no newline translation). A failed write
  /// sets badbit; the reason is reported by commit().
  std::ostream& stream();
  /// Flush, check, (fsync), close, check, rename over the target. Throws segwave::Error on
  /// any failure; the target then keeps its previous content. Call once.
  void commit();

  const std::filesystem::path& target() const { return target_; }
  /// The temporary file's path (exists until commit() or destruction).
  const std::filesystem::path& temporary() const { return temporary_; }

 private:
  class Buffer;
  void discard() noexcept;

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  Durability durability_;
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
  bool done_ = false;
};

/// Writes a whole file through AtomicFile: `write` fills the stream, then it is committed.
/// An exception from `write` propagates and leaves the previous file intact.
void write_file_atomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write,
                           Durability durability = Durability::Atomic);

/// Removes the temporaries that AtomicFile objects of a killed process left in `dir` (not
/// its subdirectories); returns how many. For a run that resumes in its output directory.
int remove_temporaries(const std::filesystem::path& dir);

/// fsync of an existing file written by other means (a stream that was flushed), so that
/// it is on disk before a checkpoint that refers to its size. Throws segwave::Error with
/// the system's reason.
void sync_file(const std::filesystem::path& file);

}  // namespace segwave
