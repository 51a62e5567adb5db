# same_tree(ONE TWO SKIP PROBLEMS COUNT): the folder trees ONE and TWO (one
# process's output and mpirun's) hold the same files and folders, each file
# byte for byte but a case's summary.json (cases/NNN-speed-V/summary.json, at
# any depth), which records its own wall time (docs/cli.md "railcar rerun"):
# that one byte for byte but for its "wall_seconds" line, which it must have.
# SKIP: a file compared by the caller (relative name; "" for none). Appends
# what differs to the variable PROBLEMS and sets COUNT to the number of case
# summaries compared. Used by mpi_sweep_test.cmake and mpi_chapter11_test.cmake.
# An optional sixth argument RANKS: every other summary.json (a chapter11
# regime and load's, which says the MPI job's ranks) must be the same but for
# TWO's line "ranks": RANKS, which it must have and ONE must not.
function(same_tree one two skip problems_var count_var)
  set(ranks "")
  if(ARGC GREATER 5)
    set(ranks "${ARGV5}")
  endif()
  set(problems "${${problems_var}}")
  file(GLOB_RECURSE one_tree RELATIVE ${one} LIST_DIRECTORIES true ${one}/*)
  file(GLOB_RECURSE two_tree RELATIVE ${two} LIST_DIRECTORIES true ${two}/*)
  list(SORT one_tree)
  list(SORT two_tree)
  if(NOT one_tree STREQUAL two_tree)
    string(APPEND problems "\n  the folder trees differ:\n--- one\n${one_tree}\n--- two\n${two_tree}")
  endif()
  set(n 0)
  foreach(f IN LISTS one_tree)
    if(IS_DIRECTORY ${one}/${f} OR f STREQUAL skip)
      continue()
    endif()
    if(f MATCHES "(^|/)cases/[^/]+/summary.json$")
      file(READ ${one}/${f} one_case)
      file(READ ${two}/${f} two_case)
      string(REGEX REPLACE "\n  \"wall_seconds\": [0-9.e+-]+,\n" "\n" one_case_less "${one_case}")
      string(REGEX REPLACE "\n  \"wall_seconds\": [0-9.e+-]+,\n" "\n" two_case_less "${two_case}")
      if(one_case_less STREQUAL one_case OR NOT one_case_less STREQUAL two_case_less)
        string(APPEND problems "\n  ${f} differs beyond its wall_seconds:\n--- one\n${one_case}--- two\n${two_case}")
      endif()
      math(EXPR n "${n} + 1")
    elseif(NOT ranks STREQUAL "" AND f MATCHES "(^|/)summary.json$")
      file(READ ${one}/${f} one_summary)
      file(READ ${two}/${f} two_summary)
      string(REPLACE ",\n  \"ranks\": ${ranks}," "," two_summary_less "${two_summary}")
      if(two_summary_less STREQUAL two_summary OR one_summary MATCHES "\"ranks\"" OR NOT one_summary STREQUAL two_summary_less)
        string(APPEND problems "\n  ${f} differs beyond \"ranks\": ${ranks} (which mpirun's must have):\n--- one\n${one_summary}--- two\n${two_summary}")
      endif()
    else()
      execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${one}/${f} ${two}/${f} RESULT_VARIABLE same)
      if(NOT same EQUAL 0)
        string(APPEND problems "\n  ${f} differs (or is missing under mpirun)")
      endif()
    endif()
  endforeach()
  set(${problems_var} "${problems}" PARENT_SCOPE)
  set(${count_var} ${n} PARENT_SCOPE)
endfunction()
