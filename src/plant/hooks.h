// The one module that owns MuJoCo's process-wide mjcb_passive / mjcb_control
// pointers.
//
// The callbacks are installed once per process and dispatch to the StepHooks
// bound to the mjData being stepped on the current thread (a thread_local
// table), so episodes on different threads never share mutable state. Data
// nobody bound (e.g. the temporary mjData MuJoCo steps while loading a model)
// is ignored.
#pragma once

#include <mujoco/mujoco.h>

namespace rfpt {

class StepHooks {
 public:
  virtual ~StepHooks() = default;
  // mjcb_passive: add the plant's passive forces to d->qfrc_passive.
  virtual void OnPassive(const mjModel* m, mjData* d) = 0;
  // mjcb_control: write d->ctrl. Called once or more per mj_step (RK4 stages,
  // mj_forward).
  virtual void OnControl(const mjModel* m, mjData* d) = 0;
};

// Binds `hooks` to `data` on the current thread for the binding's lifetime.
// Several bindings may be alive on one thread (lock-step rendering of several
// episodes).
class HookBinding {
 public:
  HookBinding(const mjData* data, StepHooks* hooks);
  ~HookBinding();
  HookBinding(const HookBinding&) = delete;
  HookBinding& operator=(const HookBinding&) = delete;

 private:
  const mjData* data_;
};

// Installs the dispatching callbacks (idempotent). HookBinding calls it.
void InstallHooks();
// For the bare-step benchmark only (single-threaded): clear both callbacks,
// then put them back.
void UninstallHooksForBenchmark();
void RestoreHooksAfterBenchmark();

}  // namespace rfpt
