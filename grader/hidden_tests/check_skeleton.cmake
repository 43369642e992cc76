# Runs the hidden tests against the skeleton's probe and checks that they see its TODOs:
# every test fails except those listed in ALLOWED (tests of what the skeleton already
# does right, e.g. that a flat triangle keeps its face normal). Prints the pass count.
# With LANG=ja it also checks that the feedback is in Japanese.
#
# cmake -DTEST_BINARY=<hidden_tests> -DPROBE=<probe_student> -DLANG=en|ja
#       -DALLOWED=<skeleton_may_pass.txt> -DWORK_DIR=<dir> -P check_skeleton.cmake

file(MAKE_DIRECTORY ${WORK_DIR})
set(report ${WORK_DIR}/hidden-skeleton-${LANG}.json)
file(REMOVE ${report})
execute_process(COMMAND ${CMAKE_COMMAND} -E env RAYLAB_PROBE=${PROBE} RAYLAB_LANG=${LANG}
                        ${TEST_BINARY} --gtest_output=json:${report}
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT EXISTS ${report})
  message(FATAL_ERROR "hidden_tests wrote no report (exit ${rc}):\n${out}\n${err}")
endif()

file(STRINGS ${ALLOWED} allowed REGEX "^[a-zA-Z]")
include(${CMAKE_CURRENT_LIST_DIR}/../../tools/GtestReport.cmake)
gtest_results(${report} results)
set(problems "")
set(passed "")
set(npassed 0)
set(nfailed 0)
foreach(entry IN LISTS results)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 test)
  list(GET parts 2 failed)
  if(failed)
    math(EXPR nfailed "${nfailed} + 1")
  else()
    math(EXPR npassed "${npassed} + 1")
    string(APPEND passed "  ${test}\n")
    list(FIND allowed "${test}" found)
    if(found EQUAL -1)
      string(APPEND problems "  ${test} passed on the skeleton: it does not test a TODO\n")
    endif()
  endif()
endforeach()

math(EXPR total "${npassed} + ${nfailed}")
message("hidden tests on the skeleton (${LANG}): ${npassed} of ${total} passed, ${nfailed} failed")
if(passed)
  message("passed on the skeleton:\n${passed}")
endif()
if(nfailed EQUAL 0)
  string(APPEND problems "  no hidden test failed on the skeleton\n")
endif()
if(LANG STREQUAL "ja")
  # The failure messages must be the Japanese ones.
  string(FIND "${out}" "期待される" ja_found)
  if(ja_found EQUAL -1)
    string(APPEND problems "  RAYLAB_LANG=ja, but the failure messages are not in Japanese\n")
  endif()
else()
  string(FIND "${out}" "Expected" en_found)
  if(en_found EQUAL -1)
    string(APPEND problems "  the failure messages do not say what was expected\n")
  endif()
endif()
if(problems)
  message(FATAL_ERROR "hidden tests vs. skeleton:\n${problems}")
endif()
