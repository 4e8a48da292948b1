// Files written under a temporary name and renamed into place; output folder
// checks and locks.
#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

namespace rfpt {
namespace {

std::atomic<long> g_temp_counter{0};

std::string Reason() { return std::strerror(errno); }

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
  temp_ = path_;
  temp_ += ".tmp-" + std::to_string(::getpid()) + "-" +
           std::to_string(g_temp_counter++);
  file_ = std::fopen(temp_.c_str(), "wb");
  if (file_ == nullptr)
    throw OutputError("cannot write " + path_.string() + ": " + Reason());
  static constexpr size_t kBuffer = 1 << 16;
  std::setvbuf(file_, nullptr, _IOFBF, kBuffer);
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void AtomicFile::Write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size())
    failed_ = true;
}

void AtomicFile::Close() {
  if (file_ == nullptr) return;
  const bool flushed = std::fflush(file_) == 0 && !failed_;
  const std::string reason = flushed ? "" : Reason();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) {
    failed_ = true;
    throw OutputError("cannot write " + path_.string() + ": " +
                      (reason.empty() ? "write failed" : reason));
  }
}

void AtomicFile::Commit() {
  Close();
  if (failed_) {
    throw OutputError("cannot write " + path_.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) {
    throw OutputError("cannot rename into " + path_.string() + ": " +
                      ec.message());
  }
  committed_ = true;
}

void WriteFileAtomically(const std::filesystem::path& path,
                         std::string_view text) {
  AtomicFile f(path);
  f.Write(text);
  f.Commit();
}

void EnsureWritableDirectory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw OutputError("cannot write to " + dir.string() + ": " + ec.message());
  if (!std::filesystem::is_directory(dir, ec)) {
    throw OutputError("cannot write to " + dir.string() + ": not a directory");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw OutputError("cannot write to " + dir.string() + ": " + Reason());
  }
}

DirectoryLock::DirectoryLock(const std::filesystem::path& dir) {
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0)
    throw OutputError("cannot write to " + dir.string() + ": " + Reason());
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const bool busy = errno == EWOULDBLOCK;
    const std::string reason = Reason();
    ::close(fd_);
    fd_ = -1;
    throw OutputError(busy ? dir.string() +
                                 " is being written by another rfptbench "
                                 "(wait for it or choose another --out)"
                           : "cannot lock " + dir.string() + ": " + reason);
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace rfpt
