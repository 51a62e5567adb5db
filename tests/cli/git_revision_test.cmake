# cmake/git_revision.cmake, the build's git revision (summary.json's
# reproduce.git_revision, core/CMakeLists.txt): in a scratch repository, the
# generated source holds HEAD; run again with HEAD unchanged it is not
# rewritten (its time stays: nothing recompiles); after a commit it holds the
# new HEAD; outside a checkout, "unknown". Run as
#   cmake -DGIT=<git> -DSCRIPT=<cmake/git_revision.cmake> -DWORK=<scratch dir> -P git_revision_test.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/repo" "${WORK}/not_a_checkout")
function(git)
  execute_process(COMMAND "${GIT}" -C "${WORK}/repo" -c user.name=test -c user.email=test@example.invalid
                          -c commit.gpgsign=false ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "git ${ARGN}: ${err}")
  endif()
  set(git_out "${out}" PARENT_SCOPE)
endfunction()
function(revision source out)
  execute_process(COMMAND "${CMAKE_COMMAND}" "-DGIT=${GIT}" "-DSOURCE=${source}" "-DOUT=${out}" -P "${SCRIPT}"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "git_revision.cmake failed")
  endif()
endfunction()
function(expect_revision file rev)
  file(READ "${file}" text)
  string(FIND "${text}" "return \"${rev}\";" at)
  if(at LESS 0)
    message(FATAL_ERROR "${file} does not return \"${rev}\":\n${text}")
  endif()
endfunction()

set(out "${WORK}/git_revision.cpp")
git(init -q)
file(WRITE "${WORK}/repo/a.txt" "one\n")
git(add a.txt)
git(commit -q -m one)
git(rev-parse HEAD)
set(first "${git_out}")
revision("${WORK}/repo" "${out}")
expect_revision("${out}" "${first}")
# HEAD unchanged: not rewritten. The file's time set back to 2001 (GNU touch; else a
# second's wait) would show a write.
execute_process(COMMAND touch -d @1000000000 "${out}" RESULT_VARIABLE touched OUTPUT_QUIET ERROR_QUIET)
if(NOT touched EQUAL 0)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E sleep 1.1)
endif()
file(TIMESTAMP "${out}" written "%s")
revision("${WORK}/repo" "${out}")
file(TIMESTAMP "${out}" again "%s")
if(NOT again STREQUAL written)
  message(FATAL_ERROR "rewritten with HEAD unchanged (${written} -> ${again})")
endif()
# A commit: the new HEAD.
file(WRITE "${WORK}/repo/a.txt" "two\n")
git(commit -q -a -m two)
git(rev-parse HEAD)
set(second "${git_out}")
if(second STREQUAL first)
  message(FATAL_ERROR "the second commit has the first's revision")
endif()
revision("${WORK}/repo" "${out}")
expect_revision("${out}" "${second}")
# Outside a checkout (the scratch dir is under the build tree, itself perhaps in a checkout:
# GIT_CEILING_DIRECTORIES keeps git from looking above it).
set(ENV{GIT_CEILING_DIRECTORIES} "${WORK}")
revision("${WORK}/not_a_checkout" "${WORK}/outside.cpp")
expect_revision("${WORK}/outside.cpp" "unknown")
message(STATUS "git_revision.cmake: ${first} then ${second}; unknown outside a checkout")
