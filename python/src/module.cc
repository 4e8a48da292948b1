// _rfptbench: the compiled half of the Python module rfptbench (python/
// rfptbench/__init__.py is the other). It calls the experiment layer in
// process, as the CLI's commands do: a run's scenario set up
// (experiment/run_setup.h), episodes on C++ threads with the GIL released
// (experiment/batch.h), sweeps (sweep/run_sweep.h), the store read back, the
// describe document; errors come back as ValueError (the CLI's one-line
// message), KeyboardInterrupt (a stop signal, sim/stop.h) or
// rfptbench.ControllerError; controllers written in Python are registered
// under their names (control/registry.h) and run through PythonController.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <signal.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/gains.h"
#include "control/registry.h"
#include "experiment/batch.h"
#include "experiment/describe.h"
#include "experiment/parallel.h"
#include "experiment/run_setup.h"
#include "io/data_dir.h"
#include "io/report.h"
#include "io/trace.h"
#include "io/tuned_gains.h"
#include "plant/mujoco_errors.h"
#include "plants/registry.h"
#include "plugin/plugin_library.h"
#include "python_controller.h"
#include "sim/stop.h"
#include "sweep/input_errors.h"
#include "sweep/run_sweep.h"
#include "sweep/store.h"

namespace rfpt::python {
namespace {

// Rows of a run's trace: one every trace_every cycles.
long TraceRows(const Scenario& s) {
  return (s.cycles() + s.trace_every - 1) / s.trace_every;
}

// Bytes the system can still give without swapping (MemAvailable), or
// infinity when it does not say.
double AvailableMemory() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    double kb = 0;
    if (std::sscanf(line.c_str(), "MemAvailable: %lf kB", &kb) == 1)
      return kb * 1024;
  }
  return HUGE_VAL;
}

// The trace of one run in float64 arrays, one per column, made before the
// run (with the GIL) and filled while it runs (without).
class TraceArrays final : public CycleSink {
 public:
  explicit TraceArrays(const Scenario& s)
      : names_(TraceColumns(*s.plant)), row_(names_.size()) {
    const long rows = TraceRows(s);
    for (size_t c = 0; c < names_.size(); ++c) {
      columns_.emplace_back(rows);
      data_.push_back(columns_.back().mutable_data());
    }
    capacity_ = rows;
  }
  void Write(const CycleSample& sample) override {
    if (rows_ >= capacity_) throw std::logic_error("trace: too many rows");
    TraceRow(sample, row_);
    for (size_t c = 0; c < row_.size(); ++c) data_[c][rows_] = row_[c];
    ++rows_;
  }
  // Column name → array of the rows written (the GIL held).
  py::dict Columns() const {
    py::dict d;
    for (size_t c = 0; c < names_.size(); ++c) {
      d[py::str(names_[c])] =
          rows_ == capacity_ ? py::object(columns_[c])
                             : columns_[c]
                                   .attr("__getitem__")(py::slice(0, rows_, 1))
                                   .attr("copy")();
    }
    return d;
  }

 private:
  std::vector<std::string> names_;
  std::vector<double> row_;
  std::vector<py::array_t<double>> columns_;
  std::vector<double*> data_;
  long capacity_ = 0, rows_ = 0;
};

// Python controllers by name: the instance the next run of that name drives
// (the registry's factory looks it up), and whether each run gets a
// copy.deepcopy of it. Read and written with the GIL.
struct PythonBinding {
  py::object instance;
  bool copy_per_run = false;
  std::string origin;
};
std::map<std::string, PythonBinding>& PythonBindings() {
  static auto* bindings = new std::map<std::string, PythonBinding>();
  return *bindings;
}

std::unique_ptr<Controller> MakePythonController(
    const std::string& name, const PlantEquations& plant,
    const ControllerConfig& config) {
  py::gil_scoped_acquire gil;
  const PythonBinding& b = PythonBindings().at(name);
  py::object instance = b.instance;
  if (b.copy_per_run) {
    try {
      instance = py::module_::import("copy").attr("deepcopy")(instance);
    } catch (py::error_already_set& e) {
      const std::string why = DescribeException(e);
      PendingErrors::Keep(why, e);
      throw std::invalid_argument("controller \"" + name +
                                  "\" cannot be copied for a run: " + why);
    }
  }
  return std::make_unique<PythonController>(name, instance, plant, config);
}

