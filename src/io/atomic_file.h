// A file written under a temporary name in its final folder and renamed into
// place only by Commit(), so an interrupted or failed run never leaves a half
// file that looks complete.
#pragma once

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace rfpt {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicFile {
 public:
  // Opens "<path>.tmp-<pid>-<n>" for writing; throws OutputError naming the
  // path.
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void Write(std::string_view text);
  // Flushes and closes the temporary file (throws OutputError when a write
  // failed, e.g. a full disk); the final name does not appear yet.
  void Close();
  // Close() if still open, then renames onto the final path; throws
  // OutputError on failure.
  void Commit();

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path temp_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
  bool committed_ = false;
};

// Writes `text` to `path` atomically.
void WriteFileAtomically(const std::filesystem::path& path,
                         std::string_view text);

// Creates `dir` (and parents) and checks that a file can be created in it;
// throws OutputError "cannot write to DIR: reason" otherwise. Called before any
// work so bad --out fails fast.
void EnsureWritableDirectory(const std::filesystem::path& dir);

// An exclusive lock (flock) on an output folder for the lifetime of the
// object, so two commands never write into one folder at once: the second
// throws OutputError "DIR is being written by another rfptbench". Nothing is
// created in the folder; the lock goes with the process.
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::filesystem::path& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace rfpt
