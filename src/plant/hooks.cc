// The one owner of MuJoCo's process-wide callbacks, dispatching to the episode
// of each mjData.
#include "plant/hooks.h"

#include <array>
#include <mutex>
#include <stdexcept>

namespace rfpt {
namespace {

struct Binding {
  const mjData* data;
  StepHooks* hooks;
};

constexpr int kMaxBindingsPerThread = 32;
thread_local std::array<Binding, kMaxBindingsPerThread> t_bindings{};
thread_local int t_binding_count = 0;

StepHooks* Find(const mjData* d) {
  for (int i = 0; i < t_binding_count; ++i) {
    if (t_bindings[i].data == d) return t_bindings[i].hooks;
  }
  return nullptr;
}

void PassiveCallback(const mjModel* m, mjData* d) {
  if (StepHooks* h = Find(d)) h->OnPassive(m, d);
}

void ControlCallback(const mjModel* m, mjData* d) {
  if (StepHooks* h = Find(d)) h->OnControl(m, d);
}

}  // namespace

void InstallHooks() {
  static std::once_flag once;
  std::call_once(once, [] {
    mjcb_passive = PassiveCallback;
    mjcb_control = ControlCallback;
  });
}

void UninstallHooksForBenchmark() {
  mjcb_passive = nullptr;
  mjcb_control = nullptr;
}

void RestoreHooksAfterBenchmark() {
  mjcb_passive = PassiveCallback;
  mjcb_control = ControlCallback;
}

HookBinding::HookBinding(const mjData* data, StepHooks* hooks) : data_(data) {
  InstallHooks();
  if (t_binding_count == kMaxBindingsPerThread) {
    throw std::length_error("too many MuJoCo episodes bound on one thread");
  }
  t_bindings[t_binding_count++] = {data, hooks};
}

HookBinding::~HookBinding() {
  for (int i = 0; i < t_binding_count; ++i) {
    if (t_bindings[i].data == data_) {
      t_bindings[i] = t_bindings[--t_binding_count];
      return;
    }
  }
}

}  // namespace rfpt
