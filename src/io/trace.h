// The decimated trace of an episode as CSV: a header line with SI units in the
// column names, per plant (q1…qN, its Θ's symbols), then one row per sample;
// or as HDF5 (io/hdf5_trace.h), the same columns as one table.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.h"
#include "plant/plant.h"
#include "sim/cycle_sink.h"
#include "sim/scenario.h"

namespace rfpt {

// The trace's columns for `plant` by quantity, in row order: "t" (t_s), one
// group per quantity of every axis ("qN": qN1_m, qN2_m; "qd", "e", "F", …)
// and "theta" (one column per entry of Θ). Tools read them from `describe
// --json` instead of rebuilding the names.
struct TraceColumnGroup {
  std::string name;
  std::vector<std::string> columns;
  std::vector<std::string> units;  // each column's SI unit ("m/s", "N s/m")
};
std::vector<TraceColumnGroup> TraceColumnGroups(const PlantModel& plant);
// The groups' columns in row order: t_s, qN1_m, …, theta_lambda2 for the
// paper's plant.
std::vector<std::string> TraceColumns(const PlantModel& plant);

// The trace's units, one per column of TraceColumns().
std::vector<std::string> TraceUnits(const PlantModel& plant);

// The file a run folder's trace goes to: "trace.csv", "trace.h5" (empty for
// none).
std::string TraceFileName(TraceFormat format);

// A trace being written: a sink the episode writes rows to, then Close()
// (errors such as a full disk surface here) and Commit() (the file gets its
// name; until then nothing appears under it).
class TraceFile : public CycleSink {
 public:
  virtual void Close() = 0;
  virtual void Commit() = 0;
};

// Opens the trace of `format` in `dir` (nullptr for none).
std::unique_ptr<TraceFile> OpenTrace(TraceFormat format,
                                     const std::filesystem::path& dir,
                                     const PlantModel& plant);

// One sample's values in TraceColumns' order, the numbers TraceWriter writes
// as text; `out` has one entry per column (else std::logic_error).
void TraceRow(const CycleSample& row, std::span<double> out);

class TraceWriter final : public TraceFile {
 public:
  // Writes to `path` atomically: nothing appears under that name until
  // Commit().
  TraceWriter(const std::filesystem::path& path, const PlantModel& plant);
  void Write(const CycleSample& row) override;
  // Close() ends writing (errors such as a full disk surface here); Commit()
  // gives the file its name.
  void Close() override { file_.Close(); }
  void Commit() override { file_.Commit(); }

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
