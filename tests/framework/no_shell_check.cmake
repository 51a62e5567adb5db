cmake_minimum_required(VERSION 3.20)
# Never run a shell (docs/robustness.md): no C++ source of ours calls
# std::system, system or popen, which hand one command line to /bin/sh -c.
# Child processes are started from an argument vector (core/util/child_process.hpp
# run_child, or posix_spawn in a test). tests/cli/no_shell_test.cpp checks what
# the railcar binary imports; this covers every source, tests and benches too.
# Run as
#   cmake -DROOT=<source dir> -P no_shell_check.cmake
# and fails naming file:line and the call. MIN_FILES (default 100) guards against
# passing by finding nothing (a wrong ROOT); the self-test sets it lower.
#
# A call is the name not preceded by a letter, digit or '_' (filesystem( and
# posix_spawn are not calls of system or popen), then blanks and '('. Character
# and string literals and // and one-line /* */ comments are blanked first, so
# that naming the calls (no_shell_test's list, a comment on what system() would
# do) is not one. A call split over lines (the name ending a line, '(' first on
# a later line) is one too. (A comment between the name and '(' still hides it.)
if(NOT DEFINED MIN_FILES)
  set(MIN_FILES 100)
endif()
set(call_re "(^|[^A-Za-z0-9_])(system|popen)[ \t]*\\(")
set(split_re "(^|[^A-Za-z0-9_])(system|popen)[ \t\r]*$")

set(problems "")
set(scanned 0)
foreach(dir bench tests core cli components plugins include python/src)
  if(NOT IS_DIRECTORY "${ROOT}/${dir}")
    string(APPEND problems "\n  ${dir}/: no such folder under ${ROOT} (update no_shell_check.cmake)")
    continue()
  endif()
  file(GLOB_RECURSE sources "${ROOT}/${dir}/*.cpp" "${ROOT}/${dir}/*.hpp")
  list(LENGTH sources n)
  math(EXPR scanned "${scanned} + ${n}")
  foreach(f ${sources})
    file(STRINGS "${f}" candidates REGEX "(system|popen)" ENCODING UTF-8)
    if(NOT candidates)
      continue()
    endif()
    file(READ "${f}" rest)
    file(RELATIVE_PATH rel "${ROOT}" "${f}")
    set(lineno 1)  # of the start of `rest`: each candidate is looked for after the one before
    foreach(line IN LISTS candidates)
      string(FIND "${rest}" "${line}" at)
      if(at GREATER_EQUAL 0)  # (not found as read: the number stays the one before)
        string(SUBSTRING "${rest}" 0 ${at} before)
        string(REGEX MATCHALL "\n" newlines "${before}")
        list(LENGTH newlines n)
        math(EXPR lineno "${lineno} + ${n}")
        string(LENGTH "${line}" length)
        math(EXPR after "${at} + ${length}")
        string(SUBSTRING "${rest}" ${after} -1 rest)
      endif()
      set(code "${line}")
      string(REGEX REPLACE "'([^'\\\\]|\\\\.)'" "''" code "${code}")
      string(REGEX REPLACE "\"([^\"\\\\]|\\\\.)*\"" "\"\"" code "${code}")
      string(REGEX REPLACE "/\\*.*\\*/" "" code "${code}")
      string(REGEX REPLACE "//.*$" "" code "${code}")
      if(code MATCHES "${call_re}")
        string(STRIP "${line}" shown)
        string(APPEND problems "\n  ${rel}:${lineno}: ${CMAKE_MATCH_2}(): ${shown}")
      elseif(code MATCHES "${split_re}")
        # The name ends the line: a call if what follows, past blanks and line ends, is '('.
        set(name "${CMAKE_MATCH_2}")
        string(REGEX MATCH "^[ \t\r\n]*\\(" opens "${rest}")
        if(opens)
          string(STRIP "${line}" shown)
          string(APPEND problems "\n  ${rel}:${lineno}: ${name}(): ${shown} (split over lines)")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()
if(scanned LESS MIN_FILES)
  string(APPEND problems "\n  only ${scanned} .cpp/.hpp files under ${ROOT} (at least ${MIN_FILES} expected): wrong ROOT?")
endif()

if(problems)
  message(FATAL_ERROR "no shell: a source starts a shell (use run_child or posix_spawn with an argument vector):"
                      "${problems}")
endif()
message(STATUS "no shell: ${scanned} sources, no call of system or popen")
