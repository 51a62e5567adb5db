# fra_psd: FRA classes 1-6 random track from the Hamid-Yang PSDs (docs/track-inputs.md).
add_library(railcar_fra_psd STATIC fra_psd.cpp)
target_include_directories(railcar_fra_psd PUBLIC ${PROJECT_SOURCE_DIR}/plugins ${PROJECT_SOURCE_DIR}/include)
# Eigen's (unsupported, header-only) FFT with its kissfft back end tabulates the profile.
target_link_libraries(railcar_fra_psd PRIVATE Eigen3::Eigen)
# Headers are included as "<plugin>/<plugin>.hpp" (tests/reference has its own term_random.hpp).
# Will be wrapped as a Boost.DLL plugin: position-independent from the start.
set_target_properties(railcar_fra_psd PROPERTIES POSITION_INDEPENDENT_CODE ON)
