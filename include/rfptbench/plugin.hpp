// A header-only C++ layer over rfptbench/plugin.h for plug-in authors who
// prefer a class to five C functions.
//
//   class MyController : public rfptbench::Controller {
//    public:
//     MyController(const rfpt_plant_view& plant, const double* gains);
//     void Reset() override;
//     int Compute(const rfpt_observation& obs, rfpt_output& out) override;
//     void Advance() override;
//   };
//   RFPT_PLUGIN_CONTROLLERS(
//       rfptbench::Define<MyController>("my-ctrl", "what it is", kMyGains));
//
// (Define<MyController>("my-ctrl", "what it is") for one without gains.)
// A constructor that throws refuses the gains or the plant: create returns
// NULL with the exception's message. Compute may return Fail("why") to stop
// the run. An exception must not escape Compute (the trampoline turns one into
// a failure with its message); one out of Reset or Advance stops the run with
// its message too (rfptbench catches it).
#ifndef RFPTBENCH_PLUGIN_HPP_
#define RFPTBENCH_PLUGIN_HPP_

#include <cstddef>
#include <cstring>
#include <exception>
#include <string>
#include <type_traits>
#include <utility>

#include "rfptbench/plugin.h"

namespace rfptbench {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual void Reset() = 0;
  virtual int Compute(const rfpt_observation& obs, rfpt_output& out) = 0;
  virtual void Advance() = 0;
  const char* last_error() const { return error_.c_str(); }
  // Records the reason and returns the non-zero code compute reports.
  int Fail(std::string message) {
    error_ = std::move(message);
    return 1;
  }

 private:
  std::string error_;
};

namespace detail {

inline void CopyMessage(const char* text, char* err, int err_len) {
  if (err == nullptr || err_len <= 0) return;
  std::strncpy(err, text, static_cast<std::size_t>(err_len) - 1);
  err[err_len - 1] = '\0';
}

template <class T>
void* Create(const rfpt_plant_view* plant, const double* gains, char* err,
             int err_len) {
  try {
    static_assert(std::is_base_of<Controller, T>::value,
                  "T must derive from rfptbench::Controller");
    // Via Controller*: Self() turns the handle back into a Controller*, which
    // is valid only for a pointer that was one (T's Controller base need not
    // be at offset 0).
    Controller* controller = new T(*plant, gains);
    return controller;
  } catch (const std::exception& e) {
    CopyMessage(e.what(), err, err_len);
  } catch (...) {
    CopyMessage("unknown exception in the constructor", err, err_len);
  }
  return nullptr;
}

inline Controller* Self(void* self) { return static_cast<Controller*>(self); }

inline void Destroy(void* self) { delete Self(self); }
inline void Reset(void* self) { Self(self)->Reset(); }
inline void Advance(void* self) { Self(self)->Advance(); }
inline const char* LastError(void* self) { return Self(self)->last_error(); }

inline int Compute(void* self, const rfpt_observation* obs, rfpt_output* out) {
  try {
    return Self(self)->Compute(*obs, *out);
  } catch (const std::exception& e) {
    return Self(self)->Fail(e.what());
  } catch (...) {
    return Self(self)->Fail("unknown exception in Compute");
  }
}

// Controller class T's definition (what both Define overloads return).
template <class T>
constexpr rfpt_controller_def Definition(const char* name,
                                         const char* description,
                                         const rfpt_gain_spec* gains,
                                         int n_gains) {
  return rfpt_controller_def{RFPT_PLUGIN_ABI_VERSION,
                             name,
                             description,
                             gains,
                             n_gains,
                             &Create<T>,
                             &Destroy,
                             &Reset,
                             &Compute,
                             &Advance,
                             &LastError};
}

}  // namespace detail

// The definition of controller class T: T(const rfpt_plant_view&, const
// double* gains) and the four virtual functions above.
template <class T, std::size_t NGains>
constexpr rfpt_controller_def Define(const char* name, const char* description,
                                     const rfpt_gain_spec (&gains)[NGains]) {
  return detail::Definition<T>(name, description, gains,
                               static_cast<int>(NGains));
}

// The definition of a controller class T without gains (an array of none
// cannot be written in C++).
template <class T>
constexpr rfpt_controller_def Define(const char* name,
                                     const char* description) {
  return detail::Definition<T>(name, description, nullptr, 0);
}

}  // namespace rfptbench

// Emits rfpt_plugin_controllers, returning the definitions given.
#define RFPT_PLUGIN_CONTROLLERS(...)                                           \
  extern "C" __attribute__((visibility("default"))) const rfpt_controller_def* \
  rfpt_plugin_controllers(int* count) {                                        \
    static const rfpt_controller_def kRfptPluginDefs[] = {__VA_ARGS__};        \
    *count = static_cast<int>(sizeof(kRfptPluginDefs) /                        \
                              sizeof(kRfptPluginDefs[0]));                     \
    return kRfptPluginDefs;                                                    \
  }

#endif  // RFPTBENCH_PLUGIN_HPP_
