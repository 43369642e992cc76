# The students' self-check (`make check`): raylab_check renders each scene with their
# raytracer, compares it with the scene's reference image the way the grader does and
# writes an HTML report. The image comparison and the report (raylab_imgdiff) live here,
# in the handout; the grader builds on them (grader/imgdiff, grader/grade).

# Built on the framework: its core/ (Platform, AtomicWrite) and PNG encoding.
add_library(raylab_imgdiff STATIC ImageDiff.cpp ZoomRegion.cpp Report.cpp Phrases.cpp GtestResults.cpp SceneReference.cpp
            TraceReport.cpp)
target_include_directories(raylab_imgdiff PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(raylab_imgdiff PUBLIC cxx_std_17)
target_compile_options(raylab_imgdiff PRIVATE ${RAYLAB_WARNINGS})
# The public tests' results come as GoogleTest's JSON (GtestResults.cpp): nlohmann-json,
# installed or from the packed lab's third_party/.
target_link_libraries(raylab_imgdiff PUBLIC raylab_framework PRIVATE nlohmann_json::nlohmann_json)

add_executable(raylab_check check_main.cpp)
target_link_libraries(raylab_check PRIVATE raylab_imgdiff)
target_compile_options(raylab_check PRIVATE ${RAYLAB_WARNINGS})
