# Framework tests: loader messages, assembler structure, the assembled listing
# car against the reference FUNCT, and every shipped assembly running.
add_executable(railcar_framework_tests
  loader_errors_test.cpp
  assembler_test.cpp
  body_component_test.cpp
  listing_derivative_test.cpp
  listing_run_test.cpp
  listing_run_b_test.cpp
  doc_example_test.cpp
  plugin_connector_test.cpp
  compiled_kernel_test.cpp
  assemblies_run_test.cpp
  run_failure_test.cpp
  run_step_checks_test.cpp
  file_text_test.cpp
  repeat_blocks_test.cpp
  consist_test.cpp
  shared_random_track_test.cpp)
railcar_uses_std_regex(repeat_blocks_test.cpp)  # tests/CMakeLists.txt: GCC 12's <regex> false positive
target_link_libraries(railcar_framework_tests PRIVATE railcar_loader railcar_run term_reference_lib
                      GTest::gtest_main)
target_compile_definitions(railcar_framework_tests PRIVATE
  RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies"
  RAILCAR_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  RAILCAR_WRITTEN_OUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/written_out")
include(GoogleTest)
# The plugin connector test loads the hydraulic_damper plugin from the build tree.
add_dependencies(railcar_framework_tests railcar_plugin_hydraulic_damper)
# The compiled kernel's cache (core/kernel/compiled_kernel.hpp) in the build tree, not ~/.cache.
gtest_discover_tests(railcar_framework_tests PROPERTIES ENVIRONMENT "RAILCAR_CACHE_DIR=${PROJECT_BINARY_DIR}/kernel-cache")

# The include layers (layering_check.cmake): no cycle between directories returns.
add_test(NAME source_layering COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.cmake)
# No source calls std::system or popen (no_shell_check.cmake), and that check fails on a planted call.
add_test(NAME source_no_shell COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/no_shell_check.cmake)
add_test(NAME source_no_shell_selftest
         COMMAND ${CMAKE_COMMAND} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/no_shell_check.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/no_shell_selftest -P ${CMAKE_CURRENT_SOURCE_DIR}/no_shell_check_selftest.cmake)
