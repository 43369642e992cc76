# Reading a GoogleTest JSON report (--gtest_output=json:FILE), for the scripts that
# check which tests a skeleton passes (tools/check_skeleton.cmake,
# grader/hidden_tests/check_skeleton.cmake).
#
# gtest_results(<report> <out_var>): sets out_var to a list of "suite.name|RESULT|FAILED"
# entries: RESULT as the report says (COMPLETED, SKIPPED, ...), FAILED TRUE when the
# test has a "failures" array, else FALSE.
function(gtest_results report out_var)
  file(READ ${report} json)
  string(JSON nsuites LENGTH "${json}" testsuites)
  set(results "")
  math(EXPR last_suite "${nsuites} - 1")
  foreach(i RANGE ${last_suite})
    string(JSON suite GET "${json}" testsuites ${i} name)
    string(JSON ntests LENGTH "${json}" testsuites ${i} testsuite)
    math(EXPR last_test "${ntests} - 1")
    foreach(j RANGE ${last_test})
      string(JSON name GET "${json}" testsuites ${i} testsuite ${j} name)
      string(JSON result GET "${json}" testsuites ${i} testsuite ${j} result)
      string(JSON failures ERROR_VARIABLE no_failures GET "${json}" testsuites ${i} testsuite ${j} failures)
      if(no_failures)
        set(failed FALSE)
      else()
        set(failed TRUE)
      endif()
      list(APPEND results "${suite}.${name}|${result}|${failed}")
    endforeach()
  endforeach()
  set(${out_var} "${results}" PARENT_SCOPE)
endfunction()
