# The periodic-response engine (core/studies/periodic/) on oscillators with
# known steady states (docs/periodic.md, "Checks").
# car_lanes_test.cpp: the car's period map in lanes against one at a time
# (the corrected car; its lane kernel from the build's kernel cache).
add_executable(railcar_periodic_tests shooting_test.cpp newton_picard_test.cpp stick_slip_stability_test.cpp periodic_generators_test.cpp poincare_section_test.cpp car_lanes_test.cpp)
target_link_libraries(railcar_periodic_tests PRIVATE railcar_studies GTest::gtest_main)
target_compile_definitions(railcar_periodic_tests PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")
include(GoogleTest)
gtest_discover_tests(railcar_periodic_tests PROPERTIES ENVIRONMENT "RAILCAR_CACHE_DIR=${PROJECT_BINARY_DIR}/kernel-cache")
