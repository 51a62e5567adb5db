# The periodic-response engine (core/studies/periodic/) on oscillators with
# known steady states (docs/periodic.md, "Checks").
add_executable(railcar_periodic_tests shooting_test.cpp newton_picard_test.cpp stick_slip_stability_test.cpp periodic_generators_test.cpp poincare_section_test.cpp)
target_link_libraries(railcar_periodic_tests PRIVATE railcar_studies GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(railcar_periodic_tests)
