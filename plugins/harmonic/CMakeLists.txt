# harmonic: AAR-style twist/roll and pitch/bounce, and the thesis' Section 5.1 input.
add_library(railcar_harmonic STATIC harmonic.cpp)
target_include_directories(railcar_harmonic PUBLIC ${PROJECT_SOURCE_DIR}/plugins ${PROJECT_SOURCE_DIR}/include)
set_target_properties(railcar_harmonic PROPERTIES POSITION_INDEPENDENT_CODE ON)
