#!/bin/sh
# The student handout on other platforms (make test-platforms): for each toolchain the
# handout is unpacked into an empty folder (under a Japanese name), configured with RAYLAB_BUNDLED_ONLY=ON (only
# its third_party/ copies, never this machine's packages) and built, and then
#   - its public tests run: every framework_* test passes, exactly the assignment_* fail;
#   - the same scene renders twice to the same file;
#   - a scene and its model in a folder with a Japanese name render;
#   - with the solution's three files copied in, every public scene renders to a PNG
#     equal, byte for byte, to its reference image (which the Linux build made).
#
#   sh tools/test_platforms.sh WORK [mingw] [libcxx] [gcc11] [gradescope]   (default: all)
#
#   mingw   Windows: mingw-w64 (g++ 12, posix threads), the programs run under wine
#   libcxx  clang 14 with libc++, the standard library of macOS, and without SSE2 code
#           (-U__SSE2__), as on an arm64 Mac
#   gcc11   g++ 11, the compiler of Ubuntu 22.04 (Gradescope's default image)
#   gradescope  the Gradescope package (tools/test_gradescope.sh) built with g++ 11 and
#           only its bundled libraries, as on an Ubuntu 22.04 image that lacks some:
#           the solution must score 100
# A toolchain whose tools are not installed is skipped with a message
# (sh tools/install-deps.sh platforms installs them).
set -eu
work=$(mkdir -p "$1" && cd "$1" && pwd)
shift
platforms=${*:-mingw libcxx gcc11 gradescope}
lab=$(pwd)
jobs=$(nproc 2>/dev/null || echo 2)

fail() { echo "platforms: $*" >&2; exit 1; }
say() { echo "platforms: $*"; }
# skipped <what is missing>: says so for this platform (the caller goes on to the next).
skipped() {
    say "$platform: skipped ($1 missing: sh tools/install-deps.sh platforms)"
    summary="$summary\n  $platform: skipped"
}

# prints_japanese_utf8 (mingw, in the unpacked handout): under wine with RAYLAB_LANG=ja,
# the skeleton's public tests of TriangleMesh::hit fail with Japanese messages, and the
# raytracer refuses a scene file that does not exist in Japanese; both must come out as
# valid UTF-8 holding that Japanese (not code page 932, not '?'). The output is read
# through a pipe, byte for byte as the program writes it: wine's console cannot show what
# a Windows console shows, as its msvcrt re-encodes a program's console output byte by
# byte whatever the console's code page (the public tests' main and the raytracer set it
# to UTF-8 for a real Windows console: platform::useUtf8Console).
prints_japanese_utf8() {
    # Both fail, as they must: what counts is what they print.
    (
        cd "$h" || exit 1
        RAYLAB_LANG=ja $run build/bin/public_tests_student.exe --gtest_filter='assignment_TriangleMesh_hit.*'
        RAYLAB_LANG=ja $run build/bin/raytracer_student.exe no_such_scene.cfg
    ) >"$dir/japanese.log" 2>&1 </dev/null || true
    iconv -f UTF-8 -t UTF-8 "$dir/japanese.log" >/dev/null 2>&1 ||
        { tail -20 "$dir/japanese.log"; fail "$platform: the output in Japanese is not valid UTF-8"; }
    grep -q 'TriangleMesh::hit が false を返しました' "$dir/japanese.log" ||
        { tail -20 "$dir/japanese.log"; fail "$platform: the public tests did not print their Japanese message"; }
    grep -q 'no_such_scene.cfg: エラー: ' "$dir/japanese.log" ||
        { tail -20 "$dir/japanese.log"; fail "$platform: the raytracer did not print its Japanese message"; }
    say "$platform: the public tests and the raytracer print their Japanese as UTF-8"
}

tarball=$work/raylab-handout.tar.gz
sh tools/make_handout.sh "$tarball" >/dev/null

