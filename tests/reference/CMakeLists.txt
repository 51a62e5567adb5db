# The reference port of the TERM listing: a library used by tests and bench,
# and the term_reference driver.
add_library(term_reference_lib STATIC
  term_parameters.cpp
  term_funct.cpp
  term_run.cpp)
target_include_directories(term_reference_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The listing's track inputs live in core/rail/listing (the built-in rails use them too).
target_link_libraries(term_reference_lib PUBLIC railcar_listing_track)

add_executable(term_reference term_reference_main.cpp)
target_link_libraries(term_reference PRIVATE term_reference_lib)
# Built with the tests, placed at the top of the build tree for the README's command.
set_target_properties(term_reference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_subdirectory(tests)
add_subdirectory(fortran)
