# measured: rail profiles from a CSV file, linearly interpolated.
add_library(railcar_measured STATIC measured.cpp)
target_include_directories(railcar_measured PUBLIC ${PROJECT_SOURCE_DIR}/plugins ${PROJECT_SOURCE_DIR}/include)
set_target_properties(railcar_measured PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Hidden visibility: linked into the plugin below, which must export only its two aliases.
set_target_properties(railcar_measured PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
railcar_add_plugin(railcar_plugin_measured measured_plugin.cpp)
target_link_libraries(railcar_plugin_measured PRIVATE railcar_measured)
# The one bounded reader (core/util/file_text.hpp), linked statically with hidden symbols.
target_link_libraries(railcar_measured PRIVATE railcar_util)
set_target_properties(railcar_plugin_measured PROPERTIES OUTPUT_NAME measured LIBRARY_OUTPUT_DIRECTORY ${RAILCAR_PLUGIN_BUILD_DIR})
install(TARGETS railcar_plugin_measured LIBRARY DESTINATION ${RAILCAR_PLUGIN_INSTALL_DIR})
