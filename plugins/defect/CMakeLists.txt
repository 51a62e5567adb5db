# defect: one discrete track defect (bump, dip, cusp, washout, twist) at a distance.
add_library(railcar_defect STATIC defect.cpp)
target_include_directories(railcar_defect PUBLIC ${PROJECT_SOURCE_DIR}/plugins ${PROJECT_SOURCE_DIR}/include)
set_target_properties(railcar_defect PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Hidden visibility: linked into the plugin below, which must export only its two aliases.
set_target_properties(railcar_defect PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
railcar_add_plugin(railcar_plugin_defect defect_plugin.cpp)
target_link_libraries(railcar_plugin_defect PRIVATE railcar_defect)
set_target_properties(railcar_plugin_defect PROPERTIES OUTPUT_NAME defect LIBRARY_OUTPUT_DIRECTORY ${RAILCAR_PLUGIN_BUILD_DIR})
install(TARGETS railcar_plugin_defect LIBRARY DESTINATION ${RAILCAR_PLUGIN_INSTALL_DIR})
