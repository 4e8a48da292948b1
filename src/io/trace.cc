#include "io/trace.h"

#include <charconv>

namespace rfpt {
namespace {

// "m" → "mps", "mps2"; "rad" → "radps", "radps2"; "N m" → "Nm".
std::string Compact(const std::string& unit) {
  std::string out;
  for (char c : unit) {
    if (c != ' ') out += c;
  }
  return out;
}

}  // namespace

std::vector<std::string> TraceColumns(const PlantModel& plant) {
  std::vector<std::string> cols = {"t_s"};
  const auto axes = plant.axes();
  auto group = [&](const std::string& prefix, auto unit_of) {
    for (size_t i = 0; i < axes.size(); ++i) {
      cols.push_back(prefix + std::to_string(i + 1) + "_" + unit_of(axes[i]));
    }
  };
  auto pos = [](const AxisInfo& a) { return Compact(a.unit); };
  auto vel = [](const AxisInfo& a) { return Compact(a.unit) + "ps"; };
  auto acc = [](const AxisInfo& a) { return Compact(a.unit) + "ps2"; };
  auto force = [](const AxisInfo& a) { return Compact(a.force_unit); };
  group("qN", pos);
  group("qdN", vel);
  group("q", pos);
  group("qd", vel);
  group("e", pos);
  group("rd", acc);
  group("r", acc);
  group("qdd", acc);
  group("F", force);
  group("Fd", force);
  // What the controller saw (method §9's sensor model; the truth without
  // one) and what the engine got (the actuator model's output).
  group("qm", pos);
  group("qdm", vel);
  group("qddm", acc);
  group("Fa", force);
  for (const ParameterInfo& p : plant.parameters()) {
    cols.push_back("theta_" + p.symbol);
  }
  return cols;
}

TraceWriter::TraceWriter(const std::filesystem::path& path,
                         const PlantModel& plant)
    : file_(path) {
  const std::vector<std::string> cols = TraceColumns(plant);
  std::string header;
  for (const std::string& c : cols) header += (header.empty() ? "" : ",") + c;
  header += "\n";
  file_.Write(header);
  buffer_.resize(cols.size() * 32);  // shortest round-trip doubles, with commas
}

void TraceWriter::Write(const CycleSample& row) {
  char* p = buffer_.data();
  char* const end = buffer_.data() + buffer_.size();
  auto put = [&](double v) {
    if (p != buffer_.data()) *p++ = ',';
    p = std::to_chars(p, end, v).ptr;
  };
  auto put_all = [&](const AxisVector& v) {
    for (int i = 0; i < v.size(); ++i) put(v(i));
  };
  put(row.t);
  put_all(row.observed->q_nominal);
  put_all(row.observed->qd_nominal);
  put_all(*row.q);
  put_all(*row.qd);
  put_all(*row.e);
  put_all(row.record->r_desired);
  put_all(row.record->r);
  put_all(*row.qdd_realised);
  put_all(row.record->force);
  put_all(*row.disturbance);
  put_all(row.observed->q);
  put_all(row.observed->qd);
  put_all(row.observed->qdd_prev);
  put_all(*row.applied);
  for (double v : row.theta_hat) put(v);
  *p++ = '\n';
  file_.Write(std::string_view(buffer_.data(),
                               static_cast<size_t>(p - buffer_.data())));
}

}  // namespace rfpt
