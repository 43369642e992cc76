# Tests of the raytracer program's command line (student/framework/app/main.cpp).
#
#   cmake -DRAYTRACER=<raytracer executable> -DWORK_DIR=<scratch folder>
#         -DSOURCE_DIR=<repository root> [-DEMULATOR=<program>] -P cli_test.cmake
#
# EMULATOR, when given, runs the program (wine for a Windows build made on Linux).
#
# Each check runs the program once and stops with a FATAL_ERROR saying what was
# expected and what happened. WORK_DIR is emptied first; the scenes the checks need
# are written into it. The renders are tiny (16x16), so the whole script takes well
# under a second.

foreach(var RAYTRACER WORK_DIR SOURCE_DIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "cli_test.cmake needs -D${var}=...")
  endif()
endforeach()
if(NOT EXISTS "${RAYTRACER}")
  message(FATAL_ERROR "the program to test does not exist: ${RAYTRACER}")
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
# The checks below read the English messages, whatever the locale of the machine; the
# language checks at the end set it themselves.
set(ENV{RAYLAB_LANG} en)

# run(<name> <args>...): runs the program in WORK_DIR, with a time limit, in the
# environment changed by RUN_ENV (cmake -E env's arguments: VAR=value, --unset=VAR); sets
# <name>_rc, <name>_out (stdout) and <name>_err (stderr) in the caller.
set(RUN_ENV)
function(run name)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${RUN_ENV} ${EMULATOR} "${RAYTRACER}" ${ARGN}
                  WORKING_DIRECTORY "${WORK_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 60)
  set(${name}_rc "${rc}" PARENT_SCOPE)
  set(${name}_out "${out}" PARENT_SCOPE)
  set(${name}_err "${err}" PARENT_SCOPE)
endfunction()

# fail(<what was checked> <name of the run>): stops with everything about the run.
function(fail what name)
  message(FATAL_ERROR "${what}\n"
                      "  exit status: ${${name}_rc}\n"
                      "  stdout:\n${${name}_out}\n"
                      "  stderr:\n${${name}_err}")
endfunction()

function(expect_rc name expected what)
  if(NOT "${${name}_rc}" STREQUAL "${expected}")
    fail("${what}: expected exit status ${expected}" ${name})
  endif()
endfunction()

# expect_contains(<name> <out|err> <regex> <what>)
function(expect_contains name stream regex what)
  if(NOT "${${name}_${stream}}" MATCHES "${regex}")
    fail("${what}: expected std${stream} to match '${regex}'" ${name})
  endif()
endfunction()

# No file of the render's output (nor a temporary file beside it) may be left in dir.
function(expect_no_image dir stem what)
  file(GLOB left "${dir}/${stem}*")
  if(left)
    message(FATAL_ERROR "${what}: expected no image, but found: ${left}")
  endif()
endfunction()

# ---------------------------------------------------------------------------
# --help: exit 0, the usage text on stdout.
run(help --help)
expect_rc(help 0 "raytracer --help")
expect_contains(help out "usage:" "raytracer --help")

run(help_short -h)
expect_rc(help_short 0 "raytracer -h")
expect_contains(help_short out "usage:" "raytracer -h")

# No argument at all: a usage error, exit 2, a message on stderr.
run(noarg)
expect_rc(noarg 2 "raytracer without arguments")
expect_contains(noarg err "." "raytracer without arguments")

# An unknown option: exit 2, naming the option.
run(badopt --no-such-option)
expect_rc(badopt 2 "raytracer --no-such-option")
expect_contains(badopt err "--no-such-option" "raytracer --no-such-option")

# A bad option value: exit 2.
file(WRITE "${WORK_DIR}/good.cfg" "")
run(badwidth good.cfg --width zero)
expect_rc(badwidth 2 "raytracer good.cfg --width zero")

# A scene file that does not exist: exit 2, naming it.
run(missing no_such_scene.cfg -o missing.png)
expect_rc(missing 2 "raytracer no_such_scene.cfg")
expect_contains(missing err "no_such_scene\\.cfg" "raytracer no_such_scene.cfg")
expect_no_image("${WORK_DIR}" "missing.png" "raytracer no_such_scene.cfg")

# ---------------------------------------------------------------------------
# A scene with a typo. 'widht' is on line 6, column 5 (after four spaces):
#   1 sphere {
#   2     radius = 0.5;
#   3     pseudo_normal_color_material;
#   4 }
#   5 image {
#   6     widht = 16;
#   7 }
file(WRITE "${WORK_DIR}/typo.cfg"
  "sphere {\n"
  "    radius = 0.5;\n"
  "    pseudo_normal_color_material;\n"
  "}\n"
  "image {\n"
  "    widht = 16;\n"
  "}\n")
