# hydraulic_damper: linear damper with blow-off (force law and its validated options).
add_library(railcar_hydraulic_damper STATIC hydraulic_damper.cpp)
target_include_directories(railcar_hydraulic_damper PUBLIC ${PROJECT_SOURCE_DIR}/plugins)
set_target_properties(railcar_hydraulic_damper PROPERTIES POSITION_INDEPENDENT_CODE ON)
