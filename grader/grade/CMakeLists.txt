# raylab_grade: the grading of one submission or a class.

# What a submission's three files are linked with: the probe's main and protocol, or the
# raytracer's main, then the pristine framework (built once, here).
add_library(raylab_probe_main STATIC ${CMAKE_SOURCE_DIR}/grader/probe/probe_main.cpp)
target_link_libraries(raylab_probe_main PUBLIC raylab_probe_protocol raylab_framework)
target_compile_options(raylab_probe_main PRIVATE ${RAYLAB_WARNINGS})
add_library(raylab_app_main STATIC ${CMAKE_SOURCE_DIR}/student/framework/app/main.cpp)
target_link_libraries(raylab_app_main PUBLIC raylab_framework)
target_compile_options(raylab_app_main PRIVATE ${RAYLAB_WARNINGS})

set(sanitize_flags "")
if(RAYLAB_SANITIZE)
  set(sanitize_flags ";-fsanitize=address,undefined")
endif()
set(RAYLAB_SUBMISSION_COMPILE_FLAGS
    "-std=c++17;-O2;-Wall;-Wextra${sanitize_flags}")
set(libs_tail "$<TARGET_FILE:raylab_framework>;$<TARGET_FILE:raylab_stb>;-pthread${sanitize_flags}")
set(RAYLAB_PROBE_LINK
    "$<TARGET_FILE:raylab_probe_main>;$<TARGET_FILE:raylab_probe_protocol>;${libs_tail}")
set(RAYLAB_RAYTRACER_LINK "$<TARGET_FILE:raylab_app_main>;${libs_tail}")
set(RAYLAB_HIDDEN_TESTS "$<TARGET_FILE:hidden_tests>")
if(RAYLAB_HAVE_SOLUTION)
  set(RAYLAB_HAVE_SOLUTION_01 true)
  set(RAYLAB_REFERENCE_RAYTRACER "$<TARGET_FILE:raytracer_solution>")
else()
  set(RAYLAB_HAVE_SOLUTION_01 false)
  set(RAYLAB_REFERENCE_RAYTRACER "")
endif()
configure_file(GraderConfig.h.in ${CMAKE_CURRENT_BINARY_DIR}/GraderConfig.h.in2 @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/GraderConfig.h
     INPUT ${CMAKE_CURRENT_BINARY_DIR}/GraderConfig.h.in2)

# The result model and a writer per platform (results/ResultWriters.h).
raylab_find_nlohmann_json()
add_library(raylab_results STATIC results/ResultModel.cpp results/ResultWriters.cpp results/GradescopeWriter.cpp
                                  results/PrairieLearnWriter.cpp results/AutolabWriter.cpp results/EmbeddedPng.cpp)
target_include_directories(raylab_results PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raylab_results PUBLIC raylab_imgdiff nlohmann_json::nlohmann_json)
target_compile_options(raylab_results PRIVATE ${RAYLAB_WARNINGS})

# A submission's files, found in a folder or read from its archive (libarchive: Debian's
# libarchive-dev, which tools/install-deps.sh installs, the grading images' too), a
# class's submissions, the grader's own programs run: shared with raylab_similarity.
find_package(LibArchive REQUIRED)
add_library(raylab_submission STATIC Submission.cpp Archive.cpp ClassFolder.cpp TrustedRun.cpp)
target_include_directories(raylab_submission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raylab_submission PUBLIC raylab_sandbox raylab_framework PRIVATE LibArchive::LibArchive)
target_compile_options(raylab_submission PRIVATE ${RAYLAB_WARNINGS})

add_executable(raylab_grade grade_main.cpp Grade.cpp GradeClass.cpp ClassReport.cpp Build.cpp
                            Rubric.cpp Limits.cpp Calibration.cpp Isolation.cpp results/FailedGrading.cpp)
target_include_directories(raylab_grade PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(raylab_grade PRIVATE raylab_submission raylab_probe_client raylab_results raylab_hidden_support
                                           nlohmann_json::nlohmann_json Threads::Threads)
target_compile_options(raylab_grade PRIVATE ${RAYLAB_WARNINGS})
# Everything a grading run links or runs is built with the grader.
add_dependencies(raylab_grade raylab_probe_main raylab_app_main raylab_framework raylab_stb hidden_tests)
if(RAYLAB_HAVE_SOLUTION)
  # The pixel trace of a failed image, the reference solution's beside the submission's.
  add_dependencies(raylab_grade raytracer_solution)
endif()

# The writers' own tests (not in a deployed grader, which has no solution and no tests).
if(RAYLAB_HAVE_SOLUTION AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/results/results_test.cpp)
  add_executable(results_tests results/results_test.cpp results/FailedGrading.cpp Rubric.cpp)
  target_link_libraries(results_tests PRIVATE raylab_results raylab_stb GTest::gtest GTest::gtest_main)
  target_compile_options(results_tests PRIVATE ${RAYLAB_WARNINGS})
  target_compile_definitions(results_tests PRIVATE RAYLAB_RUBRIC="${CMAKE_SOURCE_DIR}/grader/rubric.json")
  gtest_discover_tests(results_tests TEST_PREFIX "grader.results." DISCOVERY_TIMEOUT 60)
  # class.html's parts on hand-written classes (ClassReport.h).
  add_executable(class_report_tests class_report_test.cpp ClassReport.cpp)
  target_link_libraries(class_report_tests PRIVATE raylab_hidden_support raylab_imgdiff nlohmann_json::nlohmann_json
                                                   GTest::gtest GTest::gtest_main)
  target_compile_options(class_report_tests PRIVATE ${RAYLAB_WARNINGS})
  gtest_discover_tests(class_report_tests TEST_PREFIX "grader.class_report." DISCOVERY_TIMEOUT 60)
endif()

# The archive reader's tests: archives written as students' tools write them, built in the test.
if(EXISTS ${CMAKE_SOURCE_DIR}/grader/tests/archive_test.cpp)
  add_executable(archive_tests ${CMAKE_SOURCE_DIR}/grader/tests/archive_test.cpp)
  target_link_libraries(archive_tests PRIVATE raylab_submission LibArchive::LibArchive GTest::gtest GTest::gtest_main)
  target_compile_options(archive_tests PRIVATE ${RAYLAB_WARNINGS})
  target_compile_definitions(archive_tests PRIVATE RAYLAB_SKELETON_DIR="${CMAKE_SOURCE_DIR}/student/assignment")
  gtest_discover_tests(archive_tests TEST_PREFIX "grader.archive." DISCOVERY_TIMEOUT 60)
endif()
