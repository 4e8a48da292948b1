// The test expectations of `coupled_vdp`, the paper's pair (method §1–2).
#pragma once

#include "plant_expectations.h"

namespace rfpt::testing_util {

inline const PlantExpectations kCoupledVdpExpectations = {
    .plant = "coupled_vdp",
    .eq1 = true,
    // `rfptbench compare -s nominal --duration 2`.
    .tracking = {{"pd", {1.331e-1, 0}},
                 {"ct", {5.215e-2, 0}},
                 {"aidcr", {1.893e-3, 16.173}},
                 {"maidcr", {7.497e-3, 15.150}},
                 {"rfpt", {1.632e-3, 0}},
                 {"rfpt-maidcr", {7.008e-4, 15.060}},
                 {"slotine-li", {2.253e-3, 15.566}}},
    // Θ_i = (m, μ, μ·c, k, β, λ) per oscillator: m scales once, μ·c twice.
    .scaled_entries = {{0, 1, 0}, {2, 2, 0}},
};

}  // namespace rfpt::testing_util
