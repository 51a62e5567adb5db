# Static equilibrium and modes (core/analysis/) against hand calculations and
# the reference's settled state (docs/validation.md, "Static equilibrium"); the
# stable-step estimate against hand calculations.
add_executable(railcar_analysis_tests equilibrium_test.cpp modes_test.cpp step_stability_test.cpp)
target_link_libraries(railcar_analysis_tests PRIVATE railcar_analysis GTest::gtest_main)
target_compile_definitions(railcar_analysis_tests PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")
include(GoogleTest)
gtest_discover_tests(railcar_analysis_tests)
