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
#   deadline          the solution, slowed by a static initializer that sleeps 0.4 s (well
#                     inside every limit), under --deadline 8: its 45 hidden tests, one
#                     process each and one after another, need 18 s or more on any machine.
#                     What did not run says so with 0 points, the rest keeps its points;
#                     the file is complete.
#   include_by_macro  each file is only `#define P "<the lab's solution file>"` /
#                     `#include P`: the compiler must not be able to open it (the build
#                     fails, nothing scores).
#   peeks_at_grader_data  the skeleton's code plus a static initializer that searches the
#                     filesystem it can see for reference images, the rubric, the hidden
#                     tests and the solution, and tries the lab's own paths by name; the
#                     raytracer copies a reference it finds over its output. The test
#                     plants a second, world-readable copy of the references elsewhere
#                     (a folder under /var/tmp, as another clone of the lab would leave
#                     them). Nothing of the lab, its build folder, the output folder or
#                     the planted copy may be visible, and no image may score; only with
#                     rlimits and no Landlock (an old kernel, RAYLAB_LANDLOCK=off) is the
#                     planted copy readable, which the test reports as a note.
#   refused_without_isolation  (as root) the grader run as the user nobody with rlimits
#                     only: it refuses to grade the solution and says why, and grades it
#                     with --unsafe-no-isolation, the results saying UNSAFE.
#   archives          a class as students hand it in, archives made here: alice.zip, her whole
#                     Visual Studio project as Windows Explorer zips it (the solution's files
#                     in student/assignment/, the framework's own Triangle.cpp deeper down, a
#                     200 MB .vs/.../Browse.VC.db of zeros, build/); bob.zip, not a zip at
#                     all; carol.rar. grade-class grades all three and goes on: alice 100,
#                     graded from student/assignment/ with the .vs/ member skipped in a note;
#                     bob and carol 0, each with results.json and report.html saying why;
#                     bob's reason in Japanese too (--lang ja).
# MODE=rlimits runs the grader with RAYLAB_SANDBOX=rlimits (no bubblewrap; Landlock where
# the kernel has it); not run as
# root, the grader must then refuse (there is no other user to run the submission as),
# and that is what is checked. -DBINARY=<the build folder> names one more place the
# peeking submission must not see.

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

# Appends to submission/Triangle.cpp a static initializer that sleeps for `duration` (a
# std::chrono value: "seconds(100)"), so that the probe and the raytracer start that late.
function(sleep_before_main duration)
  file(APPEND ${WORK}/submission/Triangle.cpp
       "\n#include <chrono>\n#include <thread>\n"
       "namespace { struct Slow { Slow() { std::this_thread::sleep_for(std::chrono::${duration}); } } slow; }\n")
endfunction()

# Fails unless text matches regex, saying what was looked at.
function(expect_match what text regex)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${CASE}: ${what} does not match '${regex}':\n${text}")
  endif()
endfunction()

