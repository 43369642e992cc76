# Grades a purpose-written submission with raylab_grade and checks what results.json
# says: which parts keep their points and what the others' feedback says happened.
# The submissions are made here from the reference solution, changed in one place.
#
# cmake -DGRADE=<raylab_grade> -DSOURCE=<lab's tree> -DWORK=<scratch folder> -DCASE=<case>
#       [-DMODE=rlimits] -P grade_test.cmake
#
# Cases:
#   endless_hit       TriangleMesh::hit never returns: its tests fail as "took too long",
#                     the images as a preview that did not finish; shadowHit, normals and
#                     interpolation keep all their points.
#   slow_static_init  a static initializer sleeps 100 s: every test and image says that the
#                     program did not start (or finish a preview); nothing scores.
#   deadline          the solution under --deadline 8: what did not run says so with 0
#                     points, the rest keeps its points; the file is complete.
# MODE=rlimits runs the grader with RAYLAB_SANDBOX=rlimits (no bubblewrap).

cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/submission)
foreach(f TriangleMesh.cpp MeshLoader.cpp Triangle.cpp)
  file(COPY ${SOURCE}/solution/${f} DESTINATION ${WORK}/submission)
endforeach()

# Puts `code` right after the line "// BEGIN ASSIGNMENT <region>" of submission/<file>.
function(insert_into file region code)
  file(READ ${WORK}/submission/${file} text)
  set(marker "// BEGIN ASSIGNMENT ${region}\n")
  string(FIND "${text}" "${marker}" at)
  if(at LESS 0)
    message(FATAL_ERROR "no '${marker}' in solution/${file}")
  endif()
  string(REPLACE "${marker}" "${marker}    ${code}\n" text "${text}")
  file(WRITE ${WORK}/submission/${file} "${text}")
endfunction()

set(args "")
if(CASE STREQUAL "endless_hit")
  insert_into(TriangleMesh.cpp "TriangleMesh::hit" "for (;;) {}")
elseif(CASE STREQUAL "slow_static_init")
  file(APPEND ${WORK}/submission/Triangle.cpp
       "\n#include <chrono>\n#include <thread>\n"
       "namespace { struct Slow { Slow() { std::this_thread::sleep_for(std::chrono::seconds(100)); } } slow; }\n")
elseif(CASE STREQUAL "deadline")
  set(args --deadline 8)
else()
  message(FATAL_ERROR "unknown CASE '${CASE}'")
endif()

set(env "")
if(MODE STREQUAL "rlimits")
  set(env RAYLAB_SANDBOX=rlimits)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${env} ${GRADE} --submission ${WORK}/submission
                        --out ${WORK}/out --quiet ${args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "raylab_grade exited with ${rc}:\n${out}\n${err}")
endif()
file(READ ${WORK}/out/results.json json)
string(JSON ntests ERROR_VARIABLE bad LENGTH "${json}" tests)
if(bad)
  message(FATAL_ERROR "results.json is not valid: ${bad}")
endif()
if(NOT EXISTS ${WORK}/out/report.html)
  message(FATAL_ERROR "no report.html")
endif()

set(problems "")
# Every test, by the part of its name before '/': its score, its maximum, its output.
set(seen_parts "")
math(EXPR last "${ntests} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${json}" tests ${i} name)
  string(JSON score GET "${json}" tests ${i} score)
  string(JSON max GET "${json}" tests ${i} max_score)
  string(JSON output GET "${json}" tests ${i} output)
  string(REGEX REPLACE "/.*" "" part "${name}")
  list(APPEND seen_parts ${part})
  set(full FALSE)
  if(score EQUAL max)
    set(full TRUE)
  endif()
  # What each case expects of this test: want = full | zero, and a phrase in its output.
  set(want "")
  set(phrase "")
  if(CASE STREQUAL "endless_hit")
    if(part STREQUAL "hidden_mesh_hit")
      set(want zero)
      set(phrase "took too long")
    elseif(part STREQUAL "image")
      set(want zero)
      set(phrase "preview of this scene")
    else()
      set(want full)
    endif()
  elseif(CASE STREQUAL "slow_static_init")
    if(part MATCHES "^hidden_")
      set(want zero)
      set(phrase "did not start properly")
    elseif(part STREQUAL "image")
      set(want zero)
      set(phrase "preview of this scene")
    endif()
  elseif(CASE STREQUAL "deadline")
    if(output MATCHES "^Not run: the time budget was used up" OR output MATCHES "^Stopped after .*the time budget")
      list(APPEND budget_parts ${part})
      set(want zero)
    elseif(NOT name STREQUAL "build")
      set(want full)
    endif()
  endif()
  if(want STREQUAL "full" AND NOT full)
    string(APPEND problems "${name}: ${score} of ${max}, expected full marks:\n${output}\n")
  elseif(want STREQUAL "zero" AND NOT score EQUAL 0)
    string(APPEND problems "${name}: ${score} of ${max}, expected 0\n")
  endif()
  if(phrase AND NOT output MATCHES "${phrase}")
    string(APPEND problems "${name}: the output does not say '${phrase}':\n${output}\n")
  endif()
endforeach()

# The file is complete: the build, every hidden suite and the images are there.
foreach(part build hidden_mesh_hit hidden_mesh_shadowHit hidden_smooth_normals hidden_interpolation image)
  if(NOT part IN_LIST seen_parts)
    string(APPEND problems "results.json has no test of '${part}'\n")
  endif()
endforeach()
if(CASE STREQUAL "deadline")
  if(NOT budget_parts)
    string(APPEND problems "under --deadline 8 every test ran: nothing says the time budget was used up\n")
  endif()
  string(JSON deadline ERROR_VARIABLE no_deadline GET "${json}" extra_data limits deadline_seconds)
  if(no_deadline OR NOT deadline EQUAL 8)
    string(APPEND problems "extra_data.limits.deadline_seconds is '${deadline}', not 8\n")
  endif()
endif()
string(JSON score GET "${json}" score)
string(JSON output GET "${json}" output)
if(NOT output MATCHES "Limits \\(each a multiple")
  string(APPEND problems "the top-level output does not describe the limits:\n${output}\n")
endif()

if(problems)
  message(FATAL_ERROR "${CASE}: ${problems}")
endif()
message(STATUS "${CASE}: ${ntests} tests in results.json, score ${score}; every check held")
