# libFuzzer targets (configured only with -DRFPT_FUZZ=ON and clang; `make fuzz`).
add_executable(scenario_fuzz scenario_fuzz.cc)
# rfpt_experiment: the scenario loaded with its plant (io/ reads it without one).
target_link_libraries(scenario_fuzz PRIVATE rfpt_sweep_spec rfpt_experiment rfpt_io rfpt_warnings)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
# A known toml++ defect is left out of UBSan's checks (the file says which and why).
foreach(lib rfpt_io rfpt_sweep_spec)
  target_compile_options(${lib} PRIVATE
    -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/ubsan_ignore.txt)
endforeach()
