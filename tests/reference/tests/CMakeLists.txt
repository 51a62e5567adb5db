add_executable(term_reference_tests test_random.cpp test_rail_filter.cpp test_term_runs.cpp)
target_link_libraries(term_reference_tests PRIVATE term_reference_lib GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(term_reference_tests DISCOVERY_TIMEOUT 60)

add_test(NAME term_reference_cli
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:term_reference> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-run
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/term_reference_cli.cmake)
