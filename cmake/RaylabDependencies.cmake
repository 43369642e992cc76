# The third-party libraries, found in one place.
#
# Each library comes from the system when it is installed (Debian/Ubuntu packages,
# Homebrew, vcpkg...) and otherwise from the copy in third_party/, which the student
# handout and the Gradescope package carry (tools/bundle-third-party.sh puts it there;
# the lab's own repository holds none). With -DRAYLAB_BUNDLED_ONLY=ON the system is
# not asked at all, which is how tools/test_platforms.sh proves that the copies suffice.
#
# Defines: raylab::glm, raylab::fast_float, raylab::stb (headers), raylab_stb (the
# stb implementation, compiled once), Threads::Threads and RAYLAB_GLM_INCLUDE_DIR (the
# grader passes it on to a submission's compiler); raylab_find_gtest() defines
# GTest::gtest and GTest::gtest_main, raylab_find_nlohmann_json()
# nlohmann_json::nlohmann_json.

option(RAYLAB_BUNDLED_ONLY "Use only the libraries in third_party/, never installed ones" OFF)
get_filename_component(RAYLAB_THIRD_PARTY_DIR ${CMAKE_CURRENT_LIST_DIR}/../third_party ABSOLUTE)

# raylab_header_library(<name> <header> <bundled include dir> [PATH_SUFFIXES ...]):
# an INTERFACE target raylab::<name> whose include folder holds <header>.
function(raylab_header_library name header bundled)
  set(var RAYLAB_${name}_INCLUDE_DIR)
  if(NOT RAYLAB_BUNDLED_ONLY)
    find_path(${var} ${header} ${ARGN})
  endif()
  if(NOT ${var} AND EXISTS ${bundled}/${header})
    set(${var} ${bundled} CACHE PATH "" FORCE)
    message(STATUS "raylab: ${name} from third_party/")
  endif()
  if(NOT ${var} OR NOT EXISTS ${${var}}/${header})
    message(FATAL_ERROR "raylab: ${header} not found. Install it (Debian/Ubuntu: "
                        "sh tools/install-deps.sh) or unpack the handout, which carries it "
                        "in third_party/.")
  endif()
  add_library(raylab_dep_${name} INTERFACE)
  add_library(raylab::${name} ALIAS raylab_dep_${name})
  target_include_directories(raylab_dep_${name} SYSTEM INTERFACE ${${var}})
endfunction()

raylab_header_library(glm glm/glm.hpp ${RAYLAB_THIRD_PARTY_DIR}/glm)
raylab_header_library(fast_float fast_float/fast_float.h ${RAYLAB_THIRD_PARTY_DIR}/fast_float/include)
raylab_header_library(stb stb_image.h ${RAYLAB_THIRD_PARTY_DIR}/stb PATH_SUFFIXES stb)
set(RAYLAB_GLM_INCLUDE_DIR ${RAYLAB_glm_INCLUDE_DIR})

# stb_image / stb_image_write, compiled once (student/framework/render/StbImplementation.cpp).
add_library(raylab_stb STATIC ${CMAKE_CURRENT_LIST_DIR}/../student/framework/render/StbImplementation.cpp)
target_link_libraries(raylab_stb PUBLIC raylab::stb)

find_package(Threads REQUIRED)

# GoogleTest: an installed one (any version from 1.11), else built from third_party/.
macro(raylab_find_gtest)
  if(NOT RAYLAB_BUNDLED_ONLY)
    find_package(GTest QUIET)
  endif()
  if(NOT TARGET GTest::gtest)
    if(NOT EXISTS ${RAYLAB_THIRD_PARTY_DIR}/googletest/CMakeLists.txt)
      message(FATAL_ERROR "raylab: GoogleTest not found. Install it (Debian/Ubuntu: "
                          "sh tools/install-deps.sh) or unpack the handout, which carries it "
                          "in third_party/googletest.")
    endif()
    message(STATUS "raylab: GoogleTest from third_party/")
    set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    # Visual Studio: the same C run-time library as ours (/MD), not GoogleTest's /MT.
    set(gtest_force_shared_crt ON CACHE BOOL "" FORCE)
    add_subdirectory(${RAYLAB_THIRD_PARTY_DIR}/googletest ${CMAKE_BINARY_DIR}/third_party/googletest
                     EXCLUDE_FROM_ALL)
    if(NOT TARGET GTest::gtest) # GoogleTest 1.11 names them only gtest and gtest_main
      add_library(GTest::gtest ALIAS gtest)
      add_library(GTest::gtest_main ALIAS gtest_main)
    endif()
  endif()
endmacro()

# The self-check reads the public tests' JSON results; the grader reads and writes JSON.
function(raylab_find_nlohmann_json)
  if(TARGET nlohmann_json::nlohmann_json)
    return()
  endif()
  if(NOT RAYLAB_BUNDLED_ONLY)
    find_package(nlohmann_json 3 QUIET)
  endif()
  if(NOT TARGET nlohmann_json::nlohmann_json)
    raylab_header_library(nlohmann_json nlohmann/json.hpp ${RAYLAB_THIRD_PARTY_DIR}/nlohmann_json)
    add_library(nlohmann_json::nlohmann_json ALIAS raylab_dep_nlohmann_json)
  endif()
endfunction()
