# Test plug-ins (method §12), each a C99 shared library (throwing,
# sdk_no_gains: C++) built against include/rfptbench/ alone: nothing of
# rfptbench is included or linked.
#   reference_controllers               ref-ct and ref-rfpt-maidcr, the built-in
#                                       ct and rfpt-maidcr through the ABI
#   reference_controllers_wrong_timing  the same with REF_PLUGIN_WRONG_TIMING:
#                                       observations used a cycle late
#   throwing                            C++ exceptions out of each function
#                                       and messages of two lines
#   sdk_no_gains                        C++ through plugin.hpp, no gains
#   the others                          one way each of being refused (or of
#                                       diverging), around a valid test PD
# RFPT_TEST_PLUGIN_DEFS (set in the parent scope) holds one compile definition
# per library, NAME_PLUGIN="path", for a test executable:
#   target_compile_definitions(t PRIVATE ${RFPT_TEST_PLUGIN_DEFS})
#   add_dependencies(t ${RFPT_TEST_PLUGIN_TARGETS})

function(rfpt_test_plugin target)
  add_library(${target} MODULE ${ARGN})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  set_target_properties(${target} PROPERTIES
    C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF PREFIX "")
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(${target} PRIVATE m)
endfunction()

rfpt_test_plugin(reference_controllers reference_controllers.c)
rfpt_test_plugin(reference_controllers_wrong_timing reference_controllers.c)
target_compile_definitions(reference_controllers_wrong_timing PRIVATE REF_PLUGIN_WRONG_TIMING)
rfpt_test_plugin(throwing throwing.cc)
rfpt_test_plugin(sdk_no_gains sdk_no_gains.cc)

# target → the definition naming its file
set(_plugins
  reference_controllers:REF_PLUGIN
  reference_controllers_wrong_timing:REF_WRONG_TIMING_PLUGIN
  bad_no_symbol:BAD_NO_SYMBOL_PLUGIN
  bad_abi:BAD_ABI_PLUGIN
  bad_dup_builtin:BAD_DUP_BUILTIN_PLUGIN
  dup_a:DUP_A_PLUGIN
  dup_b:DUP_B_PLUGIN
  bad_gain_min_max:BAD_GAIN_MIN_MAX_PLUGIN
  bad_gain_default:BAD_GAIN_DEFAULT_PLUGIN
  bad_gain_tune:BAD_GAIN_TUNE_PLUGIN
  bad_gain_name:BAD_GAIN_NAME_PLUGIN
  create_null:CREATE_NULL_PLUGIN
  compute_fails:COMPUTE_FAILS_PLUGIN
  nan_force:NAN_FORCE_PLUGIN
  throwing:THROWING_PLUGIN
  sdk_no_gains:SDK_NO_GAINS_PLUGIN)
set(_defs NOT_A_LIBRARY_PLUGIN="${CMAKE_CURRENT_SOURCE_DIR}/not_a_library.so")
set(_targets)
foreach(_entry IN LISTS _plugins)
  string(REPLACE ":" ";" _pair ${_entry})
  list(GET _pair 0 _target)
  list(GET _pair 1 _def)
  if(NOT TARGET ${_target})
    rfpt_test_plugin(${_target} ${_target}.c)
  endif()
  list(APPEND _defs ${_def}="$<TARGET_FILE:${_target}>")
  list(APPEND _targets ${_target})
endforeach()

set(RFPT_TEST_PLUGIN_DEFS ${_defs} PARENT_SCOPE)
set(RFPT_TEST_PLUGIN_TARGETS ${_targets} PARENT_SCOPE)