// A gain's field of the wrong type: one line naming controller, gain, field.
std::string TypeName(const py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__"))
      .cast<std::string>();
}
[[noreturn]] void BadField(const std::string& where, const char* key,
                           const char* expected, const py::handle value) {
  throw std::invalid_argument(where + ": " + key + " must be " + expected +
                              ", not " + TypeName(value));
}
double Number(const py::dict& d, const char* key, double otherwise,
              const std::string& where) {
  if (!d.contains(key)) return otherwise;
  const py::object v = d[key];
  // A real number (int, float, NumPy's scalars); not a str float() parses.
  if (py::isinstance<py::str>(v) || py::isinstance<py::bytes>(v) ||
      !PyNumber_Check(v.ptr()) || PyComplex_Check(v.ptr())) {
    BadField(where, key, "a number", v);
  }
  try {
    return py::float_(v).cast<double>();
  } catch (py::error_already_set&) {
    BadField(where, key, "a number", v);
  }
}
bool Flag(const py::dict& d, const char* key, const std::string& where) {
  if (!d.contains(key)) return false;
  const py::object v = d[key];
  // bool, int (0 or 1 as C's int), NumPy's bool.
  const std::string type = TypeName(v);
  if (!py::isinstance<py::int_>(v) && type != "bool_" && type != "bool")
    BadField(where, key, "True or False", v);
  return PyObject_IsTrue(v.ptr()) == 1;
}
std::string Text(const py::dict& d, const char* key, const std::string& where) {
  if (!d.contains(key)) return "";
  const py::object v = d[key];
  if (!py::isinstance<py::str>(v)) BadField(where, key, "a str", v);
  return v.cast<std::string>();
}

