# The lab's own tests with known-wrong assignment code (not in the handout). Each wrong
# implementation is the solution with some region bodies spliced in (tools/regions), as
# the grader's corpus is made: <name>/<file>.regions for each file that differs.

# raylab_spliced_sources(<out var> <name> [<regions dir>]): the three assignment files of
# implementation <name>: the solution's, each with <regions dir>/<file>.regions spliced in
# where that exists (<regions dir>: tests/<name> unless given).
function(raylab_spliced_sources out name)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set(regions ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  if(ARGC GREATER 2)
    set(regions ${ARGV2})
  endif()
  set(sources)
  foreach(f ${RAYLAB_ASSIGNMENT_FILES})
    set(bodies ${regions}/${f}.regions)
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

# pixel_trace/: the pixel trace's findings (render/PixelTrace.h). trace_scan_<impl> traces
# every pixel of a scene with implementation <impl>. Each wrong implementation must raise
# its finding kind on a small analytic scene (pixel_trace/scenes/), and the solution none
# on any pixel of those scenes and of the shipped ones (camera rays: mesh_test*,
# texcoord_debug, textured; shadow rays: phong_shadow; reflected rays: mirror).
add_library(trace_scan_main OBJECT pixel_trace/trace_scan.cpp)
target_link_libraries(trace_scan_main PUBLIC raylab_framework)
target_compile_options(trace_scan_main PRIVATE ${RAYLAB_WARNINGS})
# raylab_trace_scan(<impl> <sources or objects>...)
function(raylab_trace_scan impl)
  add_executable(trace_scan_${impl} $<TARGET_OBJECTS:trace_scan_main> ${ARGN})
  target_link_libraries(trace_scan_${impl} PRIVATE raylab_framework)
  target_compile_options(trace_scan_${impl} PRIVATE ${RAYLAB_WARNINGS})
endfunction()
# raylab_trace_test(<impl> <scene> <kind or none> [trace_scan options...])
function(raylab_trace_test impl scene kind)
  get_filename_component(name ${scene} NAME_WE)
  if(scene MATCHES "^${CMAKE_SOURCE_DIR}/scenes/")
    set(name scenes.${name})
  endif()
  add_test(NAME lab.pixel_trace.${impl}.${name}
           COMMAND trace_scan_${impl} ${scene} ${ARGN} --expect ${kind})
endfunction()

raylab_trace_scan(solution $<TARGET_OBJECTS:impl_solution>)
raylab_trace_scan(nan_normal $<TARGET_OBJECTS:impl_nan_normal>)
set(trace_scenes ${CMAKE_CURRENT_SOURCE_DIR}/pixel_trace/scenes)
foreach(scene layers close shadow mirror tent)
  raylab_trace_test(solution ${trace_scenes}/${scene}.cfg none)
endforeach()
foreach(scene mesh_test mesh_test_smooth texcoord_debug textured phong_shadow mirror)
  raylab_trace_test(solution ${CMAKE_SOURCE_DIR}/scenes/${scene}.cfg none --size 96,96)
endforeach()
set_tests_properties(lab.pixel_trace.solution.scenes.mirror PROPERTIES COST 3)

# The corpus mutants whose mistake a finding names (grader/corpus/mutants/<name>), and
# wrong implementations for the kinds no mutant shows (pixel_trace/wrong/<name>):
# name, scene, the kind it must raise.
set(trace_cases
    first_hit:layers:not_nearest
    no_narrowing:layers:not_nearest
    record_from_last:layers:not_nearest
    hit_ignores_tmax:layers:hit_outside_interval
    ignore_tmin:mirror:hit_outside_interval
    hit_shrinks_tmin:close:missed_hit
    record_without_texcoord:layers:texcoord_outside_triangle
    shadow_ignores_tmax:shadow:false_blocker
    shadow_inverted:shadow:missed_blocker
    shadow_last_answer:shadow:missed_blocker
    shadow_shrinks_interval:shadow:missed_blocker
    unnormalized_interp:tent:normal_not_unit
    index_without_stride:tent:vertex_normal_zero
    vertexface_two_vertices:layers:vertex_normal_zero
    wrong/record_of_first:layers:record_not_of_nearest
    wrong/shadow_tmin_zero:tent:self_shadow
    wrong/negated_normal:tent:normal_opposes_face
    wrong/normalized_texcoord:tent:texcoord_not_finite
    wrong/sum_not_normalized:tent:vertex_normal_not_unit)
foreach(case ${trace_cases})
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 entry)
  list(GET parts 1 scene)
  list(GET parts 2 kind)
  get_filename_component(impl ${entry} NAME)
  if(entry MATCHES "^wrong/")
    set(regions ${CMAKE_CURRENT_SOURCE_DIR}/pixel_trace/${entry})
  else()
    set(regions ${CMAKE_SOURCE_DIR}/grader/corpus/mutants/${entry})
  endif()
  raylab_spliced_sources(sources pixel_trace/impl/${impl} ${regions})
  raylab_trace_scan(${impl} ${sources})
  raylab_trace_test(${impl} ${trace_scenes}/${scene}.cfg ${kind})
endforeach()
# A NaN normal (nan_normal/): normal_not_finite.
raylab_trace_test(nan_normal ${trace_scenes}/tent.cfg normal_not_finite)

# raytracer --pixel --json against the documented schema (docs/pixel-trace.schema.json).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME lab.pixel_trace.json_schema
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pixel_trace/check_trace_json.py
                   ${CMAKE_SOURCE_DIR}/docs/pixel-trace.schema.json ${trace_scenes}
                   $<TARGET_FILE:raytracer_solution> $<TARGET_FILE:raytracer_nan_normal>)
endif()
