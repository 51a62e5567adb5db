# measured: rail profiles from a CSV file, linearly interpolated.
add_library(railcar_measured STATIC measured.cpp)
target_include_directories(railcar_measured PUBLIC ${PROJECT_SOURCE_DIR}/plugins ${PROJECT_SOURCE_DIR}/include)
set_target_properties(railcar_measured PROPERTIES POSITION_INDEPENDENT_CODE ON)
