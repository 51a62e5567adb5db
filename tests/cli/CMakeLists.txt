# The railcar command end to end (docs/cli.md): the real executable, run as a
# child process, its outputs parsed.
add_executable(railcar_cli_tests run_test.cpp sweep_test.cpp sweep_grid_test.cpp safety_test.cpp signal_test.cpp
               no_shell_test.cpp every_assembly_test.cpp docs_and_analysis_test.cpp ride_test.cpp)
target_link_libraries(railcar_cli_tests PRIVATE railcar_app_io GTest::gtest_main Boost::headers)  # run_child: nm
# A plugin failing on purpose mid-run (a throwing or NaN law, an impossible rail).
railcar_add_plugin(test_plugin_cli_faults cli_faults_plugin.cpp)
set_target_properties(test_plugin_cli_faults PROPERTIES OUTPUT_NAME cli_faults
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_dependencies(railcar_cli_tests railcar railcar_plugin_harmonic railcar_plugin_defect test_plugin_cli_faults)
target_compile_definitions(railcar_cli_tests PRIVATE
  RAILCAR_EXE="$<TARGET_FILE:railcar>"
  RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies"
  RAILCAR_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  RAILCAR_PLUGIN_BUILD_DIR="$<TARGET_FILE_DIR:railcar_plugin_harmonic>"
  RAILCAR_FAULTS_PLUGIN="$<TARGET_FILE:test_plugin_cli_faults>"
  RAILCAR_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
include(GoogleTest)
# The compiled kernel's cache in the build tree, not ~/.cache.
gtest_discover_tests(railcar_cli_tests PROPERTIES ENVIRONMENT "RAILCAR_CACHE_DIR=${PROJECT_BINARY_DIR}/kernel-cache")

# The staged output folder in process (core/app/staged_output.hpp): the
# failures that cannot be arranged from outside (a rename that fails); the
# sweep's statistics over seeds against hand-computed values.
add_executable(railcar_app_io_tests staged_output_test.cpp seed_statistics_test.cpp)
target_link_libraries(railcar_app_io_tests PRIVATE railcar_app_io GTest::gtest_main)
target_compile_definitions(railcar_app_io_tests PRIVATE RAILCAR_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
gtest_discover_tests(railcar_app_io_tests)
