// The decimated trace of an episode as CSV.
#include "io/trace.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "io/hdf5_trace.h"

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

std::vector<TraceColumnGroup> TraceColumnGroups(const PlantModel& plant) {
  std::vector<TraceColumnGroup> groups = {{"t", {"t_s"}, {"s"}}};
  const auto axes = plant.axes();
  // A unit kind: its compact form in the column's name and its SI text.
  struct Unit {
    std::string (*compact)(const AxisInfo&);
    std::string (*si)(const AxisInfo&);
  };
  auto group = [&](const std::string& prefix, const Unit& unit) {
    TraceColumnGroup& g = groups.emplace_back(TraceColumnGroup{prefix, {}, {}});
    for (size_t i = 0; i < axes.size(); ++i) {
      g.columns.push_back(prefix + std::to_string(i + 1) + "_" +
                          unit.compact(axes[i]));
      g.units.push_back(unit.si(axes[i]));
    }
  };
  const Unit pos{[](const AxisInfo& a) { return Compact(a.unit); },
                 [](const AxisInfo& a) { return a.unit; }};
  const Unit vel{[](const AxisInfo& a) { return Compact(a.unit) + "ps"; },
                 [](const AxisInfo& a) { return a.unit + "/s"; }};
  const Unit acc{[](const AxisInfo& a) { return Compact(a.unit) + "ps2"; },
                 [](const AxisInfo& a) { return a.unit + "/s²"; }};
  const Unit force{[](const AxisInfo& a) { return Compact(a.force_unit); },
                   [](const AxisInfo& a) { return a.force_unit; }};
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
  TraceColumnGroup& theta =
      groups.emplace_back(TraceColumnGroup{"theta", {}, {}});
  for (const ParameterInfo& p : plant.parameters()) {
    theta.columns.push_back("theta_" + p.symbol);
    theta.units.push_back(p.unit);
  }
  return groups;
}

std::vector<std::string> TraceColumns(const PlantModel& plant) {
  std::vector<std::string> cols;
  for (const TraceColumnGroup& g : TraceColumnGroups(plant)) {
    cols.insert(cols.end(), g.columns.begin(), g.columns.end());
  }
  return cols;
}

std::vector<std::string> TraceUnits(const PlantModel& plant) {
  std::vector<std::string> units;
  for (const TraceColumnGroup& g : TraceColumnGroups(plant)) {
    units.insert(units.end(), g.units.begin(), g.units.end());
  }
  return units;
}

std::string TraceFileName(TraceFormat format) {
  switch (format) {
    case TraceFormat::kCsv:
      return "trace.csv";
    case TraceFormat::kHdf5:
      return "trace.h5";
    case TraceFormat::kNone:
      break;
  }
  return "";
}

std::unique_ptr<TraceFile> OpenTrace(TraceFormat format,
                                     const std::filesystem::path& dir,
                                     const PlantModel& plant) {
  switch (format) {
    case TraceFormat::kCsv:
      return std::make_unique<TraceWriter>(dir / TraceFileName(format), plant);
    case TraceFormat::kHdf5:
      return std::make_unique<Hdf5TraceWriter>(dir / TraceFileName(format),
                                               plant);
    case TraceFormat::kNone:
      break;
  }
  return nullptr;
}

void TraceRow(const CycleSample& row, std::span<double> out) {
  const size_t n = static_cast<size_t>(row.q->size());
  if (out.size() != 1 + 14 * n + row.theta_hat.size()) {
    throw std::logic_error("trace: a row of " + std::to_string(out.size()) +
                           " columns for " + std::to_string(n) + " axes and " +
                           std::to_string(row.theta_hat.size()) +
                           " parameters");
  }
  double* p = out.data();
  *p++ = row.t;
  for (const AxisVector* v :
       {&row.observed->q_nominal, &row.observed->qd_nominal, row.q, row.qd,
        row.e, &row.record->r_desired, &row.record->r, row.qdd_realised,
        &row.record->force, row.disturbance, &row.observed->q,
        &row.observed->qd, &row.observed->qdd_prev, row.applied}) {
    p = std::copy_n(v->data(), n, p);
  }
  std::copy(row.theta_hat.begin(), row.theta_hat.end(), p);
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
  theta_text_.resize(plant.parameters().size());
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
  // Without a sensor or actuator model the measured q, q̇ and the applied
  // force are the true q, q̇ and the commanded force, bit for bit: their text
  // is copied instead of formatted again (the shortest round-trip text is
  // most of a row's cost).
  struct Text {
    const char* begin;
    const char* end;
  };
  auto put_kept = [&](const AxisVector& v, std::array<Text, kMaxAxes>& kept) {
    for (int i = 0; i < v.size(); ++i) {
      const char* comma = p;  // never the row's first column
      put(v(i));
      kept[i] = {comma + 1, p};
    }
  };
  auto put_again = [&](const AxisVector& v, const AxisVector& like,
                       const std::array<Text, kMaxAxes>& kept) {
    for (int i = 0; i < v.size(); ++i) {
      if (std::bit_cast<uint64_t>(v(i)) != std::bit_cast<uint64_t>(like(i))) {
        put(v(i));
        continue;
      }
      *p++ = ',';
      p = std::copy(kept[i].begin, kept[i].end, p);
    }
  };
  std::array<Text, kMaxAxes> q_text, qd_text, force_text;
  put(row.t);
  put_all(row.observed->q_nominal);
  put_all(row.observed->qd_nominal);
  put_kept(*row.q, q_text);
  put_kept(*row.qd, qd_text);
  put_all(*row.e);
  put_all(row.record->r_desired);
  put_all(row.record->r);
  put_all(*row.qdd_realised);
  put_kept(row.record->force, force_text);
  put_all(*row.disturbance);
  put_again(row.observed->q, *row.q, q_text);
  put_again(row.observed->qd, *row.qd, qd_text);
  put_all(row.observed->qdd_prev);
  put_again(*row.applied, row.record->force, force_text);
  // Θ̂ of a controller that does not adapt repeats row after row: its text
  // too is kept from the last row and copied while the bits stay the same.
  if (row.theta_hat.size() != theta_text_.size()) {
    throw std::logic_error("trace: the controller's Θ̂ has " +
                           std::to_string(row.theta_hat.size()) +
                           " entries, the plant's header " +
                           std::to_string(theta_text_.size()));
  }
  for (size_t k = 0; k < row.theta_hat.size(); ++k) {
    const auto bits = std::bit_cast<uint64_t>(row.theta_hat[k]);
    PreviousText& previous = theta_text_[k];
    *p++ = ',';
    if (!(previous.length > 0 && previous.bits == bits)) {
      const char* text_end =
          std::to_chars(previous.text.data(),
                        previous.text.data() + previous.text.size(),
                        row.theta_hat[k])
              .ptr;
      previous.length = static_cast<int>(text_end - previous.text.data());
      previous.bits = bits;
    }
    p = std::copy_n(previous.text.data(), previous.length, p);
  }
  *p++ = '\n';
  file_.Write(std::string_view(buffer_.data(),
                               static_cast<size_t>(p - buffer_.data())));
}

}  // namespace rfpt
