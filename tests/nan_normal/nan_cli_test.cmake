# The raytracer with NaN normals (tests/nan_normal): it still writes the image, exits 0,
# and says on stderr how many pixels were not finite and where the first ones are, in the
# language asked for.
#
#   cmake -DRAYTRACER=<raytracer_nan_normal> -DSOURCE_DIR=<lab> -DWORK_DIR=<scratch> -P nan_cli_test.cmake
foreach(var RAYTRACER SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "nan_cli_test.cmake needs -D${var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# render(<lang>): sets rc and err.
macro(render lang)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env RAYLAB_LANG=${lang}
                          "${RAYTRACER}" "${SOURCE_DIR}/scenes/mesh_test.cfg" --width 64 --height 64
                          -o "${WORK_DIR}/nan_${lang}.png"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK_DIR}/nan_${lang}.png")
    message(FATAL_ERROR "RAYLAB_LANG=${lang}: expected exit status 0 and an image, got ${rc}:\n${err}")
  endif()
endmacro()

render(en)
# 64 x 64 pixels, the bunny on more than 5 % of them (nan_render_test.cpp counts them).
if(NOT err MATCHES "raytracer: ([0-9]+) pixels NaN, first at \\(([0-9]+), ([0-9]+)\\), \\(([0-9]+), ([0-9]+)\\)")
  message(FATAL_ERROR "expected 'N pixels NaN, first at (x, y), (x, y)' on stderr, got:\n${err}")
endif()
set(count ${CMAKE_MATCH_1})
# ... and how to see what happens at the first one.
if(NOT err MATCHES "try --pixel ${CMAKE_MATCH_2},${CMAKE_MATCH_3} ")
  message(FATAL_ERROR "expected the message to say 'try --pixel ${CMAKE_MATCH_2},${CMAKE_MATCH_3}', got:\n${err}")
endif()
if(count LESS_EQUAL 204 OR count GREATER 4096)
  message(FATAL_ERROR "expected between 205 and 4096 NaN pixels of 64 x 64, got ${count}:\n${err}")
endif()
if(NOT err MATCHES "magenta")
  message(FATAL_ERROR "expected the message to say the pixels are magenta, got:\n${err}")
endif()
if(NOT err MATCHES "^[\t\n\r -~]*$")
  message(FATAL_ERROR "RAYLAB_LANG=en: expected plain ASCII (no Japanese) on stderr, got:\n${err}")
endif()

render(ja)
if(NOT err MATCHES "${count} 画素が NaN、最初は \\(([0-9]+), ([0-9]+)\\)")
  message(FATAL_ERROR "RAYLAB_LANG=ja: expected '${count} 画素が NaN、最初は (x, y)' on stderr, got:\n${err}")
endif()
if(NOT err MATCHES "--pixel ${CMAKE_MATCH_1},${CMAKE_MATCH_2} でその画素")
  message(FATAL_ERROR "RAYLAB_LANG=ja: expected the message to name --pixel ${CMAKE_MATCH_1},${CMAKE_MATCH_2}, got:\n${err}")
endif()
