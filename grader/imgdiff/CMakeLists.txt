# The standalone imgdiff command and the tests of the image comparison and the HTML
# report, which live with the students' self-check (student/tools/check: raylab_imgdiff).

add_executable(imgdiff imgdiff_main.cpp)
target_link_libraries(imgdiff PRIVATE raylab_imgdiff)
target_compile_options(imgdiff PRIVATE ${RAYLAB_WARNINGS})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/imgdiff_test.cpp)
  add_executable(imgdiff_tests imgdiff_test.cpp)
  target_link_libraries(imgdiff_tests PRIVATE raylab_imgdiff GTest::gtest GTest::gtest_main)
  target_compile_options(imgdiff_tests PRIVATE ${RAYLAB_WARNINGS})
  # The command-line tests run the built imgdiff.
  target_compile_definitions(imgdiff_tests PRIVATE IMGDIFF_EXE="$<TARGET_FILE:imgdiff>")
  add_dependencies(imgdiff_tests imgdiff)
  include(GoogleTest)
  gtest_discover_tests(imgdiff_tests TEST_PREFIX "grader." DISCOVERY_TIMEOUT 60)
endif()

# The report in headless Chromium at 1280 px (report_in_browser.cmake): a graded mutant's
# report must show feedback full-width, each scene's images on one row and Japanese in a
# font that has it; and the check must reject a page laid out wrongly on all three counts.
# Skipped where Chromium is not installed.
if(RAYLAB_HAVE_SOLUTION AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/report_in_browser.cmake)
  add_test(NAME grader.report_in_browser
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DGRADE=$<TARGET_FILE:raylab_grade>
                   -DWORK=${CMAKE_BINARY_DIR}/report-in-browser-test -P ${CMAKE_CURRENT_SOURCE_DIR}/report_in_browser.cmake)
  add_test(NAME grader.report_in_browser_rejects_a_bad_layout
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DPAGE=${CMAKE_CURRENT_SOURCE_DIR}/report_in_browser_bad.html
                   -DEXPECT=fail -DWORK=${CMAKE_BINARY_DIR}/report-in-browser-bad-test
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/report_in_browser.cmake)
  set_tests_properties(grader.report_in_browser grader.report_in_browser_rejects_a_bad_layout
                       PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: Chromium is not installed")
  set_tests_properties(grader.report_in_browser PROPERTIES TIMEOUT 900 COST 19
                       ENVIRONMENT "REGIONS_BIN=$<TARGET_FILE:raylab_regions>")
endif()
