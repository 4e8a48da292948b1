add_executable(step_bench step_bench.cc)
target_link_libraries(step_bench PRIVATE rfpt_core benchmark::benchmark rfpt_warnings)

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
