# The Python module rfptbench (README, "From Python"): the compiled half _rfptbench (pybind11,
# for /usr/bin/python3) and the pure-Python package around it, laid out as the package
# build/python/rfptbench/ (PYTHONPATH=build/python) and installed under
# <prefix>/lib/python3/dist-packages/rfptbench/ (Debian's path for python3 modules).
set(RFPT_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/rfptbench)
set(RFPT_PYTHON_INSTALL_DIR lib/python3/dist-packages/rfptbench)  # not multiarch

# NO_EXTRAS: no LTO of the module (its link stays quick), no stripping.
pybind11_add_module(_rfptbench MODULE NO_EXTRAS src/module.cc src/python_controller.cc)
target_link_libraries(_rfptbench PRIVATE rfpt_core rfpt_sweep rfpt_warnings)
set_target_properties(_rfptbench PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RFPT_PYTHON_PACKAGE})

set(RFPT_PYTHON_SOURCES rfptbench/__init__.py)
foreach(f ${RFPT_PYTHON_SOURCES})
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/${f} COPYONLY)
endforeach()

install(TARGETS _rfptbench LIBRARY DESTINATION ${RFPT_PYTHON_INSTALL_DIR})
install(FILES ${RFPT_PYTHON_SOURCES} DESTINATION ${RFPT_PYTHON_INSTALL_DIR})

if(BUILD_TESTING)
  # python/tests/ with Debian's pytest, the CLI binary as the oracle of run() (about 20 s).
  add_test(NAME python_test
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
                   PYTHONDONTWRITEBYTECODE=1 RFPTBENCH_CLI=$<TARGET_FILE:rfptbench>
                   --unset=RFPTBENCH_PLUGINS
                   /usr/bin/python3 -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_test PROPERTIES TIMEOUT 180 LABELS python)
endif()
