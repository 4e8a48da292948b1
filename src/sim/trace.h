// The decimated trace of an episode as CSV (header line, SI units in the column
// names).
#pragma once

#include <filesystem>
#include <memory>
#include <string_view>

#include "control/controller.h"
#include "sim/atomic_file.h"
#include "sim/trajectory.h"

namespace rfpt {

// One trace row: cycle n as the controller saw and produced it, plus the
// realised q̈_n.
struct TraceRow {
  double t;
  const NominalState* nominal;
  Vec2 q, qd, qdd_realised;
  const CycleRecord* record;
  Vec2 disturbance;
  const Theta* theta_hat;
};

// The header line (without newline): t_s, qN1_m, …, theta_lambda2.
std::string_view TraceHeader();

class TraceWriter {
 public:
  // Writes to `path` atomically: nothing appears under that name until
  // Commit().
  explicit TraceWriter(const std::filesystem::path& path);
  void Write(const TraceRow& row);
  void Commit() { file_.Commit(); }

 private:
  AtomicFile file_;
};

}  // namespace rfpt
