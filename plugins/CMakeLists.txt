# Track-input generators and connector laws that will be shipped as run-time
# plugins (issue 4). For now each is a static library with its unit tests in
# tests/plugins/; the Boost.DLL wrapping comes with the plugin mechanism.
add_subdirectory(fra_psd)
add_subdirectory(defect)
add_subdirectory(harmonic)
add_subdirectory(measured)
add_subdirectory(term_random)
add_subdirectory(hydraulic_damper)
