# railcar components: parameter schemas, bodies, connector force laws and the
# registration table (docs/components.md).
add_library(railcar_components STATIC
  bodies/body_model.cpp
  bodies/flexible_carbody.cpp
  bodies/flexible_carbody_2b.cpp
  bodies/lateral_flexible_carbody.cpp
  bodies/lateral_truck_bodies.cpp
  bodies/lateral_wheelset.cpp
  bodies/rigid_carbody.cpp
  bodies/rigid_bodies.cpp
  connectors/connector_types.cpp
  connectors/row_kinematics.cpp
  connectors/wheel_rail_profile.cpp
  connectors/wheel_rail_elastic.cpp
  constraints/sideframe_on_wheelsets.cpp
  registry.cpp
  schema/components_doc.cpp
  schema/number_format.cpp
  schema/solver_schema.cpp)
target_include_directories(railcar_components PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcar_components PUBLIC Eigen3::Eigen railcar_contact)

add_executable(railcar_components_doc schema/components_doc_main.cpp)
target_link_libraries(railcar_components_doc PRIVATE railcar_components)
