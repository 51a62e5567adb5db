# The railcar command end to end (docs/cli.md): the real executable, run as a
# child process, its outputs parsed.
add_executable(railcar_cli_tests run_test.cpp sweep_test.cpp every_assembly_test.cpp)
target_link_libraries(railcar_cli_tests PRIVATE GTest::gtest_main Boost::headers)
add_dependencies(railcar_cli_tests railcar)
target_compile_definitions(railcar_cli_tests PRIVATE
  RAILCAR_EXE="$<TARGET_FILE:railcar>"
  RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies"
  RAILCAR_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
include(GoogleTest)
# The compiled kernel's cache in the build tree, not ~/.cache.
gtest_discover_tests(railcar_cli_tests PROPERTIES ENVIRONMENT "RAILCAR_CACHE_DIR=${PROJECT_BINARY_DIR}/kernel-cache")
