# The lab's own tests beyond the public ones (not in the handout): the renderer with a
# known-wrong Triangle::hit, built from the solution and a region body (tools/regions).

# tests/nan_normal: a Triangle::hit whose normals are NaN. Its Triangle.cpp is the
# solution's with the region spliced in; the other two files are the solution's.
set(nan_dir ${CMAKE_CURRENT_BINARY_DIR}/nan_normal)
add_custom_command(
  OUTPUT ${nan_dir}/Triangle.cpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${nan_dir}
  COMMAND raylab_regions splice ${CMAKE_SOURCE_DIR}/solution/Triangle.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/nan_normal/Triangle.cpp.regions ${nan_dir}/Triangle.cpp
  DEPENDS raylab_regions ${CMAKE_SOURCE_DIR}/solution/Triangle.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/nan_normal/Triangle.cpp.regions
  COMMENT "Splicing the NaN-normal Triangle::hit into the solution's Triangle.cpp")
add_library(impl_nan_normal OBJECT ${nan_dir}/Triangle.cpp ${CMAKE_SOURCE_DIR}/solution/TriangleMesh.cpp
                                   ${CMAKE_SOURCE_DIR}/solution/MeshLoader.cpp)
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
