cmake_minimum_required(VERSION 3.20)
# no_shell_check.cmake can fail: on a scratch tree (WORK) whose sources only
# name the calls it passes, and each planted call makes it fail naming the
# file, the line and the call. Run as
#   cmake -DCHECK=<no_shell_check.cmake> -DWORK=<scratch dir> -P no_shell_check_selftest.cmake
file(REMOVE_RECURSE "${WORK}")
foreach(dir bench tests core cli components plugins include python/src)
  file(MAKE_DIRECTORY "${WORK}/${dir}")
endforeach()

function(run_check out_rc out_err)
  execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${WORK} -DMIN_FILES=1 -P ${CHECK}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  set(${out_rc} "${rc}" PARENT_SCOPE)
  set(${out_err} "${err}" PARENT_SCOPE)
endfunction()

# Names, not calls: comments, strings, character literals, longer identifiers.
file(WRITE "${WORK}/tests/names.cpp" [=[
// system() and popen() would start /bin/sh -c.
/* popen() */ int a = 0;
const char* calls[] = {"system", "popen", "std::system(cmd)"};
std::filesystem::path p = std::filesystem::path("x");
int b = my_system(1) + popen_count(2) + filesystem(3);
char q = '"'; int c = ecosystem (4);
const char* url = "http://x"; // std::system("y");
int d = my_system
    (5);
// the last word is system
int e = (6);
]=])
run_check(rc err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "no_shell_check flagged names that are not calls:\n${err}")
endif()

# Each plant alone: it must fail, naming `expected` (file:line: call).
function(expect_caught file expected text)
  file(WRITE "${WORK}/${file}" "${text}")
  run_check(rc err)
  file(REMOVE "${WORK}/${file}")
  if(rc EQUAL 0)
    message(FATAL_ERROR "no_shell_check passed with a planted call in ${file}:\n${text}")
  endif()
  string(FIND "${err}" "${expected}" at)
  if(at LESS 0)
    message(FATAL_ERROR "no_shell_check failed on ${file} without naming '${expected}':\n${err}")
  endif()
endfunction()
expect_caught(bench/a.cpp "bench/a.cpp:2: system()" [=[
int main() {
  return std::system("true");
}
]=])
expect_caught(tests/b.hpp "tests/b.hpp:3: system()" [=[
// x

int r = system ("x");
]=])
expect_caught(python/src/c.cpp "python/src/c.cpp:1: popen()" [=[
FILE* f = ::popen(cmd, "r");
]=])
expect_caught(core/d.cpp "core/d.cpp:1: popen()" [=[
f("http://x"); std::popen(c, "r");
]=])
expect_caught(plugins/e.cpp "plugins/e.cpp:1: system()" [=[
char q = '"'; system(z);
]=])
# The same line twice: the second is reported at its own line.
expect_caught(components/f.hpp "components/f.hpp:3: system()" [=[
int g() { return std::system("a"); }
int g2();
int g() { return std::system("a"); }
]=])
# Split over lines: the name ends one line and '(' opens a later one.
expect_caught(core/g.cpp "core/g.cpp:2: system()" [=[
int h() {
  return std::system
      ("a");
}
]=])
expect_caught(tests/h.cpp "tests/h.cpp:1: popen()" [=[
FILE* f = popen

    (cmd, "r");
]=])
message(STATUS "no_shell_check: the names pass, each planted call fails")
