// A misbehaving C++ test plug-in (plugin.h alone, no plugin.hpp: nothing
// catches for it): controller "throwing", a zero force, misbehaving in the
// one way $RFPT_TEST_THROW names (its description is of two lines, which
// `list` shows on one):
//   create, reset, compute, advance       throws std::runtime_error("thrown
//                                         from <function>") (compute at cycle
//                                         5, advance at cycle 7)
//   create-int, compute-int, advance-int  the same, throwing an int
//   create-fill                           fills all of err with 'x' (no NUL)
//                                         and refuses
//   create-lines, compute-lines           refuses, fails at cycle 5, with a
//                                         message of two lines
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "rfptbench/plugin.h"

namespace {

std::string Mode() {
  const char* m = std::getenv("RFPT_TEST_THROW");
  return m != nullptr ? m : "";
}

struct Zero {
  int n_axes;
  std::string mode;
};

void* Create(const rfpt_plant_view* plant, const double*, char* err,
             int err_len) {
  const std::string mode = Mode();
  if (mode == "create") throw std::runtime_error("thrown from create");
  if (mode == "create-int") throw 7;
  if (mode == "create-fill") {
    std::memset(err, 'x', static_cast<size_t>(err_len));
    return nullptr;
  }
  if (mode == "create-lines") {
    std::strncpy(err, "first line\nsecond line\n",
                 static_cast<size_t>(err_len) - 1);
    return nullptr;
  }
  return new Zero{plant->n_axes, mode};
}

void Destroy(void* self) { delete static_cast<Zero*>(self); }

void Reset(void* self) {
  if (static_cast<Zero*>(self)->mode == "reset")
    throw std::runtime_error("thrown from reset");
}

int Compute(void* self, const rfpt_observation* obs, rfpt_output* out) {
  const Zero& z = *static_cast<Zero*>(self);
  if (obs->cycle == 5) {
    if (z.mode == "compute") throw std::runtime_error("thrown from compute");
    if (z.mode == "compute-int") throw 7;
    if (z.mode == "compute-lines") return 1;
  }
  for (int i = 0; i < z.n_axes; ++i) out->force[i] = 0;
  return 0;
}

long advanced = 0;  // one run per process in the tests

void Advance(void* self) {
  const Zero& z = *static_cast<Zero*>(self);
  if (advanced++ == 7) {
    if (z.mode == "advance") throw std::runtime_error("thrown from advance");
    if (z.mode == "advance-int") throw 7;
  }
}

const char* LastError(void*) { return "failed\nover two lines"; }

const rfpt_controller_def kDefinitions[] = {
    {RFPT_PLUGIN_ABI_VERSION, "throwing",
     "test plug-in: a zero force,\nthrowing as $RFPT_TEST_THROW says\n",
     nullptr, 0, Create, Destroy, Reset, Compute, Advance, LastError},
};

}  // namespace

extern "C" __attribute__((visibility("default"))) const rfpt_controller_def*
rfpt_plugin_controllers(int* count) {
  *count = 1;
  return kDefinitions;
}
