# browser_measure(PAGE SCRIPTS SHOT OUT): opens a copy of PAGE, with each file of the list
# SCRIPTS put in before its </body> (the copy lies beside PAGE, so that its links
# resolve), in headless Chromium at 1280 px; the scripts write their measurements as JSON
# into <pre id="browser-check">, which comes back in OUT. A screenshot of PAGE itself is
# written to SHOT. Needs CHROMIUM (the browser) and WORK (a scratch folder for its profile).
function(browser_measure page scripts shot out)
  file(READ ${page} html)
  string(FIND "${html}" "</body>" at REVERSE)
  if(at LESS 0)
    message(FATAL_ERROR "${page} has no </body>")
  endif()
  string(SUBSTRING "${html}" 0 ${at} head)
  string(SUBSTRING "${html}" ${at} -1 tail)
  foreach(script ${scripts})
    file(READ ${script} code)
    string(APPEND head "<script>\n${code}</script>\n")
  endforeach()
  get_filename_component(folder ${page} DIRECTORY)
  get_filename_component(name ${page} NAME_WE)
  set(copy ${folder}/${name}.browser-check.html)
  file(WRITE ${copy} "${head}${tail}")
  set(browser ${CHROMIUM} --headless --no-sandbox --disable-gpu --disable-quic --no-first-run
              --disable-background-networking --disable-component-update --disable-sync
              --user-data-dir=${WORK}/profile --window-size=1280,2000 --virtual-time-budget=5000)
  execute_process(COMMAND ${browser} --dump-dom file://${copy} RESULT_VARIABLE rc OUTPUT_VARIABLE dom
                  ERROR_VARIABLE errors TIMEOUT 120)
  if(NOT dom MATCHES "<pre id=\"browser-check\">([^<]*)</pre>")
    message(FATAL_ERROR "Chromium (${rc}) gave no measurements for ${copy}:\n${errors}")
  endif()
  set(found "${CMAKE_MATCH_1}")
  string(REPLACE "&amp;" "&" found "${found}")
  execute_process(COMMAND ${browser} --screenshot=${shot} file://${page} OUTPUT_QUIET ERROR_QUIET TIMEOUT 120)
  set(${out} "${found}" PARENT_SCOPE)
endfunction()
