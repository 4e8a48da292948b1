// The test expectations of `vdp_chain3`, three oscillators (method §8.1).
#pragma once

#include "plant_expectations.h"

namespace rfpt::testing_util {

inline const PlantExpectations kVdpChain3Expectations = {
    .plant = "vdp_chain3",
    .eq1 = true,
    // `rfptbench compare -s chain3-nominal --duration 2`.
    .tracking = {{"pd", {1.412e-1, 0}},
                 {"ct", {5.465e-2, 0}},
                 {"aidcr", {2.952e-3, 18.124}},
                 {"maidcr", {8.799e-3, 16.246}},
                 {"rfpt", {1.755e-3, 0}},
                 {"rfpt-maidcr", {7.919e-4, 16.181}},
                 {"slotine-li", {3.438e-3, 16.876}}},
    // Θ_i = (m, μ, μ·c, k, β, λ) per oscillator: m scales once, μ·c twice.
    .scaled_entries = {{0, 1, 0}, {2, 2, 0}},
};

}  // namespace rfpt::testing_util
