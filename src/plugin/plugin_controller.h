// A plug-in's controller (method §12) behind the Controller interface: the
// rfpt_plant_view it is created with, the observation and output arrays it
// computes on, and the record the metrics and the trace read. Every buffer is
// allocated when the controller is built; a cycle allocates nothing.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "control/controller.h"
#include "control/plant_equations.h"
#include "rfptbench/plugin.h"

namespace rfpt {

class PluginController final : public Controller {
 public:
  // Creates an instance of `def` for `plant` with the gains of `config` (in
  // the order of def's gains); throws std::invalid_argument with create's
  // message when it returns NULL. `def` and `plant` outlive the controller.
  // An exception that a C++ plug-in lets escape from one of its functions
  // stops the run as a failure with its message (create: invalid_argument;
  // compute: failure(); reset, advance: ControllerFailure), never crossing
  // MuJoCo's frames or ending the process.
  PluginController(const rfpt_controller_def& def, const PlantEquations& plant,
                   const ControllerConfig& config);
  ~PluginController() override;
  PluginController(const PluginController&) = delete;
  PluginController& operator=(const PluginController&) = delete;

  std::string_view name() const override { return def_.name; }
  void Reset() override;
  const CycleRecord& Compute(const Observation& obs) const override;
  void Advance() override;
  std::span<const double> theta_hat() const override;
  const CycleRecord& last() const override { return record_; }

 private:
  void Destroy() noexcept;  // destroy(self_) once

  const rfpt_controller_def& def_;
  int n_axes_, n_params_;
  // What rfpt_plant_view points into.
  std::vector<double> theta0_;
  std::vector<std::string> axis_names_, param_names_;
  std::vector<const char*> axis_name_ptrs_, param_name_ptrs_;
  rfpt_plant_view view_{};
  void* self_ = nullptr;

  // Compute's outputs; the contract makes them state of the call, not of the
  // controller (a later Compute of the same cycle gives the same). The plug-in
  // writes F, r and r_d straight into the record, and Θ̂ into the buffer that
  // Advance then makes the committed one.
  mutable CycleRecord record_;
  mutable rfpt_output out_{};
  mutable std::array<std::vector<double>, 2> theta_;
  int committed_ = 0;
  mutable long cycle_ = 0;  // of the last Compute, for Advance's failure
};

}  // namespace rfpt
