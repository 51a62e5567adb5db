# The host side of plugins (plugin_registry: search path, loading, ABI check,
# manifests, collisions), the built-in rails it registers beside the plugins'
# generators (core/rail/builtin_rails, on the listing's track routines) and the
# track as a function of distance (core/rail/profile_rail). Linked into
# railcar_core, whose loader resolves rail types, plugin generators and
# connector laws. Boost.DLL is header-only here
# (BOOST_DLL_USE_STD_FS comes with railcar_plugin_api).
add_library(railcar_plugin_host STATIC
  plugin_registry.cpp
  ${PROJECT_SOURCE_DIR}/core/rail/builtin_rails.cpp
  ${PROJECT_SOURCE_DIR}/core/rail/profile_rail.cpp
  ${PROJECT_SOURCE_DIR}/core/rail/overlaid_rail.cpp
  ${PROJECT_SOURCE_DIR}/core/rail/periodic_profile.cpp)
target_include_directories(railcar_plugin_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcar_plugin_host PUBLIC railcar_util railcar_plugin_api railcar_components railcar_listing_track
                      Eigen3::Eigen ${CMAKE_DL_LIBS})
target_compile_definitions(railcar_plugin_host PRIVATE
  RAILCAR_PLUGIN_INSTALL_DIR="${RAILCAR_PLUGIN_INSTALL_DIR}"
  RAILCAR_PLUGIN_BUILD_DIR="${RAILCAR_PLUGIN_BUILD_DIR}")
target_link_libraries(railcar_core PUBLIC railcar_plugin_host)
