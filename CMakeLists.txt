cmake_minimum_required(VERSION 3.25)
project(raylab LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(RAYLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(RAYLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
find_path(FAST_FLOAT_INCLUDE_DIR fast_float/fast_float.h REQUIRED)

set(RAYLAB_WARNINGS -Wall -Wextra -Wpedantic -Werror=return-type)

# ---------------------------------------------------------------------------
# The framework: everything under student/framework except the program's main().
# Compiled once and shared by every implementation.
file(GLOB RAYLAB_FRAMEWORK_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/student/framework/*/*.cpp)
list(FILTER RAYLAB_FRAMEWORK_SOURCES EXCLUDE REGEX "/app/")
add_library(raylab_framework STATIC ${RAYLAB_FRAMEWORK_SOURCES})
target_include_directories(raylab_framework PUBLIC
  ${CMAKE_SOURCE_DIR}/student/framework ${GLM_INCLUDE_DIR} ${FAST_FLOAT_INCLUDE_DIR})
target_compile_options(raylab_framework PRIVATE ${RAYLAB_WARNINGS})
target_compile_definitions(raylab_framework PUBLIC
  RAYLAB_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
target_link_libraries(raylab_framework PUBLIC PkgConfig::STB Threads::Threads)

# The files a student edits, as the handout names them.
set(RAYLAB_ASSIGNMENT_FILES TriangleMesh.cpp MeshLoader.cpp Triangle.cpp)

file(GLOB RAYLAB_PUBLIC_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/student/tests/*_test.cpp)

# raylab_add_implementation(<name> <dir>): the framework plus the assignment files
# found in <dir> make one implementation: raytracer_<name> and public_tests_<name>.
function(raylab_add_implementation name dir)
  set(sources)
  foreach(f ${RAYLAB_ASSIGNMENT_FILES})
    list(APPEND sources ${dir}/${f})
  endforeach()
  add_library(impl_${name} OBJECT ${sources})
  target_link_libraries(impl_${name} PUBLIC raylab_framework)
  target_compile_options(impl_${name} PRIVATE ${RAYLAB_WARNINGS})

  add_executable(raytracer_${name} ${CMAKE_SOURCE_DIR}/student/framework/app/main.cpp
                 $<TARGET_OBJECTS:impl_${name}>)
  target_link_libraries(raytracer_${name} PRIVATE raylab_framework)
  target_compile_options(raytracer_${name} PRIVATE ${RAYLAB_WARNINGS})

  add_executable(public_tests_${name} ${RAYLAB_PUBLIC_TEST_SOURCES} $<TARGET_OBJECTS:impl_${name}>)
  target_link_libraries(public_tests_${name} PRIVATE raylab_framework GTest::gtest GTest::gtest_main)
  target_compile_options(public_tests_${name} PRIVATE ${RAYLAB_WARNINGS})
  target_compile_definitions(public_tests_${name} PRIVATE
    RAYLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    RAYLAB_SHARED_MODELS_DIR="${CMAKE_SOURCE_DIR}/../shared/models")
endfunction()

raylab_add_implementation(solution ${CMAKE_SOURCE_DIR}/solution)
raylab_add_implementation(student ${CMAKE_SOURCE_DIR}/student/assignment)

enable_testing()
include(GoogleTest)
# The reference solution passes every public test.
gtest_discover_tests(public_tests_solution TEST_PREFIX "solution." DISCOVERY_TIMEOUT 60)
# The skeleton passes every framework test and fails every assignment test, exactly.
add_test(NAME skeleton.fails_exactly_the_assignment_tests
         COMMAND ${CMAKE_COMMAND} -DTEST_BINARY=$<TARGET_FILE:public_tests_student>
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/skeleton-check
                 -P ${CMAKE_SOURCE_DIR}/tools/check_skeleton.cmake)

# The raytracer program's command line (both builds).
foreach(impl solution student)
  add_test(NAME cli.${impl}
           COMMAND ${CMAKE_COMMAND} -DRAYTRACER=$<TARGET_FILE:raytracer_${impl}>
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/cli-test-${impl}
                   -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                   -P ${CMAKE_SOURCE_DIR}/student/tests/cli_test.cmake)
endforeach()
