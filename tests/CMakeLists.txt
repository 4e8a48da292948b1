add_library(rfpt_test_main STATIC test_main.cc)
target_link_libraries(rfpt_test_main PUBLIC rfpt_core GTest::gtest GTest::gmock)
target_compile_definitions(rfpt_test_main PRIVATE RFPT_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")

function(rfpt_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rfpt_test_main rfpt_warnings)
  target_compile_definitions(${name} PRIVATE RFPT_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

include(GoogleTest)

# The test plug-ins (C99, plugin.h only); sets RFPT_TEST_PLUGIN_DEFS and
# RFPT_TEST_PLUGIN_TARGETS.
add_subdirectory(plugins)

rfpt_test(plant_test plant_test.cc)
rfpt_test(model_loading_test model_loading_test.cc)
rfpt_test(rfpt_test rfpt_test.cc)
rfpt_test(tuner_test tuner_test.cc)
rfpt_test(controllers_test controllers_test.cc)
rfpt_test(allocation_test allocation_test.cc)
rfpt_test(bridge_test bridge_test.cc)
rfpt_test(scenario_test scenario_test.cc)
rfpt_test(metrics_test metrics_test.cc)
rfpt_test(divergence_test divergence_test.cc)
rfpt_test(signal_models_test signal_models_test.cc)
rfpt_test(plant_mismatch_test plant_mismatch_test.cc)
rfpt_test(arm_test arm_test.cc)
rfpt_test(rigid_regressor_test rigid_regressor_test.cc)
rfpt_test(rigid_model_checks_test rigid_model_checks_test.cc)
rfpt_test(rigid_plant_test rigid_plant_test.cc)
rfpt_test(run_time_controllers_test run_time_controllers_test.cc)
target_compile_definitions(rigid_plant_test PRIVATE RFPTBENCH_BIN="$<TARGET_FILE:rfptbench>")
add_dependencies(rigid_plant_test rfptbench)
rfpt_test(tune_test tune_test.cc)
target_link_libraries(tune_test PRIVATE rfpt_tune)
rfpt_test(sweep_test sweep_test.cc)
target_link_libraries(sweep_test PRIVATE rfpt_sweep)
rfpt_test(sweep_cli_test sweep_cli_test.cc)
target_link_libraries(sweep_cli_test PRIVATE rfpt_sweep)
target_compile_definitions(sweep_cli_test PRIVATE RFPTBENCH_BIN="$<TARGET_FILE:rfptbench>")
add_dependencies(sweep_cli_test rfptbench)
rfpt_test(leaderboard_test leaderboard_test.cc)
target_link_libraries(leaderboard_test PRIVATE rfpt_sweep)
target_compile_definitions(leaderboard_test PRIVATE RFPTBENCH_BIN="$<TARGET_FILE:rfptbench>")
add_dependencies(leaderboard_test rfptbench)
# Every number of a leaderboard.json recomputed from its stores in Python (method §10.1).
add_test(NAME leaderboard_check
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/leaderboard/check_leaderboard.py
                 $<TARGET_FILE:rfptbench> ${CMAKE_CURRENT_BINARY_DIR}/tmp/leaderboard_check)
set_tests_properties(leaderboard_check PROPERTIES TIMEOUT 300)
rfpt_test(tune_cli_test tune_cli_test.cc)
target_compile_definitions(tune_cli_test PRIVATE RFPTBENCH_BIN="$<TARGET_FILE:rfptbench>")
target_link_libraries(tune_cli_test PRIVATE rfpt_sweep)
add_dependencies(tune_cli_test rfptbench)
rfpt_test(scenario_names_test scenario_names_test.cc)
target_link_libraries(scenario_names_test PRIVATE rfpt_sweep)
target_compile_definitions(scenario_names_test PRIVATE RFPTBENCH_BIN="$<TARGET_FILE:rfptbench>")
add_dependencies(scenario_names_test rfptbench)
rfpt_test(cli_test cli_test.cc)
target_compile_definitions(cli_test PRIVATE RFPTBENCH_BIN="$<TARGET_FILE:rfptbench>")
add_dependencies(cli_test rfptbench)
rfpt_test(reliability_test reliability_test.cc)
target_compile_definitions(reliability_test PRIVATE RFPTBENCH_BIN="$<TARGET_FILE:rfptbench>")
add_dependencies(reliability_test rfptbench)
rfpt_test(reliability_stores_test reliability_stores_test.cc)
target_link_libraries(reliability_stores_test PRIVATE rfpt_sweep)
target_compile_definitions(reliability_stores_test PRIVATE RFPTBENCH_BIN="$<TARGET_FILE:rfptbench>")
add_dependencies(reliability_stores_test rfptbench)

# The paper's numbers on the coupled_vdp plant, unchanged since the plant-generic redesign.
add_test(NAME coupled_vdp_regression
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/check_coupled_vdp.py
                 $<TARGET_FILE:rfptbench> ${CMAKE_CURRENT_BINARY_DIR}/tmp/regression)
set_tests_properties(coupled_vdp_regression PROPERTIES TIMEOUT 120)

# make bench's table: which repetition a row shows.
add_test(NAME bench_table_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_bench_table.py)

# make bench-peers: tools/bench_peers.py on recorded tool outputs (no Scilab or Octave needed).
add_test(NAME bench_peers_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_bench_peers.py)

# bench/peers/'s Scilab and Octave loops against `rfptbench run` (0.2 s nominal, 4.1 s
# disturbed in Scilab); skipped unless make deps-peers has installed scilab-cli and octave.
add_test(NAME peers_agree_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_peers_agree.py
                 $<TARGET_FILE:rfptbench>)
set_tests_properties(peers_agree_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# The README's gain table, robustness keys, metrics and trace columns against describe --json
# (make docs rewrites the gain table).
add_test(NAME doc_tables_test
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/doc_tables.py --check
                 --rfptbench $<TARGET_FILE:rfptbench> ${PROJECT_SOURCE_DIR})

# trace = "hdf5" against trace.csv of the same runs, bit for bit (h5py, no C++ shared).
add_test(NAME hdf5_trace_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_hdf5_trace.py
                 $<TARGET_FILE:rfptbench>)

# make check-docs: no comment or document names a file or section that is not there.
add_test(NAME docs_refs_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_docs_refs.py)

if(RFPT_WITH_RENDER)  # the page shows videos
  # The figures and the results page, on a real short results folder.
  set(PAGE_RESULTS ${CMAKE_CURRENT_BINARY_DIR}/tmp/page_results)
  add_test(NAME page_results_setup
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/page/make_results.sh $<TARGET_FILE:rfptbench> ${PAGE_RESULTS})
  set_tests_properties(page_results_setup PROPERTIES FIXTURES_SETUP page_results)
  add_test(NAME figures_test
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/page/test_figures.py ${PAGE_RESULTS}
                   --chain ${PAGE_RESULTS}-chain3 --arm ${PAGE_RESULTS}-arm
                   --rigid ${PAGE_RESULTS})
  set_tests_properties(figures_test PROPERTIES FIXTURES_REQUIRED page_results FIXTURES_SETUP figures
                       ENVIRONMENT RFPTBENCH=$<TARGET_FILE:rfptbench>)
  add_test(NAME page_test
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/page/test_page.py ${PAGE_RESULTS}
                   ${CMAKE_BINARY_DIR}/artifacts/results_page.png --expect-videos 2 --video-seconds 2)
  set_tests_properties(page_test PROPERTIES FIXTURES_REQUIRED "page_results;figures" TIMEOUT 120
                       ENVIRONMENT RFPTBENCH=$<TARGET_FILE:rfptbench>)
endif()
# The test replaces the global operator new/delete with malloc/free; GCC 12 flags the pair
# it inlines from the standard library as mismatched although both sides are ours.
target_compile_options(allocation_test PRIVATE -Wno-mismatched-new-delete)

# The installed tree and the .deb, with the source tree hidden (issue: installable for
# cluster nodes).
add_test(NAME install_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(install_test PROPERTIES TIMEOUT 120 RESOURCE_LOCK cmake_install)

# The plug-in SDK (method §12) from an installed prefix only: the example controller
# examples/controllers/sliding_mode/ built against it, then compare, a sweep and a tune of it
# with the installed binary.
add_test(NAME sdk_install_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/install/test_sdk_install.py
                 ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(sdk_install_test PROPERTIES TIMEOUT 120 LABELS "sdk;install"
                     RESOURCE_LOCK cmake_install)

# A real one-node Slurm cluster (Debian's slurmctld, slurmd, munge; root): a sweep as a job
# array of 4 tasks through scripts/slurm/sweep.sh, merged, equal to a local run.
add_test(NAME slurm_test
         COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/test_slurm.sh $<TARGET_FILE:rfptbench>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/slurm)
set_tests_properties(slurm_test PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)

# Plug-in controllers (method §12) against the test plug-ins of tests/plugins/.
rfpt_test(plugin_test plugin_test.cc)
target_compile_definitions(plugin_test PRIVATE RFPTBENCH_BIN="$<TARGET_FILE:rfptbench>"
                           ${RFPT_TEST_PLUGIN_DEFS})
add_dependencies(plugin_test rfptbench ${RFPT_TEST_PLUGIN_TARGETS})
