// Owning pointers for MuJoCo's model and data, and the error a model file
// raises.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>

namespace rfpt {

// A model file that cannot be used; the message names the file and the problem.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

}  // namespace rfpt
