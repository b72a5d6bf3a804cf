cmake_minimum_required(VERSION 3.25)  # IN_LIST
# Writes CTEST_FILE: one CTest test per Catch2 test case of TEST_EXECUTABLE, those tagged
# [slow] labelled `slow` (so `ctest -LE slow` runs the default suite), those tagged [browser]
# labelled `browser`. Run after each build of the test binary (CMakeLists.txt). Unlike
# Catch2's own catch_discover_tests it escapes a leading '-', which Catch would otherwise read
# as a command-line option.
execute_process(COMMAND "${TEST_EXECUTABLE}" --list-test-names-only
                OUTPUT_VARIABLE all RESULT_VARIABLE all_rc)
execute_process(COMMAND "${TEST_EXECUTABLE}" "[slow]" --list-test-names-only
                OUTPUT_VARIABLE slow RESULT_VARIABLE slow_rc)
execute_process(COMMAND "${TEST_EXECUTABLE}" "[browser]" --list-test-names-only
                OUTPUT_VARIABLE browser RESULT_VARIABLE browser_rc)
# --list-test-names-only exits with the number of tests listed; a crash is negative/text.
if(NOT all_rc MATCHES "^[0-9]+$" OR NOT slow_rc MATCHES "^[0-9]+$" OR
   NOT browser_rc MATCHES "^[0-9]+$")
  message(FATAL_ERROR
          "cannot list the tests of ${TEST_EXECUTABLE}: ${all_rc} ${slow_rc} ${browser_rc}")
endif()
# One list element per line; a ';' in a name would split it, so it travels as @SEMI@.
foreach(list all slow browser)
  string(REPLACE ";" "@SEMI@" ${list} "${${list}}")
  string(REPLACE "\n" ";" ${list} "${${list}}")
endforeach()

# A long-lived process (the whole suite in one rlx_tests, or a long `rlx train`) has raised
# glibc's dynamic mmap/trim thresholds by the time a big test runs; a fresh process per test
# has not, and a learner that frees and re-allocates large buffers every update then pays an
# mmap/munmap and page faults each time (REINFORCE on pendulum: 2.2 s alone with these fixed
# thresholds, 7.4 s without). Fixed thresholds make every test run as it does in the suite.
set(env "MALLOC_MMAP_THRESHOLD_=134217728;MALLOC_TRIM_THRESHOLD_=134217728")
# TEST_ENV: more NAME=value pairs ('|'-separated), e.g. the sanitizer options of an
# RLX_SANITIZE build; every rlx the test starts inherits them.
if(DEFINED TEST_ENV AND NOT TEST_ENV STREQUAL "")
  string(REPLACE "|" ";" extra "${TEST_ENV}")
  list(APPEND env ${extra})
endif()
set(script "")
foreach(listed IN LISTS all)
  if(listed STREQUAL "")
    continue()
  endif()
  string(REPLACE "@SEMI@" ";" name "${listed}")
  # The name as a Catch test spec: ',' '[' ']' and '\' are spec syntax, and so is a
  # leading '-' on the command line.
  string(REGEX REPLACE "([],[\\\\])" "\\\\\\1" spec "${name}")
  string(REGEX REPLACE "^-" "\\\\-" spec "${spec}")
  string(APPEND script "add_test([==[${name}]==] [==[${TEST_EXECUTABLE}]==] [==[${spec}]==])\n")
  string(APPEND script "set_tests_properties([==[${name}]==] PROPERTIES ENVIRONMENT [==[${env}]==])\n")
  # Labels: slow ([slow]), browser ([browser]: needs /usr/bin/chromium, skips without).
  set(labels "")
  if(listed IN_LIST slow)
    list(APPEND labels slow)
  endif()
  if(listed IN_LIST browser)
    list(APPEND labels browser)
  endif()
  if(labels)
    string(APPEND script "set_tests_properties([==[${name}]==] PROPERTIES LABELS [==[${labels}]==])\n")
  endif()
endforeach()
file(WRITE "${CTEST_FILE}" "${script}")
