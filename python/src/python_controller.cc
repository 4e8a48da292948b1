// A Python controller behind the Controller interface.
#include "python_controller.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace rfpt::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A fresh array of `n` doubles and its data.
py::array_t<double> NewArray(py::ssize_t n, double*& data) {
  py::array_t<double> a(n);
  data = a.mutable_data();
  return a;
}

// A read-only view for the controller (the C++ side writes through `data`).
py::array_t<double> ReadOnlyArray(py::ssize_t n, double*& data) {
  py::array_t<double> a = NewArray(n, data);
  a.attr("flags").attr("writeable") = false;
  return a;
}

// `value` as a C-contiguous float64 array of `size` entries, or ValueError.
py::array_t<double, py::array::c_style | py::array::forcecast> Argument(
    const py::object& value, py::ssize_t size, const char* what) {
  auto a =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
          value);
  if (!a || a.size() != size) {
    throw py::value_error(std::string(what) + " must have " +
                          std::to_string(size) + " entries");
  }
  return a;
}

using Matrix = py::array_t<double, py::array::c_style>;

// `out` when it is a writable C-contiguous float64 rows × cols array (the
// same object, not a converted copy), a new array when it is None.
Matrix Result(const py::object& out, py::ssize_t rows, py::ssize_t cols) {
  if (out.is_none()) return Matrix({rows, cols});
  Matrix a = Matrix::ensure(out);
  if (!a || a.ptr() != out.ptr() || a.ndim() != 2 || a.shape(0) != rows ||
      a.shape(1) != cols || !a.writeable()) {
    throw py::value_error("out must be a writable C-contiguous float64 " +
                          std::to_string(rows) + " × " + std::to_string(cols) +
                          " array");
  }
  return a;
}

}  // namespace

std::vector<PendingErrors::Entry>& PendingErrors::Entries() {
  static auto* entries = new std::vector<Entry>();  // never destroyed: the
  return *entries;  // interpreter may be gone at exit
}

void PendingErrors::Keep(const std::string& why, py::error_already_set& e) {
  Entries().push_back({why, e.value()});
}

py::object PendingErrors::Take(const std::string& message) {
  std::vector<Entry>& entries = Entries();
  for (auto it = entries.begin(); it != entries.end(); ++it) {
    if (message.size() >= it->why.size() &&
        message.compare(message.size() - it->why.size(), it->why.size(),
                        it->why) == 0) {
      py::object value = std::move(it->value);
      entries.erase(it);
      return value;
    }
  }
  return py::none();
}

void PendingErrors::Clear() { Entries().clear(); }

std::string DescribeException(py::error_already_set& e) {
  const std::string type =
      py::str(e.type().attr("__name__")).cast<std::string>();
  const std::string text = py::str(e.value()).cast<std::string>();
  return text.empty() ? type : type + ": " + text;
}

PlantView::PlantView(const PlantEquations& plant,
                     const ControllerConfig& config)
    : plant_(&plant),
      n_(plant.axis_count()),
      p_(plant.param_count()),
      h_(config.timestep),
      theta0_(p_) {
  std::copy_n(config.theta0.data(), p_, theta0_.mutable_data());
  theta0_.attr("flags").attr("writeable") = false;
  for (int i = 0; i < n_; ++i) axis_names_.append(py::str(plant.axis_name(i)));
  for (int j = 0; j < p_; ++j)
    param_names_.append(py::str(plant.param_name(j)));
}

const PlantEquations& PlantView::Plant() const {
  if (plant_ == nullptr)
    throw py::value_error("the plant of a run that has ended");
  return *plant_;
}

py::array PlantView::Regressor(py::object q, py::object qd, py::object v,
                               py::object a, py::object out) const {
  const PlantEquations& plant = Plant();
  const auto q_ = Argument(q, n_, "q"), qd_ = Argument(qd, n_, "qd");
  const auto v_ = Argument(v, n_, "v"), a_ = Argument(a, n_, "a");
  Matrix y = Result(out, n_, p_);
  plant.EvalRegressor(q_.data(), qd_.data(), v_.data(), a_.data(),
                      y.mutable_data());
  return y;
}

py::array PlantView::Inertia(py::object q, py::object theta, bool clamp,
                             py::object out) const {
  const PlantEquations& plant = Plant();
  const auto q_ = Argument(q, n_, "q"), theta_ = Argument(theta, p_, "theta");
  Matrix m = Result(out, n_, n_);
  plant.EvalInertia(q_.data(), theta_.data(), clamp, m.mutable_data());
  return m;
}

