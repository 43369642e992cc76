# The grader's self-tests and the hidden tests run from copies of the probes and the
# misbehaving programs placed in a folder closed to other users (mode 0700), whose path
# has a space and Japanese characters in it, with TMPDIR in there too: as root the
# sandbox's throwaway user cannot reach that folder, so this passes only if everything
# that runs something in the sandbox stages it where that user can (Sandbox.h,
# stagedForSandbox, sandboxTempDir), as the grader does for a submission.
#
# cmake -DSELF_TESTS=<grader_self_tests> -DHIDDEN_TESTS=<hidden_tests>
#       -DPROBE_SOLUTION=<probe_solution> -DPROBE_STUDENT=<probe_student>
#       -DEVIL_DIR=<the misbehaving programs' folder> -DWORK=<scratch folder> -P private_folder_test.cmake

cmake_minimum_required(VERSION 3.21)
set(private "${WORK}/private 0700 フォルダ")
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY "${private}")
file(CHMOD "${private}" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
file(COPY ${PROBE_SOLUTION} ${PROBE_STUDENT} DESTINATION "${private}")
file(COPY ${EVIL_DIR}/ DESTINATION "${private}/evil")
file(MAKE_DIRECTORY "${private}/tmp") # TMPDIR too: what is staged must go elsewhere
get_filename_component(solution_name ${PROBE_SOLUTION} NAME)
get_filename_component(student_name ${PROBE_STUDENT} NAME)

execute_process(COMMAND ${CMAKE_COMMAND} -E env
                        "RAYLAB_TEST_PROBE_SOLUTION=${private}/${solution_name}"
                        "RAYLAB_TEST_PROBE_STUDENT=${private}/${student_name}"
                        "RAYLAB_TEST_EVIL_DIR=${private}/evil" "TMPDIR=${private}/tmp"
                        ${SELF_TESTS} --gtest_brief=1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\\[  PASSED  \\] [1-9][0-9]* tests")
  message(FATAL_ERROR "the self-tests failed from ${private} (exit ${rc}):\n${out}\n${err}")
endif()
string(REGEX MATCH "\\[  PASSED  \\] [0-9]+ tests" passed "${out}")

execute_process(COMMAND ${CMAKE_COMMAND} -E env "RAYLAB_PROBE=${private}/${solution_name}" RAYLAB_LANG=en
                        "TMPDIR=${private}/tmp"
                        ${HIDDEN_TESTS} --gtest_brief=1
                RESULT_VARIABLE rc OUTPUT_VARIABLE hidden_out ERROR_VARIABLE hidden_err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the hidden tests failed against ${private}/${solution_name} (exit ${rc}):\n"
                      "${hidden_out}\n${hidden_err}")
endif()
file(REMOVE_RECURSE ${WORK})
message(STATUS "from a 0700 folder: self-tests ${passed}; every hidden test passed against the solution's probe")
