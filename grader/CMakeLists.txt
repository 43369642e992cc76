# The grader's untrusted-code core: the sandbox, the probe (the one program that runs
# a submission's code) and the client the hidden tests use to ask it questions.

# raylab_sandbox: runs a program with limits, isolated where bubblewrap works.
add_library(raylab_sandbox STATIC sandbox/Sandbox.cpp sandbox/SandboxChild.cpp)
target_include_directories(raylab_sandbox PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(raylab_sandbox PRIVATE ${RAYLAB_WARNINGS})

# The values a probe is asked about and answers (ProbeTypes.h) and their encoding,
# shared by the client and every probe.
add_library(raylab_probe_protocol STATIC probe/ProbeTypes.cpp probe/ProbeProtocol.cpp)
target_include_directories(raylab_probe_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(raylab_probe_protocol PUBLIC raylab_framework)
target_compile_options(raylab_probe_protocol PRIVATE ${RAYLAB_WARNINGS})

# raylab_probe_client: ProbeClient, for the hidden tests.
add_library(raylab_probe_client STATIC probe/ProbeClient.cpp)
target_link_libraries(raylab_probe_client PUBLIC raylab_probe_protocol raylab_framework raylab_sandbox)
target_compile_options(raylab_probe_client PRIVATE ${RAYLAB_WARNINGS})

# raylab_add_probe(<name> <dir>): probe_<name>, the probe built around the assignment
# files (TriangleMesh.cpp, MeshLoader.cpp, Triangle.cpp) found in <dir>.
function(raylab_add_probe name dir)
  set(sources ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/probe/probe_main.cpp)
  foreach(f ${RAYLAB_ASSIGNMENT_FILES})
    list(APPEND sources ${dir}/${f})
  endforeach()
  add_executable(probe_${name} ${sources})
  target_link_libraries(probe_${name} PRIVATE raylab_probe_protocol raylab_framework)
  target_compile_options(probe_${name} PRIVATE ${RAYLAB_WARNINGS})
endfunction()

raylab_add_probe(student ${CMAKE_SOURCE_DIR}/student/assignment)
# The grader's own checks need the reference solution; a deployed grader (the
# Gradescope package) has none and builds only what grading needs.
set(RAYLAB_HAVE_SOLUTION FALSE)
if("solution" IN_LIST RAYLAB_IMPLEMENTATIONS)
  set(RAYLAB_HAVE_SOLUTION TRUE)
  raylab_add_probe(solution ${CMAKE_SOURCE_DIR}/solution)
endif()

if(RAYLAB_HAVE_SOLUTION)
# ---------------------------------------------------------------------------
# Self-tests: the sandbox's limits and the client, against purpose-written
# misbehaving programs (tests/evil) and the solution's and skeleton's probes.

set(RAYLAB_EVIL_DIR ${CMAKE_BINARY_DIR}/grader-evil)

# The misbehaving programs are built without sanitizers, whose run-time reserves
# terabytes of address space and so cannot start under a memory limit.
function(raylab_add_evil name source)
  add_executable(${name} tests/evil/${source})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${RAYLAB_EVIL_DIR}
                                           COMPILE_OPTIONS "${RAYLAB_WARNINGS}" LINK_OPTIONS "")
  target_compile_definitions(${name} PRIVATE ${ARGN})
  list(APPEND RAYLAB_EVIL_TARGETS ${name})
  set(RAYLAB_EVIL_TARGETS ${RAYLAB_EVIL_TARGETS} PARENT_SCOPE)
endfunction()

set(RAYLAB_EVIL_TARGETS)
raylab_add_evil(misbehave misbehave.cpp)
raylab_add_evil(probe_exit_in_static_init probe_exit_in_static_init.cpp)
raylab_add_evil(probe_garbage_answer probe_garbage_answer.cpp)
raylab_add_evil(probe_short_answer probe_short_answer.cpp)
raylab_add_evil(probe_kills_parent probe_kills_parent.cpp)
raylab_add_evil(probe_spins probe_misbehaves.cpp PROBE_SPINS)
raylab_add_evil(probe_allocates probe_misbehaves.cpp PROBE_ALLOCATES)
raylab_add_evil(probe_floods probe_misbehaves.cpp PROBE_FLOODS)
# The solution's probe with a static initializer that prints (tests/evil/probe_prints_at_start.cpp).
raylab_add_probe(prints_at_start ${CMAKE_SOURCE_DIR}/solution)
target_sources(probe_prints_at_start PRIVATE tests/evil/probe_prints_at_start.cpp)
set_target_properties(probe_prints_at_start PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${RAYLAB_EVIL_DIR})
list(APPEND RAYLAB_EVIL_TARGETS probe_prints_at_start)

add_executable(grader_self_tests tests/sandbox_test.cpp tests/probe_client_test.cpp)
target_link_libraries(grader_self_tests PRIVATE raylab_probe_client raylab_sandbox GTest::gtest GTest::gtest_main)
target_compile_options(grader_self_tests PRIVATE ${RAYLAB_WARNINGS})
target_compile_definitions(grader_self_tests PRIVATE
  RAYLAB_EVIL_DIR="${RAYLAB_EVIL_DIR}"
  RAYLAB_PROBE_SOLUTION="$<TARGET_FILE:probe_solution>"
  RAYLAB_PROBE_STUDENT="$<TARGET_FILE:probe_student>")
add_dependencies(grader_self_tests probe_solution probe_student ${RAYLAB_EVIL_TARGETS})

# The sandbox tests time limits and count processes: one at a time. As root each
# sandboxed run has a user id of its own, and they run beside the other tests, under the
# lock of the lab tree's modes (grader.grade.*: a grading with rlimits only closes the
# tree to other users while it runs); as another user RLIMIT_NPROC counts that user's
# every process, and they run alone (after the others: a COST would make CTest wait for
# every running test before each of them).
execute_process(COMMAND id -u OUTPUT_VARIABLE configuring_uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(configuring_uid STREQUAL "0")
  set(RAYLAB_SANDBOX_TEST_SCHEDULE RESOURCE_LOCK raylab_lab_tree_mode COST 1)
else()
  set(RAYLAB_SANDBOX_TEST_SCHEDULE RUN_SERIAL TRUE)
endif()
gtest_discover_tests(grader_self_tests TEST_PREFIX "grader." DISCOVERY_TIMEOUT 60
                     PROPERTIES ${RAYLAB_SANDBOX_TEST_SCHEDULE})

# The same self-tests, and the hidden tests, once more from copies of the probes and the
# misbehaving programs in a folder closed to other users (tests/private_folder_test.cmake).
add_test(NAME grader.self_tests_from_a_private_folder
         COMMAND ${CMAKE_COMMAND} -DSELF_TESTS=$<TARGET_FILE:grader_self_tests> -DHIDDEN_TESTS=$<TARGET_FILE:hidden_tests>
                 -DPROBE_SOLUTION=$<TARGET_FILE:probe_solution> -DPROBE_STUDENT=$<TARGET_FILE:probe_student>
                 -DEVIL_DIR=${RAYLAB_EVIL_DIR} -DWORK=${CMAKE_BINARY_DIR}/grader-private-folder-test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/private_folder_test.cmake)
set_tests_properties(grader.self_tests_from_a_private_folder PROPERTIES TIMEOUT 600 ${RAYLAB_SANDBOX_TEST_SCHEDULE}
                                                                     COST 23)
endif()

# Image comparison and the HTML report; the hidden tests; the grading program.
add_subdirectory(imgdiff)
add_subdirectory(hidden_tests)
add_subdirectory(grade)
# Similarity over the assignment regions (needs tools/regions: the lab's own tree only).
if(RAYLAB_HAVE_SOLUTION AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/similarity/CMakeLists.txt)
  add_subdirectory(similarity)
endif()

if(RAYLAB_HAVE_SOLUTION AND NOT RAYLAB_SANITIZE)
  # The corpus of known-wrong and valid submissions (corpus/README.md) is well formed, and
  # the grader tells every one of them apart. Not in the sanitizer build, where grading 31
  # submissions compiled with ASan would take most of an hour.
  raylab_find_nlohmann_json()
  add_executable(check_corpus corpus/check_corpus.cpp)
  target_link_libraries(check_corpus PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(check_corpus PRIVATE ${RAYLAB_WARNINGS})
  add_test(NAME lab.corpus_well_formed COMMAND sh corpus/check_corpus.sh --lint
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(lab.corpus_well_formed PROPERTIES ENVIRONMENT "REGIONS_BIN=$<TARGET_FILE:raylab_regions>")
  # One test per submission (lab.grader_discriminates.<solution|skeleton|valid.NAME|mutants.NAME>),
  # so that a failure names its submission and CTest spreads the gradings over the cores.
  # COST: in a clean clone, where CTest has no record of times yet, the gradings start
  # before the many short tests, which then fill the cores at the end.
  function(raylab_corpus_test test submission)
    add_test(NAME lab.grader_discriminates.${test} COMMAND sh corpus/check_corpus.sh ${submission}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(lab.grader_discriminates.${test} PROPERTIES TIMEOUT 600 COST 7 ENVIRONMENT
      "GRADE=\"$<TARGET_FILE:raylab_grade>\" --quiet;CHECK_CORPUS_BIN=$<TARGET_FILE:check_corpus>;REGIONS_BIN=$<TARGET_FILE:raylab_regions>")
  endfunction()
  raylab_corpus_test(solution solution)
  raylab_corpus_test(skeleton skeleton)
  foreach(kind valid mutants)
    file(GLOB expects CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${kind}/*/expect.txt)
    foreach(expect ${expects})
      get_filename_component(entry ${expect} DIRECTORY)
      get_filename_component(entry ${entry} NAME)
      raylab_corpus_test(${kind}.${entry} ${entry})
    endforeach()
  endforeach()
endif()

if(RAYLAB_HAVE_SOLUTION)
  # Purpose-written submissions graded end to end (tests/grade_test.cmake): one whose
  # TriangleMesh::hit never returns, one whose static initializer sleeps, and the
  # solution under a deadline too short for all of it. The checks are on what
  # results.json says, not on how long grading took.
  # And two that reach for grader data (one through the compiler, one at run time),
  # with bubblewrap where it works and with rlimits only.
  # And a class of archives as students make them, with two that cannot be graded.
  foreach(case endless_hit slow_static_init deadline include_by_macro peeks_at_grader_data
               include_by_macro/rlimits peeks_at_grader_data/rlimits refused_without_isolation archives)
    string(REGEX REPLACE "/.*" "" name ${case})
    string(REGEX MATCH "[^/]*$" mode ${case})
    string(REPLACE "/" "." test ${case})
    add_test(NAME grader.grade.${test}
             COMMAND ${CMAKE_COMMAND} -DGRADE=$<TARGET_FILE:raylab_grade> -DSOURCE=${CMAKE_SOURCE_DIR}
                     -DBINARY=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_BINARY_DIR}/grade-test-${test} -DCASE=${name}
                     -DMODE=${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/grade_test.cmake)
    # With rlimits only, a grader run as root closes the lab's tree to other users while
    # it grades; the grader run as nobody needs it open.
    set_tests_properties(grader.grade.${test} PROPERTIES TIMEOUT 900 RESOURCE_LOCK raylab_lab_tree_mode
                                                         SKIP_REGULAR_EXPRESSION "; nothing checked")
  endforeach()
  # The longest first (seconds on a 2-core machine; CTest's order where it has no record yet).
  set_tests_properties(grader.grade.endless_hit PROPERTIES COST 40)
  set_tests_properties(grader.grade.slow_static_init PROPERTIES COST 17)
  set_tests_properties(grader.grade.refused_without_isolation PROPERTIES COST 7)
  set_tests_properties(grader.grade.deadline PROPERTIES COST 6)
  # A few corpus entries graded with rlimits only, with Landlock and without
  # (tests/landlock_corpus_test.cmake): the same scores. One that prints in every
  # assignment function and one mutant.
  foreach(entry debug_print shadow_inverted)
    add_test(NAME grader.landlock_grades_alike.${entry}
             COMMAND ${CMAKE_COMMAND} -DGRADE=$<TARGET_FILE:raylab_grade> -DSOURCE=${CMAKE_SOURCE_DIR}
                     -DWORK=${CMAKE_BINARY_DIR}/landlock-corpus-test-${entry} -DENTRY=${entry}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/landlock_corpus_test.cmake)
    set_tests_properties(grader.landlock_grades_alike.${entry} PROPERTIES TIMEOUT 900 COST 7
                         RESOURCE_LOCK raylab_lab_tree_mode
                         ENVIRONMENT "REGIONS_BIN=$<TARGET_FILE:raylab_regions>")
  endforeach()
endif()
