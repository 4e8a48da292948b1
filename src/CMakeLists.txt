# rfpt_core: plant, controllers, simulation. Knows MuJoCo and Eigen, nothing of the CLI.
add_library(rfpt_core STATIC
  plant/plant.cc
  control/gains.cc
  control/registry.cc
  plants/vdp/eq1_oracle.cc
  plants/vdp/vdp_plant.cc
  plants/registry.cc
  sim/mujoco_errors.cc
  sim/hooks.cc
  sim/scenario.cc
  sim/metrics.cc
  sim/atomic_file.cc
  sim/trace.cc
  sim/episode.cc
  sim/scenario_file.cc
  sim/report.cc
  sim/batch.cc
  sim/validate.cc
)
target_include_directories(rfpt_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rfpt_core PUBLIC mujoco::mujoco Eigen3::Eigen PRIVATE PkgConfig::TOMLPP rfpt_warnings)
target_compile_definitions(rfpt_core PUBLIC RFPT_DEFAULT_DATA_DIR="${RFPT_DATA_DIR}")

add_executable(rfptbench
  cli/main.cc
  cli/common.cc
  cli/progress.cc
  cli/list_command.cc
  cli/run_command.cc
  cli/compare_command.cc
  cli/validate_command.cc
  cli/render_command.cc
  cli/describe_command.cc
)
target_link_libraries(rfptbench PRIVATE rfpt_core rfpt_render CLI11::CLI11 rfpt_warnings)
