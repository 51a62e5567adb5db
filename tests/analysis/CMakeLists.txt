# Static equilibrium, modes, frequency response, the rest start, the corrected
# physics and the alternative layouts (core/analysis/, assemblies/) against hand
# calculations and the reference's settled state (docs/validation.md, "Static equilibrium");
# the stable-step estimate against hand calculations.
add_executable(railcar_analysis_tests equilibrium_test.cpp modes_test.cpp frequency_response_test.cpp
               rest_start_test.cpp ramp_in_test.cpp corrected_physics_test.cpp layouts_test.cpp
               step_stability_test.cpp axle_layouts_test.cpp variable_wedge_car_test.cpp
               articulated_and_consist_test.cpp declared_kinds_test.cpp amplitude_linearisation_test.cpp
               stepped_sweep_test.cpp rest_gaps_test.cpp
               klingel_test.cpp wickens_test.cpp declared_groups_test.cpp nonlinear_critical_speed_test.cpp
               hopper_3d_test.cpp alignment_step_test.cpp track_geometry_test.cpp curving_test.cpp
               rest_cache_test.cpp beyond_table_probe_test.cpp elastic_track_test.cpp)
# declared_kinds_test reads the history channels and case columns (railcar_plotting, railcar_case);
# modes_test and frequency_response_test call the commands in process (railcar_cli).
target_link_libraries(railcar_analysis_tests PRIVATE railcar_analysis railcar_studies railcar_cli
                      railcar_harmonic GTest::gtest_main)
target_compile_definitions(railcar_analysis_tests PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")
include(GoogleTest)
# The compiled kernel's cache (core/kernel/compiled_kernel.hpp) in the build tree, not ~/.cache.
gtest_discover_tests(railcar_analysis_tests PROPERTIES ENVIRONMENT "RAILCAR_CACHE_DIR=${PROJECT_BINARY_DIR}/kernel-cache")
