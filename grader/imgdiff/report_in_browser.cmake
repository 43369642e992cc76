# The report in a real browser: headless Chromium opens report.html at 1280 px and a script
# in a copy of the page (report_check.js) measures what a student sees. Fails when a test's
# feedback is narrower than half the page, when the three images of a scene are not on one
# row, when Japanese text has a character no font draws, or when the page's list of
# Japanese fonts names none this machine has. Also leaves a screenshot, report.png.
#
# cmake -DSOURCE=<lab's tree> -DWORK=<scratch folder> -DGRADE=<raylab_grade> [-DMUTANT=<name>]
#       -P report_in_browser.cmake      grades solution/ + corpus/mutants/<MUTANT> (--lang ja)
# cmake -DSOURCE=... -DWORK=... -DPAGE=<an html file> -DEXPECT=fail -P report_in_browser.cmake
#       checks that page instead, and (EXPECT=fail) passes only when every check fails on it.
# Without Chromium it prints "SKIP: ..." and checks nothing (CTest counts it as skipped).

cmake_minimum_required(VERSION 3.21)
find_program(CHROMIUM NAMES chromium chromium-browser google-chrome)
if(NOT CHROMIUM)
  message("SKIP: Chromium is not installed (Debian: apt-get install chromium); the report was not checked")
  return()
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

if(NOT PAGE)
  if(NOT MUTANT)
    set(MUTANT unweighted_average)
  endif()
  # The solution with the mutant's region bodies spliced in, as the corpus check grades it.
  execute_process(COMMAND sh ${SOURCE}/grader/corpus/check_corpus.sh --assemble ${MUTANT} ${WORK}/submission
                  RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cannot put mutant ${MUTANT} together (${rc}):\n${output}")
  endif()
  execute_process(COMMAND ${GRADE} --submission ${WORK}/submission --out ${WORK}/out --lang ja --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/out/report.html)
    message(FATAL_ERROR "grading ${MUTANT} failed (${rc}):\n${output}")
  endif()
  set(PAGE ${WORK}/out/report.html)
else()
  file(COPY ${PAGE} DESTINATION ${WORK}/page)
  get_filename_component(name ${PAGE} NAME)
  set(PAGE ${WORK}/page/${name})
endif()

# A copy of the page with the measuring script (browser_measure.cmake), and report.png.
include(${CMAKE_CURRENT_LIST_DIR}/browser_measure.cmake)
browser_measure(${PAGE} ${CMAKE_CURRENT_LIST_DIR}/report_check.js ${WORK}/report.png found)

macro(get var)
  string(JSON ${var} GET "${found}" ${ARGN})
endmacro()
get(page pageWidth)
get(feedbackCount feedbackCount)
get(feedbackMin feedbackMinWidth)
get(scenes sceneCount)
get(oneRow scenesOnOneRow)
get(notOneRow scenesNotOnOneRow)
get(checked checkedChars)
get(missing missingGlyphs)
string(JSON missingCount LENGTH "${found}" missingGlyphs)
get(tofuStable tofuStable)
get(installed jaFontsInstalled)
string(JSON installedCount LENGTH "${found}" jaFontsInstalled)
get(widths firstSceneImageWidths)
math(EXPR half "${page} / 2")
message("measured at ${page} px: ${feedbackCount} feedback blocks, the narrowest ${feedbackMin} px; "
        "${oneRow} of ${scenes} scenes with their three images on one row (the first: ${widths} px wide); "
        "${checked} Japanese characters, no glyph for: ${missing}; Japanese fonts here: ${installed}")

set(failures "")
set(failed 0)
if(feedbackCount EQUAL 0 OR feedbackMin LESS half)
  math(EXPR failed "${failed} + 1")
  string(APPEND failures "\n  feedback narrower than half the page (${feedbackMin} of ${page} px)")
endif()
if(scenes EQUAL 0 OR NOT oneRow EQUAL scenes)
  math(EXPR failed "${failed} + 1")
  string(APPEND failures "\n  the images of a scene are not on one row at 1280 px: ${notOneRow}")
endif()
if(checked EQUAL 0 OR missingCount GREATER 0 OR NOT tofuStable OR installedCount EQUAL 0)
  math(EXPR failed "${failed} + 1")
  string(APPEND failures "\n  Japanese text without a font for its glyphs (${missing}; fonts of the list here: ${installed})")
endif()

if(EXPECT STREQUAL "fail")
  if(NOT failed EQUAL 3)
    message(FATAL_ERROR "the check should have rejected ${PAGE} on all three counts, it found only:${failures}")
  endif()
  message("rejected, as it should be:${failures}")
elseif(failed GREATER 0)
  message(FATAL_ERROR "${PAGE} in Chromium:${failures}\n(screenshot: ${WORK}/report.png)")
endif()
