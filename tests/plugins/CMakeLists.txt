# Unit tests of the track-input generators and the hydraulic damper (plugins/).
# term_reference_lib (tests/reference) is the reference port the term_random and
# harmonic tests compare against.
add_executable(railcar_plugin_tests
  fra_psd_test.cpp
  harmonic_test.cpp
  defect_test.cpp
  measured_test.cpp
  term_random_test.cpp
  hydraulic_damper_test.cpp)
target_link_libraries(railcar_plugin_tests PRIVATE
  railcar_fra_psd railcar_defect railcar_harmonic railcar_measured railcar_term_random railcar_hydraulic_damper
  term_reference_lib GTest::gtest_main)
include(GoogleTest)
# The Welch tests build 2^20-point profiles: a minute of discovery headroom on a loaded machine.
gtest_discover_tests(railcar_plugin_tests DISCOVERY_TIMEOUT 60)
