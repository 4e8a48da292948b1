// No heap allocation per control cycle, in any controller and in the episode
// loop.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "control/registry.h"
#include "experiment/batch.h"
#include "io/trace.h"
#include "plants/rigid/rigid_regressor.h"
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
  // Through a volatile pointer: the compiler may elide a new/delete pair whose
  // pointer nobody sees (GCC does, depending on what else it inlines).
  static std::vector<int>* volatile v;
  const long before = g_allocations.load();
  v = new std::vector<int>(100);
  delete v;
  EXPECT_GE(g_allocations.load() - before, 2);
}

class EveryPlant : public ::testing::TestWithParam<testing_util::PlantCase> {};

TEST_P(EveryPlant, NoControllerAllocatesPerCycle) {
  const Scenario s = testing_util::ShippedScenario(GetParam().disturbed);
  const int n = s.plant->dof();
  for (const ControllerDefinition* info : AllControllers()) {
    auto controller = MakeController(s, info->name);
    Observation obs(n);
    const long before = g_allocations.load();
    for (long k = 0; k < 1000; ++k) {
      obs.cycle = k;
      obs.t = 1e-4 * static_cast<double>(k);
      const NominalState nom = s.nominal.At(obs.t);
      obs.q_nominal = nom.q;
      obs.qd_nominal = nom.qd;
      obs.qdd_nominal = nom.qdd;
      obs.q = nom.q * 0.99;
      obs.qd = nom.qd * 1.01;
      const AxisVector f = controller->Compute(obs).force;
      controller->Advance();
      obs.qdd_prev = 0.1 * f;
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << info->name;
  }
}

TEST_P(EveryPlant, EpisodeStepsDoNotAllocate) {
  const Scenario s = testing_util::ShippedScenario(GetParam().disturbed);
  const auto path =
      testing_util::ScratchDir("alloc_" + GetParam().plant) / "trace.csv";
  for (const ControllerDefinition* info : AllControllers()) {
    TraceWriter trace(path, *s.plant);
    Episode ep(s, MakeController(s, info->name), &trace);
    ep.Step();  // the first cycle may touch lazily allocated buffers (stdio)
    const long before = g_allocations.load();
    for (int k = 0; k < 1000; ++k) ep.Step();
    EXPECT_EQ(g_allocations.load() - before, 0) << info->name;
  }
}

// Method §9's models keep their buffers from construction: the scenario with
// all of them (noise, delay, differenced q̈, lag, saturation, OU and the
// paper's disturbance as terms).
TEST(RobustnessModels, EpisodeStepsDoNotAllocate) {
  const Scenario s = testing_util::ShippedScenario("realistic");
  for (const char* controller : {"pd", "rfpt-maidcr", "slotine-li"}) {
    Episode ep(s, MakeController(s, controller));
    ep.Step();
    const long before = g_allocations.load();
    for (int k = 0; k < 1000; ++k) ep.Step();
    EXPECT_EQ(g_allocations.load() - before, 0) << controller;
  }
}

// Method §13's generic plant: the seven built-ins at run-time sizes
// (control/run_time_controllers.h, N = 6, P = 72) size every buffer when the
// run is built; the plant's pooled regressor workspace is made in the first
// cycle.
TEST(GenericPlant, BuiltinControllersDoNotAllocatePerCycle) {
  const Scenario s = testing_util::ShippedScenario("arm6/disturbed");
  ASSERT_EQ(s.plant->num_params(), 72);
  for (const ControllerDefinition* info : AllControllers()) {
    Episode ep(s, MakeController(s, info->name));
    ep.Step();
    const long before = g_allocations.load();
    for (int k = 0; k < 300; ++k) ep.Step();
    EXPECT_EQ(g_allocations.load() - before, 0) << info->name;
  }
}

// Method §13's regressor keeps its workspace from construction.
TEST(RigidRegressor, EvaluateDoesNotAllocate) {
  char error[1024] = "";
  MjModelPtr m(mj_loadXML(testing_util::ShippedModel("arm6.xml").c_str(),
                          nullptr, error, sizeof(error)));
  ASSERT_NE(m, nullptr) << error;
  const RigidTree tree(m.get());
  RigidRegressor y(tree);
  std::vector<double> q(m->nv, 0.3), qd(m->nv, -0.7), a(m->nv, 2.0);
  std::vector<double> row_major(m->nv * tree.param_count());
  double sink = 0;
  const long before = g_allocations.load();
  for (int k = 0; k < 1000; ++k) {
    q[0] = 1e-3 * k;
    sink += y.Evaluate(q.data(), qd.data(), qd.data(), a.data())(0, 0);
    y.EvaluateRowMajor(q.data(), qd.data(), a.data(), a.data(),
                       row_major.data());
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink + row_major[0]));
}

// The generic plant's array interface (what a plug-in calls each cycle):
// its pooled workspace is made on first use, then reused.
TEST(RigidRegressor, PlantArrayInterfaceDoesNotAllocate) {
  const auto plant = LoadPlant(testing_util::ShippedModel("spatial_arm3.xml"));
  const int n = plant->dof();
  std::vector<double> q(n, 0.3), qd(n, -0.7), a(n, 2.0);
  std::vector<double> y(n * plant->num_params()), m(n * n);
  const ParamVector theta = plant->theta_true();
  plant->EvalRegressor(q.data(), qd.data(), qd.data(), a.data(), y.data());
  const long before = g_allocations.load();
  for (int k = 0; k < 1000; ++k) {
    q[0] = 1e-3 * k;
    plant->EvalRegressor(q.data(), qd.data(), qd.data(), a.data(), y.data());
    plant->EvalInertia(q.data(), theta.data(), k % 2 == 0, m.data());
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(y[0] + m[0]));
}

INSTANTIATE_TEST_SUITE_P(Plants, EveryPlant,
                         ::testing::ValuesIn(testing_util::AllPlantCases()),
                         [](const auto& param_info) {
                           return param_info.param.plant;
                         });

}  // namespace
}  // namespace rfpt
