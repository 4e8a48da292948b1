// Atomic file output: write to a temporary name in the target's folder, rename
// on success.
#pragma once

#include <filesystem>

namespace rfpt::render {

class TempOutput {
 public:
  // Creates an empty temporary file next to `out`, so an unwritable folder
  // fails here, before any work. Throws RenderError("cannot write OUT:
  // reason").
  explicit TempOutput(const std::filesystem::path& out);
  // Removes the temporary file unless Commit() succeeded.
  ~TempOutput();
  TempOutput(const TempOutput&) = delete;
  TempOutput& operator=(const TempOutput&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& out_path() const { return out_; }

  // Renames the temporary file onto `out` (replacing it). Throws RenderError.
  void Commit();

 private:
  std::filesystem::path out_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

}  // namespace rfpt::render
