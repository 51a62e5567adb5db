# railcar_add_plugin(<target> <sources>...): a railcar plugin, a MODULE library
# named <target>.so (no "lib" prefix: the host finds `--track NAME` as NAME.so or
# libNAME.so along its search path, docs/plugins.md), compiled with hidden
# symbol visibility so that it exports only the two aliases of RAILCAR_PLUGIN.
# Used in the railcar tree and, through find_package(railcar), by third parties.
function(railcar_add_plugin target)
  add_library(${target} MODULE ${ARGN})
  target_link_libraries(${target} PRIVATE railcar::plugin_api)
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_compile_features(${target} PRIVATE cxx_std_20)
endfunction()
