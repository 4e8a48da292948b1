// A test plug-in written with the C++ layer (rfptbench/plugin.hpp): "sdk-zero",
// a zero force and no gains (Define<T>(name, description)); with
// $RFPT_TEST_THROW=reset its Reset throws, which plugin.hpp lets through and
// rfptbench stops the run on.
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "rfptbench/plugin.hpp"

namespace {

class Zero : public rfptbench::Controller {
 public:
  Zero(const rfpt_plant_view& plant, const double* /*gains*/)
      : n_axes_(plant.n_axes) {}
  void Reset() override {
    const char* mode = std::getenv("RFPT_TEST_THROW");
    if (mode != nullptr && std::strcmp(mode, "reset") == 0)
      throw std::runtime_error("sdk reset throws");
  }
  int Compute(const rfpt_observation& /*obs*/, rfpt_output& out) override {
    for (int i = 0; i < n_axes_; ++i) out.force[i] = 0;
    return 0;
  }
  void Advance() override {}

 private:
  int n_axes_;
};

}  // namespace

RFPT_PLUGIN_CONTROLLERS(rfptbench::Define<Zero>(
    "sdk-zero", "test plug-in: a zero force through plugin.hpp, no gains"))
