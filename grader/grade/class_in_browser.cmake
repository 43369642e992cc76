# A class with trouble in it, graded whole, and its class.html in headless Chromium.
#
# cmake -DSOURCE=<lab's tree> -DWORK=<scratch folder> -DGRADE=<raylab_grade> -P class_in_browser.cmake
#
# The class: the solution; the corpus's mutant first_hit (TriangleMesh.cpp only); an
# empty folder; broken.zip (not an archive at all); no_build (a Triangle.cpp with a
# syntax error). Graded with --jobs 2 --lang ja, it must still produce gradebook.csv with
# a row for each, class.html, similarity.csv and similarity.html, and each graded
# submission's report.html. Then class.html is opened at 1280 px (report_check.js and
# class_check.js measure it): fails unless the score histogram is drawn (bars on the
# page), no table is wider than the page, and every Japanese character has a glyph in a
# font of the page's list that this machine has.
# Without Chromium it prints "SKIP: ..." after checking the files.

cmake_minimum_required(VERSION 3.21)
file(REMOVE_RECURSE ${WORK})
set(class ${WORK}/class)
file(MAKE_DIRECTORY ${class}/solution ${class}/empty ${class}/no_build)
file(GLOB solution_files ${SOURCE}/solution/*.cpp)
file(COPY ${solution_files} DESTINATION ${class}/solution)
file(READ ${SOURCE}/solution/Triangle.cpp triangle)
file(WRITE ${class}/no_build/Triangle.cpp "${triangle}\nthis line is not C++\n")
file(WRITE ${class}/broken.zip "not a zip archive\n")
execute_process(COMMAND sh ${SOURCE}/grader/corpus/check_corpus.sh --assemble first_hit ${WORK}/first_hit
                RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cannot put first_hit together (${rc}):\n${output}")
endif()
file(MAKE_DIRECTORY ${class}/first_hit)
file(COPY ${WORK}/first_hit/TriangleMesh.cpp DESTINATION ${class}/first_hit)

execute_process(COMMAND ${GRADE} --class ${class} --out ${WORK}/out --jobs 2 --lang ja
                RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
message("raylab_grade --class: exit ${rc}\n${output}")
if(NOT rc MATCHES "^[01]$")
  message(FATAL_ERROR "the class's grading did not finish (exit ${rc})")
endif()
foreach(f gradebook.csv class.html similarity.csv similarity.html solution/report.html first_hit/report.html
          no_build/report.html empty/report.html)
  if(NOT EXISTS ${WORK}/out/${f})
    message(FATAL_ERROR "no ${f} in ${WORK}/out")
  endif()
endforeach()
file(STRINGS ${WORK}/out/gradebook.csv rows)
foreach(name solution first_hit empty no_build broken)
  if(NOT rows MATCHES "(^|;)${name},")
    message(FATAL_ERROR "gradebook.csv has no row for ${name}:\n${rows}")
  endif()
endforeach()
file(READ ${WORK}/out/class.html page)
# first_hit's diagnosis (grader/hidden_tests/Messages.cpp), the most frequent among the
# failures of the hidden tests it fails; broken and empty have nothing to grade.
foreach(expected "no_build" "broken" "did not build" "the FIRST triangle in m_Triangles"
                 "broken</a></td><td>nothing to grade" "empty</a></td><td>nothing to grade")
  string(FIND "${page}" "${expected}" at)
  if(at LESS 0)
    message(FATAL_ERROR "class.html does not mention \"${expected}\"")
  endif()
endforeach()

# The slowest gradings give the time each phase's jobs took (results.json's
# limits.phase_seconds): the solution ran every phase.
if(NOT page MATCHES "<td>solution</td><td>[0-9.]+</td><td>[0-9.]+</td><td>build.compile [0-9.]+, build.link [0-9.]+, render [0-9.]+, render.preview [0-9.]+, test [0-9.]+</td>")
  message(FATAL_ERROR "class.html does not give the solution's time per phase")
endif()

# The submission that did not build is listed with the compiler's first error line.
if(NOT page MATCHES "no_build</a></td><td>did not build[^\n]*<code>[^<\n]*error")
  message(FATAL_ERROR "class.html does not give no_build's compiler error")
endif()

find_program(CHROMIUM NAMES chromium chromium-browser google-chrome)
if(NOT CHROMIUM)
  message("SKIP: Chromium is not installed (Debian: apt-get install chromium); class.html was not checked")
  return()
endif()
# A copy of the page with the measuring scripts (browser_measure.cmake), and class.png.
include(${SOURCE}/grader/imgdiff/browser_measure.cmake)
browser_measure(${WORK}/out/class.html "${SOURCE}/grader/imgdiff/report_check.js;${CMAKE_CURRENT_LIST_DIR}/class_check.js"
                ${WORK}/class.png found)
string(JSON page_width GET "${found}" pageWidth)
string(JSON bars GET "${found}" histogramBarsDrawn)
string(JSON chart_width GET "${found}" histogramWidth)
string(JSON wide GET "${found}" tablesWiderThanPage)
string(JSON wide_count LENGTH "${found}" tablesWiderThanPage)
string(JSON tables GET "${found}" tableCount)
string(JSON checked GET "${found}" checkedChars)
string(JSON missing GET "${found}" missingGlyphs)
string(JSON missing_count LENGTH "${found}" missingGlyphs)
string(JSON tofu_stable GET "${found}" tofuStable)
string(JSON installed GET "${found}" jaFontsInstalled)
string(JSON installed_count LENGTH "${found}" jaFontsInstalled)
message("measured at ${page_width} px: histogram ${chart_width} px wide with ${bars} bars drawn; ${tables} tables, "
        "wider than the page: ${wide}; ${checked} Japanese characters, no glyph for: ${missing}; "
        "Japanese fonts here: ${installed}")
set(failures "")
if(bars LESS 1 OR chart_width LESS 100)
  string(APPEND failures "\n  the score histogram is not drawn")
endif()
if(tables EQUAL 0 OR wide_count GREATER 0)
  string(APPEND failures "\n  tables wider than the page at 1280 px: ${wide}")
endif()
if(checked EQUAL 0 OR missing_count GREATER 0 OR NOT tofu_stable OR installed_count EQUAL 0)
  string(APPEND failures "\n  Japanese text without a font for its glyphs (${missing}; fonts here: ${installed})")
endif()
if(failures)
  message(FATAL_ERROR "class.html in Chromium:${failures}\n(screenshot: ${WORK}/class.png)")
endif()
