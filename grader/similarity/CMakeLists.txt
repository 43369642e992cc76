# raylab_similarity: which submissions share code, over the assignment regions, with Dolos
# (Similarity.h). Dolos itself is installed by `sh tools/install-deps.sh similarity` into
# build/similarity/node_modules (package.json and package-lock.json here).

add_library(raylab_similarity_lib STATIC StudentCode.cpp Similarity.cpp SimilarityReport.cpp)
target_include_directories(raylab_similarity_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raylab_similarity_lib PUBLIC raylab_regions_lib raylab_submission raylab_imgdiff
                                                   nlohmann_json::nlohmann_json)
target_compile_options(raylab_similarity_lib PRIVATE ${RAYLAB_WARNINGS})

add_executable(raylab_similarity similarity_main.cpp)
target_link_libraries(raylab_similarity PRIVATE raylab_similarity_lib)
target_compile_options(raylab_similarity PRIVATE ${RAYLAB_WARNINGS})
target_compile_definitions(raylab_similarity PRIVATE RAYLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           RAYLAB_SIMILARITY_MODULES="${CMAKE_SOURCE_DIR}/build/similarity/node_modules")

add_executable(similarity_tests student_code_test.cpp)
target_link_libraries(similarity_tests PRIVATE raylab_similarity_lib GTest::gtest GTest::gtest_main)
target_compile_options(similarity_tests PRIVATE ${RAYLAB_WARNINGS})
target_compile_definitions(similarity_tests PRIVATE RAYLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(similarity_tests TEST_PREFIX "grader.similarity." DISCOVERY_TIMEOUT 60)

# On the corpus: a renamed, re-commented, re-indented copy of a valid alternative ranks
# first; two skeletons score at most 0.2; other valid alternatives stay below the copy.
add_test(NAME grader.similarity.corpus
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/similarity_test.sh $<TARGET_FILE:raylab_similarity>
                 $<TARGET_FILE:raylab_regions> ${CMAKE_BINARY_DIR}/similarity-test)
set_tests_properties(grader.similarity.corpus PROPERTIES TIMEOUT 300)

# A class with a broken archive, an empty folder and a submission that does not build
# still gets every file; its class.html in headless Chromium at 1280 px
# (grade/class_in_browser.cmake). Not in the sanitizer build (grading with ASan is slow).
if(NOT RAYLAB_SANITIZE)
  add_test(NAME grader.class_report_in_browser
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DGRADE=$<TARGET_FILE:raylab_grade>
                   -DWORK=${CMAKE_BINARY_DIR}/class-report-test -P ${CMAKE_SOURCE_DIR}/grader/grade/class_in_browser.cmake)
  set_tests_properties(grader.class_report_in_browser PROPERTIES TIMEOUT 900 COST 40
                       SKIP_REGULAR_EXPRESSION "SKIP: Chromium is not installed"
                       ENVIRONMENT "REGIONS_BIN=$<TARGET_FILE:raylab_regions>")
endif()
