# The hidden tests: GoogleTest cases in the suites hidden_mesh_hit,
# hidden_mesh_shadowHit, hidden_smooth_normals and hidden_interpolation (the rubric
# gives points per suite). They run in the grader's process and judge what a
# submission's probe (grader/probe) answers; the submission's code never runs here.
# The probe is the program named by the environment variable RAYLAB_PROBE; messages
# are in the language of RAYLAB_LANG (en or ja, see grader/imgdiff/Language.h), worded
# by the tables of Messages.cpp. Never shipped to students.

if(NOT DEFINED RAYLAB_WARNINGS)
  set(RAYLAB_WARNINGS -Wall -Wextra -Wpedantic -Werror=return-type)
endif()

set(dir ${CMAKE_CURRENT_LIST_DIR})
# Judging (Support.cpp: answers -> diagnoses) and wording (Messages.cpp: diagnoses -> text).
add_library(raylab_hidden_support STATIC ${dir}/Support.cpp ${dir}/Messages.cpp)
target_include_directories(raylab_hidden_support PUBLIC ${dir})
target_link_libraries(raylab_hidden_support PUBLIC raylab_probe_client raylab_framework GTest::gtest)
target_compile_options(raylab_hidden_support PRIVATE ${RAYLAB_WARNINGS})

add_executable(hidden_tests
  ${dir}/mesh_hit_test.cpp
  ${dir}/mesh_shadow_hit_test.cpp
  ${dir}/smooth_normals_test.cpp
  ${dir}/interpolation_test.cpp)
target_link_libraries(hidden_tests PRIVATE raylab_hidden_support GTest::gtest GTest::gtest_main)
target_compile_options(hidden_tests PRIVATE ${RAYLAB_WARNINGS})
if(NOT RAYLAB_HAVE_SOLUTION)
  return() # a deployed grader: no solution to check the hidden tests against
endif()

# The judging and the message tables on hand-made answers, without a probe.
add_executable(hidden_support_tests ${dir}/judging_test.cpp ${dir}/messages_test.cpp)
target_link_libraries(hidden_support_tests PRIVATE raylab_hidden_support GTest::gtest GTest::gtest_main)
target_compile_options(hidden_support_tests PRIVATE ${RAYLAB_WARNINGS})
gtest_discover_tests(hidden_support_tests TEST_PREFIX "grader.hidden_support." DISCOVERY_TIMEOUT 60)
# The CTest runs below need both probes built.
add_dependencies(hidden_tests probe_solution probe_student)

# Against the solution's probe every hidden test passes.
add_test(NAME grader.hidden_tests.solution COMMAND hidden_tests)
set_tests_properties(grader.hidden_tests.solution PROPERTIES
  ENVIRONMENT "RAYLAB_PROBE=$<TARGET_FILE:probe_solution>;RAYLAB_LANG=en"
  TIMEOUT 300)

# Against the skeleton's probe every hidden test fails, except the few listed in
# skeleton_may_pass.txt (they check what the skeleton already does right); the pass
# count is printed. The Japanese run checks that the feedback comes out in Japanese.
foreach(lang en ja)
  add_test(NAME grader.hidden_tests.skeleton_${lang}
           COMMAND ${CMAKE_COMMAND}
                   -DTEST_BINARY=$<TARGET_FILE:hidden_tests>
                   -DPROBE=$<TARGET_FILE:probe_student>
                   -DLANG=${lang}
                   -DALLOWED=${dir}/skeleton_may_pass.txt
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/hidden-tests-skeleton-${lang}
                   -P ${dir}/check_skeleton.cmake)
  set_tests_properties(grader.hidden_tests.skeleton_${lang} PROPERTIES TIMEOUT 300)
endforeach()
