# Fuzzing (docs/robustness.md). The targets' bodies (fuzz_entries.cpp) are
# built in every build and replayed over the kept regression inputs and the
# seed corpora by railcar_fuzz_regression_tests. The libFuzzer executables
# need clang and -DRAILCAR_FUZZ=ON in a build of their own (scripts/fuzz.sh):
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DRAILCAR_FUZZ=ON \
#     -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
option(RAILCAR_FUZZ "Build the libFuzzer targets (clang only)" OFF)

add_library(railcar_fuzz_entries STATIC fuzz_entries.cpp fuzz_app_entries.cpp)
target_link_libraries(railcar_fuzz_entries PUBLIC railcar_loader railcar_run railcar_measured railcar_case)

add_executable(railcar_fuzz_regression_tests fuzz_regression_test.cpp)
target_link_libraries(railcar_fuzz_regression_tests PRIVATE railcar_fuzz_entries GTest::gtest_main)
# The harmonic generator (track_params) and measured (assemblies using it) load from the build tree.
add_dependencies(railcar_fuzz_regression_tests railcar_plugin_harmonic railcar_plugin_measured)
target_compile_definitions(railcar_fuzz_regression_tests PRIVATE
  RAILCAR_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies"
  RAILCAR_BAD_INPUTS_DIR="${PROJECT_SOURCE_DIR}/tests/bad_inputs")
include(GoogleTest)
gtest_discover_tests(railcar_fuzz_regression_tests)

if(RAILCAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RAILCAR_FUZZ=ON needs clang (CC=clang-14 CXX=clang++-14)")
  endif()
  foreach(target assembly_text measured_csv track_params set_overrides out_folder plot_inputs rerun_record)
    add_executable(railcar_fuzz_${target} fuzz_${target}_main.cpp)
    target_link_libraries(railcar_fuzz_${target} PRIVATE railcar_fuzz_entries)
    target_link_options(railcar_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_compile_options(railcar_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    add_dependencies(railcar_fuzz_${target} railcar_plugin_harmonic railcar_plugin_measured)
  endforeach()
endif()
