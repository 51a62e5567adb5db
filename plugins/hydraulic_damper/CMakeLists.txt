# hydraulic_damper: linear damper with blow-off (force law and its validated options).
add_library(railcar_hydraulic_damper STATIC hydraulic_damper.cpp)
target_include_directories(railcar_hydraulic_damper PUBLIC ${PROJECT_SOURCE_DIR}/plugins)
set_target_properties(railcar_hydraulic_damper PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Hidden visibility: linked into the plugin below, which must export only its two aliases.
set_target_properties(railcar_hydraulic_damper PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
railcar_add_plugin(railcar_plugin_hydraulic_damper hydraulic_damper_plugin.cpp)
target_link_libraries(railcar_plugin_hydraulic_damper PRIVATE railcar_hydraulic_damper)
set_target_properties(railcar_plugin_hydraulic_damper PROPERTIES OUTPUT_NAME hydraulic_damper LIBRARY_OUTPUT_DIRECTORY ${RAILCAR_PLUGIN_BUILD_DIR})
install(TARGETS railcar_plugin_hydraulic_damper LIBRARY DESTINATION ${RAILCAR_PLUGIN_INSTALL_DIR})