run(typo typo.cfg -o typo.png)
expect_rc(typo 2 "a scene with a typo")
expect_contains(typo err "typo\\.cfg:6:5" "a scene with a typo (file:line:column)")
expect_contains(typo err "did you mean 'width'" "a scene with a typo (suggestion)")
expect_no_image("${WORK_DIR}" "typo.png" "a scene with a typo")

# ---------------------------------------------------------------------------
# A good tiny scene: exit 0 and a PNG at the -o path, nothing else beside it.
file(WRITE "${WORK_DIR}/good.cfg"
  "// one sphere, 16 x 16\n"
  "camera { position = (0, 0, 3); target = (0, 0, 0); }\n"
  "image { width = 16; height = 16; }\n"
  "sphere { center = (0, 0, 0); radius = 0.5; pseudo_normal_color_material; }\n")
run(good good.cfg -o good_out.png --threads 2 -q)
expect_rc(good 0 "rendering a good scene")
if(NOT EXISTS "${WORK_DIR}/good_out.png")
  fail("rendering a good scene: expected ${WORK_DIR}/good_out.png" good)
endif()
file(READ "${WORK_DIR}/good_out.png" signature LIMIT 8 HEX)
if(NOT signature STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "good_out.png is not a PNG file (first bytes ${signature})")
endif()
# The IHDR chunk holds the size: width and height as 4-byte big-endian numbers at
# byte offsets 16 and 20: 16 = 0x00000010.
file(READ "${WORK_DIR}/good_out.png" size LIMIT 8 OFFSET 16 HEX)
if(NOT size STREQUAL "0000001000000010")
  message(FATAL_ERROR "good_out.png should be 16x16, IHDR says ${size}")
endif()
file(GLOB leftovers "${WORK_DIR}/good_out.png?*")
if(leftovers)
  message(FATAL_ERROR "rendering a good scene left temporary files: ${leftovers}")
endif()

# Without -o: the scene's file name with .png, in the working folder.
run(default_name good.cfg -q)
expect_rc(default_name 0 "rendering a good scene without -o")
if(NOT EXISTS "${WORK_DIR}/good.png")
  fail("rendering good.cfg without -o: expected ${WORK_DIR}/good.png" default_name)
endif()

# --width / --height override the scene's size: 8 x 4 = 0x00000008, 0x00000004.
run(resized good.cfg -o resized.png --width 8 --height 4 -q)
expect_rc(resized 0 "rendering with --width 8 --height 4")
file(READ "${WORK_DIR}/resized.png" size LIMIT 8 OFFSET 16 HEX)
if(NOT size STREQUAL "0000000800000004")
  message(FATAL_ERROR "resized.png should be 8x4, IHDR says ${size}")
endif()

# Rendering to the same file again replaces it (on Windows too, where a plain rename
# does not replace an existing file): exit 0, one PNG, no temporary file beside it.
run(again good.cfg -o good_out.png -q)
expect_rc(again 0 "rendering a second time to the same file")
file(GLOB leftovers "${WORK_DIR}/good_out.png?*")
if(leftovers)
  message(FATAL_ERROR "rendering a second time to the same file left temporary files: ${leftovers}")
endif()

# A folder given as the scene: exit 2, and the same words on every system.
file(MAKE_DIRECTORY "${WORK_DIR}/a_folder.cfg")
run(folder a_folder.cfg -o folder.png -q)
expect_rc(folder 2 "a folder as the scene file")
expect_contains(folder err "a_folder\\.cfg: error: cannot open scene file: it is a folder, not a file"
                "a folder as the scene file")
expect_no_image("${WORK_DIR}" "folder.png" "a folder as the scene file")

# A scene, its mesh and the image in folders with Japanese names, the mesh named with a
# backslash (as on Windows; a folder separator on every system) and the image written
# beside the scene.
file(MAKE_DIRECTORY "${WORK_DIR}/日本語/モデル")
file(WRITE "${WORK_DIR}/日本語/モデル/箱.obj" "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n")
file(WRITE "${WORK_DIR}/日本語/シーン.cfg" [=[
image { width = 16; height = 16; }
triangle_mesh { filename = "モデル\箱.obj"; }
]=])
run(japanese "日本語/シーン.cfg" -o "日本語/絵.png" -q)
expect_rc(japanese 0 "a scene and mesh in folders with Japanese names")
if(NOT EXISTS "${WORK_DIR}/日本語/絵.png")
  fail("a scene in a folder with a Japanese name: expected ${WORK_DIR}/日本語/絵.png" japanese)
