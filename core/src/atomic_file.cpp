#include "segwave/core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <streambuf>
#include <string>
#include <system_error>
#include <vector>

#include "segwave/core/error.hpp"

namespace segwave {
namespace {

std::string reason(int error) { return std::generic_category().message(error); }

// Unique within the process (the pid makes it unique between processes).
std::filesystem::path temporary_name(const std::filesystem::path& target) {
  static std::atomic<unsigned long> counter{0};
  std::string name = ".";
  name.append(target.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
  name.append("-").append(std::to_string(counter.fetch_add(1)));
  return target.parent_path() / name;
}

// fsync of the directory holding `file`, so that the rename itself is on disk. File
// systems that cannot sync a directory say EINVAL; that is not a failure of the write.
int sync_directory(const std::filesystem::path& file) {
  const std::filesystem::path dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return errno;
  int error = 0;
  if (::fsync(fd) != 0 && errno != EINVAL) error = errno;
  ::close(fd);
  return error;
}

}  // namespace

// A stream buffer over a file descriptor that remembers the first failed write's errno.
class AtomicFile::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : fd_(fd), data_(64 * 1024) { setp(data_.data(), data_.data() + data_.size()); }
  ~Buffer() override { close(); }

  int fd() const { return fd_; }
  int error() const { return error_; }
  /// Writes out what is buffered; false (and error() set) on failure.
  bool drain() {
    if (error_ != 0) return false;
    const char* p = pbase();
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    setp(data_.data(), data_.data() + data_.size());
    return true;
  }
  /// Closes the descriptor; returns 0 or the errno of a failed close.
  int close() {
    if (fd_ < 0) return 0;
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc == 0 ? 0 : errno;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  int fd_;
  std::vector<char> data_;
  int error_ = 0;
};

AtomicFile::AtomicFile(std::filesystem::path target, Durability durability)
    : target_(std::move(target)), temporary_(temporary_name(target_)), durability_(durability) {
  const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0)
    throw Error("cannot write " + target_.string() + ": cannot create " + temporary_.string() + ": " + reason(errno));
  buffer_ = std::make_unique<Buffer>(fd);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
}

AtomicFile::~AtomicFile() { discard(); }

std::ostream& AtomicFile::stream() { return *stream_; }

void AtomicFile::discard() noexcept {
  if (done_) return;
  done_ = true;
  buffer_->close();
  ::unlink(temporary_.c_str());
}

void AtomicFile::commit() {
  SEGWAVE_REQUIRE(!done_, "AtomicFile::commit: " << target_.string() << " was already committed or discarded");
  auto fail = [this](const std::string& what, int error) {
    discard();
    throw Error("cannot write " + target_.string() + ": " + what + reason(error));
  };
  stream_->flush();
  if (!buffer_->drain() || buffer_->error() != 0) fail("", buffer_->error());
  if (!stream_->good()) fail("", EIO);  // a formatting failure without a system error
  if (durability_ == Durability::Durable && ::fsync(buffer_->fd()) != 0) fail("fsync: ", errno);
  if (const int error = buffer_->close(); error != 0) fail("close: ", error);
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) fail("rename: ", errno);
  done_ = true;  // the temporary is the target now
  if (durability_ == Durability::Durable)
    if (const int error = sync_directory(target_); error != 0)
      throw Error("cannot write " + target_.string() + ": fsync of its directory: " + reason(error));
}

void write_file_atomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write,
                           Durability durability) {
  AtomicFile file(target, durability);
  write(file.stream());
  file.commit();
}

int remove_temporaries(const std::filesystem::path& dir) {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    // ".<target>.tmp-<pid>-<counter>", as temporary_name() makes them
    const std::size_t tmp = name.rfind(".tmp-");
    if (name.size() < 2 || name[0] != '.' || tmp == std::string::npos || tmp == 0) continue;
    const std::string tail = name.substr(tmp + 5);
    const std::size_t dash = tail.find('-');
    const auto digits = [](const std::string& t) {
      return !t.empty() && t.find_first_not_of("0123456789") == std::string::npos;
    };
    if (dash == std::string::npos || !digits(tail.substr(0, dash)) || !digits(tail.substr(dash + 1))) continue;
    std::error_code remove_error;
    if (entry.is_regular_file(remove_error) && std::filesystem::remove(entry.path(), remove_error)) ++removed;
  }
  return removed;
}

void sync_file(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error("cannot sync " + file.string() + ": " + reason(errno));
  const int error = ::fsync(fd) != 0 ? errno : 0;
  ::close(fd);
  if (error != 0) throw Error("cannot sync " + file.string() + ": " + reason(error));
}

}  // namespace segwave
