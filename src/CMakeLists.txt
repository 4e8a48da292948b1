# One library per concern, each linking only what it needs (see README, "How it is built"):
#   rfpt_axes        the run-time sized axis and parameter vectors (core/axes.h; Eigen only),
#                    below the controllers and the plants alike
#   rfpt_control     controllers generic in N × P, gains, the controller registry (Eigen only)
#   rfpt_plugin      plug-in controllers (method §12): loading libraries, the ABI adapter;
#                    (rfpt_plugin_sdk, the ABI header alone, is defined in the top folder)
#   rfpt_plant       the Plant interface, the MuJoCo callback bridge, MuJoCo error handling
#   rfpt_plants      the plants (src/plants/<family>/) and the plant registry
#   rfpt_sim         scenarios, the Episode loop, metrics
#   rfpt_io          the strict TOML reader, scenario files read without a plant and then
#                    bound to the one a caller supplies, tuned-gain files, --set, the data
#                    directory; trace CSV, summaries (JSON/CSV/Markdown), atomic files; it
#                    does not link the plants (nor compile a model)
#   rfpt_experiment  a scenario file loaded with its model's plant (the plant registry, a
#                    process-wide cache), run specs and set-up (duration, seeds, lists of
#                    scenarios), run ids, the one resumable evaluator, batches, the
#                    describe document
#   rfpt_paper       the paper's claims (validate)
#   rfpt_sweep_spec  the sweep file and its resolved runs (no SQLite: the fuzz build has it)
#   rfpt_sweep       sweeps: the SQLite store, statistics, reports (method §10)
#   rfpt_tune        fair tuning: the search (NLopt), the experiment, its reports (method §11)
# A compute node needs none of render/ (RFPT_WITH_RENDER=OFF leaves OSMesa and FFmpeg out).
set(RFPT_SRC ${CMAKE_CURRENT_SOURCE_DIR})

function(rfpt_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${RFPT_SRC})
  target_link_libraries(${name} PRIVATE rfpt_warnings)
endfunction()

add_library(rfpt_axes INTERFACE)
target_include_directories(rfpt_axes INTERFACE ${RFPT_SRC})
target_link_libraries(rfpt_axes INTERFACE Eigen3::Eigen)

rfpt_library(rfpt_control control/gains.cc control/registry.cc
             control/run_time_controllers.cc)
target_link_libraries(rfpt_control PUBLIC rfpt_axes Eigen3::Eigen)

rfpt_library(rfpt_plugin plugin/plugin_library.cc plugin/plugin_controller.cc)
target_link_libraries(rfpt_plugin PUBLIC rfpt_control rfpt_plugin_sdk PRIVATE ${CMAKE_DL_LIBS})

rfpt_library(rfpt_plant plant/plant.cc plant/hooks.cc plant/mujoco_errors.cc)
target_link_libraries(rfpt_plant PUBLIC rfpt_axes rfpt_control mujoco::mujoco Eigen3::Eigen)

rfpt_library(rfpt_plants plants/registry.cc plants/vdp/vdp_plant.cc plants/vdp/eq1_oracle.cc
  plants/planar_arm2/arm_plant.cc plants/rigid/rigid_regressor.cc
  plants/rigid/rigid_model_checks.cc plants/rigid/rigid_plant.cc)
target_link_libraries(rfpt_plants PUBLIC rfpt_plant rfpt_control)

rfpt_library(rfpt_sim sim/scenario.cc sim/metrics.cc sim/episode.cc sim/stop.cc
  sim/signal_models.cc)
target_link_libraries(rfpt_sim PUBLIC rfpt_plant rfpt_control)

rfpt_library(rfpt_io io/atomic_file.cc io/trace.cc io/report.cc io/json_check.cc
  io/metadata.cc io/toml_parse.cc io/schema_reader.cc io/overrides.cc
  io/robustness_keys.cc io/scenario_sections.cc io/scenario_file.cc io/data_dir.cc
  io/tuned_gains.cc io/hdf5_trace.cc)
target_link_libraries(rfpt_io PRIVATE HDF5::HDF5)  # trace = "hdf5" (io/hdf5_trace.*)
if(RFPT_FUZZ)
  # toml++ compiled into this library, instrumented, instead of Debian's shared one.
  target_link_libraries(rfpt_io PUBLIC rfpt_sim)
  target_compile_definitions(rfpt_io PRIVATE TOML_HEADER_ONLY=1)