PythonController::PythonController(std::string name, py::object instance,
                                   const PlantEquations& plant,
                                   const ControllerConfig& config)
    : name_(std::move(name)),
      n_(plant.axis_count()),
      p_(plant.param_count()),
      theta0_(config.theta0.data(),
              config.theta0.data() + config.theta0.size()),
      instance_(std::move(instance)),
      record_(n_) {
  if (static_cast<int>(theta0_.size()) != p_) {
    throw std::invalid_argument(name_ + ": the initial model has " +
                                std::to_string(theta0_.size()) +
                                " parameters, the plant " + std::to_string(p_));
  }
  reset_ = instance_.attr("reset");
  compute_ = instance_.attr("compute");
  advance_ = instance_.attr("advance");

  plant_ = py::cast(new PlantView(plant, config),
                    py::return_value_policy::take_ownership);
  plant_view_ = plant_.cast<PlantView*>();
  py::dict gains;
  const GainValues& g = config.gains;
  for (size_t i = 0; i < g.specs().size(); ++i)
    gains[py::str(g.specs()[i].name)] = g.values()[i];
  gains_ = gains;

  auto* obs = new ObservationView();
  obs_ = py::cast(obs, py::return_value_policy::take_ownership);
  obs_view_ = obs;
  py::array_t<double>* obs_arrays[] = {&obs->q,          &obs->qd,
                                       &obs->qdd_prev,   &obs->q_nominal,
                                       &obs->qd_nominal, &obs->qdd_nominal};
  for (size_t k = 0; k < obs_data_.size(); ++k)
    *obs_arrays[k] = ReadOnlyArray(n_, obs_data_[k]);

  auto* out = new OutputView();
  out_ = py::cast(out, py::return_value_policy::take_ownership);
  out_view_ = out;
  out->force = NewArray(n_, force_);
  out->r = NewArray(n_, r_);
  out->r_desired = NewArray(n_, r_desired_);
  for (size_t k = 0; k < theta_.size(); ++k)
    theta_[k] = NewArray(p_, theta_data_[k]);
}

PythonController::~PythonController() {
  py::gil_scoped_acquire gil;
  plant_view_->Expire();
  // The references go while the GIL is held.
  instance_ = reset_ = compute_ = advance_ = py::object();
  plant_ = gains_ = obs_ = out_ = py::object();
  for (py::array_t<double>& t : theta_) t = py::array_t<double>();
}

void PythonController::Reset() {
  py::gil_scoped_acquire gil;
  for (double* t : theta_data_) std::copy(theta0_.begin(), theta0_.end(), t);
  committed_ = 0;
  cycle_ = 0;
  record_ = CycleRecord(n_);
  failure_.clear();
  try {
    reset_(plant_, gains_);
  } catch (py::error_already_set& e) {
    const std::string why = DescribeException(e);
    PendingErrors::Keep(why, e);
    throw std::invalid_argument("controller \"" + name_ +
                                "\" raised in reset(): " + why);
  }
}

const CycleRecord& PythonController::Compute(const Observation& o) const {
  py::gil_scoped_acquire gil;
  const int n = n_;
  const double* from[] = {o.q.data(),          o.qd.data(),
                          o.qdd_prev.data(),   o.q_nominal.data(),
                          o.qd_nominal.data(), o.qdd_nominal.data()};
  for (size_t k = 0; k < obs_data_.size(); ++k)
    std::copy_n(from[k], n, obs_data_[k]);
  obs_view_->cycle = o.cycle;
  obs_view_->t = o.t;
  cycle_ = o.cycle;
  std::fill_n(force_, n, kNaN);
  std::fill_n(r_, n, kNaN);
  std::fill_n(r_desired_, n, kNaN);
  const size_t staged = static_cast<size_t>(committed_ ^ 1);
  std::fill_n(theta_data_[staged], p_, kNaN);
  out_view_->theta_hat = theta_[staged];
  try {
    // A vectorcall: no argument tuple per cycle.
    PyObject* const args[] = {obs_.ptr(), out_.ptr()};
    PyObject* const result =
        PyObject_Vectorcall(compute_.ptr(), args, 2, nullptr);
    if (result == nullptr) throw py::error_already_set();
    Py_DECREF(result);
  } catch (py::error_already_set& e) {
    const std::string why = DescribeException(e);
    PendingErrors::Keep(why, e);
    failure_ = why;
  }
  for (int i = 0; i < n; ++i) {
    record_.e(i) = o.q_nominal(i) - o.q(i);
    record_.ed(i) = o.qd_nominal(i) - o.qd(i);
    record_.force(i) = force_[i];
    record_.r(i) = r_[i];
    record_.r_desired(i) = r_desired_[i];
  }
  return record_;
}

void PythonController::Advance() {
  py::gil_scoped_acquire gil;
  try {
    PyObject* const result = PyObject_CallNoArgs(advance_.ptr());
    if (result == nullptr) throw py::error_already_set();
    Py_DECREF(result);
  } catch (py::error_already_set& e) {
    const std::string why = DescribeException(e);
    PendingErrors::Keep(why, e);
    throw ControllerFailure("controller \"" + name_ +
                            "\" raised in advance() "
                            "at cycle " +
                            std::to_string(cycle_) + ": " + why);
  }
  committed_ ^= 1;
}

std::span<const double> PythonController::theta_hat() const {
  return {theta_data_[static_cast<size_t>(committed_)],
          static_cast<size_t>(p_)};
}

}  // namespace rfpt::python