// A Python controller (its name, description, origin and gains given by
// rfptbench/__init__.py from the instance) registered under its name, or its
// entry updated to drive `instance`; refuses a name taken by another
// controller or the same one with other gains.
void BindPythonController(const std::string& name,
                          const std::string& description,
                          const std::string& origin, const py::list& gains,
                          py::object instance, bool copy_per_run) {
  static const std::set<std::string> kFields = {
      "name",     "unit",     "meaning",       "default_value",
      "min",      "max",      "min_exclusive", "tunable",
      "tune_min", "tune_max", "log_scale"};
  std::vector<GainSpec> specs;
  for (const py::handle g : gains) {
    if (!py::isinstance<py::dict>(g)) {
      throw std::invalid_argument("controller \"" + name +
                                  "\": each gain must be a dict");
    }
    const py::dict d = py::reinterpret_borrow<py::dict>(g);
    for (const auto& [k, v] : d) {
      const std::string key = py::str(k).cast<std::string>();
      if (kFields.count(key) == 0) {
        throw std::invalid_argument(
            "controller \"" + name + "\": unknown gain field \"" + key +
            "\" (the fields of rfpt_gain_spec: name, unit, meaning, "
            "default_value, min, max, min_exclusive, tunable, tune_min, "
            "tune_max, log_scale)");
      }
    }
    if (!d.contains("name") || !d.contains("default_value")) {
      throw std::invalid_argument("controller \"" + name +
                                  "\": a gain needs a name and a "
                                  "default_value");
    }
    GainSpec s;
    const std::string controller = "controller \"" + name + "\"";
    if (!py::isinstance<py::str>(d["name"])) {
      throw std::invalid_argument(controller +
                                  ": a gain's name must be a str, not " +
                                  TypeName(d["name"]));
    }
    s.name = d["name"].cast<std::string>();
    if (!IsPlainName(s.name)) {
      throw std::invalid_argument(controller + ": gain \"" + s.name +
                                  "\": its name must be letters, digits, "
                                  "'-' and '_'");
    }
    const std::string where = controller + ": gain \"" + s.name + "\"";
    s.unit = Text(d, "unit", where);
    s.meaning = Text(d, "meaning", where);
    s.default_value = Number(d, "default_value", 0, where);
    s.min = Number(d, "min", -HUGE_VAL, where);
    s.max = Number(d, "max", HUGE_VAL, where);
    s.min_exclusive = Flag(d, "min_exclusive", where);
    s.tunable = Flag(d, "tunable", where);
    s.tune_min = Number(d, "tune_min", 0, where);
    s.tune_max = Number(d, "tune_max", 0, where);
    s.log_scale = Flag(d, "log_scale", where);
    specs.push_back(std::move(s));
  }
  std::map<std::string, PythonBinding>& bindings = PythonBindings();
  if (const ControllerDefinition* def = FindController(name)) {
    const auto it = bindings.find(name);
    if (it == bindings.end() || it->second.origin != origin) {
      throw std::invalid_argument(
          "controller \"" + name + "\" of " + origin + " has the name of " +
          (def->builtin() ? std::string("a built-in controller")
                          : "the one of " + def->Origin()));
    }
    bool same = def->gains.size() == specs.size();
    for (size_t i = 0; same && i < specs.size(); ++i) {
      const GainSpec &a = def->gains[i], &b = specs[i];
      same = a.name == b.name && a.unit == b.unit && a.meaning == b.meaning &&
             a.default_value == b.default_value && a.min == b.min &&
             a.max == b.max && a.min_exclusive == b.min_exclusive &&
             a.tunable == b.tunable && a.tune_min == b.tune_min &&
             a.tune_max == b.tune_max && a.log_scale == b.log_scale;
    }
    if (!same) {
      throw std::invalid_argument(
          "controller \"" + name + "\" of " + origin +
          " was registered with other gains in this process; give it "
          "another name");
    }
    it->second.instance = std::move(instance);
    it->second.copy_per_run = copy_per_run;
    return;
  }
  ControllerDefinition def;
  def.name = name;
  def.description = description;
  def.gains = std::move(specs);
  def.library = origin;
  def.identity = origin;
  def.factory = [name](const PlantEquations& plant,
                       const ControllerConfig& config) {
    return MakePythonController(name, plant, config);
  };
  RegisterController(std::move(def));
  bindings[name] = {std::move(instance), copy_per_run, origin};
}

// Whether this is the interpreter's main thread (the one Python runs signal
// handlers on); only there are the stop handlers swapped in.
bool OnMainThread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

[[noreturn]] void RaisePython(PyObject* type, const std::string& message) {
  PyErr_SetString(type, message.c_str());
  throw py::error_already_set();
}

// The failure of `e` (thrown by a call of the library) as a Python exception.
[[noreturn]] void Translate(const std::exception& e) {
  const std::string message = e.what();
  if (const auto* stop = dynamic_cast<const Interrupted*>(&e)) {
    PendingErrors::Clear();
    if (stop->signal() != SIGINT) {
      // Delivered again, now to the host's own handling of it (a process
      // that did not handle SIGTERM ends here, as it would have).
      raise(stop->signal());
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    RaisePython(PyExc_KeyboardInterrupt, message);
  }
  py::object kept = PendingErrors::Take(message);
  PendingErrors::Clear();
  if (!kept.is_none()) {
    if (py::isinstance(kept, py::handle(PyExc_KeyboardInterrupt))) {
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(kept.ptr())),
                      kept.ptr());
      throw py::error_already_set();
    }
    const py::object error =
        py::module_::import("rfptbench").attr("ControllerError")(message);
    PyException_SetCause(error.ptr(), kept.release().ptr());
    PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())),
                    error.ptr());
    throw py::error_already_set();
  }
  if (IsBadInput(e)) RaisePython(PyExc_ValueError, message);
  RaisePython(PyExc_RuntimeError, "internal error: " + message);
}