else()
  target_link_libraries(rfpt_io PUBLIC rfpt_sim PRIVATE PkgConfig::TOMLPP)
endif()
target_compile_definitions(rfpt_io PUBLIC RFPT_DEFAULT_DATA_DIR="${RFPT_DATA_DIR}"
                           PRIVATE RFPT_INSTALL_DATA_RELATIVE="${RFPT_INSTALL_DATA_RELATIVE}")

rfpt_library(rfpt_experiment experiment/batch.cc experiment/parallel.cc experiment/run_id.cc
  experiment/evaluate.cc experiment/plant_cache.cc experiment/load_scenario.cc
  experiment/run_setup.cc experiment/describe.cc)
target_link_libraries(rfpt_experiment PUBLIC rfpt_io rfpt_sim rfpt_plants)

rfpt_library(rfpt_paper paper/validate.cc)
target_link_libraries(rfpt_paper PUBLIC rfpt_experiment)

# Everything but the CLI and render/, for tests and benchmarks.
add_library(rfpt_core INTERFACE)
target_link_libraries(rfpt_core INTERFACE rfpt_paper rfpt_experiment rfpt_io rfpt_sim
                      rfpt_plants rfpt_plant rfpt_plugin rfpt_control)

rfpt_library(rfpt_sweep_spec sweep/sweep_file.cc sweep/sweep.cc)
if(RFPT_FUZZ)
  target_link_libraries(rfpt_sweep_spec PUBLIC rfpt_experiment rfpt_io rfpt_sim rfpt_plugin)
  target_compile_definitions(rfpt_sweep_spec PRIVATE TOML_HEADER_ONLY=1)
else()
  target_link_libraries(rfpt_sweep_spec PUBLIC rfpt_experiment rfpt_io rfpt_sim rfpt_plugin
                        PRIVATE PkgConfig::TOMLPP)
endif()

if(RFPT_FUZZ)
  return()
endif()

# Sweeps (method §10): specs, the SQLite store, statistics, reports.
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
rfpt_library(rfpt_sweep sweep/store.cc sweep/stats.cc sweep/sweep_report.cc sweep/run_sweep.cc
  sweep/merge.cc sweep/input_errors.cc sweep/leaderboard.cc)
target_link_libraries(rfpt_sweep PUBLIC rfpt_sweep_spec rfpt_experiment rfpt_io rfpt_sim PRIVATE
                      PkgConfig::TOMLPP PkgConfig::SQLITE3)
target_compile_definitions(rfpt_sweep PRIVATE RFPT_VERSION="${PROJECT_VERSION}")

# Fair tuning (method §11): NLopt's derivative-free search over a controller's gains.
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
rfpt_library(rfpt_tune tune/tuner.cc tune/tuning.cc tune/tune_report.cc tune/objective.cc
             tune/pareto.cc)
target_link_libraries(rfpt_tune PUBLIC rfpt_sweep rfpt_experiment PRIVATE PkgConfig::NLOPT)

add_executable(rfptbench
  cli/main.cc
  cli/common.cc
  cli/progress.cc
  cli/list_command.cc
  cli/run_command.cc
  cli/compare_command.cc
  cli/validate_command.cc
  cli/describe_command.cc
  cli/sweep_command.cc
  cli/tune_command.cc
  cli/leaderboard_command.cc
  $<IF:$<BOOL:${RFPT_WITH_RENDER}>,cli/render_command.cc,cli/render_unavailable.cc>
)
target_link_libraries(rfptbench PRIVATE rfpt_core rfpt_sweep rfpt_tune CLI11::CLI11 rfpt_warnings)
target_compile_definitions(rfptbench PRIVATE RFPT_VERSION="${PROJECT_VERSION}")
if(RFPT_WITH_RENDER)
  target_link_libraries(rfptbench PRIVATE rfpt_render)
  target_compile_definitions(rfptbench PRIVATE RFPT_WITH_RENDER=1)
else()
  target_compile_definitions(rfptbench PRIVATE RFPT_WITH_RENDER=0)
endif()
