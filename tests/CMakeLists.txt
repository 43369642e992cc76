# The lab's own tests with known-wrong assignment code (not in the handout). Each wrong
# implementation is the solution with some region bodies spliced in (tools/regions), as
# the grader's corpus is made: <name>/<file>.regions for each file that differs.

# raylab_spliced_sources(<out var> <name>): the three assignment files of implementation
# <name>: the solution's, each with <name>/<file>.regions spliced in where that exists.
function(raylab_spliced_sources out name)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set(sources)
  foreach(f ${RAYLAB_ASSIGNMENT_FILES})
    set(bodies ${CMAKE_CURRENT_SOURCE_DIR}/${name}/${f}.regions)
    if(EXISTS ${bodies})
      add_custom_command(OUTPUT ${dir}/${f}
                         COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
                         COMMAND raylab_regions splice --only-changes ${CMAKE_SOURCE_DIR}/solution/${f} ${bodies}
                                 ${dir}/${f}
                         DEPENDS raylab_regions ${CMAKE_SOURCE_DIR}/solution/${f} ${bodies}
                         VERBATIM)
      list(APPEND sources ${dir}/${f})
    else()
      list(APPEND sources ${CMAKE_SOURCE_DIR}/solution/${f})
    endif()
  endforeach()
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

# nan_normal/: a Triangle::hit whose normals are NaN. The renderer paints those pixels
# magenta and the raytracer counts them on stderr.
raylab_spliced_sources(nan_sources nan_normal)
add_library(impl_nan_normal OBJECT ${nan_sources})
target_link_libraries(impl_nan_normal PUBLIC raylab_framework)

add_executable(raytracer_nan_normal ${CMAKE_SOURCE_DIR}/student/framework/app/main.cpp
                                    $<TARGET_OBJECTS:impl_nan_normal>)
target_link_libraries(raytracer_nan_normal PRIVATE raylab_framework)
target_compile_options(raytracer_nan_normal PRIVATE ${RAYLAB_WARNINGS})

add_executable(nan_render_test nan_normal/nan_render_test.cpp $<TARGET_OBJECTS:impl_nan_normal>)
target_link_libraries(nan_render_test PRIVATE raylab_framework GTest::gtest GTest::gtest_main)
target_compile_options(nan_render_test PRIVATE ${RAYLAB_WARNINGS})
target_compile_definitions(nan_render_test PRIVATE RAYLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(nan_render_test TEST_PREFIX "lab." DISCOVERY_TIMEOUT 60)

add_test(NAME lab.nan_normal.cli
         COMMAND ${CMAKE_COMMAND} -DRAYTRACER=$<TARGET_FILE:raytracer_nan_normal>
                 -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/nan-cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/nan_normal/nan_cli_test.cmake)

# test_messages/: the language of the public tests' failure messages
# (check_test_messages.cmake): the skeleton's public tests, and the assignment tests
# built against one wrong attempt (test_messages/wrong_attempt), whose messages must not
# ask whether a TODO is filled in.
raylab_spliced_sources(wrong_sources test_messages/wrong_attempt)
file(GLOB assignment_tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/student/tests/assignment_*_test.cpp)
add_executable(assignment_tests_wrong_attempt ${assignment_tests} ${wrong_sources})
target_link_libraries(assignment_tests_wrong_attempt PRIVATE raylab_framework GTest::gtest GTest::gtest_main)
target_compile_options(assignment_tests_wrong_attempt PRIVATE ${RAYLAB_WARNINGS})

add_test(NAME skeleton.test_messages_in_both_languages
         COMMAND ${CMAKE_COMMAND} -DSKELETON_TESTS=$<TARGET_FILE:public_tests_student>
                 -DWRONG_TESTS=$<TARGET_FILE:assignment_tests_wrong_attempt>
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/test-messages-check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/test_messages/check_test_messages.cmake)
set_tests_properties(skeleton.test_messages_in_both_languages PROPERTIES COST 3)
