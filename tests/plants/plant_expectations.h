// The shape of one plant's test expectations (tests/plants/expectations.h
// looks them up by plant name): the facts the generic, registry-driven suites
// need that differ from plant to plant.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace rfpt::testing_util {

// rms_e and ‖Θ̂ − Θ‖ of one controller after 2 s on the plant's nominal
// scenario (`rfptbench compare -s <nominal> --duration 2`).
struct Measured {
  double rms_e;
  double theta_err;  // 0: not adaptive, Θ̂ stays Θ̂_0
};

// Θ_true(index) of the plant with every physical parameter scaled by s is
// s^degree times the unscaled one, to `tolerance` (absolute; 0: exactly).
struct ScaledEntry {
  int index;
  int degree;
  double tolerance;
};

struct PlantExpectations {
  std::string_view plant;  // the registry's name
  // Eq. 1's van der Pol family: the eq. 1 suites (plant_test.cc) run on it.
  bool eq1 = false;
  // By controller name: the bands of controllers_test.cc's TracksAsMeasured.
  std::map<std::string, Measured, std::less<>> tracking;
  // Θ layout facts under [plant] scale (plant_mismatch_test.cc).
  std::vector<ScaledEntry> scaled_entries;
};

}  // namespace rfpt::testing_util
