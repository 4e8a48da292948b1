// What the generic, registry-driven suites expect of each plant: the facts
// that differ from plant to plant (measured tracking bands, which entries of
// Θ scale how), one file per plant beside this one. A plant in the registry
// without an entry here fails the suites by name.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "coupled_vdp_expectations.h"
#include "planar_arm2_expectations.h"
#include "vdp_chain3_expectations.h"

namespace rfpt::testing_util {

// The expectations of the registry's plant `name`; throws naming it when it
// has none (a new plant needs its file here).
inline const PlantExpectations& ExpectationsOf(std::string_view name) {
  for (const PlantExpectations* e :
       {&kCoupledVdpExpectations, &kVdpChain3Expectations,
        &kPlanarArm2Expectations}) {
    if (e->plant == name) return *e;
  }
  throw std::out_of_range("no test expectations for plant \"" +
                          std::string(name) +
                          "\": add tests/plants/<name>_expectations.h");
}

}  // namespace rfpt::testing_util
