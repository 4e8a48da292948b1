// The seven built-in controllers of method §5 for plant equations whose N and
// P are known only when the model loads (method §13's generic plant): the
// same algorithms as the fixed-size templates (inverse_dynamics.h, pd.h,
// slotine_li.h), each built-in definition's For<RunTimeSizes>, on the
// plant's array interface (control/plant_equations.h). Every buffer is sized
// here, when the run is built: a cycle allocates nothing (per-axis vectors
// are core/axes.h's inline AxisVector, N ≤ kMaxAxes; Θ̂ and the N × P
// regressors are allocated once). The shipped plants keep their fixed-size
// instantiations, the fast path; a test holds the two equal on them.
#pragma once

#include <memory>
#include <string_view>

namespace rfpt {

class Controller;
struct ControllerConfig;
class PlantEquations;

// The built-in `name` for `plant`, which must outlive the controller. Throws
// std::invalid_argument for a name that is not a built-in's, a plant with
// more than kMaxAxes axes, or what the fixed-size controllers refuse (an
// initial model of the wrong size, a bad timestep or gain).
std::unique_ptr<Controller> MakeRunTimeBuiltin(std::string_view name,
                                               const ControllerConfig& config,
                                               const PlantEquations& plant);

}  // namespace rfpt
