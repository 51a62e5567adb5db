# `mpirun -n 2 railcar chapter11` against one process (core/studies/chapter11_study.hpp,
# the sweep's MPI engine, docs/chapter11.md). Run by ctest as
#   cmake -DRAILCAR=... -DMPIEXEC=... -DCAR=... -DREGIMEN=... -DWORK=... -DCASE=same|differ -P mpi_chapter11_test.cmake
# CASE=same: the reduced regimen (tests/mpi/chapter11_tiny.toml: six cases over
# two loads, three per rank; a regime not built and one not run), --jobs 1 on
# both sides: exit 3 from both (the regimen fails by design); the whole
# folder trees equal, every file byte for byte (chapter11.csv, chapter11.json,
# the figures, each regime and load's sweep.csv and summary.json, each case's
# files), a case's summary.json but for its "wall_seconds", each regime and
# load's summary.json but for mpirun's "ranks": 2; stdout the same
# but for the folder it names; railcar's lines on stderr the same, each once.
# (Bad input under mpirun, said once by rank 0, is the engine's: mpi_sweep_bad.)
# CASE=differ: an MPMD launch whose ranks were given other regimes: refused, exit 2, nothing written.
cmake_minimum_required(VERSION 3.20)
include(${CMAKE_CURRENT_LIST_DIR}/same_tree.cmake)

# As mpi_sweep_test.cmake: root allowed, more ranks than cores, shared memory only.
set(mpi_flags --allow-run-as-root --oversubscribe --bind-to none --mca btl self,vader
              --mca btl_vader_single_copy_mechanism none --mca pml ob1)
set(mpirun ${MPIEXEC} -n 2 ${mpi_flags})
# The same car as both loads: two loads' folders and rows, at the cost of a lone wheelset.
set(args chapter11 ${CAR} --empty ${CAR} --regimen ${REGIMEN} --jobs 1 --quiet)

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
if(CASE STREQUAL "differ")
  execute_process(COMMAND ${MPIEXEC} ${mpi_flags} -n 1 ${RAILCAR} ${args} --out ${WORK}/two
                          : -n 1 ${RAILCAR} ${args} --regimes easy --out ${WORK}/two
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL 2 OR NOT out STREQUAL "" OR EXISTS ${WORK}/two
     OR NOT err MATCHES "railcar: error: the MPI ranks were not given the same chapter11 as rank 0 \\(rank 1 differs in the options\\)"
     OR NOT err MATCHES "railcar: error: MPI rank 1 was given other options than rank 0: its option [0-9]+ \\(as parsed: the car, then the chapter11 options\\) is 'easy', rank 0's ''")
    message(FATAL_ERROR "mpi chapter11 (differ): exit ${rc} (expected 2), stdout '${out}', folder written: ${WORK}/two\n${err}")
  endif()
  message(STATUS "mpi chapter11 (differ): refused, exit 2")
  return()
endif()

execute_process(COMMAND ${RAILCAR} ${args} --out ${WORK}/one RESULT_VARIABLE one_rc OUTPUT_VARIABLE one_out ERROR_VARIABLE one_err)
execute_process(COMMAND ${mpirun} ${RAILCAR} ${args} --out ${WORK}/two RESULT_VARIABLE two_rc OUTPUT_VARIABLE two_out
                ERROR_VARIABLE two_err TIMEOUT 90)
set(problems "")
foreach(side one two)
  if(NOT ${side}_rc EQUAL 3)
    string(APPEND problems "\n  ${side}: exit ${${side}_rc}, expected 3 (the tiny regimen fails by design): ${${side}_err}")
  endif()
endforeach()
string(REPLACE "${WORK}/one" "DIR" one_said "${one_out}")
string(REPLACE "${WORK}/two" "DIR" two_said "${two_out}")
if(NOT one_said STREQUAL two_said OR NOT two_said MATCHES "regimen: FAIL")
  string(APPEND problems "\n  stdout differs:\n--- one\n${one_out}--- two\n${two_out}")
endif()
# railcar's lines on stderr (with --quiet only the figures' notes: a regime not
# built has no finite value to draw) said once, as by one process; mpirun adds
# its own notice on a non-zero exit, which is not railcar's.
foreach(side one two)
  string(REGEX MATCHALL "railcar[^\n]*" ${side}_said_err "${${side}_err}")
endforeach()
if(NOT one_said_err STREQUAL two_said_err)
  string(APPEND problems "\n  railcar's stderr differs under mpirun:\n--- one\n${one_err}\n--- two\n${two_err}")
endif()
same_tree(${WORK}/one ${WORK}/two "" problems n_case_files 2)  # each regime and load's summary.json: "ranks": 2
# Not two empty trees: the six cases' folders (easy 2 speeds + hard 1, two loads), the report, a row per kind.
if(NOT n_case_files EQUAL 6 OR NOT EXISTS ${WORK}/two/chapter11.json OR NOT EXISTS ${WORK}/two/hard-empty/sweep.csv
   OR NOT EXISTS ${WORK}/two/easy-loaded/cases/002-speed-24/history.csv)
  string(APPEND problems "\n  expected six case folders and the report in ${WORK}/two")
endif()
file(READ ${WORK}/two/chapter11.csv csv)
foreach(row "\neasy,loaded,24,[^\n]*,1,1,easy-loaded/cases/002-speed-24," "\nhard,empty,20,[^\n]*,0,0,hard-empty/cases/001-speed-20,"
            "\nbroken,loaded,20,[^\n]*not built" "\nspiral,loaded,[^\n]*not run: needs spirals")
  if(NOT csv MATCHES "${row}")
    string(APPEND problems "\n  chapter11.csv has no row matching ${row}:\n${csv}")
  endif()
endforeach()
if(problems)
  message(FATAL_ERROR "mpi chapter11 (same):${problems}")
endif()
message(STATUS "mpi chapter11: mpirun -n 2 wrote the one process's files")