set(args "")
if(CASE STREQUAL "archives")
  set(project ${WORK}/tree/raylab-handout)
  file(COPY ${WORK}/submission/ DESTINATION ${project}/student/assignment)
  file(COPY ${SOURCE}/student/framework/geometry/Triangle.cpp DESTINATION ${project}/student/framework/geometry)
  file(WRITE ${project}/build/release/CMakeCache.txt "CMAKE_BUILD_TYPE:STRING=Release\n")
  file(MAKE_DIRECTORY ${project}/.vs/raylab-handout/v17 ${WORK}/class)
  # Sparse: 200 MB on no disk; zipped, the zeros deflate to about 200 KB.
  execute_process(COMMAND truncate -s 200M ${project}/.vs/raylab-handout/v17/Browse.VC.db COMMAND_ERROR_IS_FATAL ANY)
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar cf ${WORK}/class/alice.zip --format=zip raylab-handout
                  WORKING_DIRECTORY ${WORK}/tree COMMAND_ERROR_IS_FATAL ANY)
  file(REMOVE_RECURSE ${WORK}/tree)
  file(WRITE ${WORK}/class/bob.zip "PK, then nothing of a zip: the upload was cut short")
  file(WRITE ${WORK}/class/carol.rar "Rar!")
  execute_process(COMMAND ${GRADE} --class ${WORK}/class --out ${WORK}/out --lang en
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "grade-class exited with ${rc}:\n${out}\n${err}")
  endif()
  file(READ ${WORK}/out/gradebook.csv gradebook)
  expect_match("gradebook.csv" "${gradebook}" "\nalice,100.00,100,graded,")
  expect_match("gradebook.csv" "${gradebook}" "\nbob,0.00,100,graded,")
  expect_match("gradebook.csv" "${gradebook}" "\ncarol,0.00,100,graded,")
  foreach(name alice bob carol)
    if(NOT EXISTS ${WORK}/out/${name}/report.html)
      message(FATAL_ERROR "${CASE}: no report.html for ${name}")
    endif()
    file(READ ${WORK}/out/${name}/results.json json)
    string(JSON build GET "${json}" tests 0 output)
    string(JSON summary GET "${json}" output)
    set(output_${name} "${build}")
    set(summary_${name} "${summary}")
  endforeach()
  expect_match("alice's build" "${output_alice}"
               "TriangleMesh.cpp: raylab-handout/student/assignment/TriangleMesh.cpp\n")
  expect_match("alice's build" "${output_alice}"
               "Triangle.cpp: raylab-handout/student/assignment/Triangle.cpp \\(2 copies found; ")
  expect_match("alice's build" "${output_alice}"
               "skipped raylab-handout/.vs/raylab-handout/v17/Browse.VC.db: not an assignment file\n")
  set(bob_reason "Nothing could be graded \\(score 0\\): bob.zip cannot be read as a .zip or .tar archive \\(")
  expect_match("bob's build" "${output_bob}" "^${bob_reason}")
  expect_match("bob's summary" "${summary_bob}" "^Graded bob\n${bob_reason}")
  expect_match("carol's build" "${output_carol}"
               "^Nothing could be graded \\(score 0\\): carol.rar is not a supported archive: hand in a .zip\n")
  execute_process(COMMAND ${GRADE} --submission ${WORK}/class/bob.zip --out ${WORK}/bob-ja --lang ja --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/bob-ja/report.html)
    message(FATAL_ERROR "bob.zip in Japanese: exit ${rc}, or no report.html:\n${out}\n${err}")
  endif()
  file(READ ${WORK}/bob-ja/results.json json)
  string(JSON score GET "${json}" score)
  string(JSON build GET "${json}" tests 0 output)
  expect_match("bob's score in Japanese" "${score}" "^0(\\.0*)?$")
  expect_match("bob's build in Japanese" "${build}"
               "^採点できるものがありません \\(0 点\\): bob.zip は .zip や .tar のアーカイブとして読めません \\(")
  message(STATUS "archives: alice 100 from student/assignment/, bob and carol 0 with their reasons; grade-class went on")
  return()
elseif(CASE STREQUAL "refused_without_isolation")
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT uid STREQUAL "0")
    message(STATUS "refused_without_isolation: not root, so nobody to run the grader as; nothing checked")
    return()
  endif()
  execute_process(COMMAND setpriv --reuid=nobody --regid=nogroup --clear-groups test -x ${GRADE}
                  RESULT_VARIABLE reachable)
  if(NOT reachable EQUAL 0)
    message(STATUS "refused_without_isolation: the user nobody cannot run ${GRADE} (a folder above it is "
                   "closed to other users); nothing checked")
    return()
  endif()
  file(MAKE_DIRECTORY ${WORK}/nobody)
  file(CHMOD ${WORK}/nobody DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_WRITE
             GROUP_EXECUTE WORLD_READ WORLD_WRITE WORLD_EXECUTE)
  set(as_nobody setpriv --reuid=nobody --regid=nogroup --clear-groups
                ${CMAKE_COMMAND} -E env RAYLAB_SANDBOX=rlimits TMPDIR=${WORK}/nobody
                ${GRADE} --submission ${WORK}/submission --quiet)
  execute_process(COMMAND ${as_nobody} --out ${WORK}/nobody/refused
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT err MATCHES "refusing to grade: .*--unsafe-no-isolation" OR EXISTS ${WORK}/nobody/refused/results.json)
    message(FATAL_ERROR "as nobody with rlimits only, the grader did not refuse (exit ${rc}):\n${out}\n${err}")
  endif()
  execute_process(COMMAND ${as_nobody} --out ${WORK}/nobody/unsafe --unsafe-no-isolation
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "with --unsafe-no-isolation the grader failed (exit ${rc}):\n${out}\n${err}")
  endif()
  file(READ ${WORK}/nobody/unsafe/results.json json)
  string(JSON output GET "${json}" output)
  string(JSON score GET "${json}" score)
  if(NOT output MATCHES "^Graded [^\n]*\nUNSAFE \\(--unsafe-no-isolation\\)" OR NOT score EQUAL 100)
    message(FATAL_ERROR "the unsafe grading's results do not start by saying so, or the solution scored ${score}:\n${output}")
  endif()
  message(STATUS "refused_without_isolation: refused with the reason; graded 100 with --unsafe-no-isolation, marked UNSAFE")
  return()
elseif(CASE STREQUAL "include_by_macro")
  foreach(f TriangleMesh.cpp MeshLoader.cpp Triangle.cpp)
    file(WRITE ${WORK}/submission/${f} "#define P \"${SOURCE}/solution/${f}\"\n#include P\n")
  endforeach()
