cmake_minimum_required(VERSION 3.20)
# The source layers (docs/model.md, issue #16 item 5): a directory includes only
# from the layers below it, so that no include cycle returns. Run as
#   cmake -DROOT=<source dir> -P layering_check.cmake
# and fails naming the file and the include that crosses a layer.
# Layers, bottom up: components; core/spec, core/plugins; core/loader,
# core/assembler; core/kernel, core/integrator, core/rail; core/analysis;
# core/run; core/studies (analyses that run the car: the stepped sweep, the
# periodic responses); core/app. Production code (components, core, plugins) includes
# nothing from tests/ (the reference port: term_*.hpp); the listing's track
# inputs, which the built-in rails and the reference port share, live in
# core/rail/listing.
set(forbidden_components "core/|plugins/")
set(forbidden_core_spec "core/(loader|assembler|kernel|integrator|rail|analysis|run|studies|app)/")
set(forbidden_core_plugins "${forbidden_core_spec}")
set(forbidden_core_loader "core/(assembler|kernel|integrator|rail|analysis|run|studies|app)/")
# The assembler builds the Model the kernel reads, and includes nothing of the
# kernel (the generated kernel's binding, which a Data holds, is
# core/assembler/kernel_binding.hpp): the kernel depends on the Model, never the reverse.
set(forbidden_core_assembler "core/(loader|kernel|analysis|run|studies|app)/")
set(forbidden_core_kernel "core/(loader|analysis|run|studies|app)/")
set(forbidden_core_integrator "core/(loader|analysis|run|studies|app)/")
set(forbidden_core_rail "core/(loader|analysis|run|studies|app)/")
set(forbidden_core_analysis "core/(loader|run|studies|app)/")
set(forbidden_core_run "core/(loader|studies|app)/")
set(forbidden_core_studies "core/(loader|app)/")
set(forbidden_core_app "^$")
set(forbidden_plugins "core/(loader|assembler|kernel|integrator|analysis|run|studies|app)/")

set(problems "")
foreach(dir components core/spec core/plugins core/loader core/assembler core/kernel core/integrator core/rail
            core/analysis core/run core/studies core/app plugins)
  string(REPLACE "/" "_" var "forbidden_${dir}")
  file(GLOB_RECURSE sources "${ROOT}/${dir}/*.cpp" "${ROOT}/${dir}/*.hpp")
  foreach(f ${sources})
    file(STRINGS "${f}" includes REGEX "^#include \"")
    foreach(line ${includes})
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
      file(RELATIVE_PATH rel "${ROOT}" "${f}")
      get_filename_component(here "${f}" DIRECTORY)
      # A header of the reference port, not one beside the including file.
      set(from_tests FALSE)
      if(EXISTS "${ROOT}/tests/reference/${header}" AND NOT EXISTS "${here}/${header}")
        set(from_tests TRUE)
      endif()
      if(header MATCHES "${${var}}" OR from_tests)
        string(APPEND problems "\n  ${rel}: #include \"${header}\" (not allowed in ${dir})")
      endif()
    endforeach()
  endforeach()
endforeach()
# Production link lines: no library from tests/ (term_reference_lib).
foreach(list core/CMakeLists.txt core/plugins/CMakeLists.txt components/CMakeLists.txt plugins/CMakeLists.txt)
  file(STRINGS "${ROOT}/${list}" lines REGEX "term_reference_lib")
  foreach(line ${lines})
    string(APPEND problems "\n  ${list}: ${line} (a production target linking the reference port)")
  endforeach()
endforeach()
file(GLOB plugin_lists "${ROOT}/plugins/*/CMakeLists.txt")
foreach(list ${plugin_lists})
  file(STRINGS "${list}" lines REGEX "term_reference_lib")
  foreach(line ${lines})
    string(APPEND problems "\n  ${list}: ${line} (a plugin linking the reference port)")
  endforeach()
endforeach()

if(problems)
  message(FATAL_ERROR "layering: an include or a link crosses a layer:${problems}")
endif()
