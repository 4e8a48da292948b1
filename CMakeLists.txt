cmake_minimum_required(VERSION 3.25)
project(rfptbench VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(RFPT_WITH_RENDER "Build render/ (OSMesa, FFmpeg) and rfptbench render" ON)
option(RFPT_FUZZ "Build only the libFuzzer targets (clang; see tests/fuzz/README.md)" OFF)
option(RFPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RFPT_WITH_PYTHON "Build the Python module rfptbench (python/; pybind11, /usr/bin/python3)"
       ON)

# Every dependency from Debian's packages, found the normal way.
find_package(mujoco 2.2.2 CONFIG REQUIRED)  # needs libqhull-dev installed too
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)  # libhdf5-dev: trace = "hdf5"
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
if(RFPT_FUZZ)
  # The fuzz build instruments our code and toml++'s parser (header-only here, see
  # src/io/toml_parse.h); nothing else is built.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RFPT_FUZZ needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(RFPT_WITH_RENDER OFF)
  set(BUILD_TESTING OFF)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
else()
  find_package(GTest CONFIG REQUIRED)
  find_package(benchmark CONFIG REQUIRED)
  find_package(CLI11 CONFIG REQUIRED)
endif()
if(RFPT_FUZZ OR RFPT_SANITIZE)
  # An ASan-instrumented module cannot be loaded into an uninstrumented python3.
  set(RFPT_WITH_PYTHON OFF)
endif()
if(RFPT_WITH_PYTHON)
  # Debian's pybind11 for Debian's interpreter (not whichever python3 comes first in PATH).
  set(PYBIND11_FINDPYTHON ON)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the module is for")
  find_package(pybind11 2.10 CONFIG REQUIRED)
  # The module is a shared object holding the static rfpt_* libraries, so they are compiled
  # as position-independent code; without semantic interposition their calls stay direct
  # and inlinable as in the executable's code.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()
if(RFPT_WITH_RENDER)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
endif()

# Warnings as errors for our own code only (dependencies come in as system headers).
# -Wno-restrict: GCC 12 reports false positives for `"literal" + std::string` (GCC bug 105329).
add_library(rfpt_warnings INTERFACE)
target_compile_options(rfpt_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

if(RFPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the binaries look for the shipped models/, scenarios/ and sweeps/: $RFPTBENCH_DATA_DIR,
# else the installed share/rfptbench next to the binary (bin/../share/rfptbench), else this
# source tree (a build that is not installed).
include(GNUInstallDirs)
set(RFPT_DATA_DIR "${PROJECT_SOURCE_DIR}" CACHE PATH "Folder holding models/ and scenarios/")
file(RELATIVE_PATH RFPT_INSTALL_DATA_RELATIVE "/prefix/${CMAKE_INSTALL_BINDIR}"
     "/prefix/${CMAKE_INSTALL_DATADIR}/rfptbench")

# The plug-in SDK (method §12): the ABI header and its C++ layer, header-only, depending on
# nothing. In-tree code links rfpt_plugin_sdk (or its alias rfptbench::plugin); installed, it
# is find_package(rfptbench CONFIG)'s rfptbench::plugin (see the install rules below).
add_library(rfpt_plugin_sdk INTERFACE)
add_library(rfptbench::plugin ALIAS rfpt_plugin_sdk)
target_sources(rfpt_plugin_sdk INTERFACE
  FILE_SET HEADERS BASE_DIRS include
  FILES include/rfptbench/plugin.h include/rfptbench/plugin.hpp)
set_target_properties(rfpt_plugin_sdk PROPERTIES EXPORT_NAME plugin)

add_subdirectory(src)
if(RFPT_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

include(CTest)
add_subdirectory(bench)
if(RFPT_WITH_RENDER)
  add_subdirectory(render)
endif()
if(RFPT_WITH_PYTHON)
  add_subdirectory(python)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# cmake --install build --prefix P: P/bin/rfptbench and P/share/rfptbench/{models,scenarios,
# sweeps,tools}, and the plug-in SDK (below); cpack (in build/) makes a .deb of the same.
install(TARGETS rfptbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY models scenarios sweeps DESTINATION ${CMAKE_INSTALL_DATADIR}/rfptbench)
install(PROGRAMS tools/figures.py tools/make_page.py tools/sweep_figures.py tools/tune_figures.py
        tools/leaderboard_figures.py tools/pareto_figure.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/rfptbench/tools)
install(FILES tools/rfpt_describe.py tools/figure_style.py tools/plant_labels.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/rfptbench/tools)
install(DIRECTORY scripts/slurm DESTINATION ${CMAKE_INSTALL_DATADIR}/rfptbench/scripts
        USE_SOURCE_PERMISSIONS OPTIONAL)
# The plug-in SDK: P/include/rfptbench/plugin.h{,pp} and the CMake package in
# P/share/cmake/rfptbench (architecture-independent: the target is header-only), so that an
# out-of-tree controller (examples/controllers/sliding_mode/) does
# find_package(rfptbench CONFIG REQUIRED) and links rfptbench::plugin.
include(CMakePackageConfigHelpers)
set(RFPT_CMAKE_PACKAGE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/rfptbench)
install(TARGETS rfpt_plugin_sdk EXPORT rfptbenchTargets
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT rfptbenchTargets NAMESPACE rfptbench:: DESTINATION ${RFPT_CMAKE_PACKAGE_DIR})
set(RFPT_CONFIG_EXECUTABLE ${CMAKE_INSTALL_BINDIR}/rfptbench)
configure_package_config_file(cmake/rfptbenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rfptbenchConfig.cmake
  INSTALL_DESTINATION ${RFPT_CMAKE_PACKAGE_DIR}
  PATH_VARS RFPT_CONFIG_EXECUTABLE)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rfptbenchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/rfptbenchConfig.cmake
              ${PROJECT_BINARY_DIR}/rfptbenchConfigVersion.cmake
        DESTINATION ${RFPT_CMAKE_PACKAGE_DIR})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rfptbench)
set(CPACK_PACKAGE_CONTACT "rfptbench maintainers <rfptbench@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "RFPT/AIDCR controllers against baselines on MuJoCo plants: benchmarks, sweeps, videos")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends: from the libraries the binary links
# ... and what the installed tools (figures, page, sweep and tune figures) import.
# The Python module (python/) needs NumPy, pandas and the interpreter it was compiled for.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-matplotlib, python3-numpy, python3-pandas")
if(RFPT_WITH_PYTHON)
  string(REGEX MATCH "^[0-9]+\\.[0-9]+" RFPT_PY_MINOR "${Python_VERSION}")
  math(EXPR RFPT_PY_NEXT "${Python_VERSION_MINOR} + 1")
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS
         ", python3 (>= ${RFPT_PY_MINOR}), python3 (<< ${Python_VERSION_MAJOR}.${RFPT_PY_NEXT})")
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
