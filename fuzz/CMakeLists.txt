# libFuzzer targets for the lab's input readers, built with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer. A project of its own (the lab itself builds with any
# compiler); fuzz/run.sh configures it into build/fuzz and runs the targets:
#
#   fuzz_scene  parseSceneText, then buildScene on what parses
#   fuzz_obj    parseObj
#   fuzz_ply    parsePly (ascii, binary_little_endian, binary_big_endian)
cmake_minimum_required(VERSION 3.21)
project(raylab_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

get_filename_component(RAYLAB_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

include(${RAYLAB_ROOT}/cmake/RaylabDependencies.cmake)

set(FUZZ_WARNINGS -Wall -Wextra -Wpedantic -Werror=return-type)
set(FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# fuzz_scene builds scenes, and a scene names mesh and texture files. Scenes are read as
# if they lay in this empty folder, which is also the models folder, so that no file
# is found and none is read (fuzz_scene skips scenes whose strings hold a '/' or a '\').
set(FUZZ_EMPTY_DIR ${CMAKE_BINARY_DIR}/empty)
file(MAKE_DIRECTORY ${FUZZ_EMPTY_DIR})

# The framework and the skeleton's assignment files (which no fuzz target reaches),
# with coverage for libFuzzer.
file(GLOB FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${RAYLAB_ROOT}/student/framework/*/*.cpp)
list(FILTER FRAMEWORK_SOURCES EXCLUDE REGEX "/app/|StbImplementation")
add_library(fuzz_framework STATIC ${FRAMEWORK_SOURCES}
            ${RAYLAB_ROOT}/student/assignment/TriangleMesh.cpp
            ${RAYLAB_ROOT}/student/assignment/MeshLoader.cpp
            ${RAYLAB_ROOT}/student/assignment/Triangle.cpp)
target_include_directories(fuzz_framework PUBLIC ${RAYLAB_ROOT}/student/framework)
target_compile_options(fuzz_framework PRIVATE ${FUZZ_WARNINGS} -fsanitize=fuzzer-no-link PUBLIC ${FUZZ_SANITIZERS})
target_compile_definitions(fuzz_framework PUBLIC RAYLAB_MODELS_DIR="${FUZZ_EMPTY_DIR}")
target_link_libraries(fuzz_framework PUBLIC raylab::glm raylab::fast_float raylab_stb Threads::Threads)
target_link_options(fuzz_framework PUBLIC -fsanitize=address,undefined)

foreach(target fuzz_scene fuzz_obj fuzz_ply)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE fuzz_framework)
  target_compile_options(${target} PRIVATE ${FUZZ_WARNINGS} -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE FUZZ_EMPTY_DIR="${FUZZ_EMPTY_DIR}")
endforeach()
