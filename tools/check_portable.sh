#!/bin/sh
# Checks that a tree (the lab, or an unpacked handout) stays portable:
#   - no C++ file includes an operating system's own header (POSIX <unistd.h>,
#     <sys/...>, <spawn.h>...; Windows <windows.h>, <io.h>...) except the one guarded
#     place, student/framework/core/Platform.cpp;
#   - no CMake file or preset needs a CMake newer than the one CMakeLists.txt states
#     (cmake_minimum_required), and that one is at most 3.21, which Visual Studio 2022
#     and Ubuntu 22.04 (CMake 3.22) have.
#   sh tools/check_portable.sh [tree]   (default: the current folder)
set -eu
tree=${1:-.}
cd "$tree"
problems=0
problem() { echo "portable: $*" >&2; problems=$((problems + 1)); }

guarded=student/framework/core/Platform.cpp
headers='unistd\.h|sys/[a-z_/]+\.h|fcntl\.h|spawn\.h|dirent\.h|pwd\.h|grp\.h|pthread\.h|dlfcn\.h|termios\.h|poll\.h|libgen\.h|strings\.h|netinet/[a-z_]+\.h|arpa/[a-z_]+\.h|windows\.h|winbase\.h|io\.h|direct\.h|process\.h|shellapi\.h'
found=$(for dir in student grader/imgdiff bench; do
    [ -d "$dir" ] || continue
    find "$dir" \( -name '*.cpp' -o -name '*.h' \) -type f | sort
done | while IFS= read -r f; do
    [ "$f" = "$guarded" ] && continue
    # grader/imgdiff's own test runs the imgdiff command on Linux only; not in the handout.
    [ "$f" = grader/imgdiff/imgdiff_test.cpp ] && continue
    grep -nE "^[[:space:]]*#[[:space:]]*include[[:space:]]*<($headers)>" "$f" |
        sed "s|^|portable: $f:|; s|\$| (an operating system's header: only $guarded may include one)|"
done)
if [ -n "$found" ]; then
    echo "$found" >&2
    problems=$((problems + $(echo "$found" | wc -l)))
fi

# version_le A B: true when dotted version A <= B.
version_le() {
    [ "$(printf '%s\n%s\n' "$1" "$2" | sort -t. -k1,1n -k2,2n -k3,3n | head -n 1)" = "$1" ]
}
stated=$(sed -n 's/^cmake_minimum_required(VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
[ -n "$stated" ] || problem "CMakeLists.txt: no cmake_minimum_required(VERSION ...)"
version_le "$stated" 3.21 || problem "CMakeLists.txt: cmake_minimum_required($stated) shuts out CMake 3.21 and 3.22"

for f in $(find . -name CMakeLists.txt -not -path './third_party/*' -not -path './build*' | sort); do
    v=$(sed -n 's/^cmake_minimum_required(VERSION \([0-9.]*\).*/\1/p' "$f")
    [ -z "$v" ] || version_le "$v" "$stated" || problem "$f: cmake_minimum_required($v) is newer than CMakeLists.txt's $stated"
done

if [ -f CMakePresets.json ]; then
    pv=$(sed -n 's/^ *"version": *\([0-9]*\).*/\1/p' CMakePresets.json | head -n 1)
    case $pv in
        1) needs=3.19 ;; 2) needs=3.20 ;; 3) needs=3.21 ;; 4) needs=3.23 ;; 5) needs=3.24 ;;
        6) needs=3.25 ;; 7) needs=3.27 ;; 8) needs=3.28 ;; 9) needs=3.30 ;; *) needs=99 ;;
    esac
    version_le "$needs" "$stated" ||
        problem "CMakePresets.json: presets version $pv needs CMake $needs, newer than the stated $stated"
    min=$(tr -d ' \n' <CMakePresets.json | sed -n 's/.*"cmakeMinimumRequired":{"major":\([0-9]*\),"minor":\([0-9]*\).*/\1.\2/p')
    [ -z "$min" ] || version_le "$min" "$stated" ||
        problem "CMakePresets.json: cmakeMinimumRequired $min is newer than the stated $stated"
fi

if [ "$problems" -ne 0 ]; then
    echo "portable: $problems problem(s) in $(pwd)" >&2
    exit 1
fi
echo "portable: no operating-system header outside $guarded; CMake $stated suffices"
