// The test expectations of `planar_arm2`, the two-link arm (method §8.2).
#pragma once

#include "plant_expectations.h"

namespace rfpt::testing_util {

inline const PlantExpectations kPlanarArm2Expectations = {
    .plant = "planar_arm2",
    .eq1 = false,
    // `rfptbench compare -s arm-nominal --duration 2`: Θ̂_0 is 36.362 from
    // Θ_true, and what aidcr learns in 2 s (0.007) is small but not zero.
    .tracking = {{"pd", {5.284e-2, 0}},
                 {"ct", {2.181e-2, 0}},
                 {"aidcr", {2.177e-2, 36.35533}},
                 {"maidcr", {2.127e-2, 36.04705}},
                 {"rfpt", {3.439e-4, 0}},
                 {"rfpt-maidcr", {3.766e-4, 36.04205}},
                 {"slotine-li", {3.640e-3, 20.81743}}},
    // Every a_i is linear in the masses and in g, b_i in the damping.
    .scaled_entries = {{4, 2, 1e-12}, {1, 1, 1e-12}},
};

}  // namespace rfpt::testing_util
