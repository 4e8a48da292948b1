// A video written under a temporary name and renamed into place when complete.
#include "render/temp_output.h"

#include <fcntl.h>
#include <limits.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "render/render_error.h"

namespace rfpt::render {
namespace {

[[noreturn]] void CannotWrite(const std::filesystem::path& out,
                              const std::string& why) {
  throw RenderError("cannot write " + out.string() + ": " + why);
}

}  // namespace

TempOutput::TempOutput(const std::filesystem::path& out) : out_(out) {
  std::error_code ec;
  if (out.filename().empty()) CannotWrite(out, "not a file name");
  if (std::filesystem::is_directory(out, ec))
    CannotWrite(out, "is a directory");
  const std::filesystem::path dir =
      out.has_parent_path() ? out.parent_path() : ".";

  // Hidden, unique per process and call; O_EXCL never touches someone else's
  // file, and open() (unlike mkstemp) applies the umask, so the final file gets
  // normal permissions.
  static std::atomic<unsigned> counter{0};
  const std::string filename = out.filename().string();
  if (filename.size() > NAME_MAX) {
    CannotWrite(out,
                "file name longer than " + std::to_string(NAME_MAX) + " bytes");
  }
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string suffix = "." + std::to_string(getpid()) + "." +
                               std::to_string(counter++) + ".part";
    // Shortened when needed, so a long (valid) name still gets a temp file.
    const std::string name =
        "." + filename.substr(0, NAME_MAX - 1 - suffix.size()) + suffix;
    const std::filesystem::path candidate = dir / name;
    const int fd =
        open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      close(fd);
      temp_ = candidate;
      return;
    }
    if (errno != EEXIST) CannotWrite(out, std::strerror(errno));
  }
  CannotWrite(out, "no free temporary file name");
}

TempOutput::~TempOutput() {
  if (!committed_ && !temp_.empty()) {
    std::error_code ec;  // best effort: a destructor has no one to tell
    std::filesystem::remove(temp_, ec);
  }
}

void TempOutput::Commit() {
  std::error_code ec;
  std::filesystem::rename(temp_, out_, ec);
  if (ec) CannotWrite(out_, ec.message());
  committed_ = true;
}

}  // namespace rfpt::render
