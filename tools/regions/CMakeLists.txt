# The assignment regions (Regions.h): the parser, the raylab_regions command (used by
# grader/corpus/check_corpus.sh and tools/test_handout.sh) and the lab's checks on the
# regions: the parser's own tests and the skeleton's drift from the solution.
# Built only where the solution is (the lab's own tree).

add_library(raylab_regions_lib STATIC Regions.cpp)
target_include_directories(raylab_regions_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raylab_regions_lib PUBLIC raylab_framework)
target_compile_options(raylab_regions_lib PRIVATE ${RAYLAB_WARNINGS})

add_executable(raylab_regions regions_main.cpp)
target_link_libraries(raylab_regions PRIVATE raylab_regions_lib)
target_compile_options(raylab_regions PRIVATE ${RAYLAB_WARNINGS})

add_executable(regions_tests regions_test.cpp skeleton_drift_test.cpp)
target_link_libraries(regions_tests PRIVATE raylab_regions_lib GTest::gtest GTest::gtest_main)
target_compile_options(regions_tests PRIVATE ${RAYLAB_WARNINGS})
target_compile_definitions(regions_tests PRIVATE RAYLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(regions_tests TEST_PREFIX "lab." DISCOVERY_TIMEOUT 60)
