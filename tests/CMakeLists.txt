add_library(rfpt_test_main STATIC test_main.cc)
target_link_libraries(rfpt_test_main PUBLIC rfpt_core GTest::gtest GTest::gmock)

function(rfpt_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rfpt_test_main rfpt_warnings)
  target_compile_definitions(${name} PRIVATE RFPT_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

include(GoogleTest)
rfpt_test(plant_test plant_test.cc)
rfpt_test(model_loading_test model_loading_test.cc)
