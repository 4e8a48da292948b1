#include "io/atomic_file.h"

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
  if (file_ != nullptr) {
    std::fclose(file_);
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void AtomicFile::Write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size())
    failed_ = true;
}

void AtomicFile::Commit() {
  const bool flushed = std::fflush(file_) == 0 && !failed_;
  const std::string reason = flushed ? "" : Reason();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  std::error_code ec;
  if (!flushed || !closed) {
    std::filesystem::remove(temp_, ec);
    throw OutputError("cannot write " + path_.string() + ": " +
                      (reason.empty() ? "write failed" : reason));
  }
  std::filesystem::rename(temp_, path_, ec);
  if (ec) {
    std::filesystem::remove(temp_, ec);
    throw OutputError("cannot rename into " + path_.string() + ": " +
                      ec.message());
  }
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

}  // namespace rfpt
