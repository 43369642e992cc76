# raylab_bench: the BVH against brute force and Embree 3, render scaling, mesh reader
# throughput. Embree (Debian libembree-dev) and tinyobjloader (libtinyobjloader-dev)
# are optional: without them the program builds and says what it skipped. Both are
# installed libraries, never bundled: with RAYLAB_BUNDLED_ONLY the system is not asked
# (an installed one was built for the system's compiler and standard library, not for
# the one a bundled-only build may use, such as clang with libc++).
if(NOT RAYLAB_BUNDLED_ONLY)
  find_package(embree 3 CONFIG QUIET)
  find_package(tinyobjloader CONFIG QUIET)
endif()

# Brute force is TriangleMesh::hit of the reference solution, or of the skeleton (the
# student's own code) in a handout that has no solution.
if(TARGET impl_solution)
  set(impl impl_solution)
else()
  set(impl impl_student)
endif()

set(dir ${CMAKE_CURRENT_LIST_DIR})
add_executable(raylab_bench ${dir}/bench.cpp ${dir}/BenchMeshes.cpp ${dir}/RaySets.cpp
               ${dir}/EmbreeMesh.cpp ${dir}/LoaderBench.cpp $<TARGET_OBJECTS:${impl}>)
target_link_libraries(raylab_bench PRIVATE raylab_framework)
target_compile_options(raylab_bench PRIVATE ${RAYLAB_WARNINGS})
target_compile_definitions(raylab_bench PRIVATE
  RAYLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  RAYLAB_SHARED_MODELS_DIR="${CMAKE_SOURCE_DIR}/../shared/models")

if(embree_FOUND)
  target_link_libraries(raylab_bench PRIVATE embree)
  target_compile_definitions(raylab_bench PRIVATE RAYLAB_HAVE_EMBREE)
  message(STATUS "raylab_bench: with Embree ${embree_VERSION}")
else()
  message(STATUS "raylab_bench: Embree 3 not found (libembree-dev): benchmarks without it")
endif()

if(TARGET tinyobjloader::tinyobjloader)
  target_link_libraries(raylab_bench PRIVATE tinyobjloader::tinyobjloader)
  target_compile_definitions(raylab_bench PRIVATE RAYLAB_HAVE_TINYOBJLOADER)
else()
  message(STATUS "raylab_bench: tinyobjloader not found (libtinyobjloader-dev): reader comparison skipped")
endif()

# The bench's rays on the bunny through every kernel of the BVH and brute force: the
# same bits (a lab test: it needs the shared models folder, and skips without it).
if(TARGET GTest::gtest_main)
  add_executable(bench_rays_test ${dir}/bench_rays_test.cpp ${dir}/BenchMeshes.cpp ${dir}/RaySets.cpp
                 $<TARGET_OBJECTS:${impl}>)
  target_link_libraries(bench_rays_test PRIVATE raylab_framework GTest::gtest_main)
  target_compile_options(bench_rays_test PRIVATE ${RAYLAB_WARNINGS})
  target_compile_definitions(bench_rays_test PRIVATE RAYLAB_SHARED_MODELS_DIR="${CMAKE_SOURCE_DIR}/../shared/models")
  # Registered as lab.bench_rays_same_bits_on_every_kernel by the top CMakeLists.txt
  # (after enable_testing()).
endif()
