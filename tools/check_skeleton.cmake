# Runs the public tests against the skeleton and checks that exactly the assignment
# tests fail: every test whose suite starts with "assignment_" must fail (its TODO is
# still open) and every other test must pass (the framework works without the TODOs).
#
# cmake -DTEST_BINARY=<public_tests_student> -DWORK_DIR=<dir> [-DTEST_EMULATOR=wine]
#       -P check_skeleton.cmake

file(MAKE_DIRECTORY ${WORK_DIR})
set(report ${WORK_DIR}/skeleton-results.json)
file(REMOVE ${report})
# The report's name is relative to the working folder: a Windows program under wine
# takes a Unix absolute path for a relative one.
execute_process(COMMAND ${TEST_EMULATOR} ${TEST_BINARY} --gtest_output=json:skeleton-results.json
                WORKING_DIRECTORY ${WORK_DIR}
                OUTPUT_VARIABLE out ERROR_VARIABLE out RESULT_VARIABLE rc)
if(NOT EXISTS ${report})
  message(FATAL_ERROR "the skeleton's test binary wrote no report (exit ${rc}):\n${out}")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/GtestReport.cmake)
gtest_results(${report} results)
set(problems "")
set(assignment_failed 0)
set(framework_passed 0)
foreach(entry IN LISTS results)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 test)
  list(GET parts 1 result)
  list(GET parts 2 failed)
  if(result STREQUAL "SKIPPED")
    continue()
  endif()
  if(test MATCHES "^assignment_")
    if(failed)
      math(EXPR assignment_failed "${assignment_failed} + 1")
    else()
      string(APPEND problems "  ${test} passed on the skeleton: it does not test a TODO\n")
    endif()
  else()
    if(failed)
      string(APPEND problems "  ${test} failed on the skeleton: the framework is broken\n")
    else()
      math(EXPR framework_passed "${framework_passed} + 1")
    endif()
  endif()
endforeach()

if(assignment_failed EQUAL 0)
  string(APPEND problems "  no assignment test failed\n")
endif()
if(problems)
  message(FATAL_ERROR "skeleton check failed:\n${problems}")
endif()
message(STATUS "skeleton: ${assignment_failed} assignment tests fail (TODOs open), "
               "${framework_passed} framework tests pass")