endif()

# ---------------------------------------------------------------------------
# The handout's block (scenes/mesh_test.cfg, as SPEC section 4 prints it), alone in a
# file named as in the handout ("mesh test.cfg", with its space): it must render with the
# defaults, the mesh bunny_409.obj coming from the lab's models/ folder
# (SOURCE_DIR/models), and the image named after the scene file.
if(NOT EXISTS "${SOURCE_DIR}/models/bunny_409.obj")
  message(FATAL_ERROR "${SOURCE_DIR}/models/bunny_409.obj is missing (the handout's scene names it)")
endif()
configure_file("${SOURCE_DIR}/scenes/mesh_test.cfg" "${WORK_DIR}/mesh test.cfg" COPYONLY)
set(ENV{RAYLAB_MODELS_DIR} "${SOURCE_DIR}/models")
run(handout "mesh test.cfg" --width 16 --height 16 -q)
unset(ENV{RAYLAB_MODELS_DIR})
expect_rc(handout 0 "rendering the handout's block")
if(NOT EXISTS "${WORK_DIR}/mesh test.png")
  fail("rendering the handout's block: expected '${WORK_DIR}/mesh test.png'" handout)
endif()

# ---------------------------------------------------------------------------
# -o into a folder that does not exist: a non-zero exit, nothing written anywhere.
run(nodir good.cfg -o no_such_dir/out.png -q)
if("${nodir_rc}" STREQUAL "0")
  fail("writing into a missing folder: expected a non-zero exit status" nodir)
endif()
expect_contains(nodir err "no_such_dir" "writing into a missing folder")
if(EXISTS "${WORK_DIR}/no_such_dir")
  message(FATAL_ERROR "writing into a missing folder created ${WORK_DIR}/no_such_dir")
endif()
file(GLOB stray "${WORK_DIR}/*out.png*")
list(FILTER stray EXCLUDE REGEX "/good_out\\.png$")
if(stray)
  message(FATAL_ERROR "writing into a missing folder left files behind: ${stray}")
endif()

# ---------------------------------------------------------------------------
# --pixel X,Y: the trace of one pixel on stdout, no image; --json: one JSON object.
# good.cfg's sphere covers the middle of its 16x16 image.
run(pixel good.cfg --pixel 8,8)
expect_rc(pixel 0 "raytracer good.cfg --pixel 8,8")
expect_contains(pixel out "pixel \\(8, 8\\)" "raytracer --pixel 8,8 names the pixel")
expect_contains(pixel out "ray 0: camera ray" "raytracer --pixel 8,8 lists the camera ray")
expect_contains(pixel out "object 0 \\(sphere\\): hit = true" "raytracer --pixel 8,8: the sphere's answer")
# With -o: the same trace in that file, nothing on stdout.
run(pixel_file good.cfg --pixel 8,8 -o pixel.txt)
expect_rc(pixel_file 0 "raytracer good.cfg --pixel 8,8 -o pixel.txt")
file(READ "${WORK_DIR}/pixel.txt" pixel_file_text)
if(NOT pixel_file_text STREQUAL pixel_out OR NOT pixel_file_out STREQUAL "")
  fail("raytracer --pixel 8,8 -o pixel.txt: expected the trace in pixel.txt, as on stdout without -o" pixel_file)
endif()
run(pixel_json good.cfg --pixel 8,8 --json)
expect_rc(pixel_json 0 "raytracer good.cfg --pixel 8,8 --json")
expect_contains(pixel_json out "^{\"pixel\": \\[8, 8\\]" "raytracer --pixel --json: one JSON object")
expect_contains(pixel_json out "\"findings\": \\[\\]}" "raytracer --pixel --json: no findings on a sphere")
set(RUN_ENV RAYLAB_LANG=ja)
run(pixel_ja good.cfg --pixel 0,15)
set(RUN_ENV)
expect_rc(pixel_ja 0 "RAYLAB_LANG=ja raytracer --pixel 0,15")
expect_contains(pixel_ja out "画素 \\(0, 15\\)" "RAYLAB_LANG=ja raytracer --pixel: in Japanese")
# Bad pixels: exit 2 and what was expected.
foreach(bad "16,0" "0,16")
  run(pixel_outside good.cfg --pixel ${bad})
  expect_rc(pixel_outside 2 "raytracer --pixel ${bad} on a 16x16 image")
  expect_contains(pixel_outside err "outside the 16x16 image \\(x from 0 to 15, y from 0 to 15\\)"
                  "raytracer --pixel ${bad}")
