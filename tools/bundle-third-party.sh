#!/bin/sh
# Copies the third-party sources a packed lab needs from this machine's Debian packages
# into DEST, unmodified, each with its package's copyright file, so that the student
# handout (or the Gradescope package) builds with CMake and a compiler alone, offline.
# cmake/RaylabDependencies.cmake uses these copies where no installed library is found.
#
#   sh tools/bundle-third-party.sh DEST      GoogleTest, GLM, stb, fast_float, nlohmann-json
set -eu
dest=$1

fail() { echo "bundle-third-party: $*" >&2; exit 1; }

version() { dpkg-query -W -f='${Version}' "$1" 2>/dev/null || echo unknown; }

# licence <package> <folder>: the package's copyright file, as Debian ships it.
licence() {
    [ -f "/usr/share/doc/$1/copyright" ] || fail "no /usr/share/doc/$1/copyright (is $1 installed?)"
    cp "/usr/share/doc/$1/copyright" "$2/COPYRIGHT.debian"
}

need() { [ -e "$1" ] || fail "$1 is missing: run  sh tools/install-deps.sh"; }

need /usr/src/googletest/CMakeLists.txt
need /usr/include/glm/glm.hpp
need /usr/include/stb/stb_image.h
need /usr/include/stb/stb_image_write.h
need /usr/include/fast_float/fast_float.h
need /usr/include/nlohmann/json.hpp

rm -rf "$dest"
mkdir -p "$dest/glm" "$dest/stb" "$dest/fast_float/include"

# GoogleTest: the source tree Debian ships for building it (package googletest).
cp -R /usr/src/googletest "$dest/googletest"
licence googletest "$dest/googletest"

cp -R /usr/include/glm "$dest/glm/glm"
licence libglm-dev "$dest/glm"

cp /usr/include/stb/stb_image.h /usr/include/stb/stb_image_write.h "$dest/stb/"
licence libstb-dev "$dest/stb"

cp -R /usr/include/fast_float "$dest/fast_float/include/fast_float"
licence libfast-float-dev "$dest/fast_float"

# nlohmann-json: the self-check reads the public tests' results with it, the grader its JSON.
mkdir -p "$dest/nlohmann_json"
cp -R /usr/include/nlohmann "$dest/nlohmann_json/nlohmann"
licence nlohmann-json3-dev "$dest/nlohmann_json"

packages="googletest libglm-dev libstb-dev libfast-float-dev nlohmann-json3-dev"

{
    echo "# Third-party sources"
    echo
    echo "Unmodified copies of libraries this lab uses, taken from Debian's packages when"
    echo "the lab was packed. CMake uses an installed copy of a library when it finds one,"
    echo "and these otherwise. Each folder holds its package's copyright file"
    echo "(COPYRIGHT.debian), which states the library's licence."
    echo
    echo "| folder | Debian package | version |"
    echo "|---|---|---|"
    for p in $packages; do
        case $p in
            googletest) f=googletest ;;
            libglm-dev) f=glm ;;
            libstb-dev) f="stb (stb_image.h, stb_image_write.h)" ;;
            libfast-float-dev) f=fast_float ;;
            nlohmann-json3-dev) f=nlohmann_json ;;
        esac
        echo "| $f | $p | $(version "$p") |"
    done
} > "$dest/README.md"
