#include "sim/closed_loop.h"

#include "control/registry.h"

namespace rfpt {

ClosedLoopRun RunClosedLoop(std::shared_ptr<const PlantModel> plant,
                            std::string_view controller, double duration,
                            bool disturbed, int record_every,
                            const ControllerGains& gains) {
  Scenario scenario = BuiltinScenario(disturbed, plant->path());
  scenario.duration = duration;
  scenario.gains = gains;
  const ControllerConfig config{plant->model()->opt.timestep, gains,
                                scenario.theta0};
  Episode episode(plant, scenario, MakeController(controller, config));
  ClosedLoopRun run;
  const long n_records = episode.total_cycles() / record_every + 1;
  run.time.reserve(static_cast<size_t>(n_records));
  run.error.reserve(static_cast<size_t>(n_records));
  while (!episode.done()) {
    const long n = episode.cycle();
    if (!episode.Step() && episode.cycle() == n)
      break;  // diverged at this cycle
    if (n % record_every == 0) {
      run.time.push_back(static_cast<double>(n) * episode.timestep());
      run.error.push_back(episode.controller().last().e);
    }
  }
  run.result = episode.Result();
  run.theta_end = episode.controller().theta_hat();
  return run;
}

}  // namespace rfpt