endforeach()
foreach(bad "8" "8,8,8" "a,b" "-1,2" "8;8" "8,8," " 8,8")
  run(pixel_bad good.cfg --pixel "${bad}")
  expect_rc(pixel_bad 2 "raytracer --pixel '${bad}'")
  expect_contains(pixel_bad err "--pixel expects X,Y" "raytracer --pixel '${bad}'")
endforeach()
run(json_alone good.cfg --json)
expect_rc(json_alone 2 "raytracer --json without --pixel")
expect_contains(json_alone err "--json goes with --pixel" "raytracer --json without --pixel")
# --crop X0,Y0,X1,Y1: an image of the scene's size; outside the rectangle, nothing rendered.
run(crop good.cfg --crop 4,4,11,11 -o crop.png -q)
expect_rc(crop 0 "raytracer --crop 4,4,11,11")
file(READ "${WORK_DIR}/crop.png" size LIMIT 8 OFFSET 16 HEX)
if(NOT size STREQUAL "0000001000000010")
  message(FATAL_ERROR "crop.png should be 16x16, IHDR says ${size}")
endif()
foreach(bad "4,4,16,11" "4,4,11,16")
  run(crop_outside good.cfg --crop ${bad} -o crop_bad.png)
  expect_rc(crop_outside 2 "raytracer --crop ${bad}")
  expect_contains(crop_outside err "outside the 16x16 image" "raytracer --crop ${bad}")
  expect_no_image("${WORK_DIR}" "crop_bad.png" "raytracer --crop ${bad}")
endforeach()
run(crop_reversed good.cfg --crop 11,4,4,11)
expect_rc(crop_reversed 2 "raytracer --crop 11,4,4,11")
expect_contains(crop_reversed err "X0 <= X1" "raytracer --crop 11,4,4,11")
run(crop_short good.cfg --crop 1,2,3)
expect_rc(crop_short 2 "raytracer --crop 1,2,3")
expect_contains(crop_short err "--crop expects X0,Y0,X1,Y1" "raytracer --crop 1,2,3")

# ---------------------------------------------------------------------------
# The messages in the reader's language: RAYLAB_LANG=ja|en, else the locale (LC_ALL, then
# LANG) starting with "ja". The typo scene's error and a bad option's, each in Japanese
# (with the same position) or in plain ASCII English.
# Each setting is exactly the language variables that are set.
set(no_language --unset=RAYLAB_LANG --unset=LC_ALL --unset=LC_MESSAGES --unset=LANG)
foreach(setting "RAYLAB_LANG=ja" "LANG=ja_JP.UTF-8" "LC_ALL=ja_JP.UTF-8;LANG=C")
  set(RUN_ENV ${no_language} ${setting})
  run(ja_typo typo.cfg -o typo.png)
  expect_rc(ja_typo 2 "${setting}: a scene with a typo")
  expect_contains(ja_typo err "typo\\.cfg:6:5: エラー: " "${setting}: a scene with a typo, in Japanese")
  expect_contains(ja_typo err "'widht'" "${setting}: a scene with a typo names the key")
  run(ja_badopt --no-such-option)
  expect_rc(ja_badopt 2 "${setting}: an unknown option")
  expect_contains(ja_badopt err "'--no-such-option' というオプションはありません" "${setting}: an unknown option, in Japanese")
endforeach()
foreach(setting "RAYLAB_LANG=en" "LANG=C" "LANG=en_US.UTF-8" "RAYLAB_LANG=en;LANG=ja_JP.UTF-8")
  set(RUN_ENV ${no_language} ${setting})
  run(en_typo typo.cfg -o typo.png)
  expect_rc(en_typo 2 "${setting}: a scene with a typo")
  expect_contains(en_typo err "^[\t\n\r -~]*$" "${setting}: a scene with a typo, in plain English")
  expect_contains(en_typo err "typo\\.cfg:6:5: error: " "${setting}: a scene with a typo, in English")
  run(en_badopt --no-such-option)
  expect_contains(en_badopt err "^[\t\n\r -~]*$" "${setting}: an unknown option, in plain English")
endforeach()

message(STATUS "cli_test: all command-line checks passed")
