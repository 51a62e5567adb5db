# GCC 12 at -O1 with the sanitizers (preset sanitize) warns -Wmaybe-uninitialized
# inside libstdc++'s <regex> (bits/regex_automaton.h/.tcc: the std::function
# of an _NFA state moved into the NFA, in _M_insert_subexpr_begin/_end,
# _M_insert_repeat, _M_insert_backref and _Compiler::_M_disjunction; ten
# warnings a file, 2026-12-25): a false positive in the library's code,
# instantiated by std::regex, not in our files. Silenced for the test sources
# that use std::regex only, and on GCC only (their own code is checked by
# every other warning). Call it in the folder that adds the target.
function(railcar_uses_std_regex)
  set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
endfunction()
add_subdirectory(reference)
add_subdirectory(components)
add_subdirectory(contact)
add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(plugin_loading)
add_subdirectory(analysis)
add_subdirectory(periodic)
add_subdirectory(run_metrics)
add_subdirectory(bad_inputs)
add_subdirectory(fuzz)
add_subdirectory(cli)
# mpirun tests: only with MPI (RAILCAR_MPI, core/CMakeLists.txt; off in the sanitizer preset).
if(RAILCAR_MPI)
  add_subdirectory(mpi)
endif()
