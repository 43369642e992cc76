# Image comparison (idiff's rules plus silhouette tolerance), the grader's HTML report,
# the standalone imgdiff command and their tests.

# The student handout carries this folder for raylab_check, without the tests.

# The language of all that the grader and the self-check write (Language.h): here, because
# the handout carries this folder. The hidden tests and the grading program use it too.
add_library(raylab_language STATIC Language.cpp)
target_include_directories(raylab_language PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(raylab_language PUBLIC cxx_std_17)
target_compile_options(raylab_language PRIVATE ${RAYLAB_WARNINGS})
target_link_libraries(raylab_language PUBLIC raylab_framework)

# Built on the framework: its core/ (Platform, AtomicWrite) and PNG encoding.
add_library(raylab_imgdiff STATIC ImageDiff.cpp ZoomRegion.cpp Report.cpp Phrases.cpp)
target_include_directories(raylab_imgdiff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(raylab_imgdiff PUBLIC cxx_std_17)
target_compile_options(raylab_imgdiff PRIVATE ${RAYLAB_WARNINGS})
target_link_libraries(raylab_imgdiff PUBLIC raylab_language raylab_framework)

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

# raylab_check: the students' self-check (`make check`).
add_executable(raylab_check check_main.cpp)
target_link_libraries(raylab_check PRIVATE raylab_imgdiff)
target_compile_options(raylab_check PRIVATE ${RAYLAB_WARNINGS})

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
  set_tests_properties(grader.report_in_browser PROPERTIES TIMEOUT 900)
endif()
