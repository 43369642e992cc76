cmake_minimum_required(VERSION 3.21)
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

include(cmake/RaylabDependencies.cmake)
raylab_find_gtest()

# Warnings for our own code, per compiler. Sources are UTF-8 (comments and messages
# hold Japanese; without /utf-8, MSVC on a Japanese Windows reads them as code page 932).
if(MSVC)
  set(RAYLAB_WARNINGS /W4 /permissive-)
  add_compile_options(/utf-8 /bigobj)
  add_compile_definitions(NOMINMAX _CRT_SECURE_NO_WARNINGS)
else()
  set(RAYLAB_WARNINGS -Wall -Wextra -Wpedantic -Werror=return-type)
  # No fused multiply-add where the processor has it (arm64 Macs): the same image,
  # pixel for pixel, on every platform.
  add_compile_options(-ffp-contract=off)
  if(MINGW)
    add_compile_options(-Wa,-mbig-obj)
  endif()
endif()

# ---------------------------------------------------------------------------
# The framework: everything under student/framework except the program's main().
# Compiled once and shared by every implementation.
file(GLOB RAYLAB_FRAMEWORK_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/student/framework/*/*.cpp)
list(FILTER RAYLAB_FRAMEWORK_SOURCES EXCLUDE REGEX "/app/|StbImplementation")
add_library(raylab_framework STATIC ${RAYLAB_FRAMEWORK_SOURCES})
target_include_directories(raylab_framework PUBLIC ${CMAKE_SOURCE_DIR}/student/framework)
if(MINGW)
  # The BVH's AVX2 code: GCC for Windows cannot align the stack to the 32 bytes that
  # AVX registers spilled there want (GCC bug 54412); the assembler writes those moves
  # as unaligned ones instead, which work at any address.
  set_source_files_properties(${CMAKE_SOURCE_DIR}/student/framework/accel/BvhAvx2.cpp
                              PROPERTIES COMPILE_OPTIONS -Wa,-muse-unaligned-vector-move)
endif()
target_compile_options(raylab_framework PRIVATE ${RAYLAB_WARNINGS})
target_compile_definitions(raylab_framework PUBLIC
  RAYLAB_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
target_link_libraries(raylab_framework PUBLIC raylab::glm raylab_stb Threads::Threads PRIVATE raylab::fast_float)
if(WIN32)
  target_link_libraries(raylab_framework PUBLIC shell32) # CommandLineToArgvW (core/Platform.cpp)
endif()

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

  # Their own main (public_tests_main.cpp), not GTest::gtest_main: it sets the Windows
  # console to UTF-8 first, so that the tests' Japanese messages read right there.
  add_executable(public_tests_${name} ${RAYLAB_PUBLIC_TEST_SOURCES} ${CMAKE_SOURCE_DIR}/student/tests/public_tests_main.cpp
                 $<TARGET_OBJECTS:impl_${name}>)
  target_link_libraries(public_tests_${name} PRIVATE raylab_framework GTest::gtest)
  target_compile_options(public_tests_${name} PRIVATE ${RAYLAB_WARNINGS})
  target_compile_definitions(public_tests_${name} PRIVATE RAYLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # In the lab's own tree the public tests' data must be as shipped (TestSupport.h), and
  # the tests of the scanned meshes in ../shared/models are compiled in. A packed lab has
  # no ../shared beside it: there those tests do not exist (rather than skip).
  if("solution" IN_LIST RAYLAB_IMPLEMENTATIONS)
    target_compile_definitions(public_tests_${name} PRIVATE RAYLAB_LAB_TREE
      RAYLAB_SHARED_MODELS_DIR="${CMAKE_SOURCE_DIR}/../shared/models")
  endif()
endfunction()

# The lab's own tree has the reference solution beside the skeleton; the student
# handout has only the skeleton (the files students edit).
if(EXISTS ${CMAKE_SOURCE_DIR}/solution/TriangleMesh.cpp)
  set(RAYLAB_IMPLEMENTATIONS solution student)
else()
  set(RAYLAB_IMPLEMENTATIONS student)
endif()
foreach(impl ${RAYLAB_IMPLEMENTATIONS})
  if(impl STREQUAL "solution")
    raylab_add_implementation(solution ${CMAKE_SOURCE_DIR}/solution)
  else()
    raylab_add_implementation(student ${CMAKE_SOURCE_DIR}/student/assignment)
  endif()
endforeach()

# make bench: the acceleration structures against brute force and Embree. Built by
# default in the lab's own tree only: a student's build (the handout) leaves it out
# unless asked for with -DRAYLAB_BUILD_BENCH=ON.
if("solution" IN_LIST RAYLAB_IMPLEMENTATIONS)
  set(RAYLAB_BUILD_BENCH_DEFAULT ON)
else()
  set(RAYLAB_BUILD_BENCH_DEFAULT OFF)
endif()
option(RAYLAB_BUILD_BENCH "Build raylab_bench (make bench)" ${RAYLAB_BUILD_BENCH_DEFAULT})
if(RAYLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()

enable_testing()
include(GoogleTest)
if(TARGET bench_rays_test)
  add_test(NAME lab.bench_rays_same_bits_on_every_kernel COMMAND bench_rays_test)
  set_tests_properties(lab.bench_rays_same_bits_on_every_kernel PROPERTIES COST 15)
endif()
if("solution" IN_LIST RAYLAB_IMPLEMENTATIONS)
  # The reference solution passes every public test.
  gtest_discover_tests(public_tests_solution TEST_PREFIX "solution." DISCOVERY_TIMEOUT 60)
  # The skeleton passes every framework test and fails every assignment test, exactly.
  add_test(NAME skeleton.fails_exactly_the_assignment_tests
           COMMAND ${CMAKE_COMMAND} -DTEST_BINARY=$<TARGET_FILE:public_tests_student>
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/skeleton-check
                   -P ${CMAKE_SOURCE_DIR}/tools/check_skeleton.cmake)
  # COST (here and below): the test's seconds on a 2-core machine, for CTest to start the
  # long tests first where it has no record of their times yet (a clean clone).
  set_tests_properties(skeleton.fails_exactly_the_assignment_tests PROPERTIES COST 15)
  # No operating-system header outside core/Platform.cpp; no CMake newer than stated.
  add_test(NAME lab.portable COMMAND sh tools/check_portable.sh WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # The assignment regions: their parser and command, and the skeleton's drift from the solution.
  add_subdirectory(tools/regions)
  # Tests with known-wrong assignment code (tests/): the renderer with NaN normals; the
  # public tests' messages in the language asked for, the TODO hint only where a TODO is
  # untouched.
  add_subdirectory(tests)
  # Every C++ file is formatted by .clang-format (skipped without clang-format 14).
  add_test(NAME lab.format COMMAND sh tools/check_format.sh WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(lab.format PROPERTIES SKIP_RETURN_CODE 77)
else()
  # In the handout: the public tests against the student's own code.
  gtest_discover_tests(public_tests_student TEST_PREFIX "student." DISCOVERY_TIMEOUT 60)
endif()

# The raytracer program's command line (both builds).
foreach(impl ${RAYLAB_IMPLEMENTATIONS})
  add_test(NAME cli.${impl}
           COMMAND ${CMAKE_COMMAND} -DRAYTRACER=$<TARGET_FILE:raytracer_${impl}>
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/cli-test-${impl}
                   -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                   -P ${CMAKE_SOURCE_DIR}/student/tests/cli_test.cmake)
endforeach()
# The students' self-check (`make check`) and the image comparison it shares with the grader.
raylab_find_nlohmann_json()
add_subdirectory(student/tools/check)
# The grader (not in the handout).
if(EXISTS ${CMAKE_SOURCE_DIR}/grader/CMakeLists.txt)
  add_subdirectory(grader)
endif()

# The instructors' side, checked end to end (only where the solution is at hand; not
# in the sanitizer build, where grading 31 submissions compiled with ASan would take
# most of an hour and exercises no code that the other tests do not).
if("solution" IN_LIST RAYLAB_IMPLEMENTATIONS AND TARGET raylab_grade AND NOT RAYLAB_SANITIZE)
  # Every committed reference image equals a fresh render of the solution.
  add_test(NAME lab.references_up_to_date
           COMMAND sh tools/check_references.sh $<TARGET_FILE_DIR:raytracer_solution>
                   ${CMAKE_BINARY_DIR}/references-check
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(lab.references_up_to_date PROPERTIES COST 16)
  # The student handout holds no solution and no hidden tests (lab.handout), and builds
  # on its own (lab.handout_build).
  add_test(NAME lab.handout COMMAND sh tools/test_handout.sh ${CMAKE_BINARY_DIR}/handout-test contents
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  add_test(NAME lab.handout_build COMMAND sh tools/test_handout.sh ${CMAKE_BINARY_DIR}/handout-build-test build
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # The grading packages (Gradescope, PrairieLearn, Autolab), each unpacked into a
  # simulated tree of its platform and run through its own entrypoint on the solution,
  # the skeleton, a mutant and a broken grader; all three share one build of the packed
  # grader tree (the fixture: Gradescope's setup.sh).
  add_test(NAME lab.grader_package_build
           COMMAND sh tools/test_grader_package_build.sh ${CMAKE_BINARY_DIR}/package-test
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(lab.grader_package_build PROPERTIES FIXTURES_SETUP raylab_grader_package)
  foreach(platform gradescope prairielearn autolab)
    add_test(NAME lab.${platform} COMMAND sh tools/test_${platform}.sh ${CMAKE_BINARY_DIR}/package-test
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    # The mutant is put together with the lab's built raylab_regions, not one compiled per test.
    set_tests_properties(lab.${platform} PROPERTIES FIXTURES_REQUIRED raylab_grader_package TIMEOUT 1800
                         ENVIRONMENT "REGIONS_BIN=$<TARGET_FILE:raylab_regions>")
  endforeach()
  set_tests_properties(lab.handout lab.handout_build PROPERTIES ENVIRONMENT "REGIONS_BIN=$<TARGET_FILE:raylab_regions>")
  set_tests_properties(lab.handout_build lab.grader_package_build PROPERTIES TIMEOUT 1800)
  # What compiles a packed tree from its source, and what needs that build, carries the
  # label "package": make test leaves it to make test-platforms, which builds the same
  # trees with the other toolchains too (a packed tree's build takes 2 to 3 minutes here).
  set_tests_properties(lab.handout_build lab.grader_package_build lab.gradescope lab.prairielearn lab.autolab
                       PROPERTIES LABELS package)
  # `make check` runs the public tests on the student's code, wherever it is run.
  add_test(NAME lab.make_check
           COMMAND sh tools/test_make_check.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/make-check-test
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(lab.make_check PROPERTIES COST 22)
endif()
