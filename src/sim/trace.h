// The decimated trace of an episode as CSV: a header line with SI units in the
// column names, per plant (q1…qN, its Θ's symbols), then one row per sample.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "control/controller.h"
#include "plant/plant.h"
#include "sim/atomic_file.h"
#include "sim/trajectory.h"

namespace rfpt {

// One trace row: cycle n as the controller saw and produced it, plus the
// realised q̈_n.
struct TraceRow {
  double t;
  const NominalState* nominal;
  const AxisVector* q;
  const AxisVector* qd;
  const AxisVector* qdd_realised;
  const CycleRecord* record;
  const AxisVector* disturbance;
  std::span<const double> theta_hat;
};

// The trace's column names for `plant`, in row order: t_s, qN1_m, …,
// theta_lambda2 for the paper's plant.
std::vector<std::string> TraceColumns(const PlantModel& plant);

class TraceWriter {
 public:
  // Writes to `path` atomically: nothing appears under that name until
  // Commit().
  TraceWriter(const std::filesystem::path& path, const PlantModel& plant);
  void Write(const TraceRow& row);
  void Commit() { file_.Commit(); }

 private:
  AtomicFile file_;
  std::vector<char> buffer_;  // one row, sized once
};

}  // namespace rfpt
