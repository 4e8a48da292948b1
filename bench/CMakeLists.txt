add_executable(step_bench step_bench.cc)
target_link_libraries(step_bench PRIVATE rfpt_core benchmark::benchmark rfpt_warnings)

# A smoke run in ctest: every benchmark but the whole episodes, briefly.
if(BUILD_TESTING)
  add_test(NAME bench_smoke COMMAND step_bench --benchmark_min_time=0.002
           --benchmark_filter=-BM_Episode)
  set_tests_properties(bench_smoke PROPERTIES LABELS bench)
endif()
