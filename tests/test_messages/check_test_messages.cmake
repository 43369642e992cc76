# Checks the language of the assignment tests' failure messages.
#
#   cmake -DSKELETON_TESTS=<public_tests_student> -DWRONG_TESTS=<assignment_tests_wrong_attempt>
#         -DWORK_DIR=<dir> -P check_test_messages.cmake
#
# The skeleton's assignment tests fail (their TODOs are open). Their messages must be
# in Japanese under RAYLAB_LANG=ja and, RAYLAB_LANG unset, under LANG=ja_JP.UTF-8, and
# in English (not one Japanese character) under RAYLAB_LANG=en, LANG=C and LC_ALL=C;
# and every failed test must ask whether the TODO is filled in, in that language.
# A wrong attempt (WRONG_TESTS) fails tests of every function, and none of its
# messages may ask that: its TODOs are filled in, only wrongly.

cmake_policy(VERSION 3.21)

foreach(var SKELETON_TESTS WRONG_TESTS WORK_DIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "check_test_messages.cmake needs -D${var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# The question's last words in each language (TestMessages.h: kIsTheTodoFilledIn and
# kAreTheTodosFilledIn).
set(tail_en "filled in?")
set(tail_ja "埋めましたか?")

# run_assignment_tests(<binary> <name> <VAR=VALUE>...): runs the assignment tests of
# binary with only the given language variables set; sets <name>_failed to the names
# of the failed tests and <name>_text_<test> to what each printed between its RUN and
# FAILED lines, without the "file:line: Failure" lines (a folder's name may hold any
# character). The printed text, not the JSON report: the report writes each byte of a
# UTF-8 character as a character of its own.
function(run_assignment_tests binary name)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=RAYLAB_LANG --unset=LC_ALL --unset=LC_MESSAGES
                          --unset=LANG ${ARGN} ${binary} --gtest_filter=assignment_* --gtest_color=no
                  WORKING_DIRECTORY ${WORK_DIR}
                  OUTPUT_VARIABLE out ERROR_VARIABLE out RESULT_VARIABLE rc TIMEOUT 120)
  set(failed "")
  set(rest "${out}")
  set(run_mark "[ RUN      ] ")
  string(LENGTH "${run_mark}" run_mark_length)
  while(TRUE)
    string(FIND "${rest}" "${run_mark}" at)
    if(at EQUAL -1)
      break()
    endif()
    math(EXPR at "${at} + ${run_mark_length}")
    string(SUBSTRING "${rest}" ${at} -1 rest)
    string(FIND "${rest}" "\n" end)
    string(SUBSTRING "${rest}" 0 ${end} test)
    string(FIND "${rest}" "\n[  FAILED  ] ${test} (" failed_at)
    string(FIND "${rest}" "\n[       OK ] ${test} (" passed_at)
    if(failed_at EQUAL -1)
      if(passed_at EQUAL -1)
        message(FATAL_ERROR "${binary} (${ARGN}): ${test} neither passed nor failed (exit ${rc}):\n${out}")
      endif()
      continue()
    endif()
    math(EXPR length "${failed_at} - ${end}")
    string(SUBSTRING "${rest}" ${end} ${length} text)
    string(REGEX REPLACE "\n[^\n]*: Failure\n" "\n" text "${text}")
    list(APPEND failed ${test})
    set(${name}_text_${test} "${text}" PARENT_SCOPE)
  endwhile()
  if(NOT failed)
    message(FATAL_ERROR "${binary} (${ARGN}): no assignment test failed, so there is no message to check "
                        "(exit ${rc}):\n${out}")
  endif()
  set(${name}_failed "${failed}" PARENT_SCOPE)
endfunction()

# has_japanese(<text> <out_var>): whether text holds a hiragana, katakana or kanji
# character: in UTF-8 E3 81 80..E3 83 BF (hiragana, katakana) or a sequence led by
# E4..E9 (CJK ideographs U+4000..U+9FFF).
function(has_japanese text out_var)
  string(HEX "${text}" hex)
  string(REGEX REPLACE "(..)" " \\1" bytes "${hex}")
  if(bytes MATCHES " e3 8[123] | e[4-9] ")
    set(${out_var} TRUE PARENT_SCOPE)
  else()
    set(${out_var} FALSE PARENT_SCOPE)
  endif()
endfunction()

set(problems "")

# The skeleton in language lang (ja or en), with the variables given.
function(check_skeleton lang)
  string(MAKE_C_IDENTIFIER "skeleton ${ARGN}" name)
  string(JOIN " " env ${ARGN})
  run_assignment_tests(${SKELETON_TESTS} ${name} ${ARGN})
  if(lang STREQUAL "ja")
    set(other en)
  else()
    set(other ja)
  endif()
  set(all "")
  foreach(test IN LISTS ${name}_failed)
    set(text "${${name}_text_${test}}")
    string(APPEND all "${text}")
    string(FIND "${text}" "${tail_${lang}}" at)
    if(at EQUAL -1)
      string(APPEND problems "  skeleton, ${env}: ${test} does not ask whether the TODO is filled in "
                             "(\"${tail_${lang}}\"):\n${text}\n")
    endif()
    string(FIND "${text}" "${tail_${other}}" at)
    if(NOT at EQUAL -1)
      string(APPEND problems "  skeleton, ${env}: ${test} asks about the TODO in the other language "
                             "(\"${tail_${other}}\"):\n${text}\n")
    endif()
  endforeach()
  has_japanese("${all}" japanese)
  if(lang STREQUAL "ja" AND NOT japanese)
    string(APPEND problems "  skeleton, ${env}: the failure messages hold no Japanese character:\n${all}\n")
  elseif(lang STREQUAL "en" AND japanese)
    string(APPEND problems "  skeleton, ${env}: the failure messages hold Japanese characters:\n${all}\n")
  endif()
  set(problems "${problems}" PARENT_SCOPE)
endfunction()

check_skeleton(ja RAYLAB_LANG=ja)
check_skeleton(ja LANG=ja_JP.UTF-8)
check_skeleton(en RAYLAB_LANG=en LANG=ja_JP.UTF-8)
check_skeleton(en LANG=C)
check_skeleton(en LC_ALL=C LANG=ja_JP.UTF-8)

# The wrong attempt, in both languages: each of the four functions fails a test, and no
# message asks about a TODO.
foreach(lang ja en)
  set(name wrong_${lang})
  run_assignment_tests(${WRONG_TESTS} ${name} RAYLAB_LANG=${lang})
  foreach(suite assignment_TriangleMesh_hit assignment_TriangleMesh_shadowHit
                assignment_MeshLoader_computeSmoothNormals assignment_Triangle_hit)
    if(NOT "${${name}_failed}" MATCHES "(^|;)${suite}\\.")
      string(APPEND problems "  the wrong attempt passes every test of ${suite}: it no longer tests its messages\n")
    endif()
  endforeach()
  foreach(test IN LISTS ${name}_failed)
    set(text "${${name}_text_${test}}")
    foreach(tail "${tail_en}" "${tail_ja}")
      string(FIND "${text}" "${tail}" at)
      if(NOT at EQUAL -1)
        string(APPEND problems "  the wrong attempt, RAYLAB_LANG=${lang}: ${test} asks whether the TODO is "
                               "filled in (\"${tail}\"), but it is, wrongly:\n${text}\n")
      endif()
    endforeach()
  endforeach()
endforeach()

if(problems)
  message(FATAL_ERROR "the assignment tests' messages:\n${problems}")
endif()
message(STATUS "the assignment tests' messages are in the language asked for, and ask about a TODO only "
               "where it is untouched")
