# A controller plug-in built outside rfptbench, against an installed rfptbench only:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<rfptbench's prefix>   (not needed for /usr)
#   cmake --build build
#   rfptbench --plugin build/libsliding_mode.so compare -c sliding-mode,rfpt-maidcr
cmake_minimum_required(VERSION 3.25)
project(sliding_mode LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The header-only SDK: rfptbench/plugin.h and plugin.hpp, nothing to link.
find_package(rfptbench CONFIG REQUIRED)

# MODULE: a library to be loaded at run time, never linked (libsliding_mode.so).
add_library(sliding_mode MODULE sliding_mode.cc)
target_link_libraries(sliding_mode PRIVATE rfptbench::plugin)
target_compile_features(sliding_mode PRIVATE cxx_std_17)
target_compile_options(sliding_mode PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
# Of this library's own symbols only rfpt_plugin_controllers is exported (the macro marks it
# visible); what rfptbench looks up is that one.
set_target_properties(sliding_mode PROPERTIES CXX_VISIBILITY_PRESET hidden
                                              VISIBILITY_INLINES_HIDDEN ON)
