# Unit tests of the component force laws, bodies and schemas, against
# hand-computed numbers (every regime of issue 3).
add_executable(railcar_component_tests
  clearance_spring_test.cpp
  sidebearer_test.cpp
  constant_contact_sidebearer_test.cpp
  slider_friction_test.cpp
  describing_function_test.cpp
  stucki_damper_test.cpp
  variable_friction_wedge_test.cpp
  control_spring_wedge_test.cpp
  articulation_test.cpp
  coupler_test.cpp
  wheelset_creep_test.cpp
  wheel_rail_profile_test.cpp
  wheel_rail_profile_loads_test.cpp
  wheel_rail_profile_gravity_test.cpp
  wheel_rail_elastic_test.cpp
  track_relative_test.cpp
  wheel_pair_forces_test.cpp
  truck_lateral_laws_test.cpp
  bump_stop_test.cpp
  contact_test.cpp
  bodies_test.cpp
  sideframe_tie_test.cpp
  registry_test.cpp
  components_doc_test.cpp
  number_format_test.cpp)
target_link_libraries(railcar_component_tests PRIVATE railcar_components GTest::gtest_main)
target_compile_definitions(railcar_component_tests PRIVATE RAILCAR_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")
include(GoogleTest)
gtest_discover_tests(railcar_component_tests)