// Runs `work` without the GIL (unless `keep_gil`) and with the stop handlers
// in place (on the main thread); a stop signal that came after the last poll
// still counts, as in the CLI. Library errors become Python's.
template <class Work>
auto Guarded(Work&& work, bool keep_gil = false) {
  PendingErrors::Clear();
  const bool main = OnMainThread();
  try {
    std::optional<HostedStopScope> stop;
    if (main) stop.emplace();
    auto finish = [&] {
      if (const int s = StopSignal(); s != 0) throw Interrupted(s);
    };
    if (keep_gil) {
      auto result = work();
      finish();
      return result;
    }
    py::gil_scoped_release release;
    auto result = work();
    finish();
    return result;
  } catch (const py::error_already_set&) {
    throw;
  } catch (const std::exception& e) {
    Translate(e);
  }
}

// Library errors outside runs (loading, reading).
template <class Work>
auto Checked(Work&& work) {
  try {
    return work();
  } catch (const py::error_already_set&) {
    throw;
  } catch (const std::exception& e) {
    Translate(e);
  }
}

RunSetup SetupOf(const std::vector<std::string>& sets, double duration,
                 long long seed, long long replicate, long max_cycles) {
  RunSetup setup;
  for (const std::string& s : sets) setup.overrides.push_back(ParseOverride(s));
  setup.duration = duration;
  setup.max_cycles = max_cycles;
  setup.seeds.seed = seed;
  setup.seeds.replicate = replicate;
  return setup;
}

// A finished run for Python: (summary JSON, trace dict or None, the reason
// of a divergence or "").
py::tuple Returned(const EpisodeResult& r, const TraceArrays* trace) {
  return py::make_tuple(
      RunSummaryJson(r),
      trace != nullptr ? py::object(trace->Columns()) : py::object(py::none()),
      r.diverged_reason);
}

// Every controller of `names` × scenario of `scenarios`, controller-major as
// the CLI's compare, on `jobs` threads.
py::list Compare(const std::vector<std::string>& scenarios,
                 const std::vector<std::string>& controllers,
                 const std::vector<std::string>& sets, double duration,
                 long long seed, long long replicate, long max_cycles,
                 const std::string& gains_path, int jobs, bool trace,
                 bool keep_gil) {
  std::vector<Scenario> loaded;
  std::vector<RunSpec> specs;
  std::vector<std::unique_ptr<TraceArrays>> traces;
  Checked([&] {
    for (const std::string& c : controllers) ControllerNamed(c);
    const TunedGains tuned =
        gains_path.empty() ? TunedGains{} : LoadTunedGainsPath(gains_path);
    loaded = LoadRunScenarios(
        scenarios, SetupOf(sets, duration, seed, replicate, max_cycles), tuned);
    for (const std::string& c : controllers) {
      for (const Scenario& s : loaded) s.GainsFor(c);  // before any run
    }
    // The traces are made whole before the runs (and filled as they go): a
    // size beyond the memory at hand is refused now, not by the kernel's
    // out-of-memory killer in the middle of the runs.
    double bytes = 0;
    for (const Scenario& s : loaded) {
      bytes += 8.0 * static_cast<double>(TraceRows(s)) *
               static_cast<double>(TraceColumns(*s.plant).size()) *
               static_cast<double>(controllers.size());
    }
    if (const double available = 0.8 * AvailableMemory();
        trace && bytes > available) {
      char text[200];
      std::snprintf(text, sizeof(text),
                    "the %s would take %.3g GB of memory, more than the %.3g "
                    "GB available; pass trace=False, a shorter duration or a "
                    "larger trace_every",
                    controllers.size() * loaded.size() == 1
                        ? "trace of this run"
                        : "traces of these runs",
                    bytes / 1e9, available / 1e9);
      RaisePython(PyExc_MemoryError, text);
    }
    for (const std::string& c : controllers) {
      for (const Scenario& s : loaded) {
        traces.push_back(trace ? std::make_unique<TraceArrays>(s) : nullptr);
        specs.push_back({c, &s, {}, traces.back().get()});
      }
    }
    return 0;
  });
  // The GIL stays only with one thread (a Python controller's run is
  // cheaper for not taking it every cycle); other threads need it.
  keep_gil = keep_gil && (jobs <= 1 || specs.size() <= 1);
  const std::vector<EpisodeResult> results =
      Guarded([&] { return RunBatch(specs, jobs); }, keep_gil);
  py::list out;
  for (size_t i = 0; i < results.size(); ++i)
    out.append(Returned(results[i], traces[i].get()));
  return out;
}

}  // namespace

