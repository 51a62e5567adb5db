# The bad-input corpus (docs/robustness.md): expect.txt lists each broken file
# and the message it must give, through load_assembly and through the railcar
# command (exit status 2, no output directory). The fuzzers' crash inputs are
# kept in tests/fuzz/regressions and run by railcar_fuzz_regression_tests.
add_executable(railcar_bad_inputs_tests bad_inputs_test.cpp)
target_link_libraries(railcar_bad_inputs_tests PRIVATE railcar_loader railcar_run railcar_util GTest::gtest_main)  # run_child
# The measured track generator is loaded on demand from the build tree's plugin folder.
add_dependencies(railcar_bad_inputs_tests railcar railcar_plugin_measured)
target_compile_definitions(railcar_bad_inputs_tests PRIVATE
  RAILCAR_EXE="$<TARGET_FILE:railcar>"
  RAILCAR_BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(railcar_bad_inputs_tests PROPERTIES ENVIRONMENT "RAILCAR_CACHE_DIR=${PROJECT_BINARY_DIR}/kernel-cache")

# The generated corpus: one mutation per numeric key of the listing car and its
# truck file, the outcome decided from the key's schema (mutation_test.cpp).
add_executable(railcar_mutation_tests mutation_test.cpp)
target_link_libraries(railcar_mutation_tests PRIVATE railcar_loader railcar_run GTest::gtest_main)
target_compile_definitions(railcar_mutation_tests PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")
railcar_uses_std_regex(mutation_test.cpp bad_inputs_test.cpp)
# One ctest test for the whole corpus: 1 341 cases as separate processes cost
# minutes under the sanitizers for nothing (a failure still names its case).
add_test(NAME bad_input_mutations COMMAND railcar_mutation_tests)
