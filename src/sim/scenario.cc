// A scenario's values and the rules on them (gains per controller, run length).
#include "sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/random.h"
#include "util/format.h"

namespace rfpt {

GainValues Scenario::GainsFor(std::string_view controller) const {
  static const GainOverrides kNone;
  const auto it = controller_gains.find(controller);
  return ResolveGains(ControllerNamed(controller), gains,
                      it == controller_gains.end() ? kNone : it->second);
}

ParamVector Scenario::InitialModel() const {
  if (initial_model_error == 0) return theta0;
  RandomStream noise(seed, replicate, "initial_model_error");
  ParamVector theta = theta0;
  const auto params = plant->parameters();
  for (long k = 0; k < theta.size(); ++k) {
    theta(k) *= 1.0 + initial_model_error * noise.Gaussian();
    if (params[static_cast<size_t>(k)].positive)
      theta(k) = std::max(theta(k), kMinModelMass);
  }
  return theta;
}

double Scenario::cycle_count() const {
  return std::round(duration / plant->timestep());
}

long Scenario::cycles() const {
  const double h = plant->timestep();
  const double n = cycle_count();
  if (!std::isfinite(n) || n > kMaxRepresentableCycles) {
    throw std::invalid_argument(
        "scenario " + name + ": duration " + Short(duration) +
        " s is too many cycles of h = " + Short(h) + " s to count");
  }
  if (n < 1) {
    throw std::invalid_argument(
        "scenario " + name + ": duration " + Short(duration) +
        " s is shorter than one control cycle (h = " + Short(h) + " s)");
  }
  return static_cast<long>(n);
}

double Scenario::TraceBytesEstimate() const {
  const double rows = cycle_count() / trace_every;
  // t, 14 groups of N columns and P parameters, about 18 characters each
  // (measured on rfpt-maidcr runs: 746 bytes a row on coupled_vdp, 1117 on
  // vdp_chain3).
  const double columns = 1.0 + 14.0 * plant->dof() + plant->num_params();
  return rows * columns * 18.0;
}

void CheckRunLength(const Scenario& s, long max_cycles) {
  const double n = s.cycle_count();
  if (!std::isfinite(n)) s.cycles();  // throws: beyond counting
  if (n > static_cast<double>(max_cycles)) {
    throw std::invalid_argument(
        "scenario " + s.name + ": " + Short(s.duration) + " s is " + Short(n) +
        " cycles of h = " + Short(s.plant->timestep()) +
        " s, more than the limit of " + Short(static_cast<double>(max_cycles)) +
        " (--max-cycles; its trace " + "would be about " +
        Short(s.TraceBytesEstimate() / 1e9) + " GB)");
  }
  s.cycles();  // N ≥ 1
}

void ShortenRun(Scenario& s, double duration, long max_cycles,
                const std::function<std::string()>& too_long) {
  if (duration > 0) {
    if (duration > s.duration * (1 + 1e-12))
      throw std::invalid_argument(too_long());
    s.duration = duration;
  }
  CheckRunLength(s, max_cycles);
}

Scenario BuiltinScenario(bool disturbed,
                         std::shared_ptr<const PlantModel> plant) {
  if (plant->type_name() != "coupled_vdp") {
    throw std::invalid_argument(
        "the built-in scenarios are for the coupled_vdp plant, not " +
        plant->type_name());
  }
  Scenario s;
  s.name = disturbed ? "disturbed" : "nominal";
  s.description =
      disturbed
          ? "method §3 trajectory with method §4's disturbance for 4 ≤ t < 8 s"
          : "method §3 trajectory, no disturbance";
  // q1N = sin t + 0.3 sin 2.3t,  q2N = 0.8 cos 1.7t + 0.2 sin 3.1t
  s.nominal.axis = {SineSum{{{1.0, 1.0, 0.0, false}, {0.3, 2.3, 0.0, false}}},
                    SineSum{{{0.8, 1.7, 0.0, true}, {0.2, 3.1, 0.0, false}}}};
  s.disturbance.enabled = disturbed;
  s.disturbance.start = 4.0;
  s.disturbance.end = 8.0;
  // Fd1 = 30 w sin 3t,  Fd2 = −40 w cos 2t
  s.disturbance.force = {SineSum{{{30.0, 3.0, 0.0, false}}},
                         SineSum{{{-40.0, 2.0, 0.0, true}}}};
  s.theta0 = plant->theta_initial();
  s.plant = std::move(plant);
  return s;
}

std::optional<TraceFormat> TraceFormatNamed(std::string_view name) {
  if (name == "csv") return TraceFormat::kCsv;
  if (name == "hdf5") return TraceFormat::kHdf5;
  if (name == "none") return TraceFormat::kNone;
  return std::nullopt;
}

std::string_view TraceFormatName(TraceFormat format) {
  switch (format) {
    case TraceFormat::kCsv:
      return "csv";
    case TraceFormat::kHdf5:
      return "hdf5";
    case TraceFormat::kNone:
      break;
  }
  return "none";
}

}  // namespace rfpt
