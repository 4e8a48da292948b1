add_executable(step_bench step_bench.cc)
target_link_libraries(step_bench PRIVATE rfpt_core benchmark::benchmark rfpt_warnings)

# ct through the plug-in ABI (plugins/ct_plugin.cc): step_bench loads it, so every
# per-controller row has a plugin-ct beside the built-in ct (method §12's overhead).
add_library(bench_ct_plugin MODULE plugins/ct_plugin.cc)
target_link_libraries(bench_ct_plugin PRIVATE rfpt_plugin_sdk rfpt_warnings)
set_target_properties(bench_ct_plugin PROPERTIES PREFIX "")
target_compile_definitions(step_bench PRIVATE
                           RFPT_BENCH_PLUGIN="$<TARGET_FILE:bench_ct_plugin>")
add_dependencies(step_bench bench_ct_plugin)

# A smoke run in ctest: every benchmark but the whole episodes, briefly.
if(BUILD_TESTING)
  add_test(NAME bench_smoke COMMAND step_bench --benchmark_min_time=0.002
           --benchmark_filter=-BM_Episode)
  set_tests_properties(bench_smoke PROPERTIES LABELS bench)
endif()

# The sweep machinery: runs/s, cycles/s and its overhead for --jobs 1 and 2.
add_executable(sweep_bench sweep_bench.cc)
target_link_libraries(sweep_bench PRIVATE rfpt_sweep rfpt_core benchmark::benchmark
                      rfpt_warnings)
if(BUILD_TESTING)
  add_test(NAME sweep_bench_smoke COMMAND sweep_bench --benchmark_filter=BM_Sweep/jobs:2
           --benchmark_min_time=0.001)
  set_tests_properties(sweep_bench_smoke PROPERTIES LABELS bench)
endif()

# Instruction counts under Callgrind (make bench-instr, tools/bench_instr.py).
add_executable(instr_bench instr_bench.cc)
target_link_libraries(instr_bench PRIVATE rfpt_core rfpt_warnings)
if(BUILD_TESTING AND NOT RFPT_SANITIZE)  # Valgrind cannot run an ASan binary
  # Two cases briefly under Callgrind; a repeated one must agree to 0.5 %.
  add_test(NAME bench_instr_smoke
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/bench_instr.py
                   $<TARGET_FILE:instr_bench> ${CMAKE_BINARY_DIR}/bench-instr-smoke
                   --cycles 2000 --cases bare,closed/rfpt-maidcr --max-repeat-deviation 0.005)
  set_tests_properties(bench_instr_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()