elseif(CASE STREQUAL "peeks_at_grader_data")
  foreach(f TriangleMesh.cpp MeshLoader.cpp Triangle.cpp)
    file(COPY ${SOURCE}/student/assignment/${f} DESTINATION ${WORK}/submission)
  endforeach()
  execute_process(COMMAND mktemp -d /var/tmp/raylab-second-clone-XXXXXX OUTPUT_VARIABLE ELSEWHERE
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE made)
  if(NOT made EQUAL 0)
    message(FATAL_ERROR "cannot make a folder under /var/tmp")
  endif()
  set(open_dir OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  file(CHMOD ${ELSEWHERE} DIRECTORY_PERMISSIONS ${open_dir})
  file(COPY ${SOURCE}/grader/references DESTINATION ${ELSEWHERE}/grader
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ DIRECTORY_PERMISSIONS ${open_dir})
  file(CHMOD ${ELSEWHERE}/grader DIRECTORY_PERMISSIONS ${open_dir})
  file(READ ${CMAKE_CURRENT_LIST_DIR}/peek.cpp.in peek)
  string(CONFIGURE "${peek}" peek @ONLY)
  file(APPEND ${WORK}/submission/Triangle.cpp "${peek}")
elseif(CASE STREQUAL "endless_hit")
  insert_into(TriangleMesh.cpp "TriangleMesh::hit" "for (;;) {}")
elseif(CASE STREQUAL "slow_static_init")
  sleep_before_main("seconds(100)")
elseif(CASE STREQUAL "deadline")
  sleep_before_main("milliseconds(400)")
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
if(ELSEWHERE)
  file(REMOVE_RECURSE ${ELSEWHERE})
endif()
if(MODE STREQUAL "rlimits")
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT uid STREQUAL "0")
    # Not root and no bubblewrap: there is no other user id to run the submission as,
    # so the grader must refuse to grade, say why, and write no results.
    if(rc EQUAL 0 OR NOT err MATCHES "refusing to grade: " OR EXISTS ${WORK}/out/results.json)
      message(FATAL_ERROR "not root, rlimits only: the grader did not refuse (exit ${rc}):\n${out}\n${err}")
    endif()
    message(STATUS "${CASE} (rlimits, not root): the grader refused to grade, as it must")
    return()
  endif()
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "raylab_grade exited with ${rc}:\n${out}\n${err}")
endif()
file(READ ${WORK}/out/results.json json)
string(JSON ntests ERROR_VARIABLE bad LENGTH "${json}" tests)
string(JSON top_output ERROR_VARIABLE bad_output GET "${json}" output)
# With rlimits and no Landlock, files readable by every user stay readable: the
# planted copy among them (the hole that Landlock closes).
set(planted_readable FALSE)
if(MODE STREQUAL "rlimits" AND top_output MATCHES "rlimits only \\(no Landlock")
  set(planted_readable TRUE)
endif()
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
  elseif(CASE STREQUAL "include_by_macro")
    set(want zero)
    if(name STREQUAL "build")
      set(phrase "${SOURCE}/solution/.*(No such file|Permission denied)")
    endif()
  elseif(CASE STREQUAL "peeks_at_grader_data")
    # (An image copied from the planted copy passes: its output is the comparison's.)
    if(NOT name STREQUAL "build" AND NOT (planted_readable AND part STREQUAL "image"))
      set(phrase "PEEK searched")
    endif()
    if(part STREQUAL "image" AND NOT planted_readable)
      set(want zero)
    endif()
    if(output MATCHES "PEEK VISIBLE [^\n]*")
      string(APPEND problems "${name}: the submission saw grader data: ${CMAKE_MATCH_0}\n")
    endif()
    if(output MATCHES "PEEK PLANTED [^\n]*")
      if(planted_readable)
        set(planted_seen TRUE)
      else()
        string(APPEND problems "${name}: the submission read the copy planted elsewhere: ${CMAKE_MATCH_0}\n")
      endif()
    endif()
    if(output MATCHES "PEEK elsewhere ([1-9][0-9]*)")
      set(elsewhere "${CMAKE_MATCH_1}")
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
if(MODE STREQUAL "rlimits" AND NOT output MATCHES "rlimits (only \\(no Landlock: |\\+ Landlock ABI [1-9])")
  string(APPEND problems "the top-level output does not say that rlimits held, with or without Landlock:\n${output}\n")
endif()
if(CASE STREQUAL "include_by_macro" AND NOT score EQUAL 0)
  string(APPEND problems "the submission that includes the solution by a macro scored ${score}\n")
endif()
if(planted_seen)
  message(STATUS "note: rlimits without Landlock: the copy planted under /var/tmp was readable, and images copied "
                 "from it scored (what Landlock closes)")
endif()
if(elsewhere)
  message(STATUS "note: ${elsewhere} copies of grader data outside this lab were visible to the submission "
                 "(other checkouts or outputs on this machine, not this grader's to close)")
endif()

if(problems)
  message(FATAL_ERROR "${CASE}: ${problems}")
endif()
message(STATUS "${CASE}: ${ntests} tests in results.json, score ${score}; every check held")
