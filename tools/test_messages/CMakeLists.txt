# The language of the public tests' failure messages (check_test_messages.cmake): the
# skeleton's public tests, and the assignment tests built against one wrong attempt
# (wrong_attempt/: region bodies spliced into the solution, as the grader's corpus
# does), whose messages must not ask whether a TODO is filled in.
# Built only where the solution is (the lab's own tree).

set(wrong_dir ${CMAKE_CURRENT_BINARY_DIR}/wrong_attempt)
set(wrong_sources)
foreach(f ${RAYLAB_ASSIGNMENT_FILES})
  add_custom_command(OUTPUT ${wrong_dir}/${f}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${wrong_dir}
                     COMMAND raylab_regions splice --only-changes ${CMAKE_SOURCE_DIR}/solution/${f}
                             ${CMAKE_CURRENT_SOURCE_DIR}/wrong_attempt/${f}.regions ${wrong_dir}/${f}
                     DEPENDS raylab_regions ${CMAKE_SOURCE_DIR}/solution/${f}
                             ${CMAKE_CURRENT_SOURCE_DIR}/wrong_attempt/${f}.regions
                     VERBATIM)
  list(APPEND wrong_sources ${wrong_dir}/${f})
endforeach()
file(GLOB assignment_tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/student/tests/assignment_*_test.cpp)
add_executable(assignment_tests_wrong_attempt ${assignment_tests} ${wrong_sources})
target_link_libraries(assignment_tests_wrong_attempt PRIVATE raylab_framework GTest::gtest GTest::gtest_main)
target_compile_options(assignment_tests_wrong_attempt PRIVATE ${RAYLAB_WARNINGS})

add_test(NAME skeleton.test_messages_in_both_languages
         COMMAND ${CMAKE_COMMAND} -DSKELETON_TESTS=$<TARGET_FILE:public_tests_student>
                 -DWRONG_TESTS=$<TARGET_FILE:assignment_tests_wrong_attempt>
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/test-messages-check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_messages.cmake)
set_tests_properties(skeleton.test_messages_in_both_languages PROPERTIES COST 3)
