# Prints the tests that a GoogleTest JSON report (--gtest_output=json:FILE) marks as
# skipped, "suite.name" one a line, for tools/test_handout.sh and tools/test_platforms.sh:
# a packed lab's public tests must all run.
#   cmake -DREPORT=<report.json> -P tools/gtest_skipped.cmake
include(${CMAKE_CURRENT_LIST_DIR}/GtestReport.cmake)
gtest_results(${REPORT} results)
foreach(entry IN LISTS results)
  if(entry MATCHES "^([^|]*)\\|SKIPPED\\|")
    execute_process(COMMAND ${CMAKE_COMMAND} -E echo "${CMAKE_MATCH_1}")
  endif()
endforeach()
