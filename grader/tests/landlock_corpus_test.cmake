# Grades one corpus submission twice with rlimits only (RAYLAB_SANDBOX=rlimits): with
# Landlock (where the kernel has it) and with it turned off (RAYLAB_LANDLOCK=off), and
# checks that every test of results.json has the same score both times, and that each
# results.json says which it was. Landlock must take nothing from a submission that
# only does its work. For debug_print (a print in every assignment function) also:
# every image's feedback begins with the note on what it printed (a line per call of
# TriangleMesh::hit, thousands of calls per render: 0.5 to 2 MB per scene, well over
# the 64 KiB kept), and so does a hidden_mesh_hit test's (its random soup: 2000 rays).
#
# cmake -DGRADE=<raylab_grade> -DSOURCE=<lab's tree> -DWORK=<scratch folder> -DENTRY=<corpus name>
#       -P landlock_corpus_test.cmake

cmake_minimum_required(VERSION 3.21)
execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT uid STREQUAL "0")
  message(STATUS "${ENTRY}: not root, so rlimits only is refused (no other user id); nothing checked")
  return()
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND sh ${SOURCE}/grader/corpus/check_corpus.sh --assemble ${ENTRY} ${WORK}/submission
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cannot assemble ${ENTRY}: ${err}")
endif()

# scores_<how>: "name=score" per test; sandbox_<how>: results.json's output.
foreach(how landlock off)
  set(env RAYLAB_SANDBOX=rlimits)
  if(how STREQUAL "off")
    list(APPEND env RAYLAB_LANDLOCK=off)
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${env} ${GRADE} --submission ${WORK}/submission
                          --out ${WORK}/${how} --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ENTRY} (${how}): raylab_grade exited with ${rc}:\n${out}\n${err}")
  endif()
  file(READ ${WORK}/${how}/results.json json)
  string(JSON output_${how} GET "${json}" output)
  string(JSON ntests LENGTH "${json}" tests)
  math(EXPR last "${ntests} - 1")
  set(scores_${how} "")
  foreach(i RANGE ${last})
    string(JSON name GET "${json}" tests ${i} name)
    string(JSON score GET "${json}" tests ${i} score)
    string(JSON test_output GET "${json}" tests ${i} output)
    list(APPEND scores_${how} "${name}=${score}")
    if(test_output MATCHES "^Your code printed [0-9.]+ (kB|MB) \\(kept the first 64 KiB\\): remove debug output")
      list(APPEND noted_${how} "${name}")
    endif()
  endforeach()
endforeach()

set(problems "")
if(ENTRY STREQUAL "debug_print")
  foreach(how landlock off)
    foreach(scene mesh_test mesh_test_smooth phong_shadow texcoord_debug mirror large_mesh sizes)
      if(NOT "image/${scene}" IN_LIST noted_${how})
        string(APPEND problems "(${how}) image/${scene}: no note on what the code printed\n")
      endif()
    endforeach()
    if(NOT noted_${how} MATCHES "hidden_mesh_hit/")
      string(APPEND problems "(${how}) no hidden_mesh_hit test has a note on what the code printed\n")
    endif()
  endforeach()
endif()
if(NOT output_landlock MATCHES "rlimits (\\+ Landlock ABI [1-9]|only \\(no Landlock: kernel)")
  string(APPEND problems "with Landlock, the sandbox line says neither Landlock nor why not:\n${output_landlock}\n")
endif()
if(NOT output_off MATCHES "rlimits only \\(no Landlock: turned off by RAYLAB_LANDLOCK=off")
  string(APPEND problems "with RAYLAB_LANDLOCK=off, the sandbox line does not say so:\n${output_off}\n")
endif()
if(NOT scores_landlock STREQUAL scores_off)
  string(APPEND problems "the scores differ:\n  with Landlock: ${scores_landlock}\n  without:      ${scores_off}\n")
endif()
if(problems)
  message(FATAL_ERROR "${ENTRY}: ${problems}")
endif()
list(LENGTH scores_off n)
message(STATUS "${ENTRY}: ${n} tests, the same scores with and without Landlock")