summary=""
for platform in $platforms; do
    run=""
    cxxflags=""
    case $platform in
        mingw)
            wine=$(command -v wine64 || command -v wine || echo /usr/lib/wine/wine64)
            if ! command -v x86_64-w64-mingw32-g++-posix >/dev/null 2>&1 || [ ! -x "$wine" ]; then
                skipped "x86_64-w64-mingw32-g++-posix or wine64"
                continue
            fi
            configure="-DCMAKE_TOOLCHAIN_FILE=$lab/tools/platforms/mingw-w64.cmake -DRAYLAB_WINE=$wine"
            run=$wine
            exe=.exe
            export WINEPREFIX="$work/wineprefix" WINEDEBUG=-all
            ;;
        libcxx)
            if ! command -v clang++-14 >/dev/null 2>&1 || [ ! -f /usr/lib/llvm-14/include/c++/v1/vector ]; then
                skipped "clang++-14 or libc++-14-dev"
                continue
            fi
            configure="-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 -DCMAKE_EXE_LINKER_FLAGS=-stdlib=libc++"
            # As on an arm64 Mac: no SSE2, so the BVH's scalar box test runs.
            cxxflags="-stdlib=libc++ -U__SSE2__"
            exe=""
            ;;
        gcc11)
            if ! command -v g++-11 >/dev/null 2>&1; then
                skipped "g++-11"
                continue
            fi
            configure="-DCMAKE_CXX_COMPILER=g++-11 -DCMAKE_C_COMPILER=gcc-11"
            exe=""
            ;;
        gradescope)
            if ! command -v g++-11 >/dev/null 2>&1; then
                skipped "g++-11"
                continue
            fi
            started=$(date +%s)
            rm -rf "$work/gradescope" # built afresh: with g++-11, from this tree
            RAYLAB_CMAKE_ARGS="-DCMAKE_CXX_COMPILER=g++-11 -DCMAKE_C_COMPILER=gcc-11 -DRAYLAB_BUNDLED_ONLY=ON" \
                sh tools/test_gradescope.sh "$work/gradescope" >"$work/gradescope.log" 2>&1 ||
                { tail -40 "$work/gradescope.log"; fail "$platform: the package did not grade the solution 100"; }
            cache=$work/gradescope/autograder/source/build/release/CMakeCache.txt
            grep -q '^RAYLAB_glm_INCLUDE_DIR:PATH=.*/third_party/glm$' "$cache" &&
                grep -q '^gtest_force_shared_crt:' "$cache" ||
                fail "$platform: GLM or GoogleTest did not come from the package's third_party/"
            took=$(($(date +%s) - started))
            say "$platform: $(tail -n 1 "$work/gradescope.log") (g++-11, bundled libraries, $took s)"
            summary="$summary\n  $platform: g++-11 with only the bundled libraries: the solution scored 100 ($took s)"
            continue
            ;;
        *) fail "unknown platform '$platform' (mingw, libcxx, gcc11 or gradescope)" ;;
    esac

    dir=$work/$platform
    rm -rf "$dir"
    # Unpacked under a folder with a Japanese name, like C:\Users\山田\ on Windows.
    mkdir -p "$dir/山田"
    tar -xzf "$tarball" -C "$dir/山田"
    h=$dir/山田/raylab-handout
    bin=$h/build/bin
    started=$(date +%s)
    say "$platform: configuring and building the handout (only its bundled libraries)"
    # shellcheck disable=SC2086
    cmake -S "$h" -B "$h/build" -DCMAKE_BUILD_TYPE=Release -DRAYLAB_BUNDLED_ONLY=ON $configure -DCMAKE_CXX_FLAGS="$cxxflags" \
        >"$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; fail "$platform: configure failed"; }
    grep -q 'GoogleTest from third_party' "$dir/configure.log" || fail "$platform: GoogleTest did not come from third_party/"
    # Everything, as "Build All" in Visual Studio does.
    cmake --build "$h/build" -j "$jobs" >"$dir/build.log" 2>&1 || { tail -50 "$dir/build.log"; fail "$platform: build failed"; }
    if grep -n 'warning:' "$dir/build.log" | grep -v '/third_party/' >"$dir/warnings.txt"; then
        cat "$dir/warnings.txt"
        fail "$platform: the build printed warnings in the lab's own code"
    fi
    built=$(($(date +%s) - started))

    # The public tests on the skeleton.
    cmake -DTEST_BINARY="$bin/public_tests_student$exe" -DTEST_EMULATOR="$run" \
          -DWORK_DIR="$dir/skeleton-check" -P tools/check_skeleton.cmake >"$dir/tests.log" 2>&1 ||
        { cat "$dir/tests.log"; fail "$platform: the public tests did not give the skeleton's result"; }
    tests=$(sed -n 's/.*skeleton: //p' "$dir/tests.log")
    skipped=$(cmake -DREPORT="$dir/skeleton-check/skeleton-results.json" -P tools/gtest_skipped.cmake)
    [ -z "$skipped" ] || fail "$platform: public tests skipped (they need what the handout lacks): $skipped"
    say "$platform: $tests, none skipped"
    if [ "$platform" = mingw ]; then prints_japanese_utf8; fi

    # Paths relative to the handout, as a student types them.
    cd "$h"
    mkdir -p out
    for i in 1 2; do
        $run "build/bin/raytracer_student$exe" scenes/mesh_test.cfg -o out/twice.png -q ||
            fail "$platform: rendering to the same file a second time failed (run $i)"
    done
    say "$platform: rendered the same scene twice to out/twice.png"

    # A scene and its model in a folder with a Japanese name.
    jp="日本語のフォルダ"
    mkdir -p "$jp"
    sed 's/bunny_409\.obj/うさぎ.obj/' scenes/mesh_test.cfg >"$jp/うさぎ.cfg"
    cp models/bunny_409.obj "$jp/うさぎ.obj"

    # The solution's files in the unpacked handout, so that the images show the meshes.
    cp "$lab"/solution/TriangleMesh.cpp "$lab"/solution/MeshLoader.cpp "$lab"/solution/Triangle.cpp student/assignment/
    cmake --build build -j "$jobs" --target raytracer_student >>"$dir/build.log" 2>&1 ||
        { tail -30 "$dir/build.log"; fail "$platform: the build with the solution's files failed"; }
    $run "build/bin/raytracer_student$exe" "$jp/うさぎ.cfg" -o "$jp/うさぎ.png" -q ||
        fail "$platform: the scene in $jp/ did not render"
    cmp -s "$jp/うさぎ.png" scenes/references/mesh_test.png ||
        fail "$platform: $jp/うさぎ.png differs from scenes/references/mesh_test.png"
    say "$platform: rendered $jp/うさぎ.cfg (model $jp/うさぎ.obj), equal to the mesh_test reference"

    same=0
    for scene in scenes/*.cfg; do
        name=$(basename "$scene" .cfg)
        $run "build/bin/raytracer_student$exe" "$scene" -o "out/$name.png" -q ||
            fail "$platform: $scene did not render"
        cmp -s "out/$name.png" "scenes/references/$name.png" ||
            fail "$platform: out/$name.png differs from the Linux reference scenes/references/$name.png"
        same=$((same + 1))
    done
    cd "$lab"
    say "$platform: all $same public scenes render equal to the Linux references, byte for byte"
    summary="$summary\n  $platform: built in ${built} s; $tests; $same of $same scenes identical to the references"
done
printf "platforms:%b\n" "$summary"