PYBIND11_MODULE(_rfptbench, m) {
  m.doc() = "The compiled half of rfptbench (use the package rfptbench).";
  InstallMujocoErrorHandlers();

  py::class_<PlantView>(m, "Plant",
                        "What a Python controller's reset() gets: the plant's "
                        "sizes, Θ̂_0 and equations")
      .def_property_readonly("n_axes", &PlantView::n_axes)
      .def_property_readonly("n_params", &PlantView::n_params)
      .def_property_readonly("timestep", &PlantView::timestep)
      .def_property_readonly("theta0", &PlantView::theta0)
      .def_property_readonly("axis_names", &PlantView::axis_names)
      .def_property_readonly("param_names", &PlantView::param_names)
      .def("regressor", &PlantView::Regressor, py::arg("q"), py::arg("qd"),
           py::arg("v"), py::arg("a"), py::arg("out") = py::none(),
           "Y(q, q̇, v, a): an N × P array (into out when given)")
      .def("inertia", &PlantView::Inertia, py::arg("q"), py::arg("theta"),
           py::arg("clamp") = false, py::arg("out") = py::none(),
           "M̂(q; Θ) = ∂(YΘ)/∂a: an N × N array; clamp: eigenvalues ≥ 1e-6");
  py::class_<ObservationView>(m, "Observation",
                              "Cycle n as the controller sees it (method §5)")
      .def_readonly("cycle", &ObservationView::cycle)
      .def_readonly("t", &ObservationView::t)
      .def_readonly("q", &ObservationView::q)
      .def_readonly("qd", &ObservationView::qd)
      .def_readonly("qdd_prev", &ObservationView::qdd_prev)
      .def_readonly("q_nominal", &ObservationView::q_nominal)
      .def_readonly("qd_nominal", &ObservationView::qd_nominal)
      .def_readonly("qdd_nominal", &ObservationView::qdd_nominal);
  py::class_<OutputView>(m, "Output",
                         "What compute() writes in place: force (required), "
                         "r, r_desired, theta_hat (preset to NaN)")
      .def_readonly("force", &OutputView::force)
      .def_readonly("r", &OutputView::r)
      .def_readonly("r_desired", &OutputView::r_desired)
      .def_readonly("theta_hat", &OutputView::theta_hat);

  m.def("describe_json", [] { return Checked([] { return DescribeJson(); }); });
  m.def("scenario_names", [] { return ShippedScenarioNames(); });
  m.def(
      "controller_names",
      [](bool python) {
        std::vector<std::string> names;
        for (const ControllerDefinition* c : AllControllers()) {
          if (python || PythonBindings().count(c->name) == 0)
            names.push_back(c->name);
        }
        return names;
      },
      py::arg("python"));
  m.def("plant_names", [] {
    std::vector<std::string> names;
    for (const PlantType& p : AllPlants()) names.emplace_back(p.name);
    return names;
  });
  m.def("data_dir", [] { return DataDir(); });
  m.def("load_plugin", [](const std::string& file) {
    return Checked([&] { return LoadPlugin(file); });
  });
  m.def("load_plugins_from_environment", [] {
    Checked([] {
      for (const std::filesystem::path& f : PluginsFromEnvironment())
        LoadPlugin(f);
      return 0;
    });
  });
  m.def("bind_python_controller",
        [](const std::string& name, const std::string& description,
           const std::string& origin, const py::list& gains,
           py::object instance, bool copy_per_run) {
          Checked([&] {
            BindPythonController(name, description, origin, gains,
                                 std::move(instance), copy_per_run);
            return 0;
          });
        });

  m.def(
      "run",
      [](const std::string& scenario, const std::string& controller,
         const std::vector<std::string>& sets, double duration, long long seed,
         long long replicate, long max_cycles, bool trace, bool keep_gil) {
        const py::list one =
            Compare({scenario}, {controller}, sets, duration, seed, replicate,
                    max_cycles, "", 1, trace, keep_gil);
        return py::object(one[0]);
      },
      py::arg("scenario"), py::arg("controller"), py::arg("sets"),
      py::arg("duration"), py::arg("seed"), py::arg("replicate"),
      py::arg("max_cycles"), py::arg("trace"), py::arg("keep_gil"));
  m.def("compare", &Compare, py::arg("scenarios"), py::arg("controllers"),
        py::arg("sets"), py::arg("duration"), py::arg("seed"),
        py::arg("replicate"), py::arg("max_cycles"), py::arg("gains_path"),
        py::arg("jobs"), py::arg("trace"), py::arg("keep_gil"));
  m.def("default_jobs", &DefaultJobs);

  m.def(
      "sweep",
      [](const std::string& sweep, const std::string& db, int jobs,
         const std::string& shard, bool resume, long max_cycles) {
        SweepShardOptions options;
        options.sweep = sweep;
        options.db = db;
        options.jobs = jobs;
        options.shard = shard;
        options.resume = resume;
        options.max_cycles = max_cycles;
        const SweepShardOutcome o =
            Guarded([&] { return RunSweepShard(options); });
        py::dict d;
        d["sweep"] = o.name;
        d["db"] = o.db.string();
        d["runs"] = o.stats.runs;
        d["reused"] = o.stats.reused;
        d["diverged"] = o.stats.diverged;
        d["cycles"] = o.stats.cycles;
        d["wall_s"] = o.stats.wall_s;
        d["stored"] = o.stored_total;
        d["sweep_runs"] = o.sweep_runs;
        return d;
      },
      py::arg("sweep"), py::arg("db"), py::arg("jobs"), py::arg("shard"),
      py::arg("resume"), py::arg("max_cycles"));

  m.def("store_runs", [](const std::string& db) {
    // Column name → list of values, in the store's column order.
    return Checked([&] {
      if (!std::filesystem::exists(db))
        throw StoreError(db + ": no such sweep store");
      const SweepStore store(db);
      const std::vector<StoreRun> runs = store.Runs();
      std::vector<std::string> names = {"run_id",     "run_index", "cell",
                                        "controller", "replicate", "seed"};
      for (const std::string& k : store.header().axis_keys)
        names.push_back("axis:" + k);
      names.insert(names.end(), {"status", "diverged_at"});
      const std::vector<std::string> metrics = MetricNames();
      names.insert(names.end(), metrics.begin(), metrics.end());
      names.insert(names.end(), {"wall_s", "ns_per_step"});
      std::vector<py::list> cols(names.size());
      const py::object nan = py::float_(std::nan(""));
      for (const StoreRun& r : runs) {
        size_t c = 0;
        cols[c++].append(r.run_id);
        cols[c++].append(r.run_index);
        cols[c++].append(r.cell);
        cols[c++].append(r.controller);
        cols[c++].append(r.replicate);
        cols[c++].append(r.seed);
        for (const StoreValue& v : r.axis_values) {
          if (const double* x = std::get_if<double>(&v)) {
            cols[c++].append(*x);
          } else {
            cols[c++].append(std::get<std::string>(v));
          }
        }
        cols[c++].append(r.status);
        cols[c++].append(r.diverged_at ? py::float_(*r.diverged_at) : nan);
        for (const double x : r.metrics) cols[c++].append(x);
        cols[c++].append(r.wall_s);
        cols[c++].append(r.ns_per_step);
      }
      py::dict d;
      for (size_t c = 0; c < names.size(); ++c) d[py::str(names[c])] = cols[c];
      return d;
    });
  });
}

}  // namespace rfpt::python
