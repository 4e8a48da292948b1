# rfpt_render: headless videos of episodes (issue 6). OSMesa is the only GL library linked:
# MuJoCo finds its GL entry points through OSMesaGetProcAddress at mjr_makeContext.
find_package(Threads REQUIRED)
add_library(rfpt_render STATIC
  error_range.cc
  frame_pipeline.cc
  frame_renderer.cc
  osmesa_context.cc
  panel_renderer.cc
  render_context.cc
  render_video.cc
  scene.cc
  temp_output.cc
  video_writer.cc
  view_fit.cc
)
target_include_directories(rfpt_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rfpt_render
  PUBLIC rfpt_core
  PRIVATE PkgConfig::OSMESA PkgConfig::FFMPEG Threads::Threads rfpt_warnings)

add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE rfpt_render benchmark::benchmark rfpt_warnings)

if(BUILD_TESTING)
  # Its own main: tests/ (with the shared test main) is configured after this folder.
  include(GoogleTest)
  add_executable(render_test tests/render_test.cc tests/video_probe.cc tests/render_test_main.cc)
  target_link_libraries(render_test PRIVATE rfpt_render PkgConfig::FFMPEG GTest::gtest rfpt_warnings)
  target_compile_definitions(render_test PRIVATE RFPT_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  gtest_discover_tests(render_test DISCOVERY_TIMEOUT 60)

  # A smoke run in ctest: one 10-frame video; the numbers come from running it by hand.
  add_test(NAME render_bench_smoke
           COMMAND render_bench --benchmark_filter=draft/10 --benchmark_min_time=0.01)
  set_tests_properties(render_bench_smoke PROPERTIES LABELS bench TIMEOUT 60)
endif()
