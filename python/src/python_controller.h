// A controller written in Python (a subclass of rfptbench.Controller) behind
// the Controller interface, as plugin/plugin_controller.h puts a plug-in's
// there: the plant view it is reset with, the observation it reads and the
// output it writes are NumPy arrays made once per run, so a cycle allocates
// nothing on the C++ side. Compute and Advance take the GIL for the call.
//
// A Python exception in reset, compute or advance does not cross MuJoCo's C
// frames: it is kept (PendingErrors) and the run stops with a one-line
// failure naming the controller and the cycle; the module then raises
// rfptbench.ControllerError from the kept exception, or the kept
// KeyboardInterrupt itself.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <mutex>
#include <string>
#include <vector>

#include "control/controller.h"
#include "control/plant_equations.h"

namespace rfpt::python {

namespace py = pybind11;

// The Python exceptions of controllers, kept from the moment they are raised
// (on whichever thread runs the episode) until the module call that ran them
// turns the C++ failure back into Python. Every member needs the GIL.
class PendingErrors {
 public:
  // Keeps the current Python exception (from `e`) under `why`, the text that
  // the failure's message ends with.
  static void Keep(const std::string& why, py::error_already_set& e);
  // The kept exception whose `why` ends `message`, taken out; or None.
  static py::object Take(const std::string& message);
  static void Clear();

 private:
  struct Entry {
    std::string why;
    py::object value;
  };
  static std::vector<Entry>& Entries();
};

// "TypeError: message" of the exception being handled.
std::string DescribeException(py::error_already_set& e);

// What reset(plant, gains) gets: N, P, h, Θ̂_0, the names, and the plant's
// equations on arrays. Valid while the run lasts; afterwards its methods
// raise ValueError.
class PlantView {
 public:
  PlantView(const PlantEquations& plant, const ControllerConfig& config);
  int n_axes() const { return n_; }
  int n_params() const { return p_; }
  double timestep() const { return h_; }
  py::array theta0() const { return theta0_; }
  py::list axis_names() const { return axis_names_; }
  py::list param_names() const { return param_names_; }
  // Y(q, q̇, v, a) as an N × P array (into `out` when given).
  py::array Regressor(py::object q, py::object qd, py::object v, py::object a,
                      py::object out) const;
  // M̂(q; Θ) as an N × N array (into `out` when given).
  py::array Inertia(py::object q, py::object theta, bool clamp,
                    py::object out) const;
  void Expire() { plant_ = nullptr; }

 private:
  const PlantEquations& Plant() const;
  const PlantEquations* plant_;
  int n_, p_;
  double h_;
  py::array_t<double> theta0_;
  py::list axis_names_, param_names_;
};

// What compute(obs, out) reads: method §5's observation of cycle n. The
// arrays are read-only views the controller refills before each call.
struct ObservationView {
  long cycle = 0;
  double t = 0;
  py::array_t<double> q, qd, qdd_prev, q_nominal, qd_nominal, qdd_nominal;
};

// What compute(obs, out) writes: F (required) and optionally r, r_d and Θ̂,
// each preset to NaN before the call, as for plug-ins (method §12).
struct OutputView {
  py::array_t<double> force, r, r_desired, theta_hat;
};

class PythonController final : public Controller {
 public:
  // `instance` is a rfptbench.Controller; its reset() runs in Reset().
  // Needs the GIL.
  PythonController(std::string name, py::object instance,
                   const PlantEquations& plant, const ControllerConfig& config);
  ~PythonController() override;
  PythonController(const PythonController&) = delete;
  PythonController& operator=(const PythonController&) = delete;

  std::string_view name() const override { return name_; }
  void Reset() override;
  const CycleRecord& Compute(const Observation& obs) const override;
  void Advance() override;
  std::span<const double> theta_hat() const override;
  const CycleRecord& last() const override { return record_; }

 private:
  std::string name_;
  int n_, p_;
  std::vector<double> theta0_;
  py::object instance_, reset_, compute_, advance_;
  py::object plant_, gains_, obs_, out_;
  PlantView* plant_view_ = nullptr;  // plant_'s
  ObservationView* obs_view_ = nullptr;
  OutputView* out_view_ = nullptr;
  // The arrays' data, taken once (NumPy owns the memory).
  std::array<double*, 6> obs_data_{};
  double *force_ = nullptr, *r_ = nullptr, *r_desired_ = nullptr;
  // Θ̂ double-buffered as the plug-in adapter does: compute writes the one
  // that is not committed, Advance commits it.
  std::array<py::array_t<double>, 2> theta_;
  std::array<double*, 2> theta_data_{};
  int committed_ = 0;
  mutable long cycle_ = 0;
  mutable CycleRecord record_;
};

}  // namespace rfpt::python
