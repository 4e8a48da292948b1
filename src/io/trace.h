// The decimated trace of an episode as CSV: a header line with SI units in the
// column names, per plant (q1…qN, its Θ's symbols), then one row per sample.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "plant/plant.h"
#include "sim/cycle_sink.h"

namespace rfpt {

// The trace's columns for `plant` by quantity, in row order: "t" (t_s), one
// group per quantity of every axis ("qN": qN1_m, qN2_m; "qd", "e", "F", …)
// and "theta" (one column per entry of Θ). Tools read them from `describe
// --json` instead of rebuilding the names.
struct TraceColumnGroup {
  std::string name;
  std::vector<std::string> columns;
};
std::vector<TraceColumnGroup> TraceColumnGroups(const PlantModel& plant);
// The groups' columns in row order: t_s, qN1_m, …, theta_lambda2 for the
// paper's plant.
std::vector<std::string> TraceColumns(const PlantModel& plant);

// One sample's values in TraceColumns' order, the numbers TraceWriter writes
// as text; `out` has one entry per column (else std::logic_error).
void TraceRow(const CycleSample& row, std::span<double> out);

class TraceWriter final : public CycleSink {
 public:
  // Writes to `path` atomically: nothing appears under that name until
  // Commit().
  TraceWriter(const std::filesystem::path& path, const PlantModel& plant);
  void Write(const CycleSample& row) override;
  // Close() ends writing (errors such as a full disk surface here); Commit()
  // gives the file its name.
  void Close() { file_.Close(); }
  void Commit() { file_.Commit(); }

 private:
  AtomicFile file_;
  std::vector<char> buffer_;  // one row, sized once
  // Each Θ̂ entry's value and text in the last row (length 0: none yet).
  struct PreviousText {
    uint64_t bits = 0;
    int length = 0;
    std::array<char, 32> text{};
  };
  std::vector<PreviousText> theta_text_;  // sized once
};

}  // namespace rfpt
