// No heap allocation per control cycle, in any controller and in the episode
// loop.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "control/registry.h"
#include "sim/episode.h"
#include "test_util.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Counting replacements of the global allocation functions.
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace rfpt {
namespace {

TEST(Allocation, CounterSeesAnAllocation) {
  const long before = g_allocations.load();
  auto* v = new std::vector<int>(100);
  delete v;
  EXPECT_GE(g_allocations.load() - before, 2);
}

TEST(Allocation, NoControllerAllocatesPerCycle) {
  const Scenario s = BuiltinScenario(true, testing_util::ShippedModel());
  for (const ControllerInfo& info : AllControllers()) {
    auto controller = MakeController(info.name, {1e-4, s.gains, s.theta0});
    Observation obs;
    const long before = g_allocations.load();
    for (long n = 0; n < 1000; ++n) {
      obs.cycle = n;
      obs.t = 1e-4 * static_cast<double>(n);
      const NominalState nom = s.nominal.At(obs.t);
      obs.q_nominal = nom.q;
      obs.qd_nominal = nom.qd;
      obs.qdd_nominal = nom.qdd;
      obs.q = nom.q * 0.99;
      obs.qd = nom.qd * 1.01;
      const Vec2 f = controller->Compute(obs);
      obs.qdd_prev = 0.1 * f;
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << info.name;
  }
}

TEST(Allocation, EpisodeStepsDoNotAllocate) {
  auto plant = PlantModel::Load(testing_util::ShippedModel());
  const Scenario s = BuiltinScenario(true, plant->path());
  const auto path = testing_util::ScratchDir("alloc") / "trace.csv";
  for (const ControllerInfo& info : AllControllers()) {
    TraceWriter trace(path);
    Episode ep(plant, s, MakeController(info.name, {1e-4, s.gains, s.theta0}),
               &trace);
    ep.Step();  // the first cycle may touch lazily allocated buffers (stdio)
    const long before = g_allocations.load();
    for (int n = 0; n < 1000; ++n) ep.Step();
    EXPECT_EQ(g_allocations.load() - before, 0) << info.name;
  }
}

}  // namespace
}  // namespace rfpt
